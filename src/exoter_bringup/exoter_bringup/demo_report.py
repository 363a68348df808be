"""The traverse figures of a node-graph run (``exoter run`` with a course and baselines).

Turns the orchestration's :class:`~exoter_bringup.orchestration.summary.RunResult` (what
the orchestrating process heard on /odom, /motor_currents, /planner/active_mode,
/slip_estimator/estimate and /mode_selector/decision) into
:class:`~exoter_bringup.traverse_plots.TraverseTrace` objects and writes the PNGs of
:mod:`exoter_bringup.traverse_plots` into the run's folder.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from exoter_core.blm_table import load_blm_table
from exoter_core.course import load_course
from exoter_core.gait import NORMAL_DRIVING, WHEEL_WALKING

from .orchestration.registry import SIM_NODE
from .orchestration.summary import RunResult
from .traverse_plots import TraverseTrace, plot_traverse

LABELS = {NORMAL_DRIVING: "fixed ND", WHEEL_WALKING: "fixed WW"}
SOURCE_MODES = {"normal_driving": NORMAL_DRIVING, "wheel_walking_step": WHEEL_WALKING}


def trace_of_run(label: str, run: RunResult) -> TraverseTrace | None:
    """The trace of one run (None if it heard no /odom or no /motor_currents)."""
    if not run.poses or not run.currents:
        return None
    t = np.array([p.t_ns * 1e-9 for p in run.poses])
    x = np.array([p.position[0] for p in run.poses])
    ct = np.array([c.t_ns * 1e-9 for c in run.currents])
    estimates = []
    for e in run.estimates:
        v = e.values
        mode = SOURCE_MODES.get(v.get("source", ""))
        try:
            sigma = float(v.get("sigma", "nan"))
        except ValueError:
            continue
        if mode and v.get("valid") == "true" and math.isfinite(sigma):
            estimates.append((e.t_ns * 1e-9, mode, sigma))
    switches = [(s.t_ns * 1e-9, s.mode) for s in run.selector_switches]
    return TraverseTrace(label, t, x, list(run.mode_timeline), ct,
                         np.array([c.current_a for c in run.currents]),
                         np.array([c.charge_as for c in run.currents]), estimates, switches)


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
    table = load_blm_table(config.config_dir / "blm_table.yaml")
    adaptive = trace_of_run("adaptive" if run.baselines else sc.name, run)
    if adaptive is None:
        return []
    baselines = [tr for mode, b in run.baselines.items()
                 if (tr := trace_of_run(LABELS.get(mode, mode), b)) is not None]
    return plot_traverse(run.out_dir, course, table, adaptive, baselines)
