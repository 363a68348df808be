"""Feeding the localization filter from the onboard ticks
(:class:`~exoter_core.onboard.estimation.estimator_inputs.TickInput`): one implementation for
the slip estimator's pipeline, the localization node and the in-process runs."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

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

    def predict(self, filt: LocalizationFilter, tick: TickInput,
                force: tuple[float, float, float] | None,
                gyro: tuple[float, float, float] | None, wheel_radius: float) -> None:
        if self._t is not None and tick.t <= self._t + STAMP_TOLERANCE_S:
            return  # not newer
        dt = 0.0 if self._t is None else tick.t - self._t
        if gyro is not None:
            self._rate = yaw_rate(gyro, force if force is not None else (0.0, 0.0, 0.0))
        wheels = {n: tick.joints.positions[n] for n in WHEEL_JOINTS
                  if n in tick.joints.positions and math.isfinite(tick.joints.positions[n])}
        mode = tick.gait.active_mode
        if mode == NORMAL_DRIVING:
            deltas = [wheels[n] - self._wheels[n] for n in wheels if n in self._wheels]
            if len(deltas) >= len(WHEEL_JOINTS) // 2 + 1:
                self._advance = no_slip_advance(mode, deltas, wheel_radius, 0.0, dt)
            advance = self._advance
        else:
            advance = no_slip_advance(mode, [], wheel_radius, self._speed, dt)
        variance = (tick.angular_velocity_variance if gyro is not None
                    else MISSING_GYRO_RATE_VAR)
        filt.predict(tick.t, self._rate, variance if math.isfinite(variance) else 0.0,
                     advance, mode)
        self._t, self._speed = tick.t, tick.gait.body_speed
        self._wheels.update(wheels)

