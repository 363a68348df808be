"""`exoter audit currents`: where each mode's motor current goes, by drive group and cause."""

from __future__ import annotations

import argparse
import csv
import json
import time
from pathlib import Path

from exoter_cli.args import UsageError, add_drive_model, finite, load_config, no_repeats, shown

MODES = ("normal_driving", "wheel_walking")


def cmd_audit_currents(args: argparse.Namespace) -> int:
    config = load_config(args)
    for t in args.terrains:
        config.terrain(t)
    no_repeats("--terrains", args.terrains)
    no_repeats("--slopes", args.slopes)
    no_repeats("--modes", args.modes)
    if args.drive_model is not None and args.drive_models:
        raise UsageError("give --drive-model or --drive-models, not both")
    models = args.drive_models or [config.rover.drive_model]
    no_repeats("--drive-models", models)
    rate = config.locomotion.planner.control_rate
    end = round(args.duration * rate) / rate  # the runs advance in whole control periods
    if args.measure_from > end - 1.0 / rate:
        raise UsageError(f"--measure-from {args.measure_from:g} s must be below --duration "
                         f"{args.duration:g} s by a control period at least (the run ends at "
                         f"{end:g} s)")
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {args.out}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"--out {args.out}: cannot create it ({exc.strerror})") from exc

    from exoter_cli.plots.audit import plot_current_audit
    from exoter_core.config import with_drive_model
    from exoter_core.evaluation.current_audit import CAUSES, AuditCase, audit_run, groups_of

    rows, summary = [], []
    t0 = time.perf_counter()
    for model in models:
        cfg = with_drive_model(config, model)
        for terrain in args.terrains:
            for slope in args.slopes:
                for mode in args.modes:
                    totals = audit_run(cfg, AuditCase(terrain, slope, mode), args.duration,
                                       args.measure_from, args.seed)
                    allocated = sum(totals.charge.values())
                    for group in groups_of([totals]):
                        for cause in CAUSES:
                            rows.append({
                                "drive_model": model, "terrain": terrain, "slope_deg": slope,
                                "mode": mode, "group": group, "cause": cause,
                                "mean_current_a": round(totals.mean_current(group, cause), 5),
                            })
                    d = totals.duration
                    summary.append({
                        "drive_model": model, "terrain": terrain, "slope_deg": slope,
                        "mode": mode, "duration_s": round(d, 4),
                        "mean_current_a": round(totals.measured_charge / d, 5),
                        "allocated_current_a": round(allocated / d, 5),
                        "speed_mps": round(totals.distance / d, 5),
                        "as_per_m": (round(totals.measured_charge / totals.distance, 3)
                                     if totals.distance > 1e-3 else None),
                        "interaction_force_n": round(totals.interaction_force / d, 4),
                        "contact_force_n": round(totals.contact_force / d, 4),
                        "at_current_limit_s": {g: round(v, 3) for g, v
                                               in sorted(totals.saturated.items())},
                    })
                    print(f"{model:13s} terrain {terrain} slope {slope:g} {mode:14s} "
                          f"{totals.measured_charge / d:6.3f} A  "
                          f"{totals.distance / d:.4f} m/s  interaction "
                          f"{totals.interaction_force / d:5.2f} N of "
                          f"{totals.contact_force / d:5.2f} N", flush=True)
    with open(out / "current_audit.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    meta = {"command": "exoter audit currents " + " ".join(_argv(args)),
            "duration_s": args.duration, "measure_from_s": args.measure_from,
            "seed": args.seed, "runs": summary}
    (out / "current_audit.json").write_text(json.dumps(meta, indent=1) + "\n")
    figure = plot_current_audit(out / "current_audit.png", rows, summary)
    print(f"wrote {out / 'current_audit.csv'}, {out / 'current_audit.json'}, {figure} "
          f"({time.perf_counter() - t0:.0f} s)")
    return 0


def _argv(args: argparse.Namespace) -> list[str]:
    parts = ["currents", "--out", str(args.out), "--terrains", shown(args.terrains),
             "--slopes", shown(args.slopes), "--modes", shown(args.modes)]
    if args.drive_models:
        parts += ["--drive-models", shown(args.drive_models)]
    return parts


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("audit", help="audits of the physics: where the motor current goes")
    asub = p.add_subparsers(dest="audit", required=True)
    c = asub.add_parser("currents", help="each mode's current by drive group and cause")
    c.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(c)
    from exoter_core.config import DRIVE_MODELS

    c.add_argument("--drive-models", nargs="+", choices=DRIVE_MODELS, default=None,
                   help="audit each of these drive models (default: the config's)")
    c.add_argument("--out", required=True, help="folder for the CSV, the JSON and the figure")
    c.add_argument("--terrains", type=finite(int, 1), nargs="+", default=[1, 4, 6])
    c.add_argument("--slopes", type=finite(float, -30.0, 30.0), nargs="+", default=[0.0],
                   help="deg")
    c.add_argument("--modes", nargs="+", choices=MODES, default=list(MODES))
    c.add_argument("--duration", type=finite(float, 1.0, 600.0), default=17.0,
                   help="s per run (default 17, the paper's)")
    c.add_argument("--measure-from", type=finite(float, 0.0, 600.0), default=5.0,
                   help="s; the audit integrates from here to the end (default 5)")
    c.add_argument("--seed", type=finite(int, 0), default=0)
    c.set_defaults(func=cmd_audit_currents)
