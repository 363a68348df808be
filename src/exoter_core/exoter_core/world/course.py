"""Courses: a sequence of terrain patches and slopes along the path (``config/courses``).

A course file::

    name: demo
    segments:            # in order along the path, starting at x = start_x_m (default -1.0)
      - {length_m: 1.5, terrain: 1, slope_deg: 0}
      - {length_m: 2.0, terrain: 5, slope_deg: 0, turn_deg: 30}   # a bend to the left

The centreline starts at (start_x_m, 0) heading +x; a segment with ``turn_deg`` (default 0)
is a circular arc that changes the heading by that much (left positive, REP-103), of radius
length / |turn| >= MIN_BEND_RADIUS_M; the first and the last segment are straight (the
rover starts on the first, the last extends to infinity, the first backwards to minus
infinity). The ground is a continuous piecewise-linear height profile along the centreline
(:class:`~.ground.Ground`, :class:`~.centreline.Centreline`); the soil under each wheel is
looked up from the wheel's own position, so the rover can straddle two terrains. The rover
starts at x = 0 facing +x. Progress along the course is the path coordinate of the
centreline point nearest to base_link (world x on a straight course), the cross-track
error its distance from the centreline (signed, left positive).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from exoter_core.centreline import Centreline
from exoter_core.config import ConfigError, ProjectConfig, load_section
from exoter_core.world.ground import MAX_SLOPE_DEG, Ground, Segment

# a bend's radius: well beyond the rover's half-width (0.31 m) and the path follower's
# lookahead, and above the smallest steered turning radius (0.48 m,
# exoter_core.onboard.planning.steering)
MIN_BEND_RADIUS_M = 1.0


@dataclass(frozen=True)
class CourseSegment:
    length: float
    terrain_id: int
    slope_deg: float
    turn_deg: float = 0.0  # heading change over the segment (an arc), left positive


@dataclass(frozen=True)
class Course:
    name: str
    start_x: float
    segments: tuple[CourseSegment, ...]

    @property
    def length(self) -> float:
        return sum(s.length for s in self.segments)

    @property
    def end_x(self) -> float:
        return self.start_x + self.length

    @property
    def bends(self) -> bool:
        return any(s.turn_deg != 0.0 for s in self.segments)

    def centreline(self) -> Centreline:
        return Centreline(self.start_x, [s.length for s in self.segments],
                          [math.radians(s.turn_deg) for s in self.segments])

    def progress(self, x: float, y: float) -> tuple[float, float]:
        """(path coordinate, cross-track error) of base_link at (x, y): on a straight
        course (x, y)."""
        path_s, lateral, _h, _i = self.centreline().project(x, y)
        return path_s, lateral

    def ground(self) -> Ground:
        starts, x = [], self.start_x
        for s in self.segments:
            starts.append(x)
            x += s.length
        return Ground([Segment(start_x=x0, terrain_id=s.terrain_id, slope_deg=s.slope_deg)
                       for x0, s in zip(starts, self.segments, strict=True)],
                      self.centreline() if self.bends else None)

    def segment_at(self, x: float) -> int:
        """Index of the segment under path coordinate ``x`` (clamped to the first and
        last; on a straight course, world x)."""
        edge = self.start_x
        for i, s in enumerate(self.segments):
            edge += s.length
            if x < edge:
                return i
        return len(self.segments) - 1


def load_course(path: str | Path, config: ProjectConfig) -> Course:
    """Load and validate a course file; terrain ids must exist in ``config``."""
    p = Path(path)
    if not p.suffix and not p.is_file():  # a bare name: config/courses/<name>.yaml
        p = config.config_dir / "courses" / f"{p}.yaml"
    top = load_section(p)
    top.check_no_unknown({"name", "start_x_m", "segments"})
    name = top.data.get("name", p.stem)
    if not isinstance(name, str):
        raise ConfigError(f"{p}: 'name' must be a string")
    start_x = top.number("start_x_m", default=-1.0)
    rover = config.rover
    # the wheels' reach from base_link at the start (x = 0), plus a wheel radius of margin
    reach = max(abs(x) for x in rover.wheel_x) + 2.0 * rover.wheel_radius
    if start_x > -reach:
        raise ConfigError(f"{p}: 'start_x_m' = {start_x} must be <= {-reach:.3f} so the whole "
                          f"rover (wheels at x = +-{max(abs(x) for x in rover.wheel_x):.3f} m, "
                          f"radius {rover.wheel_radius:.3f} m) starts on the first segment")
    segments = []
    for item in top.items("segments"):
        item.check_no_unknown({"length_m", "terrain", "slope_deg", "turn_deg"})
        tid = item.integer("terrain", lo=1)
        if tid not in config.terrains:
            raise ConfigError(f"{p}: '{item.path}.terrain' = {tid} is not a known terrain "
                              f"{sorted(config.terrains)}")
        length = item.number("length_m", lo=0.1, hi=1000.0)
        turn = item.number("turn_deg", lo=-180.0, hi=180.0, default=0.0)
        if turn and length / math.radians(abs(turn)) < MIN_BEND_RADIUS_M:
            raise ConfigError(
                f"{p}: '{item.path}' bends {turn} deg over {length} m, a radius of "
                f"{length / math.radians(abs(turn)):.2f} m; it must be >= {MIN_BEND_RADIUS_M} m "
                "(make the segment longer or the turn smaller)")
        segments.append(CourseSegment(
            length=length,
            terrain_id=tid,
            slope_deg=item.number("slope_deg", lo=-MAX_SLOPE_DEG, hi=MAX_SLOPE_DEG),
            turn_deg=turn,
        ))
    if not segments:
        raise ConfigError(f"{p}: 'segments' must list at least one segment")
    for which, seg in (("first", segments[0]), ("last", segments[-1])):
        if seg.turn_deg:
            raise ConfigError(f"{p}: the {which} segment must be straight (turn_deg 0): the "
                              "rover starts on the first, the last extends to infinity")
    if segments[0].length + start_x < reach:
        raise ConfigError(f"{p}: the first segment must reach x >= {reach:.3f} m (the rover's "
                          f"front wheels start at x = {max(rover.wheel_x):.3f} m)")
    return Course(name, start_x, tuple(segments))
