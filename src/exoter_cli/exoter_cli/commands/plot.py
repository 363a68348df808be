"""`exoter plot gait`: the paper's Figs. 7-8 from our runs."""

from __future__ import annotations

import argparse
from pathlib import Path

from exoter_cli.args import UsageError, add_common, finite
from exoter_core.config import load_project_config


def cmd_plot(args: argparse.Namespace) -> int:
    from exoter_cli.plots.gait import plot_gait

    config = load_project_config(args.config_dir)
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


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("plot", help="regenerate a figure of the paper from our runs")
    add_common(p)
    p.add_argument("what", choices=["gait"], help="gait: Figs. 7 and 8 (wheel walking)")
    p.add_argument("--out", required=True, help="folder for the PNG files")
    p.add_argument("--terrain", type=finite(int, 1), default=1)
    p.add_argument("--duration", type=finite(float, 2.0, 600.0), default=10.0, help="s")
    p.set_defaults(func=cmd_plot)
