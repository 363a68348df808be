"""Unit tests of the lumped wheel-soil model on a single wheel, no multibody."""

from __future__ import annotations

import math

import pytest

from exoter_core.config import load_project_config
from exoter_core.evaluation.calibration import SteadyRollingModel
from exoter_core.world.soil import (
    SoilParams,
    WheelSoilModel,
    bekker_sinkage,
    compaction_resistance,
)

UPRIGHT = (0.0, 0.0, 0.0, 1.0)  # wheel link frame = world: axle along +y
UP = (0.0, 0.0, 1.0)


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def _model(config) -> WheelSoilModel:
    r = config.rover
    return WheelSoilModel(1, r.wheel_radius, r.wheel_width, config.soil_model)


def _penetration_for(config, load: float) -> float:
    return load / config.soil_model.normal_stiffness


def _run(config, terrain: int, v: float, omega: float, seconds: float, dt: float = 0.002,
         load: float | None = None):
    """Drive one wheel at body speed v and spin omega on flat ground; return the contacts."""
    model = _model(config)
    soil = SoilParams.from_terrain(config.terrains[terrain], config.soil_model)
    r = config.rover.wheel_radius
    load = load or config.rover.wheel_normal_load
    z = r - _penetration_for(config, load)
    out = []
    x = 0.0
    for _ in range(int(seconds / dt)):
        out.append(model.step_wheel(0, dt, (x, 0.0, z), UPRIGHT, (v, 0.0, 0.0),
                                    (0.0, omega, 0.0), 0.0, UP, soil))
        out[-1] = (out[-1].shear_long, out[-1].normal_force, out[-1].resistance,
                   out[-1].at_axle[0])
        x += v * dt
    return out


def test_bekker_sinkage_inverts_the_pressure_sinkage_load():
    # W = (3 - n) b k sqrt(D) z^((2n+1)/2) / 3 (Wong Eq. 2.50), any n
    for n in (0.8, 1.0, 1.2):
        z = bekker_sinkage(20.0, 1e6, n, 0.06, 0.14)
        w = (3 - n) * 0.06 * 1e6 * math.sqrt(0.14) * z ** ((2 * n + 1) / 2) / 3
        assert w == pytest.approx(20.0, rel=1e-9)
    assert compaction_resistance(0.01, 1e6, 1.0, 0.06) == pytest.approx(0.06 * 1e6 * 1e-4 / 2)


def test_softer_soil_sinks_more_and_resists_more(config):
    soils = [config.terrains[t] for t in (1, 3, 6)]
    sink = [bekker_sinkage(23.0, s.bekker_modulus, 1.0, 0.06, 0.14) for s in soils]
    assert sink[0] < sink[1] < sink[2]
    rho = [SteadyRollingModel(config).rho(s.bekker_modulus) for s in soils]
    assert rho[0] < rho[1] < rho[2]


def _steady_thrust(mu_n: float, slip: float, creep: float, rim_speed: float,
                   kappa: float) -> float:
    """Steady state of the lumped law: F = mu N (1 - exp(-(sigma - c F / v) / (2 kappa)))."""
    f = 0.0
    for _ in range(200):
        f = mu_n * -math.expm1(-max(slip - creep * f / rim_speed, 0.0) / (2 * kappa))
    return f


def test_rolling_wheel_thrust_grows_with_slip_and_saturates(config):
    """Janosi-Hanamoto through slip only: no slip, no thrust; the lumped state settles on
    the Janosi law with creep (module docstring), below the strength mu N."""
    r = config.rover.wheel_radius
    terrain = config.terrains[4]
    creep = config.soil_model.creep_scale * terrain.vortex_slip
    thrust = {}
    for slip in (0.0, 0.1, 0.3, 0.9):
        omega = 1.0
        thrust[slip], n_force, _, _ = _run(config, 4, omega * r * (1 - slip), omega, 3.0)[-1]
        expected = _steady_thrust(terrain.shear_strength_coeff * n_force, slip, creep,
                                  omega * r, config.soil_model.shear_modulus_per_patch)
        assert thrust[slip] == pytest.approx(expected, rel=0.01, abs=1e-6)
    assert abs(thrust[0.0]) < 1e-6
    assert 0 < thrust[0.1] < thrust[0.3] < thrust[0.9] < terrain.shear_strength_coeff * n_force


def test_braced_wheel_mobilises_shear_by_its_own_displacement(config):
    """Locked wheel dragged backward: shear builds over a short travel, then saturates."""
    samples = _run(config, 6, v=-0.2, omega=0.0, seconds=0.4)
    mu = config.terrains[6].shear_strength_coeff
    n_force = samples[-1][1]
    # after 1 mm of travel little, after 8 cm close to the strength (K = kappa L ~ 2 cm)
    assert samples[2][0] < 0.1 * mu * n_force
    assert samples[-1][0] > 0.8 * mu * n_force
    assert samples[-1][0] <= mu * n_force * 1.0001


def test_loaded_braced_wheel_creeps_at_c_times_force(config):
    """The rate-dependent part: with the wheel sliding at the creep speed c F, the shear
    state is stationary (dj/dt = v - c F = 0)."""
    model = _model(config)
    terrain = config.terrains[5]
    soil = SoilParams.from_terrain(terrain, config.soil_model)
    r = config.rover.wheel_radius
    z = r - _penetration_for(config, 23.0)
    # bring the shear to a steady state while creeping backward at speed v
    v = -0.005
    for _ in range(20000):
        c = model.step_wheel(0, 0.002, (0, 0, z), UPRIGHT, (v, 0, 0), (0, 0, 0), 0, UP, soil)
    assert soil.creep * c.shear_long == pytest.approx(-v, rel=1e-3)


def test_rolling_without_slip_on_flat_gives_resistance_against_travel(config):
    r = config.rover.wheel_radius
    _, _, resist, axle_force = _run(config, 4, v=0.08, omega=0.08 / r, seconds=1.0)[-1]
    assert resist > 0 and axle_force == pytest.approx(-resist, rel=1e-6)
    _, _, resist, axle_force = _run(config, 4, v=-0.08, omega=-0.08 / r, seconds=1.0)[-1]
    assert axle_force == pytest.approx(resist, rel=1e-6)


def test_lifted_wheel_has_no_force_and_forgets_its_shear(config):
    model = _model(config)
    soil = SoilParams.from_terrain(config.terrains[3], config.soil_model)
    r = config.rover.wheel_radius
    model.step_wheel(0, 0.002, (0, 0, r - 0.002), UPRIGHT, (0, 0, 0), (0, 1.0, 0), 0, UP, soil)
    assert model.shear_state[0][0] != 0.0
    c = model.step_wheel(0, 0.002, (0, 0, r + 0.01), UPRIGHT, (0, 0, 0), (0, 1, 0), 0, UP, soil)
    assert c.normal_force == 0.0 and c.at_contact == (0.0, 0.0, 0.0)
    assert model.shear_state[0] == [0.0, 0.0]


def test_lateral_slip_gives_lateral_force_within_the_friction_circle(config):
    model = _model(config)
    soil = SoilParams.from_terrain(config.terrains[3], config.soil_model)
    r = config.rover.wheel_radius
    z = r - _penetration_for(config, 23.0)
    for _ in range(2000):
        c = model.step_wheel(0, 0.002, (0, 0, z), UPRIGHT, (0.0, 0.02, 0), (0, 1.0, 0), 0, UP,
                             soil)
    assert c.shear_lat < 0  # the soil pushes back against the sideways slide
    assert c.shear_long > 0  # and the spinning wheel still gets thrust
    assert math.hypot(c.shear_long, c.shear_lat) <= soil.shear_coeff * c.normal_force * 1.0001
