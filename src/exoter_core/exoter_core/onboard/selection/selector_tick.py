"""One control tick of an onboard selector: what it is fed, and in which order.

One implementation for the in-process traverse (:mod:`exoter_core.evaluation.traverse`) and the
``exoter_mode_selector`` node in lockstep (each ``exoter_slip_estimator/tick``): the planner's
active mode at the tick, then the slip estimates made at the tick, then the visual-odometry
poses delivered at it (the no-progress veto), then time passing (the request for an
accelerated step). The decisions go to the planner for its next tick.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol, runtime_checkable

from exoter_core.onboard.selection.mode_selection import Decision, ModeEstimate


@runtime_checkable
class OnboardSelector(Protocol):
    """What an onboard selector is: it sees what the ``exoter_mode_selector`` node sees, the
    slip estimator's estimates (each with its uncertainty), the planner's active mode and the
    visual odometry's pose; its decisions command the mode and may ask for an accelerated step.
    :class:`~exoter_core.onboard.selection.mode_selection.ModeSelector` is one."""

    mode: str  # the commanded mode (normal_driving, wheel_walking or stop)

    def on_active_mode(self, t: float, active_mode: str) -> None: ...

    def on_estimate(self, est: ModeEstimate) -> Decision | None: ...

    def on_pose(self, t: float, x: float, y: float) -> Decision | None: ...

    def tick(self, t: float) -> Decision | None: ...


def feed_tick(selector: OnboardSelector, t: float, active_mode: str,
              estimates: Sequence[ModeEstimate],
              poses: Sequence[tuple[float, float, float]]) -> list[Decision]:
    """Feed ``selector`` the tick at ``t`` (s): the active mode, the estimates made at it, the
    poses (t_capture, x, y) delivered at it, then ``tick``; its decisions, in that order.
    ValueError (from ``on_active_mode``) for an unknown active mode, before anything else."""
    selector.on_active_mode(t, active_mode)
    made = [selector.on_estimate(est) for est in estimates]
    made += [selector.on_pose(*pose) for pose in poses]
    made.append(selector.tick(t))
    return [d for d in made if d is not None]
