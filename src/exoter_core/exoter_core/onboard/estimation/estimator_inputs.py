"""The slip estimator's inputs: what it takes from one control tick (the gait state, the joint
states, the IMU) and the checks of their shape, shared by the pipeline
(:mod:`~exoter_core.onboard.estimation.slip_pipeline`), the node's conversions and the
in-process runs. Bad input is named, never an exception inside the pipeline."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

from exoter_core.config import LEGS
from exoter_core.onboard.planning.gait import MODES, SIDES, GaitState, StepRecord
from exoter_core.rover_model import wheel_joint
from exoter_core.sensors.readings import SensorReadings

WHEEL_JOINTS = tuple(wheel_joint(leg) for leg in LEGS)

_NAN = math.nan


class GaitStateError(ValueError):
    """A gait state the estimator cannot use (the message names the field)."""


@dataclass(frozen=True)
class GaitSample:
    """What the estimator takes from one gait state: the mode, the speed, the current step
    and when the last completed step ended."""

    active_mode: str
    body_speed: float  # commanded body speed, m/s
    step: StepRecord | None  # None outside wheel walking
    last_step_index: int | None = None
    last_step_end: float = _NAN


def check_gait_sample(sample: GaitSample) -> GaitSample:
    """``sample`` if the estimator can use it; :class:`GaitStateError` naming the field
    that is not (an unknown mode, a negative or non-finite speed, a step with a bad side or
    factor)."""
    if sample.active_mode not in MODES:
        raise GaitStateError(f"gait state active_mode = {sample.active_mode!r} is not one of "
                             f"{list(MODES)}")
    if not math.isfinite(sample.body_speed) or sample.body_speed < 0.0:
        raise GaitStateError(f"gait state body_speed_mps = {sample.body_speed} is not a "
                             "finite speed >= 0")
    step = sample.step
    if step is None:
        return sample
    for key, side in (("bracing_side", step.bracing_side), ("stepping_side", step.stepping_side)):
        if side not in SIDES:
            raise GaitStateError(f"gait state step.{key} = {side!r} is not one of "
                                 f"{sorted(SIDES)}")
    if step.bracing_side == step.stepping_side:
        raise GaitStateError(f"gait state: bracing and stepping side are both "
                             f"{step.bracing_side!r}")
    if not math.isfinite(step.factor) or step.factor <= 0.0:
        raise GaitStateError(f"gait state step.accel_factor = {step.factor} is not positive")
    return sample


def gait_sample_of_state(state: GaitState) -> GaitSample:
    """The estimator's view of the planner's state, in-process: the same values the node
    reads from an exoter_msgs/GaitState (the current step's end is not known yet: NaN)."""
    last = state.last_step
    return check_gait_sample(GaitSample(
        state.active_mode, state.body_speed,
        None if state.step is None else replace(state.step, end=_NAN),
        None if last is None else last.index, _NAN if last is None else last.end))


@dataclass(frozen=True)
class JointSample:
    """Joint angles (rad) and drive torques (N m) by name from one joint state message."""

    positions: dict[str, float]
    efforts: dict[str, float]
    problem: str = ""  # why the message is unusable as a whole ("" = its shape is fine)


def joint_sample(
    names: Sequence[str], positions: Sequence[float], efforts: Sequence[float]
) -> JointSample:
    """Check the shape of a joint state (one position per name, efforts for all or none, no
    name twice); which joints are needed and their finiteness is checked where they are used."""
    names = list(names)
    if len(positions) != len(names):
        return JointSample({}, {}, f"joint states: {len(names)} names but {len(positions)} "
                                   "positions")
    if len(efforts) not in (0, len(names)):
        return JointSample({}, {}, f"joint states: {len(names)} names but {len(efforts)} "
                                   "efforts")
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        return JointSample({}, {}, f"joint states name {twice} twice")
    return JointSample(
        dict(zip(names, (float(p) for p in positions), strict=True)),
        dict(zip(names, (float(e) for e in efforts), strict=True)) if efforts else {},
    )


@dataclass(frozen=True)
class TickInput:
    """Everything the estimator has for one stamp but visual odometry (IMU None when not
    received)."""

    t: float  # s, simulation time
    gait: GaitSample
    joints: JointSample
    specific_force: tuple[float, float, float] | None  # m/s^2 in base_link (accelerometer)
    angular_velocity: tuple[float, float, float] | None = None  # rad/s in base_link (gyro)
    # the accelerometer's stated white-noise variance per axis, (m/s^2)^2 (sensor_msgs/Imu
    # linear_acceleration_covariance[0]; 0: exact): the slope's uncertainty comes from it
    specific_force_variance: float = 0.0
    # the gyro's stated white-noise variance per axis, (rad/s)^2 (angular_velocity_covariance[0];
    # 0: exact): the localization filter's heading noise
    angular_velocity_variance: float = 0.0


def tick_input(readings: SensorReadings, state: GaitState) -> TickInput:
    """The pipeline's input for one control tick from the sensors' readings and the
    planner's state, as the node graph delivers it (the values of /joint_states, /imu and
    exoter_msgs/GaitState; visual odometry goes in separately, as it arrives)."""
    return TickInput(readings.t, gait_sample_of_state(state),
                     joint_sample(readings.joint_names, readings.joint_position.tolist(),
                                  readings.joint_effort.tolist()),
                     readings.specific_force, readings.angular_velocity,
                     readings.imu_linear_acceleration_variance,
                     readings.imu_angular_velocity_variance)


def _non_finite(table: Mapping[str, float], names: Sequence[str], what: str) -> list[str]:
    return [f"{n} {what}" for n in names if not math.isfinite(table[n])]


def wheel_problem(joints: JointSample) -> str:
    """Why this joint state cannot give the wheels' angles and torques ('' if it can)."""
    if joints.problem:
        return joints.problem
    missing = [n for n in WHEEL_JOINTS if n not in joints.positions]
    if missing:
        return f"joint states miss {missing}"
    if not joints.efforts:
        return "joint states carry no effort (wheel torques, Eq. 6)"
    bad = (_non_finite(joints.positions, WHEEL_JOINTS, "position")
           + _non_finite(joints.efforts, WHEEL_JOINTS, "effort"))
    if bad:
        return f"non-finite joint states: {', '.join(bad)}"
    return ""
