"""The estimator's odometry memory (capture-time lookup, interpolation with the gyro's
heading, gaps) and its accelerometer/gyro consistency check, on made-up streams."""

from __future__ import annotations

import math

import pytest

from exoter_core.onboard.estimation.imu_consistency import ImuConsistencyMonitor
from exoter_core.onboard.estimation.slip_estimate import InvalidReason
from exoter_core.onboard.estimation.vo_history import PoseEstimate, VoHistory, relative_variance
from exoter_core.sensors.readings import VoSample


def _vo(t, x, yaw=0.0, var=0.0):
    return VoSample(t, t + 0.3, x, 0.0, 0.0, yaw, (var, 0, 0, 0, var, 0, 0, 0, var / 10))


def test_lookup_at_an_update_interpolation_between_and_the_reasons_when_not():
    h = VoHistory()
    for t in (0.0, 1.0, 2.0, 5.0):
        assert h.add(_vo(t, 0.1 * t, var=1e-6 * t))
    assert not h.add(_vo(1.0, 9.0))  # not newer: ignored
    exact, code, why = h.at(1.0, 2.5)
    assert (code, why) == (InvalidReason.NONE, "") and exact.pose.x == 0.1
    mid, _, _ = h.at(1.25, 2.5)
    assert mid.pose.x == pytest.approx(0.125) and mid.covariance[0] == pytest.approx(1.25e-6)
    none, code, why = h.at(3.0, 2.5)
    assert none is None and code is InvalidReason.VO_GAP and "gap of 3.00 s" in why
    assert h.at(-1.0, 2.5)[1] is InvalidReason.VO_MISSING
    assert h.at(6.0, 2.5)[1:] == (InvalidReason.VO_MISSING, "no visual odometry after 6.000 s yet")
    assert h.max_gap(0.0, 5.0) == pytest.approx(3.0)
    assert [s.t_capture for s in h.window(5.0, 2.0, 0.0)] == [2.0, 5.0]
    assert [s.t_capture for s in h.window(2.0, 1.0, 0.0)] == [1.0, 2.0]


def test_the_heading_between_updates_follows_the_gyro():
    h = VoHistory()
    h.add(_vo(0.0, 0.0, yaw=0.0))
    h.add(_vo(1.0, 0.1, yaw=0.0))  # the body yawed out and back between the updates
    gyro = {0.0: (1, 0.0), 0.5: (1, 0.08)}
    pose, _, _ = h.at(0.5, 2.5, gyro.get)
    assert pose.pose.yaw == pytest.approx(0.08)
    assert h.at(0.5, 2.5)[0].pose.yaw == 0.0  # without the gyro: linear in time
    # the gyro's integral restarted between the two instants (an IMU gap): not used
    restarted = {0.0: (1, 0.3), 0.5: (2, 0.01)}
    assert h.at(0.5, 2.5, restarted.get)[0].pose.yaw == 0.0


def test_relative_variance_is_the_difference_along_the_motion_plus_the_lever():
    a = PoseEstimate(0.0, None, (1e-6, 0, 0, 0, 4e-6, 0, 0, 0, 1e-4))
    b = PoseEstimate(1.0, None, (5e-6, 0, 0, 0, 8e-6, 0, 0, 0, 2e-4))
    assert relative_variance(a, b, 1.0, 0.0) == pytest.approx(4e-6)
    assert relative_variance(a, b, 1.0, 0.0, lever_m=0.3) == pytest.approx(4e-6 + 0.09e-4)
    assert relative_variance(b, a, 1.0, 0.0) == 0.0  # never negative


def _feed(monitor, t0, t1, pitch_deg, accel_step=0.0, step_at=math.inf, pitch_rate=0.0):
    g = 9.8
    t = t0
    while t <= t1 + 1e-9:
        a = math.radians(pitch_deg + pitch_rate * (t - t0))
        fx = g * math.sin(a) + (accel_step if t >= step_at else 0.0)
        monitor.add(t, (fx, 0.0, g * math.cos(a)), (0.0, -math.radians(pitch_rate), 0.0))
        t = round(t + 0.02, 6)


def test_a_real_pitch_change_seen_by_both_is_no_fault():
    m = ImuConsistencyMonitor()
    _feed(m, 0.0, 10.0, 0.0, pitch_rate=1.0)  # 10 deg climb over 10 s, the gyro agrees
    assert not m.suspect and not m.steps
    assert abs(m.last_mismatch) < math.radians(0.1)


def test_an_accelerometer_step_is_flagged_then_measured_and_corrected():
    m = ImuConsistencyMonitor()
    flagged = []
    g = 9.8
    for k in range(int(12 / 0.02) + 1):
        t = round(k * 0.02, 6)
        fx = 0.6 if t >= 4.0 else 0.0
        m.add(t, (fx, 0.0, g), (0.0, 0.0, 0.0))
        flagged.append((t, m.suspect))
    on = [t for t, s in flagged if s]
    assert on and 4.0 <= on[0] < 5.5 and on[-1] < 8.0
    (since, size), = m.steps
    assert size == pytest.approx(math.atan2(0.6, g), abs=math.radians(0.05))
    assert 2.5 <= since <= 4.1
    assert m.correction_at(10.0) == size and m.correction_at(1.0) == 0.0


def test_a_gap_in_the_imu_restarts_the_check_but_keeps_the_correction():
    m = ImuConsistencyMonitor()
    for k in range(int(12 / 0.02) + 1):
        t = round(k * 0.02, 6)
        m.add(t, (0.6 if t >= 4.0 else 0.0, 0.0, 9.8), (0.0, 0.0, 0.0))
    size = m.correction_at(12.0)
    assert size > 0
    m.add(12.02, None, None)
    assert not m.suspect and m.correction_at(12.0) == size


def test_a_transient_leaves_no_correction_behind():
    m = ImuConsistencyMonitor()
    for k in range(int(12 / 0.02) + 1):
        t = round(k * 0.02, 6)
        fx = 1.5 if 4.0 <= t < 4.6 else 0.0  # a 0.6 s push, no pitch change
        m.add(t, (fx, 0.0, 9.8), (0.0, 0.0, 0.0))
    # it shows twice (entering the newer window, then the older one), with opposite signs
    assert not m.suspect and abs(m.correction_at(12.0)) < math.radians(0.3)
