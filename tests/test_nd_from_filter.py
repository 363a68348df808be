"""The estimator's normal-driving slip from the localization filter (nd_source "filter",
exoter_core.onboard.estimation.nd_from_filter): one estimate per VO update from that update
alone, no fixed window and no fixed settling; at ExoMars' 0.1 Hz it gives what the window
cannot."""

from __future__ import annotations

import dataclasses
import math

import pytest
from estimator_drives import drive_nd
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


# -- faults: the estimator marks its estimates, the selector holds and says why ------------
def _drive_faults(config, faults, duration=16.0):
    from exoter_core.sensors.profile import load_sensor_profile

    return drive_nd(config, load_sensor_profile(config.config_dir, "realistic"),
                    duration=duration, faults=faults, pipeline_of=_filter_pipeline)


@pytest.mark.parametrize(("fault", "window", "code"), [
    (("vo_outage", 6.0, 6.0), (9.5, 12.0), InvalidReason.VO_TIMEOUT),
    (("encoder_freeze", 6.0, math.inf, "fl_wheel_joint"), (7.0, 16.0),
     InvalidReason.ENCODER_FROZEN),
    (("current_dropout", 6.0, 3.0, "mr_wheel_joint"), (6.0, 9.0), InvalidReason.JOINT_STATES),
], ids=["vo_outage", "encoder_freeze", "current_dropout"])
def test_a_fault_marks_the_filters_estimates_and_holds_the_selector(config, fault, window,
                                                                    code) -> None:
    from exoter_core.onboard.selection.mode_selection import DecisionCode
    from exoter_core.sensors.faults import SensorFault

    estimates, decisions = _drive_faults(config, (SensorFault(*fault),))
    assert any(e.valid for e in estimates if e.t < fault[1])  # valid before the fault
    during = [e for e in estimates if window[0] <= e.t < window[1]]
    assert during and {e.reason_code for e in during} == {code}
    assert any(d.code is DecisionCode.HOLD_INVALID and d.estimate_code is code
               for d in decisions)
    assert not any(d.switched for d in decisions)
    if math.isfinite(fault[2]):  # a fault that ends: valid estimates again
        assert any(e.valid for e in estimates if e.t >= window[1] + 1.0)


def test_an_accelerometer_bias_step_is_flagged_then_corrected(config) -> None:
    from exoter_core.onboard.selection.mode_selection import DecisionCode
    from exoter_core.sensors.faults import SensorFault

    fault = SensorFault("imu_bias_step", 8.0, math.inf, accel_bias=(0.6, 0.0, 0.0))
    estimates, decisions = _drive_faults(config, (fault,), duration=20.0)
    flagged = [e for e in estimates if 8.0 <= e.t <= 10.0 and not e.valid]
    assert flagged and {e.reason_code for e in flagged} == {InvalidReason.IMU_SUSPECT}
    assert any(d.code is DecisionCode.HOLD_INVALID
               and d.estimate_code is InvalidReason.IMU_SUSPECT for d in decisions)
    late = [e for e in estimates if e.t >= 14.0 and e.valid]
    assert late and all("slope corrected" in e.note for e in late)
