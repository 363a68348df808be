"""The planner node's ROS parameters: declaration (with descriptors) and validation.

All parameters are read once at start-up (read-only). Values come from defaults, a
``--params-file`` (config/exoter_planner.yaml) or ``-p name:=value`` overrides. The defaults of
the locomotion values are those of config/locomotion.yaml in ``config_dir``; a parameter
overrides them in a copy of the project configuration (:func:`planner_config`), the files and
the core stay untouched.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from rclpy.node import Node

from exoter_core.config import (
    ACCELERATED_STEP_FACTOR_RANGE,
    POSE_ONBOARD,
    POSE_SOURCES,
    ConfigError,
    ProjectConfig,
    load_project_config,
    with_accelerated_steps,
    with_heading_hold,
    with_pose_source,
)
from exoter_core.onboard.planning.gait import MODES, NORMAL_DRIVING
from exoter_ros_common.parameters import BOOL, DOUBLE, INTEGER, STRING, declare

DESCRIPTIONS: dict[str, tuple[int, str]] = {
    "config_dir": (
        STRING,
        "project config folder; '' = the default (EXOTER_CONFIG_DIR, source tree or share)",
    ),
    "planned_speed_mps": (
        DOUBLE,
        "planned body speed at start-up (m/s), in [0, planner.max_body_speed_mps]; "
        "default locomotion.planned_body_speed_mps; /cmd_vel linear.x changes it at run time",
    ),
    "accelerated_step_every": (
        INTEGER,
        "every n-th full wheel-walking step is accelerated; 0 = only on request "
        "(/exoter_planner/request_accelerated_step); default wheel_walking.accelerated_step_every",
    ),
    "accelerated_step_factor": (
        DOUBLE,
        "k: an accelerated step runs the stepping wheels at k x their planned rate, "
        f"k in [{ACCELERATED_STEP_FACTOR_RANGE[0]}, {ACCELERATED_STEP_FACTOR_RANGE[1]}]; "
        "default wheel_walking.accelerated_step_factor",
    ),
    "initial_mode": (STRING, f"locomotion mode at start-up, one of {list(MODES)}"),
    "heading_hold": (
        BOOL,
        "hold the commanded heading from the onboard heading estimate (gyro and visual "
        "odometry); default steering.heading_hold",
    ),
    "enable_stamped_cmd_vel": (
        BOOL,
        "take /cmd_vel as geometry_msgs/TwistStamped, each applied at the tick it is stamped "
        "with (nav2's enable_stamped_cmd_vel); false: plain Twist, applied when it arrives "
        "(a user typing commands by hand)",
    ),
    "wait_for_cmd_vel": (
        BOOL,
        "the answer to /joint_states stamped t waits for the /cmd_vel stamped t (a per-tick "
        "commander in lockstep: the path follower); needs enable_stamped_cmd_vel",
    ),
    "wait_for_mode_command": (
        BOOL,
        "take the mode and the accelerated-step requests from exoter_mode_selector/command "
        "(the selector in lockstep) at the tick after the one it answers, and wait for it: "
        "the answer to a state waits for the selector's answer to the state before",
    ),
    "pose_source": (
        STRING,
        f"the pose the heading hold steers on, one of {list(POSE_SOURCES)}: the onboard pose "
        "(gyro and VO) or the localization filter (the estimate odometry/filtered publishes, "
        "run in this node on the same inputs); default steering.pose_source",
    ),
}


@dataclass(frozen=True)
class PlannerNodeSettings:
    config_dir: str
    planned_speed_mps: float
    accelerated_step_every: int
    accelerated_step_factor: float
    initial_mode: str
    heading_hold: bool
    pose_source: str = POSE_ONBOARD
    enable_stamped_cmd_vel: bool = True
    wait_for_cmd_vel: bool = False
    wait_for_mode_command: bool = False


def _declare(node: Node, name: str, default: Any) -> Any:
    ptype, description = DESCRIPTIONS[name]
    return declare(node, name, default, ptype, description)


def declare_and_read(node: Node) -> tuple[PlannerNodeSettings, ProjectConfig]:
    """Declare every parameter on ``node``; the validated settings and the planner's config.

    Raises :class:`ConfigError` with a one-line message naming the parameter.
    """
    config_dir = _declare(node, "config_dir", "")
    project = load_project_config(config_dir or None)
    loc = project.locomotion
    speed = _declare(node, "planned_speed_mps", loc.planned_body_speed)
    every = _declare(node, "accelerated_step_every", loc.wheel_walking.accelerated_step_every)
    factor = _declare(node, "accelerated_step_factor",
                      loc.wheel_walking.accelerated_step_factor)
    mode = _declare(node, "initial_mode", NORMAL_DRIVING)
    hold = _declare(node, "heading_hold", loc.steering.heading_hold)
    source = _declare(node, "pose_source", loc.steering.pose_source)
    stamped = _declare(node, "enable_stamped_cmd_vel", True)
    wait = _declare(node, "wait_for_cmd_vel", False)
    wait_mode = _declare(node, "wait_for_mode_command", False)
    settings = PlannerNodeSettings(config_dir, speed, every, factor, mode, hold, source,
                                   stamped, wait, wait_mode)
    validate(settings, project)
    return settings, planner_config(project, settings)


def validate(settings: PlannerNodeSettings, project: ProjectConfig) -> None:
    """Range checks with the core's limits; ConfigError naming the parameter."""
    limit = project.locomotion.planner.max_body_speed
    if not 0.0 <= settings.planned_speed_mps <= limit:
        raise ConfigError(
            f"parameter 'planned_speed_mps' = {settings.planned_speed_mps} is outside "
            f"[0.0, {limit}] (planner.max_body_speed_mps in config/locomotion.yaml)"
        )
    if settings.accelerated_step_every < 0:
        raise ConfigError(
            f"parameter 'accelerated_step_every' = {settings.accelerated_step_every} "
            "must be >= 0 (0 = only on request)"
        )
    lo, hi = ACCELERATED_STEP_FACTOR_RANGE
    if not lo <= settings.accelerated_step_factor <= hi:
        raise ConfigError(
            f"parameter 'accelerated_step_factor' = {settings.accelerated_step_factor} "
            f"is outside [{lo}, {hi}]"
        )
    if settings.wait_for_cmd_vel and not settings.enable_stamped_cmd_vel:
        raise ConfigError("parameter 'wait_for_cmd_vel' = true needs enable_stamped_cmd_vel "
                          "(a plain Twist has no tick to wait for)")
    if settings.pose_source not in POSE_SOURCES:
        raise ConfigError(
            f"parameter 'pose_source' = {settings.pose_source!r} is not a pose source; "
            f"known: {list(POSE_SOURCES)}"
        )
    if settings.initial_mode not in MODES:
        raise ConfigError(
            f"parameter 'initial_mode' = {settings.initial_mode!r} is not a locomotion mode; "
            f"known: {list(MODES)}"
        )


def planner_config(project: ProjectConfig, settings: PlannerNodeSettings) -> ProjectConfig:
    """``project`` with the parameters' locomotion values (a modified copy)."""
    steps = with_pose_source(with_heading_hold(
        with_accelerated_steps(project, settings.accelerated_step_factor,
                               settings.accelerated_step_every), settings.heading_hold),
        settings.pose_source)
    return replace(steps, locomotion=replace(steps.locomotion,
                                             planned_body_speed=settings.planned_speed_mps))
