"""Generated courses: a documented distribution, every course valid and reproducible.

``exoter courses generate --n N --seed S --out DIR`` writes ``N`` course files drawn from
:class:`CourseDistribution`; course ``i`` depends only on ``(S, i)`` (its own
``numpy.random.default_rng([S, i])``), so any one of them is made again from its seed and
index, and the first ``n`` courses of a larger set are those of a smaller one.

The distribution (the defaults; each is a field of :class:`CourseDistribution`):

* **segments**: 2 to 4 (uniform); the rover starts ``start_x_m`` = -0.5 m into the first,
  which reaches 0.45-0.8 m ahead of it (uniform); every further segment is 0.5-1.0 m long
  (uniform): patches one to two rover lengths long (0.67 m from the front to the rear
  wheel's edge), where the choice of mode and the cost of a switch both matter. The course
  ends at the last segment's far edge (which extends beyond it).
* **terrains**: 1 to 6, uniform, each segment independently.
* **slopes**: flat with probability 0.4, else uniform between ``min_slope_deg`` (0) and the
  terrain's steepest slope, rounded to 0.5 deg: 12 deg on terrains 1-3 (the table's
  steepest), 9 on 4, 6 on 5, 3 on 6. There wheel walking, the faster mode, still climbs at
  2.9, 2.9 and 1.7 cm/s in the mode campaign; one table slope steeper it crawls (terrain 4
  at 12 deg: 1.9 cm/s, 5 at 9: 1.8, 6 at 6: 0.8), slopes of loose soil a
  traverse planner would route around. Uphill only, as the paper's BLM table is: on a
  downhill patch every selector and baseline would read the table's flat cells (clamped),
  so the table cannot tell what a mode costs there (``min_slope_deg`` < 0 generates such
  courses all the same). A segment that would repeat its predecessor's terrain and slope
  is drawn again, so every boundary is a change.
* **bends** (optional, ``bend_fraction`` 0 by default): an interior segment bends with that
  probability, by up to +-30 deg, never tighter than the course loader's smallest radius.

A generated course is a course file like any other (:func:`exoter_core.world.course.load_course`
reads it back to the same :class:`~exoter_core.world.course.Course`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from exoter_core.world.course import MIN_BEND_RADIUS_M, Course, CourseSegment

INDEX_FILE = "courses.json"  # what a generated folder was made with (not a course file)


def _default_max_up() -> dict[int, float]:
    return {1: 12.0, 2: 12.0, 3: 12.0, 4: 9.0, 5: 6.0, 6: 3.0}


@dataclass(frozen=True)
class CourseDistribution:
    min_segments: int = 2
    max_segments: int = 4
    start_x_m: float = -0.5
    first_ahead_m: tuple[float, float] = (0.45, 0.8)  # the first segment ahead of the start
    length_m: tuple[float, float] = (0.5, 1.0)  # every further segment
    terrains: tuple[int, ...] = (1, 2, 3, 4, 5, 6)
    flat_fraction: float = 0.4
    min_slope_deg: float = 0.0  # < 0: downhill patches too
    max_up_deg: Mapping[int, float] = field(default_factory=_default_max_up)
    slope_step_deg: float = 0.5
    bend_fraction: float = 0.0
    max_turn_deg: float = 30.0

    def describe(self) -> dict[str, Any]:
        out = asdict(self)
        out["max_up_deg"] = {str(k): v for k, v in self.max_up_deg.items()}
        return out


def generate_course(seed: int, index: int,
                    dist: CourseDistribution | None = None) -> Course:
    """Course ``index`` of the set of seed ``seed``."""
    d = dist or CourseDistribution()
    rng = np.random.default_rng([seed, index])
    n = int(rng.integers(d.min_segments, d.max_segments + 1))
    segments: list[CourseSegment] = []
    while len(segments) < n:
        i = len(segments)
        if i == 0:
            length = -d.start_x_m + float(rng.uniform(*d.first_ahead_m))
        else:
            length = float(rng.uniform(*d.length_m))
        terrain = int(rng.choice(d.terrains))
        slope = 0.0
        if rng.random() >= d.flat_fraction:
            up = d.max_up_deg.get(terrain, max(d.max_up_deg.values()))
            raw = float(rng.uniform(d.min_slope_deg, up))
            slope = round(raw / d.slope_step_deg) * d.slope_step_deg + 0.0  # no -0.0
        turn = 0.0
        if 0 < i < n - 1 and d.bend_fraction > 0.0 and rng.random() < d.bend_fraction:
            limit = min(d.max_turn_deg, math.degrees(length / MIN_BEND_RADIUS_M))
            turn = round(float(rng.uniform(-limit, limit)), 1)
        if segments and (segments[-1].terrain_id, segments[-1].slope_deg) == (terrain, slope):
            continue  # every boundary is a change of ground
        segments.append(CourseSegment(round(length, 3), terrain, slope, turn))
    return Course(f"gen-s{seed}-{index:04d}", d.start_x_m, tuple(segments))


def course_yaml(course: Course, header: str = "") -> str:
    """The course file of ``course`` (what :func:`~exoter_core.world.course.load_course` reads)."""
    segs = []
    for s in course.segments:
        item = {"length_m": s.length, "terrain": s.terrain_id, "slope_deg": s.slope_deg}
        if s.turn_deg:
            item["turn_deg"] = s.turn_deg
        segs.append(item)
    body = yaml.safe_dump({"name": course.name, "start_x_m": course.start_x,
                           "segments": segs}, sort_keys=False, default_flow_style=None)
    return header + body


def write_generated(out: Path, n: int, seed: int,
                    dist: CourseDistribution | None = None) -> list[Path]:
    """``n`` courses of seed ``seed`` into ``out`` (``<name>.yaml`` each) and the index
    ``courses.json``; the paths of the course files."""
    import json

    d = dist or CourseDistribution()
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for i in range(n):
        course = generate_course(seed, i, d)
        path = out / f"{course.name}.yaml"
        path.write_text(course_yaml(course, f"# generated: exoter courses generate --seed "
                                            f"{seed} (course {i})\n"))
        paths.append(path)
    (out / INDEX_FILE).write_text(json.dumps(
        {"command": f"exoter courses generate --n {n} --seed {seed}", "seed": seed, "n": n,
         "distribution": d.describe(), "courses": [p.name for p in paths]}, indent=2) + "\n")
    return paths
