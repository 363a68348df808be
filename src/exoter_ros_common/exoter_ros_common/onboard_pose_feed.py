"""Feeding the onboard pose estimate
(:class:`exoter_core.onboard.planning.onboard_pose.OnboardPose`) from /imu and /visual_odometry
messages: one implementation for every node that steers on it (the planner's heading hold, the path
follower).

An IMU message is taken when it arrives if it is newer than the last one; the same stamp
again (a lockstep simulation republishing) is skipped, an older one (a restarted
simulation) starts a new estimate. A message with non-finite rates or force, or a VO message
that cannot be read, carries a non-finite pose or cannot be placed in the gyro's history, is
not used: the caller gets a :class:`~exoter_core.onboard.planning.onboard_pose.Rejected` (a
code and one line of words) and logs it.
"""

from __future__ import annotations

import math

from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

from exoter_core.config import ProjectConfig
from exoter_core.onboard.planning.onboard_pose import (
    FeedRejection,
    OnboardPose,
    Rejected,
    onboard_pose_of,
    vo_variances,
)
from exoter_ros_common.conversions.imu import angular_velocity_of, specific_force_of
from exoter_ros_common.conversions.visual_odometry import vo_sample_of
from exoter_ros_common.stamps import stamp_ns


class OnboardPoseFeed:
    """The estimate of one node and the IMU stamp it last took."""

    def __init__(self, config: ProjectConfig) -> None:
        self._config = config
        self.pose: OnboardPose = onboard_pose_of(config)
        self._last_imu_ns: int | None = None

    def on_imu(self, msg: Imu, speed: float) -> tuple[bool, Rejected | None]:
        """(a new tick was taken, why the message was not used or None); ``speed`` is the
        body speed commanded since the last tick."""
        t_ns = stamp_ns(msg.header.stamp)
        if self._last_imu_ns is not None and t_ns <= self._last_imu_ns:
            if t_ns == self._last_imu_ns:
                return False, None  # the same tick again
            self.pose = onboard_pose_of(self._config)  # a restarted simulation
            self._last_imu_ns = None
        gyro, force = angular_velocity_of(msg), specific_force_of(msg)
        if not all(math.isfinite(v) for v in (*gyro, *force)):
            return False, Rejected(FeedRejection.IMU_NOT_FINITE,
                                   f"non-finite /imu stamped {t_ns} ns: not used")
        self.pose.add_imu(t_ns * 1e-9, gyro, force, speed,
                          float(msg.angular_velocity_covariance[8]))
        self._last_imu_ns = t_ns
        return True, None

    def on_visual_odometry(self, msg: Odometry) -> Rejected | None:
        """Why the message was not used, or None."""
        try:
            vo = vo_sample_of(msg)
        except (TypeError, ValueError) as exc:
            return Rejected(FeedRejection.VO_UNREADABLE, f"unreadable /visual_odometry: {exc}")
        if not all(math.isfinite(v) for v in (vo.x, vo.y, vo.yaw)):
            return Rejected(FeedRejection.VO_NOT_FINITE, f"non-finite /visual_odometry pose "
                            f"captured at {vo.t_capture} s: not used")
        return self.pose.add_vo(vo.t_capture, vo.x, vo.y, vo.yaw, *vo_variances(vo.covariance))
