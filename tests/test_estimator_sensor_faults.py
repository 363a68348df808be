"""The slip estimator and the mode selector on the onboard sensors (issue 12), in-process:
with the realistic profile the estimates stay close to the exact-signal ones and carry their
uncertainty; each sensor fault gives invalid estimates with the reason, and the selector
holds its mode and says why (no switch on garbage)."""

from __future__ import annotations

import math

import pytest
from estimator_drives import drive_nd

from exoter_core.config import load_project_config
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.planning.gait import NORMAL_DRIVING
from exoter_core.onboard.selection.mode_selection import (
    DecisionCode,
)
from exoter_core.sensors.faults import SensorFault
from exoter_core.sensors.profile import IDEAL, load_sensor_profile
from exoter_core.world.sim import SimSettings


@pytest.fixture(scope="module")
def config():
    return load_project_config()


@pytest.fixture(scope="module")
def realistic(config):
    return load_sensor_profile(config.config_dir, "realistic")


def _drive(config, profile, terrain=3, duration=14.0, faults=(), seed=0, slope=0.0):
    """ND on ``terrain``: the pipeline's ND estimates and the selector's decisions."""
    return drive_nd(config, profile, terrain, duration, faults, seed, slope)


def _valid_after(estimates, t0):
    return [e for e in estimates if e.valid and e.t >= t0]


def test_realistic_nd_estimates_are_close_to_the_exact_ones_and_carry_their_uncertainty(
        config, realistic):
    exact, _ = _drive(config, load_sensor_profile(config.config_dir, IDEAL))
    noisy, _ = _drive(config, realistic)
    ref = _valid_after(exact, 8.0)[-1]
    got = _valid_after(noisy, 8.0)
    assert got, [e.reason for e in noisy[-5:]]
    # one estimate per odometry update (1 Hz) instead of per tick
    assert len(got) <= 8 and len(_valid_after(exact, 8.0)) > 200
    for e in got:
        assert 0.0 < e.sigma_std < 0.1
        assert abs(e.sigma - ref.sigma) < 4 * e.sigma_std + 0.01
        assert abs(e.slope_deg - ref.slope_deg) < 0.5
        assert 0.0 < e.slope_std_deg < 0.1


def test_same_seed_same_estimates_other_seed_other_noise(config, realistic):
    a, _ = _drive(config, realistic, duration=8.0, seed=3)
    b, _ = _drive(config, realistic, duration=8.0, seed=3)
    c, _ = _drive(config, realistic, duration=8.0, seed=4)
    assert [(e.t, e.sigma, e.reason_code, e.reason) for e in a] == [
        (e.t, e.sigma, e.reason_code, e.reason) for e in b]
    assert [e.sigma for e in a if e.valid] != [e.sigma for e in c if e.valid]


def _held_because(decisions, code: InvalidReason) -> bool:
    return any(not d.switched and d.mode == NORMAL_DRIVING
               and d.code is DecisionCode.HOLD_INVALID and d.estimate_code is code
               for d in decisions)


def _codes(estimates) -> set[InvalidReason]:
    return {e.reason_code for e in estimates}


def test_visual_odometry_outage(config, realistic):
    faults = (SensorFault("vo_outage", 6.0, 6.0),)
    est, dec = _drive(config, realistic, duration=20.0, faults=faults)
    lost = [e for e in est if 9.5 < e.t < 12.0]
    assert lost and _codes(lost) == {InvalidReason.VO_TIMEOUT}
    gap = [e for e in est if 12.0 <= e.t <= 14.5 and not e.valid]
    assert InvalidReason.VO_GAP in _codes(gap)
    assert _valid_after(est, 15.0)  # back once the window is past the gap
    assert _held_because(dec, InvalidReason.VO_TIMEOUT) and not any(d.switched for d in dec)


def test_frozen_wheel_encoder(config, realistic):
    faults = (SensorFault("encoder_freeze", 6.0, math.inf, "fl_wheel_joint"),)
    est, dec = _drive(config, realistic, duration=12.0, faults=faults)
    after = [e for e in est if e.t > 7.0]
    assert after and _codes(after) == {InvalidReason.ENCODER_FROZEN}
    assert all("fl_wheel_joint" in e.reason for e in after)  # the words name the wheel
    assert _held_because(dec, InvalidReason.ENCODER_FROZEN) and not any(d.switched for d in dec)


def test_current_sensor_dropout(config, realistic):
    faults = (SensorFault("current_dropout", 6.0, 3.0, "mr_wheel_joint"),)
    est, dec = _drive(config, realistic, duration=16.0, faults=faults)
    during = [e for e in est if 6.0 <= e.t < 9.0]
    assert during and _codes(during) == {InvalidReason.JOINT_STATES}
    assert all("mr_wheel_joint effort" in e.reason for e in during)  # named, in words
    assert _valid_after(est, 12.0)
    assert _held_because(dec, InvalidReason.JOINT_STATES) and not any(d.switched for d in dec)


def test_accelerometer_bias_step_is_flagged_then_corrected(config, realistic):
    exact, _ = _drive(config, load_sensor_profile(config.config_dir, IDEAL), duration=20.0)
    faults = (SensorFault("imu_bias_step", 8.0, math.inf, accel_bias=(0.6, 0.0, 0.0)),)
    est, dec = _drive(config, realistic, duration=20.0, faults=faults)
    flagged = [e for e in est if 8.0 <= e.t <= 10.0 and not e.valid]
    assert flagged and _codes(flagged) == {InvalidReason.IMU_SUSPECT}
    assert _held_because(dec, InvalidReason.IMU_SUSPECT)
    late = _valid_after(est, 14.0)
    assert late and all("slope corrected" in e.note for e in late)
    true_slope = _valid_after(exact, 14.0)[-1].slope_deg
    # no estimate passes as valid with the step in its window before the check noticed it
    around = [e for e in est if 8.0 <= e.t < 14.0 and e.valid]
    assert all(abs(e.slope_deg - true_slope) < 0.5 for e in around), [
        (e.t, e.slope_deg) for e in around]
    # uncorrected the slope would be off by atan(0.6 / 9.8) = 3.5 deg
    assert all(abs(e.slope_deg - true_slope) < 0.7 for e in late)


def test_wheel_walking_step_estimates_with_realistic_sensors_are_seeded(config, realistic):
    from exoter_core.evaluation.slip_campaign import run_slip_estimation

    a = run_slip_estimation(config, 3, 1.0, 8.0, 1, SimSettings(seed=2), realistic)
    b = run_slip_estimation(config, 3, 1.0, 8.0, 1, SimSettings(seed=2), realistic)
    assert [(s.t, s.sigma, s.sigma_std) for s in a.steps] == [
        (s.t, s.sigma, s.sigma_std) for s in b.steps]
    valid = a.valid
    assert len(valid) >= 4  # k = 1, every step accelerated: one estimate per step
    # the step's slip with its uncertainty from the odometry's covariance
    assert all(0.0 < s.sigma_std < 0.1 for s in valid)
    ideal = run_slip_estimation(config, 3, 1.0, 8.0, 1, SimSettings(seed=2),
                                load_sensor_profile(config.config_dir, IDEAL))
    mean = sum(s.sigma for s in valid) / len(valid)
    assert abs(mean - ideal.sigma_est) < 0.05



# -- a switch pending when the fault comes (issue 12: no switch on garbage) ----------------
# On terrain 5 at 6 deg ND stalls and the table prefers WW: the first valid ND estimate
# (captured at 3.0 s) makes WW pending, the second (4.0 s) switches. A fault from 3.5 s must
# drop the pending switch and hold ND for as long as it lasts.
FAULT_AT = 3.5


def _loose_slope(config, realistic, faults=(), duration=12.0):
    return _drive(config, realistic, terrain=5, slope=6.0, duration=duration, faults=faults)


def _switch_time(decisions):
    return next((d.t for d in decisions if d.switched), None)


def test_without_a_fault_the_loose_slope_switches_at_the_second_estimate(config, realistic):
    _, dec = _loose_slope(config, realistic, duration=6.0)
    assert any(d.code is DecisionCode.CONFIRMING and d.t == 3.0 for d in dec)
    assert _switch_time(dec) == 4.0 and [d.mode for d in dec if d.switched] == ["wheel_walking"]


@pytest.mark.parametrize(("fault", "says", "held_until"), [
    (SensorFault("vo_outage", FAULT_AT, 5.0), InvalidReason.VO_TIMEOUT, FAULT_AT + 5.0),
    (SensorFault("encoder_freeze", FAULT_AT, math.inf, "fl_wheel_joint"),
     InvalidReason.ENCODER_FROZEN, math.inf),
    (SensorFault("current_dropout", FAULT_AT, 4.0, "mr_wheel_joint"),
     InvalidReason.JOINT_STATES, FAULT_AT + 4.0),
    (SensorFault("imu_bias_step", FAULT_AT, math.inf, accel_bias=(0.6, 0.0, 0.0)),
     InvalidReason.IMU_SUSPECT, FAULT_AT + 2.0),
], ids=["vo_outage", "encoder_freeze", "current_dropout", "imu_bias_step"])
def test_a_fault_drops_the_pending_switch_and_holds_the_mode(config, realistic, fault, says,
                                                             held_until):
    _, dec = _loose_slope(config, realistic, faults=(fault,))
    holds = [d for d in dec if d.code is DecisionCode.HOLD_INVALID and d.estimate_code is says]
    assert holds, [(d.code, d.estimate_code, d.reason) for d in dec]
    assert holds[0].mode == NORMAL_DRIVING
    assert "WW no longer pending" in holds[0].reason  # the pending switch was dropped
    switched = _switch_time(dec)
    assert switched is None or switched > held_until, (switched, [d.reason for d in dec])
