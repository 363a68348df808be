"""``config/locomotion.yaml``: the planned speed, the calibration protocol, wheel walking,
the planner, steering and the path follower."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from exoter_core.config.reading import ConfigError, Section, load_section

# k of an accelerated wheel-walking step (Section 3): the loader's bounds, also the node's
ACCELERATED_STEP_FACTOR_RANGE = (1.0, 10.0)


@dataclass(frozen=True)
class CalibrationConfig:
    run_duration: float
    measure_after: float
    sample_rate: float
    max_iterations: int
    sigma_tolerance: float
    rho_rel_tolerance: float
    shear_coeff_bounds: tuple[float, float]


@dataclass(frozen=True)
class WheelWalkingConfig:
    step_amplitude: float  # theta_s, rad
    accelerated_step_factor: float  # k
    accelerated_step_every: int  # n (0 = only on request)
    first_bracing_side: str  # "left" or "right"


@dataclass(frozen=True)
class PlannerConfig:
    control_rate: float
    joint_position_gain: float
    neutral_return_speed: float
    accel_limit_fraction: float
    body_accel: float
    max_body_speed: float


@dataclass(frozen=True)
class SteeringConfig:
    """Steering of the planner (exoter_core.onboard.planning.steering): rate limit, the wheels'
    wait, the heading hold."""

    max_steering_rate: float  # rad/s, the steering joints' commanded rate limit
    max_yaw_rate: float  # rad/s: commanded yaw rates beyond are rejected
    settle_threshold: float  # rad: wheels stopped while a steering joint is farther off
    heading_hold: bool  # hold the commanded heading from the onboard heading estimate
    heading_gain: float  # 1/s: yaw-rate correction per rad of heading error
    max_heading_correction: float  # rad/s: cap of that correction
    gyro_bias_std: float  # rad/s: the onboard pose estimate's gyro bias (data sheet)
    lateral_slip_std: float  # m/m: its allowance for side slip (dead reckoning sideways)
    # the pose the heading hold and the path follower steer on (POSE_SOURCES)
    pose_source: str = "onboard_pose"


# the onboard pose estimates the planner and the path follower can steer on: the gyro/VO fusion
# (exoter_core.onboard.planning.onboard_pose) or the localization filter
# (exoter_core.onboard.localization, odometry/filtered)
POSE_ONBOARD, POSE_FILTER = "onboard_pose", "filter"
POSE_SOURCES = (POSE_ONBOARD, POSE_FILTER)


@dataclass(frozen=True)
class PathFollowerConfig:
    """Pure pursuit on the course centreline (exoter_core.onboard.planning.path_following)."""

    lookahead: float  # m
    max_yaw_rate: float  # rad/s


@dataclass(frozen=True)
class LocomotionConfig:
    planned_body_speed: float
    calibration: CalibrationConfig
    wheel_walking: WheelWalkingConfig
    planner: PlannerConfig
    steering: SteeringConfig
    path_follower: PathFollowerConfig


def load_locomotion(path: Path) -> LocomotionConfig:
    """``locomotion.yaml``: each section read and checked by its own reader below."""
    top = load_section(path)
    top.check_no_unknown({"locomotion", "calibration", "wheel_walking", "planner", "steering",
                          "path_follower"})
    lo = top.section("locomotion")
    lo.check_no_unknown({"planned_body_speed_mps"})
    return LocomotionConfig(
        calibration=_calibration(top.section("calibration")),
        wheel_walking=_wheel_walking(top.section("wheel_walking")),
        planner=_planner(top.section("planner")),
        steering=_steering(top.section("steering")),
        path_follower=_path_follower(top.section("path_follower")),
        planned_body_speed=lo.number("planned_body_speed_mps", lo=0.001, hi=1.0),
    )


def _calibration(c: Section) -> CalibrationConfig:
    c.check_no_unknown(
        {
            "run_duration_s", "measure_after_s", "sample_rate_hz", "max_iterations",
            "sigma_tolerance", "rho_rel_tolerance", "shear_coeff_bounds",
        }
    )
    duration = c.number("run_duration_s", lo=1.0, hi=600.0)
    after = c.number("measure_after_s", lo=0.0)
    if after >= duration:
        raise ConfigError(f"{c.file}: calibration.measure_after_s must be < run_duration_s")
    bounds = c.numbers("shear_coeff_bounds", 2)
    if not 0.0 < bounds[0] < bounds[1]:
        raise ConfigError(f"{c.file}: calibration.shear_coeff_bounds must be 0 < low < high")
    return CalibrationConfig(
        run_duration=duration,
        measure_after=after,
        sample_rate=c.number("sample_rate_hz", lo=1.0, hi=1000.0),
        max_iterations=c.integer("max_iterations", lo=1, hi=50),
        sigma_tolerance=c.number("sigma_tolerance", lo=1e-5, hi=0.5),
        rho_rel_tolerance=c.number("rho_rel_tolerance", lo=1e-5, hi=0.5),
        shear_coeff_bounds=(bounds[0], bounds[1]),
    )


def _wheel_walking(ww: Section) -> WheelWalkingConfig:
    ww.check_no_unknown({"step_amplitude_deg", "accelerated_step_factor",
                         "accelerated_step_every", "first_bracing_side"})
    side = ww._raw("first_bracing_side")
    if side not in ("left", "right"):
        raise ConfigError(f"{ww.file}: 'wheel_walking.first_bracing_side' must be left or "
                          f"right, got {side!r}")
    return WheelWalkingConfig(
        step_amplitude=math.radians(ww.number("step_amplitude_deg", lo=1.0, hi=40.0)),
        accelerated_step_factor=ww.number("accelerated_step_factor",
                                          lo=ACCELERATED_STEP_FACTOR_RANGE[0],
                                          hi=ACCELERATED_STEP_FACTOR_RANGE[1]),
        accelerated_step_every=ww.integer("accelerated_step_every", lo=0),
        first_bracing_side=side,
    )


def _planner(pl: Section) -> PlannerConfig:
    pl.check_no_unknown({"control_rate_hz", "joint_position_gain_per_s",
                         "neutral_return_speed_radps", "accel_limit_fraction",
                         "body_accel_mps2", "max_body_speed_mps"})
    return PlannerConfig(
        control_rate=pl.number("control_rate_hz", lo=1.0, hi=1000.0),
        joint_position_gain=pl.number("joint_position_gain_per_s", lo=0.0, hi=100.0),
        neutral_return_speed=pl.number("neutral_return_speed_radps", lo=0.01, hi=10.0),
        accel_limit_fraction=pl.number("accel_limit_fraction", lo=0.01, hi=1.0),
        body_accel=pl.number("body_accel_mps2", lo=0.001, hi=10.0),
        max_body_speed=pl.number("max_body_speed_mps", lo=0.001, hi=2.0),
    )


def _steering(st: Section) -> SteeringConfig:
    st.check_no_unknown({"max_steering_rate_radps", "max_yaw_rate_radps",
                         "settle_threshold_rad", "heading_hold",
                         "heading_gain_per_s", "max_heading_correction_radps",
                         "gyro_bias_std_radps", "lateral_slip_std_per_m", "pose_source"})
    hold = st._raw("heading_hold")
    if not isinstance(hold, bool):
        raise ConfigError(f"{st.file}: 'steering.heading_hold' must be true or false, "
                          f"got {hold!r}")
    source = st._raw("pose_source") if "pose_source" in st.data else POSE_ONBOARD
    if source not in POSE_SOURCES:
        raise ConfigError(f"{st.file}: 'steering.pose_source' must be one of "
                          f"{list(POSE_SOURCES)}, got {source!r}")
    return SteeringConfig(
        max_steering_rate=st.number("max_steering_rate_radps", lo=0.01, hi=5.0),
        max_yaw_rate=st.number("max_yaw_rate_radps", lo=0.001, hi=5.0),
        settle_threshold=st.number("settle_threshold_rad", lo=0.001, hi=1.0),
        heading_hold=hold,
        heading_gain=st.number("heading_gain_per_s", lo=0.0, hi=20.0),
        max_heading_correction=st.number("max_heading_correction_radps", lo=0.0, hi=2.0),
        gyro_bias_std=st.number("gyro_bias_std_radps", lo=0.0, hi=1.0),
        lateral_slip_std=st.number("lateral_slip_std_per_m", lo=0.0, hi=1.0),
        pose_source=source,
    )


def _path_follower(pf: Section) -> PathFollowerConfig:
    pf.check_no_unknown({"lookahead_m", "max_yaw_rate_radps"})
    return PathFollowerConfig(
        lookahead=pf.number("lookahead_m", lo=0.05, hi=10.0),
        max_yaw_rate=pf.number("max_yaw_rate_radps", lo=0.001, hi=2.0),
    )
