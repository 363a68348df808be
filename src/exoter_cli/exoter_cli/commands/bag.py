"""`exoter info`, `exoter replay`, `exoter bag recover`: the command group of the bags
(:mod:`exoter_bag`). The recorder and replay are nodes too:
``ros2 run exoter_bag exoter_recorder --ros-args -p bag_dir:=DIR``.
"""

from __future__ import annotations

import argparse
from typing import Any

from exoter_cli.args import finite


def _topic_names(names: list[str] | None) -> tuple[str, ...]:
    """Topic names as given, with the leading '/' added where it is missing."""
    return tuple(n if n.startswith("/") else "/" + n for n in names or ())


def cmd_info(args: argparse.Namespace) -> int:
    from exoter_bag.info import print_info
    from exoter_bag.storage.reader import open_bag

    with open_bag(args.bag) as bag:
        print_info(bag)
    return 0


def cmd_replay(args: argparse.Namespace) -> int:
    from exoter_bag.transport.replay import ReplayOptions, replay

    opts = ReplayOptions(rate=args.rate, loop=args.loop, topics=_topic_names(args.topics),
                         start_offset_s=args.start_offset, clock=args.clock,
                         domain_id=args.domain_id, delay_s=args.delay,
                         wait_for=_topic_names(args.wait_for))
    stats = replay(args.bag, opts, log=lambda m: print(m, flush=True))
    how = "stopped" if stats.interrupted else "done"
    loops = f" in {stats.loops} passes" if opts.loop else ""
    print(f"{how}: published {stats.published} messages{loops}", flush=True)
    return 0


def cmd_recover(args: argparse.Namespace) -> int:
    from exoter_bag.recover import recover

    report = recover(args.bag)
    meta = report.metadata
    if report.already_complete:
        print(f"{report.bag_dir} is complete ({meta.message_count} messages): nothing to do")
        return 0
    print(f"{report.bag_dir / report.mcap_name}: {report.problem}")
    print(f"recovered {meta.message_count} messages on {len(meta.topics)} topics "
          f"({meta.duration_ns / 1e9:.3f} s); wrote {report.bag_dir / report.mcap_name} and "
          f"metadata.yaml, kept the damaged file as {report.damaged_copy}")
    return 0


def add_commands(sub: Any) -> None:
    p = sub.add_parser("info", help="what is in a bag (as `ros2 bag info`)")
    p.add_argument("bag", help="bag folder (or its .mcap file)")
    p.set_defaults(func=cmd_info)

    p = sub.add_parser("replay", help="republish a bag with its recorded timing (as "
                                      "`ros2 bag play`)")
    p.add_argument("bag", help="bag folder (or its .mcap file)")
    p.add_argument("--rate", type=finite(float, 0.01, 1000.0), default=1.0,
                   help="speed factor (default 1)")
    p.add_argument("--loop", action="store_true", help="start over at the end")
    p.add_argument("--topics", nargs="+", metavar="TOPIC", help="only these topics")
    p.add_argument("--start-offset", type=finite(float, 0.0), default=0.0, metavar="S",
                   help="skip the first S seconds of the bag")
    p.add_argument("--clock", action="store_true",
                   help="publish /clock from the bag's log times (the bag's /clock is not "
                        "republished)")
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None,
                   help="ROS_DOMAIN_ID (default: the environment's)")
    p.add_argument("--delay", type=finite(float, 0.0, 600.0), default=1.0, metavar="S",
                   help="wall seconds for DDS discovery before the first message (default 1)")
    p.add_argument("--wait-for", nargs="+", metavar="TOPIC",
                   help="first wait until each of these topics has a subscriber")
    p.set_defaults(func=cmd_replay)

    p = sub.add_parser("bag", help="bag tools")
    tools = p.add_subparsers(dest="bag_command", required=True)
    r = tools.add_parser("recover", help="finalize a bag whose recorder was killed "
                                         "(reads its .mcap as far as it is readable)")
    r.add_argument("bag", help="bag folder")
    r.set_defaults(func=cmd_recover)
