"""The in-process simulation's interface: commands, state, faults."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.world.sim import CommandError, ExoterSim, SimSettings, SimulationDiverged


@pytest.fixture(scope="module")
def sim():
    with ExoterSim(load_project_config(), 2, 0.0) as s:
        yield s


def test_joint_sets(sim):
    assert len(sim.joints.wheels) == 6 and len(sim.joints.walking) == 6
    assert len(sim.joints.steering) == 6  # the paper's 6x6x6 (config: steering_legs)
    assert set(sim.joints.passive) == {"left_bogie_joint", "right_bogie_joint",
                                       "rear_bogie_joint"}
    assert sim.joint_names == list(sim.joints.all)


@pytest.mark.parametrize(
    ("command", "message"),
    [
        ({"fl_wheel_jiont": 1.0}, "unknown joint 'fl_wheel_jiont'"),
        ({"fl_wheel_joint": math.nan}, "non-finite"),
        ({"fl_wheel_joint": math.inf}, "non-finite"),
        ({"rear_bogie_joint": 0.1}, "passive"),
    ],
)
def test_bad_commands_are_rejected_whole(sim, command, message):
    sim.set_velocity_targets({"fr_wheel_joint": 0.25})
    with pytest.raises(CommandError, match=message):
        sim.set_velocity_targets({"fr_wheel_joint": 0.5, **command})
    i = sim.actuated_joint_names.index("fr_wheel_joint")
    assert sim.drives.target[i] == 0.25  # the rejected command changed nothing


def test_state_is_consistent(sim):
    sim.set_velocity_targets({n: 1.0 for n in sim.joints.wheels})
    sim.advance(2.0)
    s = sim.state()
    assert s.t == pytest.approx(2.0)
    assert len(s.position) == len(s.joint_names) == len(s.effort)
    wheel = [s.joint_names.index(n) for n in sim.joints.wheels]
    assert np.allclose(s.velocity[wheel], 1.0, atol=0.02)
    assert s.base_linear_velocity_world[0] > 0.0
    # IMU at steady driving on flat ground: specific force ~ +g along body z
    assert s.imu_linear_acceleration[2] == pytest.approx(9.8, abs=0.3)
    assert np.linalg.norm(s.imu_orientation_xyzw) == pytest.approx(1.0)
    assert s.drive_current.shape == (18,) and np.all(s.drive_current >= 0)


def test_physics_blow_up_is_detected_and_named():
    cfg = load_project_config()
    unstable = dataclasses.replace(
        cfg, soil_model=dataclasses.replace(cfg.soil_model, normal_stiffness=5e7,
                                            normal_damping=0.0))
    with ExoterSim(unstable, 1, 0.0, SimSettings(physics_rate_hz=100.0)) as s:
        with pytest.raises(SimulationDiverged, match="blow-up|non-finite"):
            for _ in range(50):
                s.advance(0.1)
