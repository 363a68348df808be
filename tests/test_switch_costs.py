"""Measured switch costs: the definition, the table and its loader."""

from __future__ import annotations

import math

import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.switch_campaign import (
    WINDOW_S,
    SwitchTask,
    WindowFigures,
    switch_costs,
    switch_tasks,
)
from exoter_core.onboard.selection.switch_costs import (
    SwitchCost,
    SwitchCostsError,
    SwitchCostTable,
    load_switch_costs,
    save_switch_costs,
)

ND, WW = "normal_driving", "wheel_walking"


def _w(terrain, a, b, rep, charge, advance, transition=1.0):
    return WindowFigures(SwitchTask(terrain, a, b, rep), charge, advance, transition)


def test_a_switch_costs_what_the_window_spends_beyond_the_target_modes_steady_cost():
    figures = [
        _w(4, "", WW, 0, 30.0, 0.5),  # WW alone: 60 A s/m, 0.05 m/s over the window
        _w(4, "", ND, 0, 8.0, 0.4),  # ND alone: 20 A s/m
        _w(4, ND, WW, 0, 33.0, 0.45, 0.7),
        _w(4, WW, ND, 0, 10.0, 0.42, 1.0),
    ]
    costs = {(c.from_mode, c.to_mode): c for c in switch_costs(figures)}
    c = costs[ND, WW]
    assert c.charge_as == pytest.approx(33.0 - 60.0 * 0.45)
    assert c.time_s == pytest.approx(WINDOW_S - 0.45 / 0.05)
    assert c.transition_s == pytest.approx(0.7)
    assert costs[WW, ND].charge_as == pytest.approx(10.0 - 20.0 * 0.42)


def test_the_campaign_pairs_each_switch_with_the_target_modes_run_of_its_seed():
    tasks = switch_tasks([2, 5], reps=2)
    assert len(tasks) == 2 * 2 * 4
    for t in tasks:
        if t.from_mode:
            assert SwitchTask(t.terrain, "", t.to_mode, t.rep) in tasks


def test_between_terrains_the_charge_is_interpolated_along_the_tables_axis():
    costs = tuple(SwitchCost(t, a, b, charge, 0.0, 1.0, 3)
                  for t, charge in ((1, 1.0), (2, 3.0))
                  for a, b in ((ND, WW), (WW, ND)))
    table = SwitchCostTable(costs)
    assert table.charge_at((1, 2), 0.5, ND, WW) == pytest.approx(2.0)
    assert table.charge_at((1, 2), 1.0, WW, ND) == pytest.approx(3.0)
    assert table.charge_at((1, 2), 7.0, WW, ND) == pytest.approx(3.0)  # clamped


def test_the_shipped_table_loads_and_covers_every_terrain_both_ways():
    config = load_project_config()
    table = load_switch_costs(config.config_dir / "switch_costs.yaml")
    assert table.terrains == sorted(config.terrains)
    for t in table.terrains:
        for a, b in ((ND, WW), (WW, ND)):
            c = table.cost(t, a, b)
            assert math.isfinite(c.charge_as) and c.transition_s > 0.0 and c.reps == 3


def test_save_then_load_round_trips(tmp_path):
    costs = [SwitchCost(1, a, b, 1.5, -0.1, 0.7, 3) for a, b in ((ND, WW), (WW, ND))]
    save_switch_costs(tmp_path / "s.yaml", {"command": "test"}, costs)
    assert load_switch_costs(tmp_path / "s.yaml").costs == tuple(costs)


@pytest.mark.parametrize(("text", "message"), [
    ("costs: []\n", "non-empty"),
    ("costs:\n  - {terrain: 1, from: normal_driving, to: stop, charge_as: 1, time_s: 0, "
     "transition_s: 1, reps: 1}\n", "switches"),
    ("costs:\n  - {terrain: 1, from: normal_driving, to: wheel_walking, charge_as: 1, "
     "time_s: 0, transition_s: 1, reps: 1}\n", "no switch cost for terrain 1"),
    ("costs:\n  - {terrain: 1, from: normal_driving, to: wheel_walking, charge_as: x, "
     "time_s: 0, transition_s: 1, reps: 1}\n", "charge_as"),
])
def test_a_malformed_table_names_the_problem(tmp_path, text, message):
    p = tmp_path / "s.yaml"
    p.write_text(text)
    with pytest.raises(SwitchCostsError, match=message):
        load_switch_costs(p)


def test_a_missing_table_names_the_file_and_the_command(tmp_path):
    with pytest.raises(SwitchCostsError, match="exoter campaign switches"):
        load_switch_costs(tmp_path / "none.yaml")


def test_a_measured_switch_on_firm_ground(tmp_path):
    """One switch ND -> WW on terrain 1 against WW alone: the transition to the first full
    step takes under 2 s and the switch's charge is small beside WW's 36 A s/m."""
    from exoter_core.evaluation.switch_campaign import run_switch_task

    config = load_project_config()
    ref = run_switch_task(config, SwitchTask(1, "", WW, 0))
    sw = run_switch_task(config, SwitchTask(1, ND, WW, 0))
    assert ref.transition_s == 0.0 and 0.0 < sw.transition_s < 2.0
    (cost,) = [c for c in switch_costs([ref, sw]) if c.from_mode == ND]
    assert abs(cost.charge_as) < 5.0 and abs(cost.time_s) < 2.0


@pytest.mark.parametrize(("args", "message"), [
    (["--terrains", "9"], "unknown terrain id 9"),
    (["--reps", "0"], "--reps"),
    (["--write", "--terrains", "1"], "partial protocol"),
    (["--scheduler", "tcp://127.0.0.1:9"], "cannot reach the Dask scheduler"),
])
def test_the_campaigns_bad_input_is_one_error_before_any_run(tmp_path, args, message):
    import subprocess
    import sys

    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "switches",
                          "--out", str(tmp_path / "o"), *args], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2, res.stdout + res.stderr
    assert message in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o").exists()
