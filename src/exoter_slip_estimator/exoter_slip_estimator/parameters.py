"""The slip estimator node's ROS parameters: declaration (with descriptors) and validation.

All parameters are read once at start-up (read-only). Values come from defaults, a
``--params-file`` (config/exoter_slip_estimator.yaml) or ``-p name:=value`` overrides. From the
config folder the node reads only ``rover.yaml`` (geometry, masses), with
``use_correction`` ``slip_correction.yaml`` and with ``nd_source`` filter ``locomotion.yaml``
(the localization filter's figures): never the terrains or the soil parameters.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rclpy.node import Node

from exoter_core.config import (
    ConfigError,
    RoverConfig,
    config_folder,
    load_locomotion,
    load_rover_config,
)
from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
from exoter_core.onboard.estimation.slip_pipeline import ND_FILTER, ND_SOURCES
from exoter_core.onboard.localization.filter import LocalizationSettings
from exoter_core.onboard.localization.settings import localization_settings
from exoter_ros_common.parameters import BOOL, DOUBLE, STRING, declare

# name: (default, type, description, (lo, hi) for doubles or None)
PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float] | None]] = {
    "nd_window_s": (
        2.0,
        DOUBLE,
        "normal driving: length of the sliding window of Eq. 1 / Eq. 6 / the IMU slope (s); "
        "an estimate is valid once the window spans half of it",
        (0.1, 60.0),
    ),
    "settle_s": (
        2.0,
        DOUBLE,
        "after a change of the planner's active mode (and at start) the normal-driving window "
        "is emptied and takes no sample for this long (s)",
        (0.0, 600.0),
    ),
    "vo_timeout_s": (
        3.0,
        DOUBLE,
        "no visual-odometry update captured for this long (s): odometry stopped (the "
        "estimates that need it are invalid)",
        (0.1, 600.0),
    ),
    "max_vo_gap_s": (
        2.5,
        DOUBLE,
        "a longer gap (s) between two visual-odometry updates breaks a normal-driving window "
        "or a step",
        (0.01, 600.0),
    ),
    "nd_source": (
        "window",
        STRING,
        "normal-driving slip: 'window' (Eq. 1 between two visual-odometry updates at least "
        "nd_window_s apart, after settle_s) or 'filter' (the localization filter's slip over "
        "each interval between two updates, one estimate per update, no fixed window or "
        "settling)",
        None,
    ),
    "config_dir": (
        "",
        STRING,
        "project config folder (rover.yaml, slip_correction.yaml); '' = the default "
        "(EXOTER_CONFIG_DIR, source tree or share)",
        None,
    ),
    "use_correction": (
        True,
        BOOL,
        f"correct the step estimate (Eq. 20) by the line of its speed factor in "
        f"{CORRECTION_FILE}; false = publish the Eq. 20 value as the estimate",
        None,
    ),
}


@dataclass(frozen=True)
class EstimatorNodeSettings:
    nd_window_s: float
    settle_s: float
    vo_timeout_s: float
    max_vo_gap_s: float
    nd_source: str
    config_dir: str
    use_correction: bool


def declare_and_read(node: Node) -> EstimatorNodeSettings:
    """Declare every parameter on ``node`` and return the validated settings.

    Raises :class:`ConfigError` with a one-line message naming the parameter.
    """
    values: dict[str, Any] = {}
    for name, (default, ptype, description, value_range) in PARAMETERS.items():
        values[name] = declare(node, name, default, ptype, description, value_range)
    if values["nd_source"] not in ND_SOURCES:
        raise ConfigError(f"nd_source = {values['nd_source']!r} must be one of "
                          f"{list(ND_SOURCES)}")
    return EstimatorNodeSettings(**values)


def load_inputs(settings: EstimatorNodeSettings
                ) -> tuple[RoverConfig, SlipCorrection | None, LocalizationSettings | None]:
    """The rover configuration, (with ``use_correction``) the slip correction lines and
    (with ``nd_source`` filter) the localization filter's settings (locomotion.yaml's
    steering section)."""
    cdir = config_folder(settings.config_dir)
    rover = load_rover_config(cdir / "rover.yaml")
    correction = SlipCorrection.load(cdir / CORRECTION_FILE) if settings.use_correction else None
    localization = None
    if settings.nd_source == ND_FILTER:
        steering = load_locomotion(cdir / "locomotion.yaml").steering
        localization = localization_settings(rover, steering)
    return rover, correction, localization
