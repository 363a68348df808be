"""Conversions between exoter_core's simulation state, sensor readings, commands and ROS 2
messages.

What the rover's sensors give (:class:`~exoter_core.sensors.readings.SensorReadings`) goes
out as ``joint_states`` (:func:`joint_state_msg`) and ``imu`` (:func:`imu_msg`); the
visual odometry as ``visual_odometry``
(:mod:`exoter_ros_common.conversions.visual_odometry`); the simulation's exact state only as
ground truth (:func:`odometry_msg` on ``ground_truth/odom``).

Frames (REP-103/REP-105): ``odom`` is the world frame of the simulation (x along the
course, z up), ``base_link`` is the chassis frame (x forward, y left, z up). Ground truth in
``odom`` never drifts; the visual odometry's pose in ``odom`` does. Stamps are simulation
time.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from geometry_msgs.msg import Point, Quaternion, Vector3
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState

from exoter_core.evaluation.slip_truth import SlipTruth
from exoter_core.geometry import rotation_matrix
from exoter_core.sensors.readings import SensorReadings
from exoter_core.world.sim import CommandError, SimState
from exoter_msgs.msg import SlipTruth as SlipTruthMsg
from exoter_ros_common.conversions.transforms import transform_msg
from exoter_ros_common.stamps import seconds_to_ns, to_stamp  # noqa: F401 (re-exported)
from exoter_ros_common.stamps import stamp_ns as stamp_to_ns  # noqa: F401 (re-exported)
from tf2_msgs.msg import TFMessage

ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
# the exact pose's own frame on tf (the estimate owns base_link: REP-105)
GROUND_TRUTH_FRAME = "ground_truth/base_link"

# Variances (diagonals) of the ground truth: exact up to numerics.
ODOM_POSE_VARIANCE = 1e-9  # m^2 and rad^2
ODOM_TWIST_VARIANCE = 1e-9  # (m/s)^2 and (rad/s)^2
# The IMU's orientation, when it gives one (the readings carry no variance for it).
IMU_ORIENTATION_VARIANCE = 1e-9  # rad^2
NO_ORIENTATION = -1.0  # orientation_covariance[0] of an IMU without orientation (sensor_msgs)


def _diagonal_covariance(n: int, variance: float) -> list[float]:
    """The n x n diagonal covariance, row-major (a list: cheaper to build than an array)."""
    out = [0.0] * (n * n)
    out[:: n + 1] = [float(variance)] * n
    return out


def _constant(values: list[float]) -> np.ndarray:
    """A read-only array: a message's field keeps the array it is given (rosidl stores an
    ndarray by reference), so every message shares it and none may write into it."""
    out = np.array(values)
    out.setflags(write=False)
    return out


# the constant covariances, built once
_ODOM_POSE_COVARIANCE = _constant(_diagonal_covariance(6, ODOM_POSE_VARIANCE))
_ODOM_TWIST_COVARIANCE = _constant(_diagonal_covariance(6, ODOM_TWIST_VARIANCE))
_IMU_ORIENTATION_COVARIANCE = _constant(_diagonal_covariance(3, IMU_ORIENTATION_VARIANCE))
_NO_ORIENTATION_COVARIANCE = _constant([NO_ORIENTATION] + [0.0] * 8)


def _quaternion(q: np.ndarray) -> Quaternion:
    return Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3]))


def _vector3(v: np.ndarray) -> Vector3:
    return Vector3(x=float(v[0]), y=float(v[1]), z=float(v[2]))


def joint_state_msg(readings: SensorReadings) -> JointState:
    """The joint encoders and drive torques: position (rad), velocity (rad/s, the counts
    differenced over the tick) and effort (N m, from the sensed current; 0 for a passive
    joint) of every joint, in the simulation's order."""
    msg = JointState()
    msg.header.stamp = to_stamp(readings.t)
    msg.name = list(readings.joint_names)
    msg.position = readings.joint_position.astype(float).tolist()
    msg.velocity = readings.joint_velocity.astype(float).tolist()
    msg.effort = readings.joint_effort.astype(float).tolist()
    return msg


def odometry_msg(state: SimState) -> Odometry:
    """Ground-truth pose of base_link in odom; twist expressed in base_link (nav_msgs)."""
    msg = Odometry()
    msg.header.stamp = to_stamp(state.t)
    msg.header.frame_id = ODOM_FRAME
    msg.child_frame_id = BASE_FRAME
    p = state.base_position
    msg.pose.pose.position = Point(x=float(p[0]), y=float(p[1]), z=float(p[2]))
    msg.pose.pose.orientation = _quaternion(state.base_orientation_xyzw)
    msg.pose.covariance = _ODOM_POSE_COVARIANCE
    r_t = rotation_matrix(state.base_orientation_xyzw).T  # world -> base_link
    msg.twist.twist.linear = _vector3(r_t @ np.asarray(state.base_linear_velocity_world, float))
    msg.twist.twist.angular = _vector3(
        r_t @ np.asarray(state.base_angular_velocity_world, float))
    msg.twist.covariance = _ODOM_TWIST_COVARIANCE
    return msg


def ground_truth_tf_msg(state: SimState) -> TFMessage:
    """The exact pose as its own frame, odom -> GROUND_TRUTH_FRAME (beside the estimate's
    odom -> base_link, so a viewer shows both)."""
    p, q = state.base_position, state.base_orientation_xyzw
    return TFMessage(transforms=[transform_msg(
        to_stamp(state.t), ODOM_FRAME, GROUND_TRUTH_FRAME,
        (float(p[0]), float(p[1]), float(p[2])), tuple(float(v) for v in q))])


def imu_msg(readings: SensorReadings) -> Imu:
    """The IMU at base_link: body rates (gyro) and specific force (accelerometer, gravity
    included), their covariance diagonals the readings' white-noise variances; the
    orientation in odom only if the IMU gives one, else ``orientation_covariance[0]`` = -1
    (sensor_msgs' "no estimate") and the identity quaternion."""
    msg = Imu()
    msg.header.stamp = to_stamp(readings.t)
    msg.header.frame_id = BASE_FRAME
    if readings.imu_orientation_xyzw is None:
        msg.orientation_covariance = _NO_ORIENTATION_COVARIANCE
    else:
        msg.orientation = _quaternion(readings.imu_orientation_xyzw)
        msg.orientation_covariance = _IMU_ORIENTATION_COVARIANCE
    msg.angular_velocity = _vector3(readings.imu_angular_velocity)
    msg.angular_velocity_covariance = _diagonal_covariance(
        3, float(readings.imu_angular_velocity_variance))
    msg.linear_acceleration = _vector3(readings.imu_linear_acceleration)
    msg.linear_acceleration_covariance = _diagonal_covariance(
        3, float(readings.imu_linear_acceleration_variance))
    return msg


def clock_msg(t: float) -> Clock:
    return Clock(clock=to_stamp(t))


def velocity_targets(msg: JointState) -> dict[str, float]:
    """The velocity targets of a /joint_commands message, by joint name.

    Checks only the message's shape (lengths, names, finiteness); which joints exist is
    the simulation's business. Raises :class:`CommandError` naming the problem.
    """
    names: Sequence[str] = list(msg.name)
    velocities = list(msg.velocity)
    if not names:
        raise CommandError("command names no joint")
    if len(velocities) != len(names):
        raise CommandError(
            f"{len(names)} joint names but {len(velocities)} velocities "
            "(velocity must have one entry per name)"
        )
    seen: set[str] = set()
    targets: dict[str, float] = {}
    for name, value in zip(names, velocities, strict=True):
        if name in seen:
            raise CommandError(f"joint '{name}' named twice")
        seen.add(name)
        if not math.isfinite(value):
            raise CommandError(f"non-finite velocity {value} for joint '{name}'")
        targets[name] = float(value)
    return targets


def slip_truth_msg(truth: SlipTruth) -> SlipTruthMsg:
    """``ground_truth/slip`` (:mod:`exoter_core.evaluation.slip_truth`)."""
    msg = SlipTruthMsg(terrain_id=truth.terrain_id, slope_deg=truth.slope_deg,
                       body_speed_mps=truth.body_speed_mps,
                       wheel_speed_mps=truth.wheel_speed_mps, legs_walking=truth.legs_walking,
                       sigma=float(truth.sigma), sigma_steady=float(truth.sigma_steady))
    msg.header.stamp = to_stamp(truth.t)
    return msg
