"""The closed loop over DDS: sim, planner, estimator and mode selector as their own processes
on a two-segment course (hard flat ground, then loose soil at 6 deg, where the BLM table says
normal driving stalls and wheel walking climbs). The mode must switch exactly once."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from exoter_bringup.orchestration import load_scenario, run_scenario
from exoter_cli.demo_report import write_traverse_figures

pytestmark = pytest.mark.graph

TWO_SEGMENTS = {"name": "hard_then_loose_slope", "start_x_m": -1.0,
                "segments": [{"length_m": 1.5, "terrain": 1, "slope_deg": 0.0},
                             {"length_m": 3.0, "terrain": 5, "slope_deg": 6.0}]}
SLOPE_START_X = 0.5


def test_the_selector_switches_once_to_wheel_walking_on_the_loose_slope(tmp_path: Path):
    course = tmp_path / "two_segments.yaml"
    course.write_text(yaml.safe_dump(TWO_SEGMENTS, sort_keys=False))
    scenario = tmp_path / "closed_loop.yaml"
    scenario.write_text(yaml.safe_dump({
        "name": "closed_loop", "duration_s": 24.0, "record": False,
        "nodes": {"exoter_sim_node": {"course": str(course)},
                  "exoter_planner": {"accelerated_step_factor": 1.0},
                  "exoter_slip_estimator": {}, "exoter_mode_selector": {}},
    }, sort_keys=False))
    result = run_scenario(load_scenario(scenario), tmp_path / "run")
    summary = json.loads(result.summary_path.read_text())
    assert result.ok, summary["error"]
    (switch,) = summary["mode_switches"]  # exactly one, by the planner
    assert (switch["from"], switch["to"]) == ("normal_driving", "wheel_walking")
    assert switch["x_m"] > SLOPE_START_X  # on the slope, not before
    assert "terrain 5" in switch["reason"] or "terrains 4 and 5" in switch["reason"]
    assert [s.mode for s in result.selector_switches] == ["wheel_walking"]
    # in wheel walking the selector asked for accelerated steps and got estimates from them
    assert any(d.decision.request_step for d in result.decisions)
    assert result.final_pose.position[0] > switch["x_m"] + 0.1  # and the rover climbs on
    figures = write_traverse_figures(result)
    assert [p.name for p in figures] == ["traverse_path_modes.png", "traverse_slip.png",
                                         "traverse_current.png"]
    assert all(p.stat().st_size > 10_000 for p in figures)
