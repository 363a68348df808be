"""exoter_sim_node's message conversions and the test helpers' command-line formatting."""

from __future__ import annotations

import math

import numpy as np
import pytest
from ros_helpers import format_param_value, ros_args
from sensor_msgs.msg import JointState

from exoter_core.sensors.readings import SensorReadings
from exoter_core.world.sim import CommandError, SimState
from exoter_sim_node import conversions


def _state(yaw: float = 0.0, t: float = 1.25) -> SimState:
    q = np.array([0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)])
    return SimState(
        t=t,
        joint_names=["a_joint", "b_joint"],
        position=np.array([0.1, 0.2]),
        velocity=np.array([1.0, 2.0]),
        effort=np.array([0.5, 0.0]),
        base_position=np.array([1.0, 2.0, 0.25]),
        base_orientation_xyzw=q,
        base_linear_velocity_world=np.array([0.0, 0.1, 0.0]),
        base_angular_velocity_world=np.array([0.0, 0.0, 0.3]),
        imu_orientation_xyzw=q,
        imu_angular_velocity=np.array([0.0, 0.0, 0.3]),
        imu_linear_acceleration=np.array([0.0, 0.0, 9.8]),
    )


def test_stamps_are_exact_nanoseconds() -> None:
    stamp = conversions.to_stamp(1.999999999999)
    assert (stamp.sec, stamp.nanosec) == (2, 0)
    stamp = conversions.to_stamp(0.02 * 7)
    assert (stamp.sec, stamp.nanosec) == (0, 140_000_000)
    assert conversions.stamp_to_ns(stamp) == conversions.seconds_to_ns(0.14)


def test_ground_truth_odometry_twist_is_expressed_in_base_link() -> None:
    # Rover yawed +90 deg, moving along world +y: that is straight ahead in base_link.
    msg = conversions.odometry_msg(_state(yaw=math.pi / 2))
    assert (msg.header.frame_id, msg.child_frame_id) == ("odom", "base_link")
    assert msg.header.stamp.sec == 1 and msg.header.stamp.nanosec == 250_000_000
    assert msg.pose.pose.position.x == 1.0 and msg.pose.pose.position.y == 2.0
    assert msg.twist.twist.linear.x == pytest.approx(0.1)
    assert msg.twist.twist.linear.y == pytest.approx(0.0, abs=1e-12)
    assert msg.twist.twist.angular.z == pytest.approx(0.3)
    assert msg.pose.covariance[0] > 0 and msg.twist.covariance[35] > 0


def _readings(orientation: bool = True) -> SensorReadings:
    """What the sensors gave at 1.25 s (the values differ from the state's: the messages must
    carry the readings, not the ground truth)."""
    return SensorReadings(
        t=1.25, joint_names=["a_joint", "b_joint"], joint_position=np.array([0.11, 0.19]),
        joint_velocity=np.array([1.1, 1.9]), joint_effort=np.array([0.45, 0.0]),
        drive_names=["a_joint"], drive_current=np.array([0.1]), drive_charge=np.array([0.2]),
        imu_angular_velocity=np.array([0.001, -0.002, 0.31]),
        imu_linear_acceleration=np.array([0.01, 0.02, 9.79]),
        imu_orientation_xyzw=np.array([0.0, 0.0, 0.0, 1.0]) if orientation else None,
        imu_angular_velocity_variance=2.5e-7, imu_linear_acceleration_variance=6.4e-5)


def test_joint_state_and_imu_carry_the_readings() -> None:
    js = conversions.joint_state_msg(_readings())
    assert (js.header.stamp.sec, js.header.stamp.nanosec) == (1, 250_000_000)
    assert list(js.name) == ["a_joint", "b_joint"] and list(js.position) == [0.11, 0.19]
    assert list(js.velocity) == [1.1, 1.9] and list(js.effort) == [0.45, 0.0]
    imu = conversions.imu_msg(_readings())
    assert imu.header.frame_id == "base_link"
    assert (imu.linear_acceleration.x, imu.linear_acceleration.z) == (0.01, 9.79)
    assert imu.angular_velocity.z == 0.31
    # the covariance diagonals are the readings' white-noise variances
    assert [imu.angular_velocity_covariance[i] for i in (0, 4, 8)] == [2.5e-7] * 3
    assert [imu.linear_acceleration_covariance[i] for i in (0, 4, 8)] == [6.4e-5] * 3
    assert imu.angular_velocity_covariance[1] == 0.0
    assert imu.orientation.w == 1.0 and imu.orientation_covariance[0] > 0
    assert conversions.clock_msg(0.5).clock.nanosec == 500_000_000


def test_an_imu_without_orientation_says_so() -> None:
    imu = conversions.imu_msg(_readings(orientation=False))
    assert imu.orientation_covariance[0] == -1.0  # sensor_msgs/Imu: no orientation estimate
    assert imu.angular_velocity_covariance[0] == 2.5e-7


def _command(names: list[str], velocities: list[float]) -> JointState:
    msg = JointState()
    msg.name = names
    msg.velocity = velocities
    return msg


def test_velocity_targets() -> None:
    assert conversions.velocity_targets(_command(["a", "b"], [1.0, -2.0])) == {"a": 1.0, "b": -2.0}


@pytest.mark.parametrize(
    ("names", "velocities", "problem"),
    [
        ([], [], "names no joint"),
        (["a", "b"], [1.0], "2 joint names but 1 velocities"),
        (["a", "a"], [1.0, 1.0], "joint 'a' named twice"),
        (["a"], [math.inf], "non-finite velocity inf for joint 'a'"),
    ],
)
def test_velocity_targets_rejects(names: list[str], velocities: list[float], problem: str) -> None:
    with pytest.raises(CommandError, match=problem):
        conversions.velocity_targets(_command(names, velocities))


def test_ros_args_formatting() -> None:
    assert format_param_value(0.0) == "0.0" and format_param_value(3) == "3"
    assert format_param_value(True) == "true" and format_param_value("") == "''"
    assert ros_args({"slope_deg": 5.0, "lockstep": False}, "p.yaml") == [
        "--ros-args", "--params-file", "p.yaml", "-p", "slope_deg:=5.0", "-p", "lockstep:=false",
    ]  # fmt: skip
