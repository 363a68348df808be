"""The ground: a piecewise-linear height profile along the path with a terrain per segment.

One terrain on one slope is a single segment. A course is a list of segments; the soil
under each wheel is looked up from its own position, so a rover can straddle two terrains.
Along a straight course the path coordinate is world x. A course with bends gives its
:class:`~exoter_core.centreline.Centreline`: a point's path coordinate is then that of its
nearest centreline point, and each segment's slope rises along the centreline's tangent
there (the ground bends with the course; across it, it is level).
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from exoter_core.centreline import Centreline
from exoter_core.config import ConfigError

MAX_SLOPE_DEG = 30.0  # the normal-contact and compaction models assume a moderate slope


@dataclass(frozen=True)
class Segment:
    start_x: float  # m, along the course (world x)
    terrain_id: int
    slope_deg: float  # uphill positive, rising with +x


class Ground:
    """Height, normal and terrain index under points, vectorised over wheels."""

    def __init__(self, segments: list[Segment], centreline: Centreline | None = None) -> None:
        if not segments:
            raise ConfigError("a ground needs at least one segment")
        starts = [s.start_x for s in segments]
        if any(b <= a for a, b in zip(starts, starts[1:], strict=False)):
            raise ConfigError("ground segments must have increasing start_x")
        for s in segments:
            if not math.isfinite(s.slope_deg) or abs(s.slope_deg) > MAX_SLOPE_DEG:
                raise ConfigError(
                    f"slope {s.slope_deg} deg outside what the model supports "
                    f"[-{MAX_SLOPE_DEG}, {MAX_SLOPE_DEG}]"
                )
        self.segments = list(segments)
        self.centreline = centreline if centreline is not None and centreline.bends else None
        self._sin = np.sin(np.radians([s.slope_deg for s in segments])).tolist()
        self._cos = np.cos(np.radians([s.slope_deg for s in segments])).tolist()
        self._starts = np.array(starts, dtype=float)
        self._starts[0] = -np.inf
        slopes = np.radians([s.slope_deg for s in segments])
        self._tan = np.tan(slopes)
        self._normals = np.stack([-np.sin(slopes), np.zeros_like(slopes), np.cos(slopes)], axis=1)
        # continuous profile: h(start_0) = 0, each segment starts where the last one ends
        self._x0 = np.array(starts, dtype=float)
        self._h0 = np.concatenate([[0.0], np.cumsum(np.diff(self._x0) * self._tan[:-1])])
        self.terrain_ids = np.array([s.terrain_id for s in segments], dtype=int)
        # plain-float copies for the per-wheel, per-step scalar lookup
        self._starts_list = [s.start_x for s in segments[1:]]
        self._seg_params = [
            (float(self._x0[i]), float(self._h0[i]), float(self._tan[i]),
             (float(self._normals[i][0]), float(self._normals[i][1]),
              float(self._normals[i][2])))
            for i in range(len(segments))
        ]

    @classmethod
    def uniform(cls, terrain_id: int, slope_deg: float) -> Ground:
        return cls([Segment(start_x=0.0, terrain_id=terrain_id, slope_deg=slope_deg)])

    def at(self, x: float, y: float = 0.0) -> tuple[float, tuple[float, float, float], int]:
        """(height, unit normal, segment index) under one point (scalar, per physics step)."""
        if self.centreline is not None:
            path_s, _lateral, heading, _piece = self.centreline.project(x, y)
            i = bisect.bisect_right(self._starts_list, path_s)
            x0, h0, tan, _normal = self._seg_params[i]
            sa = self._sin[i]
            return (h0 + (path_s - x0) * tan,
                    (-sa * math.cos(heading), -sa * math.sin(heading), self._cos[i]), i)
        i = bisect.bisect_right(self._starts_list, x)
        x0, h0, tan, normal = self._seg_params[i]
        return h0 + (x - x0) * tan, normal, i

    def slope_sin_cos(self) -> tuple[list[float], list[float]]:
        """Per segment the sine and cosine of its slope, as :meth:`at` takes them on a bent
        ground (for the compiled step)."""
        return list(self._sin), list(self._cos)

    def segment_rows(self) -> list[tuple[float, ...]]:
        """Per segment (start_x, x0, h0, tan, nx, ny, nz): what :meth:`at` looks up on a
        straight ground, for the compiled physics step (exoter_core.world.physics_step)."""
        return [(s.start_x, x0, h0, tan, *normal)
                for s, (x0, h0, tan, normal) in zip(self.segments, self._seg_params, strict=True)]

    def height_along(self, path_s: float) -> float:
        """The height at path coordinate ``path_s`` on the centreline (world x on a straight
        ground): the profile a figure draws."""
        i = bisect.bisect_right(self._starts_list, path_s)
        x0, h0, tan, _normal = self._seg_params[i]
        return h0 + (path_s - x0) * tan

    def segment_index(self, x: np.ndarray) -> np.ndarray:
        return np.searchsorted(self._starts, x, side="right") - 1

    def query(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(height, unit normal (n,3), segment index) at path coordinates ``x`` (world x on
        a straight ground; the normals are those of a straight ground: under a bent course
        use :meth:`at` with the points' x and y)."""
        idx = self.segment_index(x)
        h = self._h0[idx] + (x - self._x0[idx]) * self._tan[idx]
        return h, self._normals[idx], idx
