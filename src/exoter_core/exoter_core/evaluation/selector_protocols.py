"""What drives a traverse's mode: the two kinds of selector a traverse (and the selector
benchmark) can run.

* An :class:`OnboardSelector` sees what the ``exoter_mode_selector`` node sees: the slip
  estimator's estimates (:class:`~exoter_core.onboard.selection.mode_selection.ModeEstimate`, each
  with its uncertainty), the planner's active mode and the visual odometry's pose; its decisions
  command the mode and may ask for an accelerated step. It never sees the course or the ground
  truth. :class:`~exoter_core.onboard.selection.mode_selection.ModeSelector` is one; a selector of
  your own is any class with these members (docs: README, *Score your own selector*).
* A :class:`CourseBaseline` is told base_link's true path coordinate and knows the course:
  the oracle and the plan (evaluation only, never onboard).
"""

from __future__ import annotations

from typing import Protocol, TypeGuard, runtime_checkable

from exoter_core.onboard.selection.mode_selection import Decision, ModeEstimate


@runtime_checkable
class OnboardSelector(Protocol):
    mode: str  # the commanded mode (normal_driving, wheel_walking or stop)

    def on_active_mode(self, t: float, active_mode: str) -> None: ...

    def on_estimate(self, est: ModeEstimate) -> Decision | None: ...

    def on_pose(self, t: float, x: float, y: float) -> Decision | None: ...

    def tick(self, t: float) -> Decision | None: ...


@runtime_checkable
class CourseBaseline(Protocol):
    mode: str

    def update(self, t: float, x: float, active_mode: str) -> Decision | None: ...


def is_onboard(selector: object) -> TypeGuard[OnboardSelector]:
    """Whether ``selector`` is an onboard selector (else a course baseline, or None)."""
    return isinstance(selector, OnboardSelector)
