"""Scenario files: validation through `exoter run` (exit 2, one line, no traceback), and
the parts of a run that need no DDS (summary figures)."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
import yaml

from exoter_bringup.orchestration import (
    CurrentSample,
    Pose,
    RunResult,
    SelectorSwitch,
    baseline_scenario,
    load_scenario,
    parse_scenario,
)
from exoter_bringup.orchestration.registry import DEFAULT_PROCESSES, NODES, known_parameters
from exoter_bringup.orchestration.runner import StopCheck
from exoter_bringup.orchestration.scenario import ScenarioError, StopWhen
from exoter_bringup.orchestration.summary import (
    ModeSwitch,
    annotate_switches,
    describe_exit,
    mode_switches,
    steady_real_time_factor,
)
from exoter_cli.commands.run import baseline_table
from exoter_cli.demo_report import aim_check
from exoter_cli.main import main
from exoter_core.config import ConfigError, default_config_dir, load_project_config
from exoter_core.protocols import STUCK_SPEED_MPS
from exoter_core.world.course import load_course

REPO = Path(__file__).resolve().parent.parent
SCENARIOS = REPO / "config" / "scenarios"


def _valid() -> dict[str, Any]:
    return {
        "name": "t",
        "duration_s": 3.0,
        "record": False,
        "nodes": {"exoter_sim_node": {"terrain": 1}, "exoter_planner": {}},
        "events": [{"at_s": 1.0, "mode": "wheel_walking"}],
    }


def _write(tmp_path: Path, data: Any, name: str = "scenario.yaml") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data, sort_keys=False))
    return path


def _run_cli(args: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    code = main(["run", *args])
    return code, capsys.readouterr().err


def _with(**changes: Any) -> dict[str, Any]:
    data = _valid()
    for key, value in changes.items():
        if value is None:
            data.pop(key, None)
        else:
            data[key] = value
    return data


def _selector(**changes: Any) -> dict[str, Any]:
    """A valid scenario with the mode selector (and what it needs), no events."""
    data = _with(events=None, nodes=_nodes(exoter_slip_estimator={}, exoter_mode_selector={}))
    data.update(changes)
    return data


def _course_scenario(**stop_when: Any) -> dict[str, Any]:
    return _with(nodes=_nodes(sim={"course": "demo"}), stop_when=stop_when)


def _nodes(sim: Any = None, planner: Any = "keep", **extra: Any) -> dict[str, Any]:
    nodes: dict[str, Any] = {"exoter_sim_node": sim if sim is not None else {}}
    if planner != "keep":
        if planner is not None:
            nodes["exoter_planner"] = planner
    else:
        nodes["exoter_planner"] = {}
    nodes.update(extra)
    return nodes


BAD_CASES = [
    ("unknown node", _with(nodes=_nodes(exoter_planer={})),
     "nodes.exoter_planer: unknown node (did you mean 'exoter_planner'?)"),
    ("unknown parameter", _with(nodes=_nodes(sim={"terain": 4})),
     "nodes.exoter_sim_node.terain: unknown parameter of exoter_sim_node "
     "(did you mean 'terrain'?)"),
    ("mistyped top-level key", {**_with(duration_s=None), "duraton_s": 3.0},
     "duraton_s: unknown key (did you mean 'duration_s'?)"),
    ("string for an integer parameter", _with(nodes=_nodes(sim={"terrain": "four"})),
     "nodes.exoter_sim_node.terrain: must be an integer, got a string 'four'"),
    ("float for an integer parameter", _with(nodes=_nodes(sim={"terrain": 4.5})),
     "nodes.exoter_sim_node.terrain: must be an integer"),
    ("integer for a boolean parameter", _with(nodes=_nodes(sim={"lockstep": 1})),
     "nodes.exoter_sim_node.lockstep: must be true or false"),
    ("string for a float parameter", _with(nodes=_nodes(planner={"planned_speed_mps": "fast"})),
     "nodes.exoter_planner.planned_speed_mps: must be a number"),
    ("parameters not a mapping", _with(nodes=_nodes(planner=[1, 2])),
     "nodes.exoter_planner: must be a mapping of parameter to value"),
    ("negative duration", _with(duration_s=-1.0), "duration_s: must be > 0, got -1.0"),
    ("zero duration", _with(duration_s=0), "duration_s: must be > 0"),
    ("duration not a number", _with(duration_s="ten"), "duration_s: must be a number"),
    ("duration missing", _with(duration_s=None), "duration_s: missing"),
    ("record not a boolean", _with(record="yes"), "record: must be true or false"),
    ("bad name", _with(name="a b/c"), "name: 'a b/c' may hold only"),
    ("event after the end", _with(events=[{"at_s": 20.0, "mode": "wheel_walking"}]),
     "events[0].at_s: 20.0 s is not before the end of the run (duration_s 3.0)"),
    ("event at the end", _with(events=[{"at_s": 3.0, "mode": "stop"}]),
     "events[0].at_s: 3.0 s is not before the end"),
    ("event before the start", _with(events=[{"at_s": -0.5, "mode": "stop"}]),
     "events[0].at_s: must be >= 0"),
    ("event without a time", _with(events=[{"mode": "stop"}]), "events[0].at_s: missing"),
    ("unknown mode", _with(events=[{"at_s": 1.0, "mode": "hopping"}]),
     "events[0].mode: unknown locomotion mode 'hopping'"),
    ("two actions in one event", _with(events=[{"at_s": 1, "mode": "stop", "speed_mps": 0}]),
     "events[0]: needs exactly one of ['mode', 'speed_mps']"),
    ("mistyped event key", _with(events=[{"at_s": 1.0, "mod": "stop"}]),
     "events[0].mod: unknown key (did you mean 'mode'?)"),
    ("speed too high", _with(events=[{"at_s": 1.0, "speed_mps": 5.0}]),
     "events[0].speed_mps: 5.0 m/s is outside [0,"),
    ("events not a list", _with(events={"at_s": 1.0}), "events: must be a list"),
    ("event not a mapping", _with(events=["stop at 1"]), "events[0]: must be a mapping"),
    ("no nodes", _with(nodes=None), "nodes: missing"),
    ("no simulation", _with(nodes={"exoter_planner": {}}),
     "nodes: exoter_sim_node is required"),
    ("lockstep without planner", _with(nodes=_nodes(planner=None)),
     "nodes: exoter_sim_node runs in lockstep (the default) and waits for /joint_commands"),
    ("not a mapping", "- duration_s: 3\n", "top level: must be a mapping"),
    # the mode selector
    ("mode event with the selector",
     _selector(events=[{"at_s": 0.0, "mode": "wheel_walking"}]),
     "events[0].mode: exoter_mode_selector commands /locomotion_mode in this scenario: a mode "
     "event would be a second commander"),
    ("selector without the estimator",
     _with(events=None, nodes=_nodes(exoter_mode_selector={})),
     "nodes: exoter_mode_selector needs exoter_planner (which it commands) and "
     "exoter_slip_estimator (whose estimates it takes): add exoter_slip_estimator"),
    ("selector without the planner",
     _with(events=None, nodes=_nodes(sim={"lockstep": False}, planner=None,
                                     exoter_mode_selector={})),
     "add exoter_planner and exoter_slip_estimator"),
    ("selector and planner in different initial modes",
     _selector(nodes=_nodes(planner={"initial_mode": "wheel_walking"},
                            exoter_slip_estimator={}, exoter_mode_selector={})),
     "nodes.exoter_mode_selector.initial_mode: 'normal_driving' differs from the "
     "exoter_planner initial_mode 'wheel_walking'"),
    ("selector setting out of range",
     _selector(nodes=_nodes(exoter_slip_estimator={}, exoter_mode_selector={"hysteresis": 1.5})),
     "nodes.exoter_mode_selector: hysteresis = 1.5 must be in [0, 1)"),
    ("selector and planner both starting stopped",
     _selector(nodes=_nodes(planner={"initial_mode": "stop"}, exoter_slip_estimator={},
                            exoter_mode_selector={"initial_mode": "stop"})),
     "nodes.exoter_mode_selector: initial_mode = 'stop' must be normal_driving or "
     "wheel_walking"),
    ("selector table missing",
     _selector(nodes=_nodes(exoter_slip_estimator={},
                            exoter_mode_selector={"table_file": "/nowhere/blm.yaml"})),
     "nodes.exoter_mode_selector.table_file: no usable BLM table: config file not found: "
     "/nowhere/blm.yaml"),
    ("step factor without a correction line",
     _selector(nodes=_nodes(planner={"accelerated_step_factor": 1.3},
                            exoter_slip_estimator={}, exoter_mode_selector={})),
     "nodes.exoter_planner.accelerated_step_factor: no correction line for k = 1.3 in "
     "slip_correction.yaml (has 1, 1.25"),
    # stop_when
    ("stop_when not a mapping", _with(stop_when=["course_end"]),
     "stop_when: must be a mapping like {course_end: true, no_progress_s: 10.0}, got a list"),
    ("mistyped stop_when key", _with(stop_when={"course_ends": True}),
     "stop_when.course_ends: unknown key (did you mean 'course_end'?)"),
    ("course_end not a boolean", _course_scenario(course_end="yes"),
     "stop_when.course_end: must be true or false, got a string 'yes'"),
    ("course_end without a course", _with(stop_when={"course_end": True}),
     "stop_when.course_end: needs a course: set nodes.exoter_sim_node.course"),
    ("unknown course", _with(nodes=_nodes(sim={"course": "nowhere"})),
     "nodes.exoter_sim_node.course: not a valid course: "),
    ("no_progress_s zero", _with(stop_when={"no_progress_s": 0}),
     "stop_when.no_progress_s: must be > 0, got 0.0"),
    ("no_progress_s negative", _with(stop_when={"no_progress_s": -2.0}),
     "stop_when.no_progress_s: must be > 0"),
    ("no_progress_s not a number", _with(stop_when={"no_progress_s": "10 s"}),
     "stop_when.no_progress_s: must be a number, got a string '10 s'"),
    ("no_progress_s not shorter than the run", _with(stop_when={"no_progress_s": 3.0}),
     "stop_when.no_progress_s: 3.0 s is not shorter than the run (duration_s 3.0)"),
    # baselines
    ("baselines without the selector", _with(baselines=["normal_driving"]),
     "baselines: need exoter_mode_selector in the nodes"),
    ("baselines not a list", _selector(baselines="normal_driving"),
     "baselines: must be a list of modes like ['normal_driving', 'wheel_walking'], "
     "got a string"),
    ("stop as a baseline", _selector(baselines=["normal_driving", "stop"]),
     "baselines[1]: 'stop' is no baseline"),
    ("unknown baseline mode", _selector(baselines=["wheel_walkin"]),
     "baselines[0]: unknown locomotion mode 'wheel_walkin' (did you mean 'wheel_walking'?)"),
    ("baseline twice", _selector(baselines=["wheel_walking", "wheel_walking"]),
     "baselines[1]: 'wheel_walking' is listed twice"),
    ("baseline not a string", _selector(baselines=[1]),
     "baselines[0]: must be a string, got an integer 1"),
    # processes
    ("processes not a list of lists", _with(processes={"a": 1}),
     "processes: must be a list of lists of node names, like [[exoter_sim_node, "
     "exoter_planner]] ([] = one process per node), got a mapping"),
    ("a speed event to a planner on plain Twist",
     _with(nodes=_nodes(exoter_planner={"enable_stamped_cmd_vel": False}),
           events=[{"at_s": 1.0, "speed_mps": 0.05}]),
     "events: a speed event is a stamped /cmd_vel (geometry_msgs/TwistStamped), and "
     "exoter_planner takes plain Twist: set nodes.exoter_planner.enable_stamped_cmd_vel: "
     "true, or drop the speed events"),
    ("processes empty", {**_valid(), "processes": None},
     "processes: must be a list of lists of node names, like [[exoter_sim_node, "
     "exoter_planner]] ([] = one process per node), got nothing"),
    ("a shared process of one node", _with(processes=[["exoter_planner"]]),
     "processes[0]: a shared process needs 2 or more nodes, got ['exoter_planner']"),
    ("a node the scenario does not run",
     _with(processes=[["exoter_planner", "exoter_slip_estimator"]]),
     "processes[0]: 'exoter_slip_estimator' is not one of the scenario's nodes "
     "(exoter_planner, exoter_sim_node)"),
    ("a node in two processes",
     _with(nodes=_nodes(exoter_path_marker={}),
           processes=[["exoter_sim_node", "exoter_planner"],
                      ["exoter_planner", "exoter_path_marker"]]),
     "processes[1]: exoter_planner is in more than one process"),
    ("the bridge in a shared process",
     _with(nodes=_nodes(exoter_foxglove_bridge={}),
           processes=[["exoter_planner", "exoter_foxglove_bridge"]]),
     "processes[0]: exoter_foxglove_bridge cannot share a process: it needs the "
     "single-threaded executor"),
    ("a free-running sim in a shared process",
     _with(nodes=_nodes(sim={"lockstep": False}),
           processes=[["exoter_sim_node", "exoter_planner"]]),
     "processes[0]: exoter_sim_node shares a process only in lockstep"),
    ("YAML syntax", "duration_s: [3\nnodes: {}\n", "not valid YAML"),
]


@pytest.mark.parametrize(("case", "data", "expected"), BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_bad_scenario_is_one_error_line_with_exit_2(
    case: str, data: Any, expected: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _write(tmp_path, data)
    code, err = _run_cli([str(path), "--out", str(tmp_path / "out")], capsys)
    assert code == 2, case
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"error: {path}: "), err
    assert expected in lines[0]
    assert not (tmp_path / "out").exists()  # nothing started, nothing written


def test_missing_scenario_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, err = _run_cli([str(tmp_path / "nope.yaml")], capsys)
    assert code == 2
    assert err.strip() == f"error: {tmp_path / 'nope.yaml'}: cannot read the scenario: " \
        "No such file or directory"


def test_yaml_error_names_the_line(tmp_path: Path) -> None:
    path = _write(tmp_path, "name: x\nduration_s: 3\nnodes: {a: [1, }\n")
    with pytest.raises(ScenarioError, match=r"scenario.yaml: line 3: not valid YAML"):
        load_scenario(path)


def test_out_dir_holding_a_run_is_refused(tmp_path: Path,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    (out / "logs").mkdir(parents=True)
    (out / "summary.json").write_text("{}")
    code, err = _run_cli([str(_write(tmp_path, _valid())), "--out", str(out)], capsys)
    assert code == 2
    assert err.strip() == (f"error: {out} already holds a run (logs, summary.json): "
                           "choose another --out folder")


def test_error_through_the_real_command_has_no_traceback(tmp_path: Path) -> None:
    path = _write(tmp_path, _with(nodes=_nodes(sim={"slope": 5.0})))
    proc = subprocess.run([sys.executable, "-m", "exoter_cli.main", "run", str(path)],
                          capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    # pybullet's import banner is not ours to judge here
    lines = [ln for ln in proc.stderr.strip().splitlines()
             if not ln.startswith("pybullet build time")]
    assert lines == [
        f"error: {path}: nodes.exoter_sim_node.slope: unknown parameter of exoter_sim_node "
        "(did you mean 'slope_deg'?); known: " + str(sorted(known_parameters(
            NODES["exoter_sim_node"], default_config_dir())))]


@pytest.mark.parametrize("path", sorted(SCENARIOS.glob("*.yaml")), ids=lambda p: p.name)
def test_shipped_scenarios_are_valid_and_document_the_schema(path: Path) -> None:
    scenario = load_scenario(path)
    assert scenario.name == path.stem
    assert "exoter_sim_node" in scenario.nodes
    header = path.read_text().split("\nname:")[0]
    for key in ("duration_s", "record", "nodes", "events", "at_s", "mode", "speed_mps",
                "stop_when", "course_end", "no_progress_s", "baselines", "exoter_mode_selector",
                "exoter_path_follower"):
        assert key in header, f"{path.name}: the header comment does not document {key}"


def test_nd_then_ww_scenario() -> None:
    sc = load_scenario(SCENARIOS / "nd_then_ww.yaml")
    assert sc.duration_s == 16.0
    assert sc.nodes["exoter_sim_node"]["terrain"] == 4
    assert [(e.at_s, e.kind, e.value) for e in sc.events] == [(8.0, "mode", "wheel_walking")]
    assert sc.record


def test_values_are_normalised_and_events_sorted() -> None:
    data = _with(nodes=_nodes(planner={"planned_speed_mps": 0}),
                 events=[{"at_s": 2, "speed_mps": 0.05}, {"at_s": 0, "mode": "wheel_walking"}])
    data.pop("record")
    sc = parse_scenario(data, "inline")
    speed = sc.nodes["exoter_planner"]["planned_speed_mps"]
    assert speed == 0.0 and isinstance(speed, float)  # an integer is fine for a double
    assert [e.at_s for e in sc.events] == [0.0, 2.0]
    assert sc.record  # the default
    assert list(sc.nodes) == list(n for n in NODES if n in sc.nodes)  # registry order


def test_every_parameter_of_the_node_files_is_known() -> None:
    cdir = default_config_dir()
    for spec in NODES.values():
        assert spec.params_file is not None
        node_file = yaml.safe_load((cdir / spec.params_file).read_text())
        params = node_file[f"/**/{spec.name}"]["ros__parameters"]
        assert set(params) | {"use_sim_time"} == set(known_parameters(spec, cdir))


def test_mode_switches_are_timed_by_the_gait_state() -> None:
    initial, switches = mode_switches(
        ["normal_driving", "wheel_walking", "normal_driving"],
        [(0, "normal_driving"), (1_520_000_000, "wheel_walking"), (5_000_000_000, "nd?"),
         (6_000_000_000, "normal_driving")], end_ns=10_000_000_000)
    assert initial == "normal_driving"
    assert [(s.t_s, s.from_mode, s.to_mode) for s in switches] == [
        (1.52, "normal_driving", "wheel_walking"), (6.0, "wheel_walking", "normal_driving")]
    _, late = mode_switches(["normal_driving", "wheel_walking"],
                            [(0, "normal_driving"), (4_000_000_000, "wheel_walking")],
                            end_ns=3_000_000_000)
    assert late == []  # after the end of the run


def test_exit_descriptions() -> None:
    assert describe_exit(0) == "exited normally"
    assert describe_exit(2) == "exited with code 2"
    assert describe_exit(-9) == "killed by SIGKILL (exit code -9)"
    assert describe_exit(None) == "not started"


# -- stop_when, the course, baselines ---------------------------------------------------------

def _course_file(tmp_path: Path, text: str, name: str = "course.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


TINY_COURSE = "start_x_m: -1.0\nsegments:\n  - {length_m: 1.5, terrain: 1, slope_deg: 0}\n"


def test_course_end_takes_the_end_of_the_sim_course(tmp_path: Path,
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    _course_file(tmp_path, TINY_COURSE)
    monkeypatch.chdir(tmp_path)  # a relative course path is taken from the current folder
    sc = parse_scenario(_with(nodes=_nodes(sim={"course": "course.yaml"}),
                              stop_when={"course_end": True, "no_progress_s": 2}), "inline")
    assert sc.stop_when == StopWhen(course_end=True, course_end_x=pytest.approx(0.5),
                                    no_progress_s=2.0)
    # made absolute: the nodes run in the repository folder
    assert sc.nodes["exoter_sim_node"]["course"] == str(tmp_path / "course.yaml")
    named = parse_scenario(_course_scenario(course_end=True), "inline")
    assert named.nodes["exoter_sim_node"]["course"] == "demo"  # a name in config/courses
    demo = load_course("demo", load_project_config())
    assert named.stop_when.course_end_x == pytest.approx(demo.end_x)
    # a course without course_end is still checked, but no end is taken from it
    assert parse_scenario(_course_scenario(), "inline").stop_when == StopWhen()
    assert parse_scenario(_valid(), "inline").stop_when == StopWhen()  # no stop_when at all


@pytest.mark.parametrize(("text", "expected"), [
    ("segments:\n  - {length_m: 2.0, terrain: 99, slope_deg: 0}\n",
     "'segments[0].terrain' = 99 is not a known terrain"),
    ("start_x_m: -1.0\nsegments:\n  - {length_m: 1.2, terrain: 1, slope_deg: 0}\n",
     "the first segment must reach x >= 0.405 m"),
    ("segments: [1, 2\n", "not valid YAML: while parsing a flow sequence"),
], ids=["unknown terrain", "first segment too short", "not YAML"])
def test_a_bad_course_is_a_scenario_error(tmp_path: Path, text: str, expected: str,
                                          capsys: pytest.CaptureFixture[str]) -> None:
    course = _course_file(tmp_path, text)
    path = _write(tmp_path, _with(nodes=_nodes(sim={"course": str(course)}),
                                  stop_when={"course_end": True}))
    code, err = _run_cli([str(path), "--out", str(tmp_path / "out")], capsys)
    assert code == 2
    [line] = err.strip().splitlines()
    assert line.startswith(f"error: {path}: nodes.exoter_sim_node.course: not a valid course: "
                           f"{course}"), line
    assert expected in line
    assert not (tmp_path / "out").exists()


def test_missing_course_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match=r"inline: nodes.exoter_sim_node.course: not a "
                       r"valid course: .*nope.yaml"):
        parse_scenario(_with(nodes=_nodes(sim={"course": str(tmp_path / "nope.yaml")})),
                       "inline")


def test_selector_scenario_and_its_baselines() -> None:
    sc = parse_scenario(_selector(
        nodes=_nodes(sim={"course": "demo"}, planner={"planned_speed_mps": 0.06},
                     exoter_slip_estimator={}, exoter_mode_selector={"hysteresis": 0.3}),
        events=[{"at_s": 1.0, "speed_mps": 0.05}], stop_when={"course_end": True},
        baselines=["wheel_walking", "normal_driving"]), "inline")
    assert sc.has_selector and sc.baselines == ("wheel_walking", "normal_driving")
    assert list(sc.nodes) == ["exoter_slip_estimator", "exoter_mode_selector", "exoter_planner",
                              "exoter_sim_node"]  # the selector starts before the sim
    base = baseline_scenario(sc, "wheel_walking")
    assert base.name == "t-baseline_wheel_walking" and base.baseline_of == "wheel_walking"
    assert list(base.nodes) == ["exoter_slip_estimator", "exoter_planner", "exoter_sim_node"]
    assert base.nodes["exoter_planner"] == {"planned_speed_mps": 0.06,
                                            "initial_mode": "wheel_walking"}
    assert base.baselines == () and not base.has_selector
    assert base.stop_when == sc.stop_when and base.events == sc.events
    # unchanged but the selector's lockstep, which the runner sets with the estimator there
    assert sc.nodes["exoter_planner"] == {"planned_speed_mps": 0.06,
                                          "wait_for_mode_command": True}
    assert sc.nodes["exoter_mode_selector"] == {"hysteresis": 0.3, "lockstep": True}
    with pytest.raises(ScenarioError, match="baselines: 'stop' is not one of"):
        baseline_scenario(sc, "stop")


def test_processes_default_override_and_baselines() -> None:
    """By default the lockstep loop's nodes share a process (DEFAULT_PROCESSES: the sim, the
    planner and the path follower, those of them the scenario has); ``processes: []`` runs
    every node alone; a free-running sim keeps its own; a baseline keeps the groups of the
    nodes it still runs, each in registry order."""
    assert DEFAULT_PROCESSES == (("exoter_sim_node", "exoter_planner", "exoter_path_follower"),)
    sc = parse_scenario(_valid(), "inline")
    assert sc.processes == (("exoter_planner", "exoter_sim_node"),)  # registry order
    follower = parse_scenario(_with(events=None, nodes=_nodes(
        sim={"course": "demo"}, exoter_path_follower={}, exoter_path_marker={})), "inline")
    assert follower.processes == (("exoter_path_follower", "exoter_planner", "exoter_sim_node"),)
    assert parse_scenario(_with(processes=[]), "inline").processes == ()
    assert parse_scenario(_with(nodes=_nodes(sim={"lockstep": False})),
                          "inline").processes == ()
    assert parse_scenario(_with(nodes=_nodes(sim={"lockstep": False}, planner=None),
                                events=None),
                          "inline").processes == ()  # one node of the group: alone
    sel = parse_scenario(_selector(
        baselines=["normal_driving"],
        processes=[["exoter_mode_selector", "exoter_slip_estimator"],
                   ["exoter_sim_node", "exoter_planner"]]), "inline")
    assert sel.processes == (("exoter_slip_estimator", "exoter_mode_selector"),
                             ("exoter_planner", "exoter_sim_node"))
    base = baseline_scenario(sel, "normal_driving")
    assert base.processes == (("exoter_planner", "exoter_sim_node"),)  # no selector: no pair


def test_a_relative_table_file_is_made_absolute(tmp_path: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    """The nodes run in another folder: a table given relative to where `exoter run` runs is
    passed on absolute, and checked before anything starts."""
    (tmp_path / "tables").mkdir()
    shutil.copy(default_config_dir() / "blm_table.yaml", tmp_path / "tables" / "mine.yaml")
    monkeypatch.chdir(tmp_path)
    sc = parse_scenario(_selector(nodes=_nodes(
        exoter_slip_estimator={}, exoter_mode_selector={"table_file": "tables/mine.yaml"})),
        "inline")
    assert sc.nodes["exoter_mode_selector"]["table_file"] == str(tmp_path / "tables" / "mine.yaml")
    # a step factor without a correction line is fine when the estimator does not correct
    parse_scenario(_selector(nodes=_nodes(
        planner={"accelerated_step_factor": 1.3}, exoter_slip_estimator={"use_correction": False},
        exoter_mode_selector={})), "inline")


def test_mode_selector_is_a_listener_started_before_the_sim() -> None:
    spec = NODES["exoter_mode_selector"]
    assert (spec.package, spec.executable, spec.params_file) == (
        "exoter_mode_selector", "exoter_mode_selector", "exoter_mode_selector.yaml")
    assert spec.up_topics == ("/locomotion_mode", "/exoter_mode_selector/decision")
    assert spec.defaults == {"use_sim_time": True} and not spec.drives_sim
    order = list(NODES)
    assert order.index("exoter_mode_selector") < order.index("exoter_sim_node")


def _poses(xs: list[float], dt_s: float = 0.5) -> list[Pose]:
    return [Pose(int(round(i * dt_s * 1e9)), (x, 0.0, 0.1), (0.0, 0.0, 0.0, 1.0))
            for i, x in enumerate(xs)]


def test_stop_check_course_end() -> None:
    check = StopCheck(StopWhen(course_end=True, course_end_x=0.4))
    poses = _poses([0.0, 0.1, 0.2])
    assert check.active and check.scan(poses, end_ns=10**10) is None
    poses += _poses([0.0, 0.1, 0.2, 0.35, 0.41, 0.5])[3:]
    ended_by, t_ns, what = check.scan(poses, end_ns=10**10)
    assert (ended_by, t_ns) == ("course_end", 2_000_000_000)
    assert "at 0.410 m along the course reached its end (0.400 m)" in what
    # a pose after the end of the run does not count
    late = StopCheck(StopWhen(course_end=True, course_end_x=0.4))
    assert late.scan(poses, end_ns=1_500_000_000) is None
    assert not StopCheck(StopWhen()).active


def test_stop_check_no_progress_only_after_its_window() -> None:
    window = 2.0
    slow = STUCK_SPEED_MPS * window * 0.5  # moved per window: half the stuck threshold
    xs = [i * 0.5 * slow / window for i in range(12)]  # 0.5 s apart
    check = StopCheck(StopWhen(no_progress_s=window))
    assert check.progress.min_move == pytest.approx(STUCK_SPEED_MPS * window)
    ended_by, t_ns, what = check.scan(_poses(xs), end_ns=10**10)
    assert (ended_by, t_ns) == ("no_progress", 2_000_000_000)  # the first check, at 2 s
    assert "no progress" in what
    moving = StopCheck(StopWhen(no_progress_s=window))
    assert moving.scan(_poses([i * 0.04 for i in range(40)]), end_ns=10**11) is None
    # stuck from 5 s on: found once the window holds only the stuck part
    xs = [min(i, 10) * 0.04 for i in range(30)]  # 0.5 s apart: stops at 5 s
    ended_by, t_ns, _ = StopCheck(StopWhen(no_progress_s=window)).scan(_poses(xs), 10**11)
    assert (ended_by, t_ns) == ("no_progress", 7_000_000_000)
    both = StopCheck(StopWhen(course_end=True, course_end_x=0.1, no_progress_s=window))
    assert both.scan(_poses([0.0] * 5 + [0.2]), 10**11)[0] == "no_progress"


def test_switches_get_the_place_and_the_selector_reason() -> None:
    poses = _poses([0.0, 0.1, 0.2, 0.3, 0.4])
    switches = [ModeSwitch(1.1, "normal_driving", "wheel_walking"),
                ModeSwitch(1.9, "wheel_walking", "normal_driving"),
                ModeSwitch(None, "normal_driving", "stop")]
    decided = [SelectorSwitch(500_000_000, "wheel_walking", "early", {}),
               SelectorSwitch(1_000_000_000, "wheel_walking", "WW cheaper", {}),
               SelectorSwitch(1_050_000_000, "normal_driving", "other mode", {}),
               SelectorSwitch(1_200_000_000, "wheel_walking", "after the switch", {}),
               SelectorSwitch(1_900_000_000, "normal_driving", "ND cheaper", {})]
    annotated = annotate_switches(switches, poses, decided)
    assert [(s.x_m, s.reason) for s in annotated] == [
        (0.2, "WW cheaper"), (0.4, "ND cheaper"), (None, None)]
    assert annotated[0].as_json(with_reason=True) == {
        "t_s": 1.1, "from": "normal_driving", "to": "wheel_walking", "x_m": 0.2,
        "reason": "WW cheaper"}
    plain = annotate_switches(switches[:1], poses)  # no selector in the graph
    assert plain[0].reason is None and plain[0].as_json() == {
        "t_s": 1.1, "from": "normal_driving", "to": "wheel_walking", "x_m": 0.2}
    assert annotate_switches(switches[:1], [])[0].x_m is None


def _result(tmp_path: Path, scenario_data: dict[str, Any], xs: list[float],
            charges: list[float], ended_by: str | None, ok: bool = True) -> RunResult:
    sc = parse_scenario(scenario_data, "inline")
    res = RunResult(sc, tmp_path, 7, ok=ok, ended_by=ended_by)
    res.poses = _poses(xs)
    res.start_pose, res.final_pose = res.poses[0], res.poses[-1]
    res.simulated_s = res.final_pose.t_ns * 1e-9
    res.currents = [CurrentSample(p.t_ns, 2.0, q) for p, q in zip(res.poses, charges,
                                                                     strict=True)]
    res.initial_mode = "normal_driving"
    res.mode_switches = [ModeSwitch(0.5, "normal_driving", "wheel_walking", x_m=0.1),
                         ModeSwitch(None, "wheel_walking", "stop")]
    return res


def test_summary_figures_charge_per_metre_and_ending(tmp_path: Path) -> None:
    res = _result(tmp_path, _course_scenario(course_end=True), [0.0, 0.1, 0.2, 0.4],
                  [0.5, 1.0, 2.0, 4.5], "course_end")
    assert res.charge_as == pytest.approx(4.0)  # last minus first
    assert res.as_per_m == pytest.approx(10.0)
    assert res.completed is True
    assert res.mode_timeline == [(0.0, "normal_driving"), (0.5, "wheel_walking")]
    summary = res.as_json()
    assert summary["ended_by"] == "course_end" and summary["completed"] is True
    assert summary["charge_as"] == pytest.approx(4.0)
    assert summary["as_per_m"] == pytest.approx(10.0)
    assert summary["distance_m"] == pytest.approx(0.4)
    assert summary["mode_switches"][0] == {"t_s": 0.5, "from": "normal_driving",
                                           "to": "wheel_walking", "x_m": 0.1}
    assert summary["scenario"]["stop_when"] == {
        "course_end": True, "course_end_x_m": load_course("demo", load_project_config()).end_x,
        "no_progress_s": None}
    assert summary["baselines"] == {} and summary["scenario"]["baselines"] == []
    stuck = _result(tmp_path, _course_scenario(course_end=True), [0.0] * 4, [0.0] * 4,
                    "no_progress")
    assert stuck.completed is False and stuck.charge_as == 0.0 and stuck.as_per_m is None
    plain = _result(tmp_path, _valid(), [0.0, 0.1, 0.2, 0.3], [0, 1, 2, 3], "duration")
    assert plain.completed is None and plain.as_json()["completed"] is None
    empty = RunResult(plain.scenario, tmp_path, None)
    assert (empty.charge_as, empty.as_per_m, empty.mode_timeline) == (None, None, [])
    res.mode_switches.insert(0, ModeSwitch(0.0, "stop", "normal_driving"))
    res.initial_mode = "stop"  # a mode of no time is left out of the timeline
    assert res.mode_timeline == [(0.0, "normal_driving"), (0.5, "wheel_walking")]


def test_baselines_in_the_summary_and_the_table(tmp_path: Path) -> None:
    main_run = _result(tmp_path, _selector(nodes=_nodes(
        sim={"course": "demo"}, exoter_slip_estimator={}, exoter_mode_selector={}),
        stop_when={"course_end": True}, baselines=["normal_driving", "wheel_walking"]),
        [0.0, 0.2, 0.4, 0.6], [0, 1, 2, 3], "course_end")
    for mode, xs, ended_by, ok in (("normal_driving", [0.0, 0.1, 0.1, 0.1], "no_progress", True),
                                   ("wheel_walking", [0.0, 0.1], None, False)):
        base_sc = baseline_scenario(main_run.scenario, mode)
        base = RunResult(base_sc, tmp_path / f"baseline_{mode}", 8, ok=ok, ended_by=ended_by,
                         error=None if ok else "exoter_planner exited with code 1")
        base.poses = _poses(xs)
        base.start_pose, base.final_pose = base.poses[0], base.poses[-1]
        base.simulated_s = base.final_pose.t_ns * 1e-9
        base.currents = [CurrentSample(p.t_ns, 1.0, i * 2.0) for i, p in enumerate(base.poses)]
        main_run.baselines[mode] = base
    summary = main_run.as_json()
    assert summary["mode_switches"][0]["reason"] is None  # the selector was in the graph
    assert summary["baselines"]["normal_driving"] == {
        "ok": True, "error": None, "distance_m": pytest.approx(0.1), "duration_s": 1.5,
        "max_cross_track_m": 0.0, "rms_cross_track_m": 0.0, "charge_as": 6.0,
        "as_per_m": pytest.approx(60.0), "completed": False,
        "ended_by": "no_progress", "summary": "baseline_normal_driving/summary.json"}
    assert summary["baselines"]["wheel_walking"]["ok"] is False
    assert summary["baselines"]["wheel_walking"]["completed"] is False
    table = baseline_table(main_run).splitlines()
    assert table[0].split() == ["mode", "completed", "distance", "m", "duration", "s", "charge",
                                "A", "s", "A", "s/m"]
    assert table[1].split() == ["adaptive", "yes", "0.600", "1.50", "3.00", "5.00"]
    assert table[2].split() == ["normal_driving", "no", "0.100", "1.50", "6.00", "60.00"]
    assert table[3].split()[:6] == ["wheel_walking", "no", "0.100", "0.50", "2.00", "20.00"]
    assert "failed: exoter_planner exited with code 1" in table[3]
    # the aim cannot be judged without the failed baseline
    assert aim_check(main_run) == {
        "completed": True, "met": None,
        "undecided": "the wheel_walking baseline run failed: exoter_planner exited with code 1"}


def test_aim_against_the_baselines(tmp_path: Path) -> None:
    """Met: completes, A s/m at most the better fixed mode's, time at most the slower one's;
    a fixed mode that does not complete has no A s/m and counts as infinitely slow."""
    main_run = _result(tmp_path, _selector(nodes=_nodes(
        sim={"course": "demo"}, exoter_slip_estimator={}, exoter_mode_selector={}),
        stop_when={"course_end": True}, baselines=["normal_driving", "wheel_walking"]),
        [0.0, 0.2, 0.4, 0.6], [0, 1, 2, 3], "course_end")  # 1.5 s, 5 A s/m

    def baseline(mode: str, completed: bool, duration_s: float, as_per_m: float) -> None:
        """A baseline run over 1 m in ``duration_s``, at ``as_per_m``."""
        base = RunResult(baseline_scenario(main_run.scenario, mode), tmp_path / mode, 8,
                         ok=True, ended_by="course_end" if completed else "no_progress")
        base.poses = _poses([0.0, 1.0])
        base.start_pose, base.final_pose = base.poses[0], base.poses[-1]
        base.simulated_s = duration_s
        base.currents = [CurrentSample(0, 1.0, 0.0), CurrentSample(1, 1.0, as_per_m)]
        main_run.baselines[mode] = base

    baseline("normal_driving", False, 9.0, 1.0)  # cheaper but stalls: not a reference
    baseline("wheel_walking", True, 1.0, 6.0)
    aim = aim_check(main_run)
    assert aim is not None
    assert (aim["better_fixed_mode"], aim["better_fixed_as_per_m"]) == ("wheel_walking", 6.0)
    assert (aim["slower_fixed_mode"], aim["slower_fixed_duration_s"]) == ("normal_driving",
                                                                          None)
    assert aim["as_per_m_at_most_better_fixed"] and aim["duration_at_most_slower_fixed"]
    assert aim["met"] is True
    baseline("normal_driving", True, 1.2, 4.0)  # now completes, cheaper and faster
    aim = aim_check(main_run)
    assert aim is not None and aim["better_fixed_mode"] == "normal_driving"
    assert not aim["as_per_m_at_most_better_fixed"] and not aim["duration_at_most_slower_fixed"]
    assert aim["met"] is False
    main_run.baselines.clear()
    assert aim_check(main_run) is None


def test_a_failed_baseline_fails_the_command(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    """`exoter run` reports the whole table and the summary, then exits 1: the job asked for
    the baselines, and the aim is undecided without them."""
    data = _selector(nodes=_nodes(sim={"course": "demo"}, exoter_slip_estimator={},
                                  exoter_mode_selector={}),
                     stop_when={"course_end": True}, baselines=["wheel_walking"])
    path = _write(tmp_path, data)

    def fake_run(scenario: Any, out: Path, *_args: Any, **_kw: Any) -> RunResult:
        res = _result(Path(out), data, [0.0, 0.2, 0.4, 0.6], [0, 1, 2, 3], "course_end")
        base = RunResult(baseline_scenario(res.scenario, "wheel_walking"),
                         Path(out) / "baseline_wheel_walking", 8, ok=False,
                         error="exoter_planner exited with code 1")
        res.baselines["wheel_walking"] = base
        res.out_dir.mkdir(parents=True, exist_ok=True)
        res.summary_path.write_text(json.dumps(res.as_json()))
        return res

    monkeypatch.setattr("exoter_bringup.orchestration.run_scenario", fake_run)
    code = main(["run", str(path), "--out", str(tmp_path / "out")])
    out, err = capsys.readouterr()
    assert code == 1, err
    assert "failed: exoter_planner exited with code 1" in out
    assert "aim (completes; A s/m <= the better fixed mode's; time <= the slower one's): " \
           "undecided (the wheel_walking baseline run failed" in out
    assert err.strip() == "error: the wheel_walking baseline run(s) failed (see the table above)"
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["aim"]["met"] is None and summary["figures"]


def test_parameter_file_sections_merge_as_rcl_reads_them(tmp_path: Path) -> None:
    """Every section that matches the node applies, a later one over an earlier one (a
    ``/**`` section shared by all nodes and the node's own)."""
    spec = NODES["exoter_planner"]
    (tmp_path / spec.params_file).write_text(
        "/**:\n  ros__parameters:\n    initial_mode: wheel_walking\n    extra_shared: 1\n"
        "/**/exoter_planner:\n  ros__parameters:\n    initial_mode: stop\n"
        "someone_else:\n  ros__parameters:\n    not_ours: 2\n")
    params = known_parameters(spec, tmp_path)
    assert params["initial_mode"] == "stop" and params["extra_shared"] == 1
    assert "not_ours" not in params
    (tmp_path / spec.params_file).write_text("someone_else:\n  ros__parameters: {}\n")
    with pytest.raises(ConfigError, match="no '/\\*\\*/exoter_planner: ros__parameters:'"):
        known_parameters(spec, tmp_path)


def test_the_sims_sensors_are_checked_when_the_scenario_loads(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """sensor_profile and sensor_faults_file of the sim, checked as the sim node loads them;
    a relative fault file made absolute (the nodes run in another folder)."""
    sc = parse_scenario(_with(nodes=_nodes(sim={"sensor_profile": "ideal"})), "inline")
    assert sc.nodes["exoter_sim_node"]["sensor_profile"] == "ideal"
    parse_scenario(_with(nodes=_nodes(sim={"sensor_profile": ""})), "inline")  # the default
    with pytest.raises(ScenarioError, match=r"^inline: nodes\.exoter_sim_node\.sensor_profile: "
                       r".*'perfect'") as err:
        parse_scenario(_with(nodes=_nodes(sim={"sensor_profile": "perfect"})), "inline")
    assert "\n" not in str(err.value)
    (tmp_path / "faults").mkdir()
    shutil.copy(default_config_dir() / "faults" / "vo_outage.yaml", tmp_path / "faults" / "f.yaml")
    monkeypatch.chdir(tmp_path)
    sc = parse_scenario(_with(nodes=_nodes(sim={"sensor_faults_file": "faults/f.yaml"})),
                        "inline")
    assert sc.nodes["exoter_sim_node"]["sensor_faults_file"] == str(tmp_path / "faults" / "f.yaml")
    with pytest.raises(ScenarioError, match=r"nodes\.exoter_sim_node\.sensor_faults_file: "):
        parse_scenario(_with(nodes=_nodes(sim={"sensor_faults_file": "faults/none.yaml"})),
                       "inline")
    (tmp_path / "faults" / "bad.yaml").write_text("faults:\n  - {kind: gremlins, start_s: 1}\n")
    with pytest.raises(ScenarioError, match=r"sensor_faults_file: .*gremlins"):
        parse_scenario(_with(nodes=_nodes(sim={"sensor_faults_file": "faults/bad.yaml"})),
                       "inline")


def test_the_sims_drive_model_is_checked_when_the_scenario_loads() -> None:
    """drive_model of the sim (exoter_core.world.drives): '' = the config's, or a known model."""
    for model in ("", "physical", "paper_eq8", "lossless_gear"):
        sc = parse_scenario(_with(nodes=_nodes(sim={"drive_model": model})), "inline")
        assert sc.nodes["exoter_sim_node"]["drive_model"] == model
    with pytest.raises(ScenarioError, match=r"^inline: nodes\.exoter_sim_node\.drive_model: "
                       r"unknown drive model 'vortex'") as err:
        parse_scenario(_with(nodes=_nodes(sim={"drive_model": "vortex"})), "inline")
    assert "\n" not in str(err.value)


def test_the_path_follower_is_checked_when_the_scenario_loads() -> None:
    """exoter_path_follower: the sim's course unless it names one; it needs the planner and
    is the only /cmd_vel commander."""
    follower = {"exoter_path_follower": {}}
    sc = parse_scenario(_with(events=None, nodes=_nodes(sim={"course": "demo"}, **follower)),
                        "inline")
    assert sc.nodes["exoter_path_follower"]["course"] == "demo"
    assert sc.course is not None and sc.course.name == "demo"
    own = parse_scenario(_with(events=None, nodes=_nodes(
        sim={"course": "demo"}, exoter_path_follower={"course": "s_bend"})), "inline")
    assert own.nodes["exoter_path_follower"]["course"] == "s_bend"
    cases = [
        (_with(events=None, nodes=_nodes(**follower)),
         r"^inline: nodes\.exoter_path_follower\.course: the course to follow is missing"),
        (_with(events=None, nodes=_nodes(sim={"course": "demo", "lockstep": False},
                                         planner=None, **follower)),
         r"^inline: nodes: exoter_path_follower commands exoter_planner \(/cmd_vel\): add it"),
        (_with(events=[{"at_s": 1.0, "speed_mps": 0.05}],
               nodes=_nodes(sim={"course": "demo"}, **follower)),
         r"^inline: events: exoter_path_follower commands /cmd_vel in this scenario"),
        (_with(events=None, nodes=_nodes(sim={"course": "demo"},
                                         exoter_path_follower={"course": "nowhere"})),
         r"^inline: nodes\.exoter_path_follower\.course: not a valid course"),
    ]
    for data, message in cases:
        with pytest.raises(ScenarioError, match=message) as err:
            parse_scenario(data, "inline")
        assert "\n" not in str(err.value)


def test_the_checks_read_the_nodes_and_change_nothing(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    """Every file a node reads is made absolute once, before the checks (the nodes run in
    another folder); the follower takes the sim's course file; the checks only read, so
    their order does not matter."""
    from exoter_bringup.orchestration import scenario as sc_mod

    shutil.copy(default_config_dir() / "courses" / "demo.yaml", tmp_path / "mine.yaml")
    monkeypatch.chdir(tmp_path)
    data = _selector(nodes=_nodes(
        sim={"course": "mine.yaml"}, exoter_slip_estimator={}, exoter_mode_selector={},
        exoter_path_follower={}))
    sc = parse_scenario(data, "inline")
    assert sc.nodes["exoter_sim_node"]["course"] == str(tmp_path / "mine.yaml")
    assert sc.nodes["exoter_path_follower"]["course"] == str(tmp_path / "mine.yaml")
    v = sc_mod._Validator("inline")
    nodes, files = sc_mod._parse_nodes(v, data["nodes"], default_config_dir())
    nodes = sc_mod._with_absolute_paths(nodes, files)
    before = json.dumps(nodes, sort_keys=True)
    sc_mod._check_sensors(v, nodes, files, default_config_dir())
    sc_mod._check_follower(v, nodes, files, (), default_config_dir())
    sc_mod._check_course(v, nodes, default_config_dir())
    sc_mod._check_selector(v, nodes, files, default_config_dir())
    assert json.dumps(nodes, sort_keys=True) == before


def test_the_steady_real_time_factor_is_over_the_second_half() -> None:
    # 10 s simulated: a slow start (4 s wall for the first 2 s), then 4x real time
    t_ns = [int(t * 1e9) for t in (0, 1, 2, 4, 5, 6, 8, 10)]
    wall = [0.0, 2.0, 4.0, 4.5, 4.75, 5.0, 5.5, 6.0]
    assert steady_real_time_factor(t_ns, wall) == pytest.approx(4.0)  # from t = 5 s on
    assert steady_real_time_factor(t_ns[:1], wall[:1]) is None  # one pose
    assert steady_real_time_factor([0, 10], [1.0, 1.0]) is None  # no wall time between
    assert steady_real_time_factor(t_ns, wall[:-1]) is None  # not one arrival per pose
