"""The plan baseline (a DP over the course, switch points) and the selector's
expected-saving rule, on a synthetic table and synthetic switch costs (no simulation)."""

from __future__ import annotations

import math

import pytest
from test_mode_selection import ND, WW, active, nd, table_data, write_table

from exoter_core.evaluation.plan_baseline import PlanSelector, make_plan
from exoter_core.onboard.selection.blm_table import load_blm_table
from exoter_core.onboard.selection.mode_selection import (
    EXPECTED_SAVING,
    PAPER_EQ23,
    DecisionCode,
    ModeSelector,
    SelectorSettings,
    SelectorSettingsError,
)
from exoter_core.onboard.selection.switch_costs import SwitchCost, SwitchCostTable
from exoter_core.world.course import Course, CourseSegment


def costs(charge: float = 2.0, transition: float = 1.0) -> SwitchCostTable:
    return SwitchCostTable(tuple(SwitchCost(t, a, b, charge, 0.0, transition, 3)
                                 for t in (1, 2, 3) for a, b in ((ND, WW), (WW, ND))))


@pytest.fixture
def table(tmp_path):
    return load_blm_table(write_table(tmp_path, table_data()))


def course(*segs: tuple[float, int, float]) -> Course:
    return Course("c", -0.5, tuple(CourseSegment(length, t, s) for length, t, s in segs))


# the synthetic table (test_mode_selection.CELLS): terrain 1 flat ND 14.3, WW 57.1 A s/m;
# terrain 2 flat ND 25.0, WW 16.7; terrain 2 at 10 deg ND stuck, WW 50.0
def test_the_plan_takes_the_cheaper_mode_per_segment_when_switches_pay(table):
    plan = make_plan(course((1.5, 1, 0.0), (2.0, 2, 0.0), (1.0, 1, 0.0)), table, costs(0.5))
    assert plan.modes == (ND, WW, ND) and plan.stalls == 0
    # ND 14.3 A s/m x 1.0 m + 0.5 + WW 16.7 x 2.0 + 0.5 + ND 14.3 x 1.0
    assert plan.expected_charge_as == pytest.approx(1.0 / 0.07 * 2 + 0.5 * 2 + 2.0 / 0.06,
                                                    rel=1e-9)


def test_a_short_patch_is_not_worth_two_switches(table):
    # 0.3 m of terrain 2 saves (25 - 16.7) x 0.3 = 2.5 A s in WW: less than two 2 A s switches
    plan = make_plan(course((1.5, 1, 0.0), (0.3, 2, 0.0), (1.0, 1, 0.0)), table, costs(2.0))
    assert plan.modes == (ND, ND, ND) and not plan.switches


def test_where_a_mode_stalls_the_plan_never_drives_it_there(table):
    c = course((1.5, 1, 0.0), (0.5, 2, 10.0), (1.0, 1, 0.0))
    assert make_plan(c, table, costs(5.0)).modes == (ND, WW, ND)
    # switches dearer than WW on terrain 1: WW all the way (139 A s against 153), never ND
    plan = make_plan(c, table, costs(50.0))
    assert plan.modes == (WW, WW, WW) and plan.stalls == 0


def test_switch_points_lead_the_boundary_by_the_transition_distance(table):
    c = course((1.5, 1, 0.0), (2.0, 2, 0.0), (1.0, 1, 0.0))
    plan = make_plan(c, table, costs(0.5, transition=2.0))
    to_ww, to_nd = plan.switches
    assert to_ww.to_mode == WW and to_ww.at_m == pytest.approx(1.0 - 2.0 * 0.070)  # ND speed
    assert to_nd.to_mode == ND and to_nd.at_m == pytest.approx(3.0 - 2.0 * 0.060)  # WW speed
    sel = PlanSelector(plan)
    assert sel.mode == ND
    assert sel.update(0.0, 0.5, ND) is None
    d = sel.update(10.0, 0.9, ND)
    assert d is not None and d.switched and d.mode == WW and d.code is DecisionCode.PLANNED
    assert "boundary at 1.00" in d.reason
    assert sel.update(11.0, 0.95, WW) is None
    assert sel.update(50.0, 2.95, WW).mode == ND


def saving_selector(table, horizon=1.0, charge=2.0) -> ModeSelector:
    sel = ModeSelector(table, SelectorSettings(rule=EXPECTED_SAVING, horizon_m=horizon,
                                               confirm_s=0.0, min_dwell_s=0.0),
                       costs(charge))
    active(sel, 0.0, ND)
    return sel


def _slip_where_ww_saves(table, low: float, high: float) -> float:
    for k in range(400):
        sigma = 0.1 + 0.4 * k / 400
        look = table.lookup(sigma, 0.0)
        if low < look.av_nd - look.av_ww < high:
            return sigma
    pytest.fail("no such slip")


def test_expected_saving_switches_only_when_the_saving_over_the_horizon_pays(table):
    sigma = _slip_where_ww_saves(table, 3.0, 5.0)  # WW cheaper by 3-5 A s/m
    small = saving_selector(table, horizon=0.5, charge=2.5)  # saves < 2.5 A s: stays
    assert not any(d.switched for d in (small.on_estimate(nd(0.1 * i, sigma))
                                        for i in range(10)))
    last = small.on_estimate(nd(1.1, sigma))
    assert last.code is DecisionCode.STAY and "not the switch's 2.5 A s" in last.reason
    big = saving_selector(table, horizon=2.0, charge=2.5)  # saves > 6 A s: switches
    switched = [d for d in (big.on_estimate(nd(0.1 * i, sigma)) for i in range(10))
                if d is not None and d.switched]
    assert switched and switched[0].mode == WW and switched[0].code is DecisionCode.SWITCH
    assert "more than the switch's" in switched[0].reason


def test_a_negative_switch_charge_is_no_reason_to_switch(table):
    """Measured switch charges can be negative (the transition driven cheaper than the
    target's steady gait): they count as 0, so a dearer mode is never chosen for them."""
    sigma = _slip_where_ww_saves(table, -1.0, -0.2)  # WW dearer by 0.2-1 A s/m
    sel = saving_selector(table, horizon=1.0, charge=-5.0)
    ds = [sel.on_estimate(nd(0.1 * i, sigma)) for i in range(10)]
    assert not any(d is not None and d.switched for d in ds)
    plan = make_plan(course((1.5, 1, 0.0), (1.0, 1, 6.0), (1.0, 1, 0.0)), table,
                     costs(-5.0))
    assert plan.modes == (ND, ND, ND)  # no switch pair that "pays" 10 A s


def test_the_paper_rule_is_kept_and_needs_no_switch_costs(table):
    sel = ModeSelector(table, SelectorSettings(rule=PAPER_EQ23))
    assert sel.settings.rule == PAPER_EQ23
    with pytest.raises(SelectorSettingsError, match="needs the measured switch costs"):
        ModeSelector(table, SelectorSettings(rule=EXPECTED_SAVING))
    with pytest.raises(SelectorSettingsError, match="rule"):
        SelectorSettings(rule="greedy")
    with pytest.raises(SelectorSettingsError, match="horizon_m"):
        SelectorSettings(horizon_m=0.0)


def test_switch_costs_must_cover_the_tables_terrains(table):
    partial = SwitchCostTable(tuple(c for c in costs().costs if c.terrain != 3))
    with pytest.raises(SelectorSettingsError, match=r"terrains \[3\]"):
        ModeSelector(table, SelectorSettings(rule=EXPECTED_SAVING), partial)


def test_a_stalled_mode_is_left_whatever_the_switch_costs(table):
    sel = saving_selector(table, horizon=0.01, charge=1e6)
    look = table.lookup(0.8, 10.0)
    assert math.isinf(look.av_nd)
    ds = [sel.on_estimate(nd(0.1 * i, 0.8, 10.0)) for i in range(5)]
    assert any(d is not None and d.switched and d.mode == WW for d in ds)
