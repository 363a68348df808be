"""The executor an ExoTeR process spins: rclpy's events executor, except for the few nodes
it does not serve.

rclpy's ``SingleThreadedExecutor`` rebuilds its wait set in Python on every wake-up; on this
2-core machine that cost the planner 2.3-2.6 ms of CPU per 20 ms control period of a
lockstep run (its own work: 0.22 ms), 0.8-1.1 ms with the events executor (docs/RESULTS.md
section 14.4; ``exoter bench graph`` reports both).
``rclpy.experimental.EventsExecutor`` (in rclpy since 7.1.4, Jazzy's backport) dispatches
from C++ in the order the messages arrived. ``spin_once``, ``spin_until_future_complete`` and
``shutdown`` are what the nodes and the graph clients use of either.

The nodes take it by default (``node_main.run_node``; the bag replay node too, which spins
only for its parameter services), the scenario runner's observer too. Two keep the
``SingleThreadedExecutor``: the recorder and the Foxglove bridge take their raw
messages themselves (``take_raw``); the events executor takes each message it is told of, and
failed on that. A general ``GraphClient``, which creates and destroys subscriptions while
spinning, failed with it too. Two of its limits are worked around:
- it fires a timer of the ROS clock late and in bursts under simulation time (measured: 511
  calls of a 0.1 s timer over 27 s of simulated time, while the simulation had reached 43 s;
  the single-threaded one: 110 calls over 11 s), so the mode selector's tick comes from
  ``/clock`` (``exoter_ros_common.clock_tick``);
- a subscription's matched event was once missed, so matches are polled
  (``exoter_ros_common.matching``).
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
