"""The log time of a recorded message: simulation time when the graph has a /clock, else
wall time (ROS-free, so the rule is unit-tested without DDS).

Modes (``time_source``):

* ``auto`` (default): the bag is in simulation time if a /clock message arrives, in wall
  time otherwise. Until that is known, messages are *held* (with their wall receive time):
  the first /clock message decides ``sim`` and the held messages get its time (they came
  before the simulation's first instant); if ``clock_wait_s`` wall seconds pass after the
  first held message with no /clock publisher in the graph, or ``max_held`` messages are
  held, the bag is in wall time and the held messages keep their receive times. One bag
  never mixes the two time bases: a /clock appearing after that stays in wall time.
* ``sim``: wait for /clock however long it takes (held messages are kept in memory).
* ``wall``: wall time from the start (no holding).

Receive times are DDS reception times (the rmw message info), so batching in the recorder
does not shift them. In simulation time a message's log time is the value of the latest
/clock message *received before it* (by reception time; the recorder takes pending /clock
messages before stamping anything). Publish time = log time.
"""

from __future__ import annotations

import struct

HISTORY_KEEP = 4096  # /clock receptions kept to stamp messages taken later

TIME_SOURCES = ("auto", "sim", "wall")
SIM, WALL = "sim", "wall"


def clock_ns_from_cdr(data: bytes) -> int:
    """The time in a serialized rosgraph_msgs/Clock (CDR: 4-byte header, sec, nanosec)."""
    if len(data) < 12:
        raise ValueError("a /clock message shorter than 12 bytes")
    little = data[1] & 1 == 1  # CDR_LE / PL_CDR_LE
    sec, nanosec = struct.unpack_from("<iI" if little else ">iI", data, 4)
    return sec * 1_000_000_000 + nanosec


class LogClock:
    """Decides the time base and stamps messages; see the module docstring."""

    def __init__(self, source: str = "auto", clock_wait_s: float = 10.0,
                 max_held: int = 200_000) -> None:
        if source not in TIME_SOURCES:
            raise ValueError(f"time_source must be one of {', '.join(TIME_SOURCES)}, "
                             f"got {source!r}")
        self.source = source
        self.clock_wait_ns = int(clock_wait_s * 1e9)
        self.max_held = max_held
        self.mode: str | None = WALL if source == WALL else None
        self.latest_clock_ns: int | None = None
        self._history: list[tuple[int, int]] = []  # (reception ns, clock ns), in order
        self.first_held_wall_ns: int | None = None
        self.late_clock = False  # a /clock came after the bag was set to wall time

    def on_clock(self, clock_ns: int, received_ns: int) -> bool:
        """Note a /clock message; True if it just decided simulation time."""
        self.latest_clock_ns = clock_ns
        if self._history and received_ns < self._history[-1][0]:
            received_ns = self._history[-1][0]
        self._history.append((received_ns, clock_ns))
        if len(self._history) > 2 * HISTORY_KEEP:
            del self._history[:HISTORY_KEEP]
        if self.mode is None:
            self.mode = SIM
            return True
        if self.mode == WALL:
            self.late_clock = True
        return False

    def sim_time_at(self, received_ns: int) -> int:
        """The latest /clock received at or before ``received_ns`` (else the oldest known)."""
        hist = self._history
        i = len(hist) - 1
        while i > 0 and hist[i][0] > received_ns:
            i -= 1
        return hist[i][1]

    def stamp(self, received_ns: int) -> int | None:
        """The log time of a message received at ``received_ns`` (wall), or None: hold it
        until the time base is decided."""
        if self.mode == SIM:
            return self.sim_time_at(received_ns)
        if self.mode == WALL:
            return received_ns
        if self.first_held_wall_ns is None:
            self.first_held_wall_ns = received_ns
        return None

    def held_stamp(self, received_ns: int) -> int:
        """The log time of a message held until the time base was decided."""
        if self.mode == SIM and self._history:
            return self.sim_time_at(received_ns)
        return received_ns

    def maybe_decide_wall(self, now_wall_ns: int, clock_publishers: bool, held: int) -> bool:
        """In auto mode, decide wall time if waiting longer makes no sense; True if it did."""
        if self.mode is not None or self.source != "auto" or self.first_held_wall_ns is None:
            return False
        waited = now_wall_ns - self.first_held_wall_ns
        if held >= self.max_held or (not clock_publishers and waited >= self.clock_wait_ns):
            self.mode = WALL
            return True
        return False

    def finish(self) -> str:
        """At the end of a recording: the time base (wall if it was never decided)."""
        if self.mode is None:
            self.mode = WALL
        return self.mode
