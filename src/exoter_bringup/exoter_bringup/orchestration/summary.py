"""What a scenario run leaves behind: :class:`RunResult` and ``summary.json``.

For plots a :class:`RunResult` keeps what the run's observer heard within the run (up to
the end of the run, ``duration_s`` or the stop condition): ``poses`` (/ground_truth/odom),
``currents`` (/ground_truth/motor_currents: the true total current and charge; the figures of
a run are ground truth, not what the rover's sensors saw), ``estimates``
(/exoter_slip_estimator/estimate),
``decisions`` and ``selector_switches`` (/exoter_mode_selector/decision), ``mode_timeline`` (the
planner's active mode from t = 0 on) and, after a run with baselines, ``baselines`` (mode ->
the baseline's RunResult).
"""

from __future__ import annotations

import bisect
import json
import math
import signal
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from exoter_bringup.orchestration.observer import (
    CurrentSample,
    DecisionSample,
    EstimateSample,
    Pose,
    SelectorSwitch,
)
from exoter_bringup.orchestration.scenario import Event, Scenario
from exoter_core.onboard.estimation.slip_estimation import yaw_of
from exoter_core.tick_timing import TimingSummary
from exoter_core.world.course import Course

SUMMARY_FILE = "summary.json"
ENDED_BY = ("duration", "course_end", "no_progress")  # why a run ended (None: it failed)


def steady_real_time_factor(t_ns: list[int], wall_s: list[float]) -> float | None:
    """The real-time factor over the second half of a run in simulated time: from the first
    pose at or after half its last stamp to its last pose, by their arrival (wall) times, so
    the start (discovery settling, the gait engaging, the caches filling) is out; None with
    fewer than two poses there or no wall time between them."""
    if len(t_ns) < 2 or len(t_ns) != len(wall_s):
        return None
    half = t_ns[-1] / 2
    first = next(i for i, t in enumerate(t_ns) if t >= half)
    simulated, wall = (t_ns[-1] - t_ns[first]) * 1e-9, wall_s[-1] - wall_s[first]
    return simulated / wall if simulated > 0 and wall > 0 else None


@dataclass
class NodeRecord:
    """One node of the run (a process of its own, or one it shares)."""

    name: str
    package: str
    executable: str
    log: Path
    params: dict[str, Any] = field(default_factory=dict)  # the -p overrides it was started with
    pid: int | None = None
    exit_code: int | None = None  # None: never started, or still unknown
    died: bool = False  # exited on its own during the run (not stopped by the run)
    last_log_lines: list[str] = field(default_factory=list)
    last_log_of: Path | None = None  # the log they are the last lines of
    # when it shared a process (exoter_node_container): that process's name ('a+b') and its
    # whole log (``log`` then holds this node's lines of it)
    process: str | None = None
    process_log: Path | None = None

    def as_json(self, out_dir: Path) -> dict[str, Any]:
        return {"package": self.package, "executable": self.executable, "params": self.params,
                "process": self.process,
                "process_log": None if self.process_log is None
                else _relative(self.process_log, out_dir),
                "pid": self.pid,
                "exit_code": self.exit_code, "exit": describe_exit(self.exit_code),
                "died": self.died, "log": _relative(self.log, out_dir),
                "last_log_lines": self.last_log_lines,
                "last_log_of": None if self.last_log_of is None
                else _relative(self.last_log_of, out_dir)}


@dataclass(frozen=True)
class ModeSwitch:
    t_s: float | None  # simulation time of the planner step that switched (None: unknown)
    from_mode: str
    to_mode: str
    x_m: float | None = None  # true base_link x at the switch (the nearest ground-truth pose)
    reason: str | None = None  # the selector's reason (None: no selector, or none found)

    def as_json(self, with_reason: bool = False) -> dict[str, Any]:
        out = {"t_s": self.t_s, "from": self.from_mode, "to": self.to_mode,
               "x_m": _rounded(self.x_m, 6)}
        if with_reason:
            out["reason"] = self.reason
        return out


@dataclass(frozen=True)
class SentEvent:
    event: Event
    sent_at_s: float  # simulation time when it was sent (the latest /ground_truth/odom stamp)

    def as_json(self) -> dict[str, Any]:
        return {**self.event.as_json(), "sent_at_s": self.sent_at_s}


@dataclass
class RunResult:
    """The outcome of :func:`run_scenario`; ``summary.json`` holds :meth:`as_json`."""

    scenario: Scenario
    out_dir: Path
    domain_id: int | None  # None: the run never got one
    ok: bool = False
    error: str | None = None
    failed_node: str | None = None
    simulated_s: float = 0.0
    wall_time_s: float = 0.0
    real_time_factor: float | None = None
    # the same over the run's second half in simulated time (steady_real_time_factor)
    steady_real_time_factor: float | None = None
    start_pose: Pose | None = None
    final_pose: Pose | None = None
    initial_mode: str | None = None
    mode_switches: list[ModeSwitch] = field(default_factory=list)
    events_sent: list[SentEvent] = field(default_factory=list)
    nodes: dict[str, NodeRecord] = field(default_factory=dict)
    bag_dir: Path | None = None
    ended_by: str | None = None  # one of ENDED_BY; None if the run failed
    # what the observer heard within the run, for plots
    poses: list[Pose] = field(default_factory=list)
    currents: list[CurrentSample] = field(default_factory=list)
    estimates: list[EstimateSample] = field(default_factory=list)
    decisions: list[DecisionSample] = field(default_factory=list)
    selector_switches: list[SelectorSwitch] = field(default_factory=list)
    baselines: dict[str, RunResult] = field(default_factory=dict)  # mode -> its run
    # the observer's wall time in spin_once, its callbacks and its checks over the run
    observer_timing: TimingSummary | None = None

    @property
    def completed(self) -> bool | None:
        """Whether the rover reached the end of the course; None if that was not asked."""
        if not self.scenario.stop_when.course_end:
            return None
        return self.ended_by == "course_end"

    @property
    def charge_as(self) -> float | None:
        """Total motor charge over the run (A s): the last true charge minus the first."""
        if not self.currents:
            return None
        return self.currents[-1].charge_as - self.currents[0].charge_as

    @property
    def as_per_m(self) -> float | None:
        """Charge per metre travelled (A s/m); None without charge or distance."""
        charge, distance = self.charge_as, self.distance_m
        if charge is None or distance is None or distance <= 0.0:
            return None
        return charge / distance

    @property
    def mode_timeline(self) -> list[tuple[float, str]]:
        """(t_s, mode) from t = 0: the initial mode, then each timed switch; a mode that
        lasted no time is left out (a planner started in wheel walking reports normal driving
        until its first step, at t = 0, enters the gait)."""
        if self.initial_mode is None:
            return []
        timeline = [(0.0, self.initial_mode)]
        for switch in self.mode_switches:
            if switch.t_s is None:
                continue
            if switch.t_s <= timeline[-1][0]:
                timeline.pop()
            timeline.append((switch.t_s, switch.to_mode))
        return timeline

    @property
    def distance_m(self) -> float | None:
        """With a course: the path length along its centreline covered from the first to
        the last true pose (/ground_truth/odom) within the run; without one, the planar
        distance between those poses."""
        if self.start_pose is None or self.final_pose is None:
            return None
        (x0, y0, _), (x1, y1, _) = self.start_pose.position, self.final_pose.position
        course = self.scenario.course
        if course is not None:
            return course.progress(x1, y1)[0] - course.progress(x0, y0)[0]
        return math.hypot(x1 - x0, y1 - y0)

    @property
    def cross_track_m(self) -> tuple[float, float] | None:
        """(max |e|, RMS e) of base_link's true distance e from the course's centreline over
        the run's poses; None without a course or poses."""
        course = self.scenario.course
        if course is None or not self.poses:
            return None
        errors = [course.progress(p.position[0], p.position[1])[1] for p in self.poses]
        return (max(abs(e) for e in errors),
                math.sqrt(sum(e * e for e in errors) / len(errors)))

    @property
    def exit_codes(self) -> dict[str, int | None]:
        return {name: rec.exit_code for name, rec in self.nodes.items()}

    @property
    def summary_path(self) -> Path:
        return self.out_dir / SUMMARY_FILE

    def as_json(self) -> dict[str, Any]:
        sc = self.scenario
        return {
            "scenario": {"name": sc.name, "file": sc.source, "description": sc.description,
                         "duration_s": sc.duration_s, "record": sc.record,
                         "nodes": sc.nodes, "events": [e.as_json() for e in sc.events],
                         "stop_when": sc.stop_when.as_json(), "baselines": list(sc.baselines),
                         "baseline_of": sc.baseline_of,
                         "processes": [list(g) for g in sc.processes]},
            "ok": self.ok,
            "error": self.error,
            "failed_node": self.failed_node,
            "domain_id": self.domain_id,
            "duration_s": round(self.simulated_s, 9),
            "wall_time_s": round(self.wall_time_s, 3),
            "real_time_factor": _rounded(self.real_time_factor, 3),
            "steady_real_time_factor": _rounded(self.steady_real_time_factor, 3),
            "ended_by": self.ended_by,
            "completed": self.completed,
            "distance_m": _rounded(self.distance_m, 6),
            **self._cross_track_json(),
            "charge_as": _rounded(self.charge_as, 6),
            "as_per_m": _rounded(self.as_per_m, 6),
            "start_pose": _pose_json(self.start_pose),
            "final_pose": _pose_json(self.final_pose),
            "initial_mode": self.initial_mode,
            "mode_switches": [s.as_json(with_reason=sc.has_selector)
                              for s in self.mode_switches],
            "events_sent": [e.as_json() for e in self.events_sent],
            "exit_codes": self.exit_codes,
            "nodes": {name: rec.as_json(self.out_dir) for name, rec in self.nodes.items()},
            "bag": _relative(self.bag_dir, self.out_dir) if self.bag_dir else None,
            "baselines": {mode: base.brief_json(self.out_dir)
                          for mode, base in self.baselines.items()},
        }

    def brief_json(self, relative_to: Path) -> dict[str, Any]:
        """The figures of this run for the summary of the run it is a baseline of."""
        return {"ok": self.ok, "error": self.error,
                "distance_m": _rounded(self.distance_m, 6),
                **self._cross_track_json(),
                "duration_s": round(self.simulated_s, 9),
                "charge_as": _rounded(self.charge_as, 6), "as_per_m": _rounded(self.as_per_m, 6),
                "completed": self.completed, "ended_by": self.ended_by,
                "summary": _relative(self.summary_path, relative_to)}

    def _cross_track_json(self) -> dict[str, float | None]:
        xt = self.cross_track_m
        return {"max_cross_track_m": _rounded(xt[0], 6) if xt else None,
                "rms_cross_track_m": _rounded(xt[1], 6) if xt else None}

    def write(self) -> Path:
        self.summary_path.write_text(json.dumps(self.as_json(), indent=2) + "\n")
        return self.summary_path


def mode_switches(active_modes: list[str], gait_switches: list[tuple[int, str]],
                  end_ns: int) -> tuple[str | None, list[ModeSwitch]]:
    """The initial mode and the switches seen on /exoter_planner/active_mode up to ``end_ns``.

    Each switch is timed by the first /exoter_planner/gait_state (stamped with the planner's step)
    that reports the new mode; the planner publishes both in the same step.
    """
    if not active_modes:
        return None, []
    timed = list(gait_switches)
    if timed and timed[0][1] == active_modes[0]:
        timed = timed[1:]  # the planner's first step, in its initial mode
    switches, j = [], 0
    for prev, new in zip(active_modes, active_modes[1:], strict=False):
        while j < len(timed) and timed[j][1] != new:
            j += 1
        t_ns = timed[j][0] if j < len(timed) else None
        j += 1
        if t_ns is not None and t_ns > end_ns:
            break
        switches.append(ModeSwitch(None if t_ns is None else t_ns * 1e-9, prev, new))
    return active_modes[0], switches


def annotate_switches(switches: list[ModeSwitch], poses: list[Pose],
                      selector_switches: list[SelectorSwitch] | None = None,
                      course: Course | None = None) -> list[ModeSwitch]:
    """``switches`` with ``x_m`` (base_link's position along ``course`` at the pose nearest in
    time: world x on a straight course or without one) and, given the selector's switched
    decisions, ``reason``: that of the latest one at or before the switch whose mode is the
    new mode."""
    times = [p.t_ns for p in poses]
    out = []
    for sw in switches:
        if sw.t_s is None:
            out.append(sw)
            continue
        t_ns = int(round(sw.t_s * 1e9))
        x_m = None
        if poses:
            i = bisect.bisect_left(times, t_ns)
            near = min((j for j in (i - 1, i) if 0 <= j < len(poses)),
                       key=lambda j: abs(times[j] - t_ns))
            x, y, _z = poses[near].position
            x_m = course.progress(x, y)[0] if course is not None else x
        reason = None
        if selector_switches is not None:
            before = [d for d in selector_switches if d.mode == sw.to_mode and d.t_ns <= t_ns]
            if before:
                reason = sorted(before, key=lambda d: d.t_ns)[-1].reason
        out.append(replace(sw, x_m=x_m, reason=reason))
    return out


def describe_exit(code: int | None) -> str:
    if code is None:
        return "not started"
    if code < 0:
        try:
            name = signal.Signals(-code).name
        except ValueError:
            name = f"signal {-code}"
        return f"killed by {name} (exit code {code})"
    return "exited normally" if code == 0 else f"exited with code {code}"


def _pose_json(pose: Pose | None) -> dict[str, Any] | None:
    if pose is None:
        return None
    x, y, z = pose.position
    qx, qy, qz, qw = pose.orientation_xyzw
    yaw = math.degrees(yaw_of(pose.orientation_xyzw))
    return {"t_s": pose.t_ns * 1e-9, "x": x, "y": y, "z": z, "yaw_deg": yaw,
            "orientation_xyzw": [qx, qy, qz, qw]}


def _rounded(value: float | None, digits: int) -> float | None:
    return None if value is None else round(value, digits)


def _relative(path: Path, base: Path) -> str:
    try:
        return str(path.relative_to(base))
    except ValueError:
        return str(path)
