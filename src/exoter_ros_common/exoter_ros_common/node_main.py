"""The main function of an ExoTeR node: start, spin until stopped, exit with a clear code.

The stop signals (SIGINT, SIGTERM) only set a flag the spin loop polls: with rclpy's own
handler a signal landing inside a callback can surface as a RuntimeError out of spin()
(about once in ten stops under load) and the node would exit 1 with a traceback.
"""

from __future__ import annotations

import signal
import sys
import threading
import traceback
from collections.abc import Callable
from dataclasses import dataclass

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from exoter_core.config import ConfigError
from exoter_ros_common.executors import SINGLE, new_executor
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


Spin = Callable[[Node, Executor, StopSignals], int]


@dataclass(frozen=True)
class NodeEntry:
    """How a process runs one node: its name, its constructor, and (for a node that runs
    its own loop, like the simulation or the recorder) the spin that drives the executor;
    ``startup_errors``: the exceptions of a bad start (one line, exit 2);
    ``executor_kind``: see :func:`exoter_ros_common.executors.new_executor`."""

    name: str
    make: Callable[[], Node]
    spin: Spin | None = None  # None: spin_until_stopped
    startup_errors: tuple[type[Exception], ...] = (ConfigError,)
    executor_kind: str | None = None


class SharingError(ValueError):
    """Nodes that cannot share one process (the message names them and why)."""


def check_shareable(entries: list[NodeEntry]) -> None:
    """SharingError unless ``entries`` can run in one process on one executor: distinct
    names, all on the events executor (a node that takes its messages itself needs the
    single-threaded one, alone), at most one node that runs its own loop."""
    names = [e.name for e in entries]
    if not names:
        raise SharingError("no node to run")
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise SharingError(f"{', '.join(twice)} named more than once")
    if len(entries) == 1:
        return
    single = [e.name for e in entries if e.executor_kind == SINGLE]
    if single:
        raise SharingError(f"{', '.join(single)} cannot share a process: it needs the "
                           "single-threaded executor (exoter_ros_common.executors)")
    loops = [e.name for e in entries if e.spin is not None]
    if len(loops) > 1:
        raise SharingError(f"{' and '.join(loops)} cannot share a process: each runs its "
                           "own loop")


def culprit(exc: BaseException, nodes: list[Node]) -> Node | None:
    """The node whose code raised ``exc``: the innermost frame of its traceback that is a
    method of one of ``nodes`` (a callback the shared executor called); None if none is."""
    found: Node | None = None
    tb = exc.__traceback__
    while tb is not None:
        owner = tb.tb_frame.f_locals.get("self")
        for node in nodes:
            if owner is node:
                found = node
        tb = tb.tb_next
    return found


def run_node(node_name: str, make_node: Callable[[], Node], args: list[str] | None = None,
             spin: Spin | None = None,
             startup_errors: tuple[type[Exception], ...] = (ConfigError,),
             executor_kind: str | None = None) -> int:
    """Run one node until SIGINT/SIGTERM: :func:`run_nodes` of its :class:`NodeEntry`."""
    return run_nodes([NodeEntry(node_name, make_node, spin, startup_errors, executor_kind)],
                     args)


def run_nodes(entries: list[NodeEntry], args: list[str] | None = None) -> int:
    """Run ``entries``' nodes in this process on one executor until SIGINT/SIGTERM, as
    rclcpp's component containers do: each a ROS node of its own, talking to the others only
    through its topics (a ``-p`` on the command line reaches each of them; a parameter file
    each node its sections). 0 on a normal stop, 2 on a start-up error (one line naming the node,
    no traceback) or nodes that cannot share a process (:func:`check_shareable`), else what
    the spin returns: the one of the node that runs its own loop, if there is one. An
    exception out of a callback is named by its node (``[name] error: crashed: ...``, then
    the traceback), exit 1. The executor: the events executor unless an entry or
    ``EXOTER_EXECUTOR=single`` asks for the single-threaded one. Nodes are made in order and
    closed and destroyed in reverse."""
    label = "+".join(e.name for e in entries) or "exoter"
    try:
        check_shareable(entries)
    except SharingError as exc:
        return fail(label, str(exc), 2)
    stop = StopSignals()
    previous = {sig: signal.signal(sig, stop.arrived)
                for sig in (signal.SIGINT, signal.SIGTERM)}
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    nodes: list[Node] = []
    try:
        for entry in entries:
            try:
                nodes.append(entry.make())
            except entry.startup_errors as exc:
                return fail(entry.name, str(exc), 2)
        for node in nodes:  # a process-wide -p reaches every node: a sibling's is known
            warning = unknown_overrides(node, tuple(n for n in nodes if n is not node))
            if warning:
                node.get_logger().warning(warning)
        kinds = {e.executor_kind for e in entries} - {None}
        try:
            executor = new_executor(nodes[0].context, kinds.pop() if kinds else None)
        except ValueError as exc:  # a bad EXOTER_EXECUTOR
            return fail(label, str(exc), 2)
        for node in nodes:
            executor.add_node(node)
        driver = next((i for i, e in enumerate(entries) if e.spin is not None), None)
        spin = spin_until_stopped if driver is None else entries[driver].spin
        assert spin is not None
        try:
            return spin(nodes[driver or 0], executor, stop)
        except ExternalShutdownException:
            return 0
        except Exception as exc:  # noqa: BLE001 - named by its node, then the traceback
            blamed = culprit(exc, nodes)
            name = blamed.get_name() if blamed is not None else label
            print(f"[{name}] error: crashed: {type(exc).__name__}: {exc}", file=sys.stderr,
                  flush=True)
            traceback.print_exc()
            return 1
    finally:
        for node in reversed(nodes):
            close = getattr(node, "close", None)
            if callable(close):
                close()
            node.destroy_node()
        if rclpy.ok():
            rclpy.shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
