"""The estimator's normal-driving slip from the localization filter (nd_source "filter",
exoter_core.onboard.estimation.nd_from_filter): one estimate per VO update from that update
alone, no fixed window and no fixed settling; at ExoMars' 0.1 Hz it gives what the window
cannot."""

from __future__ import annotations

import dataclasses

import pytest
from slip_estimator_synthetic import gait_state, nd_ticks

from exoter_core.config import load_project_config
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, InvalidReason
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.gait import STOP

MS = 1_000_000


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def _filter_pipeline(config, **kwargs) -> EstimatorPipeline:
    return EstimatorPipeline(config.rover, nd_source="filter", localization=localization_settings(
        config.rover, config.locomotion.steering), **kwargs)


def _run(pipeline, ticks):
    return [e for tick in ticks for e in tick.feed(pipeline)]


def test_one_estimate_per_update_from_the_first_interval_on(config) -> None:
    p = _filter_pipeline(config)
    out = _run(p, nd_ticks(0, 100, sigma=0.25))  # VO every tick, exact
    assert all(e.source == SOURCE_ND for e in out) and len(out) == 100
    first = out[0]  # the anchoring: no evidence of the slip yet
    assert not first.valid and first.reason_code is InvalidReason.SETTLING and first.routine
    valid = out[1:]
    assert all(e.valid for e in valid)  # no 2 s of settling, no window to fill
    # the first interval is pulled a little towards the prior (no slip), then the updates win
    assert valid[0].sigma == pytest.approx(0.25, abs=0.005)
    assert all(e.sigma == pytest.approx(0.25, abs=1e-3) for e in valid[5:])
    assert all(0.0 < e.sigma_std < 0.01 for e in valid)
    # a stop and back: no estimate while stopped; the first update after it settles again
    stop = [dataclasses.replace(t, gait=gait_state(STOP, None, 0.0))
            for t in nd_ticks(2_000 * MS, 5, sigma=0.25, x0=0.15, wheel0=2.28)]
    assert _run(p, stop) == []
    again = _run(p, nd_ticks(2_100 * MS, 20, sigma=0.6, x0=0.15, wheel0=2.28))
    assert again[0].reason_code is InvalidReason.SETTLING
    assert again[-1].valid and again[-1].sigma == pytest.approx(0.6, abs=1e-3)


def test_at_a_tenth_of_a_hertz_the_filter_estimates_where_the_window_cannot(config) -> None:
    ticks = nd_ticks(0, 1501, sigma=0.4)  # 30 s
    for k, tick in enumerate(ticks):
        if k % 500:  # VO every 10 s
            tick.pose = None
    window = _run(EstimatorPipeline(config.rover), ticks)
    assert not any(e.valid for e in window)  # every estimate a timeout or a gap
    assert {e.reason_code for e in window} <= {InvalidReason.VO_TIMEOUT, InvalidReason.VO_GAP,
                                               InvalidReason.SETTLING,
                                               InvalidReason.WINDOW_FILLING}
    out = _run(_filter_pipeline(config), ticks)
    valid = [e for e in out if e.valid]
    assert [e.t for e in valid] == [10.0, 20.0, 30.0]
    assert all(e.sigma == pytest.approx(0.4, abs=1e-3) for e in valid)
    # the timeout follows the odometry's own period once it has seen one: no outage
    # between two updates from the second on (before it, the floor vo_timeout_s)
    assert not any(e.reason_code is InvalidReason.VO_TIMEOUT for e in out if e.t > 10.0)
    assert any(e.reason_code is InvalidReason.VO_TIMEOUT for e in out if e.t < 10.0)


def test_filter_needs_its_settings_and_a_known_source(config) -> None:
    with pytest.raises(ValueError, match="needs the localization filter's settings"):
        EstimatorPipeline(config.rover, nd_source="filter")
    with pytest.raises(ValueError, match="nd_source = 'kalman' must be one of"):
        EstimatorPipeline(config.rover, nd_source="kalman")
