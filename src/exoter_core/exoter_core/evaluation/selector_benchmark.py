"""The selector benchmark's runs: every selector on every course, in-process.

One task is (course, selector, seed): the course driven by
:func:`exoter_core.evaluation.traverse.run_traverse`, the same cores as the node graph (sensors of
the benchmark's profile, the planner, the slip estimator's pipeline, the onboard pose and the path
follower), with the selector of :mod:`exoter_core.evaluation.selector_registry`. Its record
(:func:`run_record`) holds what the report needs, from the ground truth: completed or not and why it
ended, distance along the centreline, time, charge, A s/m (:mod:`exoter_core.cost`) and every switch
with its place and reason. Records are plain JSON-able dicts with no wall-clock time in them, so the
same task gives the same bytes on any executor (a local pool or a Dask cluster).

A run ends at the course's end; after ``no_progress_s`` without progress; when an onboard
selector stops the rover; or at the course's time limit, its length at ``min_speed_mps``
(1 cm/s, an eighth of the planned speed), but at least ``min_time_s``. Only a run that reaches
the end completes the course.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.selector_registry import SelectorInputs, make_selector
from exoter_core.evaluation.traverse import run_traverse
from exoter_core.onboard.estimation.slip_correction import SlipCorrection
from exoter_core.sensors.profile import SensorProfile
from exoter_core.world.course import Course

MIN_SPEED_MPS = 0.01
MIN_TIME_S = 60.0
NO_PROGRESS_S = 30.0


@dataclass(frozen=True)
class BenchmarkSetup:
    """Everything a task needs besides itself (sent once to each worker)."""

    config: ProjectConfig
    inputs: SelectorInputs
    correction: SlipCorrection
    sensors: SensorProfile
    estimator: dict[str, float] = field(default_factory=dict)
    min_speed_mps: float = MIN_SPEED_MPS
    min_time_s: float = MIN_TIME_S
    no_progress_s: float = NO_PROGRESS_S

    def time_limit(self, course: Course) -> float:
        return max(self.min_time_s, course.end_x / self.min_speed_mps)


@dataclass(frozen=True)
class BenchmarkTask:
    course: Course
    selector: str
    seed: int

    @property
    def key(self) -> str:
        """The record's file stem: course, selector (an import path made file-safe), seed."""
        safe = "".join(c if c.isalnum() or c in "-_." else "-" for c in self.selector)
        return f"{self.course.name}__{safe}__s{self.seed}"

    def __str__(self) -> str:  # how a crashed task is named
        return f"course {self.course.name}, selector {self.selector}, seed {self.seed}"


def _finite(value: float) -> float | None:
    return float(value) if math.isfinite(value) else None


def course_record(course: Course) -> dict[str, Any]:
    return {"name": course.name, "start_x_m": course.start_x, "end_x_m": course.end_x,
            "segments": [{"length_m": s.length, "terrain": s.terrain_id,
                          "slope_deg": s.slope_deg, "turn_deg": s.turn_deg}
                         for s in course.segments]}


def run_record(setup: BenchmarkSetup, task: BenchmarkTask) -> dict[str, Any]:
    """Run ``task`` and return its record (module docstring)."""
    config = setup.config
    selector = make_selector(task.selector, setup.inputs, task.course)
    plan = getattr(selector, "plan", None)
    run = run_traverse(config, task.course, task.selector, setup.inputs.table, setup.correction,
                       setup.time_limit(task.course), no_progress_s=setup.no_progress_s,
                       seed=task.seed, sensors=setup.sensors, estimator=setup.estimator,
                       selector=selector)
    rate = config.locomotion.planner.control_rate
    switches = []
    for d in run.switches:
        i = min(int(round(d.t * rate)), len(run.path_s) - 1)
        switches.append({"t_s": round(d.t, 4), "x_m": round(float(run.path_s[i]), 4),
                         "to": d.mode, "reason": d.reason})
    return {
        "course": task.course.name, "selector": task.selector, "seed": task.seed,
        "completed": run.completed, "ended_by": run.ended_by, "error": None,
        "distance_m": run.distance_m, "duration_s": run.duration_s,
        "charge_as": run.charge_as, "as_per_m": _finite(run.as_per_m),
        "max_cross_track_m": run.max_cross_track_m,
        "accelerated_step_requests": sum(1 for d in run.decisions if d.request_step),
        "switches": switches, "course_def": course_record(task.course),
        "planned_charge_as": _finite(plan.expected_charge_as) if plan is not None else None,
    }


def crash_record(task: BenchmarkTask, error: str) -> dict[str, Any]:
    """The record of a task that raised: named in the report, no figures."""
    return {"course": task.course.name, "selector": task.selector, "seed": task.seed,
            "completed": False, "ended_by": "crashed", "error": error, "distance_m": None,
            "duration_s": None, "charge_as": None, "as_per_m": None,
            "max_cross_track_m": None, "accelerated_step_requests": 0, "switches": [],
            "course_def": course_record(task.course), "planned_charge_as": None}
