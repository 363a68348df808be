"""A process that joins a running graph: one rclpy node in its own context.

The orchestration (the scenario runner's observer: ``exoter run``, ``exoter sim --ros``,
``exoter bench graph``), ``exoter bench record``, ``exoter replay`` and the graph tests
all take part in a graph they did not start through this class: its own
:class:`rclpy.Context` on a given ``ROS_DOMAIN_ID`` (so several clients, on several domains,
live in one process), DDS on loopback, one executor (:mod:`exoter_ros_common.executors`), and
waits that end on a condition with a deadline, never on a fixed sleep::

    with GraphClient("my_observer", domain_id) as client:
        sub = client.node.create_subscription(Odometry, "odom", on_odom, qos)
        client.spin_until(lambda: sub.get_publisher_count() > 0, 20.0, "a publisher of odom")
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, TypeVar

from exoter_ros_common.environment import keep_dds_on_loopback
from exoter_ros_common.executors import SINGLE, new_executor

T = TypeVar("T")


class GraphTimeout(TimeoutError):
    """A wait on the graph ran out of time (the message says what it waited for)."""


class GraphClient:
    """An rclpy node ``name`` in its own context on ``domain_id`` (None: the environment's
    ROS_DOMAIN_ID); ``namespace`` puts it beside one rover. With ``signal_handlers`` False
    rclpy installs no SIGINT handler (a caller that handles signals itself). ``executor_kind``
    (:func:`exoter_ros_common.executors.new_executor`; None: the environment's, the events
    executor by default): ``single`` unless asked, as the events executor of this rclpy fails
    on some uses of a general client (subscriptions created and destroyed while it spins).
    Use as a context manager, or call :meth:`close`."""

    def __init__(self, name: str, domain_id: int | None = None, namespace: str = "",
                 signal_handlers: bool = True, executor_kind: str | None = SINGLE) -> None:
        import rclpy
        from rclpy.signals import SignalHandlerOptions

        keep_dds_on_loopback()
        self.context = rclpy.Context()
        kwargs: dict[str, Any] = {} if domain_id is None else {"domain_id": domain_id}
        if not signal_handlers:
            kwargs["signal_handler_options"] = SignalHandlerOptions.NO
        rclpy.init(context=self.context, **kwargs)
        try:
            self.node = rclpy.create_node(name, namespace=namespace, context=self.context)
            self.executor = new_executor(self.context, executor_kind)
        except Exception:
            self.context.shutdown()
            raise
        self.executor.add_node(self.node)

    def spin_once(self, timeout: float = 0.05) -> None:
        """Run the callbacks that are ready (waiting at most ``timeout`` s for one)."""
        self.executor.spin_once(timeout_sec=timeout)

    def spin_for(self, seconds: float) -> None:
        """Take callbacks for ``seconds`` of wall time (e.g. let discovery settle)."""
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.spin_once(min(0.05, max(deadline - time.monotonic(), 0.0)))

    def spin_until(self, done: Callable[[], T], timeout: float, what: str = "",
                   check: Callable[[], None] | None = None) -> T:
        """Spin until ``done()`` is truthy and return it. ``check()`` runs between spins and
        may raise (a node that died); :class:`GraphTimeout` after ``timeout`` wall seconds."""
        deadline = time.monotonic() + timeout
        while True:
            value = done()
            if value:
                return value
            if check is not None:
                check()
            if time.monotonic() > deadline:
                raise GraphTimeout(f"timed out after {timeout} s waiting for {what or done}")
            self.spin_once()

    def close(self) -> None:
        self.executor.shutdown()
        self.node.destroy_node()
        if self.context.ok():
            self.context.shutdown()

    def __enter__(self) -> GraphClient:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
