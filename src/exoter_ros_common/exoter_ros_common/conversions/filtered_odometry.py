"""``nav_msgs/Odometry`` on ``odometry/filtered`` (the localization node, as
robot_localization's ``ekf_node`` names it) from exoter_core's
:class:`~exoter_core.onboard.localization.filter.FilteredState`.

Convention: one message per control tick, ``header.stamp`` = the tick, ``header.frame_id`` =
``odom``, ``child_frame_id`` = ``base_link`` (REP-105: the odom frame's continuous estimate);
``pose``: the planar pose (x, y and a yaw-only quaternion; z, roll and pitch are not estimated
and carry :data:`~exoter_ros_common.conversions.visual_odometry.UNTRUSTED_VARIANCE`, as the
visual odometry's do) with the filter's (x, y, yaw) covariance at rows and columns 0, 1, 5;
``twist`` in base_link: ``linear.x`` the body speed along the heading (the slip state times the
no-slip speed), ``angular.z`` the yaw rate with the gyro bias removed, their variances on the
diagonal, the other components untrusted. Before the first VO capture the pose is in the
rover's start frame (the filter is not anchored yet): the localization node publishes from that
capture on.
"""

from __future__ import annotations

from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry

from exoter_core.onboard.localization.filter import FilteredState
from exoter_ros_common.conversions.visual_odometry import (
    BASE_FRAME,
    ODOM_FRAME,
    UNTRUSTED_VARIANCE,
    pose_covariance_6x6,
    yaw_quaternion,
)

LINEAR_X, ANGULAR_Z = 0, 5  # in nav_msgs' (vx, vy, vz, wx, wy, wz) twist covariance


def filtered_odometry_msg(stamp: Time, state: FilteredState) -> Odometry:
    """``state`` as the message stamped ``stamp`` (its tick)."""
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    p = msg.pose.pose.position
    p.x, p.y, p.z = float(state.x), float(state.y), 0.0
    msg.pose.pose.orientation = yaw_quaternion(float(state.yaw))
    msg.pose.covariance = pose_covariance_6x6(state.covariance)
    msg.twist.twist.linear.x = float(state.speed)
    msg.twist.twist.angular.z = float(state.yaw_rate)
    twist_cov = [0.0] * 36
    for i in range(6):
        twist_cov[i * 6 + i] = UNTRUSTED_VARIANCE
    twist_cov[LINEAR_X * 6 + LINEAR_X] = float(state.speed_var)
    twist_cov[ANGULAR_Z * 6 + ANGULAR_Z] = float(state.yaw_rate_var)
    msg.twist.covariance = twist_cov
    return msg
