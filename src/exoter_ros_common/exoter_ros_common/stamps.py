"""Simulation time as builtin_interfaces/Time and back (integer nanoseconds are exact)."""

from __future__ import annotations

from builtin_interfaces.msg import Time


def seconds_to_ns(t: float) -> int:
    """Time in seconds as integer nanoseconds (the key of lockstep matching)."""
    return int(round(t * 1e9))


def ns_to_stamp(t_ns: int) -> Time:
    sec, nanosec = divmod(int(t_ns), 1_000_000_000)
    return Time(sec=sec, nanosec=nanosec)


def to_stamp(t: float) -> Time:
    """Time in seconds as a builtin_interfaces/Time."""
    return ns_to_stamp(seconds_to_ns(t))


def stamp_ns(stamp: Time) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def stamp_seconds(stamp: Time) -> float:
    """A builtin_interfaces/Time as seconds (the nodes' time base: simulation time)."""
    return stamp.sec + stamp.nanosec / 1e9


def ns_to_seconds(t_ns: int) -> float:
    """Stamp nanoseconds as seconds, exactly as :func:`stamp_seconds` reads that stamp."""
    sec, nanosec = divmod(int(t_ns), 1_000_000_000)
    return sec + nanosec / 1e9
