"""The main function of an ExoTeR node: start, spin until stopped, exit with a clear code.

The stop signals (SIGINT, SIGTERM) only set a flag the spin loop polls: with rclpy's own
handler a signal landing inside a callback can surface as a RuntimeError out of spin()
(about once in ten stops under load) and the node would exit 1 with a traceback.
"""

from __future__ import annotations

import signal
import sys
import threading
from collections.abc import Callable

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from exoter_core.config import ConfigError
from exoter_ros_common.executors import new_executor
from exoter_ros_common.parameters import unknown_overrides

STOP_POLL_S = 0.1  # s: how often the default spin loop checks for a stop


def fail(node_name: str, message: str, code: int) -> int:
    print(f"[{node_name}] error: {message}", file=sys.stderr, flush=True)
    return code


class StopSignals(threading.Event):
    """Set by the first SIGINT or SIGTERM; ``count`` is how many arrived (a node that
    finalizes on stop, like the recorder, hurries on the second)."""

    def __init__(self) -> None:
        super().__init__()
        self.count = 0

    def arrived(self, *_: object) -> None:
        self.count += 1
        self.set()


def spin_until_stopped(node: Node, executor: Executor,
                       stop: StopSignals) -> int:
    while not stop.is_set() and node.context.ok():
        executor.spin_once(timeout_sec=STOP_POLL_S)
    return 0


def run_node(node_name: str, make_node: Callable[[], Node], args: list[str] | None = None,
             spin: Callable[[Node, Executor, StopSignals], int]
             = spin_until_stopped,
             startup_errors: tuple[type[Exception], ...] = (ConfigError,),
             executor_kind: str | None = None) -> int:
    """Run a node until SIGINT/SIGTERM: 0 on a normal stop, 2 on a start-up error (one line,
    no traceback), else what ``spin`` returns. ``executor_kind``: see
    :func:`exoter_ros_common.executors.new_executor`; None (the default): the environment's,
    the events executor unless ``EXOTER_EXECUTOR=single``; ``single`` for a node the events
    executor does not serve (exoter_ros_common.executors says which and why)."""
    stop = StopSignals()
    previous = {sig: signal.signal(sig, stop.arrived)
                for sig in (signal.SIGINT, signal.SIGTERM)}
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node: Node | None = None
    try:
        try:
            node = make_node()
        except startup_errors as exc:
            return fail(node_name, str(exc), 2)
        warning = unknown_overrides(node)
        if warning:
            node.get_logger().warning(warning)
        try:
            executor = new_executor(node.context, executor_kind)
        except ValueError as exc:  # a bad EXOTER_EXECUTOR
            return fail(node_name, str(exc), 2)
        executor.add_node(node)
        return spin(node, executor, stop)
    except ExternalShutdownException:
        return 0
    finally:
        if node is not None:
            close = getattr(node, "close", None)
            if callable(close):
                close()
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
