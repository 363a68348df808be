"""Parameters of the replay node (``ros2 run exoter_bag exoter_replay --ros-args -p ...``),
the same options as ``exoter replay BAG [--rate R] ...``:

  bag             the bag folder (or its .mcap file); required
  rate            speed factor (1.0)
  loop            start over at the end (false)
  topics          [names]: only these (default: every topic of the bag)
  start_offset_s  skip the first seconds of the bag (0.0)
  clock           publish /clock from the bag's log times (false)
  delay_s         wall seconds for DDS discovery before the first message (1.0)
  wait_for        [names]: first wait until each of these topics has a subscriber

The node's domain is the environment's ``ROS_DOMAIN_ID``, as for every node.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from exoter_bag.transport.recorder_settings import SettingsError, number, topic_names


@dataclass(frozen=True)
class ReplayOptions:
    rate: float = 1.0
    loop: bool = False
    topics: tuple[str, ...] = ()
    start_offset_s: float = 0.0
    clock: bool = False
    domain_id: int | None = None
    delay_s: float = 1.0
    wait_for: tuple[str, ...] = ()



@dataclass(frozen=True)
class ReplaySettings:
    bag: Path
    options: ReplayOptions


def declare_and_read(node: Node) -> ReplaySettings:
    """Declare the parameters on ``node`` and return them checked; SettingsError if bad."""
    d = ReplayOptions()
    dynamic = ParameterDescriptor(dynamic_typing=True)
    raw: dict[str, Any] = {
        name: node.declare_parameter(name, default, dynamic).value
        for name, default in (("bag", ""), ("rate", d.rate), ("loop", d.loop), ("topics", None),
                              ("start_offset_s", d.start_offset_s), ("clock", d.clock),
                              ("delay_s", d.delay_s), ("wait_for", None))}
    if not isinstance(raw["bag"], str) or not raw["bag"]:
        raise SettingsError("bag: the bag folder to replay is required (-p bag:=DIR)")
    for name in ("loop", "clock"):
        if not isinstance(raw[name], bool):
            raise SettingsError(f"{name} must be true or false, got {raw[name]!r}")
    return ReplaySettings(Path(raw["bag"]), ReplayOptions(
        rate=number("rate", raw["rate"], float, 0.01, 1000.0),
        loop=raw["loop"],
        topics=topic_names("topics", raw["topics"], node),
        start_offset_s=number("start_offset_s", raw["start_offset_s"], float, 0.0, 1e9),
        clock=raw["clock"],
        delay_s=number("delay_s", raw["delay_s"], float, 0.0, 600.0),
        wait_for=topic_names("wait_for", raw["wait_for"], node)))
