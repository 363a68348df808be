"""Does the accelerometer's pitch agree with the gyro's? (a fault check of the slope input)

The slope the estimator reports is the pitch of the IMU's specific force (at steady speed
f = g (sin alpha, 0, cos alpha) in base_link). An accelerometer bias step (a shock, a
temperature jump) moves that pitch without the body moving; the gyro, integrated over the
same seconds, says whether the body really pitched. :class:`ImuConsistencyMonitor` compares,
every tick, the change of the accelerometer pitch over ``horizon_s`` (each end a mean over
``average_s``) with the gyro's integral between the two averaging windows' centres:

    mismatch = mean pitch_acc over (t - a, t] - mean pitch_acc over (t - h - a, t - h]
               - integral of -omega_y dt over [t - h - a / 2, t - a / 2]

with h = ``horizon_s``, a = ``average_s``

(REP-103: y points left, so nose-up is a negative rotation about y). Above ``threshold_deg``
the IMU is suspect: the estimator reports its estimates invalid while that lasts. When it
ends, having lasted at least half the horizon (a step moves the accelerometer's pitch for as
long as it lies within the horizon; a transient does not), the mismatch's peak is the step's
size: from then on it is subtracted from the accelerometer's pitch at every tick after the
episode began, and the estimates say so. A shorter episode ends with no correction.

The body's own acceleration is in the specific force too (a_x / g of apparent pitch): the
1.5 s averages span a wheel-walking gait cycle (two steps), over which it nearly cancels.
Measured with exact signals (``ideal``) over 20.6 s runs, the largest mismatch was 1.6 deg
(wheel walking with accelerated steps at k = 5 on terrain 1), 0.4 deg at k = 1-2 and under
0.4 deg in normal driving: the threshold is 2.5 deg, so a step of less than
g tan(2.5 deg) = 0.43 m/s^2 goes unnoticed (its slope error is then below 2.5 deg).

A gyro bias step makes the mismatch ramp and stay (the gyro's integral drifts): the IMU stays
suspect and no estimate is valid; that is the safe side, not a correction.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field


@dataclass
class ImuConsistencyMonitor:
    horizon_s: float = 2.0
    average_s: float = 1.5
    threshold_deg: float = 2.5
    keep_s: float = 10.0
    _t: list[float] = field(default_factory=list)
    _cum_pitch: list[float] = field(default_factory=list)  # running sum of the acc pitch
    _cum_gyro: list[float] = field(default_factory=list)  # integral of -omega_y, rad
    _episode_start: float | None = None
    _episode_values: list[float] = field(default_factory=list)
    steps: list[tuple[float, float]] = field(default_factory=list)  # (from t, rad) corrections
    last_mismatch: float = 0.0  # rad

    def clear(self) -> None:
        for table in (self._t, self._cum_pitch, self._cum_gyro, self._episode_values):
            table.clear()
        self._episode_start = None
        self.steps.clear()
        self.last_mismatch = 0.0

    @property
    def suspect(self) -> bool:
        return self._episode_start is not None

    @property
    def suspect_since(self) -> float | None:
        return self._episode_start

    def correction_at(self, t: float) -> float:
        """rad to subtract from the accelerometer's pitch at ``t`` (steps detected so far)."""
        return sum(size for since, size in self.steps if t >= since)

    def add(self, t: float, specific_force: tuple[float, float, float] | None,
            angular_velocity: tuple[float, float, float] | None) -> None:
        if specific_force is None or angular_velocity is None:
            # a gap: the comparison starts over (no claim across it); the corrections stay
            for table in (self._t, self._cum_pitch, self._cum_gyro, self._episode_values):
                table.clear()
            self._episode_start = None
            return
        fx, _, fz = specific_force
        pitch = math.atan2(fx, fz)
        if self._t:
            dt = t - self._t[-1]
            cum_p = self._cum_pitch[-1] + pitch
            cum_g = self._cum_gyro[-1] - angular_velocity[1] * dt
        else:
            cum_p, cum_g = pitch, 0.0
        self._t.append(t)
        self._cum_pitch.append(cum_p)
        self._cum_gyro.append(cum_g)
        cut = bisect.bisect_left(self._t, t - self.keep_s)
        if cut > 0:
            for table in (self._t, self._cum_pitch, self._cum_gyro):
                del table[:cut]
        mismatch = self._mismatch(t)
        if mismatch is None:
            return
        self.last_mismatch = mismatch
        over = abs(mismatch) > math.radians(self.threshold_deg)
        if over and self._episode_start is None:
            self._episode_start = t - self.average_s  # the step lies in the newest window
            self._episode_values = []
        if self._episode_start is not None:
            if over:
                self._episode_values.append(mismatch)
            elif abs(mismatch) < 0.5 * math.radians(self.threshold_deg):
                lasted = t - (self._episode_start + self.average_s)
                if lasted >= 0.5 * self.horizon_s:
                    self.steps.append((self._episode_start,
                                       max(self._episode_values, key=abs)))
                self._episode_start = None

    def _index(self, t: float) -> int:
        return bisect.bisect_right(self._t, t + 1e-9) - 1

    def _mean_pitch(self, t0: float, t1: float) -> float | None:
        i0, i1 = self._index(t0), self._index(t1)
        if i0 < 0 or i1 <= i0:
            return None
        return ((self._cum_pitch[i1] - self._cum_pitch[i0]) / (i1 - i0)
                - self.correction_at(self._t[i1]))

    def _mismatch(self, t: float) -> float | None:
        h, a = self.horizon_s, self.average_s
        if not self._t or self._t[0] > t - h - a + 1e-9:
            return None
        new = self._mean_pitch(t - a, t)
        old = self._mean_pitch(t - h - a, t - h)
        g0, g1 = self._index(t - h - a / 2), self._index(t - a / 2)
        if new is None or old is None or g0 < 0:
            return None
        return (new - old) - (self._cum_gyro[g1] - self._cum_gyro[g0])
