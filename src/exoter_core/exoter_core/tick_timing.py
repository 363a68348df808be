"""Cheap cumulative timers of a loop's phases, and the one-line summary a node logs on stop.

ROS-free: one implementation for the nodes (their phases per control period) and the
in-process traverse (its parts per control tick, ``exoter bench traverse``). A node keeps one
:class:`PhaseTimer`, adds the wall time of its phases to it
(``time.perf_counter`` pairs around each: a fraction of a microsecond a phase) and logs
:meth:`PhaseTimer.summary_line` when it stops; ``exoter bench graph`` reads that line back
from the node's log with :func:`parse_summary` and reports the time per control period by
phase. Nothing is published: the graph carries no extra topic for it.

The line::

    timing summary: node=exoter_sim_node ticks=1000 wall_s=7.012 cpu_s=3.456 advance=2.301/1000 ...

``ticks`` is the node's count of its unit of work (the sim's control periods, the planner's
answers), ``wall_s`` and ``cpu_s`` the wall and process CPU time (every thread, the DDS ones
too) from the first to the last tick, and each ``phase=total_s/count`` the wall time spent
in that phase and how often it ran.
"""

from __future__ import annotations

import re
import time
from dataclasses import dataclass, field

MARKER = "timing summary:"
_FIELD = re.compile(r"(\w+)=(\S+)")


@dataclass
class PhaseTimer:
    """Cumulative seconds and counts per phase, and the wall and CPU span of the ticks."""

    node: str
    totals: dict[str, float] = field(default_factory=dict)
    counts: dict[str, int] = field(default_factory=dict)
    ticks: int = 0
    _first: tuple[float, float] | None = None  # (perf_counter, process_time) at tick 1
    _last: tuple[float, float] | None = None

    def add(self, phase: str, seconds: float) -> None:
        self.totals[phase] = self.totals.get(phase, 0.0) + seconds
        self.counts[phase] = self.counts.get(phase, 0) + 1

    def tick(self) -> None:
        """One unit of work done: the span runs from the first call to the last."""
        now = (time.perf_counter(), time.process_time())
        if self._first is None:
            self._first = now
        self._last = now
        self.ticks += 1

    def span(self) -> tuple[float, float]:
        """Wall and CPU seconds from the first tick to the last (0, 0 before two ticks)."""
        if self._first is None or self._last is None:
            return 0.0, 0.0
        return self._last[0] - self._first[0], self._last[1] - self._first[1]

    def summary(self) -> TimingSummary:
        wall, cpu = self.span()
        return TimingSummary(self.node, self.ticks, wall, cpu,
                             {name: (self.totals[name], self.counts[name])
                              for name in self.totals})

    def summary_line(self) -> str:
        wall, cpu = self.span()
        phases = " ".join(f"{name}={self.totals[name]:.6f}/{self.counts[name]}"
                          for name in self.totals)
        return (f"{MARKER} node={self.node} ticks={self.ticks} wall_s={wall:.6f} "
                f"cpu_s={cpu:.6f} {phases}").rstrip()


@dataclass(frozen=True)
class TimingSummary:
    """A parsed summary line (:meth:`PhaseTimer.summary_line`)."""

    node: str
    ticks: int
    wall_s: float
    cpu_s: float
    phases: dict[str, tuple[float, int]]  # name -> (total seconds, count), in logged order

    def per_tick_ms(self, seconds: float) -> float:
        """``seconds`` spread over the ticks, in ms (NaN without a tick)."""
        return seconds / self.ticks * 1e3 if self.ticks else float("nan")


def parse_summary(text: str) -> TimingSummary | None:
    """The last summary line in ``text`` (a node's log), or None if there is none or it is
    malformed."""
    lines = [line for line in text.splitlines() if MARKER in line]
    if not lines:
        return None
    fields = dict(_FIELD.findall(lines[-1].split(MARKER, 1)[1]))
    try:
        node, ticks = fields.pop("node"), int(fields.pop("ticks"))
        wall, cpu = float(fields.pop("wall_s")), float(fields.pop("cpu_s"))
        phases: dict[str, tuple[float, int]] = {}
        for name, value in fields.items():
            total, count = value.split("/")
            phases[name] = (float(total), int(count))
    except (KeyError, ValueError):
        return None
    return TimingSummary(node, ticks, wall, cpu, phases)
