"""The nodes' phase timers, their summary line, its parser and the bench's breakdown (no ROS)."""

from __future__ import annotations

import math

import pytest

from exoter_cli.bench.breakdown import breakdown_lines
from exoter_core.tick_timing import PhaseTimer, TimingSummary, parse_summary


def _timer() -> PhaseTimer:
    timer = PhaseTimer("exoter_sim_node")
    for _ in range(4):
        timer.add("advance", 0.002)
        timer.add("wait", 0.001)
        timer.tick()
    timer.add("convert", 0.0005)
    return timer


def test_timer_accumulates_seconds_and_counts_per_phase() -> None:
    timer = _timer()
    assert timer.ticks == 4
    assert timer.totals["advance"] == pytest.approx(0.008)
    assert timer.counts == {"advance": 4, "wait": 4, "convert": 1}
    wall, cpu = timer.span()
    assert wall >= 0.0 and cpu >= 0.0


def test_span_is_zero_before_a_tick() -> None:
    assert PhaseTimer("x").span() == (0.0, 0.0)


def test_summary_line_parses_back_from_a_log() -> None:
    timer = _timer()
    log = ("[INFO] [1.0] [exoter_sim_node]: terrain 4\n"
           f"[INFO] [2.0] [exoter_sim_node]: {timer.summary_line()}\n"
           "[INFO] [3.0] [rclpy]: shutting down\n")
    s = parse_summary(log)
    assert s is not None
    assert (s.node, s.ticks) == ("exoter_sim_node", 4)
    assert list(s.phases) == ["advance", "wait", "convert"]
    assert s.phases["advance"] == (pytest.approx(0.008), 4)
    assert s.phases["convert"] == (pytest.approx(0.0005), 1)
    assert s.per_tick_ms(s.phases["advance"][0]) == pytest.approx(2.0)
    assert timer.summary().phases == {k: (timer.totals[k], timer.counts[k])
                                      for k in timer.totals}


def test_the_last_summary_line_counts() -> None:
    first, second = PhaseTimer("a"), PhaseTimer("b")
    second.tick()
    s = parse_summary(f"{first.summary_line()}\n{second.summary_line()}\n")
    assert s is not None and (s.node, s.ticks) == ("b", 1)


@pytest.mark.parametrize("text", [
    "", "no summary here\n", "timing summary: node=x ticks=lots wall_s=1 cpu_s=1\n",
    "timing summary: node=x wall_s=1 cpu_s=1\n",
    "timing summary: node=x ticks=1 wall_s=1 cpu_s=1 advance=0.1\n",
])
def test_missing_or_malformed_summary_is_none(text: str) -> None:
    assert parse_summary(text) is None


def test_per_tick_without_ticks_is_nan() -> None:
    assert math.isnan(TimingSummary("x", 0, 0.0, 0.0, {}).per_tick_ms(1.0))


def test_breakdown_reports_each_node_per_tick() -> None:
    sim = TimingSummary("exoter_sim_node", 100, 0.4, 0.3,
                        {"advance": (0.2, 100), "wait": (0.1, 99), "command": (0.001, 100),
                         "unheard": (0.0002, 300)})
    planner = TimingSummary("exoter_planner", 100, 0.4, 0.1,
                            {"states": (0.001, 100), "imu": (0.03, 100), "update": (0.02, 100)})
    observer = TimingSummary("observer", 2, 0.5, 0.05, {"spin": (0.49, 60),
                                                         "callbacks": (0.003, 300)})
    text = "\n".join(breakdown_lines(sim, planner, observer, run_ticks=100))
    assert "exoter_sim_node: 100 ticks, 4.000 ms/tick wall" in text
    assert "physics (sim.advance): 2.000 ms/tick (100 calls)" in text
    assert "of which the command callback: 0.010 ms/tick (100 calls)" in text
    assert "topics without a subscriber, skipped: 0.002 ms/tick (300 calls)" in text
    assert "CPU (all threads): 3.000 ms/tick, 75 % of a core" in text
    assert "/imu callbacks: 0.300 ms/tick (100 calls)" in text
    # the planner's CPU outside its callbacks: 0.1 s - 0.031 s over 100 answers
    assert "CPU outside its callbacks (executor, /clock, DDS): 0.690 ms/tick" in text
    assert "runner's observer: over the run's 100 ticks, 5.000 ms/tick wall" in text
    assert "of which callbacks: 0.030 ms/tick (300 calls)" in text
    assert "spin_once(0)" not in text  # a phase a node did not report is left out
    # the sim and the planner in one process: the planner's CPU is the process's
    shared = "\n".join(breakdown_lines(sim, planner, observer, run_ticks=100, shared=True))
    assert "CPU (all threads): 1.000 ms/tick, 25 % of a core (the process's, shared with " \
        "the sim)" in shared
    assert "CPU outside its callbacks" not in shared


def test_breakdown_says_what_is_missing() -> None:
    text = "\n".join(breakdown_lines(None, None, None, run_ticks=10))
    assert "sim node: no timing summary in its log" in text
    assert "planner: no timing summary in its log" in text
    assert "observer: no timing" in text
