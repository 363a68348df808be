"""``exoter``: the project's command line (one entry point, subcommands).

User mistakes (bad arguments, bad config) end with a one-line ``error: ...``
and exit code 2; nothing a user types should produce a traceback.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import time
from pathlib import Path

import numpy as np

from exoter_core.config import ConfigError, load_project_config

from . import bag_cli, campaign_cli, run_cli, traverse_cli
from .cli_args import PHYSICS_RATE_HZ, UsageError, add_common, finite, refuse_partial_write


def cmd_sim(args: argparse.Namespace) -> int:
    config = load_project_config(args.config_dir)
    config.terrain(args.terrain)  # check before importing the simulator

    from exoter_core.gait import PlannerInputError
    from exoter_core.runs import run_planned
    from exoter_core.sim import SimSettings

    from .report import print_run_report, run_report

    speed = args.speed if args.speed is not None else config.locomotion.planned_body_speed
    if args.ros:
        from .sim_demo import run_sim_over_dds

        return run_sim_over_dds(config, args.terrain, args.slope, speed, args.duration,
                                args.physics_rate, args.seed, args.domain_id, args.mode)
    settings = SimSettings(physics_rate_hz=args.physics_rate, seed=args.seed)
    t0 = time.perf_counter()
    try:
        run = run_planned(config, args.terrain, args.slope, args.mode, args.duration, settings,
                          speed=speed, keep_states=True)
    except PlannerInputError as exc:
        raise UsageError(str(exc)) from exc
    wall = time.perf_counter() - t0
    print(f"ExoTeR in-process (planner + simulation, no DDS): {args.mode} at {speed} m/s on "
          f"terrain {args.terrain}, slope {args.slope} deg; {args.duration} s simulated in "
          f"{wall:.2f} s (real-time factor {args.duration / wall:.1f})")
    states = run.states
    wheels = [states[0].joint_names.index(n) for n in states[0].joint_names
              if n.endswith("_wheel_joint")]
    print_run_report(run_report(
        config, run.samples.t, run.samples.base_position,
        np.array([s.base_orientation_xyzw for s in states]),
        np.array([s.position[wheels] for s in states]),
        np.array([s.effort[wheels] for s in states]),
        run.samples.total_current, float(run.samples.charge[-1])))
    return 0


def cmd_calibrate(args: argparse.Namespace) -> int:
    from exoter_core.calibration import calibrate_terrain, write_fitted_params
    from exoter_core.sim import SimSettings

    config = load_project_config(args.config_dir)
    ids = args.terrains or sorted(config.terrains)
    for tid in ids:
        config.terrain(tid)
    installed = config.config_dir / "terrains.yaml"
    if args.write:
        # A subset of --terrains is not partial: write_fitted_params rewrites only the given
        # terrains' `fitted:` lines and leaves the others as they are.
        partial = []
        if args.physics_rate != PHYSICS_RATE_HZ:  # the nodes run the physics at 500 Hz:
            # parameters fitted at another rate are not the ones that reproduce Table 4 there
            partial.append(f"--physics-rate {args.physics_rate:g} (full: {PHYSICS_RATE_HZ:g})")
        refuse_partial_write(str(installed), partial)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    settings = SimSettings(physics_rate_hz=args.physics_rate)
    results = []
    for tid in ids:
        res = calibrate_terrain(config, tid, settings, log=lambda m: print(m, flush=True))
        results.append(res)
    report = {
        "terrains": [r.as_json() for r in results],
        "protocol": {
            "speed_mps": config.locomotion.planned_body_speed,
            "duration_s": config.locomotion.calibration.run_duration,
            "measure_after_s": config.locomotion.calibration.measure_after,
            "physics_rate_hz": args.physics_rate,
        },
    }
    (out / "calibration.json").write_text(json.dumps(report, indent=2) + "\n")
    fitted = {r.terrain_id: (r.bekker_modulus, r.shear_strength_coeff) for r in results}
    # the config's terrains.yaml with the fitted lines replaced, by the same writer: to
    # inspect (diff it with the config's) or to install by hand
    shutil.copyfile(installed, out / "terrains.yaml")
    write_fitted_params(out / "terrains.yaml", fitted)
    if args.write:
        write_fitted_params(installed, fitted)
        load_project_config(config.config_dir)  # the written file must load
    print(f"{'terrain':>7} {'sigma':>8} {'paper':>8} {'rho':>8} {'paper':>8}  accepted")
    for r in results:
        print(
            f"{r.terrain_id:>7} {r.measured.sigma:8.4f} {r.sigma_paper:8.4f} "
            f"{r.measured.rho:8.4f} {r.rho_paper:8.4f}  {'yes' if r.accepted else 'NO'}"
        )
    print(f"wrote {out / 'calibration.json'}")
    print(f"wrote {out / 'terrains.yaml'} (the config's, with the fitted parameters of "
          f"terrain(s) {' '.join(str(t) for t in ids)})")
    if args.write:
        print(f"wrote the fitted soil parameters of terrain(s) {' '.join(str(t) for t in ids)} "
              f"into {installed}")
    else:
        print(f"{installed.parent} left as it is; to install the fitted parameters there, "
              f"re-run with --write (or copy {out / 'terrains.yaml'} by hand)")
    return 0 if all(r.accepted for r in results) else 1


def cmd_bench(args: argparse.Namespace) -> int:
    from .bench import bench_graph, bench_sim

    config = load_project_config(args.config_dir)
    config.terrain(args.terrain)
    if args.what == "sim":
        return bench_sim(config, args.duration, args.physics_rate, args.terrain)
    if args.what == "graph":
        return bench_graph(config, args.duration, args.physics_rate, args.terrain,
                           args.domain_id)
    raise UsageError(f"unknown benchmark {args.what!r}")


def cmd_plot(args: argparse.Namespace) -> int:
    from .plots import plot_gait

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


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="exoter", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("sim", help="drive the rover in one mode and print what it measured")
    add_common(p)
    p.add_argument("--terrain", type=finite(int, 1), default=1)
    p.add_argument("--slope", type=finite(float, -30.0, 30.0), default=0.0, help="deg")
    p.add_argument("--duration", type=finite(float, 0.1, 3600.0), default=17.0, help="s")
    p.add_argument(
        "--speed",
        type=finite(float, 0.0, 1.0),
        default=None,
        help="planned body speed, m/s (default: config/locomotion.yaml)",
    )
    p.add_argument("--seed", type=finite(int, 0), default=0)
    p.add_argument("--mode", choices=["normal_driving", "wheel_walking"],
                   default="normal_driving")
    p.add_argument(
        "--ros",
        action="store_true",
        help="run the simulation node as its own process over DDS (lockstep)",
    )
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None)
    p.set_defaults(func=cmd_sim)

    p = sub.add_parser("calibrate", help="fit the soil parameters to the paper's Table 4")
    add_common(p)
    p.add_argument("--out", required=True, help="folder for calibration.json")
    p.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    p.add_argument(
        "--write",
        action="store_true",
        help="also write the fitted parameters into config/terrains.yaml (a subset of "
        "--terrains is allowed: only their `fitted:` lines change; not with a --physics-rate "
        "other than 500); without it only --out is written",
    )
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("plot", help="regenerate a figure of the paper from our runs")
    add_common(p)
    p.add_argument("what", choices=["gait"], help="gait: Figs. 7 and 8 (wheel walking)")
    p.add_argument("--out", required=True, help="folder for the PNG files")
    p.add_argument("--terrain", type=finite(int, 1), default=1)
    p.add_argument("--duration", type=finite(float, 2.0, 600.0), default=10.0, help="s")
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser("bench", help="benchmarks")
    add_common(p)
    p.add_argument(
        "what",
        choices=["sim", "graph"],
        help="sim: the simulation in-process; graph: sim + planner nodes over DDS (lockstep)",
    )
    p.add_argument("--duration", type=finite(float, 1.0, 600.0), default=20.0,
                   help="simulated seconds (default 20)")
    p.add_argument("--terrain", type=finite(int, 1), default=4)
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None,
                   help="graph: ROS_DOMAIN_ID (default: a free one)")
    p.set_defaults(func=cmd_bench)

    for add_commands in COMMAND_GROUPS:
        add_commands(sub)
    return parser


# Further command groups: modules with an ``add_commands(subparsers)`` function that adds
# their subcommands (with ``set_defaults(func=...)``), so each group lives in its own module.
COMMAND_GROUPS: list = [campaign_cli.add_commands, run_cli.add_commands, bag_cli.add_commands,
                        traverse_cli.add_commands]


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (ConfigError, UsageError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
