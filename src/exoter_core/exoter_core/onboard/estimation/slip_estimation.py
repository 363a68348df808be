"""Slip estimation from onboard signals (ROS-free core of exoter_slip_estimator).

Inputs are what onboard software has: joint angles from the encoders and drive torques from
the sensed motor currents (/joint_states), the body pose from visual odometry, the IMU's
specific force, and the planner's gait state. Never the simulation's terrain, soil
parameters or ground truth.

* Normal driving (:func:`estimate_normal_driving` over an :class:`NDWindow`): slip by Eq. 1
  (wheel odometry vs the visual odometry's body speed), slope from the IMU's specific force,
  rolling resistance by inverting Eq. 6 with that slope, each with its 1-sigma uncertainty.
* Wheel walking (:class:`AcceleratedStepTracker`, :func:`estimate_step`): each accelerated
  wheel-forward step (Section 3) gives a slip estimate by Eqs. 18-20 and a turning radius by
  Eqs. 21-22.

:mod:`exoter_core.onboard.estimation.slip_pipeline` feeds these from the sensor streams.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from exoter_core.config import RoverConfig
from exoter_core.geometry import Pose2D, yaw_of  # noqa: F401 - re-exported
from exoter_core.metrics import slip_ratio
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.planning.gait import SIDES, StepRecord
from exoter_core.rover_model import walking_joint, walking_joint_positions, wheel_joint

MIN_WHEEL_SPEED = 0.005  # m/s: below it Eq. 1 is not defined well enough


def slope_from_specific_force(fx: float, fz: float) -> float:
    """Slope (rad, uphill positive) from the IMU's specific force in base_link at steady speed.

    At rest or constant speed the accelerometer reads -g in the body frame: nose up by alpha
    gives f_x = g sin(alpha), f_z = g cos(alpha).
    """
    return math.atan2(fx, fz)


def rolling_resistance_eq6(torque: float, slope: float, wheel_accel: float,
                           rover: RoverConfig) -> float:
    """rho from Eq. 6 solved for it, per wheel:

    (J_w / r + m r / n) v_dot + rho (m / n) g cos(alpha) r + (m / n) g sin(alpha) r = tau.

    m is the whole rover's mass (m_b + 6 m_w), as in Table 4's normalisation F_N = g m / 6,
    and tau carries no (1 - sigma) factor: like the authors' Table 4 (rho = tau / (r F_N) on
    flat ground), slip costs speed here, not torque.
    """
    n = 6.0
    m, g, r = rover.total_mass, rover.gravity, rover.wheel_radius
    inertial = (rover.wheel_inertia / r + m * r / n) * wheel_accel
    weight = (m / n) * g * r
    return (torque - inertial - weight * math.sin(slope)) / (weight * math.cos(slope))


@dataclass(frozen=True)
class NormalDrivingEstimate:
    t: float
    sigma: float
    rho: float
    slope: float  # rad
    valid: bool
    reason: str = ""
    code: InvalidReason = InvalidReason.NONE  # why it is invalid, as a code
    sigma_std: float = math.nan  # 1-sigma of sigma from the odometry's relative covariance
    slope_std: float = math.nan  # rad, standard error of the mean accelerometer pitch
    rho_std: float = math.nan


@dataclass(frozen=True)
class NDWindow:
    """What Eq. 1, Eq. 6 and the slope take over one window of normal driving.

    ``t``, ``wheel_angle`` (mean over the wheels, rad), ``x``, ``y`` at each odometry update
    in the window (oldest first); ``torque`` (mean wheel torque, N m), ``fx``, ``fz``
    (specific force, m/s^2) and ``pitch_correction`` (rad, a detected accelerometer step) at
    every tick over the same span; ``position_variance``: the variance of the displacement
    between the first and the last update along it (m^2)."""

    t: list[float]
    wheel_angle: list[float]
    x: list[float]
    y: list[float]
    torque: list[float]
    fx: list[float]
    fz: list[float]
    pitch_correction: list[float]
    position_variance: float = 0.0
    force_variance: float = 0.0  # the accelerometer's stated white-noise variance per axis


def _mean(values: Sequence[float]) -> float:
    return sum(values) / len(values)


def _sem(values: Sequence[float]) -> float:
    """Standard error of the mean (0 for fewer than two values)."""
    n = len(values)
    if n < 2:
        return 0.0
    m = _mean(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1) / n)


def slope_std_of_mean(force_variance: float, n: int, fx: float, fz: float) -> float:
    """1-sigma (rad) of the slope from the mean of ``n`` specific-force samples whose white
    noise has ``force_variance`` per axis: d(atan2(fx, fz)) = (fz dfx - fx dfz) / |f|^2, so
    var = force_variance / (n |f|^2). The IMU's bias is not in it (no rover can tell it from
    a slope without a reference); the ideal IMU states no noise and gets 0."""
    norm2 = fx * fx + fz * fz
    if n <= 0 or norm2 <= 0.0:
        return math.nan
    return math.sqrt(max(force_variance, 0.0) / (n * norm2))


def estimate_normal_driving(rover: RoverConfig, w: NDWindow, window_s: float,
                            t: float) -> NormalDrivingEstimate:
    """Eq. 1 (wheel speed against the odometry's body speed), the slope from the mean
    specific force and Eq. 6 solved for rho, over one window; with 1-sigma uncertainties."""
    nan = math.nan
    if len(w.t) < 2:
        return NormalDrivingEstimate(t, nan, nan, nan, False, "too few samples",
                                     InvalidReason.WINDOW_FILLING)
    if not w.fx:
        return NormalDrivingEstimate(t, nan, nan, nan, False, "no IMU reading in the window",
                                     InvalidReason.IMU_MISSING)
    span = w.t[-1] - w.t[0]
    if span < 0.5 * window_s - 1e-9:
        return NormalDrivingEstimate(t, nan, nan, nan, False, "window not full yet",
                                     InvalidReason.WINDOW_FILLING)
    r = rover.wheel_radius
    v_d = r * (w.wheel_angle[-1] - w.wheel_angle[0]) / span
    v_r = math.hypot(w.x[-1] - w.x[0], w.y[-1] - w.y[0]) / span
    slope = slope_from_specific_force(sum(w.fx) / len(w.fx), sum(w.fz) / len(w.fz))
    if any(w.pitch_correction):
        slope -= _mean(w.pitch_correction)
    torque = sum(w.torque) / len(w.torque)
    n = len(w.t)
    half = n // 2
    if half >= 2:
        t1 = w.t[half] - w.t[0]
        t2 = w.t[-1] - w.t[half]
        v1 = r * (w.wheel_angle[half] - w.wheel_angle[0]) / t1
        v2 = r * (w.wheel_angle[-1] - w.wheel_angle[half]) / t2
        accel = (v2 - v1) / (0.5 * span)
    else:
        accel = 0.0
    rho = rolling_resistance_eq6(torque, slope, accel, rover)
    slope_std = slope_std_of_mean(w.force_variance, len(w.fx), sum(w.fx) / len(w.fx),
                                  sum(w.fz) / len(w.fz))
    weight = (rover.total_mass / 6.0) * rover.gravity * r
    rho_std = math.hypot(_sem(w.torque) / (weight * math.cos(slope)),
                         rolling_resistance_eq6(torque, slope + slope_std, accel, rover) - rho)
    if v_d < MIN_WHEEL_SPEED:
        return NormalDrivingEstimate(t, nan, rho, slope, False,
                                     f"wheels too slow ({v_d:.4f} m/s) for Eq. 1",
                                     InvalidReason.WHEELS_TOO_SLOW,
                                     slope_std=slope_std, rho_std=rho_std)
    sigma = slip_ratio(v_d, v_r)  # Eq. 1
    sigma_std = math.sqrt(max(w.position_variance, 0.0)) / (v_d * span)
    return NormalDrivingEstimate(t, sigma, rho, slope, True, sigma_std=sigma_std,
                                 slope_std=slope_std, rho_std=rho_std)


@dataclass(frozen=True)
class StepSnapshot:
    """What the estimator keeps of one instant: odometry pose and the joint angles."""

    t: float
    pose: Pose2D | None
    joints: dict[str, float]


@dataclass(frozen=True)
class StepSlipEstimate:
    t_start: float
    t_end: float
    step_index: int
    stepping_side: str
    factor: float
    sigma: float  # Eq. 20 (mean over the stepping legs)
    d_min: float  # Eq. 18, m (mean over the stepping legs)
    d_max: float  # Eq. 19
    d_w: float  # distance covered by the wheel (odometry + leg kinematics)
    turn_radius: float  # Eqs. 21-22 with this sigma, m (inf when not turning)
    turn_radius_measured: float  # odometry: arc length / heading change, m
    valid: bool
    reason: str = ""
    code: InvalidReason = InvalidReason.NONE  # why it is invalid, as a code


def turning_radius_eq21(speed: float, factor: float, sigma: float, half_track: float) -> float:
    """Eqs. 21-22 for a skid-steered body: the bracing side at x_dot_b1 = v (Eq. 12), the
    stepping side at x_dot_b2 = (theta_dot_w2 + theta_dot_a (1 - sigma)) r + l theta_dot_b2
    cos(theta_b2) = 2 v + 2 v (k - 1)(1 - sigma) - v. ICR at
    R = d_c (x_dot_b2 + x_dot_b1) / (x_dot_b2 - x_dot_b1) from the body centre."""
    x_b1 = speed
    x_b2 = 2 * speed + 2 * speed * (factor - 1) * (1 - sigma) - speed
    if x_b2 - x_b1 <= 1e-12:
        return math.inf
    return half_track * (x_b2 + x_b1) / (x_b2 - x_b1)


def estimate_step(rover: RoverConfig, start: StepSnapshot, end: StepSnapshot, step: StepRecord,
                  speed: float) -> StepSlipEstimate:
    """Eqs. 18-22 for one accelerated wheel-forward step from its start and end snapshots."""
    legs = SIDES[step.stepping_side]
    nan = math.nan

    def invalid(code: InvalidReason, reason: str) -> StepSlipEstimate:
        return StepSlipEstimate(start.t, end.t, step.index, step.stepping_side, step.factor,
                                nan, nan, nan, nan, nan, nan, False, reason, code)

    if start.pose is None or end.pose is None:
        return invalid(InvalidReason.VO_MISSING, "no visual odometry at the step's start or end")
    leg_l, r = rover.leg_length, rover.wheel_radius
    mounts = walking_joint_positions(rover)
    heading = (math.cos(start.pose.yaw), math.sin(start.pose.yaw))
    sig, dmins, dmaxs, dws = [], [], [], []
    for leg in legs:
        try:
            th0, th1 = start.joints[walking_joint(leg)], end.joints[walking_joint(leg)]
            w0, w1 = start.joints[wheel_joint(leg)], end.joints[wheel_joint(leg)]
        except KeyError as exc:
            return invalid(InvalidReason.JOINT_STATES, f"joint states miss {exc.args[0]}")
        # Eq. 18: the leg swings from theta(0) behind the joint to theta(t_wf) ahead of it
        # (the paper measures both angles as magnitudes on either side of the vertical)
        d_min = leg_l * (math.sin(th0) - math.sin(th1))
        d_max = d_min + (w1 - w0) * r  # Eq. 19
        j0, j1 = start.pose.point(*mounts[leg]), end.pose.point(*mounts[leg])
        joint_advance = (j1[0] - j0[0]) * heading[0] + (j1[1] - j0[1]) * heading[1]
        d_w = joint_advance + d_min  # odometry + leg kinematics: the wheel centre's advance
        if th1 == th0:
            return invalid(InvalidReason.ENCODER_FROZEN, f"walking-joint encoder of leg {leg} "
                           "frozen (no change over the step)")
        if d_max - d_min <= 1e-4:
            return invalid(InvalidReason.ENCODER_FROZEN, f"wheel {leg} did not roll during the "
                           "step (or its encoder is frozen)")
        sig.append((d_max - d_w) / (d_max - d_min))  # Eq. 20
        dmins.append(d_min)
        dmaxs.append(d_max)
        dws.append(d_w)
    sigma = sum(sig) / len(sig)
    if not math.isfinite(sigma):
        return invalid(InvalidReason.NON_FINITE, "non-finite joint or odometry values")
    dyaw = math.remainder(end.pose.yaw - start.pose.yaw, math.tau)
    arc = math.hypot(end.pose.x - start.pose.x, end.pose.y - start.pose.y)
    measured = arc / abs(dyaw) if abs(dyaw) > 1e-9 else math.inf
    radius = turning_radius_eq21(speed, step.factor, min(max(sigma, 0.0), 1.0), rover.wheel_y)
    return StepSlipEstimate(start.t, end.t, step.index, step.stepping_side, step.factor, sigma,
                            sum(dmins) / len(legs), sum(dmaxs) / len(legs), sum(dws) / len(legs),
                            radius, measured, True)


@dataclass(frozen=True)
class FinishedStep:
    """An accelerated full step that has ended: its joint snapshots at the first tick of the
    step and at the tick that ended it (poses not filled in: the odometry for those instants
    may come later), and why it cannot give an estimate ('' if it can)."""

    step: StepRecord
    start: StepSnapshot
    end: StepSnapshot
    speed: float  # planned body speed at its start, m/s
    reason: str = ""
    code: InvalidReason = InvalidReason.NONE  # why it cannot give an estimate, as a code


@dataclass
class AcceleratedStepTracker:
    """Turns a stream of (time, gait step, joint angles) into finished accelerated steps.

    A step is reported when an accelerated full step ends, with the reason it cannot be
    used when it was cut short (a stop or a mode change) or its start was not observed.
    """

    _step: StepRecord | None = None
    _start: StepSnapshot | None = None
    _speed: float = 0.0
    _interrupted: bool = False
    _partial: bool = False

    def update(self, t: float, step: StepRecord | None, joints: dict[str, float],
               planned_speed: float) -> FinishedStep | None:
        out = None
        current = self._step
        if current is not None and (step is None or step.index != current.index):
            out = self._finish(t, step, joints)
        if step is not None and step.accelerated and step.full and (
                current is None or step.index != current.index):
            self._step, self._start = step, StepSnapshot(t, None, dict(joints))
            self._speed, self._interrupted = planned_speed, step.interrupted
            # joined after the step began: its start was not observed
            self._partial = not math.isnan(step.start) and t > step.start + 1e-6
        elif self._step is not None and step is not None and step.index == self._step.index:
            self._interrupted = self._interrupted or step.interrupted
        return out

    def _finish(self, t: float, next_step: StepRecord | None,
                joints: dict[str, float]) -> FinishedStep:
        step, start = self._step, self._start
        assert step is not None and start is not None
        self._step = self._start = None
        reason, code = "", InvalidReason.STEP_INCOMPLETE
        if self._partial:
            reason = "the step's start was not observed"
        elif self._interrupted:
            reason = "the step was cut short by a stop"
        elif next_step is None:
            reason = "the step was cut short by a mode change"
        return FinishedStep(step, start, StepSnapshot(t, None, dict(joints)), self._speed,
                            reason, code if reason else InvalidReason.NONE)
