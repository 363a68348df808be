"""The onboard localization filter: one extended Kalman filter of the planar pose, the gyro
bias and the slip state, predicted from the wheel odometry and the gyro at the control rate
and corrected by each visual-odometry update at its capture time (ROS-free; never ground
truth).

State ``[x, y, psi, b, k]`` in the odom frame (REP-105), and a clone ``[x_a, y_a, psi_a]``
of the pose at the last visual-odometry capture (stochastic cloning, Roumeliotis and Burdick,
ICRA 2002), so that VO's *relative* motion is the measurement, as it is what VO measures:

* ``b``: the gyro's yaw-rate bias, rad/s, a random walk (the IMU's bias random walk, its
  turn-on bias as the prior: config/sensors.yaml);
* ``k``: the slip state, the ratio of the body's advance to the no-slip advance ``d_u`` the
  encoders give in normal driving (``r`` times the median wheel-angle change: one frozen
  encoder does not move it) or the gait plans in wheel walking (its commanded body speed
  times the period). In normal driving ``1 - k`` is Eq. 1's slip ratio. A random walk per
  metre driven (``slip_walk_per_m``: the terrain can change within a rover length). A change
  of mode resets it to its prior: the ratio means another thing in the other mode.

Prediction over one control period ``dt`` (the gyro's yaw rate ``w``, psi_dot of the body
rates as the onboard pose computes it, trapezoidal):

    psi' = psi + (w - b) dt,   x' = x + k d_u cos(psi),   y' = y + k d_u sin(psi),

with the gyro's stated white noise, and sideways the nonholonomic pseudo-measurement as a
process noise: ``lateral_slip_std^2`` per metre driven across the heading.

Update with a VO capture at ``t_c`` (its stated covariance accumulates: the increment's
variance is the growth of it since the clone's capture): the measured relative motion

    z = [R(-psi_a^VO) (p^VO - p_a^VO); psi^VO - psi_a^VO],
    h = [R(-psi_a) (p - p_a); psi - psi_a],

gated by the Mahalanobis distance of its cross-track and heading parts (``gate_chi2``,
chi-square with 2 degrees of freedom; along the track an error is what the slip state is
there to explain): an outlier is not used and said so; after ``max_rejections`` in a row the
filter re-anchors on VO (its pose, the slip state's prior) and says so. A capture late by
the VO's latency is applied at its capture time and the ticks since are propagated again
(robot_localization's ``smooth_lagged_data``): the filter keeps ``history_s`` of inputs and
states.

At each capture it uses, the filter also gives the slip over the interval since the
previous one: 1 - the posterior advance along the previous capture's heading / the no-slip
advance of the ticks between (Eq. 1 over the interval), with its 1-sigma from the posterior
covariance of the pose and its clone (:attr:`FilteredState.interval_slip`). That is what the
slip estimator publishes in ``nd_source`` filter mode: the slip state ``k`` at the end of the
interval is known less well than the interval's mean (its random walk inside the interval),
and between captures nothing observes the slip, so its estimate there is the prediction.

The first capture places the filter in the odom frame (its pose becomes VO's, with VO's
covariance): before it, the pose is in the rover's start frame, as the onboard pose's.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field
from enum import StrEnum

import numpy as np

from exoter_core.geometry import Pose2D
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, STOP, WHEEL_WALKING
from exoter_core.sensors.readings import VoSample

N_STATE = 8  # x, y, psi, b, k | x_a, y_a, psi_a
X, Y, PSI, BIAS, SLIP, XA, YA, PSIA = range(N_STATE)
STAMP_TOLERANCE_S = 1e-6


class FilterStatus(StrEnum):
    """What the filter says of itself, as a code."""

    NOT_ANCHORED = "not_anchored"  # no VO capture yet: the pose is in the start frame
    TRACKING = "tracking"  # the last VO capture was used
    VO_REJECTED = "vo_rejected"  # the last VO capture failed the gate
    REANCHORED = "reanchored"  # re-anchored on VO after max_rejections outliers


@dataclass(frozen=True)
class LocalizationSettings:
    """The filter's noise figures (the project's:
    :func:`exoter_core.onboard.localization.settings.localization_settings`)."""

    gyro_bias_walk: float  # rad/s^2/sqrt(Hz): the IMU's bias random walk
    gyro_bias_std: float  # rad/s: the turn-on bias, the prior of b
    slip_walk_per_m: float  # k's random-walk variance per metre driven, 1/m
    lateral_slip_std: float  # sideways, m/sqrt(m) driven
    slip_prior: float = 1.0  # k's prior mean (no slip) ...
    slip_prior_std: float = 0.5  # ... and 1-sigma: anything from stalled to sliding ahead
    gate_chi2: float = 13.82  # chi-square(2) at 0.999: across the track and in heading
    max_rejections: int = 3  # outliers in a row before re-anchoring on VO
    history_s: float = 30.0  # s of inputs kept for late VO captures


@dataclass(frozen=True, kw_only=True)
class FilteredState:
    """The estimate at one tick."""

    t: float
    x: float
    y: float
    yaw: float
    covariance: tuple[float, ...]  # 3x3 of (x, y, yaw), row-major
    speed: float  # body speed along the heading, m/s: k d_u / dt
    speed_var: float
    yaw_rate: float  # rad/s, bias removed
    yaw_rate_var: float
    gyro_bias: float  # rad/s
    slip_state: float  # k
    slip_state_std: float
    no_slip_speed: float  # d_u / dt, m/s
    anchored: bool
    mode: str
    status: FilterStatus
    vo_updates_in_mode: int  # VO captures used since the slip state's last reset
    # at a VO capture the filter used: the slip ratio over the interval since the previous
    # capture, 1 - (the body's posterior advance along the track) / (the no-slip advance),
    # and its 1-sigma (NaN elsewhere)
    interval_slip: float = math.nan
    interval_slip_std: float = math.nan


@dataclass
class _Step:
    """One control period's inputs and the state after it."""

    t: float
    dt: float
    rate: float  # gyro yaw rate over the period (trapezoidal), rad/s
    rate_var: float  # its variance, (rad/s)^2
    advance: float  # no-slip advance d_u, m
    mode: str
    x: np.ndarray
    p: np.ndarray
    reset_slip: bool = False
    updates_in_mode: int = 0
    interval_slip: tuple[float, float] = (math.nan, math.nan)  # at a used capture: (slip, std)


def _wrap(a: float) -> float:
    return math.remainder(a, 2.0 * math.pi)


@dataclass
class LocalizationFilter:
    """Feed :meth:`predict` once per control tick in time order and :meth:`add_vo` when a VO
    capture arrives (captured at or before the last tick)."""

    settings: LocalizationSettings
    _steps: list[_Step] = field(init=False, default_factory=list)
    _times: list[float] = field(init=False, default_factory=list)
    _last_rate: float | None = field(init=False, default=None)
    _clone_vo: VoSample | None = field(init=False, default=None)
    _clone_t: float = field(init=False, default=-math.inf)
    _anchored: bool = field(init=False, default=False)
    _status: FilterStatus = field(init=False, default=FilterStatus.NOT_ANCHORED)
    _rejections: int = field(init=False, default=0)
    rejected: int = field(init=False, default=0)  # VO captures gated out, in all
    reanchors: int = field(init=False, default=0)

    # -- the state -------------------------------------------------------------------------
    @property
    def anchored(self) -> bool:
        return self._anchored

    @property
    def status(self) -> FilterStatus:
        return self._status

    def state(self) -> FilteredState | None:
        """The estimate at the last tick (None before the first)."""
        if not self._steps:
            return None
        return self._state_of(self._steps[-1])

    def state_at(self, t: float) -> FilteredState | None:
        """The estimate at the tick at ``t`` (None when no tick was at ``t``): after a VO
        capture at ``t`` it is the filter's posterior there."""
        i = bisect.bisect_left(self._times, t - STAMP_TOLERANCE_S)
        if i < len(self._times) and abs(self._times[i] - t) <= STAMP_TOLERANCE_S:
            return self._state_of(self._steps[i])
        return None

    def _state_of(self, st: _Step) -> FilteredState:
        x, p = st.x, st.p
        dt = st.dt if st.dt > 0.0 else math.nan
        u = st.advance / dt if st.dt > 0.0 else 0.0
        cov = p[np.ix_((X, Y, PSI), (X, Y, PSI))]
        return FilteredState(
            t=st.t, x=float(x[X]), y=float(x[Y]), yaw=float(x[PSI]),
            covariance=tuple(float(v) for v in cov.ravel()),
            speed=float(x[SLIP]) * u, speed_var=u * u * float(p[SLIP, SLIP]),
            yaw_rate=st.rate - float(x[BIAS]),
            yaw_rate_var=st.rate_var + float(p[BIAS, BIAS]), gyro_bias=float(x[BIAS]),
            slip_state=float(x[SLIP]),
            slip_state_std=math.sqrt(max(float(p[SLIP, SLIP]), 0.0)), no_slip_speed=u,
            anchored=self._anchored, mode=st.mode, status=self._status,
            vo_updates_in_mode=st.updates_in_mode, interval_slip=st.interval_slip[0],
            interval_slip_std=st.interval_slip[1])

    # -- prediction ------------------------------------------------------------------------
    def predict(self, t: float, yaw_rate: float, rate_var: float, advance: float,
                mode: str) -> None:
        """One tick at ``t``: the gyro's yaw rate (psi_dot, rad/s) and its stated variance,
        the no-slip advance since the last tick (m) and the planner's active mode."""
        s = self.settings
        if not self._steps:
            x = np.zeros(N_STATE)
            x[SLIP] = s.slip_prior
            p = np.zeros((N_STATE, N_STATE))
            p[BIAS, BIAS] = s.gyro_bias_std ** 2
            p[SLIP, SLIP] = s.slip_prior_std ** 2
            self._append(_Step(t, 0.0, yaw_rate, rate_var, 0.0, mode, x, p))
            self._last_rate = yaw_rate
            return
        last = self._steps[-1]
        if t < last.t - STAMP_TOLERANCE_S:
            raise ValueError(f"time went backwards ({last.t} s -> {t} s)")
        prev_rate = self._last_rate if self._last_rate is not None else yaw_rate
        self._last_rate = yaw_rate
        rate = 0.5 * (prev_rate + yaw_rate)
        step = _Step(t, t - last.t, rate, 0.5 * max(rate_var, 0.0), advance, mode,
                     last.x, last.p, reset_slip=mode != last.mode,
                     updates_in_mode=0 if mode != last.mode else last.updates_in_mode)
        step.x, step.p = self._propagate(last.x, last.p, step)
        self._append(step)

    def pose_ahead(self, t: float, yaw_rate: float, advance: float) -> Pose2D | None:
        """The mean pose :meth:`predict` would give at ``t`` with the gyro's ``yaw_rate``
        and the no-slip ``advance`` in the last tick's mode (the filter is not changed); None
        before the first tick. The heading is the prediction's to the last bit (it does not
        depend on the mode); the position is, unless the mode changes at ``t`` (the slip state
        is then reset). What the planner steers on before its own update of the tick."""
        if not self._steps:
            return None
        last = self._steps[-1]
        x = last.x
        if t <= last.t + STAMP_TOLERANCE_S:
            return Pose2D(float(x[X]), float(x[Y]), float(x[PSI]))
        prev_rate = self._last_rate if self._last_rate is not None else yaw_rate
        rate, dt = 0.5 * (prev_rate + yaw_rate), t - last.t
        psi, k = x[PSI], x[SLIP]
        return Pose2D(float(x[X] + k * advance * math.cos(psi)),
                      float(x[Y] + k * advance * math.sin(psi)),
                      float(_wrap(psi + (rate - x[BIAS]) * dt)))

    def _propagate(self, x0: np.ndarray, p0: np.ndarray, st: _Step
                   ) -> tuple[np.ndarray, np.ndarray]:
        s = self.settings
        x, p = x0.copy(), p0.copy()
        if st.reset_slip:
            x[SLIP] = s.slip_prior
            p[SLIP, :] = 0.0
            p[:, SLIP] = 0.0
            p[SLIP, SLIP] = s.slip_prior_std ** 2
        dt, d_u = st.dt, st.advance
        psi, k = x[PSI], x[SLIP]
        c, sn = math.cos(psi), math.sin(psi)
        f = np.eye(N_STATE)
        f[X, PSI] = -k * d_u * sn
        f[X, SLIP] = d_u * c
        f[Y, PSI] = k * d_u * c
        f[Y, SLIP] = d_u * sn
        f[PSI, BIAS] = -dt
        x[X] += k * d_u * c
        x[Y] += k * d_u * sn
        x[PSI] = _wrap(x[PSI] + (st.rate - x[BIAS]) * dt)
        q = np.zeros((N_STATE, N_STATE))
        q[PSI, PSI] = st.rate_var * dt * dt
        q[BIAS, BIAS] = s.gyro_bias_walk ** 2 * dt
        dist = abs(k * d_u)
        lat = s.lateral_slip_std ** 2 * dist
        q[X, X] += lat * sn * sn
        q[Y, Y] += lat * c * c
        q[X, Y] -= lat * sn * c
        q[Y, X] -= lat * sn * c
        q[SLIP, SLIP] = s.slip_walk_per_m * abs(d_u)
        return x, f @ p @ f.T + q

    def _append(self, step: _Step) -> None:
        self._steps.append(step)
        self._times.append(step.t)
        keep = step.t - self.settings.history_s
        if self._times[0] < keep - 1.0:  # trim in blocks
            cut = bisect.bisect_left(self._times, keep)
            del self._steps[:cut]
            del self._times[:cut]

    # -- correction ------------------------------------------------------------------------
    def add_vo(self, vo: VoSample) -> bool:
        """A VO capture; False when it cannot be placed (no tick yet, or older than the
        history kept) or failed the gate."""
        if not self._steps or vo.t_capture < self._times[0] - STAMP_TOLERANCE_S:
            return False
        if not all(math.isfinite(v) for v in (vo.x, vo.y, vo.yaw)):
            return False
        i = bisect.bisect_right(self._times, vo.t_capture + STAMP_TOLERANCE_S) - 1
        base = self._steps[i]
        x, p = base.x.copy(), base.p.copy()
        evidence = 0  # an anchoring says nothing of the slip
        if not self._anchored or self._clone_vo is None:
            x, p = self._anchor(x, p, vo)
            self._anchored, self._status = True, FilterStatus.TRACKING
        else:
            result = self._relative_update(x, p, vo)
            if result is None:
                self.rejected += 1
                self._rejections += 1
                if self._rejections < self.settings.max_rejections:
                    self._status = FilterStatus.VO_REJECTED
                    return False
                x, p = self._anchor(x, p, vo, reset_slip=True)
                self.reanchors += 1
                self._status = FilterStatus.REANCHORED
            else:
                x, p = result
                self._status = FilterStatus.TRACKING
                evidence = 1
                base.interval_slip = self._interval_slip(x, p, i)
            self._rejections = 0
        # the clone: the pose at this capture
        x[XA], x[YA], x[PSIA] = x[X], x[Y], x[PSI]
        idx = (X, Y, PSI)
        cidx = (XA, YA, PSIA)
        p[np.ix_(cidx, range(N_STATE))] = p[np.ix_(idx, range(N_STATE))]
        p[np.ix_(range(N_STATE), cidx)] = p[np.ix_(range(N_STATE), idx)]
        self._clone_vo, self._clone_t = vo, base.t
        base.x, base.p = x, 0.5 * (p + p.T)
        base.updates_in_mode += evidence
        # the ticks since the capture, again
        for j in range(i + 1, len(self._steps)):
            prev, st = self._steps[j - 1], self._steps[j]
            st.updates_in_mode = 0 if st.reset_slip else prev.updates_in_mode
            st.x, st.p = self._propagate(prev.x, prev.p, st)
        return True

    def _interval_slip(self, x: np.ndarray, p: np.ndarray, i: int) -> tuple[float, float]:
        """(slip, 1-sigma) over the interval from the clone's capture to step ``i``: the
        posterior advance along the clone's heading against the steps' no-slip advance."""
        lo = bisect.bisect_right(self._times, self._clone_t + STAMP_TOLERANCE_S)
        d_u = sum(st.advance for st in self._steps[lo:i + 1])
        if not d_u > 1e-6:
            return math.nan, math.nan
        c, sn = math.cos(x[PSIA]), math.sin(x[PSIA])
        dx, dy = x[X] - x[XA], x[Y] - x[YA]
        jac = np.zeros(N_STATE)
        jac[X], jac[Y], jac[XA], jac[YA] = c, sn, -c, -sn
        jac[PSIA] = -sn * dx + c * dy
        along = c * dx + sn * dy
        var = max(float(jac @ p @ jac), 0.0)
        return 1.0 - along / d_u, math.sqrt(var) / d_u

    def _anchor(self, x: np.ndarray, p: np.ndarray, vo: VoSample,
                reset_slip: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """The pose becomes VO's, with VO's stated covariance (no correlation with the rest)."""
        s = self.settings
        x = x.copy()
        p = p.copy()
        x[X], x[Y], x[PSI] = vo.x, vo.y, vo.yaw
        for i in (X, Y, PSI):
            p[i, :] = 0.0
            p[:, i] = 0.0
        c = vo.covariance
        p[np.ix_((X, Y, PSI), (X, Y, PSI))] = np.array(c, dtype=float).reshape(3, 3)
        if reset_slip:
            x[SLIP] = s.slip_prior
            p[SLIP, :] = 0.0
            p[:, SLIP] = 0.0
            p[SLIP, SLIP] = s.slip_prior_std ** 2
        return x, p

    def _relative_update(self, x: np.ndarray, p: np.ndarray, vo: VoSample
                         ) -> tuple[np.ndarray, np.ndarray] | None:
        a = self._clone_vo
        assert a is not None
        ca, sa = math.cos(a.yaw), math.sin(a.yaw)
        dxv, dyv = vo.x - a.x, vo.y - a.y
        z = np.array([ca * dxv + sa * dyv, -sa * dxv + ca * dyv, _wrap(vo.yaw - a.yaw)])
        cp, sp = math.cos(x[PSIA]), math.sin(x[PSIA])
        dx, dy = x[X] - x[XA], x[Y] - x[YA]
        h = np.array([cp * dx + sp * dy, -sp * dx + cp * dy, _wrap(x[PSI] - x[PSIA])])
        jac = np.zeros((3, N_STATE))
        jac[0, X], jac[0, Y], jac[0, XA], jac[0, YA] = cp, sp, -cp, -sp
        jac[0, PSIA] = -sp * dx + cp * dy
        jac[1, X], jac[1, Y], jac[1, XA], jac[1, YA] = -sp, cp, sp, -cp
        jac[1, PSIA] = -cp * dx - sp * dy
        jac[2, PSI], jac[2, PSIA] = 1.0, -1.0
        r = _increment_covariance(a, vo)
        innov = z - h
        innov[2] = _wrap(innov[2])
        s_mat = jac @ p @ jac.T + r
        try:
            s_inv = np.linalg.inv(s_mat)
        except np.linalg.LinAlgError:
            return None
        # the gate: across the track and in heading (an along-track error is what the slip
        # state is there to explain; a change of ground is no outlier)
        side = np.array([1, 2])
        s_side = s_mat[np.ix_(side, side)]
        try:
            d2 = float(innov[side] @ np.linalg.solve(s_side, innov[side]))
        except np.linalg.LinAlgError:
            return None
        if not math.isfinite(d2) or d2 > self.settings.gate_chi2:
            return None
        gain = p @ jac.T @ s_inv
        x = x + gain @ innov
        x[PSI] = _wrap(x[PSI])
        ikh = np.eye(N_STATE) - gain @ jac
        p = ikh @ p @ ikh.T + gain @ r @ gain.T  # Joseph form
        return x, p


# a floor on an exact VO's increment variance (the ideal profile states 0): 1 um, 1 urad
_MIN_POS_VAR, _MIN_YAW_VAR = 1e-12, 1e-12


def _increment_covariance(a: VoSample, b: VoSample) -> np.ndarray:
    """The relative measurement's covariance: the growth of VO's stated covariance between
    the two captures (its errors accumulate as a random walk), in a's frame (isotropic in
    position: the stated one is)."""
    ca, cb = a.covariance, b.covariance
    pos = max(0.5 * ((cb[0] - ca[0]) + (cb[4] - ca[4])), _MIN_POS_VAR)
    yaw = max(cb[8] - ca[8], _MIN_YAW_VAR)
    return np.diag([pos, pos, yaw])


def no_slip_advance(mode: str, wheel_deltas: list[float], wheel_radius: float,
                    planned_speed: float, dt: float) -> float:
    """``d_u``: the advance without slip over one period, m. Normal driving: the wheel
    radius times the median of the wheels' angle changes (one frozen encoder does not move
    it); wheel walking: the gait's commanded body speed times the period; stopped: 0."""
    if mode == NORMAL_DRIVING:
        if not wheel_deltas:
            return 0.0
        return wheel_radius * float(np.median(wheel_deltas))
    if mode == WHEEL_WALKING:
        return planned_speed * dt
    if mode == STOP:
        return 0.0
    raise ValueError(f"unknown mode {mode!r}")
