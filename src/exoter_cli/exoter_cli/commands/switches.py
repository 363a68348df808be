"""``exoter campaign switches``: what a mode switch costs per terrain, measured
(in-process, :mod:`exoter_core.onboard.selection.switch_costs`)."""

from __future__ import annotations

import argparse
import datetime
import os
import sys
from pathlib import Path

from exoter_cli.args import finite, load_config, no_repeats, refuse_partial_write, shown


def cmd_campaign_switches(args: argparse.Namespace) -> int:
    from exoter_cli.campaign_exec import TaskFailure, run_tasks
    from exoter_cli.campaign_output import checked_terrains, git_commit, print_install
    from exoter_cli.csv_table import write_csv
    from exoter_core.evaluation.switch_campaign import (
        SWITCH_AT_S,
        SWITCH_REPS,
        WINDOW_S,
        run_switch_task,
        switch_costs,
        switch_tasks,
    )
    from exoter_core.onboard.selection.switch_costs import (
        DIRECTIONS,
        SWITCH_COSTS_FILE,
        save_switch_costs,
    )

    config = load_config(args)
    terrains = checked_terrains(config, args.terrains)
    no_repeats("--terrains", terrains)
    installed = config.config_dir / SWITCH_COSTS_FILE
    if args.write:
        partial = []
        if sorted(terrains) != sorted(config.terrains):
            partial.append(f"--terrains {shown(terrains)} (full: {shown(sorted(config.terrains))})")
        if args.reps != SWITCH_REPS:
            partial.append(f"--reps {args.reps} (full: {SWITCH_REPS})")
        refuse_partial_write(str(installed), partial)
    tasks = switch_tasks(terrains, args.reps)
    results = run_tasks(run_switch_task, (config,), tasks, args.workers, args.scheduler,
                        label="campaign switches")
    failed = [r for r in results if isinstance(r, TaskFailure)]
    for f in failed:
        print(f"error: task {f.task} crashed: {f.error}", file=sys.stderr)
    if failed:
        print(f"no switch costs written ({len(failed)} run(s) crashed); {installed.parent} "
              "left as it is", file=sys.stderr)
        return 1
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = [r.row() for r in results]
    write_csv(out / "switch_runs.csv", list(rows[0]), rows)
    costs = switch_costs(results)
    measured = {(c.terrain, c.from_mode, c.to_mode) for c in costs}
    missing = [f"terrain {t} {a} -> {b}" for t in terrains for a, b in DIRECTIONS
               if (t, a, b) not in measured]
    if missing:  # the target mode made no progress in its reference run
        print(f"error: no switch cost for {', '.join(missing)}: the target mode made no "
              f"progress there; no table written, {installed.parent} left as it is",
              file=sys.stderr)
        return 1
    table_rows = [{"terrain": c.terrain, "from": c.from_mode, "to": c.to_mode,
                   "charge_as": c.charge_as, "time_s": c.time_s,
                   "transition_s": c.transition_s, "reps": c.reps} for c in costs]
    write_csv(out / "switch_costs.csv", list(table_rows[0]), table_rows)
    provenance = {"date": datetime.date.today().isoformat(), "commit": git_commit(),
                  "command": "exoter campaign switches",
                  "protocol": {"terrains": terrains, "slope_deg": 0.0, "reps": args.reps,
                               "switch_at_s": SWITCH_AT_S, "window_s": WINDOW_S,
                               "drive_model": config.rover.drive_model}}
    targets = [out / SWITCH_COSTS_FILE, *([installed] if args.write else [])]
    for path in targets:
        save_switch_costs(path, provenance, costs)
    print(f"{'terrain':>7}  {'switch':<8}{'charge A s':>11}{'time s':>8}{'transition s':>14}")
    short = {"normal_driving": "ND", "wheel_walking": "WW"}
    for c in costs:
        print(f"{c.terrain:>7}  {short[c.from_mode] + '->' + short[c.to_mode]:<8}"
              f"{c.charge_as:>11.2f}{c.time_s:>8.2f}{c.transition_s:>14.2f}")
    for p in (out / "switch_runs.csv", out / "switch_costs.csv", out / SWITCH_COSTS_FILE):
        print(f"wrote {p}")
    print_install(installed, out / SWITCH_COSTS_FILE, args.write)
    return 0


def add_switches_command(kinds: argparse._SubParsersAction) -> None:
    from exoter_core.evaluation.switch_campaign import SWITCH_AT_S, SWITCH_REPS, WINDOW_S

    m = kinds.add_parser(
        "switches", help="what a mode switch costs per terrain (charge and time), measured",
        description=f"Per terrain on flat ground and per direction (ND -> WW, WW -> ND): a run "
        f"switching at {SWITCH_AT_S:g} s against a run of the target mode alone, paired by seed; "
        f"the switch's charge and time beyond the target mode's steady cost over the "
        f"{WINDOW_S:g} s after it (exoter_core/onboard/selection/switch_costs.py).")
    m.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    m.add_argument("--out", required=True, help="folder for the CSVs and switch_costs.yaml")
    m.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    m.add_argument("--reps", type=finite(int, 1, 100), default=SWITCH_REPS,
                   help=f"seeds per terrain and direction (default {SWITCH_REPS})")
    m.add_argument("--workers", type=finite(int, 1, 256), default=os.cpu_count() or 1)
    m.add_argument("--scheduler", default=None,
                   help="address of a Dask distributed scheduler to run the tasks on")
    m.add_argument("--write", action="store_true",
                   help="also install the table as config/switch_costs.yaml (only with the "
                        "full protocol: all terrains, the default reps)")
    m.set_defaults(func=cmd_campaign_switches)
