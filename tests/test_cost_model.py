"""One cost model (exoter_core.cost) from the campaign's runs to the table's lookups."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.cost import charge_per_metre, cost_per_metre, mean_current
from exoter_core.evaluation.mode_campaign import ModeTask, blm_table, mode_result
from exoter_core.onboard.selection.blm_table import load_blm_table

ROOT = Path(__file__).resolve().parents[1]


def test_a_runs_current_is_its_charge_over_the_speeds_window():
    t = np.linspace(0.0, 10.0, 501)
    position = np.stack([0.05 * t, np.zeros_like(t)], axis=1)
    # a current that peaks between the 20 ms samples: charge grows in steps
    charge = np.floor(t * 2.0) * 1.5
    r = mode_result(ModeTask(1, 0.0, "wheel_walking", 0, 10.0), t, position, charge)
    assert r.current_a == pytest.approx(charge[-1] / 10.0)
    assert r.speed_mps == pytest.approx(0.05)
    assert r.as_per_m == pytest.approx(cost_per_metre(r.current_a, r.speed_mps, 0.002))
    assert r.as_per_m == pytest.approx(charge_per_metre(r.charge_as, r.distance_m))


def test_no_progress_costs_infinity():
    assert math.isinf(cost_per_metre(1.0, 0.001, 0.002))
    assert math.isinf(charge_per_metre(5.0, 0.0))
    with pytest.raises(ValueError, match="positive window"):
        mean_current(1.0, 0.0)


def test_the_shipped_tables_lookup_at_every_grid_node_is_the_campaigns_cell():
    """The selector, the oracle and the plan price a mode with the table's lookups; at each
    grid node that is the campaign's AV of the cell, for both modes (inf: stuck)."""
    config = load_project_config()
    table = load_blm_table(config.config_dir / "blm_table.yaml")
    with open(ROOT / "docs" / "campaigns" / "modes" / "blm.csv") as f:
        cells = list(csv.DictReader(f))
    assert len(cells) == 30
    for c in cells:
        look = table.cell(int(c["terrain"]), float(c["slope_deg"]))
        for mode, av in (("nd", look.av_nd), ("ww", look.av_ww)):
            shipped = float(c[f"av_{mode}"])
            if math.isinf(shipped):
                assert math.isinf(av), (c, mode)
            else:
                assert av == pytest.approx(shipped, rel=1e-5), (c, mode)  # CSV: 6 decimals
        # and the lookup by the estimated slip at that node, away from saturation
        if not look.saturated and float(c["nd_slip"]) < 0.8:
            by_slip = table.lookup(float(c["nd_slip"]), float(c["slope_deg"]))
            if by_slip.nearest_cell == (int(c["terrain"]), float(c["slope_deg"])) and abs(
                    by_slip.terrain_coord - round(by_slip.terrain_coord)) < 1e-9:
                assert by_slip.av_ww == pytest.approx(look.av_ww, rel=1e-9)


def test_the_campaigns_cells_are_current_over_speed_of_its_runs():
    with open(ROOT / "docs" / "campaigns" / "modes" / "modes.csv") as f:
        runs = list(csv.DictReader(f))
    with open(ROOT / "docs" / "campaigns" / "modes" / "blm.csv") as f:
        cells = {(int(c["terrain"]), float(c["slope_deg"])): c for c in csv.DictReader(f)}
    for r in runs:  # every run's current is its charge over its 17 s
        assert float(r["current_a"]) == pytest.approx(float(r["charge_as"]) / 17.0, abs=2e-6)
    for (terrain, slope), c in cells.items():
        for mode, key in (("normal_driving", "nd"), ("wheel_walking", "ww")):
            mine = [r for r in runs if (int(r["terrain"]), float(r["slope_deg"]), r["mode"])
                    == (terrain, slope, mode)]
            current = np.mean([float(r["current_a"]) for r in mine])
            speed = np.mean([float(r["speed_mps"]) for r in mine])
            expected = cost_per_metre(current, speed, 0.002)
            shipped = float(c[f"av_{key}"])
            assert (math.isinf(expected) and math.isinf(shipped)) or shipped == pytest.approx(
                expected, rel=1e-3)  # the CSV rounds speeds to 1e-6 m/s


def test_blm_cells_use_the_same_quotient_as_the_lookup():
    from exoter_core.evaluation.mode_campaign import ModeResult

    runs = [ModeResult(3, 0.0, m, k, v, i, i * 17.0, v * 17.0, i / v, False)
            for m, v, i in (("normal_driving", 0.06, 0.4), ("wheel_walking", 0.07, 2.9))
            for k in range(2)]
    (cell,) = blm_table(runs)
    assert cell.av_nd == pytest.approx(0.4 / 0.06) and cell.av_ww == pytest.approx(2.9 / 0.07)
