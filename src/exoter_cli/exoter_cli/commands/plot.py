"""`exoter plot gait`: the paper's Figs. 7-8 from our runs."""

from __future__ import annotations

import argparse
from pathlib import Path

from exoter_cli.args import UsageError, add_common, finite, load_config


def cmd_plot(args: argparse.Namespace) -> int:
    from exoter_cli.plots.gait import plot_gait

    if args.what == "slip-seeds":
        return _plot_slip_seeds(args)
    config = load_config(args)
    config.terrain(args.terrain)
    if args.what == "gait":
        result = plot_gait(config, Path(args.out), args.terrain, args.duration,
                           physics_rate=args.physics_rate)
        print(f"wheel walking on terrain {args.terrain}: mean body speed "
              f"{result['mean_speed']:.4f} m/s (planned "
              f"{config.locomotion.planned_body_speed} m/s)")
        for key in ("fig7", "fig8"):
            print(f"wrote {result[key]}")
        return 0
    raise UsageError(f"unknown plot {args.what!r}")


def _plot_slip_seeds(args: argparse.Namespace) -> int:
    import csv
    import json

    from exoter_cli.plots.slip import plot_slip_seed_errors
    from exoter_core.evaluation.slip_campaign import errors_with_lines
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection

    if not args.summaries:
        raise UsageError("slip-seeds needs --summaries (slip_summary.json of campaigns run "
                         "with --seeds)")
    labels = args.labels or [Path(p).parent.name for p in args.summaries]
    if len(labels) != len(args.summaries):
        raise UsageError(f"--labels gives {len(labels)} labels for {len(args.summaries)} "
                         "summaries")
    summaries = []
    for p in args.summaries:
        try:
            s = json.loads(Path(p).read_text())
        except (OSError, ValueError) as exc:
            raise UsageError(f"--summaries {p}: cannot read it ({exc})") from None
        if "seeds" not in s:
            raise UsageError(f"--summaries {p}: not a campaign run with --seeds")
        summaries.append(s)
    # the installed lines applied to each campaign's raw (Eq. 20) estimates
    config = load_config(args)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    installed = []
    for p in args.summaries:
        eq20 = Path(p).parent / "slip_estimation_eq20.csv"
        try:
            with open(eq20, newline="") as f:
                installed.append(errors_with_lines(list(csv.DictReader(f)), correction))
        except OSError as exc:
            raise UsageError(f"--summaries {p}: no {eq20.name} beside it ({exc})") from None
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    table = {label: {"corrected_loo": s["corrected_loo"]["per_factor"],
                     "installed_lines": inst}
             for label, s, inst in zip(labels, summaries, installed, strict=True)}
    print(f"{'k':>6}" + "".join(f"{label + ' LOO mean/max':>26}{'installed lines':>18}"
                                for label in labels))
    for k in summaries[0]["corrected_loo"]["per_factor"]:
        cells = ""
        for label in labels:
            loo, inst = table[label]["corrected_loo"][k], table[label]["installed_lines"][k]
            cells += (f"{100 * loo['mean_error']:>17.2f} / {100 * loo['max_error']:5.2f}"
                      f"{100 * inst['mean_error']:>11.2f} / {100 * inst['max_error']:5.2f}")
        print(f"{'x' + format(float(k), 'g'):>6}{cells}")
    (out / "slip_seed_errors.json").write_text(json.dumps(
        {"installed_lines_file": _shown(config.config_dir / CORRECTION_FILE),
         "profiles": table},
        indent=2) + "\n")
    print(f"wrote {out / 'slip_seed_errors.json'}")
    print(f"wrote {plot_slip_seed_errors(out, summaries, labels, installed)}")
    return 0


def _shown(path: Path) -> str:
    """``path`` relative to the current folder when it is under it (files to be shipped)."""
    try:
        return str(path.resolve().relative_to(Path.cwd().resolve()))
    except ValueError:
        return str(path)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plot", help="regenerate a figure of the paper from our runs")
    add_common(p)
    p.add_argument("what", choices=["gait", "slip-seeds"],
                   help="gait: Figs. 7 and 8 (wheel walking); slip-seeds: Table 5 over seeds "
                        "per sensor profile, from `campaign slip --seeds` summaries")
    p.add_argument("--summaries", nargs="+", default=None,
                   help="slip-seeds: the slip_summary.json files, one per profile")
    p.add_argument("--labels", nargs="+", default=None, help="slip-seeds: their labels")
    p.add_argument("--out", required=True, help="folder for the PNG files")
    p.add_argument("--terrain", type=finite(int, 1), default=1)
    p.add_argument("--duration", type=finite(float, 2.0, 600.0), default=10.0, help="s")
    p.set_defaults(func=cmd_plot)
