"""A DDS run repeats to the last bit (issue 26): the same scenario twice, every node its own
process (sim in lockstep, planner, path follower commanding every tick, estimator,
localization filter, state publisher), recorded; every message of every topic of the two
bags is the same, byte for byte of its serialized form (so field by field), in the same order
(a topic with several publishers: the same set).
Left out: /diagnostics, whose simulation status carries a wall-clock wait by design, /rosout
(log lines with wall times) and /parameter_events (rcl's, stamped with wall time as each node
declares its parameters). The lockstep simulation republishes a state while it
waits, so a message repeated in a row counts once; a run ends when the runner sees the
simulation time pass the duration, so the bags are compared up to a second before it (log
times are simulation time)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from exoter_bringup.orchestration import load_scenario, run_scenario

pytestmark = [pytest.mark.graph, pytest.mark.timeout(600)]

WALL_CLOCK_TOPICS = {"/diagnostics", "/rosout", "/parameter_events"}
# topics with several publishers (the localization filter, the state publisher and the sim on
# /tf): their messages interleave as they arrive, so these compare as sets of messages
SHARED_TOPICS = {"/tf"}
SCENARIO = {
    "name": "repeat", "duration_s": 6.0, "record": True,
    "nodes": {"exoter_sim_node": {"course": "demo", "sensor_profile": "realistic"},
              "exoter_planner": {"initial_mode": "normal_driving"},
              "exoter_path_follower": {},
              "exoter_slip_estimator": {},
              "exoter_localization": {},
              "exoter_state_publisher": {}},
}


def _messages(bag: Path) -> dict[str, list[bytes]]:
    from rosbags.rosbag2 import Reader

    out: dict[str, list[bytes]] = {}
    until_ns = int((SCENARIO["duration_s"] - 1.0) * 1e9)  # type: ignore[operator]
    with Reader(bag) as reader:
        for conn, log_ns, raw in reader.messages():
            if conn.topic in WALL_CLOCK_TOPICS or log_ns > until_ns:
                continue
            seen = out.setdefault(conn.topic, [])
            if not seen or seen[-1] != raw:
                seen.append(bytes(raw))
    return out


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
    assert {"/cmd_vel", "/joint_commands", "/odometry/filtered", "/tf",
            "/exoter_slip_estimator/estimate"} <= set(first)
    assert len(first["/cmd_vel"]) > 200  # one per tick
    for topic in sorted(first):
        a, b = first[topic], second[topic]
        if topic in SHARED_TOPICS:
            a, b = sorted(set(a)), sorted(set(b))
        differ = next((i for i, (x, y) in enumerate(zip(a, b, strict=False)) if x != y), None)
        assert differ is None and len(a) == len(b), (
            f"{topic}: {len(a)} and {len(b)} messages, the first difference at {differ}")
