"""The localization filter fed from the onboard ticks: one implementation for every reader of
the onboard pose (the localization node's ``odometry/filtered``, the planner's heading hold and
the path follower with ``steering.pose_source: filter``, the in-process runs); ROS-free.

Per control tick :meth:`Localizer.tick` predicts the filter with the tick's inputs
(:class:`~exoter_core.onboard.localization.feed.FilterFeed`) and then applies the
visual-odometry updates queued so far (:meth:`Localizer.add_vo`, the caller queues an update
when it is delivered), each at its capture time, oldest capture first: the filter propagates
the ticks since again, so an update applied one tick later gives the same state.

The planner answers the joint state of tick t before it knows its own gait state of t, which
the filter's tick needs; :meth:`Localizer.pose_ahead` gives the pose at t from the filter
through t - 1, with the updates queued by then that were captured by t - 1, and the readings of
t. Its heading is the one the localization node publishes for t, to the last bit (the
prediction's heading does not depend on the mode, and an update applied before or after the
tick's prediction gives the same state); its position is, unless the mode changes at t.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from exoter_core.geometry import Pose2D
from exoter_core.onboard.estimation.estimator_inputs import TickInput
from exoter_core.onboard.localization.feed import FilterFeed
from exoter_core.onboard.localization.filter import (
    STAMP_TOLERANCE_S,
    FilteredState,
    LocalizationFilter,
    LocalizationSettings,
)
from exoter_core.sensors.readings import VoSample


def _finite(v: tuple[float, float, float] | None) -> tuple[float, float, float] | None:
    return v if v is not None and all(math.isfinite(c) for c in v) else None


@dataclass
class Localizer:
    """The filter, its feed and the visual-odometry updates not yet applied.

    ``smooth_lagged_data`` False: an update captured before the tick it is applied at is not
    used (robot_localization's parameter of that name)."""

    settings: LocalizationSettings
    wheel_radius: float
    smooth_lagged_data: bool = True
    filter: LocalizationFilter = field(init=False)
    _feed: FilterFeed = field(init=False, default_factory=FilterFeed)
    _pending: list[VoSample] = field(init=False, default_factory=list)
    _t: float | None = field(init=False, default=None)  # the last tick

    def __post_init__(self) -> None:
        self.filter = LocalizationFilter(self.settings)

    @property
    def anchored(self) -> bool:
        return self.filter.anchored

    def add_vo(self, sample: VoSample) -> bool:
        """Queue an update (at its delivery); False (not queued) when its pose or covariance
        is not finite."""
        if not all(math.isfinite(v) for v in (sample.x, sample.y, sample.yaw,
                                               *sample.covariance)):
            return False
        self._pending.append(sample)
        return True

    def tick(self, tick: TickInput) -> list[tuple[VoSample, bool]]:
        """Predict to ``tick`` and apply the updates queued and captured by then; each applied
        update and whether the filter used it."""
        self._feed.predict(self.filter, tick, _finite(tick.specific_force),
                           _finite(tick.angular_velocity), self.wheel_radius)
        self._t = tick.t
        return self._apply(tick.t)

    def state(self) -> FilteredState | None:
        """The estimate at the last tick (None before the first)."""
        return self.filter.state()

    def pose_ahead(self, t: float, positions: Mapping[str, float],
                   specific_force: tuple[float, float, float] | None,
                   angular_velocity: tuple[float, float, float] | None) -> Pose2D | None:
        """The pose at ``t`` from the filter through the last tick (with the updates queued
        since that it can place) and the readings of ``t``; None before the first tick."""
        if self._t is not None:
            self._apply(self._t)
        return self._feed.pose_ahead(self.filter, t, positions, _finite(specific_force),
                                     _finite(angular_velocity), self.wheel_radius)

    def _apply(self, t: float) -> list[tuple[VoSample, bool]]:
        ready = [s for s in self._pending if s.t_capture <= t + STAMP_TOLERANCE_S]
        if not ready:
            return []
        self._pending = [s for s in self._pending if s not in ready]
        out = []
        for sample in sorted(ready, key=lambda s: s.t_capture):
            if not self.smooth_lagged_data and sample.t_capture < t - STAMP_TOLERANCE_S:
                out.append((sample, False))
                continue
            out.append((sample, self.filter.add_vo(sample)))
        return out
