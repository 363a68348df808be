"""The slip estimator's logic without ROS: one synchronized tick in, estimates out.

:class:`EstimatorPipeline` takes one :class:`TickInput` per control period (the joint
states, the odometry pose, the IMU's specific force and the planner's gait state of one
stamp) and feeds the cores of :mod:`exoter_core.slip_estimation`:

* in normal driving, :class:`~exoter_core.slip_estimation.NormalDrivingEstimator` (Eq. 1,
  Eq. 6 inverted, IMU slope): one estimate per tick. On every change of the planner's active
  mode (and at start) the window is emptied and no sample enters it for ``settle_s``, so the
  window holds only steady driving;
* in wheel walking, :class:`~exoter_core.slip_estimation.AcceleratedStepTracker`
  (Eqs. 18-20): one estimate per finished accelerated step, corrected to the normal-driving
  slip by the line of its speed factor (:mod:`exoter_core.slip_correction`), with the turning
  radius of Eqs. 21-22 from the corrected slip.

Bad input gives an invalid estimate with the reason, never an exception: a joint state of the
wrong shape or with non-finite wheel values, a non-finite pose or specific force (treated as
missing, so the cores see an odometry gap), an accelerated step whose first tick (its
``step_start``) or whose end (the gait state's ``last_step_end``) was not among the ticks. The
same class runs in-process (tests) and in the node, so the DDS graph and an in-process run can
be compared number for number.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from exoter_core.config import LEGS, RoverConfig
from exoter_core.gait import MODES, NORMAL_DRIVING, SIDES, WHEEL_WALKING, GaitState, StepRecord
from exoter_core.rover_model import wheel_joint
from exoter_core.slip_correction import SlipCorrection
from exoter_core.slip_estimation import (
    AcceleratedStepTracker,
    NormalDrivingEstimator,
    Pose2D,
    StepSlipEstimate,
    slope_from_specific_force,
    turning_radius_eq21,
)

SOURCE_ND = "normal_driving"
SOURCE_WW = "wheel_walking_step"
SOURCE_MODES = {SOURCE_ND: NORMAL_DRIVING, SOURCE_WW: WHEEL_WALKING}  # the mode of a source
WHEEL_JOINTS = tuple(wheel_joint(leg) for leg in LEGS)
STEP_TIME_TOLERANCE_S = 1e-6  # a tick "is" a step's start / end within this (stamps: 1 ns)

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
    """Everything the estimator has for one stamp (odometry / IMU None when not received)."""

    t: float  # s, simulation time
    gait: GaitSample
    joints: JointSample
    pose: Pose2D | None
    specific_force: tuple[float, float, float] | None  # m/s^2 in base_link


@dataclass(frozen=True)
class SlipEstimate:
    """One published estimate (NaN where a value is not available, None where it does not
    apply to the source). ``t`` is the sample's stamp (ND) or the step's end (WW)."""

    t: float
    source: str  # SOURCE_ND | SOURCE_WW
    valid: bool
    reason: str  # "" when valid
    sigma: float  # ND: Eq. 1; WW: the corrected step estimate
    rho: float = _NAN  # ND: Eq. 6 inverted
    slope_deg: float = _NAN  # IMU: mean over the window (ND) or the step (WW)
    sigma_eq20: float = _NAN  # WW: Eq. 20 before the correction
    turn_radius_m: float = _NAN  # WW: Eqs. 21-22 with the corrected sigma
    turn_radius_measured_m: float = _NAN  # WW: odometry arc / heading change over the step
    speed_factor: float = _NAN  # WW: k of the step
    step_index: int | None = None
    stepping_side: str = ""
    step_start: float = _NAN
    step_end: float = _NAN
    d_min: float = _NAN  # Eq. 18, m
    d_max: float = _NAN  # Eq. 19, m
    d_w: float = _NAN  # m
    corrected: bool | None = None  # WW: sigma went through the correction line (None in ND)
    note: str = ""  # remark on a valid estimate (e.g. "uncorrected")
    # invalid as part of normal operation (settling after start or a mode change, the window
    # filling), not a fault: the node does not warn about it
    routine: bool = False


def _finite(values: Sequence[float]) -> bool:
    return all(math.isfinite(v) for v in values)


def _non_finite(table: Mapping[str, float], names: Sequence[str], what: str) -> list[str]:
    return [f"{n} {what}" for n in names if not math.isfinite(table[n])]


@dataclass
class EstimatorPipeline:
    """Slip estimates from synchronized ticks (see the module docstring).

    ``correction`` None: no correction (``use_correction`` false), the step estimate is the
    Eq. 20 value itself.
    """

    rover: RoverConfig
    nd_window_s: float = 2.0
    settle_s: float = 2.0
    correction: SlipCorrection | None = None
    _nd: NormalDrivingEstimator = field(init=False)
    _tracker: AcceleratedStepTracker = field(init=False)
    _mode: str | None = field(init=False, default=None)
    _settle_until: float = field(init=False, default=-math.inf)
    _step_speed: dict[int, float] = field(init=False, default_factory=dict)
    _step_force: dict[int, list[float]] = field(init=False, default_factory=dict)
    _step_first_t: dict[int, float] = field(init=False, default_factory=dict)
    _unobserved: dict[int, tuple[StepRecord, float]] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """Forget everything (a restarted simulation)."""
        self._nd = NormalDrivingEstimator(self.rover, self.nd_window_s)
        self._tracker = AcceleratedStepTracker(self.rover)
        self._mode = None
        self._settle_until = -math.inf
        for table in (self._step_speed, self._step_force, self._step_first_t, self._unobserved):
            table.clear()

    def update(self, tick: TickInput) -> list[SlipEstimate]:
        """The estimates due at this tick: a finished step's (WW), then the ND one (ND)."""
        pose = tick.pose
        if pose is not None and not _finite((pose.x, pose.y, pose.yaw)):
            pose = None  # as if not received: the cores see an odometry gap
        force = tick.specific_force
        if force is not None and not _finite(force):
            force = None
        out: list[SlipEstimate] = []
        step = tracked = tick.gait.step
        if step is not None:
            first = self._step_first_t.setdefault(step.index, tick.t)
            self._step_speed.setdefault(step.index, tick.gait.body_speed)
            if force is not None:
                acc = self._step_force.setdefault(step.index, [0.0, 0.0, 0])
                acc[0] += force[0]
                acc[1] += force[2]
                acc[2] += 1
            if (step.accelerated and step.full and math.isfinite(step.start)
                    and first > step.start + STEP_TIME_TOLERANCE_S):
                # Its first ticks were not seen (the node started, or ticks were dropped, in
                # the middle of it): Eqs. 18-20 over a part of a step would be wrong.
                tracked = replace(step, accelerated=False)  # the tracker leaves it alone
                self._unobserved.setdefault(step.index, (step, first))
        for index in [i for i in self._unobserved if step is None or i != step.index]:
            missed, first = self._unobserved.pop(index)
            out.append(SlipEstimate(
                tick.t, SOURCE_WW, False,
                f"the step's start at {missed.start:.3f} s was not observed (first tick at "
                f"{first:.3f} s)", _NAN, speed_factor=missed.factor, step_index=missed.index,
                stepping_side=missed.stepping_side, step_start=missed.start, step_end=tick.t,
                corrected=False))
        est = self._tracker.update(tick.t, tracked, tick.joints.positions, pose,
                                   tick.gait.body_speed)
        if est is not None:
            out.append(self._step_estimate(self._check_end(est, tick.gait)))
        self._forget_old_steps(step)

        mode = tick.gait.active_mode
        if mode != self._mode:
            self._mode = mode
            self._nd.reset()
            self._settle_until = tick.t + self.settle_s
        if mode == NORMAL_DRIVING:
            out.append(self._nd_estimate(tick, pose, force))
        return out

    # -- normal driving ---------------------------------------------------------------------
    def _nd_estimate(self, tick: TickInput, pose: Pose2D | None,
                     force: tuple[float, float, float] | None) -> SlipEstimate:
        def invalid(reason: str, routine: bool = False) -> SlipEstimate:
            return SlipEstimate(tick.t, SOURCE_ND, False, reason, _NAN, routine=routine)

        joints = tick.joints
        if joints.problem:
            return invalid(joints.problem)
        missing = [n for n in WHEEL_JOINTS if n not in joints.positions]
        if missing:
            return invalid(f"joint states miss {missing}")
        if not joints.efforts:
            return invalid("joint states carry no effort (wheel torques, Eq. 6)")
        bad = (_non_finite(joints.positions, WHEEL_JOINTS, "position")
               + _non_finite(joints.efforts, WHEEL_JOINTS, "effort"))
        if bad:
            return invalid(f"non-finite joint states: {', '.join(bad)}")
        if tick.t < self._settle_until - 1e-9:
            left = self._settle_until - tick.t
            return invalid(f"settling after the switch to {SOURCE_ND} ({left:.2f} s left)",
                           routine=True)
        self._nd.add(tick.t, [joints.positions[n] for n in WHEEL_JOINTS],
                     [joints.efforts[n] for n in WHEEL_JOINTS], pose, force)
        est = self._nd.estimate(tick.t)
        return SlipEstimate(tick.t, SOURCE_ND, est.valid, est.reason, est.sigma, rho=est.rho,
                            slope_deg=math.degrees(est.slope), routine=est.routine)

    # -- wheel walking ----------------------------------------------------------------------
    @staticmethod
    def _check_end(est: StepSlipEstimate, gait: GaitSample) -> StepSlipEstimate:
        """``est`` made invalid unless the tick that ended it is the planner's end of that step
        (a dropped tick at the boundary would stretch the step into the next one)."""
        if not est.valid:
            return est
        if gait.last_step_index == est.step_index and (
                est.t_end <= gait.last_step_end + STEP_TIME_TOLERANCE_S):
            return est
        if gait.last_step_index == est.step_index:
            reason = (f"the step's end at {gait.last_step_end:.3f} s was not observed (next "
                      f"tick at {est.t_end:.3f} s)")
        else:
            reason = (f"the step's end was not observed (the planner's last completed step is "
                      f"{gait.last_step_index}, not {est.step_index})")
        return replace(est, sigma=_NAN, turn_radius=_NAN, valid=False, reason=reason)

    def _step_estimate(self, est: StepSlipEstimate) -> SlipEstimate:
        force = self._step_force.get(est.step_index)
        slope_deg = (math.degrees(slope_from_specific_force(force[0] / force[2],
                                                            force[1] / force[2]))
                     if force and force[2] else _NAN)
        common = {
            "t": est.t_end, "source": SOURCE_WW, "slope_deg": slope_deg, "sigma_eq20": est.sigma,
            "turn_radius_measured_m": est.turn_radius_measured, "speed_factor": est.factor,
            "step_index": est.step_index, "stepping_side": est.stepping_side,
            "step_start": est.t_start, "step_end": est.t_end, "d_min": est.d_min,
            "d_max": est.d_max, "d_w": est.d_w,
        }
        if not est.valid:
            return SlipEstimate(valid=False, reason=est.reason, sigma=_NAN, corrected=False,
                                **common)
        if self.correction is None:
            sigma, corrected, note = est.sigma, False, "Eq. 20, uncorrected (use_correction false)"
        else:
            line = self.correction.for_factor(est.factor)
            if line is None:
                return SlipEstimate(
                    valid=False, sigma=_NAN, corrected=False,
                    reason=(f"{self.correction.no_line_for(est.factor)}: only the Eq. 20 value "
                            "(sigma_eq20) is given"),
                    **common)
            sigma, corrected, note = line.apply(est.sigma), True, ""
        speed = self._step_speed.get(est.step_index, _NAN)
        radius = turning_radius_eq21(speed, est.factor, min(max(sigma, 0.0), 1.0),
                                     self.rover.wheel_y)
        return SlipEstimate(valid=True, reason="", sigma=sigma, turn_radius_m=radius,
                            corrected=corrected, note=note, **common)

    def _forget_old_steps(self, step: StepRecord | None) -> None:
        # A finished step's estimate comes at the first tick of the next step: keep the
        # current and the previous step only.
        keep_from = step.index - 1 if step is not None else math.inf
        for table in (self._step_speed, self._step_force, self._step_first_t):
            for index in [i for i in table if i < keep_from]:
                del table[index]
