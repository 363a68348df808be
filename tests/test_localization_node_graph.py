"""exoter_localization over DDS (issue 25): the sim, the planner and the localization node as
their own processes, recorded; every odometry/filtered message of the bag is what the core's
filter gives on the bag's own inputs, number for number (one implementation), in the REP-105
frames, and it tracks the ground truth. A bad parameter ends the node with one line."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from geometry_msgs.msg import TwistStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from rosbags.highlevel import AnyReader
from sensor_msgs.msg import Imu, JointState

from exoter_bringup.orchestration import load_scenario, run_scenario
from exoter_core.config import load_project_config
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.localization.feed import FilterFeed
from exoter_core.onboard.localization.filter import LocalizationFilter
from exoter_core.onboard.localization.settings import localization_settings
from exoter_msgs.msg import GaitState
from exoter_msgs.msg import SlipEstimate as SlipEstimateMsg
from exoter_ros_common.conversions.slip_estimate import slip_estimate_of
from exoter_ros_common.conversions.tick_input import tick_input, vo_sample_of
from exoter_ros_common.stamps import stamp_ns

pytestmark = [pytest.mark.graph, pytest.mark.timeout(300)]

TOPICS = {"/joint_states": JointState, "/imu": Imu, "/exoter_planner/gait_state": GaitState,
          "/visual_odometry": Odometry, "/odometry/filtered": Odometry,
          "/ground_truth/odom": Odometry, "/exoter_slip_estimator/estimate": SlipEstimateMsg,
          "/cmd_vel": TwistStamped}


def _messages(bag: Path) -> dict[str, dict[int, list]]:
    """Each topic's messages by header stamp (ns), as rclpy messages."""
    out: dict[str, dict[int, list]] = {t: {} for t in TOPICS}
    with AnyReader([bag]) as reader:
        conns = [c for c in reader.connections if c.topic in TOPICS]
        for conn, _t, raw in reader.messages(connections=conns):
            msg = deserialize_message(raw, TOPICS[conn.topic])
            out[conn.topic].setdefault(stamp_ns(msg.header.stamp), []).append(msg)
    return out


def test_the_published_estimates_are_the_cores_on_the_same_inputs(tmp_path: Path) -> None:
    """The localization node's odometry/filtered and the slip estimator's filter-mode
    estimates, both over DDS, against the cores fed with the bag's inputs."""
    scenario = tmp_path / "loc.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": "loc", "duration_s": 5.0, "record": True,
        "nodes": {"exoter_sim_node": {"terrain": 3, "sensor_profile": "ideal"},
                  "exoter_planner": {"initial_mode": "normal_driving"},
                  "exoter_localization": {},
                  "exoter_slip_estimator": {"nd_source": "filter"}},
        "events": [{"at_s": 3.0, "mode": "wheel_walking"}]}, sort_keys=False))
    result = run_scenario(load_scenario(scenario), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok and summary["ok"] is True, summary["error"]
    m = {topic: {t: msgs[0] for t, msgs in by_t.items()}
         for topic, by_t in _messages(tmp_path / "run" / "bag").items()}
    estimates = [e for by_t in _messages(tmp_path / "run" / "bag")[
        "/exoter_slip_estimator/estimate"].values() for e in by_t]
    filtered = m["/odometry/filtered"]
    assert len(filtered) > 200
    first = next(iter(filtered.values()))
    assert (first.header.frame_id, first.child_frame_id) == ("odom", "base_link")

    # the core on the bag's inputs: the ideal profile delivers each VO update at its
    # capture tick, before that tick (as the node's tick synchronizer hands it over)
    config = load_project_config()
    filt = LocalizationFilter(localization_settings(config.rover, config.locomotion.steering))
    feed = FilterFeed()
    pipeline = EstimatorPipeline(config.rover, nd_source="filter", localization=filt.settings)
    expected = []
    compared = 0
    for t_ns in sorted(m["/joint_states"]):
        gait = m["/exoter_planner/gait_state"].get(t_ns)
        if gait is None:
            continue  # no tick without the planner's state, as in the node
        vo = m["/visual_odometry"].get(t_ns)
        tick = tick_input(t_ns, m["/joint_states"][t_ns], gait, m["/imu"].get(t_ns))
        feed.predict(filt, tick, tick.specific_force, tick.angular_velocity,
                     config.rover.wheel_radius)
        if vo is not None:
            filt.add_vo(vo_sample_of(vo, tick.t))
            pipeline.add_visual_odometry(vo_sample_of(vo, tick.t))
        expected += pipeline.update(tick)
        if t_ns not in filtered:
            continue
        st, msg = filt.state(), filtered[t_ns]
        p = msg.pose.pose.position
        assert (p.x, p.y) == pytest.approx((st.x, st.y), abs=1e-12), t_ns
        assert [msg.pose.covariance[i] for i in (0, 1, 5, 7, 35)] == pytest.approx(
            [st.covariance[i] for i in (0, 1, 2, 4, 8)], abs=1e-15)
        assert msg.twist.twist.linear.x == pytest.approx(st.speed, abs=1e-12)
        compared += 1
    assert compared >= len(filtered) - 2
    # the estimator on the filter: the same estimates as the core's on the same inputs
    nd = [e for e in expected if e.source == "normal_driving"]
    got = [slip_estimate_of(e) for e in estimates if e.source == "normal_driving"]
    assert len(nd) > 100 and any(e.valid for e in nd)
    by_t = {round(e.t, 9): e for e in got}
    matched = [(e, by_t[round(e.t, 9)]) for e in nd if round(e.t, 9) in by_t]
    assert len(matched) >= len(nd) - 2
    for want, have in matched:
        assert (have.valid, have.reason_code) == (want.valid, want.reason_code), want.t
        assert have.sigma == pytest.approx(want.sigma, abs=1e-12, nan_ok=True)
    # it tracks the truth (the ideal VO: exact), in both modes
    truth = m["/ground_truth/odom"]
    errors = [math.hypot(filtered[t].pose.pose.position.x - truth[t].pose.pose.position.x,
                         filtered[t].pose.pose.position.y - truth[t].pose.pose.position.y)
              for t in filtered if t in truth and t > 1_000_000_000]
    assert errors and float(np.max(errors)) < 0.01


def test_the_planner_and_the_follower_steer_on_the_filters_pose(tmp_path: Path) -> None:
    """``pose_source: filter``: the planner's heading hold steers on the heading the
    localization node publishes for the same tick (its own copy of the filter on the same
    inputs: one implementation), VO updates late by the realistic latency included; the path
    follower, with a copy of its own, commands every tick t from the state odometry/filtered
    publishes for t - 1 (straight on before the first), in lockstep."""
    scenario = tmp_path / "steer.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": "steer", "duration_s": 4.0, "record": True,
        "nodes": {"exoter_sim_node": {"terrain": 3, "course": "demo",
                                      "sensor_profile": "realistic"},
                  "exoter_planner": {"initial_mode": "normal_driving", "pose_source": "filter"},
                  "exoter_localization": {},
                  "exoter_path_follower": {"pose_source": "filter"}}}, sort_keys=False))
    result = run_scenario(load_scenario(scenario), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok and summary["ok"] is True, summary["error"]
    m = {topic: {t: msgs[0] for t, msgs in by_t.items()}
         for topic, by_t in _messages(tmp_path / "run" / "bag").items()}
    filtered, gait = m["/odometry/filtered"], m["/exoter_planner/gait_state"]
    assert len(m["/visual_odometry"]) >= 3  # 1 Hz
    steered = [t for t in gait if math.isfinite(gait[t].heading_estimate_rad)]
    assert len(steered) > 100
    assert set(steered) <= set(filtered)  # the planner is anchored when the node is
    for t in steered:
        q = filtered[t].pose.pose.orientation
        yaw = 2.0 * math.atan2(q.z, q.w)
        assert math.remainder(gait[t].heading_estimate_rad - yaw, 2 * math.pi) == \
            pytest.approx(0.0, abs=1e-12), t
    assert len(steered) >= len(filtered) - 2
    log = (tmp_path / "run" / "logs" / "exoter_path_follower.log").read_text()
    assert "on the pose of its copy of the localization filter" in log
    assert summary["scenario"]["nodes"]["exoter_planner"]["wait_for_cmd_vel"] is True
    planner_log = (tmp_path / "run" / "logs" / "exoter_planner.log").read_text()
    assert "without its /cmd_vel" not in planner_log  # every tick answered in time
    from exoter_core.geometry import Pose2D
    from exoter_core.onboard.planning.path_following import PurePursuit
    from exoter_core.world.course import load_course

    cfg = load_project_config()
    pf = cfg.locomotion.path_follower
    pursuit = PurePursuit(load_course("demo", cfg).centreline(), pf.lookahead, pf.max_yaw_rate)
    commands = m["/cmd_vel"]
    period = 20_000_000
    assert set(gait) <= set(commands)  # one command per tick answered
    checked = 0
    for t, cmd in sorted(commands.items()):
        before = filtered.get(t - period)
        if before is None:
            assert cmd.twist.angular.z == 0.0, t  # not anchored yet: straight on
            continue
        p, q = before.pose.pose.position, before.pose.pose.orientation
        pose = Pose2D.from_pose((p.x, p.y, 0.0), (q.x, q.y, q.z, q.w))
        # to the last bits: the message carries the yaw as a quaternion, the follower takes
        # the filter's yaw itself (as the in-process loop does)
        assert cmd.twist.angular.z == pytest.approx(pursuit.yaw_rate(pose, cmd.twist.linear.x),
                                                    rel=1e-9, abs=1e-12), t
        checked += 1
    assert checked > 100


@pytest.mark.parametrize(("params", "message"), [
    ({"two_d_mode": False}, "error: two_d_mode = false: only the planar filter"),
    ({"world_frame": "map"}, "error: world_frame = 'map': only the odom frame"),
    ({"history_length": -1.0}, "error: parameter 'history_length'"),
], ids=["3d", "map", "history"])
def test_a_bad_parameter_ends_the_node_with_one_line(start_node, params, message) -> None:
    node = start_node("exoter_localization", params)
    rc = node.wait(20.0)
    out = node.output()
    assert rc == 2, out
    node.wait_for_output(message, 1.0)
    assert "Traceback" not in out
