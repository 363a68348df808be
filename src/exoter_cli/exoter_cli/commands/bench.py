"""`exoter bench sim|graph|record`: real-time factors in-process and over DDS, the recorder."""

from __future__ import annotations

import argparse

from exoter_cli.args import UsageError, add_common, finite, load_config, require_ros_environment

BENCH_DURATION_S = 20.0
BENCH_RECORD_DURATION_S = 30.0


def cmd_bench(args: argparse.Namespace) -> int:
    from exoter_cli.bench.sim_and_graph import bench_graph, bench_sim

    config = load_config(args)
    config.terrain(args.terrain)
    if args.duration is None and args.what != "record":
        args.duration = BENCH_DURATION_S
    if args.drive_model is not None and args.what != "sim":
        raise UsageError(f"--drive-model applies in-process (bench sim); the nodes of bench "
                         f"{args.what} read drive_model from the rover.yaml of --config-dir")
    if args.what == "sim":
        return bench_sim(config, args.duration, args.physics_rate, args.terrain)
    if args.what in ("graph", "record"):
        require_ros_environment()
    if args.what == "graph":
        return bench_graph(config, args.duration, args.physics_rate, args.terrain,
                           args.domain_id)
    if args.what == "record":
        from exoter_cli.bench.record import bench_record

        duration = BENCH_RECORD_DURATION_S if args.duration is None else args.duration
        return bench_record(config, duration, domain_id=args.domain_id)
    raise UsageError(f"unknown benchmark {args.what!r}")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("bench", help="benchmarks")
    add_common(p)
    p.add_argument(
        "what",
        choices=["sim", "graph", "record"],
        help="sim: the simulation in-process; graph: sim + planner nodes over DDS (lockstep); "
             "record: the recorder at 10x the graph's rates",
    )
    p.add_argument("--duration", type=finite(float, 1.0, 600.0), default=None,
                   help=f"simulated seconds (default {BENCH_DURATION_S:g}; record: wall "
                        f"seconds, default {BENCH_RECORD_DURATION_S:g})")
    p.add_argument("--terrain", type=finite(int, 1), default=4)
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None,
                   help="graph: ROS_DOMAIN_ID (default: a free one)")
    p.set_defaults(func=cmd_bench)
