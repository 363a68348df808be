"""Conversions between the onboard tick messages (/joint_states, /imu,
/exoter_planner/gait_state, /visual_odometry) and the cores' per-tick inputs (the slip
estimator's pipeline, the localization filter).

The gait state it reads and the estimates it publishes are exoter_msgs messages, converted
where every reader finds them: :mod:`exoter_ros_common.conversions`. The visual odometry's
message convention is :mod:`exoter_ros_common.conversions.visual_odometry`.
"""

from __future__ import annotations

from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, JointState

from exoter_core.onboard.estimation.estimator_inputs import JointSample, TickInput, joint_sample
from exoter_core.sensors.readings import VoSample
from exoter_msgs.msg import GaitState
from exoter_ros_common.conversions.gait_state import gait_sample_of
from exoter_ros_common.conversions.imu import (
    angular_velocity_of,
    specific_force_of,
    specific_force_variance_of,
)
from exoter_ros_common.conversions.visual_odometry import vo_sample_of as _vo_sample_of
from exoter_ros_common.stamps import (  # noqa: F401 (re-exported)
    ns_to_seconds,
    ns_to_stamp,
    stamp_ns,
    stamp_seconds,
)


def joint_sample_of(msg: JointState) -> JointSample:
    """Positions and efforts by name of a /joint_states message (shape checked)."""
    return joint_sample(list(msg.name), list(msg.position), list(msg.effort))


def vo_sample_of(msg: Odometry, t_delivery: float) -> VoSample:
    """A /visual_odometry message as the pipeline's update: ``t_capture`` = its stamp,
    ``t_delivery`` as given, when this node received it in simulation time (the node passes
    the newest /joint_states stamp it had received; -inf before the first), never before the
    stamp."""
    return _vo_sample_of(msg, t_delivery)


def tick_input(
    t_ns: int,
    joint_states: JointState,
    gait_state: GaitState,
    imu: Imu | None,
) -> TickInput:
    """One synchronized tick as the pipeline's input; GaitStateError for a gait state the
    estimator cannot use."""
    return TickInput(
        t=ns_to_seconds(t_ns),
        gait=gait_sample_of(gait_state),
        joints=joint_sample_of(joint_states),
        specific_force=specific_force_of(imu) if imu is not None else None,
        angular_velocity=angular_velocity_of(imu) if imu is not None else None,
        specific_force_variance=specific_force_variance_of(imu) if imu is not None else 0.0,
        angular_velocity_variance=(float(imu.angular_velocity_covariance[0])
                                   if imu is not None else 0.0),
    )
