"""The main function of an ExoTeR node: start, spin until stopped, exit with a clear code.

The stop signals (SIGINT, SIGTERM) only set a flag the spin loop polls: with rclpy's own
handler a signal landing inside a callback can surface as a RuntimeError out of spin()
(about once in ten stops under load) and the node would exit 1 with a traceback.
"""

from __future__ import annotations

import functools
import inspect
import signal
import sys
import threading
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import rclpy
from rclpy.executors import Executor, ExternalShutdownException
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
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


NODE_NOTE = "exoter node: "  # the note an exception out of a shared node's callback carries


def _note(exc: BaseException, name: str) -> None:
    if owner_of(exc) is None:  # the innermost node's: a callback may call another's
        exc.add_note(NODE_NOTE + name)


def _noted(callback: Callable[..., Any], name: str) -> Callable[..., Any]:
    """``callback`` as one that notes ``name`` on an exception out of it (a coroutine
    function stays one: rclpy's executors await those)."""
    if inspect.iscoroutinefunction(callback):
        @functools.wraps(callback)
        async def awaited(*args: Any, **kwargs: Any) -> Any:
            try:
                return await callback(*args, **kwargs)
            except Exception as exc:
                _note(exc, name)
                raise
        wrapped: Callable[..., Any] = awaited
    else:
        @functools.wraps(callback)
        def called(*args: Any, **kwargs: Any) -> Any:
            try:
                return callback(*args, **kwargs)
            except Exception as exc:
                _note(exc, name)
                raise
        wrapped = called
    wrapped.__dict__[NODE_NOTE] = name  # type: ignore[attr-defined]
    return wrapped


def name_callbacks(node: Node) -> int:
    """Make every callback ``node`` has now (its subscriptions', timers', services' and guard
    conditions') note the node's name on an exception out of it, :func:`owner_of` then
    names it; how many were wrapped. Both executors read an entity's ``callback`` when they
    call it, and rclpy inspects the wrapped callback's signature (functools.wraps)."""
    name, count = node.get_name(), 0
    for entity in (*node.subscriptions, *node.timers, *node.services, *node.guards):
        callback = entity.callback
        if callback is None or NODE_NOTE in getattr(callback, "__dict__", {}):
            continue
        entity.callback = _noted(callback, name)
        count += 1
    return count


def owner_of(exc: BaseException) -> str | None:
    """The node whose callback raised ``exc`` (see :func:`name_callbacks`); None if no
    callback of a node did (the loop of the node that drives the process, or rclpy)."""
    for note in getattr(exc, "__notes__", ()):
        if isinstance(note, str) and note.startswith(NODE_NOTE):
            return note[len(NODE_NOTE):]
    return None


def run_node(node_name: str, make_node: Callable[[], Node], args: list[str] | None = None,
             spin: Spin | None = None,
             startup_errors: tuple[type[Exception], ...] = (ConfigError,),
             executor_kind: str | None = None) -> int:
    """Run one node until SIGINT/SIGTERM: :func:`run_nodes` of its :class:`NodeEntry`."""
    return run_nodes([NodeEntry(node_name, make_node, spin, startup_errors, executor_kind)],
                     args)


def bad_ros_args(exc: Exception) -> str:
    """rcl's complaint about the command line's ``--ros-args``, in one line (without the C
    source locations rcl appends)."""
    text = " ".join(str(exc).split())
    return text.split(". Error:")[0].split(", at /")[0]


def crashed(name: str, exc: BaseException, when: str = "") -> int:
    """Say that ``name`` crashed (one line naming it, then the traceback); exit code 1."""
    print(f"[{name}] error: crashed{when}: {type(exc).__name__}: {exc}", file=sys.stderr,
          flush=True)
    traceback.print_exception(exc)
    return 1


def run_nodes(entries: list[NodeEntry], args: list[str] | None = None) -> int:
    """Run ``entries``' nodes in this process on one executor until SIGINT/SIGTERM, as
    rclcpp's component containers do: each a ROS node of its own, talking to the others only
    through its topics (a ``-p`` on the command line reaches each of them; a parameter file
    each node its sections). 0 on a normal stop, 2 on a start-up error (one line naming the
    node, no traceback) or nodes that cannot share a process (:func:`check_shareable`), else
    what the spin returns: the one of the node that runs its own loop, if there is one.
    A crash is named by its node (``[name] error: crashed: ...``, then the traceback), exit 1:
    an exception out of a node's constructor (``crashed at start-up``), out of one of its
    callbacks (:func:`name_callbacks`, in a process of several), or out of the loop of the node
    that drives the process; one from neither (rclpy, an entity it did not wrap) names the
    driving node if there is one, else the process's nodes. The
    executor: the events executor unless an entry or ``EXOTER_EXECUTOR=single`` asks for the
    single-threaded one. Nodes are made in order and closed and destroyed in reverse, each
    even if another one's close fails."""
    label = "+".join(e.name for e in entries) or "exoter"
    try:
        check_shareable(entries)
    except SharingError as exc:
        return fail(label, str(exc), 2)
    stop = StopSignals()
    previous = {sig: signal.signal(sig, stop.arrived)
                for sig in (signal.SIGINT, signal.SIGTERM)}
    nodes: list[Node] = []
    code = 0
    try:
        try:  # rcl parses the command line's --ros-args here (and starts the middleware)
            rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
        except (_rclpy.RCLInvalidROSArgsError, _rclpy.RCLError) as exc:
            code = fail(label, f"cannot start ROS: {bad_ros_args(exc)}", 2)
            return code
        code = _spin_nodes(entries, nodes, stop, label)
    finally:
        code = _close_nodes(nodes, code)
        if rclpy.ok():
            rclpy.shutdown()
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return code


def _spin_nodes(entries: list[NodeEntry], nodes: list[Node], stop: StopSignals,
                label: str) -> int:
    for entry in entries:
        try:
            nodes.append(entry.make())
        except entry.startup_errors as exc:
            return fail(entry.name, str(exc), 2)
        except Exception as exc:  # noqa: BLE001 - named by its node, then the traceback
            return crashed(entry.name, exc, " at start-up")
    for node in nodes:  # a process-wide -p reaches every node: a sibling's is known
        warning = unknown_overrides(node, tuple(n for n in nodes if n is not node))
        if warning:
            node.get_logger().warning(warning)
    kinds = {e.executor_kind for e in entries} - {None}
    try:
        executor = new_executor(nodes[0].context, kinds.pop() if kinds else None)
    except ValueError as exc:  # a bad EXOTER_EXECUTOR
        return fail(label, str(exc), 2)
    if len(nodes) > 1:
        for node in nodes:
            name_callbacks(node)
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
        owner = owner_of(exc) or (entries[driver].name if driver is not None else label)
        return crashed(owner, exc)


def _close_nodes(nodes: list[Node], code: int) -> int:
    """Close (if it can) and destroy each node, the last made first; a node whose close or
    destroy fails is named, the others are still closed; the exit code becomes 1 unless it
    already says what went wrong."""
    for node in reversed(nodes):
        name = node.get_name()
        for step in (getattr(node, "close", None), node.destroy_node):
            if not callable(step):
                continue
            try:
                step()
            except Exception as exc:  # noqa: BLE001 - the others are still closed
                if code == 0:
                    code = crashed(name, exc, " while stopping")
                else:
                    print(f"[{name}] error: also failed while stopping: "
                          f"{type(exc).__name__}: {exc}", file=sys.stderr, flush=True)
    return code
