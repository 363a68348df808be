"""Feeding the localization filter from the onboard ticks
(:class:`~exoter_core.onboard.estimation.estimator_inputs.TickInput`): one implementation for
the slip estimator's pipeline, the localization node and the in-process runs."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

from exoter_core.geometry import Pose2D
from exoter_core.onboard.estimation.estimator_inputs import WHEEL_JOINTS, TickInput
from exoter_core.onboard.localization.filter import LocalizationFilter, no_slip_advance
from exoter_core.onboard.planning.gait import NORMAL_DRIVING
from exoter_core.onboard.planning.onboard_pose import yaw_rate

STAMP_TOLERANCE_S = 1e-6
# a tick without a gyro reading: the last rate is kept, and its variance says it is not known
# (0.5 rad/s 1-sigma, beyond anything the rover turns at)
MISSING_GYRO_RATE_VAR = 0.25


@dataclass
class FilterFeed:
    """Feeds the localization filter one tick at a time: the gyro's yaw rate, the no-slip
    advance since the last tick (the wheels' median in ND; the gait's commanded speed in WW,
    as commanded at the previous tick), the mode."""

    _t: float | None = None
    _wheels: dict[str, float] = field(default_factory=dict)
    _speed: float = 0.0  # the body speed commanded at the previous tick
    _rate: float = 0.0
    _advance: float = 0.0  # the last usable ND advance (kept over a bad tick)
    _mode: str | None = None  # the active mode of the last tick

    def predict(self, filt: LocalizationFilter, tick: TickInput,
                force: tuple[float, float, float] | None,
                gyro: tuple[float, float, float] | None, wheel_radius: float) -> None:
        if self._t is not None and tick.t <= self._t + STAMP_TOLERANCE_S:
            return  # not newer
        dt = 0.0 if self._t is None else tick.t - self._t
        if gyro is not None:
            self._rate = yaw_rate(gyro, force if force is not None else (0.0, 0.0, 0.0))
        wheels = _wheels_of(tick.joints.positions)
        mode = tick.gait.active_mode
        advance = self._no_slip_advance(mode, wheels, dt, wheel_radius)
        if mode == NORMAL_DRIVING:
            self._advance = advance
        variance = (tick.angular_velocity_variance if gyro is not None
                    else MISSING_GYRO_RATE_VAR)
        filt.predict(tick.t, self._rate, variance if math.isfinite(variance) else 0.0,
                     advance, mode)
        self._t, self._speed, self._mode = tick.t, tick.gait.body_speed, mode
        self._wheels.update(wheels)

    def pose_ahead(self, filt: LocalizationFilter, t: float, positions: Mapping[str, float],
                   force: tuple[float, float, float] | None,
                   gyro: tuple[float, float, float] | None, wheel_radius: float
                   ) -> Pose2D | None:
        """The filter's mean pose at ``t`` from the readings of that tick (the joint
        positions, the IMU) before the planner's update of it: as :meth:`predict` would feed
        it, in the last tick's mode (:meth:`LocalizationFilter.pose_ahead`); None before the
        first tick."""
        if self._t is None or self._mode is None:
            return filt.pose_ahead(t, 0.0, 0.0)
        rate = (yaw_rate(gyro, force if force is not None else (0.0, 0.0, 0.0))
                if gyro is not None else self._rate)
        dt = max(t - self._t, 0.0)
        advance = self._no_slip_advance(self._mode, _wheels_of(positions), dt, wheel_radius)
        return filt.pose_ahead(t, rate, advance)

    def _no_slip_advance(self, mode: str, wheels: dict[str, float], dt: float,
                         wheel_radius: float) -> float:
        """The no-slip advance since the last tick in ``mode``: the median wheel's in normal
        driving (the last usable one when fewer than half the wheels can say), the gait's
        commanded speed of the last tick in wheel walking."""
        if mode == NORMAL_DRIVING:
            deltas = [wheels[n] - self._wheels[n] for n in wheels if n in self._wheels]
            if len(deltas) >= len(WHEEL_JOINTS) // 2 + 1:
                return no_slip_advance(mode, deltas, wheel_radius, 0.0, dt)
            return self._advance
        return no_slip_advance(mode, [], wheel_radius, self._speed, dt)


def _wheels_of(positions: Mapping[str, float]) -> dict[str, float]:
    """The wheel angles that can be used (present and finite)."""
    return {n: positions[n] for n in WHEEL_JOINTS
            if n in positions and math.isfinite(positions[n])}

