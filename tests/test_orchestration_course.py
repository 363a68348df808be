"""`exoter run` over DDS with stop conditions, charge figures and baselines: a run that ends
at the end of a tiny course, one that ends stuck, baselines in their own subfolders, and the
mode selector in the graph. Each run leases its own ROS_DOMAIN_ID; DDS stays on loopback."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
import yaml

from exoter_bringup.orchestration import load_scenario, run_scenario
from exoter_core.protocols import STUCK_SPEED_MPS

pytestmark = pytest.mark.graph

# start_x_m -1.0 and one 1.5 m segment: the course ends at x = 0.5 m (the first segment must
# reach x >= 0.4 m), some 7 s of normal driving at 0.08 m/s on hard flat ground
TINY_COURSE = {"name": "tiny", "start_x_m": -1.0,
               "segments": [{"length_m": 1.5, "terrain": 1, "slope_deg": 0.0}]}
COURSE_END_X = 0.5


def _write_scenario(tmp_path: Path, data: dict[str, Any], name: str = "scenario") -> Path:
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump({"name": name, **data}, sort_keys=False))
    return path


def _course(tmp_path: Path) -> Path:
    path = tmp_path / "tiny_course.yaml"
    path.write_text(yaml.safe_dump(TINY_COURSE, sort_keys=False))
    return path


def test_run_ends_at_the_end_of_the_course(tmp_path: Path) -> None:
    path = _write_scenario(tmp_path, {
        "duration_s": 20.0, "record": False,
        "nodes": {"exoter_sim_node": {"course": str(_course(tmp_path))}, "exoter_planner": {}},
        "stop_when": {"course_end": True, "no_progress_s": 5.0},
    })
    result = run_scenario(load_scenario(path), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok and summary["ok"] is True, summary["error"]
    assert summary["ended_by"] == "course_end" and summary["completed"] is True
    assert summary["scenario"]["stop_when"]["course_end_x_m"] == pytest.approx(COURSE_END_X)
    # the run ends at the first pose beyond the end: well before duration_s
    assert summary["final_pose"]["x"] >= COURSE_END_X
    assert result.poses[-2].position[0] < COURSE_END_X
    assert 4.0 < summary["duration_s"] < 15.0
    assert summary["duration_s"] == pytest.approx(result.final_pose.t_ns * 1e-9)
    assert summary["charge_as"] > 0 and math.isfinite(summary["as_per_m"])
    assert summary["as_per_m"] == pytest.approx(summary["charge_as"] / summary["distance_m"],
                                                rel=1e-4)
    # the samples for plots stop at the end of the run too
    assert result.currents and result.currents[-1].t_ns <= result.final_pose.t_ns
    assert result.currents[0].t_ns == pytest.approx(0, abs=50_000_000)
    assert all(c.current_a >= 0 for c in result.currents)
    charges = [c.charge_as for c in result.currents]
    assert charges == sorted(charges)
    assert result.mode_timeline == [(0.0, "normal_driving")]
    assert summary["exit_codes"] == {"exoter_planner": 0, "exoter_sim_node": 0}


def test_run_ends_when_the_rover_makes_no_progress(tmp_path: Path) -> None:
    path = _write_scenario(tmp_path, {
        "duration_s": 20.0, "record": False,
        "nodes": {"exoter_sim_node": {"terrain": 1}, "exoter_planner": {}},
        "events": [{"at_s": 0.0, "speed_mps": 0.0}],
        "stop_when": {"no_progress_s": 2.0},
    })
    result = run_scenario(load_scenario(path), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok, summary["error"]
    assert summary["ended_by"] == "no_progress"
    assert summary["completed"] is None  # no course_end asked
    assert summary["duration_s"] == pytest.approx(2.0, abs=0.05)  # the first check
    assert summary["distance_m"] < STUCK_SPEED_MPS * 2.0
    assert summary["charge_as"] is not None and summary["charge_as"] >= 0.0


def test_baselines_run_in_their_own_folders(tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    """The runner's baseline loop on a scenario without the selector (the validation asks for
    one; the runner does not need it): the same run in wheel walking, in baseline_<mode>/."""
    path = _write_scenario(tmp_path, {
        "duration_s": 2.0, "record": False,
        "nodes": {"exoter_sim_node": {"terrain": 1}, "exoter_planner": {}},
    }, name="short")
    scenario = replace(load_scenario(path), baselines=("wheel_walking",))
    out = tmp_path / "run"
    result = run_scenario(scenario, out, log=print)
    assert result.ok, result.error
    base = result.baselines["wheel_walking"]
    assert base.ok, base.error
    assert base.out_dir == out / "baseline_wheel_walking"
    assert base.scenario.baseline_of == "wheel_walking"
    # the planner reports normal driving until its first step enters the gait, at t = 0
    assert base.mode_timeline == [(0.0, "wheel_walking")]
    assert base.nodes["exoter_planner"].params["initial_mode"] == "wheel_walking"
    assert (base.out_dir / "logs" / "exoter_sim_node.log").is_file()
    summary = json.loads((out / "summary.json").read_text())
    entry = summary["baselines"]["wheel_walking"]
    assert entry["summary"] == "baseline_wheel_walking/summary.json"
    assert entry["ok"] is True and entry["ended_by"] == "duration"
    assert entry["completed"] is None
    assert entry["duration_s"] == pytest.approx(2.0)
    assert entry["charge_as"] > 0
    base_summary = json.loads((out / entry["summary"]).read_text())
    assert base_summary["scenario"]["name"] == "short-baseline_wheel_walking"
    assert [s["to"] for s in base_summary["mode_switches"]] == ["wheel_walking"]
    assert base_summary["mode_switches"][0]["t_s"] == 0.0
    assert base_summary["charge_as"] == entry["charge_as"]
    assert summary["distance_m"] > 0.05 and entry["distance_m"] > 0.05
    assert entry["distance_m"] == base_summary["distance_m"]
    assert "[baseline wheel_walking]" in capsys.readouterr().out


def test_selector_in_the_graph_with_a_baseline(tmp_path: Path) -> None:
    """The whole chain: the selector's decisions and the estimator's estimates reach the
    result, then the normal-driving baseline runs without the selector."""
    path = _write_scenario(tmp_path, {
        "duration_s": 3.5, "record": False,
        "nodes": {"exoter_sim_node": {"course": str(_course(tmp_path))}, "exoter_planner": {},
                  "exoter_slip_estimator": {}, "exoter_mode_selector": {}},
        "stop_when": {"course_end": True},
        "baselines": ["normal_driving"],
    }, name="adaptive")
    result = run_scenario(load_scenario(path), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok, summary["error"]
    assert summary["ended_by"] == "duration" and summary["completed"] is False
    assert summary["exit_codes"]["exoter_mode_selector"] == 0
    # estimates from t = 0 (invalid while settling), the selector's decisions on valid ones
    assert result.estimates and result.estimates[-1].estimate.valid
    assert result.decisions, "no /exoter_mode_selector/decision reached the observer"
    assert all(d.decision.mode == "normal_driving" for d in result.decisions)
    assert all(d.t_ns <= result.final_pose.t_ns for d in result.decisions + result.estimates)
    assert result.selector_switches == [] and summary["mode_switches"] == []
    base = result.baselines["normal_driving"]
    assert base.ok and base.completed is False and base.decisions == []
    assert base.estimates  # the estimator stays in the baseline
    entry = summary["baselines"]["normal_driving"]
    assert entry["ok"] is True and entry["ended_by"] == "duration"
    base_summary = json.loads((base.out_dir / "summary.json").read_text())
    assert "exoter_mode_selector" not in base_summary["exit_codes"]
    assert base_summary["nodes"]["exoter_planner"]["params"]["initial_mode"] == "normal_driving"
    # the same run without the selector: the same figures, near enough
    assert entry["distance_m"] == pytest.approx(summary["distance_m"], rel=0.05)
