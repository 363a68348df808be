"""The mode selector's tick schedule on a clock read from /clock
(exoter_ros_common.clock_tick.TickSchedule)."""

from __future__ import annotations

import pytest

from exoter_ros_common.clock_tick import TickSchedule

MS = 1_000_000


def _ticks(schedule: TickSchedule, times_s: list[float]) -> list[float]:
    return [t for t in times_s if schedule.due(round(t * 1e9))]


def test_a_tick_per_period_from_the_first_reading() -> None:
    s = TickSchedule(0.5)
    times = [round(0.02 * k, 2) for k in range(0, 101)]  # /clock every control period, 2 s
    assert _ticks(s, times) == [0.5, 1.0, 1.5, 2.0]


def test_a_late_reading_ticks_once_and_keeps_the_grid() -> None:
    s = TickSchedule(0.5)
    assert _ticks(s, [0.0, 0.3, 1.73, 1.8, 2.0, 2.4, 2.5]) == [1.73, 2.0, 2.5]


def test_the_clock_going_back_starts_the_schedule_again() -> None:
    s = TickSchedule(0.5)
    assert _ticks(s, [0.0, 0.5, 1.0, 1.2]) == [0.5, 1.0]
    assert _ticks(s, [0.1, 0.4, 0.6, 1.1]) == [0.6, 1.1]  # a restarted simulation


@pytest.mark.parametrize("start_ms", [0, 200, 130, 7, 999, 12_340])
def test_one_tick_per_period_whatever_the_first_reading(start_ms: int) -> None:
    """A tick every 0.5 s of /clock every 20 ms from any start (no double ticks from
    rounding: the schedule is in integer nanoseconds)."""
    s = TickSchedule(0.5)
    stamps = [(start_ms + 20 * k) * MS for k in range(0, 501)]  # 10 s
    ticks = [t for t in stamps if s.due(t)]
    assert len(ticks) == 20
    assert all(b - a == 500 * MS for a, b in zip(ticks, ticks[1:], strict=False))


def test_a_period_must_be_positive() -> None:
    with pytest.raises(ValueError, match="must be > 0"):
        TickSchedule(0.0)
