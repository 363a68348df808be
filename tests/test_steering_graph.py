"""The rover follows a bend over DDS (issue 14): the sim on a course with a 30 deg bend, the
planner (heading hold) and exoter_path_follower (pure pursuit on the onboard pose: gyro and
visual odometry) as their own processes; `exoter run` ends the run at the course's end
along its centreline. Without steering the rover would leave the bend's outside by 0.3 m."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml

from exoter_bringup.orchestration import load_scenario, run_scenario

pytestmark = [pytest.mark.graph, pytest.mark.timeout(300)]

BEND_DEG = 30.0
COURSE = {"name": "bend", "start_x_m": -1.0, "segments": [
    {"length_m": 1.5, "terrain": 1, "slope_deg": 0.0},
    {"length_m": 1.2, "terrain": 1, "slope_deg": 0.0, "turn_deg": BEND_DEG},  # R = 2.29 m
    {"length_m": 0.8, "terrain": 1, "slope_deg": 0.0}]}
COURSE_END_S = -1.0 + 1.5 + 1.2 + 0.8


def test_the_rover_follows_a_bend(tmp_path: Path) -> None:
    course = tmp_path / "bend.yaml"
    course.write_text(yaml.safe_dump(COURSE, sort_keys=False))
    scenario = tmp_path / "bend_run.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": "bend_run", "duration_s": 80.0, "record": False,
        "nodes": {"exoter_sim_node": {"course": str(course), "sensor_profile": "ideal"},
                  "exoter_planner": {}, "exoter_path_follower": {}},
        "stop_when": {"course_end": True, "no_progress_s": 10.0}}, sort_keys=False))
    sc = load_scenario(scenario)
    assert sc.nodes["exoter_path_follower"]["course"] == str(course)  # the sim's course
    result = run_scenario(sc, tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok and summary["ok"] is True, summary["error"]
    assert summary["ended_by"] == "course_end", summary
    # the path length along the centreline: from x = 0 to the end
    assert summary["distance_m"] == pytest.approx(COURSE_END_S, abs=0.05)
    # on the centreline all the way (the planner steers, the follower corrects)
    assert summary["max_cross_track_m"] < 0.05, summary["max_cross_track_m"]
    # and heading along the last segment, 30 deg to the left
    pose = result.final_pose
    x, y, z, w = pose.orientation_xyzw
    yaw = math.degrees(math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z)))
    assert yaw == pytest.approx(BEND_DEG, abs=4.0), yaw
    assert pose.position[1] > 0.3  # it went round the bend, to the left


@pytest.mark.parametrize(("params", "message"), [
    ({}, "error: parameter 'course' is required"),
    ({"course": "nowhere"}, "error: "),
    ({"course": "demo", "speed_mps": 1.0}, "error: parameter 'speed_mps' = 1.0 is outside"),
    ({"course": "demo", "pose_source": "gps"},
     "error: parameter 'pose_source' = 'gps' is not a pose source"),
], ids=["no-course", "unknown-course", "speed", "pose-source"])
def test_the_follower_refuses_bad_parameters_with_one_line(start_node, params,
                                                          message: str) -> None:
    follower = start_node("exoter_planner", params, executable="exoter_path_follower")
    rc = follower.wait(20.0)
    out = follower.output()
    assert rc == 2, out
    follower.wait_for_output(message, 1.0)
    assert "Traceback" not in out
