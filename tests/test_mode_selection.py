"""The BLM table lookup and the mode selector core, on synthetic estimates (no ROS)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from exoter_core.config import default_config_dir
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.selection.blm_table import BlmTableError, load_blm_table, save_blm_table
from exoter_core.onboard.selection.mode_selection import (
    DecisionCode,
    ModeEstimate,
    ModeSelector,
    SelectorSettings,
    SelectorSettingsError,
)

ND, WW, STOP = "normal_driving", "wheel_walking", "stop"

# A 3-terrain x 2-slope table: ND cheaper on terrain 1; WW cheaper on terrain 2 (flat) and
# the only mode that climbs it at 10 deg; neither mode climbs terrain 3 at 10 deg.
#            nd_slip       speed_nd      speed_ww      current_nd  current_ww
CELLS = {
    (1, 0.0): (0.10, 0.070, 0.070, 1.0, 4.0),
    (1, 10.0): (0.20, 0.060, 0.065, 1.0, 4.0),
    (2, 0.0): (0.50, 0.040, 0.060, 1.0, 1.0),
    (2, 10.0): (0.80, 0.000, 0.030, 1.0, 1.5),
    (3, 0.0): (0.70, 0.020, 0.050, 1.0, 1.0),
    (3, 10.0): (1.00, 0.000, 0.001, 1.0, 1.0),
}


def table_data() -> dict:
    keys = ("nd_slip", "speed_nd_mps", "speed_ww_mps", "current_nd_a", "current_ww_a")
    return {
        "provenance": {"protocol": {"stuck_speed_mps": 0.002}},
        "terrains": [{"id": 1}, {"id": 2}, {"id": 3}],
        "slopes_deg": [0.0, 10.0],
        "cells": [{"terrain": t, "slope_deg": s, **dict(zip(keys, v, strict=True))}
                  for (t, s), v in CELLS.items()],
    }


def write_table(tmp_path: Path, data: dict, name: str = "blm_table.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data, sort_keys=False))
    return p


@pytest.fixture
def table(tmp_path: Path):
    return load_blm_table(write_table(tmp_path, table_data()))


def nd(t: float, sigma: float, slope: float = 0.0, valid: bool = True, reason: str = "",
       sigma_std: float = math.nan, slope_std: float = math.nan,
       code: InvalidReason | None = None) -> ModeEstimate:
    """An ND estimate; an invalid one's code defaults to a fault (the VO timeout)."""
    if code is None:
        code = InvalidReason.NONE if valid else InvalidReason.VO_TIMEOUT
    return ModeEstimate(t, ND, valid, sigma, slope, reason, sigma_std, slope_std, code)


def ww(t: float, sigma: float, slope: float = 0.0) -> ModeEstimate:
    return ModeEstimate(t, WW, True, sigma, slope)


# -- the table --------------------------------------------------------------------------------
def test_lookup_at_grid_points_gives_the_cells(table):
    look = table.lookup(0.10, 0.0)
    assert look.terrain_coord == pytest.approx(0.0)
    assert look.av_nd == pytest.approx(1.0 / 0.07) and look.av_ww == pytest.approx(4.0 / 0.07)
    assert look.blm > 0  # ND better
    look = table.lookup(0.50, 0.0)
    assert look.terrain_coord == pytest.approx(1.0) and look.blm < 0
    assert look.nearest_cell == (2, 0.0)


def test_lookup_interpolates_terrain_along_the_slip_at_the_slope(table):
    # at 5 deg terrain 1 slips 0.15 and terrain 2 0.65: 0.40 is half way
    look = table.lookup(0.40, 5.0)
    assert look.terrain_coord == pytest.approx(0.5)
    speed = 0.25 * (0.070 + 0.060 + 0.040 + 0.000)
    assert look.speed_nd == pytest.approx(speed)
    assert look.av_nd == pytest.approx(1.0 / speed)
    # the same slip on flat ground is terrain 2 and beyond
    assert table.lookup(0.40, 0.0).terrain_coord == pytest.approx(0.75)


def test_lookup_saturated_slip_takes_the_most_favourable_terrain(table):
    look = table.lookup(1.0, 10.0)
    assert look.saturated and look.terrain_coord == pytest.approx(2.0)
    assert look.nd_stuck and look.ww_stuck and math.isnan(look.blm)
    flat = table.lookup(0.95, 0.0)  # above every flat slip: terrain 3 (the largest)
    assert flat.saturated and flat.terrain_coord == pytest.approx(2.0)


def test_lookup_clamps_slopes_outside_the_table(table):
    look = table.lookup(0.1, -4.0)
    assert look.slope_clamped and look.slope_deg == 0.0
    assert "clamped" in look.describe(table.terrain_ids)
    with pytest.raises(ValueError, match="finite"):
        table.lookup(math.nan, 0.0)


def test_the_project_table_loads_and_reads_the_campaign():
    table = load_blm_table(default_config_dir() / "blm_table.yaml")
    assert table.terrain_ids == (1, 2, 3, 4, 5, 6)
    hard = table.lookup(0.0, 0.0)
    assert hard.terrain_coord == pytest.approx(0.0, abs=0.05) and hard.blm > 0
    climb = table.lookup(0.999, 6.0)  # fully slipping on a 6 deg slope
    assert climb.nd_stuck and not climb.ww_stuck


@pytest.mark.parametrize("mutate, message", [
    (lambda d: d.pop("cells"), "cells"),
    (lambda d: d.update(slopes_deg=[10.0, 0.0]), "strictly ascending"),
    (lambda d: d["cells"].pop(), "misses the cells"),
    (lambda d: d["cells"][0].pop("nd_slip"), "older"),
    (lambda d: d["cells"][0].update(terrain=7), "not in 'terrains'"),
    (lambda d: d["cells"][1].update(terrain=1, slope_deg=0.0), "twice"),
    (lambda d: d["cells"][0].update(speed_nd_mps="fast"), "speed_nd_mps"),
    (lambda d: d.update(terrains="all"), "terrains"),
    (lambda d: d["provenance"]["protocol"].update(stuck_speed_mps=0.0),
     r"stuck_speed_mps' = 0.0 must be > 0"),
])
def test_a_malformed_table_names_the_problem(tmp_path, mutate, message):
    data = table_data()
    mutate(data)
    path = write_table(tmp_path, data)
    with pytest.raises(BlmTableError, match=message) as err:
        load_blm_table(path)
    assert str(path) in str(err.value)


def test_the_terrain_axis_runs_from_least_to_most_slip_whatever_the_files_order(tmp_path):
    """A campaign may run its terrains in any order (`--terrains 3 1 2`): the loader orders
    the axis by the flat normal-driving slip, and every lookup is the same."""
    data = table_data()
    data["terrains"] = data["terrains"][::-1]
    data["cells"] = data["cells"][::-1]
    ordered = load_blm_table(write_table(tmp_path, table_data(), "a.yaml"))
    shuffled = load_blm_table(write_table(tmp_path, data, "b.yaml"))
    assert shuffled.terrain_ids == ordered.terrain_ids == (1, 2, 3)
    for sigma, slope in ((0.1, 0.0), (0.35, 5.0), (0.9, 10.0)):
        assert shuffled.lookup(sigma, slope) == ordered.lookup(sigma, slope)


def test_a_saved_table_loads_as_written(tmp_path):
    data = table_data()
    saved = tmp_path / "saved.yaml"
    save_blm_table(saved, data["provenance"], data["terrains"], data["slopes_deg"],
                   data["cells"])
    assert saved.read_text().startswith("# Best-locomotion-mode table (Eq. 23)")
    a, b = load_blm_table(saved), load_blm_table(write_table(tmp_path, data))
    assert a.terrain_ids == b.terrain_ids and a.slopes_deg == b.slopes_deg
    for grid in ("nd_slip", "speed_nd", "speed_ww", "current_nd", "current_ww"):
        assert np.array_equal(getattr(a, grid), getattr(b, grid)), grid


def test_a_missing_or_unreadable_table_names_the_file(tmp_path):
    with pytest.raises(BlmTableError, match="not found.*exoter campaign modes"):
        load_blm_table(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("cells: [\n")
    with pytest.raises(BlmTableError, match="not valid YAML"):
        load_blm_table(bad)
    bad.write_text("- just a list\n")
    with pytest.raises(BlmTableError, match="mapping"):
        load_blm_table(bad)


# -- the selector -----------------------------------------------------------------------------
def active(sel: ModeSelector, t: float, mode: str) -> None:
    sel.on_active_mode(t, mode)


def test_crossing_a_boundary_with_noisy_estimates_switches_once(table):
    sel = ModeSelector(table, SelectorSettings(min_dwell_s=8.0, confirm_s=1.0))
    active(sel, 0.0, ND)
    switches = []
    for k in range(1000):  # 20 s at 50 Hz; the slip ramps from terrain 1 to terrain 2
        t = k * 0.02
        sigma = min(0.1 + 0.4 * t / 10.0, 0.5) + 0.05 * (-1) ** k  # +-0.05 chatter
        d = sel.on_estimate(nd(t, sigma))
        if d is not None and d.switched:
            switches.append(d)
            active(sel, t + 0.5, WW)  # the planner gets there
            break
    assert len(switches) == 1 and switches[0].mode == WW
    assert switches[0].code is DecisionCode.SWITCH and "terrain" in switches[0].reason
    # back and forth around the boundary in WW: no switch within the dwell time
    t0 = switches[0].t
    flips = [sel.on_estimate(ww(t0 + 1.0 + 0.5 * k, 0.30 if k % 2 else 0.1)) for k in range(12)]
    assert not any(d is not None and d.switched for d in flips)


def test_no_switch_inside_the_hysteresis_band(table):
    sel = ModeSelector(table, SelectorSettings(hysteresis=0.2, confirm_s=0.0))
    active(sel, 0.0, ND)
    # find a slip where WW is cheaper, but by less than 20 %
    for k in range(100):
        sigma = 0.1 + 0.4 * k / 100
        look = table.lookup(sigma, 0.0)
        if look.av_ww < look.av_nd < look.av_ww / 0.8:
            break
    else:
        pytest.fail("no slip inside the band")
    decisions = [sel.on_estimate(nd(0.1 * i, sigma)) for i in range(50)]
    assert all(not d.switched for d in decisions)
    assert decisions[-1].code is DecisionCode.STAY and decisions[-1].mode == ND


def test_a_switch_needs_confirmation_over_time_and_two_estimates(table):
    sel = ModeSelector(table, SelectorSettings(confirm_s=1.0))
    active(sel, 0.0, ND)
    first = sel.on_estimate(nd(0.0, 0.5))
    assert not first.switched and first.code is DecisionCode.CONFIRMING
    assert not sel.on_estimate(nd(0.5, 0.5)).switched
    assert not sel.on_estimate(nd(0.9, 0.1)).switched  # back to ND: the count starts again
    assert not sel.on_estimate(nd(1.0, 0.5)).switched
    assert not sel.on_estimate(nd(1.9, 0.5)).switched
    assert sel.on_estimate(nd(2.0, 0.5)).switched


def test_estimates_of_another_mode_or_from_before_the_mode_are_ignored(table):
    sel = ModeSelector(table, SelectorSettings(confirm_s=0.0))
    assert sel.on_estimate(nd(0.0, 0.5)) is None  # the planner has not reported its mode yet
    active(sel, 5.0, ND)
    assert sel.on_estimate(ww(6.0, 0.5)) is None
    assert sel.on_estimate(nd(4.0, 0.5)) is None  # older than the mode
    settling = nd(6.0, 0.5, valid=False, code=InvalidReason.SETTLING)
    assert settling.routine and sel.on_estimate(settling) is None
    assert sel.on_estimate(nd(6.0, 0.5)) is not None


def test_stale_wheel_walking_estimate_requests_an_accelerated_step(table):
    s = SelectorSettings(initial_mode=WW, stale_after_s=6.0, request_interval_s=4.0)
    sel = ModeSelector(table, s)
    assert sel.tick(0.0) is None  # the planner is not wheel walking yet
    active(sel, 1.0, WW)
    d = sel.tick(1.0)
    assert d is not None and d.request_step and d.code is DecisionCode.REQUEST_STEP
    assert "no step estimate yet" in d.reason  # the words say why
    assert sel.tick(3.0) is None and sel.tick(6.9) is None  # one request at a time
    again = sel.tick(7.1)  # no estimate stale_after_s after the request: asks again
    assert again.request_step and again.code is DecisionCode.REQUEST_STEP
    sel.on_estimate(ww(8.0, 0.5))  # terrain 2: WW stays
    assert sel.tick(9.0) is None and sel.tick(13.9) is None
    late = sel.tick(14.1)
    assert late.request_step and "6.1 s old" in late.reason
    # request_interval_s spaces requests even when stale_after_s is shorter
    fast = ModeSelector(table, SelectorSettings(initial_mode=WW, stale_after_s=0.5,
                                                request_interval_s=4.0))
    active(fast, 0.0, WW)
    assert fast.tick(0.0).request_step and fast.tick(1.0) is None and fast.tick(4.0).request_step


def test_a_cell_where_neither_mode_progresses_stops_the_rover(table):
    sel = ModeSelector(table, SelectorSettings(confirm_s=0.5))
    active(sel, 0.0, ND)
    d = [sel.on_estimate(nd(0.1 * k, 1.0, 10.0)) for k in range(10)]
    stop = next(x for x in d if x.switched)
    assert stop.mode == STOP and stop.code is DecisionCode.STOP
    assert sel.mode == STOP
    assert sel.on_estimate(nd(2.0, 0.1)) is None  # stays stopped


def test_no_progress_on_odometry_vetoes_the_mode_then_stops(table):
    s = SelectorSettings(progress_window_s=10.0, veto_distance_m=0.3, min_dwell_s=0.0)
    sel = ModeSelector(table, s)
    active(sel, 0.0, ND)
    out = [sel.on_pose(0.1 * k, 0.001 * k * 0.1, 0.0) for k in range(101)]  # 1 mm/s
    switch = next(d for d in out if d is not None)
    assert switch.switched and switch.mode == WW
    assert switch.code is DecisionCode.NO_PROGRESS_SWITCH
    # the table prefers ND (terrain 1), but ND is vetoed here
    active(sel, 10.5, WW)
    keep = sel.on_estimate(ww(11.0, 0.1))
    assert keep.mode == WW and not keep.switched and keep.code is DecisionCode.STAY
    assert "made no progress" in keep.reason
    out = [sel.on_pose(10.5 + 0.1 * k, 0.01, 0.0) for k in range(101)]
    stop = next(d for d in out if d is not None)
    assert stop.mode == STOP and stop.code is DecisionCode.NO_PROGRESS_STOP


def test_progress_clears_the_veto(table):
    sel = ModeSelector(table, SelectorSettings(progress_window_s=5.0, veto_distance_m=0.3,
                                               confirm_s=0.0, min_dwell_s=0.0))
    active(sel, 0.0, ND)
    vetoed = [sel.on_pose(0.1 * k, 0.0, 0.0) for k in range(51)]
    assert any(d is not None and d.mode == WW for d in vetoed)
    active(sel, 6.0, WW)
    for k in range(60):  # WW moves the rover 0.6 m
        sel.on_pose(6.0 + 0.1 * k, 0.01 * k, 0.0)
    back = [sel.on_estimate(ww(12.0 + 0.1 * k, 0.1)) for k in range(3)]
    assert any(d.switched and d.mode == ND for d in back)


@pytest.mark.parametrize("kwargs, name", [
    ({"hysteresis": 1.5}, "hysteresis"), ({"confirm_s": -1.0}, "confirm_s"),
    ({"progress_window_s": 0.0}, "progress_window_s"), ({"initial_mode": "stop"}, "initial_mode"),
    ({"min_dwell_s": math.inf}, "min_dwell_s"),
    ({"hysteresis": "high"}, "hysteresis = 'high' must be a number"),
    ({"confirm_s": True}, "confirm_s = True must be a number"),
])
def test_bad_settings_name_the_setting(kwargs, name):
    with pytest.raises(SelectorSettingsError, match=name):
        SelectorSettings(**kwargs)


def test_settings_from_a_nodes_parameters():
    """The selector's names are taken, the node's others (table_file, use_sim_time) left."""
    s = SelectorSettings.from_parameters({"hysteresis": 0.3, "confirm_s": 1, "table_file": "",
                                          "use_sim_time": True})
    assert (s.hysteresis, s.confirm_s, s.min_dwell_s) == (0.3, 1, SelectorSettings().min_dwell_s)
    with pytest.raises(SelectorSettingsError, match="stale_after_s = -1"):
        SelectorSettings.from_parameters({"stale_after_s": -1.0})


def test_unknown_active_mode_is_refused(table):
    with pytest.raises(ValueError, match="unknown active mode"):
        ModeSelector(table).on_active_mode(0.0, "crawl")


def test_progress_window():
    from exoter_core.onboard.selection.progress import ProgressWindow

    w = ProgressWindow(2.0, 0.01)  # less than 0.02 m in 2 s: no progress
    assert w.add(0.0, 0.0, 0.0) is None and w.add(1.9, 0.0, 0.0) is None
    assert w.add(2.0, 0.015, 0.0) == pytest.approx(0.015) and w.stalled(0.015)
    assert w.add(3.0, 0.05, 0.0) == pytest.approx(0.05)  # against the pose at t = 1
    assert not w.stalled(w.add(4.0, 0.08, 0.0)) and not w.stalled(None)
    w.clear()
    assert w.add(5.0, 0.0, 0.0) is None
    with pytest.raises(ValueError, match="window_s"):
        ProgressWindow(0.0, 0.01)


# -- uncertainty and faults (issue 12) -----------------------------------------------------
def test_a_fault_holds_the_mode_cancels_a_pending_switch_and_says_why(table):
    sel = ModeSelector(table, SelectorSettings(confirm_s=1.0, min_dwell_s=0.0,
                                               hold_report_interval_s=1.0))
    active(sel, 0.0, ND)
    confirming = sel.on_estimate(nd(1.0, 0.9, slope=8.0))  # WW preferred
    assert confirming.code is DecisionCode.CONFIRMING
    d = sel.on_estimate(nd(1.5, math.nan, valid=False,
                           reason="no visual odometry for 3.10 s (timeout 3.00 s)"))
    assert d is not None and not d.switched and d.mode == ND
    assert (d.code, d.estimate_code) == (DecisionCode.HOLD_INVALID, InvalidReason.VO_TIMEOUT)
    assert "WW no longer pending" in d.reason  # the words say what was dropped
    # the same reason code again within the interval, whatever its words: no new report
    assert sel.on_estimate(nd(1.6, math.nan, valid=False, reason="VO lost")) is None
    # another code is a new reason: reported at once
    frozen = sel.on_estimate(nd(1.7, math.nan, valid=False, reason="wheel encoder frozen",
                                code=InvalidReason.ENCODER_FROZEN))
    assert frozen is not None and frozen.estimate_code is InvalidReason.ENCODER_FROZEN
    assert sel.on_estimate(nd(1.8, math.nan, valid=False, reason="still frozen",
                              code=InvalidReason.ENCODER_FROZEN)) is None
    again = sel.on_estimate(nd(2.8, math.nan, valid=False,
                               reason="no visual odometry for 4.20 s (timeout 3.00 s)"))
    assert again is not None and again.code is DecisionCode.HOLD_INVALID
    # the pending switch starts over: one good estimate after the fault does not switch
    assert not sel.on_estimate(nd(3.0, 0.9, slope=8.0)).switched
    assert not sel.on_estimate(nd(3.5, 0.9, slope=8.0)).switched
    assert sel.on_estimate(nd(4.0, 0.9, slope=8.0)).switched


def test_a_too_uncertain_estimate_is_not_used(table):
    sel = ModeSelector(table, SelectorSettings(confirm_s=0.0, min_dwell_s=0.0,
                                               max_sigma_std=0.1))
    active(sel, 0.0, ND)
    d = sel.on_estimate(nd(1.0, 0.9, slope=8.0, sigma_std=0.2))
    assert d is not None and not d.switched and d.code is DecisionCode.HOLD_UNCERTAIN
    assert sel.on_estimate(nd(1.5, 0.9, slope=8.0, sigma_std=0.2)) is None  # said already
    assert sel.mode == ND


def test_a_switch_needs_the_preference_to_hold_within_the_uncertainty(table):
    """Near a boundary the same estimate switches when it is certain and does not when its
    uncertainty box reaches the other side."""
    look = table.lookup(0.9, 8.0)
    assert look.av_ww < look.av_nd * 0.8  # WW clearly preferred at the estimate itself
    certain = ModeSelector(table, SelectorSettings(confirm_s=0.0, min_dwell_s=0.0))
    unsure = ModeSelector(table, SelectorSettings(confirm_s=0.0, min_dwell_s=0.0,
                                                  max_sigma_std=0.5))
    for sel in (certain, unsure):
        active(sel, 0.0, ND)
    box = {unsure._preferred(table.lookup(0.9 + a * 0.3, 8.0 + b * 4.0))[0]
           for a in (-1, 1) for b in (-1, 1)}
    assert box != {WW}  # the box below reaches cells where WW is not preferred
    for t in (1.0, 2.0, 3.0):
        certain.on_estimate(nd(t, 0.9, slope=8.0, sigma_std=0.001))
        d = unsure.on_estimate(nd(t, 0.9, slope=8.0, sigma_std=0.3, slope_std=4.0))
        assert not d.switched and d.code is DecisionCode.NOT_CONFIDENT
    assert certain.mode == WW and unsure.mode == ND
