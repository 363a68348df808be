"""Nodes sharing a process, without DDS: which nodes may share one, which node a crash is
named by (its callbacks note it), a shared log split node by node, the parameter file with a
section per node."""

from __future__ import annotations

import asyncio
import dataclasses
import inspect
from pathlib import Path
from typing import Any

import pytest
import yaml

from exoter_bringup.node_container import entries_of, main, shareable_nodes
from exoter_bringup.orchestration.registry import (
    NODES,
    SIM_NODE,
    NodeSpec,
    known_parameters,
    match_targets,
    stop_order,
)
from exoter_bringup.orchestration.shared_process import (
    blamed_node,
    node_lines,
    node_of_line,
    process_label,
    split_process_log,
    write_parameter_file,
)
from exoter_bringup.recorder_process import matched_counts
from exoter_ros_common.executors import SINGLE
from exoter_ros_common.node_main import (
    NodeEntry,
    SharingError,
    check_shareable,
    name_callbacks,
    owner_of,
    run_nodes,
)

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
    assert blamed_node(SHARED_LOG, [SIM, PLANNER], 1) == PLANNER
    assert blamed_node(SHARED_LOG, [SIM, PLANNER], -11) == PLANNER  # said so, then died
    # no "[node] error:" line: the last node that logged an error, if the process exited so
    text = "[INFO] [1.0] [exoter_planner]: ok\n[ERROR] [2.0] [exoter_sim_node]: physics diverged\n"
    assert blamed_node(text, [PLANNER, SIM], 1) == SIM
    # killed by a signal: an earlier error line says nothing of which node was at fault
    assert blamed_node(text, [PLANNER, SIM], -9) is None
    assert blamed_node("Segmentation fault\n", [SIM, PLANNER], -11) is None  # no node says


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


class _Entity:
    """Stands for a subscription, timer, service or guard condition: its ``callback``."""

    def __init__(self, callback: object) -> None:
        self.callback = callback


class _FakeNode:
    """Stands for a node: the entities name_callbacks() wraps and its name."""

    def __init__(self, name: str, *callbacks: object) -> None:
        self.name = name
        self.subscriptions = [_Entity(c) for c in callbacks]
        self.timers: list[_Entity] = []
        self.services: list[_Entity] = []
        self.guards = [_Entity(None)]  # a guard condition without a callback stays so

    def get_name(self) -> str:
        return self.name


def _boom(msg: object) -> None:  # a plain function: no frame of it says which node
    raise ValueError(f"boom on {msg}")


def test_a_callback_that_raises_names_its_node() -> None:
    planner = _FakeNode("exoter_planner", _boom)
    sim = _FakeNode("exoter_sim_node", lambda msg: None)
    assert name_callbacks(planner) == 1 and name_callbacks(sim) == 1  # type: ignore[arg-type]
    assert name_callbacks(planner) == 0  # type: ignore[arg-type]  # wrapped once only
    assert planner.guards[0].callback is None
    sim.subscriptions[0].callback("state")  # no exception: nothing to note
    wrapped = planner.subscriptions[0].callback
    with pytest.raises(ValueError, match="boom on gait") as info:
        wrapped("gait")
    assert owner_of(info.value) == "exoter_planner"
    # rclpy binds a subscription's callback by its signature: still one argument
    inspect.signature(wrapped).bind(object())
    with pytest.raises(TypeError):
        inspect.signature(wrapped).bind(object(), object(), object())
    assert owner_of(ValueError("from the sim's own loop")) is None


def test_a_node_called_from_another_nodes_callback_is_the_one_named() -> None:
    inner = _FakeNode("inner", _boom)
    name_callbacks(inner)  # type: ignore[arg-type]
    outer = _FakeNode("outer", lambda msg: inner.subscriptions[0].callback(msg))
    name_callbacks(outer)  # type: ignore[arg-type]
    with pytest.raises(ValueError) as info:
        outer.subscriptions[0].callback("x")
    assert owner_of(info.value) == "inner"
    assert info.value.__notes__ == ["exoter node: inner"]


def test_a_coroutine_callback_stays_one() -> None:
    async def on_request(request: object) -> None:
        raise RuntimeError(f"cannot serve {request}")

    node = _FakeNode("server", on_request)
    name_callbacks(node)  # type: ignore[arg-type]
    wrapped = node.subscriptions[0].callback
    assert inspect.iscoroutinefunction(wrapped)  # rclpy's executors await it
    with pytest.raises(RuntimeError) as info:
        asyncio.run(wrapped("r"))
    assert owner_of(info.value) == "server"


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


def test_the_container_refuses_malformed_ros_args_in_one_line(
        capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["exoter_node_container", PLANNER, "--ros-args", "-p", "initial_mode"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["[exoter_node_container] error: Failed to parse ROS arguments: Couldn't "
                   "parse parameter override rule: '-p initial_mode'"], err


def test_a_node_that_cannot_be_loaded_is_named_in_one_line(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    spec = dataclasses.replace(NODES[PLANNER], module="exoter_planner.no_such_module")
    monkeypatch.setitem(NODES, PLANNER, spec)
    assert main(["exoter_node_container", SIM, PLANNER]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(
        "[exoter_node_container] error: exoter_planner cannot be loaded: No module named "
        "'exoter_planner.no_such_module' (is the workspace built and sourced?)"), err


def test_a_node_refuses_malformed_ros_args_in_one_line(
        capsys: pytest.CaptureFixture[str]) -> None:
    never = NodeEntry(PLANNER, lambda: pytest.fail("made a node"))  # type: ignore[arg-type]
    assert run_nodes([never], [PLANNER, "--ros-args", "-r"]) == 2
    err = [line for line in capsys.readouterr().err.strip().splitlines()
           if not line.startswith("[ERROR] [")]  # rcl's own log line
    assert err == [f"[{PLANNER}] error: cannot start ROS: failed to initialize rcl: Couldn't "
                   "parse trailing -r flag. No remap rule found."], err


def _spec(name: str, **kw: Any) -> NodeSpec:
    return NodeSpec(name, "pkg", name, None, **kw)


def test_a_listener_waits_for_every_publisher_of_its_topics() -> None:
    """registry.match_targets: how many publishers each listener must have matched."""
    sim = _spec("sim", up_topics=("/imu", "/joint_states"))
    selector = _spec("selector", up_topics=("/locomotion_mode",), matches=("/imu",),
                     publishes_by_parameter=("lockstep", {"True": ("/command",)}))
    planner = _spec("planner", matches=("/locomotion_mode", "/cmd_vel"),
                    matches_by_parameter=("wait", {"True": ("/command", "/cmd_vel")}))
    follower = _spec("follower", up_topics=("/cmd_vel",), matches=("/imu", "/odom"))
    specs = [sim, selector, planner, follower]
    params: dict[str, dict[str, Any]] = {
        "sim": {}, "selector": {"lockstep": True}, "planner": {"wait": True}, "follower": {}}
    assert match_targets(specs, params) == {
        "selector": {"/imu": 1},
        "planner": {"/command": 1, "/cmd_vel": 1},  # the selector's lockstep answers
        "follower": {"/imu": 1},  # /odom: nobody in the run publishes it
    }
    # the runner's own publisher on a topic a node publishes counts too; alone, it does not
    wanted = match_targets(specs, params, runner_publishes=["/cmd_vel", "/other"])
    assert wanted["planner"] == {"/command": 1, "/cmd_vel": 2}
    params.update(selector={"lockstep": False}, planner={"wait": False})
    assert match_targets(specs, params)["planner"] == {"/locomotion_mode": 1, "/cmd_vel": 1}
    assert "/command" not in selector.publishes_with(params["selector"])


def test_the_loop_stops_before_any_listener() -> None:
    """registry.stop_order on the demo's start order: the planner first, whose process is the
    sim's in the default layout; the recorder last."""
    started = ["exoter_recorder", "exoter_slip_estimator", "exoter_mode_selector",
               "exoter_path_follower", "exoter_planner", SIM, "exoter_path_marker"]
    assert stop_order(started, {"exoter_planner"}) == [
        "exoter_planner", "exoter_path_marker", "exoter_path_follower",
        "exoter_mode_selector", "exoter_slip_estimator", SIM, "exoter_recorder"]
    assert stop_order(["exoter_recorder", SIM], set()) == [SIM, "exoter_recorder"]


def test_the_match_counts_are_the_most_a_node_said(tmp_path: Path) -> None:
    log = tmp_path / "shared.log"
    log.write_text("[INFO] [1.0] [exoter_planner]: matched /cmd_vel: 1 publisher(s)\n"
                   "[INFO] [1.1] [exoter_sim_node]: matched /cmd_vel: 3 publisher(s)\n"
                   "[INFO] [1.2] [exoter_planner]: matched /cmd_vel: 2 publisher(s)\n"
                   "[INFO] [1.3] [exoter_planner]: matched /cmd_vel: 1 publisher(s)\n")

    class _Proc:
        def output(self) -> str:
            return log.read_text()

    counts = matched_counts(_Proc(), PLANNER)  # type: ignore[arg-type]
    assert counts == {"/cmd_vel": 2}  # its own lines only; a lost one and found again: 2
