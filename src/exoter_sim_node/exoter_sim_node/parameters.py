"""The simulation node's ROS parameters: declaration (with descriptors) and validation.

All parameters are read once at start-up (read-only). Values come from defaults, a
``--params-file`` (config/exoter_sim_node.yaml) or ``-p name:=value`` overrides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

from rclpy.node import Node

from exoter_core.config import ConfigError
from exoter_core.world.ground import MAX_SLOPE_DEG
from exoter_ros_common.parameters import BOOL, DOUBLE, INTEGER, STRING, declare

# name: (default, type, description, (lo, hi) range for doubles or None)
PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float] | None]] = {
    "terrain": (1, INTEGER, "terrain id (config/terrains.yaml)", None),
    "slope_deg": (
        0.0,
        DOUBLE,
        "ground slope in degrees, uphill along +x positive",
        (-MAX_SLOPE_DEG, MAX_SLOPE_DEG),
    ),
    "physics_rate_hz": (500.0, DOUBLE, "physics step rate (Hz)", (100.0, 20000.0)),
    "publish_rate_hz": (
        50.0,
        DOUBLE,
        "state publish rate (Hz); also the control period in lockstep. "
        "physics_rate_hz must be a whole multiple of it",
        (0.1, 1000.0),
    ),
    "real_time_factor": (
        1.0,
        DOUBLE,
        "sim seconds per wall second: 1.0 = wall-clock pace, 0 = as fast as possible",
        (0.0, 1000.0),
    ),
    "lockstep": (
        False,
        BOOL,
        "publish the state at t, then advance one control period only after a "
        "/joint_commands message stamped t arrives (deterministic runs over DDS)",
        None,
    ),
    "start_paused": (
        False,
        BOOL,
        "hold before the state at t = 0 (publish nothing, advance nothing) until ~/unpause "
        "(std_srvs/Trigger) is called, as Gazebo starts paused: an orchestrator brings the "
        "whole graph up, matched, before the run's first message",
        None,
    ),
    "course": (
        "",
        STRING,
        "a course of terrain patches and slopes: a file, or a name in config/courses; "
        "'' = one terrain and one slope (the terrain and slope_deg parameters)",
        None,
    ),
    "seed": (0, INTEGER, "random seed of the simulation (the initial heading) and of the "
             "sensor models (noise, bias, dropouts)", None),
    "sensor_profile": (
        "",
        STRING,
        "the sensor models' profile in config/sensors.yaml (e.g. ideal: exact signals, "
        "realistic); '' = the file's default",
        None,
    ),
    "sensor_faults_file": (
        "",
        STRING,
        "a file of sensor faults to inject (exoter_core.sensors.faults); '' = none",
        None,
    ),
    "drive_model": (
        "",
        STRING,
        "the joint drive model (exoter_core.world.drives: physical, paper_eq8, lossless_gear); "
        "'' = the config's (config/rover.yaml motors.drive_model)",
        None,
    ),
    "marker_rate_hz": (
        10.0,
        DOUBLE,
        "rate of ground_truth/rover_markers (the links at their poses, for viewers), Hz of "
        "simulated time; publish_rate_hz divided by a whole number; 0 = none",
        (0.0, 1000.0),
    ),
    "gui": (False, BOOL, "open the pybullet GUI (needs a display)", None),
    "config_dir": (
        "",
        STRING,
        "project config folder; '' = the default (EXOTER_CONFIG_DIR, source tree or share)",
        None,
    ),
}


@dataclass(frozen=True)
class SimNodeSettings:
    terrain: int
    slope_deg: float
    physics_rate_hz: float
    publish_rate_hz: float
    real_time_factor: float
    lockstep: bool
    start_paused: bool
    course: str
    seed: int
    sensor_profile: str
    sensor_faults_file: str
    drive_model: str
    marker_rate_hz: float
    gui: bool
    config_dir: str

    @property
    def steps_per_period(self) -> int:
        return int(round(self.physics_rate_hz / self.publish_rate_hz))

    @property
    def control_period_s(self) -> float:
        """One publish (control) period, a whole number of physics steps."""
        return self.steps_per_period / self.physics_rate_hz

    @property
    def marker_every(self) -> int:
        """Control periods between two ground_truth/rover_markers (0: none)."""
        if self.marker_rate_hz <= 0.0:
            return 0
        return int(round(self.publish_rate_hz / self.marker_rate_hz))

    def validate(self) -> None:
        if self.marker_rate_hz > self.publish_rate_hz:
            raise ConfigError(f"marker_rate_hz ({self.marker_rate_hz}) must be at most "
                              f"publish_rate_hz ({self.publish_rate_hz})")
        if self.marker_rate_hz > 0.0:
            every = self.publish_rate_hz / self.marker_rate_hz
            if abs(every - round(every)) > 1e-6:
                raise ConfigError(
                    f"marker_rate_hz ({self.marker_rate_hz}) must divide publish_rate_hz "
                    f"({self.publish_rate_hz}) a whole number of times (e.g. "
                    f"{self.publish_rate_hz / max(1, math.ceil(every)):g})")
        ratio = self.physics_rate_hz / self.publish_rate_hz
        if ratio < 1.0 - 1e-9 or abs(ratio - round(ratio)) > 1e-6:
            raise ConfigError(
                f"physics_rate_hz ({self.physics_rate_hz}) must be a whole multiple of "
                f"publish_rate_hz ({self.publish_rate_hz})"
            )


def declare_and_read(node: Node) -> SimNodeSettings:
    """Declare every parameter on ``node`` and return the validated settings.

    Raises :class:`ConfigError` with a one-line message naming the parameter.
    """
    values: dict[str, Any] = {}
    for name, (default, ptype, description, value_range) in PARAMETERS.items():
        values[name] = declare(node, name, default, ptype, description, value_range)
    settings = SimNodeSettings(**values)
    settings.validate()
    return settings
