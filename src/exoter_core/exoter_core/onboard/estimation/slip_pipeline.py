"""The slip estimator's logic without ROS: sensor streams in, estimates out.

:class:`EstimatorPipeline` takes one
:class:`~exoter_core.onboard.estimation.estimator_inputs.TickInput` per control period (its
input types and their checks are :mod:`~exoter_core.onboard.estimation.estimator_inputs`, its
output :mod:`~exoter_core.onboard.estimation.slip_estimate`; the encoders'
joint states with the torques from the sensed currents, the IMU and the planner's gait state
of one stamp) and, separately and as they arrive, the visual-odometry updates
(:meth:`EstimatorPipeline.add_visual_odometry`; stamped with their capture time, late by the
VO's latency, about 1 Hz). It keeps the ticks for ``history_s`` and the updates by capture
time (:class:`~exoter_core.onboard.estimation.vo_history.VoHistory`), and feeds the cores of
:mod:`exoter_core.onboard.estimation.slip_estimation`:

* in normal driving, one estimate per odometry update, stamped with its capture time: Eq. 1
  between the update at least ``nd_window_s`` older and this one (the wheel angles read at the
  same two capture stamps), the slope and Eq. 6 inverted over every tick between them. On
  every change of the planner's active mode (and at start) the window is emptied and nothing
  enters it for ``settle_s``, so it holds only steady driving. With ``nd_source = "filter"``
  instead: one estimate per update from the localization filter the pipeline then runs
  (:mod:`~exoter_core.onboard.estimation.nd_from_filter`), the slip over the interval since
  the previous update, valid from the first update in the mode on, its timeout following
  the odometry's period;
* in wheel walking, one estimate per finished accelerated step (Eqs. 18-20), once odometry
  covers its end: the poses at the step's first and last tick are the updates captured then or
  interpolated between the two around them; corrected to the normal-driving slip by the line
  of its speed factor (:mod:`exoter_core.onboard.estimation.slip_correction`), with the turning
  radius of Eqs. 21-22 from the corrected slip.

Each estimate carries its 1-sigma uncertainty: the slip's from the odometry's relative
covariance between the two poses it uses, the slope's and rho's from the spread of the ticks.

Bad input and faults give an invalid estimate with the reason, never an exception: a joint
state of the wrong shape or with non-finite wheel values (a current-sensor dropout gives NaN
torques), a frozen wheel encoder (no count over the window while the others turn), odometry
that stops (``vo_timeout_s``) or leaves a gap (``max_vo_gap_s``), an IMU whose accelerometer
pitch disagrees with its gyro (:mod:`exoter_core.onboard.estimation.imu_consistency`; a detected
accelerometer step is then corrected and said so), an accelerated step whose first tick (its
``step_start``) or whose end (the gait state's ``last_step_end``) was not among the ticks.

With the ``ideal`` sensor profile (odometry every tick, no latency) this gives the estimates
of the former per-tick pipeline number for number. The same class runs in-process (tests,
campaigns, the traverse) and in the node, so the DDS graph and an in-process run can be
compared number for number.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from exoter_core.config import RoverConfig
from exoter_core.onboard.estimation.estimator_inputs import (
    WHEEL_JOINTS,
    GaitSample,
    TickInput,
    wheel_problem,
)
from exoter_core.onboard.estimation.imu_consistency import ImuConsistencyMonitor
from exoter_core.onboard.estimation.nd_from_filter import filter_nd_estimate, vo_timeout
from exoter_core.onboard.estimation.slip_correction import SlipCorrection
from exoter_core.onboard.estimation.slip_estimate import (
    SOURCE_ND,
    SOURCE_WW,
    InvalidReason,
    SlipEstimate,
)
from exoter_core.onboard.estimation.slip_estimation import (
    AcceleratedStepTracker,
    FinishedStep,
    NDWindow,
    estimate_normal_driving,
    estimate_step,
    slope_from_specific_force,
    slope_std_of_mean,
    turning_radius_eq21,
)
from exoter_core.onboard.estimation.vo_history import PoseEstimate, VoHistory, relative_variance
from exoter_core.onboard.localization.feed import FilterFeed
from exoter_core.onboard.localization.filter import LocalizationFilter, LocalizationSettings
from exoter_core.onboard.planning.gait import (
    NORMAL_DRIVING,
    SIDES,
    StepRecord,
)
from exoter_core.rover_model import walking_joint_positions
from exoter_core.sensors.readings import VoSample

STEP_TIME_TOLERANCE_S = 1e-6  # a tick "is" a step's start / end within this (stamps: 1 ns)
ND_WINDOW, ND_FILTER = "window", "filter"  # the normal-driving slip's sources (nd_source)
ND_SOURCES = (ND_WINDOW, ND_FILTER)

_NAN = math.nan


def _finite(values: Sequence[float]) -> bool:
    return all(math.isfinite(v) for v in values)


@dataclass(frozen=True)
class _Tick:
    """What the estimator keeps of one tick."""

    t: float
    mode: str
    nd_ok: bool  # usable for normal driving: in ND, settled, wheel values fine
    problem: str  # why the wheel values are unusable ('' if fine)
    wheels: tuple[float, ...]  # wheel angles, rad (empty with a problem)
    wheel_angle: float  # their mean
    torque: float  # mean wheel torque, N m
    force: tuple[float, float, float] | None
    imu_suspect: bool
    force_variance: float = 0.0
    gyro_yaw: float | None = None  # integral of the gyro's yaw rate since it began, rad
    gyro_segment: int = 0  # which integral: a gap in the gyro starts a new one


@dataclass(frozen=True)
class _NDPoint:
    """An odometry update accepted into the normal-driving window."""

    vo: VoSample
    tick: _Tick


@dataclass
class _StepImu:
    """The IMU over one step: specific-force sums, pitches, whether it was suspect."""

    fx: float = 0.0
    fz: float = 0.0
    n: int = 0
    variance: float = 0.0  # sum of the stated specific-force variances
    suspect: bool = False


@dataclass(frozen=True)
class _PendingStep:
    """A finished step waiting for the odometry of its end."""

    finished: FinishedStep
    end_reason: str  # the tick that ended it was not the planner's end ('' if it was)
    speed: float
    imu: _StepImu


@dataclass
class EstimatorPipeline:
    """Slip estimates from synchronized ticks and visual odometry (see the module docstring).

    ``correction`` None: no correction (``use_correction`` false), the step estimate is the
    Eq. 20 value itself.
    """

    rover: RoverConfig
    nd_window_s: float = 2.0
    settle_s: float = 2.0
    correction: SlipCorrection | None = None
    vo_timeout_s: float = 3.0  # no odometry update captured for this long: odometry stopped
    max_vo_gap_s: float = 2.5  # a longer gap between two updates breaks a window or a step
    history_s: float = 30.0  # ticks kept (odometry comes late; a step waits for it)
    # "window": ND slip by Eq. 1 over a window between two odometry updates (one estimate
    # per update); "filter": from the localization filter's slip state at every tick
    # (:mod:`~exoter_core.onboard.estimation.nd_from_filter`)
    nd_source: str = ND_WINDOW
    # the localization filter's figures (localization_settings(config)); "filter" needs them
    localization: LocalizationSettings | None = None
    filter: LocalizationFilter | None = field(init=False, default=None)  # in "filter" mode
    _filter_odometry: FilterFeed = field(init=False)
    _tracker: AcceleratedStepTracker = field(init=False)
    _vo: VoHistory = field(init=False)
    _imu: ImuConsistencyMonitor = field(init=False)
    _mode: str | None = field(init=False, default=None)
    _mode_since: float = field(init=False, default=-math.inf)
    _settle_until: float = field(init=False, default=-math.inf)
    _ticks: list[_Tick] = field(init=False, default_factory=list)
    _tick_t: list[float] = field(init=False, default_factory=list)
    _vo_queue: list[VoSample] = field(init=False, default_factory=list)
    _nd_points: list[_NDPoint] = field(init=False, default_factory=list)
    _pending: list[_PendingStep] = field(init=False, default_factory=list)
    _step_speed: dict[int, float] = field(init=False, default_factory=dict)
    _step_imu: dict[int, _StepImu] = field(init=False, default_factory=dict)
    _step_first_t: dict[int, float] = field(init=False, default_factory=dict)
    _unobserved: dict[int, tuple[StepRecord, float]] = field(init=False, default_factory=dict)

    def __post_init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        """Forget everything (a restarted simulation)."""
        if self.nd_source not in ND_SOURCES:
            raise ValueError(f"nd_source = {self.nd_source!r} must be one of {list(ND_SOURCES)}")
        if self.nd_source == ND_FILTER and self.localization is None:
            raise ValueError("nd_source = 'filter' needs the localization filter's settings "
                             "(localization_settings(config))")
        self.filter = (LocalizationFilter(self.localization)
                       if self.nd_source == ND_FILTER and self.localization is not None
                       else None)
        self._filter_odometry = FilterFeed()
        self._tracker = AcceleratedStepTracker()
        self._vo = VoHistory(keep_s=self.history_s)
        self._imu = ImuConsistencyMonitor()
        self._mode = None
        self._mode_since = self._settle_until = -math.inf
        for table in (self._step_speed, self._step_imu, self._step_first_t, self._unobserved):
            table.clear()
        for seq in (self._ticks, self._tick_t, self._vo_queue, self._nd_points, self._pending):
            seq.clear()

    # -- inputs -----------------------------------------------------------------------------
    def add_visual_odometry(self, sample: VoSample) -> None:
        """An odometry update as it arrives; it is used at the first tick at or after its
        capture time (a non-finite one is dropped: the cores see a gap)."""
        if not _finite((sample.x, sample.y, sample.yaw, *sample.covariance)):
            return
        self._vo_queue.append(sample)

    def update(self, tick: TickInput) -> list[SlipEstimate]:
        """The estimates due at this tick: unobserved steps, steps whose odometry is now
        complete (WW), the odometry updates captured by now (ND), an odometry outage."""
        force = tick.specific_force
        if force is not None and not _finite(force):
            force = None
        gyro = tick.angular_velocity
        if gyro is not None and not _finite(gyro):
            gyro = None
        out: list[SlipEstimate] = []
        self._imu.add(tick.t, force, gyro)
        step = tracked = tick.gait.step
        if step is not None:
            first = self._step_first_t.setdefault(step.index, tick.t)
            self._step_speed.setdefault(step.index, tick.gait.body_speed)
            imu = self._step_imu.setdefault(step.index, _StepImu())
            if force is not None:
                imu.fx += force[0]
                imu.fz += force[2]
                imu.n += 1
                if math.isfinite(tick.specific_force_variance):
                    imu.variance += tick.specific_force_variance
            imu.suspect = imu.suspect or self._imu.suspect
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
                corrected=False, reason_code=InvalidReason.STEP_INCOMPLETE))
        finished = self._tracker.update(tick.t, tracked, tick.joints.positions,
                                        tick.gait.body_speed)
        if finished is not None:
            index = finished.step.index
            self._pending.append(_PendingStep(
                finished, self._end_reason(finished, tick.gait),
                self._step_speed.get(index, _NAN), self._step_imu.get(index, _StepImu())))
        self._forget_old_steps(step)

        mode = tick.gait.active_mode
        if mode != self._mode:
            self._mode, self._mode_since = mode, tick.t
            self._nd_points.clear()
            self._settle_until = tick.t + self.settle_s
        self._record(tick, force)
        if self.filter is not None:
            self._filter_odometry.predict(self.filter, tick, force, gyro,
                                          self.rover.wheel_radius)

        nd: list[SlipEstimate] = []
        ready = [s for s in self._vo_queue if s.t_capture <= tick.t + STEP_TIME_TOLERANCE_S]
        if ready:
            self._vo_queue = [s for s in self._vo_queue if s not in ready]
            for sample in sorted(ready, key=lambda s: s.t_capture):
                if self._vo.add(sample):
                    if self.filter is None:
                        est = self._on_visual_odometry(sample)
                    else:
                        est = self._filter_nd(self.filter, sample.t_capture,
                                              self.filter.add_vo(sample))
                    if est is not None:
                        nd.append(est)
        out.extend(self._resolve_steps(tick.t))
        out.extend(nd)
        outage = self._outage(tick.t)
        if outage is not None:
            out.append(outage)
        return out

    def _record(self, tick: TickInput, force: tuple[float, float, float] | None) -> None:
        problem = wheel_problem(tick.joints)
        wheels: tuple[float, ...]
        if problem:
            wheels, angle, torque = (), _NAN, _NAN
        else:
            wheels = tuple(tick.joints.positions[n] for n in WHEEL_JOINTS)
            angle = sum(wheels) / len(wheels)
            torques = [tick.joints.efforts[n] for n in WHEEL_JOINTS]
            torque = sum(torques) / len(torques)
        nd_ok = (self._mode == NORMAL_DRIVING and not problem
                 and tick.t >= self._settle_until - 1e-9)
        variance = tick.specific_force_variance
        gyro_yaw = None
        gyro = tick.angular_velocity
        last = self._ticks[-1] if self._ticks else None
        segment = last.gyro_segment if last is not None else 0
        if gyro is not None and _finite(gyro):
            if last is not None and last.gyro_yaw is not None:
                gyro_yaw = last.gyro_yaw + gyro[2] * (tick.t - last.t)
            else:  # a gap restarts the integral: no claim across it
                gyro_yaw, segment = 0.0, segment + 1
        rec = _Tick(tick.t, self._mode or "", nd_ok, problem, wheels, angle, torque, force,
                    self._imu.suspect, variance if math.isfinite(variance) else 0.0, gyro_yaw,
                    segment)
        if self._tick_t and tick.t <= self._tick_t[-1]:
            return  # not newer (the node hands ticks out in order; be safe)
        self._ticks.append(rec)
        self._tick_t.append(tick.t)
        if len(self._ticks) > 64 and self._tick_t[0] < tick.t - self.history_s:
            cut = bisect.bisect_left(self._tick_t, tick.t - self.history_s)
            del self._ticks[:cut]
            del self._tick_t[:cut]

    def _tick_at(self, t: float) -> _Tick | None:
        i = bisect.bisect_left(self._tick_t, t - STEP_TIME_TOLERANCE_S)
        if i < len(self._tick_t) and abs(self._tick_t[i] - t) <= STEP_TIME_TOLERANCE_S:
            return self._ticks[i]
        return None

    def _gyro_yaw_at(self, t: float) -> tuple[int, float] | None:
        rec = self._tick_at(t)
        if rec is None or rec.gyro_yaw is None:
            return None
        return rec.gyro_segment, rec.gyro_yaw

    def _tick_before(self, t: float) -> _Tick | None:
        """The latest tick at or before ``t``."""
        i = bisect.bisect_right(self._tick_t, t + STEP_TIME_TOLERANCE_S) - 1
        return self._ticks[i] if i >= 0 else None

    def _ticks_between(self, t0: float, t1: float) -> list[_Tick]:
        lo = bisect.bisect_left(self._tick_t, t0 - STEP_TIME_TOLERANCE_S)
        hi = bisect.bisect_right(self._tick_t, t1 + STEP_TIME_TOLERANCE_S)
        return self._ticks[lo:hi]

    # -- normal driving ---------------------------------------------------------------------
    def _on_visual_odometry(self, vo: VoSample) -> SlipEstimate | None:
        t = vo.t_capture

        def invalid(code: InvalidReason, reason: str) -> SlipEstimate:
            return SlipEstimate(t, SOURCE_ND, False, reason, _NAN, reason_code=code)

        if t < self._mode_since - STEP_TIME_TOLERANCE_S or self._mode != NORMAL_DRIVING:
            return None  # captured in another mode
        rec = self._tick_at(t)
        if rec is None:
            return invalid(InvalidReason.JOINT_STATES,
                           f"no joint state at the odometry's capture time {t:.3f} s")
        if rec.problem:
            return invalid(InvalidReason.JOINT_STATES, rec.problem)
        if t < self._settle_until - 1e-9:
            left = self._settle_until - t
            return invalid(InvalidReason.SETTLING,
                           f"settling after the switch to {SOURCE_ND} ({left:.2f} s left)")
        points = self._nd_points
        points.append(_NDPoint(vo, rec))
        # keep exactly one point at or before t - window (the reference), as the window
        while len(points) > 1 and points[1].vo.t_capture <= t - self.nd_window_s + 1e-9:
            points.pop(0)
        first, last = points[0], points[-1]
        gap = max((b.vo.t_capture - a.vo.t_capture for a, b in zip(points, points[1:],
                                                                  strict=False)), default=0.0)
        if gap > self.max_vo_gap_s:
            return invalid(InvalidReason.VO_GAP,
                           f"visual-odometry gap of {gap:.2f} s in the window (more than "
                           f"{self.max_vo_gap_s:.2f} s)")
        recent = self._tick_before(t - FROZEN_CHECK_S)
        for since in (first.tick, recent):  # the whole window, and its last half second
            if since is None or since.problem or not since.wheels:
                continue
            frozen = _frozen_wheel(since.wheels, last.tick.wheels)
            if frozen:
                return invalid(InvalidReason.ENCODER_FROZEN, f"{frozen} over {t - since.t:.2f} s")
        ticks = [k for k in self._ticks_between(first.vo.t_capture, t)
                 if k.nd_ok and k.force is not None]
        if any(k.imu_suspect for k in ticks) or self._imu_rising():
            return invalid(InvalidReason.IMU_SUSPECT, self._imu_reason())
        dx, dy = last.vo.x - first.vo.x, last.vo.y - first.vo.y
        dist = math.hypot(dx, dy)
        ux, uy = ((dx / dist, dy / dist) if dist > 1e-9 else
                  (math.cos(last.vo.yaw), math.sin(last.vo.yaw)))
        window = NDWindow(
            [p.vo.t_capture for p in points], [p.tick.wheel_angle for p in points],
            [p.vo.x for p in points], [p.vo.y for p in points],
            [k.torque for k in ticks], [k.force[0] for k in ticks],  # type: ignore[index]
            [k.force[2] for k in ticks],  # type: ignore[index]
            [self._imu.correction_at(k.t) for k in ticks],
            relative_variance(_pose_estimate(first.vo), _pose_estimate(last.vo), ux, uy),
            sum(k.force_variance for k in ticks) / len(ticks) if ticks else 0.0)
        est = estimate_normal_driving(self.rover, window, self.nd_window_s, t)
        return SlipEstimate(t, SOURCE_ND, est.valid, est.reason, est.sigma, rho=est.rho,
                            slope_deg=math.degrees(est.slope), reason_code=est.code,
                            note=self._imu_note() if est.valid else "",
                            sigma_std=est.sigma_std, slope_std_deg=math.degrees(est.slope_std),
                            rho_std=est.rho_std)

    def _outage(self, t: float) -> SlipEstimate | None:
        """An invalid ND estimate while no odometry update has been captured for longer
        than ``vo_timeout_s`` (counted from the end of the settling at the earliest; with
        ``nd_source = "filter"`` from the mode change, and the timeout at least 2.5 of the
        odometry's usual intervals)."""
        settled = self._mode_since if self.nd_source == ND_FILTER else self._settle_until
        if self._mode != NORMAL_DRIVING or t < settled - 1e-9:
            return None
        latest = self._vo.latest
        since = max(latest.t_capture if latest is not None else -math.inf, settled)
        timeout = self._vo_timeout()
        if t - since <= timeout:
            return None
        what = ("no visual odometry yet" if latest is None else
                f"no visual odometry for {t - latest.t_capture:.2f} s")
        return SlipEstimate(t, SOURCE_ND, False, f"{what} (timeout {timeout:.2f} s)",
                            _NAN, reason_code=InvalidReason.VO_TIMEOUT)

    def _vo_timeout(self) -> float:
        """``vo_timeout_s``; with ``nd_source`` filter at least 2.5 of the odometry's usual
        intervals (it follows the VO's rate)."""
        if self.nd_source == ND_WINDOW:
            return self.vo_timeout_s
        return vo_timeout(self._vo.intervals(), self.vo_timeout_s)

    def _max_vo_gap(self) -> float:
        """The largest gap a step's poses are interpolated over: ``max_vo_gap_s`` in both
        modes. (It does not follow a slow VO's period: a step's poses interpolated over a
        gap of several steps are no measurement of that step; on the benchmark's courses
        at 0.1 Hz such estimates sent the rover back to ND in the middle of terrain 6,
        RESULTS 17.2.)"""
        return self.max_vo_gap_s

    def _filter_nd(self, filt: LocalizationFilter, t: float,
                   used: bool) -> SlipEstimate | None:
        """The filter-mode ND estimate at a VO capture at ``t`` (``used``: the filter took
        it): the filter's posterior there (None when captured in another mode)."""
        if t < self._mode_since - STEP_TIME_TOLERANCE_S or self._mode != NORMAL_DRIVING:
            return None

        def invalid(code: InvalidReason, reason: str) -> SlipEstimate:
            return SlipEstimate(t, SOURCE_ND, False, reason, _NAN, reason_code=code)

        rec = self._tick_at(t)
        if rec is None:
            return invalid(InvalidReason.JOINT_STATES,
                           f"no joint state at the odometry's capture time {t:.3f} s")
        if not used:
            return invalid(InvalidReason.VO_REJECTED, f"the localization filter did not use "
                           f"the odometry captured at {t:.3f} s ({filt.status})")
        if rec.problem:
            return invalid(InvalidReason.JOINT_STATES, rec.problem)
        for back in (self.nd_window_s, FROZEN_CHECK_S):
            since_tick = self._tick_before(t - back)
            if since_tick is None or since_tick.problem or not since_tick.wheels:
                continue
            frozen = _frozen_wheel(since_tick.wheels, rec.wheels)
            if frozen:
                return invalid(InvalidReason.ENCODER_FROZEN,
                               f"{frozen} over {t - since_tick.t:.2f} s")
        # the slope and Eq. 6 over the same interval as the slip: since the previous capture
        previous = self._vo.before(t)
        start = max(previous.t_capture if previous is not None else t, self._mode_since)
        ticks = [k for k in self._ticks_between(start, t)
                 if k.mode == NORMAL_DRIVING and not k.problem and k.force is not None]
        if any(k.imu_suspect for k in ticks) or self._imu_rising():
            return invalid(InvalidReason.IMU_SUSPECT, self._imu_reason())
        state = filt.state_at(t)
        if state is None:
            return None
        window = NDWindow(
            [k.t for k in ticks], [k.wheel_angle for k in ticks], [0.0] * len(ticks),
            [0.0] * len(ticks), [k.torque for k in ticks],
            [k.force[0] for k in ticks], [k.force[2] for k in ticks],  # type: ignore[index]
            [self._imu.correction_at(k.t) for k in ticks], 0.0,
            sum(k.force_variance for k in ticks) / len(ticks) if ticks else 0.0)
        est = filter_nd_estimate(self.rover, t, state, window, t - start)
        return replace(est, note=self._imu_note()) if est.valid else est

    def _imu_rising(self) -> bool:
        """The consistency check is suspect now, or its mismatch is past half its threshold:
        a bias step is noticed only as its averaging window fills (about a second for
        3.5 deg), and an estimate whose window ends in that second would carry it."""
        m = self._imu
        return m.suspect or abs(m.last_mismatch) > 0.5 * math.radians(m.threshold_deg)

    def _imu_reason(self) -> str:
        m = math.degrees(self._imu.last_mismatch)
        return (f"IMU suspect: the accelerometer's pitch and the gyro's disagree by {m:+.1f} "
                f"deg over {self._imu.horizon_s:.1f} s (accelerometer bias step?)")

    def _imu_note(self) -> str:
        if not self._imu.steps:
            return ""
        total = math.degrees(sum(size for _, size in self._imu.steps))
        since = self._imu.steps[0][0]
        return (f"slope corrected by {-total:+.1f} deg for an accelerometer step detected at "
                f"{since:.1f} s")

    # -- wheel walking ----------------------------------------------------------------------
    @staticmethod
    def _end_reason(finished: FinishedStep, gait: GaitSample) -> str:
        """Why the tick that ended the step is not the planner's end of that step ('' if it
        is): a dropped tick at the boundary would stretch the step into the next one."""
        index, t_end = finished.step.index, finished.end.t
        if gait.last_step_index == index and t_end <= gait.last_step_end + STEP_TIME_TOLERANCE_S:
            return ""
        if gait.last_step_index == index:
            return (f"the step's end at {gait.last_step_end:.3f} s was not observed (next "
                    f"tick at {t_end:.3f} s)")
        return (f"the step's end was not observed (the planner's last completed step is "
                f"{gait.last_step_index}, not {index})")

    def _resolve_steps(self, t: float) -> list[SlipEstimate]:
        """The pending steps whose end the odometry now covers (or has failed to cover for
        ``vo_timeout_s``), in order."""
        out: list[SlipEstimate] = []
        latest = self._vo.latest
        while self._pending:
            p = self._pending[0]
            t_end = p.finished.end.t
            covered = latest is not None and latest.t_capture >= t_end - STEP_TIME_TOLERANCE_S
            if not covered and t - t_end <= self._vo_timeout():
                break
            self._pending.pop(0)
            out.append(self._step_estimate(p))
        return out

    def _step_estimate(self, p: _PendingStep) -> SlipEstimate:
        fin = p.finished
        t0, t1 = fin.start.t, fin.end.t
        max_gap = self._max_vo_gap()
        start, code0, why0 = self._vo.at(t0, max_gap, self._gyro_yaw_at)
        end, code1, why1 = self._vo.at(t1, max_gap, self._gyro_yaw_at)
        if not why1 and end is None:
            code1 = InvalidReason.VO_TIMEOUT
            why1 = (f"no visual odometry within {self._vo_timeout():.2f} s after the step's "
                    "end")
        gap = self._vo.max_gap(t0, t1)
        gap_reason = (f"visual-odometry gap of {gap:.2f} s inside the step"
                      if gap > max_gap else "")
        est = estimate_step(self.rover, replace(fin.start, pose=start.pose if start else None),
                            replace(fin.end, pose=end.pose if end else None), fin.step, p.speed)
        # the first reason that applies, in this order
        for code, reason in ((fin.code, fin.reason), (InvalidReason.VO_GAP, gap_reason),
                             (code0, why0), (code1, why1)):
            if reason:
                est = replace(est, sigma=_NAN, turn_radius=_NAN, valid=False, reason=reason,
                              code=code)
                break
        if est.valid and p.end_reason:
            est = replace(est, sigma=_NAN, turn_radius=_NAN, valid=False, reason=p.end_reason,
                          code=InvalidReason.STEP_INCOMPLETE)
        if est.valid and p.imu.suspect:
            est = replace(est, sigma=_NAN, turn_radius=_NAN, valid=False,
                          reason=self._imu_reason(), code=InvalidReason.IMU_SUSPECT)
        imu = p.imu
        n = imu.n
        slope_deg = slope_std = _NAN
        if n:
            slope_deg = math.degrees(slope_from_specific_force(imu.fx / n, imu.fz / n)
                                     - self._imu.correction_at(0.5 * (t0 + t1)))
            slope_std = math.degrees(slope_std_of_mean(imu.variance / n, n, imu.fx / n,
                                                       imu.fz / n))
        sigma_std_eq20 = _NAN
        if start is not None and end is not None and est.d_max - est.d_min > 0:
            legs = SIDES[fin.step.stepping_side]
            mounts = walking_joint_positions(self.rover)
            lever = sum(abs(mounts[leg][1]) for leg in legs) / len(legs)
            yaw0 = start.pose.yaw
            var = relative_variance(start, end, math.cos(yaw0), math.sin(yaw0), lever)
            sigma_std_eq20 = math.sqrt(var) / (est.d_max - est.d_min)
        common: dict[str, Any] = {
            "t": est.t_end, "source": SOURCE_WW, "slope_deg": slope_deg, "sigma_eq20": est.sigma,
            "turn_radius_measured_m": est.turn_radius_measured, "speed_factor": est.factor,
            "step_index": est.step_index, "stepping_side": est.stepping_side,
            "step_start": est.t_start, "step_end": est.t_end, "d_min": est.d_min,
            "d_max": est.d_max, "d_w": est.d_w, "slope_std_deg": slope_std,
        }
        if not est.valid:
            return SlipEstimate(valid=False, reason=est.reason, sigma=_NAN, corrected=False,
                                reason_code=est.code, **common)
        imu_note = self._imu_note()
        if self.correction is None:
            sigma, corrected, note = est.sigma, False, "Eq. 20, uncorrected (use_correction false)"
            sigma_std = sigma_std_eq20
        else:
            line = self.correction.for_factor(est.factor)
            if line is None:
                return SlipEstimate(
                    valid=False, sigma=_NAN, corrected=False,
                    reason=(f"{self.correction.no_line_for(est.factor)}: only the Eq. 20 value "
                            "(sigma_eq20) is given"),
                    reason_code=InvalidReason.NO_CORRECTION, **common)
            sigma, corrected, note = line.apply(est.sigma), True, ""
            sigma_std = abs(line.gain) * sigma_std_eq20
        note = "; ".join(n for n in (note, imu_note) if n)
        speed = p.speed
        radius = turning_radius_eq21(speed, est.factor, min(max(sigma, 0.0), 1.0),
                                     self.rover.wheel_y)
        return SlipEstimate(valid=True, reason="", sigma=sigma, turn_radius_m=radius,
                            corrected=corrected, note=note, sigma_std=sigma_std, **common)

    def _forget_old_steps(self, step: StepRecord | None) -> None:
        # A finished step's figures go with it into the pending list: keep the current and
        # the previous step only.
        keep_from = step.index - 1 if step is not None else math.inf
        for table in (self._step_speed, self._step_imu, self._step_first_t):
            for index in [i for i in table if i < keep_from]:
                del table[index]


def _pose_estimate(vo: VoSample) -> PoseEstimate:
    return PoseEstimate(vo.t_capture, vo.pose, vo.covariance)


FROZEN_MIN_TURN_RAD = 0.05  # the others turned at least this: a wheel without counts is frozen
FROZEN_CHECK_S = 0.5  # also over the window's last this long: a freeze is caught within it


def _frozen_wheel(first: tuple[float, ...], last: tuple[float, ...]) -> str:
    """'' or which wheel's encoder gave no count while the median wheel turned."""
    turns = [b - a for a, b in zip(first, last, strict=True)]
    if not turns:
        return ""
    median = sorted(abs(d) for d in turns)[len(turns) // 2]
    if median < FROZEN_MIN_TURN_RAD:
        return ""
    frozen = [WHEEL_JOINTS[i] for i, d in enumerate(turns) if d == 0.0]
    if not frozen:
        return ""
    return (f"wheel encoder of {', '.join(frozen)} frozen: no count while the others turned "
            f"{median:.2f} rad")

