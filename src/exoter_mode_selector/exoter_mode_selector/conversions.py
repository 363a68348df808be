"""Conversions between the mode selector's input messages and its core's inputs.

The estimates it reads and the decisions it publishes are exoter_msgs messages, converted
where every reader finds them: :mod:`exoter_ros_common.conversions`.
"""

from __future__ import annotations

from nav_msgs.msg import Odometry

from exoter_core.onboard.selection.mode_selection import ModeEstimate, mode_estimate_of
from exoter_msgs.msg import SlipEstimate
from exoter_ros_common.conversions.slip_estimate import checked_slip_estimate_of
from exoter_ros_common.stamps import stamp_seconds


def pose_of(msg: Odometry) -> tuple[float, float, float]:
    """(t, x, y) of a /visual_odometry update: its capture stamp (seconds) and the planar
    position (the progress check takes the pose at the time it was measured)."""
    p = msg.pose.pose.position
    return stamp_seconds(msg.header.stamp), float(p.x), float(p.y)


def mode_estimate_of_msg(msg: SlipEstimate) -> ModeEstimate:
    """The selector's view of an exoter_msgs/SlipEstimate, as the in-process path takes it
    (:func:`~exoter_core.onboard.selection.mode_selection.mode_estimate_of`), with its uncertainties
    (``sigma_std``, ``slope_std_deg``) and ``routine``; EstimateMessageError for a message
    the selector cannot use."""
    return mode_estimate_of(checked_slip_estimate_of(msg))
