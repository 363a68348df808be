"""``exoter sweep-vo``: the visual-odometry sensitivity sweep on a course (in-process).

The adaptive selector on the course with the VO's errors x0.5 .. x4 and its rate 0.05 .. 2 Hz
(:mod:`exoter_core.evaluation.vo_sweep`), for each of the estimator's normal-driving sources
(``--nd-sources``), beside the oracle and the fixed modes; writes
``sweep.csv``, ``sweep.json`` and ``vo_sweep.png`` into ``--out``.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
from pathlib import Path
from typing import Any

from exoter_cli.args import UsageError, add_drive_model, finite, load_config, no_repeats


def add_commands(sub: Any) -> None:
    p = sub.add_parser(
        "sweep-vo", help="visual-odometry sensitivity sweep of the adaptive selector on a course",
        description="Drive a course in-process with the adaptive mode selector while the "
        "visual odometry's errors are scaled (x0.5, x1, x2, x4) and its rate changed (0.05, "
        "0.1, 0.2, 0.5, 1, 2 Hz), for each normal-driving source of the estimator, beside the "
        "oracle and the fixed modes; writes sweep.csv, sweep.json "
        "and vo_sweep.png into --out.")
    p.add_argument("--out", required=True, help="folder for the results (made if missing)")
    p.add_argument("--course", default="demo", help="a course name or file (default demo)")
    p.add_argument("--sensor-profile", default="",
                   help="the profile swept (default: config/sensors.yaml's default_profile)")
    p.add_argument("--max-duration", type=finite(float, 1.0, 3600.0), default=400.0)
    p.add_argument("--seed", type=finite(int, 0), default=0)
    p.add_argument("--nd-sources", nargs="+", choices=("window", "filter"),
                   default=["window", "filter"],
                   help="the estimator's normal-driving sources of the adaptive runs (default "
                   "both: Eq. 1 over a window, and the localization filter)")
    p.add_argument("--workers", type=finite(int, 1, 64), default=2)
    p.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(p)
    p.set_defaults(func=cmd_sweep_vo)


def cmd_sweep_vo(args: argparse.Namespace) -> int:
    from exoter_cli.campaign_exec import TaskFailure, run_tasks
    from exoter_cli.commands.traverse import selector_settings, selector_switch_costs
    from exoter_cli.plots.sweep import plot_vo_sweep
    from exoter_core.evaluation.vo_sweep import sweep_points, sweep_task
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, load_blm_table
    from exoter_core.sensors.profile import load_sensor_profile
    from exoter_core.world.course import load_course

    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder")
    config = load_config(args)
    course = load_course(args.course, config)
    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    profile = load_sensor_profile(config.config_dir, args.sensor_profile)
    if profile.visual_odometry.ideal:
        raise UsageError(f"--sensor-profile {profile.name}: its visual odometry is ideal, "
                         "there is nothing to scale")
    settings = selector_settings(config.config_dir)
    switch_costs = selector_switch_costs(config.config_dir, settings)
    no_repeats("--nd-sources", args.nd_sources)
    points = sweep_points(profile, tuple(args.nd_sources))
    results = run_tasks(sweep_task, (config, course, table, correction, settings,
                                     switch_costs, profile,
                                     args.max_duration, args.seed), points, args.workers,
                        label="sweep-vo")
    failed = [r for r in results if isinstance(r, TaskFailure)]
    for f in failed:
        print(f"error: task {f.task} crashed: {f.error}")
    if failed:
        return 1
    out.mkdir(parents=True, exist_ok=True)
    rows = [{"mode": r.point.mode,
             "nd_source": r.point.nd_source if r.point.mode == "adaptive" else "",
             "vo_error_scale": r.point.error_scale,
             "vo_rate_hz": r.point.rate_hz, "ended_by": r.ended_by,
             "distance_m": round(r.distance_m, 4), "time_s": round(r.duration_s, 2),
             "charge_as": round(r.charge_as, 2),
             "as_per_m": round(r.as_per_m, 3) if math.isfinite(r.as_per_m) else math.inf,
             "switches": r.switches,
             "switch_times_s": " ".join(f"{t:g}" for t in r.switch_times_s),
             "switch_x_m": " ".join(f"{x:g}" for x in r.switch_x_m)} for r in results]
    with open(out / "sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    (out / "sweep.json").write_text(json.dumps({
        "course": course.name, "sensor_profile": profile.name, "seed": args.seed,
        "rows": rows}, indent=2, default=float) + "\n")
    print(f"{'mode':<16}{'ND':>8}{'VO x':>6}{'Hz':>6}{'ended by':>13}{'time s':>9}{'A s':>9}"
          f"{'A s/m':>9}{'switches':>10}")
    for r in rows:
        print(f"{r['mode']:<16}{r['nd_source']:>8}{r['vo_error_scale']:>6g}{r['vo_rate_hz']:>6g}"
              f"{r['ended_by']:>13}{r['time_s']:>9.1f}{r['charge_as']:>9.1f}"
              f"{r['as_per_m']:>9.2f}{r['switches']:>10}")
    for p in (out / "sweep.csv", out / "sweep.json", plot_vo_sweep(out, rows)):
        print(f"wrote {p}")
    return 0
