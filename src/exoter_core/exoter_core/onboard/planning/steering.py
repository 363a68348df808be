"""Steering geometry: a body twist (v, omega) to six steering angles and wheel speeds
(ROS-free).

ExoTeR steers all six wheels (rover.yaml ``steering_legs``). The body moves as a rigid
planar body with no side slip at base_link: forward speed ``v`` (base_link x) and yaw rate
``omega``, i.e. about the instantaneous centre of rotation (ICR) ``(0, v / omega)`` on the
middle axle's line (double Ackermann; a point turn about base_link when ``v = 0``). A wheel
at ``(x_i, y_i)`` then moves at

    u_i = (v - omega y_i,  omega x_i)            (base_link axes)
    delta_i = atan2(omega x_i, v - omega y_i)    (steering angle about z, REP-103)
    s_i = |u_i|                                  (its speed along its heading, m/s)

and an angle beyond +-90 deg is folded back by 180 deg with the wheel speed reversed (what
ESA's generic manoeuvre library does for ExoTeR, ESA-PRL/control-locomotion_control). The
steering joints' range ``rover.steering_limit`` bounds the turning radius while moving:
``R_min = max_i(|y_i| + |x_i| / tan(delta_max))`` (0.48 m for ExoTeR's 0.265 m x 0.31 m
wheel base and 1 rad); a command turning tighter is limited to ``R_min`` at the commanded
speed (its yaw rate lowered). A point turn (``v = 0``) needs at most
``atan(max|x| / min|y|)`` = 40.5 deg.

The geometry uses the wheels' positions with the legs at neutral (normal driving's posture);
in wheel walking the legs move the wheels by up to +-l sin(theta) = +-0.034 m along x, which
this ignores (a 6 % error in the front and rear angles at full stroke).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

from exoter_core.config import LEGS, RoverConfig

_ROW = {"fl": 0, "fr": 0, "ml": 1, "mr": 1, "rl": 2, "rr": 2}


@dataclass(frozen=True)
class WheelBase:
    """The wheels' contact positions (x, y) in base_link at neutral legs, and the steering
    range."""

    positions: dict[str, tuple[float, float]]
    steering_limit: float  # rad
    steered: frozenset[str]  # legs with a steering joint

    @classmethod
    def of(cls, rover: RoverConfig) -> WheelBase:
        pos = {leg: (rover.wheel_x[_ROW[leg]], rover.wheel_y if leg.endswith("l")
                     else -rover.wheel_y) for leg in LEGS}
        return cls(pos, rover.steering_limit, frozenset(rover.steering_legs))

    @functools.cached_property
    def min_turning_radius(self) -> float:
        """R_min: the tightest turn (about a centre outside the rover) the steering range
        allows while moving (computed once: the base is frozen; the planner asks for it
        several times a tick)."""
        tan_max = math.tan(min(self.steering_limit, math.pi / 2 - 1e-9))
        return max(abs(y) + abs(x) / tan_max for leg, (x, y) in self.positions.items()
                   if leg in self.steered)


@dataclass(frozen=True)
class WheelCommands:
    """Steering angles (rad) and wheel speeds along their headings (m/s) per leg, and the
    twist they realise (after the turning-radius limit)."""

    angles: dict[str, float]
    speeds: dict[str, float]
    v: float
    omega: float


def limit_yaw_rate(v: float, omega: float, base: WheelBase) -> float:
    """omega limited so that |v / omega| >= R_min while moving (v != 0); unchanged for a
    point turn (v = 0)."""
    if v == 0.0 or omega == 0.0:
        return omega
    cap = abs(v) / base.min_turning_radius
    return max(-cap, min(cap, omega))


def wheel_commands(v: float, omega: float, base: WheelBase) -> WheelCommands:
    """The steering angles and wheel speeds of the rigid twist (v, omega), the yaw rate
    limited by :func:`limit_yaw_rate`. ``omega = 0``: every wheel straight at speed ``v``. A
    leg without a steering joint keeps angle 0 and rolls at its forward component."""
    omega = limit_yaw_rate(v, omega, base)
    angles: dict[str, float] = {}
    speeds: dict[str, float] = {}
    for leg, (x, y) in base.positions.items():
        if omega == 0.0:
            angles[leg], speeds[leg] = 0.0, v
            continue
        ux, uy = v - omega * y, omega * x
        if leg not in base.steered:  # a fixed wheel rolls at its forward component (skids)
            angles[leg], speeds[leg] = 0.0, ux
            continue
        delta, s = math.atan2(uy, ux), math.hypot(ux, uy)
        if delta > math.pi / 2:
            delta, s = delta - math.pi, -s
        elif delta < -math.pi / 2:
            delta, s = delta + math.pi, -s
        angles[leg], speeds[leg] = delta, s
    return WheelCommands(angles, speeds, v, omega)


def steering_rates(targets: dict[str, float], measured: dict[str, float], gain: float,
                   max_rate: float) -> dict[str, float]:
    """Steering joint velocity commands: ``gain (target - measured)``, capped at
    ``max_rate`` (the steering rate limit)."""
    return {leg: max(-max_rate, min(max_rate, gain * (targets[leg] - measured[leg])))
            for leg in targets}


def steering_settled(targets: dict[str, float], measured: dict[str, float],
                     threshold: float) -> bool:
    """True when every steering joint is within ``threshold`` of its target: the wheels may
    drive (they wait while the steering moves more than that)."""
    return all(abs(targets[leg] - measured[leg]) <= threshold for leg in targets)


def wrap_angle(a: float) -> float:
    """``a`` wrapped into [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


HOLD_WINDUP_RAD = 0.5  # the held heading never runs more than this ahead of the estimate


@dataclass
class HeadingHold:
    """Holds the commanded heading: the reference integrates the commanded yaw rate, and the
    yaw rate sent to the wheels adds ``gain x (reference - estimate)``, capped at
    ``max_correction``. While the rover is commanded to rest (v = omega = 0) the reference
    follows the estimate; it never runs more than :data:`HOLD_WINDUP_RAD` from it (a turn
    the ground does not let the rover make)."""

    gain: float
    max_correction: float
    reference: float | None = None

    def reset(self) -> None:
        self.reference = None

    def update(self, dt: float, v: float, omega: float, heading: float | None) -> float:
        """The yaw rate to command for the next ``dt`` given the estimated ``heading``
        (None: no estimate, no hold)."""
        if heading is None:
            return omega
        if self.reference is None or (v == 0.0 and omega == 0.0):
            self.reference = heading
            return omega
        self.reference += omega * dt
        error = wrap_angle(self.reference - heading)
        if abs(error) > HOLD_WINDUP_RAD:
            error = math.copysign(HOLD_WINDUP_RAD, error)
            self.reference = heading + error
        correction = max(-self.max_correction, min(self.max_correction, self.gain * error))
        return omega + correction
