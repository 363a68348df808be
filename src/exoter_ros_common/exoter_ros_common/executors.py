"""The executor an ExoTeR process spins: rclpy's events executor for the processes on the
lockstep loop, the ``SingleThreadedExecutor`` for the others.

rclpy's ``SingleThreadedExecutor`` rebuilds its wait set in Python on every wake-up; on this
2-core machine that cost the planner 2.3-2.6 ms of CPU per 20 ms control period of a
lockstep run (its own work: 0.22 ms), 0.8-1.1 ms with the events executor (docs/RESULTS.md
section 14.4; ``exoter bench graph`` reports both).
``rclpy.experimental.EventsExecutor`` (in rclpy since 7.1.4, Jazzy's backport) dispatches
from C++ in the order the messages arrived. ``spin_once``, ``spin_until_future_complete`` and
``shutdown`` are what the nodes and the graph clients use of either. The processes on the
lockstep loop take it (the sim node, the planner, the scenario runner's observer); the
others keep the ``SingleThreadedExecutor``: the recorder and the Foxglove bridge take their
raw messages themselves (the events executor fails on that), a general GraphClient creates
and destroys subscriptions while spinning (failed too), and the mode selector missed a
subscription-match event with it in a demo run.
``EXOTER_EXECUTOR=single`` in the environment selects the ``SingleThreadedExecutor`` for all
(to rule the events executor out when hunting a problem).
"""

from __future__ import annotations

import os
import sys
from collections.abc import Mapping

from rclpy.context import Context
from rclpy.executors import Executor, SingleThreadedExecutor

EXECUTOR_ENV = "EXOTER_EXECUTOR"
EVENTS, SINGLE = "events", "single"


def executor_kind(env: Mapping[str, str] | None = None) -> str:
    """``events`` (the default) or ``single``, from ``EXOTER_EXECUTOR``; raises ValueError
    on anything else."""
    value = (os.environ if env is None else env).get(EXECUTOR_ENV, "").strip() or EVENTS
    if value not in (EVENTS, SINGLE):
        raise ValueError(f"{EXECUTOR_ENV}={value!r}: expected {EVENTS!r} or {SINGLE!r}")
    return value


def new_executor(context: Context, kind: str | None = None) -> Executor:
    """The executor ``kind`` (default :func:`executor_kind`) on ``context``.

    A node that takes messages itself (the recorder's raw subscriptions, drained with
    ``take_raw``) asks for ``single``: the events executor takes each message it is told of.
    """
    if (kind or executor_kind()) == SINGLE:
        return SingleThreadedExecutor(context=context)
    from rclpy.experimental import EventsExecutor

    # its factory enables faulthandler on sys.stderr, which needs a file descriptor (pytest's
    # capture has none): the process's own stderr then
    stderr = sys.stderr
    try:
        stderr.fileno()
    except (AttributeError, OSError, ValueError):
        sys.stderr = sys.__stderr__
    try:
        return EventsExecutor(context=context)
    finally:
        sys.stderr = stderr
