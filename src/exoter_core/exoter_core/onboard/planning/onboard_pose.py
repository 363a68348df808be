"""The onboard pose estimate: the IMU's gyro and visual odometry's relative motion, fused by
their stated uncertainties (ROS-free; never ground truth).

Heading. The gyro's yaw rate is the body rates projected on the vertical with the tilt from
the accelerometer (gravity dominates at ExoTeR's accelerations),

    roll = atan2(a_y, a_z),  pitch = atan2(-a_x, hypot(a_y, a_z)),
    psi_dot = (q sin(roll) + r cos(roll)) / cos(pitch),

integrated per tick (trapezoidal rule: the sampled rates of the side gait's yaw swings
integrate with a drift under the rectangle rule) into a cumulative gyro yaw ``G(t)``. Between two
visual-odometry captures a and b, two measurements of the heading change exist: the gyro's
``G(t_b) - G(t_a)``, of variance ``sigma_w^2 dt^2`` per tick (the IMU message's stated
white noise) plus ``(b_std (t_b - t_a))^2`` for its bias (``gyro_bias_std``, the data
sheet's figure: the message does not state it), and the VO's ``psi_b - psi_a``, of variance
the growth of its stated yaw variance between the two (its covariance accumulates). The
estimate takes their inverse-variance mean. With the realistic figures (STIM300 gyro, VO
heading random walk 0.009 rad/sqrt(m)) the gyro's weight is over 99.9 %: VO's heading walk
(1.3 deg after 6 m) would otherwise steer the rover; an exact VO (zero covariance) gives its
own heading. The bias is treated as independent between updates, which under-states its
drift over long traverses (b t grows linearly): a bias-estimating filter is left for then.

Position. VO measures the displacement in the frame of its previous pose,
``d = R(-psi_a^VO) (p_b^VO - p_a^VO)`` (exoter_core.sensors.visual_odometry): that
relative measurement, turned by the *fused* heading at a, is added to the fused position,
so the VO's own heading drift does not enter the position either. Its along-track part is
taken as it is (dead reckoning along the heading runs ahead by the slip); its cross-track
part is fused with the dead-reckoned one, which is zero but for the heading's turn: the
rover moves along its heading (a nonholonomic constraint used as a pseudo-measurement, as
wheel-odometry fusion does) within ``lateral_slip_std`` per metre moved (an assumption),
against the VO's increment variance, the growth of its stated position variance. With the
realistic VO (about 2.5 mm per update at 0.08 m/s, a random walk) the dead reckoning takes
most of the weight sideways. Between captures the
position is dead-reckoned with the body speed the planner commands along the estimated
heading (slip makes it run ahead by ``slip x v x`` the time since the last capture: under
1 cm at 1 Hz VO and 0.08 m/s with 10 % slip).

The first VO capture places the estimate in the odom frame (:attr:`OnboardPose.anchored`);
before it, the pose is in the rover's own start frame (``psi = G(t)``, position from 0): a
heading hold or a path follower waits for the fix (it is a change of frame, not an error).

A reading the estimate cannot take is refused with a :class:`Rejected`: its code
(:class:`FeedRejection`) and its words; the nodes log it.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass
from enum import StrEnum

from exoter_core.config import ProjectConfig
from exoter_core.geometry import Pose2D

HISTORY_S = 30.0  # s of gyro history kept to place a late VO sample


class FeedRejection(StrEnum):
    """Why the onboard pose did not take a reading, as a code."""

    IMU_NOT_FINITE = "imu_not_finite"  # non-finite rates or specific force
    VO_UNREADABLE = "vo_unreadable"  # a visual-odometry message that cannot be read
    VO_NOT_FINITE = "vo_not_finite"  # a non-finite visual-odometry pose
    VO_NOT_PLACED = "vo_not_placed"  # captured before the gyro history kept (or any tick)


@dataclass(frozen=True)
class Rejected:
    """A reading not taken: why, as a code and in words."""

    code: FeedRejection
    text: str

    def __str__(self) -> str:
        return f"[{self.code}] {self.text}"


def onboard_pose_of(config: ProjectConfig) -> OnboardPose:
    """An estimator with the project's figures (locomotion.yaml ``steering``)."""
    st = config.locomotion.steering
    return OnboardPose(st.gyro_bias_std, st.lateral_slip_std)


def vo_variances(covariance: tuple[float, ...]) -> tuple[float, float]:
    """(yaw variance, position variance per axis) of a VO sample's (x, y, yaw) covariance."""
    return float(covariance[8]), 0.5 * (float(covariance[0]) + float(covariance[4]))


def yaw_rate(angular_velocity: tuple[float, float, float],
             linear_acceleration: tuple[float, float, float]) -> float:
    """psi_dot from body rates (p, q, r) and the specific force (tilt from gravity)."""
    _p, q, r = angular_velocity
    ax, ay, az = linear_acceleration
    if not (ay or az):
        return r
    roll = math.atan2(ay, az)
    pitch = math.atan2(-ax, math.hypot(ay, az))
    return (q * math.sin(roll) + r * math.cos(roll)) / math.cos(pitch)


def _wrap(a: float) -> float:
    return math.remainder(a, 2.0 * math.pi)


@dataclass
class _Tick:
    t: float
    rate: float  # psi_dot at t, rad/s
    gyro_yaw: float  # G(t), rad
    gyro_var: float  # accumulated white-noise variance of G, rad^2
    x: float  # dead-reckoned position along the gyro heading, from 0, m
    y: float


@dataclass(frozen=True)
class _Fix:
    """The estimate at a VO capture, and that VO sample's own pose and yaw variance."""

    pose: Pose2D  # fused, odom frame
    tick: _Tick  # the tick of the capture
    vo: Pose2D
    vo_yaw_var: float
    vo_pos_var: float  # per axis (mean of x and y), m^2


class OnboardPose:
    """Pose (x, y, yaw) of base_link in the odom frame. Feed :meth:`add_imu` once per tick in
    time order and :meth:`add_vo` when a VO sample arrives (captured at or before the last
    tick)."""

    def __init__(self, gyro_bias_std: float = 0.0, lateral_slip_std: float = 0.0) -> None:
        self.gyro_bias_std = gyro_bias_std  # rad/s
        self.lateral_slip_std = lateral_slip_std  # m per m moved
        self._ticks: list[_Tick] = []
        self._times: list[float] = []
        self._fix: _Fix | None = None

    @property
    def ready(self) -> bool:
        return bool(self._ticks)

    @property
    def anchored(self) -> bool:
        """A visual-odometry fix has placed the estimate in the odom frame."""
        return self._fix is not None

    def add_imu(self, t: float, angular_velocity: tuple[float, float, float],
                linear_acceleration: tuple[float, float, float], speed: float,
                rate_variance: float = 0.0) -> None:
        """One tick: the IMU sample at ``t`` (``rate_variance``: its stated white-noise
        variance per axis, (rad/s)^2) and the body speed commanded since the last tick."""
        if self._ticks:
            last = self._ticks[-1]
            if t < last.t:
                raise ValueError(f"time went backwards ({last.t} s -> {t} s)")
            dt = t - last.t
            yaw = last.gyro_yaw
            rate = yaw_rate(angular_velocity, linear_acceleration)
            tick = _Tick(t, rate, yaw + 0.5 * (last.rate + rate) * dt,
                         last.gyro_var + max(rate_variance, 0.0) * dt * dt,
                         last.x + speed * math.cos(yaw) * dt,
                         last.y + speed * math.sin(yaw) * dt)
        else:
            tick = _Tick(t, yaw_rate(angular_velocity, linear_acceleration), 0.0, 0.0, 0.0, 0.0)
        self._ticks.append(tick)
        self._times.append(t)
        while self._times[0] < t - HISTORY_S:
            self._ticks.pop(0)
            self._times.pop(0)

    def add_vo(self, t_capture: float, x: float, y: float, yaw: float,
               yaw_variance: float = 0.0, position_variance: float = 0.0) -> Rejected | None:
        """A visual-odometry pose captured at ``t_capture`` with its accumulated yaw variance
        and position variance per axis (from its covariance; 0 = exact); Rejected when it
        cannot be placed (no tick yet, or captured before the gyro history kept)."""
        if not self._ticks or t_capture < self._times[0]:
            since = (f"the gyro history kept (from {self._times[0]:.3f} s)" if self._ticks
                     else "the first IMU tick")
            return Rejected(FeedRejection.VO_NOT_PLACED, f"visual odometry captured at "
                            f"{t_capture:.3f} s, before {since}: not used")
        i = bisect.bisect_right(self._times, t_capture) - 1
        tick, vo = self._ticks[i], Pose2D(x, y, yaw)
        prev = self._fix
        if prev is None:  # the first fix: the odom frame
            self._fix = _Fix(vo, tick, vo, yaw_variance, position_variance)
            return None
        # the heading change: the gyro's and the VO's, by their variances
        gyro_change = tick.gyro_yaw - prev.tick.gyro_yaw
        span = max(tick.t - prev.tick.t, 0.0)
        gyro_var = (tick.gyro_var - prev.tick.gyro_var) + (self.gyro_bias_std * span) ** 2
        vo_change = _wrap(vo.yaw - prev.vo.yaw)
        vo_var = max(yaw_variance - prev.vo_yaw_var, 0.0)
        if vo_var + gyro_var > 0.0:
            change = (gyro_change * vo_var + vo_change * gyro_var) / (vo_var + gyro_var)
        else:
            change = vo_change
        # the VO's relative displacement (in its previous pose's frame), turned by ours
        c, s = math.cos(prev.vo.yaw), math.sin(prev.vo.yaw)
        dx, dy = vo.x - prev.vo.x, vo.y - prev.vo.y
        bx, by = c * dx + s * dy, -s * dx + c * dy
        # sideways: the dead-reckoned displacement in the heading frame at a (the gyro's turn
        # only: it moves along its heading), fused with the VO's by their variances
        g = prev.tick.gyro_yaw
        rx, ry = tick.x - prev.tick.x, tick.y - prev.tick.y
        dr_by = -math.sin(g) * rx + math.cos(g) * ry
        moved = math.hypot(bx, by)
        dr_var = (self.lateral_slip_std * moved) ** 2
        vo_pos_var = max(position_variance - prev.vo_pos_var, 0.0)
        if vo_pos_var > 0.0 and dr_var >= 0.0:
            by = (by * dr_var + dr_by * vo_pos_var) / (dr_var + vo_pos_var)
        h = prev.pose.yaw
        pose = Pose2D(prev.pose.x + math.cos(h) * bx - math.sin(h) * by,
                      prev.pose.y + math.sin(h) * bx + math.cos(h) * by,
                      _wrap(prev.pose.yaw + change))
        self._fix = _Fix(pose, tick, vo, yaw_variance, position_variance)
        return None

    def pose(self) -> Pose2D:
        """The estimate at the last tick."""
        if not self._ticks:
            return Pose2D(0.0, 0.0, 0.0)
        now = self._ticks[-1]
        if self._fix is None:
            return Pose2D(now.x, now.y, now.gyro_yaw)
        fix = self._fix
        at = fix.tick
        # the dead-reckoned displacement since the capture, turned from the gyro-only frame
        # into the estimate's (the heading difference at the capture)
        turn = fix.pose.yaw - at.gyro_yaw
        c, s = math.cos(turn), math.sin(turn)
        dx, dy = now.x - at.x, now.y - at.y
        return Pose2D(fix.pose.x + c * dx - s * dy, fix.pose.y + s * dx + c * dy,
                      _wrap(fix.pose.yaw + now.gyro_yaw - at.gyro_yaw))
