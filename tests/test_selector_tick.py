"""One tick of an onboard selector (exoter_core.onboard.selection.selector_tick): the order the
in-process traverse and the selector node in lockstep feed it in, one implementation."""

from __future__ import annotations

import inspect

import pytest

from exoter_core.evaluation import traverse
from exoter_core.onboard.selection.mode_selection import Decision, DecisionCode, ModeEstimate
from exoter_core.onboard.selection.selector_tick import OnboardSelector, feed_tick


class Recorder:
    """A selector that logs what it is fed and decides on every estimate and pose."""

    mode = "normal_driving"

    def __init__(self) -> None:
        self.calls: list[tuple[str, float]] = []

    def _d(self, t: float, code: DecisionCode) -> Decision:
        return Decision(t=t, mode=self.mode, switched=False, code=code, reason=str(code),
                        active_mode=self.mode)

    def on_active_mode(self, t: float, active_mode: str) -> None:
        if active_mode not in ("normal_driving", "wheel_walking", "stop"):
            raise ValueError(f"unknown active mode {active_mode!r}")
        self.calls.append(("active_mode", t))

    def on_estimate(self, est: ModeEstimate) -> Decision | None:
        self.calls.append(("estimate", est.t))
        return self._d(est.t, DecisionCode.STAY)

    def on_pose(self, t: float, x: float, y: float) -> Decision | None:
        self.calls.append(("pose", t))
        return None

    def tick(self, t: float) -> Decision | None:
        self.calls.append(("tick", t))
        return self._d(t, DecisionCode.REQUEST_STEP)


def test_a_tick_feeds_the_mode_then_the_estimates_then_the_poses_then_time() -> None:
    sel = Recorder()
    assert isinstance(sel, OnboardSelector)
    ests = [ModeEstimate(0.9, "normal_driving", True, 0.1, 0.0),
            ModeEstimate(0.95, "normal_driving", True, 0.1, 0.0)]
    made = feed_tick(sel, 1.0, "normal_driving", ests, [(0.5, 1.0, 0.0), (0.7, 1.1, 0.0)])
    assert sel.calls == [("active_mode", 1.0), ("estimate", 0.9), ("estimate", 0.95),
                         ("pose", 0.5), ("pose", 0.7), ("tick", 1.0)]
    assert [(d.t, d.code) for d in made] == [(0.9, DecisionCode.STAY), (0.95, DecisionCode.STAY),
                                             (1.0, DecisionCode.REQUEST_STEP)]  # Nones dropped


def test_an_unknown_active_mode_raises_before_anything_is_fed() -> None:
    sel = Recorder()
    with pytest.raises(ValueError, match="unknown active mode 'flying'"):
        feed_tick(sel, 1.0, "flying", [ModeEstimate(0.9, "normal_driving", True, 0.1, 0.0)], [])
    assert sel.calls == []


def test_the_traverse_feeds_its_selector_through_feed_tick() -> None:
    """One implementation: the in-process loop calls feed_tick and none of the selector's
    input methods itself (the node in lockstep calls it too: its graph test)."""
    source = inspect.getsource(traverse.run_traverse)
    assert "feed_tick(onboard," in source
    for method in ("on_active_mode", "on_estimate", "on_pose", ".tick("):
        assert f"onboard.{method.lstrip('.')}" not in source, method
