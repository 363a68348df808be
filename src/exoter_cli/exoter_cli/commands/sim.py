"""`exoter sim`: drive the rover in one mode, in-process or over DDS, and print what it measured."""

from __future__ import annotations

import argparse
import time

from exoter_cli.args import UsageError, add_common, finite, load_config, require_ros_environment


def cmd_sim(args: argparse.Namespace) -> int:
    config = load_config(args)
    config.terrain(args.terrain)  # check before importing the simulator
    if args.drive_model is not None and args.ros:
        raise UsageError("--drive-model applies in-process; over DDS the simulation node reads "
                         "drive_model from the rover.yaml of --config-dir")
    if args.out is not None and not args.ros:
        raise UsageError("--out needs --ros (the in-process run records nothing)")

    from exoter_cli.report import print_run_report, run_report
    from exoter_core.evaluation.runs import run_planned
    from exoter_core.onboard.planning.gait import PlannerInputError
    from exoter_core.world.sim import SimSettings

    speed = args.speed if args.speed is not None else config.locomotion.planned_body_speed
    if args.ros:
        require_ros_environment()
        from exoter_cli.sim_over_dds import run_sim_over_dds

        return run_sim_over_dds(config, terrain=args.terrain, slope=args.slope, speed=speed,
                                duration=args.duration, physics_rate=args.physics_rate,
                                seed=args.seed, mode=args.mode, out=args.out,
                                domain_id=args.domain_id)
    settings = SimSettings(physics_rate_hz=args.physics_rate, seed=args.seed)
    t0 = time.perf_counter()
    try:
        # the samples only (no state, no planner output kept): flat memory however long
        run = run_planned(config, args.terrain, args.slope, args.mode, args.duration, settings,
                          speed=speed, keep_outputs=False)
    except PlannerInputError as exc:
        raise UsageError(str(exc)) from exc
    wall = time.perf_counter() - t0
    print(f"ExoTeR in-process (planner + simulation, no DDS): {args.mode} at {speed} m/s on "
          f"terrain {args.terrain}, slope {args.slope} deg; {args.duration} s simulated in "
          f"{wall:.2f} s (real-time factor {args.duration / wall:.1f})")
    samples = run.samples
    assert samples.base_orientation is not None  # sample_run keeps it
    print_run_report(run_report(
        config, samples.t, samples.base_position, samples.base_orientation,
        samples.wheel_position, samples.wheel_effort, samples.total_current,
        float(samples.charge[-1])))
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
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
        help="run the simulation and planner nodes as their own processes over DDS "
             "(lockstep), started by the scenario runner",
    )
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None)
    p.add_argument("--out", default=None,
                   help="--ros: folder for the run (bag, logs, summary.json; default: a new "
                        "temporary folder)")
    p.set_defaults(func=cmd_sim)
