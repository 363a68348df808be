"""Who the sim's state reaches (ROS-free): the lockstep sim republishes its held state as
soon as a new peer matched, instead of at its next periodic republication; the paused sim
starts only once its publishers have matched every subscription the graph knows of.

Discovery is not symmetric: a subscriber may have matched the sim's publisher (and say so)
while the sim's publisher has not matched it yet. A state published before that match
reaches no one there, and the planner cannot answer a state it never received.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable, Iterable


class MatchCounts:
    """The match counts (subscriptions of each state topic, publishers of the command topic)
    as they were when the state last went out, and whether any has grown since."""

    def __init__(self) -> None:
        self._sent: dict[Hashable, int] = {}
        self._counters: dict[Hashable, Callable[[], int]] = {}

    def clear(self) -> None:
        """A new publication of the state begins: only what it sends counts (a topic it does
        not send this time, such as a tick without a VO update, cannot have been missed)."""
        self._sent.clear()
        self._counters.clear()

    def sent(self, key: Hashable, count: int, counter: Callable[[], int]) -> None:
        """The state went out to ``count`` matches of ``key``; ``counter()`` counts them now."""
        self._sent[key] = count
        self._counters[key] = counter

    def grown(self) -> bool:
        """Whether a count is larger now than when the state last went out."""
        return any(self._counters[key]() > n for key, n in self._sent.items())


UNPAUSE_MATCH_WAIT_S = 5.0  # wall s from the first ~/unpause after which the sim starts anyway


def match_gaps(publishers: Iterable[tuple[str, int, int]]) -> list[str]:
    """``'/imu 1 of 2'`` for each (topic, subscriptions its publisher matched, subscriptions
    on the graph) whose publisher has matched fewer than the graph knows of."""
    return [f"{topic} {matched} of {known}" for topic, matched, known in publishers
            if matched < known]


class StartGate:
    """The paused sim's answer to ~/unpause: wait while a state publisher has not matched
    every subscription on the graph (the run's first state would miss it), at most
    ``wait_s`` from the first request, then start anyway, saying what was not matched."""

    def __init__(self, wait_s: float = UNPAUSE_MATCH_WAIT_S) -> None:
        self.wait_s = wait_s
        self._first: float | None = None

    def answer(self, gaps: list[str], now: float) -> tuple[bool, str]:
        """(start now, the message) for a request at wall time ``now``."""
        if self._first is None:
            self._first = now
        waited = now - self._first
        if not gaps:
            return True, "starting from t = 0"
        if waited < self.wait_s:
            return False, f"waiting for matches: {', '.join(gaps)}"
        return True, (f"starting from t = 0 after {waited:.1f} s without every match: "
                      f"{', '.join(gaps)}")
