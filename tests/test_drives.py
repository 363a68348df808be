"""Joint drive models (Table 2; drives.py): rotor, lossy gear, current, the paper's Eq. 8."""

from __future__ import annotations

import shutil
from dataclasses import replace

import numpy as np
import pytest

from exoter_core.config import ConfigError, load_project_config, with_drive_model
from exoter_core.world.drives import STICK_SPEED, DriveBank

DT = 0.002
K = 0.0109  # Table 2, N m / A
I_MAX = 2 * 0.63  # config/rover.yaml: the drive's peak current


@pytest.fixture(scope="module")
def rover():
    return load_project_config().rover


def bank(drive, model="physical"):
    return DriveBank([drive], 40.0, 0.25, 20.0, model)


def run(b, load, steps, target=None):
    if target is not None:
        b.target[:] = target
    for _ in range(steps):
        b.update(np.array([load]), DT)
    return b


def test_torque_limit_from_motor_data(rover):
    # driving, the joint gets at most G e k I_max (the motor's G k I_max through the gear)
    assert rover.wheel_drive.max_torque == pytest.approx(K * I_MAX * 675.545 * 0.6)
    assert rover.walking_drive.max_torque == pytest.approx(K * I_MAX * 1900 * 0.49)
    b = bank(rover.walking_drive)
    assert b.max_motor_torque[0] == pytest.approx(K * I_MAX * 1900)


def test_rotor_acceleration_draws_no_gear_efficiency(rover):
    # no load, saturated loop: the rotor (motor side) accelerates at G k I_max / (J_m G^2)
    b = run(bank(rover.walking_drive), 0.0, 10, target=10.0)
    j_r = 4.36e-7 * 1900**2
    assert b.rotor_speed[0] == pytest.approx(10 * DT * 1900 * K * I_MAX / j_r)
    assert b.current[0] == pytest.approx(I_MAX)
    # the lossless-gear model (before issue 13) delivered only e of that to the rotor
    old = run(bank(rover.walking_drive, "lossless_gear"), 0.0, 10, target=10.0)
    assert old.rotor_speed[0] == pytest.approx(0.49 * b.rotor_speed[0])


def test_driving_a_load_costs_tau_over_e(rover):
    b = run(bank(rover.wheel_drive), 0.5, 2000, target=1.0)
    assert b.rotor_speed[0] == pytest.approx(1.0, abs=1e-3)
    # I = tau / (G e k) = 0.5 / (675.545 0.6 0.0109) = 0.11317 A
    assert b.current[0] == pytest.approx(0.11317, abs=2e-4)
    assert b.last_step.friction[0] == pytest.approx(0.5 * (1 / 0.6 - 1), abs=1e-3)
    charge = b.charge[0]
    run(b, 0.5, 500)
    assert b.charge[0] - charge == pytest.approx(1.0 * 0.11317, rel=2e-3)


def test_back_driven_gear_costs_e_b_tau(rover):
    # moving forward while the link pulls the gear forward (e.g. downhill): tau omega < 0
    b = run(bank(rover.wheel_drive), -0.5, 2000, target=1.0)
    assert b.rotor_speed[0] == pytest.approx(1.0, abs=1e-3)
    # u = e_back tau = 0.6 * -0.5 (e_back = e by default) -> I = 0.3 / (675.545 0.0109) = 0.04074 A
    assert b.signed_current[0] == pytest.approx(-0.04074, abs=1e-4)
    old = run(bank(rover.wheel_drive, "lossless_gear"), -0.5, 2000, target=1.0)
    assert old.current[0] == pytest.approx(0.5 / (675.545 * 0.6 * K), abs=2e-4)  # 0.11317 A


def test_a_self_locking_gear_holds_without_current_and_is_lowered_by_pushing(rover):
    # e_back = 2 - 1/e = -0.04 at e = 0.49 (a single worm-like mesh): c_back = 1.04 > 1
    drive = replace(rover.walking_drive, backdrive_efficiency=2 - 1 / 0.49)
    b = run(bank(drive), 5.0, 1000, target=0.0)
    assert b.rotor_speed[0] == 0.0 and b.current[0] == 0.0  # the gear takes the whole load
    # lowering the load (motion against tau) needs the motor to push: u = e_back tau < 0
    run(b, 5.0, 3000, target=-0.2)
    assert b.rotor_speed[0] == pytest.approx(-0.2, abs=1e-3)
    assert b.motor_torque[0] == pytest.approx((2 - 1 / 0.49) * 5.0, abs=0.01)
    # raising it costs tau / e
    run(b, 5.0, 3000, target=0.2)
    assert b.motor_torque[0] == pytest.approx(5.0 / 0.49, abs=0.01)
    # with the default e_back = e the same gear is back-driven by the load until the loop holds
    # it: the rotor sticks once u is inside the band [e_back tau, tau / e]
    free = run(bank(rover.walking_drive), 5.0, 3000, target=0.0)
    assert abs(free.rotor_speed[0]) <= STICK_SPEED
    assert 0.49 * 5.0 - 0.01 <= free.motor_torque[0] <= 5.0 / 0.49


def test_locked_wheel_holds_with_e_b_of_its_load(rover):
    b = run(bank(rover.wheel_drive), 1.0, 3000, target=0.0)
    assert abs(b.rotor_speed[0]) <= STICK_SPEED  # at rest (it creeps below 1e-6 rad/s)
    u = b.motor_torque[0]
    assert 0.6 - 1e-3 <= u < 0.6 + 0.05  # e_back tau, where the back-driving stops
    assert b.current[0] == pytest.approx(u / (675.545 * K))


def test_a_coasting_rotor_is_braked_then_back_driven(rover):
    # no motor torque (the loop's gains zero), the rotor turning forward against a steady
    # load tau = +0.3 N m (the gear holds the link back): it decelerates at tau / (e J_r)
    # (driving the load, c_f), stops at zero within a step, then the load drives it back at
    # e_back tau / J_r (back-driven, c_back); friction never adds to the motion
    b = DriveBank([rover.wheel_drive], 0.0, 0.0, 20.0)
    b.rotor_speed[:] = 0.05
    speeds = [run(b, 0.3, 1).rotor_speed[0] for _ in range(400)]
    j_r = 4.36e-7 * 675.545**2
    assert speeds[0] == pytest.approx(0.05 - DT * 0.3 / 0.6 / j_r)
    cross = next(i for i, v in enumerate(speeds) if v <= 0.0)
    assert cross == pytest.approx(0.05 / (0.3 / 0.6 / j_r) / DT, abs=1.0)
    assert speeds[-1] - speeds[-2] == pytest.approx(-DT * 0.6 * 0.3 / j_r)


def test_friction_never_drives_the_rotor(rover):
    b = bank(rover.walking_drive)
    rng = np.random.default_rng(1)
    moving = 0
    for k in range(2000):
        b.target[:] = np.sin(k * 0.05)
        before = b.rotor_speed[0]
        b.update(rng.normal(0.0, 3.0, 1), DT)
        s = b.last_step
        c = max(1 / 0.49 - 1, 1 - 0.49)
        assert abs(s.friction[0]) <= c * abs(s.load[0]) + 1e-9
        after = b.rotor_speed[0]
        if before != 0.0 and after != 0.0 and np.sign(before) == np.sign(after):
            moving += 1
            assert s.friction[0] * before >= 0.0  # it opposes the motion
    assert moving > 1000


def test_anti_windup_stops_integrating_while_saturated(rover):
    b = run(bank(rover.wheel_drive), 0.0, 500, target=500.0)  # unreachable: saturated
    assert b.current[0] == pytest.approx(I_MAX)
    saturated_integral = b.integral[0]
    run(b, 0.0, 500)
    assert b.integral[0] == saturated_integral


def test_lossless_gear_is_the_model_before_issue_13(rover):
    # golden values printed by the drive model of commit 627acc8 for this sequence
    b = DriveBank([rover.wheel_drive, rover.walking_drive], 40.0, 0.25, 20.0, "lossless_gear")
    rng = np.random.default_rng(7)
    for k in range(300):
        b.target[:] = [np.sin(k * 0.03), 2.0 * np.cos(k * 0.05)]
        b.update(rng.normal(0.0, 2.0, 2), DT)
    assert b.rotor_speed.tolist() == [0.712941558547553, 0.23201314985156074]
    assert b.charge.tolist() == [0.27422599068948295, 0.7297961185850894]
    assert b.motor_torque.tolist() == [-2.1345314090917737, -12.786354]


def test_paper_eq8_follows_the_target_and_charges_every_torque_through_e(rover):
    b = bank(rover.walking_drive, "paper_eq8")
    b.target[:] = 1.0
    b.update(np.array([2.0]), DT)
    assert b.rotor_speed[0] == 1.0  # J_m at the joint: no reflected inertia to accelerate
    # I = (|tau| + J_m |theta_dd|) / (G e k), theta_dd = 1 / DT
    assert b.current[0] == pytest.approx((2.0 + 4.36e-7 / DT) / (1900 * 0.49 * K))
    b.target[:] = 0.0  # decelerating against a load of the other sign: |tau + J_m theta_dd|
    b.update(np.array([1e-4]), DT)
    assert b.current[0] == pytest.approx(abs(1e-4 - 4.36e-7 / DT) / (1900 * 0.49 * K))
    b.update(np.array([-2.0]), DT)  # braking or back-driven: the same formula
    assert b.current[0] == pytest.approx(2.0 / (1900 * 0.49 * K))
    assert b.gear_limit[0] == pytest.approx(rover.walking_drive.max_torque)


def test_drive_model_from_config_and_bad_values(tmp_path):
    config = load_project_config()
    assert config.rover.drive_model == "physical"
    assert with_drive_model(config, "paper_eq8").rover.drive_model == "paper_eq8"
    with pytest.raises(ConfigError, match="unknown drive model 'eq8'"):
        with_drive_model(config, "eq8")
    folder = tmp_path / "cfg"
    shutil.copytree(config.config_dir, folder)
    rover_yaml = folder / "rover.yaml"
    rover_yaml.write_text(rover_yaml.read_text().replace("drive_model: physical",
                                                         "drive_model: vortex"))
    with pytest.raises(ConfigError, match=r"motors.drive_model must be one of"):
        load_project_config(folder)
    with pytest.raises(ValueError, match="unknown drive model"):
        DriveBank([config.rover.wheel_drive], 40.0, 0.25, 20.0, "vortex")
