"""Conversions between the mode selector's input messages and its core's inputs.

The estimates it reads and the decisions it publishes are exoter_msgs messages, converted
where every reader finds them: :mod:`exoter_ros_common.conversions`.
"""

from __future__ import annotations

from nav_msgs.msg import Odometry

from exoter_ros_common.stamps import stamp_seconds


def pose_of(msg: Odometry) -> tuple[float, float, float]:
    """(t, x, y) of an /odom message: header stamp seconds and the planar position."""
    p = msg.pose.pose.position
    return stamp_seconds(msg.header.stamp), float(p.x), float(p.y)
