"""Wheel-soil interaction: a lumped terramechanics model applied as forces.

Per wheel, every physics step (vectorised over the wheels):

* Normal force: a penalty contact on the rigid ground surface,
  ``N = max(0, k_n delta + d_n d(delta)/dt)``; ``k_n, d_n`` are numerical.
* Sinkage and compaction resistance from Bekker's pressure-sinkage law
  ``p = k z^n`` for a rigid wheel of diameter D and width b (Wong, *Theory of
  Ground Vehicles*, Eqs. 2.47-2.50): the static sinkage under N is
  ``z = (3 N / ((3 - n) b k sqrt(D)))^(2 / (2n + 1))`` and the compaction
  resistance ``R_c = b k z^(n+1) / (n + 1)``. ``R_c`` acts at the axle against
  the wheel's travel; it is what the drive torque must overcome, so the
  paper's rolling-resistance coefficient (Eq. 2) is ``rho = R_c / N``. It is
  mobilised over a short travel s0 (a lumped state, ``ds/dt = v - |v| s/s0``,
  ``R = -R_c s/s0``), so it does not depend on speed and holds at rest.
* Shear (thrust and lateral force): a lumped shear-displacement state j (2-D,
  longitudinal/lateral) per wheel with the Janosi-Hanamoto law
  ``|F| = mu N (1 - exp(-|j| / K))`` and the LuGre-style lumped dynamics

      dj/dt = v_slip - c F(j) - (2 |omega r| / L) j

  ``v_slip`` is the sliding velocity of the soil relative to the wheel rim,
  ``2 |omega r| / L`` renews the patch of length L at the rate the wheel rolls
  through it (steady rolling gives the patch-mean displacement sigma L / 2,
  i.e. Janosi integrated over the patch), and ``c F`` is viscous creep: a
  loaded soil flows at a speed proportional to the load (Vortex's "slip" of
  the paper's Table 3 is such a compliance, in s/kg). A rolling wheel builds
  shear only through slip; a braced wheel (omega = 0) builds it through its
  own displacement and reaches the soil strength after a few K, then creeps.
  Contact length L = r acos(1 - z/r) (entry angle of a rigid wheel), floored;
  K = kappa L. The update is exact for rates frozen over one step
  (exponential integrator), so it is stable at any stiffness.

Soil parameters: ``k`` (bekker_modulus) and ``mu`` (shear_strength_coeff) are
fitted per terrain to the paper's Table 4; n, kappa, the creep scale and the
numerical constants are global (config/terrains.yaml).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from exoter_core.config import SoilModelConfig, TerrainConfig


@dataclass(frozen=True)
class SoilParams:
    """The soil parameters of one terrain as the model uses them."""

    bekker_modulus: float  # k, N/m^(n+2)
    shear_coeff: float  # mu: shear strength / normal load
    creep: float  # c, (m/s)/N

    @classmethod
    def from_terrain(cls, terrain: TerrainConfig, model: SoilModelConfig) -> SoilParams:
        return cls(terrain.bekker_modulus, terrain.shear_strength_coeff,
                   model.creep_scale * terrain.vortex_slip)


@dataclass
class WheelContact:
    """Forces on one wheel (world frame) from the last step, and diagnostics."""

    at_contact: tuple[float, float, float] = (0.0, 0.0, 0.0)  # normal + shear, at contact_point
    at_axle: tuple[float, float, float] = (0.0, 0.0, 0.0)  # compaction resistance, at the centre
    contact_point: tuple[float, float, float] = (0.0, 0.0, 0.0)
    normal_force: float = 0.0
    shear_long: float = 0.0
    shear_lat: float = 0.0
    resistance: float = 0.0
    sinkage: float = 0.0
    slip_velocity: float = 0.0

    @classmethod
    def from_row(cls, row: list[float]) -> WheelContact:
        """From the compiled step's contact row (:data:`CONTACT_ROW`: 15 floats)."""
        return cls((row[0], row[1], row[2]), (row[3], row[4], row[5]), (row[6], row[7], row[8]),
                   *row[9:15])


def bekker_sinkage(normal_force: float, modulus: float, n: float, width: float,
                   diameter: float) -> float:
    """Static sinkage z of a rigid wheel under ``normal_force`` (Wong Eq. 2.50)."""
    base = 3.0 * normal_force / ((3.0 - n) * width * modulus * math.sqrt(diameter))
    return base ** (2.0 / (2.0 * n + 1.0)) if base > 0.0 else 0.0


def compaction_resistance(sinkage: float, modulus: float, n: float, width: float) -> float:
    """Compaction resistance R_c = b k z^(n+1) / (n+1) (Wong Eq. 2.47)."""
    return width * modulus * sinkage ** (n + 1.0) / (n + 1.0)


# The compiled step's contact row per wheel (exoter_core.world._step_kernel): at_contact (3),
# at_axle (3), contact_point (3), then these
CONTACT_ROW = 15


class WheelSoilModel:
    """State and step of the lumped wheel-soil model for a set of wheels.

    The reference form of the model, a scalar loop over the wheels. The simulation runs its
    compiled form (:mod:`exoter_core.world.physics_step`: the same operations, one call for all
    wheels and drives per physics step); tests/test_step_kernel.py checks that the two give
    the same numbers to the last bit.
    """

    def __init__(self, n_wheels: int, radius: float, width: float,
                 model: SoilModelConfig) -> None:
        self.radius = radius
        self.width = width
        self.model = model
        self.shear_state = [[0.0, 0.0] for _ in range(n_wheels)]
        self.resistance_state = [0.0] * n_wheels  # compaction travel state s, |s| <= s0
        self.contacts = [WheelContact() for _ in range(n_wheels)]

    def reset(self) -> None:
        for j in self.shear_state:
            j[0] = j[1] = 0.0
        self.resistance_state = [0.0] * len(self.resistance_state)

    def step_wheel(self, k: int, dt: float, centre: tuple[float, float, float],
                   orientation: tuple[float, float, float, float],
                   velocity: tuple[float, float, float], omega: tuple[float, float, float],
                   ground_height: float, normal: tuple[float, float, float],
                   soil: SoilParams) -> WheelContact:
        """Advance wheel ``k``'s shear state by ``dt``; return its contact forces.

        ``centre, orientation (xyzw), velocity, omega``: the wheel link's world
        pose and velocities (its y axis is the axle); ``ground_height, normal``:
        the ground under the centre.
        """
        m, r = self.model, self.radius
        qx, qy, qz, qw = orientation
        ax = 2.0 * (qx * qy - qw * qz)
        ay = 1.0 - 2.0 * (qx * qx + qz * qz)
        az = 2.0 * (qy * qz + qw * qx)
        nx, ny, nz = normal
        # lateral = axle projected on the ground plane; longitudinal = lateral x normal
        an = ax * nx + ay * ny + az * nz
        lx, ly, lz = ax - an * nx, ay - an * ny, az - an * nz
        inv = 1.0 / math.sqrt(lx * lx + ly * ly + lz * lz)
        lx, ly, lz = lx * inv, ly * inv, lz * inv
        fx, fy, fz = ly * nz - lz * ny, lz * nx - lx * nz, lx * ny - ly * nx
        cx, cy, cz = centre
        vx, vy, vz = velocity
        height = (cz - ground_height) * nz
        penetration = r - height
        contact = self.contacts[k]
        j = self.shear_state[k]
        if penetration <= 0.0:
            j[0] = j[1] = 0.0
            self.resistance_state[k] = 0.0
            contact.__init__()  # type: ignore[misc]  # reset in place: the caller holds it
            return contact
        n_force = m.normal_stiffness * penetration - m.normal_damping * (
            vx * nx + vy * ny + vz * nz)
        if n_force <= 0.0:
            j[0] = j[1] = 0.0
            self.resistance_state[k] = 0.0
            contact.__init__()  # type: ignore[misc]  # reset in place: the caller holds it
            return contact
        # velocity of the rim point below the axle: v + omega x (-r n). The rim moves at
        # omega r: the penalty penetration is numerical compliance, not a smaller wheel.
        wx, wy, wz = omega
        hx, hy, hz = -r * nx, -r * ny, -r * nz
        px = vx + wy * hz - wz * hy
        py = vy + wz * hx - wx * hz
        pz = vz + wx * hy - wy * hx
        slip_lon = px * fx + py * fy + pz * fz
        slip_lat = px * lx + py * ly + pz * lz
        roll_speed = abs(wx * ax + wy * ay + wz * az) * r

        nexp = m.sinkage_exponent
        sink = bekker_sinkage(n_force, soil.bekker_modulus, nexp, self.width, 2.0 * r)
        resist = compaction_resistance(sink, soil.bekker_modulus, nexp, self.width)
        length = max(r * math.acos(max(1.0 - sink / r, -1.0)), m.min_contact_length)
        shear_k = m.shear_modulus_per_patch * length
        strength = soil.shear_coeff * n_force

        # dj/dt = -v_slip - c F(j) - (2 v_roll / L) j, F(j) = strength g(u) j / K, u = |j| / K
        u = math.hypot(j[0], j[1]) / shear_k
        g = -math.expm1(-u) / u if u > 1e-9 else 1.0
        rate = 2.0 * roll_speed / length + soil.creep * strength * g / shear_k
        rdt = rate * dt
        decay = math.exp(-rdt)
        gain = -math.expm1(-rdt) / rate if rdt > 1e-9 else dt
        j0 = j[0] * decay - slip_lon * gain
        j1 = j[1] * decay - slip_lat * gain
        j[0], j[1] = j0, j1
        mag = math.hypot(j0, j1)
        if mag > 1e-12:
            scale = strength * -math.expm1(-mag / shear_k) / mag
            s_lon, s_lat = j0 * scale, j1 * scale
        else:
            s_lon = s_lat = 0.0

        # compaction resistance, mobilised over a short travel s0 whatever the speed (Bekker's
        # R_c is rate independent): ds/dt = v - |v| s / s0, R = -R_c s / s0, exact update
        v_travel = vx * fx + vy * fy + vz * fz
        s0 = m.resistance_build_distance
        s_prev = self.resistance_state[k]
        if v_travel != 0.0:
            target = s0 if v_travel > 0.0 else -s0
            s_now = target + (s_prev - target) * math.exp(-abs(v_travel) * dt / s0)
        else:
            s_now = s_prev
        self.resistance_state[k] = s_now
        r_force = -resist * s_now / s0
        contact.at_contact = (
            n_force * nx + s_lon * fx + s_lat * lx,
            n_force * ny + s_lon * fy + s_lat * ly,
            n_force * nz + s_lon * fz + s_lat * lz,
        )
        contact.at_axle = (r_force * fx, r_force * fy, r_force * fz)
        contact.contact_point = (cx + hx, cy + hy, cz + hz)
        contact.normal_force = n_force
        contact.shear_long = s_lon
        contact.shear_lat = s_lat
        contact.resistance = resist
        contact.sinkage = sink
        contact.slip_velocity = slip_lon
        return contact
