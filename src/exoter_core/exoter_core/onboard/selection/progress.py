"""Progress over a sliding time window of planar poses: is the rover getting anywhere?

One implementation for the mode selector (a mode that makes no progress is vetoed), the
orchestration's ``stop_when.no_progress_s`` and the in-process traverse.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field


@dataclass
class ProgressWindow:
    """Planar displacement over the last ``window_s`` of poses.

    ``add`` takes poses in time order and returns the displacement from the latest pose at
    least ``window_s`` older to this one, or None while the poses span less than the
    window. ``stalled(moved)`` says whether that is below ``min_speed * window_s``.
    """

    window_s: float
    min_speed: float
    _poses: deque[tuple[float, float, float]] = field(init=False, default_factory=deque)

    def __post_init__(self) -> None:
        if not (math.isfinite(self.window_s) and self.window_s > 0.0):
            raise ValueError(f"window_s = {self.window_s} must be finite and > 0")

    @property
    def min_move(self) -> float:
        """m: less than this over the window is no progress."""
        return self.min_speed * self.window_s

    def clear(self) -> None:
        self._poses.clear()

    def add(self, t: float, x: float, y: float) -> float | None:
        poses = self._poses
        poses.append((t, x, y))
        since = t - self.window_s + 1e-9
        # keep exactly one pose at or before t - window_s: the reference
        while len(poses) > 1 and poses[1][0] <= since:
            poses.popleft()
        t0, x0, y0 = poses[0]
        if t0 > since:
            return None
        return math.hypot(x - x0, y - y0)

    def stalled(self, moved: float | None) -> bool:
        return moved is not None and moved < self.min_move
