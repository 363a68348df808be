"""Physics sanity of the in-process simulation (ROS-free core)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.calibration import measure_flat_nd
from exoter_core.evaluation.runs import RunSpec, run_normal_driving, sample_run
from exoter_core.metrics import driving_figures
from exoter_core.world.sim import ExoterSim, SimSettings


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def _hold_still(config, terrain: int, slope: float, duration: float = 4.0):
    with ExoterSim(config, terrain, slope, SimSettings(initial_yaw_std_deg=0.0)) as sim:
        sim.advance(1.0)  # let the wheels settle into the ground
        start = sim.state()
        samples, _ = sample_run(sim, duration, 10.0)
    return start, samples


def test_rover_at_rest_on_flat_ground_stays_at_rest(config):
    start, samples = _hold_still(config, terrain=4, slope=0.0)
    drift = np.linalg.norm(samples.base_position[-1] - start.base_position)
    assert drift < 1e-3, f"rover drifted {drift * 1000:.2f} mm at rest"
    assert np.max(np.abs(samples.wheel_position - samples.wheel_position[0])) < 1e-3


def test_rover_holds_on_slope_within_braced_wheel_traction(config):
    # terrain 1: mu = 2 >> tan(12 deg), creep compliance 5e-5 (m/s)/N: holds (< 2 mm in 4 s)
    start, samples = _hold_still(config, terrain=1, slope=12.0)
    drift = np.linalg.norm(samples.base_position[-1] - start.base_position)
    assert drift < 2e-3, f"rover slid {drift * 1000:.2f} mm on a 12 deg slope of terrain 1"


def test_braced_rover_creeps_on_loose_soil_not_on_hard_ground(config):
    """The rate-dependent (creep) part of the shear law: a loaded braced wheel creeps."""
    hard_start, hard = _hold_still(config, terrain=1, slope=20.0, duration=3.0)
    loose_start, loose = _hold_still(config, terrain=3, slope=20.0, duration=3.0)
    hard_dx = hard.base_position[-1, 0] - hard_start.base_position[0]
    loose_dx = loose.base_position[-1, 0] - loose_start.base_position[0]
    assert loose_dx < -0.01, f"no creep on terrain 3 at 20 deg (dx = {loose_dx:.4f} m)"
    assert loose_dx < 5 * hard_dx, (loose_dx, hard_dx)


def test_same_seed_gives_identical_trajectory(config):
    spec = RunSpec(terrain_id=4, duration_s=3.0)
    a = run_normal_driving(config, spec, SimSettings(seed=7))
    b = run_normal_driving(config, spec, SimSettings(seed=7))
    c = run_normal_driving(config, spec, SimSettings(seed=8))
    assert np.array_equal(a.base_position, b.base_position)
    assert np.array_equal(a.wheel_effort, b.wheel_effort)
    assert not np.array_equal(a.base_position, c.base_position)


def test_halving_physics_step_changes_flat_sigma_by_less_than_002(config):
    for terrain in (3, 5):
        coarse = measure_flat_nd(config, terrain, SimSettings(physics_rate_hz=500.0))
        fine = measure_flat_nd(config, terrain, SimSettings(physics_rate_hz=1000.0))
        assert abs(coarse.sigma - fine.sigma) < 0.02, (terrain, coarse.sigma, fine.sigma)
        assert abs(coarse.rho - fine.rho) < 0.01, (terrain, coarse.rho, fine.rho)


def test_calibrated_config_reproduces_table4(config):
    """Acceptance of the calibration, re-measured with the committed config."""
    for tid, terrain in sorted(config.terrains.items()):
        fig = measure_flat_nd(config, tid)
        assert abs(fig.sigma - terrain.sigma_paper) <= 0.03, (tid, fig.sigma)
        assert abs(fig.rho - terrain.rho_paper) <= max(0.1 * terrain.rho_paper, 0.005), (
            tid,
            fig.rho,
        )


def test_softer_terrain_slips_more_on_a_slope(config):
    """Emergent behaviour, not fitted: slip grows with slope, and faster on loose soil."""
    r, fn = config.rover.wheel_radius, config.rover.wheel_normal_load
    sig = {}
    for tid in (2, 4):
        for slope in (0.0, 6.0):
            s = run_normal_driving(config, RunSpec(tid, slope, duration_s=8.0)).window(3.0)
            sig[tid, slope] = driving_figures(s, r, fn).sigma
    assert sig[2, 6.0] > sig[2, 0.0] and sig[4, 6.0] > sig[4, 0.0]
    assert sig[4, 6.0] - sig[4, 0.0] > sig[2, 6.0] - sig[2, 0.0]


def test_wheel_torque_matches_eq6_steady_state(config):
    """Eq. 6 at steady speed (v_dot = 0), summed over the wheels: the drive torques / r
    balance rolling resistance plus the weight component along the slope. (The paper's
    (1 - sigma) factor on tau does not appear: in our model slip costs speed, not torque.)"""
    slope = 6.0
    s = run_normal_driving(config, RunSpec(2, slope, duration_s=8.0)).window(3.0)
    r = config.rover.wheel_radius
    drive = float(np.mean(np.sum(s.wheel_effort, axis=1))) / r
    weight = config.rover.total_mass * config.rover.gravity
    grade = weight * math.sin(math.radians(slope))
    rolling = config.terrains[2].rho_paper * weight * math.cos(math.radians(slope))
    assert drive == pytest.approx(grade + rolling, rel=0.1)
