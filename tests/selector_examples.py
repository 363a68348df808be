"""Selectors by import path for the benchmark's tests (what a user's own selector looks like)."""

from __future__ import annotations

from exoter_core.onboard.selection.mode_selection import Decision


class AlwaysNormalDriving:
    """The smallest onboard selector: normal driving, whatever the estimates say."""

    def __init__(self, table, switch_costs) -> None:
        self.mode = "normal_driving"

    def on_active_mode(self, t: float, active_mode: str) -> None:
        pass

    def on_estimate(self, est) -> Decision | None:
        return None

    def on_pose(self, t: float, x: float, y: float) -> Decision | None:
        return None

    def tick(self, t: float) -> Decision | None:
        return None


class CrashesAfterOneSecond(AlwaysNormalDriving):
    def tick(self, t: float) -> Decision | None:
        if t > 1.0:
            raise RuntimeError("selector bug")
        return None


class NotASelector:
    def __init__(self, table, switch_costs) -> None:
        pass
