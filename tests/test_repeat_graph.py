"""A DDS run repeats to the last bit (issue 26): the same scenario twice, every onboard node its
own process (the sim in lockstep, the planner, the path follower commanding every tick, the slip
estimator, the localization filter, the mode selector in lockstep), recorded; every topic of the
two bags holds the same messages, field by field, at the same stamps. The run starts in wheel
walking, so the selector asks for accelerated steps (on its ticks) and judges their estimates.
Compared per topic as the set of (own stamp, message) pairs, in stamp order: the lockstep
simulation republishes a state while it waits (the same message again), several publishers
share /tf, and the recorder's order of two messages received close together is its own, not
the graph's. A message is compared by its fields, read from the bag and written again by
rosbags' serializer: the bytes rmw wrote hold CDR's alignment padding, which it does not clear
(the same estimate from two runs differs there, in whatever memory held before). Left out:
/diagnostics, whose simulation status carries a wall-clock wait by design, /rosout (log lines
with wall times) and /parameter_events (rcl's, stamped with wall time as each node declares its
parameters). A run ends when the runner sees the simulation time pass the duration, so the bags
are compared up to a second before it, by each message's own stamp (a log time is the /clock
the recorder had received, which for a message sent after the simulation stepped on is the next
tick's).
"""
from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import pytest
import yaml
from ros_helpers import bag_typestore

from exoter_bringup.orchestration import load_scenario, run_scenario

pytestmark = [pytest.mark.graph, pytest.mark.timeout(600)]

WALL_CLOCK_TOPICS = {"/diagnostics", "/rosout", "/parameter_events"}
SCENARIO = {
    "name": "repeat", "duration_s": 10.0, "record": True,
    "nodes": {"exoter_sim_node": {"course": "demo", "sensor_profile": "realistic"},
              "exoter_planner": {"initial_mode": "wheel_walking"},
              "exoter_path_follower": {},
              "exoter_slip_estimator": {},
              "exoter_localization": {},
              "exoter_mode_selector": {"initial_mode": "wheel_walking"}},
}


def _stamp_ns(msg: Any) -> int | None:
    """A message's own time: its header stamp (a TFMessage's first transform's, a
    MarkerArray's first marker's, a Clock's time); None for a message without one."""
    header = getattr(msg, "header", None)
    if header is None and getattr(msg, "transforms", None):
        header = msg.transforms[0].header
    if header is None and getattr(msg, "markers", None):  # visualization_msgs/MarkerArray
        header = msg.markers[0].header
    if header is None and getattr(msg, "clock", None) is not None:  # rosgraph_msgs/Clock
        return int(msg.clock.sec) * 1_000_000_000 + int(msg.clock.nanosec)
    if header is None:
        return None
    return int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec)


def _messages(bag: Path) -> tuple[dict[str, list[tuple[int, bytes]]], set[str]]:
    """Per topic, its distinct messages as (own stamp, its fields serialized again), in stamp
    order. A message without a stamp of its own (a std_msgs/String: the planner's active mode,
    the commanded mode) is keyed by its place among its topic's changes instead (one publisher
    each, whose order DDS keeps; a republished value is the same change), up to the log time
    of a second before the end; and the topics so keyed."""
    from rosbags.rosbag2 import Reader

    out: dict[str, set[tuple[int, bytes]]] = {}
    changes: dict[str, list[bytes]] = {}
    until_ns = int((SCENARIO["duration_s"] - 1.0) * 1e9)  # type: ignore[operator]
    with Reader(bag) as reader:
        typestore = bag_typestore(reader)
        for conn, log_ns, raw in reader.messages():
            if conn.topic in WALL_CLOCK_TOPICS:
                continue
            msg = typestore.deserialize_cdr(raw, conn.msgtype)
            fields = bytes(typestore.serialize_cdr(msg, conn.msgtype))  # padding zeroed
            stamp = _stamp_ns(msg)
            if stamp is None and log_ns <= until_ns:
                seen = changes.setdefault(conn.topic, [])
                if not seen or seen[-1] != fields:
                    seen.append(fields)
                    out.setdefault(conn.topic, set()).add((len(seen), fields))
            elif stamp is not None and stamp <= until_ns:
                out.setdefault(conn.topic, set()).add((stamp, fields))
    return {topic: sorted(messages) for topic, messages in out.items()}, set(changes)


def _decoded(bag: Path, topic: str) -> list[Any]:
    from rosbags.rosbag2 import Reader

    with Reader(bag) as reader:
        typestore = bag_typestore(reader)
        return [typestore.deserialize_cdr(raw, conn.msgtype)
                for conn, _, raw in reader.messages() if conn.topic == topic]


# the second run's layout: every node in a process of its own, or every onboard node in the
# simulation's process (the first run: the runner's default, DEFAULT_PROCESSES)
ALL_IN_ONE = [["exoter_sim_node", "exoter_planner", "exoter_path_follower",
               "exoter_slip_estimator", "exoter_localization", "exoter_mode_selector"]]


@pytest.mark.parametrize(("pose_source", "second_layout"),
                         [("onboard_pose", []), ("filter", ALL_IN_ONE)],
                         ids=["onboard_pose, a process each", "filter, all in one process"])
def test_a_scenario_run_twice_records_the_same_messages(tmp_path: Path, pose_source: str,
                                                        second_layout: list[list[str]]) -> None:
    """Both pose sources of the heading hold and the follower: their onboard pose, or their
    copies of the localization filter; the second run with the nodes in other processes,
    which must change no message either."""
    scenario = copy.deepcopy(SCENARIO)
    for node in ("exoter_planner", "exoter_path_follower"):
        scenario["nodes"][node]["pose_source"] = pose_source  # type: ignore[index]
    runs, changes_only = [], []
    for name, layout in (("first", None), ("second", second_layout)):
        path = tmp_path / f"{name}.yaml"
        path.write_text(yaml.safe_dump(
            scenario if layout is None else {**scenario, "processes": layout}, sort_keys=False))
        result = run_scenario(load_scenario(path), tmp_path / name)
        # the recorder and the 6 nodes: the default shares one process among 3 of them
        processes = {None: 5, "[]": 7, str(ALL_IN_ONE): 2}[None if layout is None
                                                           else str(layout)]
        assert len({r.pid for r in result.nodes.values()}) == processes, result.nodes
        assert result.ok, result
        messages, headerless = _messages(tmp_path / name / "bag")
        runs.append(messages)
        changes_only.append(headerless)
    first, second = runs
    assert set(first) == set(second)
    assert {"/cmd_vel", "/joint_commands", "/joint_states", "/imu", "/visual_odometry",
            "/ground_truth/odom", "/exoter_planner/gait_state", "/odometry/filtered",
            "/exoter_slip_estimator/tick", "/exoter_mode_selector/command",
            "/exoter_mode_selector/decision"} <= set(first)
    assert len(first["/cmd_vel"]) > 400  # one per tick
    assert len(first["/exoter_mode_selector/command"]) > 400  # one per tick: in lockstep
    requests = _decoded(tmp_path / "first" / "bag", "/exoter_mode_selector/command")
    assert any(m.request_accelerated_step for m in requests)  # the selector's ticks acted
    for topic in sorted(first):
        a, b = first[topic], second[topic]
        differ = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), None)
        if topic in changes_only[0] | changes_only[1]:
            # cut by the log time: the last change may fall on either side of the cut in one
            # run, so the runs agree on every change but that one
            same = differ is None and abs(len(a) - len(b)) <= 1
        else:
            same = differ is None and len(a) == len(b)
        assert same, f"{topic}: {len(a)} and {len(b)} messages, the first difference at {differ}"
