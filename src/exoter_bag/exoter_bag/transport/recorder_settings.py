"""Parameters of the recorder node (``--ros-args -p name:=value``) and their checks.

  bag_dir           output folder (must not exist or be empty; default
                    rosbag2_YYYY_MM_DD-HH_MM_SS in the working directory, as rosbag2)
  compression       zstd (default) | lz4 | none: MCAP chunk compression
  topics            [names]: record only these (default: every topic of the graph except
                    hidden ones, i.e. with a name part starting with '_')
  time_source       auto (default) | sim | wall: the log time, see logclock.py
  clock_wait_s      auto: wall seconds to wait for a /clock before deciding wall time (10)
  chunk_size        bytes of messages per MCAP chunk (786432)
  chunk_interval_s  write the open chunk at least this often, wall seconds (1.0): after a
                    SIGKILL at most this much is lost
  scan_period_s     graph scan period for new topics, wall seconds (0.2)
  queue_depth       KEEP_LAST depth of each subscription (1000): the slack while this
                    process is busy
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from exoter_bag.storage.logclock import TIME_SOURCES
from exoter_bag.storage.mcap_writer import COMPRESSIONS, DEFAULT_CHUNK_SIZE


class SettingsError(ValueError):
    """A bad recorder parameter."""


@dataclass(frozen=True)
class RecorderSettings:
    bag_dir: Path
    compression: str = "zstd"
    topics: tuple[str, ...] = ()
    time_source: str = "auto"
    clock_wait_s: float = 10.0
    chunk_size: int = DEFAULT_CHUNK_SIZE
    chunk_interval_s: float = 1.0
    scan_period_s: float = 0.2
    queue_depth: int = 1000


def default_bag_dir() -> Path:
    return Path(time.strftime("rosbag2_%Y_%m_%d-%H_%M_%S"))


def number(name: str, value: Any, kind: type, lo: float, hi: float) -> Any:
    if isinstance(value, bool) or not isinstance(value, int | float) or \
            (kind is int and isinstance(value, float) and not value.is_integer()):
        raise SettingsError(f"{name} must be a {'whole ' if kind is int else ''}number, "
                            f"got {value!r}")
    if not (math.isfinite(value) and lo <= value <= hi):
        raise SettingsError(f"{name} must be in [{lo}, {hi}], got {value}")
    return kind(value)


def topic_names(name: str, value: Any, node: Node) -> tuple[str, ...]:
    """A list-of-names parameter (one name alone is fine; None: none), each resolved as
    ``node`` resolves it (a relative name in the node's namespace, remappings applied)."""
    if value is None:
        value = []
    elif isinstance(value, str):
        value = [value]
    elif not isinstance(value, list) or not all(isinstance(t, str) for t in value):
        raise SettingsError(f"{name} must be a list of names, e.g. {name}:=[/a,/b]; "
                            f"got {value!r}")
    out = []
    for topic in (t.strip() for t in value):
        if not topic:
            raise SettingsError(f"{name}: empty topic name")
        try:
            out.append(node.resolve_topic_name(topic))
        except Exception as exc:  # noqa: BLE001 - rclpy's invalid-name errors
            raise SettingsError(f"{name}: {topic!r} is not a valid topic name ({exc})") from None
    return tuple(out)


def _choice(name: str, value: Any, choices: tuple[str, ...]) -> str:
    if not isinstance(value, str) or value.lower() not in choices:
        raise SettingsError(f"{name} must be one of {', '.join(choices)}, got {value!r}")
    return value.lower()


def declare_and_read(node: Node) -> RecorderSettings:
    """Declare the parameters on ``node`` and return them checked; SettingsError if bad.

    Parameters are dynamically typed, so ``chunk_interval_s:=1`` (an integer) and
    ``topics:=/odom`` (one name) are accepted.
    """
    d = RecorderSettings(bag_dir=Path())
    dynamic = ParameterDescriptor(dynamic_typing=True)
    raw: dict[str, Any] = {}
    for name, default in (("bag_dir", ""), ("compression", d.compression),
                          ("time_source", d.time_source), ("clock_wait_s", d.clock_wait_s),
                          ("chunk_size", d.chunk_size), ("chunk_interval_s", d.chunk_interval_s),
                          ("scan_period_s", d.scan_period_s), ("queue_depth", d.queue_depth),
                          ("topics", None)):
        raw[name] = node.declare_parameter(name, default, dynamic).value
    bag_dir = raw["bag_dir"]
    if not isinstance(bag_dir, str):
        raise SettingsError(f"bag_dir must be a folder name, got {bag_dir!r}")
    return RecorderSettings(
        bag_dir=Path(bag_dir) if bag_dir else default_bag_dir(),
        compression=_choice("compression", raw["compression"], COMPRESSIONS),
        topics=topic_names("topics", raw["topics"], node),
        time_source=_choice("time_source", raw["time_source"], TIME_SOURCES),
        clock_wait_s=number("clock_wait_s", raw["clock_wait_s"], float, 0.0, 3600.0),
        chunk_size=number("chunk_size", raw["chunk_size"], int, 1024, 1 << 30),
        chunk_interval_s=number("chunk_interval_s", raw["chunk_interval_s"], float, 0.01,
                                 3600.0),
        scan_period_s=number("scan_period_s", raw["scan_period_s"], float, 0.01, 60.0),
        queue_depth=number("queue_depth", raw["queue_depth"], int, 1, 1_000_000))
