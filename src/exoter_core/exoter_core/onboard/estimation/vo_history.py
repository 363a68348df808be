"""The estimator's memory of visual odometry: the updates received, by capture time.

Visual odometry arrives late (its processing latency) and seldom (about 1 Hz on a rover,
0.1 Hz on ExoMars), so the slip estimator does not pair a pose with the tick it arrives at:
it keeps the updates by capture stamp and asks for the pose at the instants it needs (the
start and end of an accelerated step, Eqs. 18-20) and for the motion between two updates
with its uncertainty (the difference of the accumulated covariances: the increments are
independent).

Between two updates the position is interpolated linearly in time (the body's centre moves
smoothly: on terrain 1 in wheel walking the error of a 1 s interpolation is 0.5 mm rms), but
the heading is not: the side gait yaws the body back and forth once per step pair (1.5 s),
which a 1 Hz update aliases. The heading between updates is the earlier update's, carried
on by the gyro's integral (``gyro_yaw``: the integrated yaw rate at any tick), as a rover
fuses its VO with its IMU.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable
from dataclasses import dataclass, field

from exoter_core.geometry import Pose2D
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.sensors.readings import VoSample

STAMP_TOLERANCE_S = 1e-6  # an update "is" at an instant within this (stamps: 1 ns)


@dataclass(frozen=True)
class PoseEstimate:
    """A pose at one instant with its accumulated covariance (x, y, yaw), from VO."""

    t: float
    pose: Pose2D
    covariance: tuple[float, ...]

    def variance_along(self, ux: float, uy: float) -> float:
        c = self.covariance
        return c[0] * ux * ux + (c[1] + c[3]) * ux * uy + c[4] * uy * uy


def relative_variance(a: PoseEstimate, b: PoseEstimate, ux: float, uy: float,
                      lever_m: float = 0.0) -> float:
    """Variance (m^2) of the displacement from ``a`` to ``b`` along (ux, uy), of a point
    ``lever_m`` to the side of base_link (its heading error moves it by lever x d_yaw)."""
    along = b.variance_along(ux, uy) - a.variance_along(ux, uy)
    yaw = b.covariance[8] - a.covariance[8]
    return max(along, 0.0) + lever_m * lever_m * max(yaw, 0.0)


@dataclass
class VoHistory:
    """Visual-odometry updates in capture order, the last ``keep_s`` seconds of them."""

    keep_s: float = 60.0
    _t: list[float] = field(default_factory=list)
    _samples: list[VoSample] = field(default_factory=list)

    def clear(self) -> None:
        self._t.clear()
        self._samples.clear()

    def __len__(self) -> int:
        return len(self._samples)

    @property
    def latest(self) -> VoSample | None:
        return self._samples[-1] if self._samples else None

    def add(self, sample: VoSample) -> bool:
        """Keep ``sample``; False (ignored) when it is not newer than the latest."""
        if self._t and sample.t_capture <= self._t[-1] + STAMP_TOLERANCE_S:
            return False
        self._t.append(sample.t_capture)
        self._samples.append(sample)
        cut = bisect.bisect_left(self._t, sample.t_capture - self.keep_s)
        if cut > 0:
            del self._t[:cut]
            del self._samples[:cut]
        return True

    def since(self, t0: float) -> list[VoSample]:
        """The updates captured at or after ``t0``."""
        return self._samples[bisect.bisect_left(self._t, t0 - STAMP_TOLERANCE_S):]

    def window(self, t_end: float, span_s: float, not_before: float) -> list[VoSample]:
        """The updates from the latest one at or before ``t_end - span_s`` (or, while there is
        none, the first at or after ``not_before``) to the one at ``t_end``."""
        hi = bisect.bisect_right(self._t, t_end + STAMP_TOLERANCE_S)
        lo = bisect.bisect_left(self._t, not_before - STAMP_TOLERANCE_S)
        ref = bisect.bisect_right(self._t, t_end - span_s + 1e-9) - 1
        return self._samples[max(lo, ref):hi] if ref >= lo else self._samples[lo:hi]

    def before(self, t: float) -> VoSample | None:
        """The latest update captured before ``t``."""
        i = bisect.bisect_left(self._t, t - STAMP_TOLERANCE_S) - 1
        return self._samples[i] if i >= 0 else None

    def intervals(self, n: int = 5) -> list[float]:
        """The last ``n`` intervals between consecutive captures, s."""
        ts = self._t[-(n + 1):]
        return [b - a for a, b in zip(ts, ts[1:], strict=False)]

    def max_gap(self, t0: float, t1: float) -> float:
        """The longest time between consecutive updates captured in [t0, t1], s."""
        ts = self._t[bisect.bisect_left(self._t, t0 - STAMP_TOLERANCE_S):
                     bisect.bisect_right(self._t, t1 + STAMP_TOLERANCE_S)]
        return max((b - a for a, b in zip(ts, ts[1:], strict=False)), default=0.0)

    def at(self, t: float, max_gap_s: float,
           gyro_yaw: Callable[[float], tuple[int, float] | None] | None = None
           ) -> tuple[PoseEstimate | None, InvalidReason, str]:
        """The pose at ``t``: the update captured then, or the linear interpolation of the
        two around it (no further apart than ``max_gap_s``), its heading from the earlier one
        and the gyro when ``gyro_yaw`` (instant -> (integral segment, integrated yaw)) knows
        both instants in one segment; None and why not (a code and words)."""
        i = bisect.bisect_left(self._t, t - STAMP_TOLERANCE_S)
        if i < len(self._t) and abs(self._t[i] - t) <= STAMP_TOLERANCE_S:
            s = self._samples[i]
            return PoseEstimate(t, s.pose, s.covariance), InvalidReason.NONE, ""
        if i == 0:
            return None, InvalidReason.VO_MISSING, f"no visual odometry before {t:.3f} s"
        if i == len(self._t):
            return None, InvalidReason.VO_MISSING, f"no visual odometry after {t:.3f} s yet"
        a, b = self._samples[i - 1], self._samples[i]
        gap = b.t_capture - a.t_capture
        if gap > max_gap_s:
            return None, InvalidReason.VO_GAP, (f"visual-odometry gap of {gap:.2f} s around "
                                                f"{t:.3f} s (more than {max_gap_s:.2f} s)")
        f = (t - a.t_capture) / gap
        yaw = a.yaw + f * math.remainder(b.yaw - a.yaw, math.tau)
        cov = [ca + f * (cb - ca) for ca, cb in zip(a.covariance, b.covariance, strict=True)]
        if gyro_yaw is not None:
            g_t, g_a = gyro_yaw(t), gyro_yaw(a.t_capture)
            if g_t is not None and g_a is not None and g_t[0] == g_a[0]:
                yaw = a.yaw + (g_t[1] - g_a[1])
                cov[8] = a.covariance[8]  # the gyro adds next to nothing over a second
        return PoseEstimate(t, Pose2D(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), yaw),
                            tuple(cov)), InvalidReason.NONE, ""
