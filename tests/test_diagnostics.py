"""/diagnostics (issue 26): the health records and their message (ROS-free parts and the
publisher's period in simulation time), then over DDS: a scenario with a visual-odometry
outage, every node of it its own process, recorded; each node reports at a steady rate of
simulation time, and the outage shows where a rover engineer looks for it: the simulation's
fault, the estimator's invalid estimates with their code, the selector holding its mode."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml
from ros_helpers import bag_typestore

from exoter_bringup.orchestration import load_scenario, run_scenario
from exoter_ros_common.diagnostics import ERROR, OK, WARN, Health, status_msg, value_text

FAULT_AT, FAULT_FOR = 6.0, 6.0


def test_a_health_becomes_one_status() -> None:
    msg = status_msg("exoter_planner: planner", Health(WARN, "2 state(s) without /imu", {
        "active_mode": "normal_driving", "heading_hold": True, "sigma": 0.123456789,
        "t": math.nan, "count": 2}))
    assert msg.level == WARN.to_bytes(1, "little")
    assert (msg.name, msg.hardware_id) == ("exoter_planner: planner", "exoter")
    assert {kv.key: kv.value for kv in msg.values} == {
        "active_mode": "normal_driving", "heading_hold": "true", "sigma": "0.123457",
        "t": "nan", "count": "2"}
    assert (OK, WARN, ERROR) == (0, 1, 2)
    assert value_text(False) == "false"


@pytest.mark.graph
def test_every_node_reports_and_a_vo_outage_shows(tmp_path: Path) -> None:
    from rosbags.rosbag2 import Reader

    faults = tmp_path / "outage.yaml"
    faults.write_text(yaml.safe_dump({"faults": [
        {"kind": "vo_outage", "start_s": FAULT_AT, "duration_s": FAULT_FOR}]}))
    scenario = tmp_path / "diag.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": "diag", "duration_s": FAULT_AT + FAULT_FOR + 3.0, "record": True,
        "nodes": {"exoter_sim_node": {"terrain": 3, "sensor_faults_file": str(faults)},
                  "exoter_planner": {"initial_mode": "normal_driving"},
                  "exoter_slip_estimator": {},
                  "exoter_mode_selector": {"initial_mode": "normal_driving"},
                  "exoter_localization": {},
                  "exoter_state_publisher": {},
                  "exoter_path_marker": {}}}, sort_keys=False))
    result = run_scenario(load_scenario(scenario), tmp_path / "run")
    assert result.ok, result
    by_name: dict[str, list[tuple[float, int, str, dict[str, str]]]] = {}
    with Reader(tmp_path / "run" / "bag") as reader:
        typestore = bag_typestore(reader)
        conns = [c for c in reader.connections if c.topic == "/diagnostics"]
        assert conns, "no /diagnostics in the bag"
        for conn, _t, raw in reader.messages(connections=conns):
            msg: Any = typestore.deserialize_cdr(raw, conn.msgtype)
            t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            for st in msg.status:
                by_name.setdefault(st.name, []).append(
                    (t, int(st.level), st.message, {kv.key: kv.value for kv in st.values}))
    nodes = {name.split(":")[0] for name in by_name}
    assert nodes == {"exoter_sim_node", "exoter_planner", "exoter_slip_estimator",
                     "exoter_mode_selector", "exoter_localization", "exoter_state_publisher",
                     "exoter_path_marker"}
    duration = FAULT_AT + FAULT_FOR + 3.0
    for name, reports in by_name.items():
        times = sorted(t for t, *_ in reports)
        # about one per simulated second (the sim also at a change of its level)
        assert len(times) >= duration - 3, (name, times)
        assert times[-1] - times[0] >= duration - 4, (name, times)

    def during(name: str) -> list[tuple[float, int, str, dict[str, str]]]:
        return [r for r in by_name[name] if FAULT_AT + 3.5 < r[0] < FAULT_AT + FAULT_FOR]

    (sim,) = [n for n in by_name if n.startswith("exoter_sim_node")]
    assert any(level == WARN and "vo_outage" in values["faults_active"]
               for _t, level, _m, values in during(sim))
    assert all(values["faults_active"] == "none"
               for t, _l, _m, values in by_name[sim] if t < FAULT_AT - 0.5)
    (est,) = [n for n in by_name if n.startswith("exoter_slip_estimator")]
    assert any(level == WARN and values["last_reason_code"] == "vo_timeout"
               for _t, level, _m, values in during(est)), during(est)
    (sel,) = [n for n in by_name if n.startswith("exoter_mode_selector")]
    assert any(level == WARN and values["last_code"] == "hold_invalid"
               for _t, level, _m, values in during(sel)), during(sel)
    (loc,) = [n for n in by_name if n.startswith("exoter_localization")]
    assert by_name[loc][-1][3]["status"] == "tracking"
    (planner,) = [n for n in by_name if n.startswith("exoter_planner")]
    assert all(level == OK for _t, level, _m, _v in by_name[planner])
