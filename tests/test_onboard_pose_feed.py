"""The onboard-pose feed (exoter_ros_common.onboard_pose_feed): every reading it does not take
comes back with its code (FeedRejection) and one line of words, and the nodes log both."""

from __future__ import annotations

import math

import pytest
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu

from exoter_core.config import load_project_config
from exoter_core.onboard.planning.onboard_pose import FeedRejection, OnboardPose
from exoter_ros_common.onboard_pose_feed import OnboardPoseFeed
from exoter_ros_common.stamps import to_stamp


@pytest.fixture(scope="module")
def feed() -> OnboardPoseFeed:
    return OnboardPoseFeed(load_project_config())


def _imu(t: float, rate_z: float = 0.0) -> Imu:
    msg = Imu()
    msg.header.stamp = to_stamp(t)
    msg.angular_velocity.z = rate_z
    msg.linear_acceleration.z = 9.81
    return msg


def _vo(t: float, x: float = 0.0, w: float = 1.0) -> Odometry:
    msg = Odometry()
    msg.header.stamp = to_stamp(t)
    msg.pose.pose.position.x = x
    msg.pose.pose.orientation.w = w
    return msg


def test_every_rejected_reading_has_its_code_and_words(feed: OnboardPoseFeed) -> None:
    early = feed.on_visual_odometry(_vo(0.0))  # no IMU tick yet: it cannot be placed
    assert early is not None and early.code is FeedRejection.VO_NOT_PLACED
    assert str(early).startswith("[vo_not_placed] visual odometry captured at 0.000 s")
    assert feed.on_imu(_imu(0.0), 0.0) == (True, None)
    assert feed.on_imu(_imu(0.0), 0.0) == (False, None)  # the same tick again: no complaint
    taken, why = feed.on_imu(_imu(0.02, rate_z=math.nan), 0.0)
    assert not taken and why is not None and why.code is FeedRejection.IMU_NOT_FINITE
    assert "20000000 ns" in why.text  # the words name the stamp
    bad = feed.on_visual_odometry(_vo(0.0, x=math.inf))
    assert bad is not None and bad.code is FeedRejection.VO_NOT_FINITE
    assert feed.on_visual_odometry(_vo(0.0)) is None and feed.pose.anchored


def test_a_capture_older_than_the_gyro_history_is_refused() -> None:
    pose = OnboardPose()
    for k in range(3):
        pose.add_imu(10.0 + k, (0.0, 0.0, 0.0), (0.0, 0.0, 9.81), 0.0)
    late = pose.add_vo(9.5, 0.0, 0.0, 0.0)
    assert late is not None and late.code is FeedRejection.VO_NOT_PLACED
    assert "from 10.000 s" in late.text and not pose.anchored
    assert pose.add_vo(10.5, 0.0, 0.0, 0.0) is None and pose.anchored
