"""The localizer (exoter_core.onboard.localization.localizer): the filter fed per tick, with
visual odometry queued at its delivery. What the planner steers on before its own update of a
tick (``pose_ahead``) is the heading the filter gives that tick, to the last bit, in both modes;
an update applied one tick later gives the same state; bad updates are not queued."""

from __future__ import annotations

import math

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.onboard.estimation.estimator_inputs import (
    WHEEL_JOINTS,
    GaitSample,
    TickInput,
    joint_sample,
)
from exoter_core.onboard.localization.localizer import Localizer
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.sensors.readings import VoSample

DT = 0.02
R = 0.07


@pytest.fixture(scope="module")
def make():
    config = load_project_config()
    settings = localization_settings(config.rover, config.locomotion.steering)
    return lambda: Localizer(settings, config.rover.wheel_radius)


def _ticks(n: int, switch_at: int | None = None, seed: int = 3):
    """Synthetic ticks and VO updates (a curve, 20 % slip; VO at 1 Hz, 0.3 s late)."""
    rng = np.random.default_rng(seed)
    wheel = 0.0
    x = y = psi = 0.0
    out = []
    for i in range(n):
        t = round(i * DT, 9)
        mode = WHEEL_WALKING if switch_at is not None and i >= switch_at else NORMAL_DRIVING
        rate = 0.03 * math.sin(0.2 * t) + rng.normal(0.0, 1e-4)
        if i:
            wheel += 0.08 * DT / R
            d = 0.8 * 0.08 * DT
            x, y, psi = x + d * math.cos(psi), y + d * math.sin(psi), psi + rate * DT
        names = list(WHEEL_JOINTS)
        tick = TickInput(t, GaitSample(mode, 0.06, None),
                         joint_sample(names, [wheel] * len(names), [0.1] * len(names)),
                         (0.0, 0.0, 9.81), (0.0, 0.0, rate), 1e-6, 1e-8)
        vo = []
        if i % 50 == 0:
            capture = round(t - 0.3, 9)
            if capture > 0:
                cov = (1e-6 * t, 0, 0, 0, 1e-6 * t, 0, 0, 0, 1e-6 * t)
                vo.append(VoSample(capture, t, x - 0.0024, y, 0.0, psi, cov))
        out.append((tick, vo))
    return out


@pytest.mark.parametrize("switch_at", [None, 300], ids=["nd", "nd_then_ww"])
def test_the_heading_ahead_is_the_ticks_heading_to_the_last_bit(make, switch_at):
    loc = make()
    compared = 0
    for i, (tick, vo) in enumerate(_ticks(600, switch_at)):
        for sample in vo:
            loc.add_vo(sample)
        ahead = loc.pose_ahead(tick.t, tick.joints.positions, tick.specific_force,
                               tick.angular_velocity)
        loc.tick(tick)
        state = loc.state()
        assert state is not None
        if ahead is None:
            continue
        assert ahead.yaw == state.yaw, tick.t
        if i != switch_at:  # the position too, but where the mode changes (k is reset)
            assert (ahead.x, ahead.y) == (state.x, state.y), tick.t
        compared += 1
    assert compared == 599
    assert loc.anchored and loc.filter.rejected == 0


def test_an_update_applied_a_tick_late_gives_the_same_state(make):
    timely, late = make(), make()
    held: list[VoSample] = []
    for tick, vo in _ticks(400):
        for sample in vo:
            timely.add_vo(sample)
        timely.tick(tick)
        for sample in held:
            late.add_vo(sample)
        late.tick(tick)
        held = vo
        a, b = timely.state(), late.state()
        if not vo:
            assert (a.x, a.y, a.yaw, a.covariance) == (b.x, b.y, b.yaw, b.covariance), tick.t


def test_a_non_finite_update_is_not_queued(make):
    loc = make()
    bad = VoSample(0.0, 0.0, math.nan, 0.0, 0.0, 0.0)
    assert loc.add_vo(bad) is False
    assert loc.pose_ahead(0.0, {}, None, None) is None  # before the first tick


def test_without_smooth_lagged_data_a_late_update_is_not_used(make):
    loc = make()
    loc.smooth_lagged_data = False
    used = []
    for tick, vo in _ticks(200):
        for sample in vo:
            loc.add_vo(sample)
        used += loc.tick(tick)
    assert used and not any(ok for _s, ok in used)
    assert not loc.anchored
