"""What drives a traverse's mode: the two kinds of selector a traverse (and the selector
benchmark) can run.

* An :class:`OnboardSelector` sees what the ``exoter_mode_selector`` node sees: the slip
  estimator's estimates (:class:`~exoter_core.onboard.selection.mode_selection.ModeEstimate`, each
  with its uncertainty), the planner's active mode and the visual odometry's pose; its decisions
  command the mode and may ask for an accelerated step. It never sees the course or the ground
  truth. :class:`~exoter_core.onboard.selection.mode_selection.ModeSelector` is one; a selector of
  your own is any class with these members (docs: README, *Score your own selector*). It is
  defined onboard (:mod:`exoter_core.onboard.selection.selector_tick`, with the order a tick
  feeds it in) and named here too.
* A :class:`CourseBaseline` is told base_link's true path coordinate and knows the course:
  the oracle and the plan (evaluation only, never onboard).
"""

from __future__ import annotations

from typing import Protocol, TypeGuard, runtime_checkable

from exoter_core.onboard.selection.mode_selection import Decision
from exoter_core.onboard.selection.selector_tick import OnboardSelector

__all__ = ["CourseBaseline", "OnboardSelector", "is_onboard"]


@runtime_checkable
class CourseBaseline(Protocol):
    mode: str

    def update(self, t: float, x: float, active_mode: str) -> Decision | None: ...


def is_onboard(selector: object) -> TypeGuard[OnboardSelector]:
    """Whether ``selector`` is an onboard selector (else a course baseline, or None)."""
    return isinstance(selector, OnboardSelector)
