"""What the viewers draw, as plain shapes in the world (odom) frame (ROS-free).

The 3D markers (:mod:`exoter_ros_common.conversions.markers`) and the rendered videos are made
of these:

* :func:`rover_shapes`: each link visual of :func:`~exoter_core.rover_model.link_visuals` at
  its link's pose from the simulation;
* :func:`course_shapes`: the ground as thin slabs whose top faces lie on the surface, one per
  segment (arcs of a bent course cut into short chords), coloured by terrain
  (:mod:`exoter_core.palette`), with a label per segment;
* :class:`PathTrace`: the path of base_link so far, cut into stretches of one locomotion mode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from exoter_core.geometry import quat_from_rpy, quat_multiply, rotate
from exoter_core.palette import mode_colour, rgba, terrain_colour
from exoter_core.rover_model import LinkVisual
from exoter_core.world.course import Course
from exoter_core.world.ground import Ground

SLAB_THICKNESS_M = 0.02
SLAB_WIDTH_M = 1.2  # across the course: the rover is 0.69 m wide over its wheels
MAX_CHORD_M = 0.1  # an arc is drawn as chords at most this long
TAIL_M = 2.0  # the last segment (which extends to infinity) is drawn this much longer
UNIFORM_GROUND_M = (-2.0, 20.0)  # the extent drawn of a ground without a course, along x


@dataclass(frozen=True)
class Shape:
    """A box, a cylinder (scale = diameter, diameter, length along its z) or a text label."""

    key: str  # stable name: the link, "segment 3/2", ...
    kind: str  # "box" | "cylinder" | "text"
    position: tuple[float, float, float]
    orientation_xyzw: tuple[float, float, float, float]
    scale: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    text: str = ""


def rover_shapes(visuals: list[LinkVisual],
                 link_poses: dict[str, tuple[np.ndarray, np.ndarray]]) -> list[Shape]:
    """The visuals at their links' world poses (links missing from ``link_poses`` skipped)."""
    out = []
    for k, v in enumerate(visuals):
        if v.link not in link_poses:
            continue
        p, q = (np.asarray(a, float) for a in link_poses[v.link])
        pos = p + rotate(q, np.array(v.xyz))
        orn = quat_multiply(q, quat_from_rpy(*v.rpy))
        out.append(Shape(f"{v.link}/{k}", v.shape, tuple(pos.tolist()),
                         tuple((orn / np.linalg.norm(orn)).tolist()), v.size, v.rgba))
    return out


def _slab(key: str, x0: float, y0: float, heading: float, length: float, h0: float,
          slope_deg: float, terrain_id: int) -> Shape:
    """A slab over [0, length] along ``heading`` from (x0, y0), rising at ``slope_deg``, its
    top face on the ground (height h0 at the start)."""
    a = math.radians(slope_deg)
    q = quat_from_rpy(0.0, -a, heading)  # pitch down-positive (REP-103): a rise is -a
    centre_top = np.array([x0 + 0.5 * length * math.cos(a) * math.cos(heading),
                           y0 + 0.5 * length * math.cos(a) * math.sin(heading),
                           h0 + 0.5 * length * math.sin(a)])
    centre = centre_top - rotate(q, np.array([0.0, 0.0, SLAB_THICKNESS_M / 2]))
    return Shape(key, "box", tuple(centre.tolist()), tuple(q.tolist()),
                 (length, SLAB_WIDTH_M, SLAB_THICKNESS_M), rgba(terrain_colour(terrain_id)))


def course_shapes(course: Course | None, ground: Ground) -> list[Shape]:
    """Slabs and labels of the ground (the course's, or a uniform ground's)."""
    if course is None:
        seg = ground.segments[0]
        x0, x1 = UNIFORM_GROUND_M
        h0 = ground.height_along(x0)
        # the slab's length along the slope covers x0..x1 horizontally
        length = (x1 - x0) / math.cos(math.radians(seg.slope_deg))
        return [_slab("segment 0/0", x0, 0.0, 0.0, length, h0, seg.slope_deg, seg.terrain_id),
                _label("label 0", 0.0, 0.0, 0.0, ground.height_along(0.0), seg.terrain_id,
                       seg.slope_deg)]
    out: list[Shape] = []
    line = course.centreline()
    s0 = course.start_x
    for i, (part, piece) in enumerate(zip(course.segments, line.pieces, strict=True)):
        length = part.length + (TAIL_M if i == len(course.segments) - 1 else 0.0)
        n = max(1, math.ceil(length / MAX_CHORD_M)) if piece.turn else 1
        # consecutive chords of an arc meet at an angle: each is lengthened at both ends by
        # half the width times tan(half that angle), so their outer corners overlap (no gap)
        overlap = SLAB_WIDTH_M / 2 * math.tan(abs(piece.turn) / n / 2) if piece.turn else 0.0
        a = math.radians(part.slope_deg)
        for k in range(n):
            u0, u1 = length * k / n, length * (k + 1) / n
            xa, ya, _ = line.point(s0 + u0)
            xb, yb, _ = line.point(s0 + u1)
            chord = math.hypot(xb - xa, yb - ya)
            heading = math.atan2(yb - ya, xb - xa)
            xa -= overlap * math.cos(heading)
            ya -= overlap * math.sin(heading)
            # path coordinates are horizontal: the slab's own length is longer on a slope
            out.append(_slab(f"segment {i}/{k}", xa, ya, heading,
                             (chord + 2 * overlap) / math.cos(a),
                             ground.height_along(s0 + u0) - overlap * math.tan(a),
                             part.slope_deg, part.terrain_id))
        xm, ym, hm = line.point(s0 + part.length / 2)
        out.append(_label(f"label {i}", xm, ym, hm, ground.height_along(s0 + part.length / 2),
                          part.terrain_id, part.slope_deg))
        s0 += part.length
    return out


def _label(key: str, x: float, y: float, heading: float, z: float, terrain_id: int,
           slope_deg: float) -> Shape:
    """A segment's label beside the course, to the right of the centreline at (x, y)."""
    off = SLAB_WIDTH_M / 2 + 0.1
    return Shape(key, "text", (x + off * math.sin(heading), y - off * math.cos(heading),
                               z + 0.05), (0.0, 0.0, 0.0, 1.0),
                 (0.0, 0.0, 0.12), (0.1, 0.1, 0.1, 1.0), f"T{terrain_id} {slope_deg:g} deg")


@dataclass
class PathTrace:
    """The path of base_link, one point each ``min_spacing_m``, and the mode at each point."""

    min_spacing_m: float = 0.02
    points: list[tuple[float, float, float]] = field(default_factory=list)
    modes: list[str] = field(default_factory=list)

    def add(self, x: float, y: float, z: float, mode: str) -> bool:
        """Add a point if it is far enough from the last one or the mode changed; True if
        added. A stretch that is still a single point when the mode changes before the rover
        moved (the path's start before the planner's first mode) takes the new mode instead:
        a stretch of no length is not drawn."""
        if self.points:
            near = math.dist((x, y, z), self.points[-1]) < self.min_spacing_m
            if mode == self.modes[-1] and near:
                return False
            alone = len(self.points) == 1 or self.modes[-2] != self.modes[-1]
            if mode != self.modes[-1] and near and alone:
                self.modes[-1] = mode
                return False
        self.points.append((x, y, z))
        self.modes.append(mode)
        return True

    def stretches(self) -> list[tuple[str, list[tuple[float, float, float]]]]:
        """(mode, points) of each stretch of one mode, in order; consecutive stretches share
        their joining point, so the drawn path has no gaps."""
        out: list[tuple[str, list[tuple[float, float, float]]]] = []
        for p, m in zip(self.points, self.modes, strict=True):
            if out and out[-1][0] == m:
                out[-1][1].append(p)
            else:
                if out:
                    out[-1][1].append(p)
                out.append((m, [p]))
        return out

    @staticmethod
    def colour(mode: str) -> tuple[float, float, float, float]:
        return rgba(mode_colour(mode))
