"""A periodic callback on a node's clock that rclpy's events executor keeps under simulation
time.

With ``use_sim_time`` this events executor fires a timer of the ROS clock late and in bursts
(exoter_ros_common.executors). :class:`ClockTick` then takes the period's ticks from
``/clock`` itself, as the clock advances: the callback runs at the first ``/clock`` message at
or past each tick time (k periods after the first message), with that message's time, a
missed tick is not made up for, and a clock that goes back (a restarted simulation) starts
the schedule again. Without ``use_sim_time`` it is a plain node timer, on the node's clock.
The core (:class:`TickSchedule`) is ROS-free.
"""

from __future__ import annotations

from collections.abc import Callable

from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from exoter_ros_common.stamps import stamp_ns, stamp_seconds

# as rclpy's TimeSource subscribes /clock
CLOCK_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.BEST_EFFORT)


class TickSchedule:
    """When a periodic tick is due on a clock read now and then (ROS-free). Times are integer
    nanoseconds (a stamp's own resolution): no rounding decides a tick."""

    def __init__(self, period_s: float) -> None:
        if not period_s > 0.0:
            raise ValueError(f"tick period {period_s} s: must be > 0")
        self.period_ns = max(1, round(period_s * 1e9))
        self._start: int | None = None
        self._last_k = 0  # ticks done since the start

    def due(self, t_ns: int) -> bool:
        """Whether a tick is due at clock time ``t_ns`` (then the next is scheduled)."""
        start, p = self._start, self.period_ns
        if start is None or t_ns < start + self._last_k * p:
            self._start, self._last_k = t_ns, 0  # the first reading, or the clock went back
            return False
        k = (t_ns - start) // p
        if k <= self._last_k:
            return False
        self._last_k = k
        return True


class ClockTick:
    """Calls ``callback(t)`` every ``period_s`` of ``node``'s clock (``t``: that clock's time
    in seconds, read like a stamp)."""

    def __init__(self, node: Node, period_s: float, callback: Callable[[float], None]) -> None:
        self._callback = callback
        if node.get_parameter("use_sim_time").value:
            self._schedule = TickSchedule(period_s)
            node.create_subscription(Clock, "/clock", self._on_clock, CLOCK_QOS)
        else:
            node.create_timer(period_s, lambda: callback(stamp_seconds(
                node.get_clock().now().to_msg())))

    def _on_clock(self, msg: Clock) -> None:
        if self._schedule.due(stamp_ns(msg.clock)):
            self._callback(stamp_seconds(msg.clock))
