"""`exoter run` over DDS: a short scenario end to end, a node killed mid-run, a node that
cannot start. Each run leases its own ROS_DOMAIN_ID; DDS stays on loopback."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
import yaml
from ros_helpers import bag_typestore

from exoter_bringup.orchestration import RunResult, load_scenario, run_scenario
from exoter_bringup.processes import executable_path

pytestmark = pytest.mark.graph

REPO = Path(__file__).resolve().parent.parent
SMOKE = REPO / "config" / "scenarios" / "smoke.yaml"


def _recorder_installed() -> bool:
    try:
        executable_path("exoter_bringup", "exoter_recorder")
    except FileNotFoundError:
        return False
    return True


RECORD = _recorder_installed()


def _check_bag(bag: Path, topics: set[str]) -> dict[str, set[int]]:
    """The bag opens with the independent `rosbags` reader and holds ``topics``; the header
    stamps (ns) of those of them that have a header."""
    from rosbags.rosbag2 import Reader

    stamps: dict[str, set[int]] = {}
    with Reader(bag) as reader:
        typestore = bag_typestore(reader)
        counts = {c.topic: 0 for c in reader.connections}
        for conn, _t, raw in reader.messages():
            counts[conn.topic] += 1
            if conn.topic in topics and conn.topic not in STAMPLESS:
                msg = typestore.deserialize_cdr(raw, conn.msgtype)
                stamp = msg.header.stamp
                stamps.setdefault(conn.topic, set()).add(stamp.sec * 10**9 + stamp.nanosec)
    missing = {t for t in topics if counts.get(t, 0) == 0}
    assert not missing, f"no messages on {missing} in {bag}: {counts}"
    return stamps


STAMPLESS = {"/exoter_planner/active_mode", "/locomotion_mode", "/clock"}


@pytest.fixture(scope="module")
def smoke_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[RunResult, dict[str, Any]]:
    scenario = replace(load_scenario(SMOKE), record=RECORD)
    out = tmp_path_factory.mktemp("smoke") / "run"
    result = run_scenario(scenario, out)
    return result, json.loads((out / "summary.json").read_text())


def test_short_scenario_leaves_logs_summary_and_bag(smoke_run) -> None:
    result, summary = smoke_run
    assert result.ok and summary["ok"] is True, summary["error"]
    assert summary["error"] is None and summary["failed_node"] is None
    assert summary["scenario"]["name"] == "smoke"
    assert summary["scenario"]["file"] == str(SMOKE)
    assert 1 <= summary["domain_id"] <= 100
    assert summary["duration_s"] == pytest.approx(3.0)
    assert summary["wall_time_s"] > 0 and summary["real_time_factor"] > 0.2
    # 1.5 s of driving at 0.08 m/s with slip, then the gait's entry: roughly 0.1-0.3 m
    assert 0.05 < summary["distance_m"] < 0.3
    pose = summary["final_pose"]
    assert pose["t_s"] == pytest.approx(3.0) and pose["x"] > 0.05 and abs(pose["y"]) < 0.05
    assert summary["start_pose"]["t_s"] == pytest.approx(0.0, abs=0.05)
    nodes = ["exoter_planner", "exoter_sim_node"] + (["exoter_recorder"] if RECORD else [])
    assert summary["exit_codes"] == {n: 0 for n in nodes}
    for name in nodes:
        log = result.out_dir / "logs" / f"{name}.log"
        assert log.is_file() and summary["nodes"][name]["log"] == f"logs/{name}.log"
    sim_log = (result.out_dir / "logs" / "exoter_sim_node.log").read_text()
    assert "lockstep True" in sim_log and "[exoter_planner]" not in sim_log
    # by default the sim and the planner share a process: one pid, its log beside theirs
    shared = "exoter_planner+exoter_sim_node"
    assert summary["scenario"]["processes"] == [["exoter_planner", "exoter_sim_node"]]
    for name in ("exoter_planner", "exoter_sim_node"):
        assert summary["nodes"][name]["process"] == shared
        assert summary["nodes"][name]["process_log"] == f"logs/{shared}.log"
    assert summary["nodes"]["exoter_planner"]["pid"] == summary["nodes"]["exoter_sim_node"]["pid"]
    assert "[exoter_planner]: timing summary" in (result.out_dir / "logs" /
                                                  f"{shared}.log").read_text()
    if RECORD:
        assert summary["bag"] == "bag"
        stamps = _check_bag(result.out_dir / "bag", {
            "/ground_truth/odom", "/ground_truth/motor_currents", "/visual_odometry",
            "/motor_currents", "/joint_states", "/joint_commands", "/exoter_planner/gait_state",
            "/exoter_planner/active_mode", "/locomotion_mode"})
        # every control period from t = 0 to the end, on the sim's and the planner's topics
        ticks = set(range(0, 3_000_000_001, 20_000_000))
        for topic in ("/ground_truth/odom", "/ground_truth/motor_currents", "/joint_states",
                      "/joint_commands", "/exoter_planner/gait_state"):
            assert ticks <= stamps[topic], f"{topic}: {sorted(ticks - stamps[topic])[:5]}"
    else:
        assert summary["bag"] is None


def test_mode_event_switches_the_planner_at_its_sim_time(smoke_run) -> None:
    _, summary = smoke_run
    assert summary["initial_mode"] == "normal_driving"
    assert summary["events_sent"][0]["at_s"] == 1.5
    assert 1.5 <= summary["events_sent"][0]["sent_at_s"] < 1.6
    [switch] = summary["mode_switches"]
    assert (switch["from"], switch["to"]) == ("normal_driving", "wheel_walking")
    # sent when the sim reached 1.5 s; the lockstep planner takes it within a few periods
    assert 1.5 <= switch["t_s"] <= 1.7
    assert 0.0 < switch["x_m"] < summary["final_pose"]["x"]  # where it switched
    assert "reason" not in switch  # no mode selector in the graph


def test_summary_figures_of_a_run_to_its_duration(smoke_run) -> None:
    result, summary = smoke_run
    assert summary["ended_by"] == "duration" and summary["completed"] is None
    assert summary["charge_as"] > 0
    assert summary["as_per_m"] == pytest.approx(summary["charge_as"] / summary["distance_m"],
                                                rel=1e-4)
    assert summary["baselines"] == {}
    # for plots: every control period of the run, up to its end
    assert len(result.poses) == len(result.currents) == 151
    assert result.poses[-1].t_ns == result.currents[-1].t_ns == 3_000_000_000
    assert result.estimates == [] and result.decisions == []  # no such nodes
    [(t0, first), (t1, then)] = result.mode_timeline
    assert (t0, first, then) == (0.0, "normal_driving", "wheel_walking") and 1.5 <= t1 <= 1.7


def _scenario_file(tmp_path: Path, **changes: Any) -> Path:
    data = yaml.safe_load(SMOKE.read_text())
    data.update(changes, record=RECORD)
    path = tmp_path / "scenario.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


SHARED = "exoter_planner+exoter_sim_node"  # the default: the sim and the planner in one


@pytest.mark.parametrize("shared", [False, True], ids=["a process each", "one process"])
def test_killed_node_stops_the_run_and_is_reported(tmp_path: Path, shared: bool) -> None:
    path = _scenario_file(tmp_path, name="long", duration_s=600.0,
                          **({} if shared else {"processes": []}))
    out = tmp_path / "run"
    killed = SHARED if shared else "exoter_planner"
    proc = subprocess.Popen(
        [sys.executable, "-m", "exoter_cli.main", "run", str(path), "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=dict(os.environ))
    try:
        assert proc.stdout is not None
        planner_pid = None
        deadline = time.monotonic() + 60
        for line in proc.stdout:  # progress lines, flushed one by one
            if m := re.search(rf"started {re.escape(killed)} \(pid (\d+)\)", line):
                planner_pid = int(m.group(1))
            if "processes up" in line or time.monotonic() > deadline:
                break
        assert planner_pid is not None, "the run did not report the planner's pid"
        time.sleep(1.0)  # mid-run
        os.kill(planner_pid, signal.SIGKILL)
        stdout, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
            proc.communicate(timeout=30)
    assert proc.returncode == 1, stderr
    assert "Traceback" not in stderr
    # killed, the shared process has no node to blame: it is named
    assert f"error: {killed} killed by SIGKILL (exit code -9) at simulation time" in stderr
    # the last log lines follow: the shared process's whole log (no node is to blame), the
    # record on the node that drives the process (the sim)
    assert f"last lines of {out / 'logs' / (killed + '.log')}:" in stderr, stderr
    holder = "exoter_sim_node" if shared else "exoter_planner"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["ok"] is False and summary["failed_node"] == holder
    assert f"{killed} killed by SIGKILL" in summary["error"]
    assert summary["exit_codes"]["exoter_planner"] == -9
    assert summary["nodes"]["exoter_planner"]["died"] is True
    assert summary["nodes"][holder]["last_log_lines"]
    assert summary["nodes"][holder]["last_log_of"] == f"logs/{killed}.log"
    if shared:  # the sim died with it
        assert summary["exit_codes"]["exoter_sim_node"] == -9
        assert summary["nodes"]["exoter_sim_node"]["died"] is True
        for name in ("exoter_planner", "exoter_sim_node"):
            assert summary["nodes"][name]["process"] == SHARED
            assert summary["nodes"][name]["process_log"] == f"logs/{SHARED}.log"
            assert (out / "logs" / f"{name}.log").is_file()  # its lines of the process's log
    else:
        assert summary["exit_codes"]["exoter_sim_node"] == 0  # stopped cleanly afterwards
    assert 0.0 < summary["duration_s"] < 600.0
    if RECORD:
        assert summary["exit_codes"]["exoter_recorder"] == 0
        _check_bag(out / "bag", {"/ground_truth/odom", "/joint_commands"})


@pytest.mark.parametrize("shared", [False, True], ids=["a process each", "one process"])
def test_node_that_cannot_start_is_named_with_its_log(tmp_path: Path, shared: bool) -> None:
    scenario = load_scenario(_scenario_file(tmp_path, nodes={
        "exoter_sim_node": {"terrain": 99}, "exoter_planner": {}},
        **({} if shared else {"processes": []})))
    result = run_scenario(scenario, tmp_path / "run")
    assert not result.ok
    assert result.failed_node == "exoter_sim_node"
    summary = json.loads(result.summary_path.read_text())
    if shared:  # the sim named by its own error line, in the process it shared
        assert result.error == ("exoter_sim_node exited with code 2 before the simulation "
                                "started (in the process it shared with exoter_planner)")
        assert result.exit_codes["exoter_planner"] == 2
        assert result.nodes["exoter_planner"].pid == result.nodes["exoter_sim_node"].pid
    else:  # started with the sim (the run starts when the sim is unpaused), then stopped
        assert result.error == ("exoter_sim_node exited with code 2 before the simulation "
                                "started")
        assert result.nodes["exoter_planner"].pid not in (None, result.nodes[
            "exoter_sim_node"].pid)
    assert result.exit_codes["exoter_sim_node"] == 2
    assert any("unknown terrain id 99" in line
               for line in result.nodes["exoter_sim_node"].last_log_lines)
    assert not any("[exoter_planner]" in line
                   for line in result.nodes["exoter_sim_node"].last_log_lines)
    assert summary["failed_node"] == "exoter_sim_node" and summary["ok"] is False
    if RECORD:
        assert summary["exit_codes"]["exoter_recorder"] == 0
        _check_bag(tmp_path / "run" / "bag", set())  # finalized, readable


def test_a_domain_in_use_is_refused(ros_domain_id: int, tmp_path: Path,
                                    capsys: pytest.CaptureFixture[str]) -> None:
    from ros_helpers import TestNode

    from exoter_cli.main import main

    path = _scenario_file(tmp_path)
    with TestNode("someone_else", ros_domain_id) as other:
        other.spin_once()
        code = main(["run", str(path), "--out", str(tmp_path / "run"),
                     "--domain-id", str(ros_domain_id)])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert err == (f"error: ROS_DOMAIN_ID {ros_domain_id} is in use by other nodes "
                   "(/someone_else): choose another --domain-id, or leave it out")
    assert not (tmp_path / "run").exists()  # nothing written: the same --out works later
