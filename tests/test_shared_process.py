"""Nodes sharing a process, without DDS: which nodes may share one, which node a crash is
blamed on, a shared log split node by node, the parameter file with a section per node."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from exoter_bringup.node_container import entries_of, main, shareable_nodes
from exoter_bringup.orchestration.registry import NODES, SIM_NODE, known_parameters
from exoter_bringup.orchestration.shared_process import (
    blamed_node,
    node_lines,
    node_of_line,
    process_label,
    split_process_log,
    write_parameter_file,
)
from exoter_ros_common.executors import SINGLE
from exoter_ros_common.node_main import NodeEntry, SharingError, check_shareable, culprit

SIM, PLANNER = SIM_NODE, "exoter_planner"

SHARED_LOG = """pybullet build time: Jan 29 2025 23:17:20
[INFO] [1797949792.68] [exoter_planner]: initial mode normal_driving
[INFO] [1797949792.70] [exoter_sim_node]: terrain 4, lockstep True
[WARN] [1797949793.01] [exoter_sim_node]: rejected /joint_commands: NaN
[exoter_planner] error: crashed: ValueError: bad gait
Traceback (most recent call last):
  File "planner_node.py", line 1, in _on_imu
ValueError: bad gait
[INFO] [1797949793.20] [exoter_sim_node]: timing summary: node=exoter_sim_node ticks=3
"""


def test_a_line_is_its_nodes_and_untagged_lines_are_everyones() -> None:
    names = [SIM, PLANNER]
    assert node_of_line("[INFO] [1.0] [exoter_planner]: hello", names) == PLANNER
    assert node_of_line("[exoter_sim_node] error: crashed: X", names) == SIM
    assert node_of_line("Traceback (most recent call last):", names) is None
    planner = node_lines(SHARED_LOG, PLANNER)
    assert "initial mode" in planner and "crashed: ValueError" in planner
    assert "Traceback" in planner and "pybullet build time" in planner
    assert "[exoter_sim_node]" not in planner
    sim = node_lines(SHARED_LOG, SIM)
    assert "lockstep True" in sim and "timing summary" in sim and "Traceback" in sim
    assert "[exoter_planner]" not in sim
    assert node_lines(SHARED_LOG, SIM, shared=False) == SHARED_LOG


def test_a_crash_is_blamed_on_the_node_that_said_so() -> None:
    assert blamed_node(SHARED_LOG, [SIM, PLANNER]) == PLANNER
    # no "[node] error:" line: the last node that logged an error
    text = "[INFO] [1.0] [exoter_planner]: ok\n[ERROR] [2.0] [exoter_sim_node]: physics diverged\n"
    assert blamed_node(text, [PLANNER, SIM]) == SIM
    assert blamed_node("Segmentation fault\n", [SIM, PLANNER]) is None  # no node says


def test_the_shared_log_is_split_into_the_nodes_logs(tmp_path: Path) -> None:
    shared = tmp_path / f"{process_label([PLANNER, SIM])}.log"
    assert shared.name == "exoter_planner+exoter_sim_node.log"
    shared.write_text(SHARED_LOG)
    logs = {PLANNER: tmp_path / f"{PLANNER}.log", SIM: tmp_path / f"{SIM}.log"}
    split_process_log(shared, logs)
    assert logs[PLANNER].read_text() == node_lines(SHARED_LOG, PLANNER)
    assert logs[SIM].read_text() == node_lines(SHARED_LOG, SIM)
    assert shared.read_text() == SHARED_LOG  # the whole log stays
    split_process_log(tmp_path / "missing.log", logs)  # nothing to split: nothing changes
    assert logs[SIM].read_text() == node_lines(SHARED_LOG, SIM)


def test_the_parameter_file_has_a_section_per_node(tmp_path: Path) -> None:
    path = tmp_path / "shared.params.yaml"
    write_parameter_file(path, {SIM: {"terrain": 4, "lockstep": True, "start_paused": True},
                                PLANNER: {"initial_mode": "wheel_walking",
                                          "accelerated_step_every": (1, 2)}})
    data = yaml.safe_load(path.read_text())
    assert data == {f"/**/{SIM}": {"ros__parameters": {"terrain": 4, "lockstep": True,
                                                       "start_paused": True}},
                    f"/**/{PLANNER}": {"ros__parameters": {"initial_mode": "wheel_walking",
                                                           "accelerated_step_every": [1, 2]}}}
    # read as rcl reads it (the registry's reader of parameter files): each node its own
    spec = NODES[SIM]
    sim_file = tmp_path / spec.params_file
    sim_file.write_text(path.read_text())
    params = known_parameters(spec, tmp_path)
    assert params["terrain"] == 4 and "initial_mode" not in params


class _Fake:
    """Stands for a node: what culprit() looks for is the frame's ``self``."""

    def __init__(self, fail: bool) -> None:
        self.fail = fail

    def callback(self, other: _Fake | None = None) -> None:
        if other is not None:
            other.callback()
        if self.fail:
            raise ValueError("boom")


def test_a_crash_is_named_by_the_innermost_node_in_its_traceback() -> None:
    driver, planner, bystander = _Fake(False), _Fake(True), _Fake(False)
    with pytest.raises(ValueError) as info:
        driver.callback(planner)  # the sim's loop running the planner's callback
    nodes = [driver, planner, bystander]
    assert culprit(info.value, nodes) is planner  # type: ignore[arg-type]
    assert culprit(info.value, [bystander]) is None  # type: ignore[list-item]


def _entry(name: str, **kw: object) -> NodeEntry:
    return NodeEntry(name, lambda: None, **kw)  # type: ignore[arg-type, return-value]


def test_which_nodes_may_share_a_process() -> None:
    check_shareable([_entry("a"), _entry("b"), _entry("sim", spin=lambda *a: 0)])
    check_shareable([_entry("recorder", executor_kind=SINGLE)])  # alone: fine
    with pytest.raises(SharingError, match="recorder cannot share a process: it needs the "
                                           "single-threaded executor"):
        check_shareable([_entry("a"), _entry("recorder", executor_kind=SINGLE)])
    with pytest.raises(SharingError, match="a and b cannot share a process: each runs its "
                                           "own loop"):
        check_shareable([_entry("a", spin=lambda *a: 0), _entry("b", spin=lambda *a: 0)])
    with pytest.raises(SharingError, match="a named more than once"):
        check_shareable([_entry("a"), _entry("a")])
    with pytest.raises(SharingError, match="no node to run"):
        check_shareable([])


def test_the_container_hosts_the_registrys_nodes_by_their_entries() -> None:
    names = shareable_nodes()
    assert SIM in names and PLANNER in names
    assert "exoter_foxglove_bridge" not in names and "exoter_recorder" not in names
    entries = entries_of(names)
    assert [e.name for e in entries] == names  # each module's ENTRY is its node
    check_shareable(entries)  # all of them together: one loop (the sim's), one executor
    assert [e.name for e in entries if e.spin is not None] == [SIM]


@pytest.mark.parametrize(("argv", "expected"), [
    (["exoter_planner", "exoter_recorder"],
     "[exoter_node_container] error: 'exoter_recorder' cannot share a process (it needs "
     "the single-threaded executor); nodes that can: "),
    (["exoter_planer"],
     "[exoter_node_container] error: 'exoter_planer' is not a node of this project; "),
    (["exoter_planner", "exoter_planner"],
     "[exoter_planner+exoter_planner] error: exoter_planner named more than once"),
])
def test_the_container_refuses_nodes_in_one_line_with_exit_2(
        argv: list[str], expected: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["exoter_node_container", *argv, "--ros-args", "-p", "x:=1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(expected), err


def test_the_container_without_nodes_prints_its_usage(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["exoter_node_container"]) == 2
    assert main(["exoter_node_container", "--help"]) == 0
    err = capsys.readouterr().err
    assert err.count("usage: exoter_node_container NODE [NODE ...]") == 2
