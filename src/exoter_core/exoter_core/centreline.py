"""A course's centreline in the world (odom) plane: straight pieces and circular arcs, joined
with a continuous heading (ROS-free).

The path coordinate ``s`` is the arc length along the centreline, offset so that it equals
world x on the first piece (which starts at ``(start_x, 0)`` heading +x): on a course without
bends ``s = x`` and the lateral offset is ``y``. :meth:`Centreline.project` maps a point to
``(s, lateral, tangent heading)`` by the nearest point of the nearest piece (the first piece
extends backwards to minus infinity, the last forwards to infinity). The ground's height, its
slope direction and its terrain follow ``s`` (:class:`~exoter_core.world.ground.Ground`), so the
ground bends with the course.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass


@dataclass(frozen=True)
class Piece:
    s0: float  # path coordinate at the start
    length: float  # m
    x0: float  # start point (world)
    y0: float
    heading0: float  # rad, tangent at the start
    turn: float  # rad, heading change over the piece (0: straight); left positive

    @property
    def curvature(self) -> float:
        return self.turn / self.length

    def point(self, u: float) -> tuple[float, float, float]:
        """(x, y, heading) at distance ``u`` from the start along the piece."""
        h0, k = self.heading0, self.curvature
        if k == 0.0:
            return self.x0 + u * math.cos(h0), self.y0 + u * math.sin(h0), h0
        h = h0 + k * u
        return (self.x0 + (math.sin(h) - math.sin(h0)) / k,
                self.y0 - (math.cos(h) - math.cos(h0)) / k, h)

    def nearest(self, x: float, y: float, open_start: bool,
                open_end: bool) -> tuple[float, float, float, float]:
        """(u, lateral, heading, distance) of the piece's point nearest to (x, y), ``u``
        clamped to the piece unless that end is open; lateral is positive to the left."""
        h0, k = self.heading0, self.curvature
        if k == 0.0:
            c, s = math.cos(h0), math.sin(h0)
            dx, dy = x - self.x0, y - self.y0
            u = dx * c + dy * s
            if not open_start:
                u = max(u, 0.0)
            if not open_end:
                u = min(u, self.length)
            lateral = -dx * s + dy * c
            px, py = self.x0 + u * c, self.y0 + u * s
            return u, lateral, h0, math.hypot(x - px, y - py)
        radius = 1.0 / k  # signed: positive for a left turn
        cx, cy = self.x0 - radius * math.sin(h0), self.y0 + radius * math.cos(h0)
        # angle swept from the start, seen from the centre
        a0 = math.atan2(self.y0 - cy, self.x0 - cx)
        a = math.atan2(y - cy, x - cx)
        swept = (a - a0) if k > 0 else (a0 - a)
        swept = (swept + math.pi) % (2.0 * math.pi) - math.pi  # within half a turn
        u = min(max(swept * abs(radius), 0.0), self.length)
        px, py, h = self.point(u)
        r = math.hypot(x - cx, y - cy)
        lateral = (abs(radius) - r) * (1.0 if k > 0 else -1.0)
        return u, lateral, h, math.hypot(x - px, y - py)


class Centreline:
    """Pieces of given lengths and heading changes, from ``(start_x, 0)`` heading +x."""

    def __init__(self, start_x: float, lengths: list[float], turns: list[float]) -> None:
        pieces, x, y, h, s = [], start_x, 0.0, 0.0, start_x
        for length, turn in zip(lengths, turns, strict=True):
            p = Piece(s, length, x, y, h, turn)
            pieces.append(p)
            x, y, h = p.point(length)
            s += length
        self.pieces = pieces
        self.start_x = start_x
        self.bends = any(p.turn != 0.0 for p in pieces)
        self._ends = [p.s0 + p.length for p in pieces]  # for piece_at's search

    @property
    def end_s(self) -> float:
        return self.pieces[-1].s0 + self.pieces[-1].length

    def point(self, s: float) -> tuple[float, float, float]:
        """(x, y, heading) at path coordinate ``s`` (extended straight beyond both ends)."""
        i = self.piece_at(s)
        p = self.pieces[i]
        u = s - p.s0
        if u < 0.0 or u > p.length:  # beyond an end: straight on along the end tangent
            end = 0.0 if u < 0.0 else p.length
            x, y, h = p.point(end)
            return x + (u - end) * math.cos(h), y + (u - end) * math.sin(h), h
        return p.point(u)

    def piece_at(self, s: float) -> int:
        """The first piece whose end is beyond ``s`` (the last beyond the course's end)."""
        return min(bisect.bisect_right(self._ends, s), len(self.pieces) - 1)

    def project(self, x: float, y: float) -> tuple[float, float, float, int]:
        """(s, lateral, tangent heading, piece index) of the centreline point nearest to
        (x, y). Without bends: (x, y, 0, the piece under x)."""
        if not self.bends:
            return x, y, 0.0, self.piece_at(x)
        best: tuple[float, float, float, float] | None = None
        index = 0
        last = len(self.pieces) - 1
        for i, p in enumerate(self.pieces):
            u, lateral, h, dist = p.nearest(x, y, i == 0, i == last)
            if best is None or dist < best[3] - 1e-12:
                best, index = (p.s0 + u, lateral, h, dist), i
        assert best is not None
        return best[0], best[1], best[2], index
