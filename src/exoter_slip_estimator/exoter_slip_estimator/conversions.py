"""Conversions between the estimator's input messages and its pipeline's inputs.

The gait state it reads and the estimates it publishes are exoter_msgs messages, converted
where every reader finds them: :mod:`exoter_ros_common.conversions`.
"""

from __future__ import annotations

from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState

from exoter_core.slip_estimation import Pose2D
from exoter_core.slip_pipeline import JointSample, TickInput, joint_sample
from exoter_msgs.msg import GaitState
from exoter_ros_common.conversions.gait_state import gait_sample_of
from exoter_ros_common.stamps import ns_to_seconds, ns_to_stamp, stamp_ns  # noqa: F401 (re-exported)


def joint_sample_of(msg: JointState) -> JointSample:
    """Positions and efforts by name of a /joint_states message (shape checked)."""
    return joint_sample(list(msg.name), list(msg.position), list(msg.effort))


def pose_of(msg: Odometry) -> Pose2D:
    """The planar pose of base_link in odom (yaw from the orientation quaternion)."""
    p, q = msg.pose.pose.position, msg.pose.pose.orientation
    return Pose2D.from_pose((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))


def specific_force_of(msg: Imu) -> tuple[float, float, float]:
    a = msg.linear_acceleration
    return float(a.x), float(a.y), float(a.z)


def tick_input(
    t_ns: int,
    joint_states: JointState,
    gait_state: GaitState,
    odom: Odometry | None,
    imu: Imu | None,
) -> TickInput:
    """One synchronized tick as the pipeline's input; GaitStateError for a gait state the
    estimator cannot use."""
    return TickInput(
        t=ns_to_seconds(t_ns),
        gait=gait_sample_of(gait_state),
        joints=joint_sample_of(joint_states),
        pose=pose_of(odom) if odom is not None else None,
        specific_force=specific_force_of(imu) if imu is not None else None,
    )
