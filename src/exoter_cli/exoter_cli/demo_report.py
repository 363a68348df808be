"""The traverse figures of a node-graph run (``exoter run`` with a course and baselines).

Turns the orchestration's :class:`~exoter_bringup.orchestration.summary.RunResult` (what
the orchestrating process heard on /ground_truth/odom, /ground_truth/motor_currents (the
ground truth: the figures evaluate the run), /exoter_planner/active_mode,
/exoter_slip_estimator/estimate and /exoter_mode_selector/decision) into
:class:`~exoter_cli.plots.traverse.TraverseTrace` objects and writes the PNGs of
:mod:`exoter_cli.plots.traverse` into the run's folder.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from exoter_bringup.orchestration.registry import PATH_FOLLOWER_NODE, PLANNER_NODE, SIM_NODE
from exoter_bringup.orchestration.summary import RunResult
from exoter_cli.plots.traverse import TraverseTrace, plot_traverse
from exoter_core.onboard.estimation.slip_estimate import SOURCE_MODES
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, load_blm_table
from exoter_core.world.course import load_course

LABELS = {NORMAL_DRIVING: "fixed ND", WHEEL_WALKING: "fixed WW"}


def trace_of_run(label: str, run: RunResult) -> TraverseTrace | None:
    """The trace of one run (None if it heard no true pose or no true currents); x is the
    path coordinate along the scenario's course (world x without one)."""
    if not run.poses or not run.currents:
        return None
    t = np.array([p.t_ns * 1e-9 for p in run.poses])
    xy = np.array([p.position[:2] for p in run.poses])
    course = run.scenario.course
    x = (np.array([course.progress(float(px), float(py))[0] for px, py in xy])
         if course is not None else xy[:, 0])
    ct = np.array([c.t_ns * 1e-9 for c in run.currents])
    estimates = [(e.t_ns * 1e-9, SOURCE_MODES[e.estimate.source], e.estimate.sigma)
                 for e in run.estimates
                 if e.estimate.source in SOURCE_MODES and e.estimate.valid
                 and math.isfinite(e.estimate.sigma)]
    switches = [(s.t_ns * 1e-9, s.mode) for s in run.selector_switches]
    return TraverseTrace(label, t, x, list(run.mode_timeline), ct,
                         np.array([c.current_a for c in run.currents]),
                         np.array([c.charge_as for c in run.currents]), estimates, switches,
                         xy)


def write_traverse_figures(run: RunResult) -> list[Path]:
    """The PNGs of a run with a course (and its baselines) in ``run.out_dir``; [] when the
    scenario has no course or the run heard nothing."""
    sc = run.scenario
    course_name = sc.nodes.get(SIM_NODE, {}).get("course")
    if not course_name:
        return []
    from exoter_core.config import load_project_config

    config = load_project_config(sc.config_dir)
    course = load_course(str(course_name), config)
    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    adaptive = trace_of_run("adaptive" if run.baselines else sc.name, run)
    if adaptive is None:
        return []
    baselines = [tr for mode, b in run.baselines.items()
                 if (tr := trace_of_run(LABELS.get(mode, mode), b)) is not None]
    return plot_traverse(run.out_dir, course, table, adaptive, baselines)


def aim_check(run: RunResult) -> dict | None:
    """The main job's aim against the fixed-mode baselines: the adaptive run completes the
    course, its A s/m is at most the better fixed mode's and its time at most the slower
    one's. A fixed mode that does not complete the course has no A s/m for it and counts
    as infinitely slow. None without baselines or a course end condition; ``met`` None (with
    the reason) when a baseline run failed: the aim cannot be judged without it."""
    if not run.baselines or run.completed is None:
        return None
    failed = [m for m, b in run.baselines.items() if not b.ok]
    if failed:
        return {"completed": run.completed, "met": None,
                "undecided": "; ".join(f"the {m} baseline run failed: {run.baselines[m].error}"
                                       for m in failed)}
    done = {m: b for m, b in run.baselines.items() if b.ok and b.completed}
    best = min(done, key=lambda m: done[m].as_per_m or math.inf) if done else None
    slowest = (None if len(done) < len(run.baselines) else
               max(done, key=lambda m: done[m].simulated_s))
    best_as = done[best].as_per_m if best else None
    slow_s = done[slowest].simulated_s if slowest else math.inf
    own_as = run.as_per_m if run.as_per_m is not None else math.inf
    charge_ok = run.completed and (best_as is None or own_as <= best_as)
    time_ok = run.completed and run.simulated_s <= slow_s
    return {
        "completed": run.completed,
        "better_fixed_mode": best, "better_fixed_as_per_m": best_as,
        "as_per_m_at_most_better_fixed": bool(charge_ok),
        "slower_fixed_mode": slowest or next(m for m in run.baselines if m not in done),
        "slower_fixed_duration_s": None if math.isinf(slow_s) else slow_s,
        "duration_at_most_slower_fixed": bool(time_ok),
        "met": bool(run.completed and charge_ok and time_ok),
    }


ORACLE_MARGIN = 0.15  # the aim: the adaptive run's A s/m within 15 % of the oracle's


def oracle_baseline(run: RunResult) -> dict | None:
    """The oracle on the run's course (:class:`exoter_core.evaluation.oracle.OracleSelector`: told
    the true terrain and slope under the rover, for evaluation only), driven in-process with the
    run's planner settings, sensor profile and seed, and the adaptive run's A s/m and time as ratios
    to it: the selector's quality. It steers as the run did: the planner's heading hold as its
    parameter says, the path follower if the run had one. None without a course or baselines."""
    sc = run.scenario
    sim = sc.nodes.get(SIM_NODE, {})
    if not sim.get("course") or not run.baselines:
        return None
    from exoter_core.config import load_project_config
    from exoter_core.evaluation.traverse import ORACLE, run_traverse
    from exoter_core.sensors.profile import load_sensor_profile

    config = load_project_config(sc.config_dir)
    course = load_course(str(sim["course"]), config)
    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    planner = sc.nodes.get(PLANNER_NODE, {})
    sensors = load_sensor_profile(config.config_dir, str(sim.get("sensor_profile", "")))
    hold = planner.get("heading_hold")
    o = run_traverse(config, course, ORACLE, table, None, sc.duration_s,
                     seed=int(sim.get("seed", 0)),
                     heading_hold=bool(hold) if hold is not None else None,
                     follow_path=PATH_FOLLOWER_NODE in sc.nodes,
                     accelerated_step_factor=float(planner.get("accelerated_step_factor", 1.0)),
                     accelerated_step_every=int(planner.get("accelerated_step_every", 0)),
                     sensors=sensors)
    out = {"in_process": True, "sensor_profile": sensors.name, "completed": o.completed,
           "ended_by": o.ended_by, "distance_m": round(o.distance_m, 4),
           "duration_s": round(o.duration_s, 2), "charge_as": round(o.charge_as, 2),
           "as_per_m": round(o.as_per_m, 3) if o.completed else None,
           "mode_switches": [{"t_s": round(d.t, 2), "to": d.mode, "reason": d.reason}
                             for d in o.switches]}
    if o.completed and run.completed and run.as_per_m is not None:
        out["adaptive_as_per_m_ratio"] = round(run.as_per_m / o.as_per_m, 3)
        out["adaptive_duration_ratio"] = round(run.simulated_s / o.duration_s, 3)
        out["adaptive_within_15_percent_of_oracle"] = bool(
            run.as_per_m <= (1.0 + ORACLE_MARGIN) * o.as_per_m)
    return out


def add_to_summary(run: RunResult, figures: list[Path], aim: dict | None,
                   oracle: dict | None = None) -> None:
    """``figures`` (relative to the run folder), ``aim`` and ``oracle`` into its
    summary.json."""
    import json

    data = json.loads(run.summary_path.read_text())
    data["figures"] = [str(p.relative_to(run.out_dir)) for p in figures]
    data["aim"] = aim
    if oracle is not None:
        data["oracle"] = oracle
    run.summary_path.write_text(json.dumps(data, indent=2) + "\n")
