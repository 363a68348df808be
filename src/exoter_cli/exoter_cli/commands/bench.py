"""`exoter bench sim|graph|record|traverse`: real-time factors in-process and over DDS, the
recorder, the in-process traverse part by part."""

from __future__ import annotations

import argparse

from exoter_cli.args import UsageError, add_common, finite, load_config, require_ros_environment

BENCH_DURATION_S = 20.0
BENCH_RECORD_DURATION_S = 30.0
BENCH_TRAVERSE_DURATION_S = 400.0  # at most: the demo course ends at about 147 s (adaptive)


def cmd_bench(args: argparse.Namespace) -> int:
    from exoter_cli.bench.sim_and_graph import bench_graph, bench_sim

    config = load_config(args)
    config.terrain(args.terrain)
    if args.duration is not None and args.what != "traverse" and args.duration > 600.0:
        raise UsageError(f"--duration {args.duration:g}: at most 600 s for bench {args.what} "
                         "(up to 3600 s for bench traverse)")
    if args.duration is None and args.what in ("sim", "graph"):
        args.duration = BENCH_DURATION_S
    if args.drive_model is not None and args.what != "sim":
        raise UsageError(f"--drive-model applies in-process (bench sim); the nodes of bench "
                         f"{args.what} read drive_model from the rover.yaml of --config-dir")
    if args.what == "sim":
        return bench_sim(config, args.duration, args.physics_rate, args.terrain)
    if args.what == "traverse":
        from exoter_cli.bench.traverse import bench_traverse

        duration = BENCH_TRAVERSE_DURATION_S if args.duration is None else args.duration
        return bench_traverse(config, args.course, args.mode, args.sensor_profile, duration)
    if args.what in ("graph", "record"):
        require_ros_environment()
    if args.what == "graph":
        return bench_graph(config, args.duration, args.physics_rate, args.terrain,
                           args.domain_id, separate=args.separate_processes)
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
        choices=["sim", "graph", "record", "traverse"],
        help="sim: the simulation in-process; graph: sim + planner nodes over DDS (lockstep); "
             "record: the recorder at 10x the graph's rates; traverse: the in-process traverse "
             "(exoter traverse's loop) part by part",
    )
    p.add_argument("--duration", type=finite(float, 1.0, 3600.0), default=None,
                   help=f"simulated seconds (default {BENCH_DURATION_S:g}; record: wall "
                        f"seconds, default {BENCH_RECORD_DURATION_S:g}; traverse: at most, "
                        f"default {BENCH_TRAVERSE_DURATION_S:g}; at most 600, traverse 3600)")
    p.add_argument("--terrain", type=finite(int, 1), default=4)
    p.add_argument("--course", default="demo",
                   help="traverse: a course name in config/courses or a file (default demo)")
    p.add_argument("--mode", choices=["adaptive", "oracle", "normal_driving", "wheel_walking"],
                   default="adaptive", help="traverse: what drives (default adaptive)")
    p.add_argument("--sensor-profile", default="realistic",
                   help="traverse: a profile of config/sensors.yaml (default realistic)")
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None,
                   help="graph: ROS_DOMAIN_ID (default: a free one)")
    p.add_argument("--separate-processes", action="store_true",
                   help="graph: the sim and the planner in a process each (default: one "
                        "process, as exoter run does)")
    p.set_defaults(func=cmd_bench)
