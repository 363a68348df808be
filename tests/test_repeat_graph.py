"""A DDS run repeats to the last bit (issue 26): the same scenario twice, the lockstep loop's
nodes each their own process (the sim in lockstep, the planner, the path follower commanding
every tick), recorded; every topic of the two bags holds the same messages, byte for byte of
their serialized form (so field by field), at the same stamps. The estimator and the
localization node are not in it: they assign a visual-odometry update to the tick by the order
it arrives in beside /joint_states, which a loaded machine can change (RESULTS 18.5).
Compared per topic as the set of (own stamp, message) pairs, in stamp order: the lockstep
simulation republishes a state while it waits (the same message again), several publishers
share /tf, and the recorder's order of two messages received close together is its own, not
the graph's. Left out: /diagnostics, whose simulation status carries a wall-clock wait by
design, /rosout (log lines with wall times) and /parameter_events (rcl's, stamped with wall
time as each node declares its parameters). A run ends when the runner sees the simulation time
pass the duration, so the bags are compared up to a second before it, by each message's own
stamp (a log time is the /clock the recorder had received, which for a message sent after the
simulation stepped on is the next tick's).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml
from ros_helpers import bag_typestore

from exoter_bringup.orchestration import load_scenario, run_scenario

pytestmark = [pytest.mark.graph, pytest.mark.timeout(600)]

WALL_CLOCK_TOPICS = {"/diagnostics", "/rosout", "/parameter_events"}
SCENARIO = {
    "name": "repeat", "duration_s": 6.0, "record": True,
    "nodes": {"exoter_sim_node": {"course": "demo", "sensor_profile": "realistic"},
              "exoter_planner": {"initial_mode": "normal_driving"},
              "exoter_path_follower": {}},
}


def _stamp_ns(msg: Any, log_ns: int) -> int:
    """A message's own time: its header stamp (a TFMessage's first transform's), else the log
    time (the recorder's: the /clock received before it, which may be a tick late)."""
    header = getattr(msg, "header", None)
    if header is None and getattr(msg, "transforms", None):
        header = msg.transforms[0].header
    if header is None and getattr(msg, "markers", None):  # visualization_msgs/MarkerArray
        header = msg.markers[0].header
    if header is None and getattr(msg, "clock", None) is not None:  # rosgraph_msgs/Clock
        return int(msg.clock.sec) * 1_000_000_000 + int(msg.clock.nanosec)
    if header is None:
        return log_ns
    return int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec)


def _messages(bag: Path) -> dict[str, list[tuple[int, bytes]]]:
    """Per topic, its distinct messages as (own stamp, serialized bytes), in stamp order."""
    from rosbags.rosbag2 import Reader

    out: dict[str, set[tuple[int, bytes]]] = {}
    until_ns = int((SCENARIO["duration_s"] - 1.0) * 1e9)  # type: ignore[operator]
    with Reader(bag) as reader:
        typestore = bag_typestore(reader)
        for conn, log_ns, raw in reader.messages():
            if conn.topic in WALL_CLOCK_TOPICS:
                continue
            stamp = _stamp_ns(typestore.deserialize_cdr(raw, conn.msgtype), log_ns)
            if stamp <= until_ns:
                out.setdefault(conn.topic, set()).add((stamp, bytes(raw)))
    return {topic: sorted(messages) for topic, messages in out.items()}


def test_a_scenario_run_twice_records_the_same_messages(tmp_path: Path) -> None:
    path = tmp_path / "repeat.yaml"
    path.write_text(yaml.safe_dump(SCENARIO, sort_keys=False))
    runs = []
    for name in ("first", "second"):
        result = run_scenario(load_scenario(path), tmp_path / name)
        assert result.ok, result
        runs.append(_messages(tmp_path / name / "bag"))
    first, second = runs
    assert set(first) == set(second)
    assert {"/cmd_vel", "/joint_commands", "/joint_states", "/imu", "/visual_odometry",
            "/ground_truth/odom", "/exoter_planner/gait_state"} <= set(first)
    assert len(first["/cmd_vel"]) > 200  # one per tick
    for topic in sorted(first):
        a, b = first[topic], second[topic]
        differ = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), None)
        assert differ is None and len(a) == len(b), (
            f"{topic}: {len(a)} and {len(b)} messages, the first difference at {differ}")
