"""Slip estimator core: ND estimates (Eqs. 1, 2/6, IMU slope), step estimates (Eqs. 18-22),
and no estimate (with a reason) rather than a wrong one on faulty input."""

from __future__ import annotations

import math

import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.runs import run_planned
from exoter_core.geometry import Pose2D
from exoter_core.onboard.estimation.estimator_inputs import (
    GaitSample,
    TickInput,
    joint_sample,
    tick_input,
)
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, InvalidReason
from exoter_core.onboard.estimation.slip_estimation import (
    AcceleratedStepTracker,
    StepSnapshot,
    estimate_step,
    slope_from_specific_force,
    turning_radius_eq21,
)
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import StepRecord
from exoter_core.sensors.profile import IDEAL, load_sensor_profile
from exoter_core.sensors.readings import VoSample


@pytest.fixture(scope="module")
def config():
    return load_project_config()


@pytest.fixture(scope="module")
def ideal(config):
    return load_sensor_profile(config.config_dir, IDEAL)


def _nd_estimates(config, run, drop_odometry_after: float | None = None,
                  **pipeline_settings) -> list:
    """The pipeline's ND estimates over a planned run with sensor readings."""
    pipeline = EstimatorPipeline(config.rover, **pipeline_settings)
    out = []
    for readings, planned in zip(run.readings, run.outputs, strict=True):
        for vo in readings.vo:
            if drop_odometry_after is None or vo.t_capture <= drop_odometry_after:
                pipeline.add_visual_odometry(vo)
        out += [e for e in pipeline.update(tick_input(readings, planned.state))
                if e.source == SOURCE_ND]
    return out


@pytest.mark.parametrize("terrain", [1, 2, 3, 4, 5, 6])
def test_nd_estimates_on_flat_ground_match_the_calibration(config, ideal, terrain):
    """Issue 5 acceptance: within 0.03 of the calibrated sigma and 15 % of rho."""
    run = run_planned(config, terrain, 0.0, "normal_driving", 8.0, sensors=ideal)
    est = _nd_estimates(config, run)[-1]
    t = config.terrains[terrain]
    assert est.valid, est.reason
    assert abs(est.sigma - t.sigma_paper) <= 0.03
    assert est.rho == pytest.approx(t.rho_paper, rel=0.15)
    assert abs(est.slope_deg) < 0.5
    assert est.sigma_std == 0.0 and est.slope_std_deg == 0.0  # exact signals: no uncertainty


def test_nd_slope_and_rho_on_a_slope(config, ideal):
    run = run_planned(config, 2, 6.0, "normal_driving", 8.0, sensors=ideal)
    est = _nd_estimates(config, run)[-1]
    assert est.slope_deg == pytest.approx(6.0, abs=0.3)
    # rolling resistance on the slope is close to the flat one (Eq. 6 removes the grade)
    assert est.rho == pytest.approx(config.terrains[2].rho_paper, rel=0.25)


def test_odometry_that_stops_gives_no_estimate(config, ideal):
    run = run_planned(config, 3, 0.0, "normal_driving", 8.0, sensors=ideal)
    est = _nd_estimates(config, run, drop_odometry_after=4.0)
    after = [e for e in est if e.t > 7.1]
    assert after and all(not e.valid and e.reason_code is InvalidReason.VO_TIMEOUT
                         and math.isnan(e.sigma) for e in after)
    assert any(e.valid for e in est if e.t <= 4.0)


def test_nan_joint_states_are_not_estimated(config):
    pipeline = EstimatorPipeline(config.rover, settle_s=0.0)
    gait = GaitSample("normal_driving", 0.08, None)
    wheels = [f"{leg}_wheel_joint" for leg in ("fl", "fr", "ml", "mr", "rl", "rr")]
    out = []
    for k in range(60):
        t = k * 0.02
        pipeline.add_visual_odometry(VoSample(t, t, 0.05 * t, 0.0, 0.0, 0.0))
        out += pipeline.update(TickInput(t, gait, joint_sample(wheels, [math.nan] * 6,
                                                               [0.1] * 6), (0.0, 0.0, 9.8)))
    assert out and all(not e.valid and math.isnan(e.sigma)
                       and e.reason_code is InvalidReason.JOINT_STATES for e in out)
    assert all("non-finite" in e.reason for e in out)  # the words say what is wrong


def test_slope_from_specific_force():
    g = 9.8
    for deg in (-10, 0, 3, 12):
        a = math.radians(deg)
        assert slope_from_specific_force(g * math.sin(a), g * math.cos(a)) == pytest.approx(a)


def test_turning_radius_eq21_matches_the_papers_0_6_m_at_x2(config):
    # no slip, k = 2, half track 0.31 m: R = d_c (1 + 1) / 1 = 0.62 m (paper: 0.6 m)
    assert turning_radius_eq21(0.08, 2.0, 0.0, config.rover.wheel_y) == pytest.approx(0.62)
    assert turning_radius_eq21(0.08, 1.0, 0.0, 0.31) == math.inf
    assert turning_radius_eq21(0.08, 3.0, 1.0, 0.31) == math.inf  # full slip: no push


def _step(index=4, side="right", factor=2.0, interrupted=False):
    return StepRecord(index=index, bracing_side="left", stepping_side=side, start=1.0,
                      accelerated=True, factor=factor, full=True, interrupted=interrupted)


def test_eq18_20_by_hand(config):
    """A step built by hand: legs from +theta_s to -theta_s, wheels rolled 0.18 m, the body
    advanced 0.06 m straight: d_min = 0.06, d_max = 0.24, d_w = 0.12, sigma = 2/3."""
    ts = math.asin(0.03 / config.rover.leg_length)
    r = config.rover.wheel_radius
    legs = ("fr", "mr", "rr")
    j0 = {f"{leg}_walking_joint": ts for leg in legs} | {f"{leg}_wheel_joint": 0.0
                                                         for leg in legs}
    j1 = {f"{leg}_walking_joint": -ts for leg in legs} | {f"{leg}_wheel_joint": 0.18 / r
                                                          for leg in legs}
    est = estimate_step(config.rover, StepSnapshot(1.0, Pose2D(0, 0, 0), j0),
                        StepSnapshot(1.75, Pose2D(0.06, 0, 0), j1), _step(), 0.08)
    assert est.valid
    assert est.d_min == pytest.approx(0.06) and est.d_max == pytest.approx(0.24)
    assert est.d_w == pytest.approx(0.12) and est.sigma == pytest.approx(2 / 3)
    assert est.turn_radius_measured == math.inf


def test_step_cut_short_by_a_stop_is_reported(config):
    tracker = AcceleratedStepTracker()
    joints = {"fr_walking_joint": 0.2, "mr_walking_joint": 0.2, "rr_walking_joint": 0.2,
              "fr_wheel_joint": 0.0, "mr_wheel_joint": 0.0, "rr_wheel_joint": 0.0}
    tracker.update(1.0, _step(), joints, 0.08)
    tracker.update(1.2, _step(interrupted=True), joints, 0.08)
    out = tracker.update(1.4, None, joints, 0.08)
    assert out is not None and out.code is InvalidReason.STEP_INCOMPLETE
    assert "stop" in out.reason
    assert out.start.t == 1.0 and out.end.t == 1.4 and out.start.pose is None


def test_step_joined_midway_is_reported(config):
    tracker = AcceleratedStepTracker()
    joints = {"fr_walking_joint": 0.2, "mr_walking_joint": 0.2, "rr_walking_joint": 0.2,
              "fr_wheel_joint": 0.0, "mr_wheel_joint": 0.0, "rr_wheel_joint": 0.0}
    tracker.update(1.3, _step(), joints, 0.08)  # the step started at 1.0
    end = {k: (-0.2 if "walking" in k else 3.0) for k in joints}
    out = tracker.update(1.75, _step(index=5, factor=1.0), end, 0.08)
    assert out is not None and out.code is InvalidReason.STEP_INCOMPLETE
    assert "not observed" in out.reason


def test_frozen_walking_encoder_gives_no_step_estimate(config):
    ts = math.asin(0.03 / config.rover.leg_length)
    r = config.rover.wheel_radius
    legs = ("fr", "mr", "rr")
    j0 = {f"{leg}_walking_joint": ts for leg in legs} | {f"{leg}_wheel_joint": 0.0
                                                         for leg in legs}
    j1 = dict(j0) | {f"{leg}_wheel_joint": 0.18 / r for leg in legs}
    est = estimate_step(config.rover, StepSnapshot(1.0, Pose2D(0, 0, 0), j0),
                        StepSnapshot(1.75, Pose2D(0.06, 0, 0), j1), _step(), 0.08)
    assert not est.valid and est.code is InvalidReason.ENCODER_FROZEN
