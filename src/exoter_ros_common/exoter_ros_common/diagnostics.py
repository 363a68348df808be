"""/diagnostics (diagnostic_msgs/DiagnosticArray) from every node, at a steady rate of
simulation time: a node's health as rover engineers watch it (rqt_robot_monitor, Foxglove's
diagnostics panels).

Each node gives a function of its state that returns a :class:`Health` (level, one line, key
values); :class:`DiagnosticsPublisher` publishes it as one DiagnosticStatus named
``<node name>: <component>`` with hardware_id ``exoter`` (diagnostic_updater's convention),
every ``period_s`` of the node's clock (simulation time with use_sim_time, so a replayed or
faster-than-real-time run reports at the same simulated instants). The simulation, which is
the clock, calls :meth:`DiagnosticsPublisher.at` each time it publishes its state instead:
every ``period_s`` of its time, and at once when its level changes (a lockstep wait). The
topic is ``diagnostics``, relative like every topic here (``/diagnostics`` in the root
namespace, where diagnostic_aggregator listens); RELIABLE, depth 10.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.node import Node

from exoter_ros_common import topics
from exoter_ros_common.qos import reliable
from exoter_ros_common.stamps import to_stamp

TOPIC = topics.DIAGNOSTICS
QOS = reliable(10)
HARDWARE_ID = "exoter"
PERIOD_S = 1.0  # s of simulation time, diagnostic_updater's default period
OK = int.from_bytes(DiagnosticStatus.OK, "little")
WARN = int.from_bytes(DiagnosticStatus.WARN, "little")
ERROR = int.from_bytes(DiagnosticStatus.ERROR, "little")
LEVEL_NAMES = {OK: "OK", WARN: "WARN", ERROR: "ERROR"}


@dataclass(frozen=True)
class Health:
    """A node's health at one instant."""

    level: int  # OK, WARN or ERROR
    message: str
    values: Mapping[str, Any] = field(default_factory=dict)


def value_text(value: Any) -> str:
    """A key value as diagnostics carry it (text): floats to 6 significant digits, NaN as
    'nan', booleans lower case."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else f"{value:.6g}"
    return str(value)


def status_msg(name: str, health: Health) -> DiagnosticStatus:
    return DiagnosticStatus(
        level=health.level.to_bytes(1, "little"), name=name, message=health.message,
        hardware_id=HARDWARE_ID,
        values=[KeyValue(key=str(k), value=value_text(v)) for k, v in health.values.items()])


class DiagnosticsPublisher:
    """Publishes ``health()`` of ``node`` on ``diagnostics`` every ``period_s`` of its clock
    (``timer`` False: the caller calls :meth:`at` with the time)."""

    def __init__(self, node: Node, component: str, health: Callable[[], Health],
                 period_s: float = PERIOD_S, timer: bool = True) -> None:
        self.name = f"{node.get_name()}: {component}"
        self._health = health
        self._period = period_s
        self._pub = node.create_publisher(DiagnosticArray, TOPIC, QOS)
        self._node = node
        self._next: float | None = None
        self._level: int | None = None
        self.published = 0
        if timer:
            node.create_timer(period_s, self._on_timer)

    def _on_timer(self) -> None:
        now = self._node.get_clock().now().nanoseconds * 1e-9
        self._publish(now, self._health())

    def at(self, t: float, on_level_change: bool = True) -> None:
        """The simulation's tick at ``t`` (s): publishes when a period has passed or (with
        ``on_level_change``) the level changed. Without it the health is not even looked at
        between two periods (a recorder's hot path: each /clock)."""
        if not on_level_change and self._next is not None and t + 1e-9 < self._next:
            return
        health = self._health()
        if self._next is None or t + 1e-9 >= self._next or health.level != self._level:
            self._publish(t, health)
            self._next = (math.floor(t / self._period + 1e-9) + 1) * self._period

    def _publish(self, t: float, health: Health) -> None:
        self._level = health.level
        msg = DiagnosticArray(status=[status_msg(self.name, health)])
        msg.header.stamp = to_stamp(t)
        self._pub.publish(msg)
        self.published += 1
