"""Argument helpers shared by the `exoter` command groups."""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable, Sequence
from typing import Any

# the physics rate the project runs at, and the shipped tables and fitted parameters were
# made at (config/exoter_sim_node.yaml)
PHYSICS_RATE_HZ = 500.0


class UsageError(Exception):
    """A mistake in what the user asked for."""


def finite(kind: type, lo: float | None = None,
           hi: float | None = None) -> Callable[[str], Any]:
    """An argparse type: ``kind`` of the text, finite and within [lo, hi]."""

    def parse(text: str) -> Any:
        try:
            value = kind(text)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(f"not a {kind.__name__}: {text!r}") from exc
        if isinstance(value, float) and not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"must be finite, got {text}")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise argparse.ArgumentTypeError(f"{value} outside [{lo}, {hi}]")
        return value

    return parse


def add_common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(p)
    p.add_argument(
        "--physics-rate",
        type=finite(float, 100.0, 20000.0),
        default=PHYSICS_RATE_HZ,
        help=f"physics rate in Hz (default {PHYSICS_RATE_HZ:g})",
    )


def add_drive_model(p: argparse.ArgumentParser) -> None:
    from exoter_core.config import DRIVE_MODELS

    p.add_argument("--drive-model", choices=DRIVE_MODELS, default=None,
                   help="joint drive model (default: the config's, physical; paper_eq8 follows "
                        "the paper's Eq. 8 literally; see docs/RESULTS.md section 11)")


def load_config(args: argparse.Namespace) -> Any:
    """The project config of ``--config-dir``, with ``--drive-model`` applied if given."""
    from exoter_core.config import load_project_config, with_drive_model

    config = load_project_config(getattr(args, "config_dir", None))
    model = getattr(args, "drive_model", None)
    return config if model is None else with_drive_model(config, model)


def drive_model_deviation(args: argparse.Namespace, config: Any) -> list[str]:
    """For ``--write``: a ``--drive-model`` other than the one in the config folder's rover.yaml
    (what the installed tables must be made with)."""
    from exoter_core.config import load_project_config

    asked = getattr(args, "drive_model", None)
    if asked is None:
        return []
    installed = load_project_config(config.config_dir).rover.drive_model
    return [] if asked == installed else [f"--drive-model {asked} (the config's: {installed})"]


def no_repeats(option: str, values: Sequence[Any]) -> None:
    """UsageError if ``values`` (an option's list) names something twice."""
    repeated = sorted({v for v in values if list(values).count(v) > 1})
    if repeated:
        shown = ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in repeated)
        raise UsageError(f"{option} lists {shown} twice")


def refuse_partial_write(target: str, deviations: Sequence[str]) -> None:
    """UsageError if ``--write`` would put a partial protocol's result into ``target``."""
    if deviations:
        raise UsageError(f"--write refuses to replace {target} with a result of a partial "
                         f"protocol: {'; '.join(deviations)} (run the full protocol, or drop "
                         "--write to write only --out)")


def shown(values: Sequence[Any]) -> str:
    """A list of option values as the user would type them."""
    return " ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in values)


# the modules a command that runs nodes over DDS imports: the ROS wheels' client library and
# the workspace's interface package (on the path only in the project's ROS environment)
ROS_MODULES = ("rclpy", "exoter_msgs")
ROS_ENVIRONMENT_HINT = ("after `make setup`, `. .venv/bin/activate` (or run it as "
                        "`scripts/ros_env.sh exoter ...`)")


def missing_ros_module(exc: ModuleNotFoundError) -> str | None:
    """The ROS module ``exc`` says is missing (None: another one)."""
    top = (exc.name or "").split(".")[0]
    return top if top in ROS_MODULES or top.startswith("rosidl") else None


def require_ros_environment() -> None:
    """UsageError (one line) unless the ROS environment's modules can be imported: before a
    command starts any process."""
    import importlib.util

    for name in ROS_MODULES:
        try:
            found = importlib.util.find_spec(name) is not None
        except (ImportError, ValueError):
            found = False
        if not found:
            raise UsageError(f"the ROS environment is not set up (no module {name!r}): "
                             f"{ROS_ENVIRONMENT_HINT}")
