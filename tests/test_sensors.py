"""Onboard sensor models (issue 12 part A): IMU, encoders, current sensing, visual odometry,
faults, profiles and the suite. ROS-free; SimStates are built by hand (one short ExoterSim)."""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from exoter_core.config import ConfigError, load_project_config
from exoter_core.geometry import Pose2D
from exoter_core.rover_model import joint_sets
from exoter_core.sensors.current_sensing import CurrentSensing, CurrentSensingSpec
from exoter_core.sensors.encoders import EncoderSpec, JointEncoders, joint_resolutions
from exoter_core.sensors.faults import FAULT_KINDS, SensorFault, load_sensor_faults
from exoter_core.sensors.imu import ImuModel, ImuSpec
from exoter_core.sensors.profile import (
    IDEAL_PROFILE,
    SensorProfile,
    load_sensor_profile,
    scaled_visual_odometry,
)
from exoter_core.sensors.suite import SensorSuite
from exoter_core.sensors.visual_odometry import (
    VisualOdometry,
    straight_drift_rms,
)
from exoter_core.world.sim import SimState

CONFIG_DIR = Path(__file__).resolve().parents[1] / "config"
DT = 0.02  # 50 Hz, config/locomotion.yaml


@pytest.fixture(scope="module")
def config():
    return load_project_config()


@pytest.fixture(scope="module")
def names(config):
    sets = joint_sets(config.rover)
    return list(sets.all), list(sets.actuated)


@pytest.fixture(scope="module")
def realistic():
    return load_sensor_profile(name="realistic")


def make_state(config, t: float, rng: np.random.Generator | None = None, x: float = 0.0,
               y: float = 0.0, yaw: float = 0.0, effort: np.ndarray | None = None,
               position: np.ndarray | None = None) -> SimState:
    """A hand-built state: random joints / IMU if ``rng``, the base at (x, y, yaw)."""
    sets = joint_sets(config.rover)
    joints, drives = list(sets.all), list(sets.actuated)
    n = len(joints)
    r = rng if rng is not None else np.random.default_rng(0)
    eff = np.zeros(n)
    eff[: len(drives)] = r.normal(0.0, 1.0, len(drives)) if effort is None else effort
    per_torque = np.array([1.0 / (d.gear_ratio * d.efficiency * d.torque_constant) for d in
                           [config.rover.wheel_drive] * 6 + [config.rover.walking_drive] * 6
                           + [config.rover.steering_drive] * 6])
    q = np.array([0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)])
    return SimState(
        t=t, joint_names=joints,
        position=r.normal(0.0, 0.3, n) if position is None else position,
        velocity=r.normal(0.0, 0.5, n), effort=eff,
        base_position=np.array([x, y, 0.25]), base_orientation_xyzw=q,
        base_linear_velocity_world=r.normal(0.0, 0.1, 3),
        base_angular_velocity_world=r.normal(0.0, 0.1, 3),
        imu_orientation_xyzw=q, imu_angular_velocity=r.normal(0.0, 0.1, 3),
        imu_linear_acceleration=np.array([0.0, 0.0, 9.8]) + r.normal(0.0, 0.1, 3),
        drive_names=drives, drive_current=np.abs(eff[: len(drives)]) * per_torque,
        drive_current_signed=eff[: len(drives)] * per_torque,
        drive_charge=t * (1.0 + np.arange(len(drives))) / 10.0)


def suite(config, names, profile, seed=0, faults=()):
    joints, drives = names
    return SensorSuite(profile, config, joints, drives, DT, seed, faults)


def run(config, names, profile, n, seed=0, faults=(), speed=0.0):
    s = suite(config, names, profile, seed, faults)
    rng = np.random.default_rng(123)
    return [s.read(make_state(config, k * DT, rng, x=speed * k * DT)) for k in range(n)]


# -- ideal: exactly today's signals ------------------------------------------------------------
def test_ideal_profile_reads_the_state_bit_for_bit(config, names):
    assert load_sensor_profile(name="ideal") == replace(IDEAL_PROFILE, name="ideal")
    s = suite(config, names, load_sensor_profile(name="ideal"))
    rng = np.random.default_rng(7)
    for k in range(30):
        st = make_state(config, k * DT, rng, x=0.1 * k, y=-0.05 * k, yaw=0.3 + 0.01 * k)
        r = s.read(st)
        for got, want in ((r.joint_position, st.position), (r.joint_velocity, st.velocity),
                          (r.joint_effort, st.effort), (r.drive_current, st.drive_current),
                          (r.drive_charge, st.drive_charge),
                          (r.imu_angular_velocity, st.imu_angular_velocity),
                          (r.imu_linear_acceleration, st.imu_linear_acceleration),
                          (r.imu_orientation_xyzw, st.imu_orientation_xyzw)):
            assert got.tobytes() == want.tobytes()
        assert r.t == st.t and r.joint_names == st.joint_names
        assert r.drive_names == st.drive_names
        assert r.imu_angular_velocity_variance == r.imu_linear_acceleration_variance == 0.0
        (vo,) = r.vo
        assert vo.t_capture == vo.t_delivery == st.t
        assert vo.pose == Pose2D.from_pose(st.base_position, st.base_orientation_xyzw)
        assert vo.z == st.base_position[2] and vo.covariance == (0.0,) * 9


def test_ideal_suite_on_a_real_simulation(config):
    from exoter_core.world.sim import ExoterSim

    with ExoterSim(config, 1, 0.0) as sim:
        ideal = SensorSuite.for_sim(sim, load_sensor_profile(name="ideal"), DT, seed=3)
        real = SensorSuite.for_sim(sim, load_sensor_profile(name="realistic"), DT, seed=3)
        sim.set_velocity_targets({n: 1.0 for n in sim.joints.wheels})
        for _ in range(50):  # 1 s
            st = sim.state()
            r = ideal.read(st)
            assert np.array_equal(r.joint_position, st.position)
            assert np.array_equal(r.joint_velocity, st.velocity)
            assert np.array_equal(r.joint_effort, st.effort)
            assert np.array_equal(r.drive_current, st.drive_current)
            assert np.array_equal(r.drive_charge, st.drive_charge)
            assert np.array_equal(r.imu_orientation_xyzw, st.imu_orientation_xyzw)
            noisy = real.read(st)
            assert noisy.imu_orientation_xyzw is None
            assert np.all(np.abs(noisy.joint_position - st.position) <= 2 * math.pi / 2**13)
            sim.advance(DT)
        assert sim.state().drive_charge.sum() > 0.0


# -- seeding -----------------------------------------------------------------------------------
def _flat(readings):
    out = []
    for r in readings:
        out += [r.joint_position, r.joint_velocity, r.drive_current, r.imu_angular_velocity,
                r.imu_linear_acceleration, np.array([v.x for v in r.vo])]
    return np.concatenate(out)


def test_same_seed_same_readings_other_seed_other(config, names, realistic):
    a = _flat(run(config, names, realistic, 120, seed=5, speed=0.08))
    b = _flat(run(config, names, realistic, 120, seed=5, speed=0.08))
    c = _flat(run(config, names, realistic, 120, seed=6, speed=0.08))
    assert a.tobytes() == b.tobytes()
    assert not np.array_equal(a, c)


def test_a_fault_or_another_vo_spec_leaves_the_other_sensors_noise(config, names, realistic):
    base = run(config, names, realistic, 60, seed=2)
    faulted = run(config, names, realistic, 60, seed=2,
                  faults=(SensorFault("vo_outage", 0.0, 10.0),))
    other_vo = run(config, names, scaled_visual_odometry(realistic, 2.0, 0.5), 60, seed=2)
    for a, b, c in zip(base, faulted, other_vo, strict=True):
        for f in ("imu_angular_velocity", "imu_linear_acceleration", "drive_current"):
            assert np.array_equal(getattr(a, f), getattr(b, f))
            assert np.array_equal(getattr(a, f), getattr(c, f))
    assert any(r.vo for r in base) and not any(r.vo for r in faulted)


# -- IMU -----------------------------------------------------------------------------------------
def test_imu_white_noise_matches_the_noise_density(realistic):
    spec = replace(realistic.imu, gyro_bias_random_walk=0.0, accel_bias_random_walk=0.0,
                   gyro_turn_on_bias_std=0.0, accel_turn_on_bias_std=0.0)
    imu = ImuModel(spec, DT, np.random.default_rng(1))
    zero, q = np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
    out = [imu.read(zero, zero, q) for _ in range(20000)]
    gyro = np.array([o.angular_velocity for o in out])
    accel = np.array([o.linear_acceleration for o in out])
    want_g = spec.gyro_noise_density / math.sqrt(DT)  # sigma_w / sqrt(dt)
    want_a = spec.accel_noise_density / math.sqrt(DT)
    assert gyro.std(axis=0) == pytest.approx([want_g] * 3, rel=0.03)
    assert accel.std(axis=0) == pytest.approx([want_a] * 3, rel=0.03)
    assert out[0].angular_velocity_variance == pytest.approx(want_g**2)
    assert out[0].linear_acceleration_variance == pytest.approx(want_a**2)
    assert out[0].orientation_xyzw is None


def test_imu_bias_random_walk_grows_as_sigma_b_squared_t():
    sigma_b, on = 1e-3, 2e-3
    spec = ImuSpec(gyro_bias_random_walk=sigma_b, accel_bias_random_walk=2 * sigma_b,
                   gyro_turn_on_bias_std=on, accel_turn_on_bias_std=on)
    zero, q = np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
    steps, start, walk_g, walk_a = 250, [], [], []
    for seed in range(400):  # no white noise: the output is the bias itself
        imu = ImuModel(spec, DT, np.random.default_rng(seed))
        first = imu.read(zero, zero, q)
        for _ in range(steps - 1):
            out = imu.read(zero, zero, q)
        start.append(np.concatenate([first.angular_velocity, first.linear_acceleration]))
        walk_g.append(out.angular_velocity - first.angular_velocity)
        walk_a.append(out.linear_acceleration - first.linear_acceleration)
    t = (steps - 1) * DT
    # the turn-on bias: drawn once per seed, N(0, on^2) per axis
    assert np.array(start).std() == pytest.approx(on, rel=0.06)
    # b(t) - b(0) ~ N(0, sigma_b^2 t) (Kalibr: b_k = b_{k-1} + sigma_b sqrt(dt) N(0, 1))
    assert np.array(walk_g).var() == pytest.approx(sigma_b**2 * t, rel=0.1)
    assert np.array(walk_a).var() == pytest.approx((2 * sigma_b) ** 2 * t, rel=0.1)


# -- encoders -------------------------------------------------------------------------------------
def test_wheel_encoder_step_is_one_quadrature_count_through_the_gear(config, names, realistic):
    joints, _ = names
    res = joint_resolutions(realistic.encoders, config.rover, joints)
    sets = joint_sets(config.rover)
    wheel = 2 * math.pi / (4 * 128 * 675.545)  # 2 pi / (4 CPT G_w)
    assert realistic.encoders.wheel_cpt == 128
    for name, q in zip(joints, res, strict=True):
        if name in sets.wheels:
            assert q == pytest.approx(wheel)
        elif name in sets.passive:
            assert q == pytest.approx(2 * math.pi / 2**13)
        else:
            assert q == pytest.approx(2 * math.pi / 2**20)
    enc = JointEncoders(realistic.encoders, res)
    theta = np.linspace(-0.5, 3.0, 400)
    readings = []
    for k, th in enumerate(theta):
        pos, _ = enc.read(k * DT, np.full(len(joints), th), np.zeros(len(joints)))
        readings.append(pos[0])
        counts = pos / res
        assert np.allclose(counts, np.round(counts), atol=1e-6)  # whole counts
        assert np.all(pos <= th + 1e-12) and np.all(pos > th - res - 1e-12)  # floor
    steps = np.unique(np.round(np.diff(np.unique(readings)) / wheel, 6))
    assert steps.min() >= 1.0


def test_encoder_velocity_is_the_counts_differenced_over_the_tick(config, names, realistic):
    joints, _ = names
    res = joint_resolutions(realistic.encoders, config.rover, joints)
    enc = JointEncoders(realistic.encoders, res)
    rng = np.random.default_rng(4)
    theta = np.zeros(len(joints))
    prev = None
    for k in range(50):
        theta = theta + rng.normal(0.0, 0.01, len(joints))
        pos, vel = enc.read(k * DT, theta, np.zeros(len(joints)))
        if prev is None:
            assert np.all(vel == 0.0)
        else:
            want = (np.floor(theta / res) - np.floor(prev / res)) * res / DT
            assert np.allclose(vel, want, rtol=0, atol=1e-9)
        prev = theta.copy()


# -- current sensing ------------------------------------------------------------------------------
def test_current_adc_step_and_signed_effort(config):
    spec = CurrentSensingSpec(noise_std_a=0.0, adc_bits=12, adc_range_a=2.0,
                              filter_cutoff_hz=1e6)  # a = exp(-dt 2 pi f_c) = 0: no filter
    gek = np.array([675.545 * 0.6 * 0.0109, 1900 * 0.49 * 0.0109])
    cs = CurrentSensing(spec, gek, DT, np.random.default_rng(0))
    lsb = 4.0 / 4096
    assert spec.lsb_a == pytest.approx(lsb)
    currents = np.linspace(-1.5, 1.5, 301)
    for k, i in enumerate(currents):
        out = cs.read(k * DT, np.array([i, -i]), np.zeros(2), np.zeros(2), np.zeros(2))
        assert out.current == pytest.approx(np.abs(np.round(np.array([i, -i]) / lsb) * lsb),
                                            abs=1e-12)
        signed = out.effort / gek  # effort = I_sensed G e k, signed
        assert np.sign(signed[0]) == np.sign(round(i / lsb)) or signed[0] == 0.0
        assert np.allclose(signed / lsb, np.round(signed / lsb), atol=1e-9)
    # saturation at the ADC range
    out = cs.read(400 * DT, np.array([5.0, -5.0]), np.zeros(2), np.zeros(2), np.zeros(2))
    assert out.current == pytest.approx([2.0, 2.0])


def test_current_filter_step_response_has_the_time_constant():
    fc = 2.0
    spec = CurrentSensingSpec(noise_std_a=0.0, adc_bits=16, adc_range_a=2.0, filter_cutoff_hz=fc)
    cs = CurrentSensing(spec, np.ones(1), DT, np.random.default_rng(0))
    cs.read(0.0, np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1))
    step = 1.0  # a whole number of LSB
    y = [cs.read(k * DT, np.full(1, step), np.zeros(1), np.zeros(1), np.zeros(1)).current[0]
         for k in range(1, 200)]
    tau = 1.0 / (2 * math.pi * fc)
    a = math.exp(-DT / tau)
    assert y == pytest.approx([step * (1 - a**k) for k in range(1, 200)], abs=1e-12)
    # 63.2 % of the step is reached after one time constant
    k63 = next(k for k, v in enumerate(y, start=1) if v >= (1 - math.exp(-1)) * step)
    assert (k63 - 1) * DT < tau <= k63 * DT


def test_charge_integrates_the_sensed_current_onboard(config, names, realistic):
    rs = run(config, names, realistic, 100)
    charge = np.zeros(len(rs[0].drive_names))
    for prev, r in zip(rs, rs[1:], strict=False):
        charge += r.drive_current * (r.t - prev.t)
        assert np.allclose(r.drive_charge, charge, rtol=1e-12, atol=1e-15)
    assert np.all(rs[0].drive_charge == 0.0)


# -- visual odometry ------------------------------------------------------------------------------
def test_vo_captures_at_its_rate_and_delivers_after_the_latency(config, names, realistic):
    spec = replace(realistic.visual_odometry, failure_probability=0.0, latency_s=0.31)
    profile = replace(realistic, visual_odometry=spec)
    rs = run(config, names, profile, 50 * 6 + 1, speed=0.08)
    samples = [(r.t, v) for r in rs for v in r.vo]
    assert [round(v.t_capture, 9) for _, v in samples] == [0.0, 1.0, 2.0, 3.0, 4.0, 5.0]
    for t, v in samples:
        assert v.t_delivery == t
        assert spec.latency_s <= t - v.t_capture < spec.latency_s + DT + 1e-9
        assert t == pytest.approx(v.t_capture + 0.32)  # the first tick >= capture + latency


def test_vo_rate_must_divide_the_control_rate(config, names, realistic):
    bad = replace(realistic, visual_odometry=replace(realistic.visual_odometry, rate_hz=0.3))
    with pytest.raises(ConfigError, match=r"rate_hz = 0\.3 Hz must divide the control rate 50"):
        suite(config, names, bad)
    too_fast = scaled_visual_odometry(realistic, 1.0, 60.0)
    with pytest.raises(ConfigError, match="divide the control rate"):
        suite(config, names, too_fast)
    for rate in (0.1, 0.5, 1.0, 2.0, 50.0):  # divide 50 Hz
        suite(config, names, scaled_visual_odometry(realistic, 1.0, rate))


def _straight_drive(spec, seed, distance=100.0, speed=0.08):
    """VO over a straight drive along x, stepped at its own rate (1 tick per capture)."""
    period = 1.0 / spec.rate_hz
    vo = VisualOdometry(spec, period, np.random.default_rng(seed))
    n = int(round(distance / (speed * period)))
    out = []
    for k in range(n + 1):
        out += vo.step(k * period, np.array([speed * k * period, 0.0, 0.2]), 0.0)
    return out


def test_vo_drift_over_a_straight_100_m_matches_the_configured_percentage(realistic):
    spec = replace(realistic.visual_odometry, latency_s=0.0, failure_probability=0.0)
    finals = [_straight_drive(spec, seed)[-1] for seed in range(200)]
    err = np.array([math.hypot(v.x - 100.0, v.y) for v in finals])
    rms = math.sqrt(np.mean(err**2))
    predicted = straight_drift_rms(spec, 100.0, 0.08)
    assert rms == pytest.approx(predicted, rel=0.15)
    assert 1.0 <= predicted <= 2.0  # 1-2 % of the distance (sensors.yaml)
    # the propagated covariance tells the same spread
    c = finals[0].covariance
    assert math.sqrt(c[0] + c[4]) == pytest.approx(predicted, rel=0.15)


def test_vo_covariance_grows_with_distance(realistic):
    spec = replace(realistic.visual_odometry, latency_s=0.0, failure_probability=0.0)
    samples = _straight_drive(spec, 0, distance=20.0)
    traces = [v.covariance[0] + v.covariance[4] + v.covariance[8] for v in samples]
    assert traces[0] == 0.0
    assert all(b >= a for a, b in zip(traces, traces[1:], strict=False))
    assert traces[-1] > traces[len(traces) // 2] > 0.0
    for v in samples:  # symmetric, positive semi-definite
        m = np.array(v.covariance).reshape(3, 3)
        assert np.allclose(m, m.T) and np.linalg.eigvalsh(m).min() > -1e-15


def test_vo_failures_drop_updates_at_the_configured_probability(realistic):
    p = 0.3
    spec = replace(realistic.visual_odometry, latency_s=0.0, failure_probability=p)
    samples = _straight_drive(spec, 11, distance=0.08 * 3000)
    captures = 3000  # + the initialisation, which never fails
    delivered = len(samples) - 1
    sd = math.sqrt(captures * p * (1 - p))
    assert abs(delivered - captures * (1 - p)) < 4 * sd
    # a success after a failure measures from the last success: no gap in the drift model,
    # the poses still follow the truth
    assert abs(samples[-1].x - 0.08 * 3000) < 3.0


def test_vo_outage_fault_gives_no_capture_inside_it(config, names, realistic):
    spec = replace(realistic.visual_odometry, failure_probability=0.0)
    profile = replace(realistic, visual_odometry=spec)
    fault = SensorFault("vo_outage", start_s=2.0, duration_s=3.5)
    rs = run(config, names, profile, 50 * 9, faults=(fault,), speed=0.08)
    captures = [round(v.t_capture, 9) for r in rs for v in r.vo]
    assert captures == [0.0, 1.0, 6.0, 7.0, 8.0]
    assert not any(2.0 <= t < 5.5 for t in captures)


def test_scaled_visual_odometry(realistic):
    s = scaled_visual_odometry(realistic, 2.0, 0.5)
    vo, base = s.visual_odometry, realistic.visual_odometry
    assert vo.rate_hz == 0.5 and vo.latency_s == base.latency_s
    assert vo.yaw_error_per_m == pytest.approx(2 * base.yaw_error_per_m)
    assert vo.position_error_per_m == pytest.approx(2 * base.position_error_per_m)
    assert vo.position_error_floor_m == pytest.approx(2 * base.position_error_floor_m)
    assert s.imu == realistic.imu and realistic.visual_odometry == base
    with pytest.raises(ConfigError, match="ideal VO"):
        scaled_visual_odometry(load_sensor_profile(name="ideal"), 2.0, 1.0)


# -- faults ---------------------------------------------------------------------------------------
def test_imu_bias_step_adds_the_bias_while_it_lasts(config, names, realistic):
    fault = SensorFault("imu_bias_step", 0.5, math.inf, gyro_bias=(0.0, 0.0, 0.01),
                        accel_bias=(0.05, 0.0, 0.0))
    short = SensorFault("imu_bias_step", 0.2, 0.2, gyro_bias=(0.1, 0.0, 0.0))
    base = run(config, names, realistic, 60)
    faulted = run(config, names, realistic, 60, faults=(fault, short))
    for a, b in zip(base, faulted, strict=True):
        dg = b.imu_angular_velocity - a.imu_angular_velocity
        da = b.imu_linear_acceleration - a.imu_linear_acceleration
        want_g = np.zeros(3)
        want_a = np.zeros(3)
        if a.t >= 0.5 - 1e-9:
            want_g += (0.0, 0.0, 0.01)
            want_a += (0.05, 0.0, 0.0)
        if 0.2 - 1e-9 <= a.t < 0.4 - 1e-9:
            want_g += (0.1, 0.0, 0.0)
        assert dg == pytest.approx(want_g, abs=1e-12)
        assert da == pytest.approx(want_a, abs=1e-12)


@pytest.mark.parametrize("profile_name", ["realistic", "ideal"])
def test_encoder_freeze_holds_the_reading(config, names, profile_name):
    profile = load_sensor_profile(name=profile_name)
    joints, _ = names
    fault = SensorFault("encoder_freeze", 0.2, 0.3, target="fl_wheel_joint")
    j = joints.index("fl_wheel_joint")
    base = run(config, names, profile, 40)
    rs = run(config, names, profile, 40, faults=(fault,))
    held = next(r for r in rs if r.t >= 0.2 - 1e-9).joint_position[j]
    for a, r in zip(base, rs, strict=True):
        inside = 0.2 - 1e-9 <= r.t < 0.5 - 1e-9
        if inside:
            assert r.joint_position[j] == held and r.joint_velocity[j] == 0.0
        else:
            assert r.joint_position[j] == a.joint_position[j]
        others = np.arange(len(joints)) != j
        assert np.array_equal(r.joint_position[others], a.joint_position[others])


@pytest.mark.parametrize("profile_name", ["realistic", "ideal"])
def test_current_dropout_gives_nan_and_stops_the_charge(config, names, profile_name):
    profile = load_sensor_profile(name=profile_name)
    joints, drives = names
    fault = SensorFault("current_dropout", 0.2, 0.2, target="mr_wheel_joint")
    d, j = drives.index("mr_wheel_joint"), joints.index("mr_wheel_joint")
    rs = run(config, names, profile, 40, faults=(fault,))
    base = run(config, names, profile, 40)
    before = [r for r in rs if r.t < 0.2 - 1e-9][-1]
    for r, a in zip(rs, base, strict=True):
        inside = 0.2 - 1e-9 <= r.t < 0.4 - 1e-9
        assert math.isnan(r.drive_current[d]) == inside
        assert math.isnan(r.joint_effort[j]) == inside
        if inside:  # held at the last value before the dropout
            assert r.drive_charge[d] == before.drive_charge[d]
        if r.t < 0.2 - 1e-9:
            assert r.drive_charge[d] == a.drive_charge[d]
        if r.t >= 0.4 - 1e-9:
            assert r.drive_charge[d] < a.drive_charge[d]  # the missed part stays missed
        others = np.arange(len(drives)) != d
        assert np.array_equal(r.drive_current[others], a.drive_current[others])
    assert rs[-1].joint_effort[len(drives):].tolist() == [0.0] * (len(joints) - len(drives))


def test_fault_files_load_one_per_kind():
    kinds = set()
    for path in sorted((CONFIG_DIR / "faults").glob("*.yaml")):
        faults = load_sensor_faults(path)
        assert faults and all(f.kind == path.stem for f in faults)
        kinds |= {f.kind for f in faults}
    assert kinds == set(FAULT_KINDS)
    (bias,) = load_sensor_faults(CONFIG_DIR / "faults" / "imu_bias_step.yaml")
    assert bias.duration_s == math.inf and bias.gyro_bias == (0.0, 0.0, 0.01)


# -- configuration errors: one line, naming the culprit -----------------------------------------
def _one_line(exc: pytest.ExceptionInfo) -> str:
    msg = str(exc.value)
    assert "\n" not in msg
    return msg


def _sensors_copy(tmp_path: Path, edit) -> Path:
    data = yaml.safe_load((CONFIG_DIR / "sensors.yaml").read_text())
    edit(data)
    (tmp_path / "sensors.yaml").write_text(yaml.safe_dump(data))
    return tmp_path


def test_unknown_profile_is_named(tmp_path):
    with pytest.raises(ConfigError) as exc:
        load_sensor_profile(name="perfect")
    assert "unknown sensor profile 'perfect'" in _one_line(exc) and "realistic" in str(exc.value)
    cdir = _sensors_copy(tmp_path, lambda d: d.update(default_profile="nope"))
    with pytest.raises(ConfigError, match="unknown sensor profile 'nope'"):
        load_sensor_profile(cdir)


def test_unknown_key_is_named(tmp_path):
    cdir = _sensors_copy(tmp_path, lambda d: d["profiles"]["realistic"]["imu"].update(
        gyro_noise_densty=1e-4))
    with pytest.raises(ConfigError) as exc:
        load_sensor_profile(cdir)
    assert "gyro_noise_densty" in _one_line(exc) and "profiles.realistic.imu" in str(exc.value)
    cdir = _sensors_copy(tmp_path, lambda d: d["profiles"]["realistic"].update(lidar="ideal"))
    with pytest.raises(ConfigError, match="lidar"):
        load_sensor_profile(cdir)


@pytest.mark.parametrize("key, value, match", [
    ("failure_probability", 1.5, r"failure_probability' = 1.5 outside"),
    ("rate_hz", "fast", r"rate_hz' must be a number, got 'fast'"),
    ("latency_s", -0.1, r"latency_s' = -0.1 outside"),
])
def test_bad_value_is_named(tmp_path, key, value, match):
    cdir = _sensors_copy(tmp_path, lambda d: d["profiles"]["realistic"]["visual_odometry"]
                         .update({key: value}))
    with pytest.raises(ConfigError, match=match) as exc:
        load_sensor_profile(cdir)
    _one_line(exc)


def test_inheritance_overrides_the_base():
    vme = load_sensor_profile(name="exomars_vme")
    real = load_sensor_profile(name="realistic")
    assert vme.visual_odometry.rate_hz == 0.1 and vme.imu == real.imu
    assert vme.visual_odometry.failure_probability == real.visual_odometry.failure_probability
    assert straight_drift_rms(vme.visual_odometry, 100.0, 0.08) < 2.0  # ExoMars VME: < 2 m


def test_unknown_fault_kind_and_bad_fault_entries(tmp_path):
    path = tmp_path / "f.yaml"
    path.write_text("faults:\n  - {kind: lidar_blind, start_s: 1.0, duration_s: 2.0}\n")
    with pytest.raises(ConfigError) as exc:
        load_sensor_faults(path)
    assert "'lidar_blind' is not a sensor fault kind" in _one_line(exc)
    path.write_text("faults:\n  - {kind: vo_outage, start_s: 1.0, duration_s: 2.0, tgt: x}\n")
    with pytest.raises(ConfigError, match=r"unknown key\(s\) \['tgt'\]"):
        load_sensor_faults(path)
    path.write_text("faults:\n  - {kind: encoder_freeze, start_s: 1.0, duration_s: 2.0}\n")
    with pytest.raises(ConfigError, match="must name a joint"):
        load_sensor_faults(path)
    with pytest.raises(ConfigError, match="unknown sensor fault kind 'x'"):
        SensorFault("x", 0.0, 1.0)


def test_unknown_fault_target_is_named_when_the_suite_is_built(config, names, realistic):
    for fault, what in ((SensorFault("encoder_freeze", 1.0, 1.0, target="fl_wheel"), "joint"),
                        (SensorFault("current_dropout", 1.0, 1.0, target="left_bogie_joint"),
                         "drive")):
        with pytest.raises(ConfigError) as exc:
            suite(config, names, realistic, faults=(fault,))
        assert f"unknown {what} {fault.target!r}" in _one_line(exc)


def test_profile_type(realistic):
    assert isinstance(realistic, SensorProfile) and not realistic.is_ideal
    assert load_sensor_profile().name == "realistic"  # the default
    assert realistic.imu.gyro_noise_density > 0 and realistic.visual_odometry.rate_hz == 1.0
    assert EncoderSpec(ideal=True).ideal
