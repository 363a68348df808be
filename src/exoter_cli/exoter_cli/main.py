"""``exoter``: the project's command line (one entry point, subcommands).

Each subcommand lives in its own module of :mod:`exoter_cli.commands`, which adds its
parser with ``add_commands(subparsers)`` (and ``set_defaults(func=...)``). User mistakes
(bad arguments, bad config, a bad bag) end with a one-line ``error: ...`` and exit code 2;
nothing a user types should produce a traceback.
"""

from __future__ import annotations

import argparse
import sys

from exoter_bag.storage.errors import BagError
from exoter_cli.args import ROS_ENVIRONMENT_HINT, UsageError, missing_ros_module
from exoter_cli.commands import (
    audit,
    bag,
    bench,
    benchmark,
    calibrate,
    campaign,
    courses,
    plot,
    render,
    run,
    sim,
    sweep,
    traverse,
)
from exoter_core.config import ConfigError

# In the order `exoter --help` lists them.
COMMAND_MODULES = (sim, calibrate, plot, bench, campaign, audit, run, bag, traverse, sweep,
                   render, courses, benchmark)


class OneLineErrors(argparse.ArgumentParser):
    """argparse with one ``error: <command>: <problem>`` line for a bad argument (exit 2),
    as for every other user mistake (``--help`` shows the usage)."""

    def error(self, message: str):  # noqa: ANN201 - argparse's signature (NoReturn)
        print(f"error: {self.prog}: {message} (see {self.prog} --help)", file=sys.stderr)
        sys.exit(2)


def build_parser() -> argparse.ArgumentParser:
    parser = OneLineErrors(prog="exoter", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for module in COMMAND_MODULES:
        module.add_commands(sub)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args))
    except (ConfigError, UsageError, BagError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except ModuleNotFoundError as exc:
        name = missing_ros_module(exc)
        if name is None:
            raise
        print(f"error: the ROS environment is not set up (no module {name!r}): "
              f"{ROS_ENVIRONMENT_HINT}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
