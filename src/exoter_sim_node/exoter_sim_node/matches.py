"""Who the held state went out to (ROS-free): the lockstep sim republishes its held state as
soon as a new peer matched, instead of at its next periodic republication.

Discovery is not symmetric: at a run's start the scenario runner freezes the sim while the
planner comes up, so the planner matches the sim's publishers but the sim matches the
planner only after it continues. A state published before that match reaches no one, and
the planner cannot answer a state it never received.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable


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
