"""Courses: a sequence of terrain patches and slopes along the path (``config/courses``).

A course file::

    name: demo
    segments:            # in order along +x, starting at x = start_x_m (default -1.0)
      - {length_m: 1.5, terrain: 1, slope_deg: 0}
      - {length_m: 2.0, terrain: 5, slope_deg: 0}

The ground is a continuous piecewise-linear height profile (:class:`~.ground.Ground`);
the soil under each wheel is looked up from the wheel's own position, so the rover can
straddle two terrains. The rover starts at x = 0 facing +x. The last segment extends to
infinity, the first one backwards to minus infinity.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from exoter_core.config import ConfigError, ProjectConfig, _read_yaml, _Section
from exoter_core.ground import MAX_SLOPE_DEG, Ground, Segment


@dataclass(frozen=True)
class CourseSegment:
    length: float
    terrain_id: int
    slope_deg: float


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

    def ground(self) -> Ground:
        starts, x = [], self.start_x
        for s in self.segments:
            starts.append(x)
            x += s.length
        return Ground([Segment(start_x=x0, terrain_id=s.terrain_id, slope_deg=s.slope_deg)
                       for x0, s in zip(starts, self.segments, strict=True)])

    def segment_at(self, x: float) -> int:
        """Index of the segment under ``x`` (clamped to the first and last)."""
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
    top = _Section(_read_yaml(p), str(p))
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
        item.check_no_unknown({"length_m", "terrain", "slope_deg"})
        tid = item.integer("terrain", lo=1)
        if tid not in config.terrains:
            raise ConfigError(f"{p}: '{item.path}.terrain' = {tid} is not a known terrain "
                              f"{sorted(config.terrains)}")
        segments.append(CourseSegment(
            length=item.number("length_m", lo=0.1, hi=1000.0),
            terrain_id=tid,
            slope_deg=item.number("slope_deg", lo=-MAX_SLOPE_DEG, hi=MAX_SLOPE_DEG),
        ))
    if segments[0].length + start_x < reach:
        raise ConfigError(f"{p}: the first segment must reach x >= {reach:.3f} m (the rover's "
                          f"front wheels start at x = {max(rover.wheel_x):.3f} m)")
    return Course(name, start_x, tuple(segments))
