"""Where the motor current goes: each drive's current split by drive group and by cause.

ROS-free; ``exoter audit currents`` runs it (docs/RESULTS.md section 11). A run is the
planner on the simulation in-process with exact joint angles (the mode campaign's runs,
:func:`exoter_core.evaluation.runs.run_planned`), observed after every physics step.

Every step, each drive's motor torque u is split into causes that add up to it exactly
(drives.py, Eq. 1: u = J_r omega_dot + tau + friction):

* ``rotor_planned``: J_r times the planned acceleration: the change of the planner's
  velocity target from one tick to the next, spread over the control period that follows.
* ``rotor_tracking``: the rest of J_r omega_dot, i.e. the velocity loop's deviation from the
  plan (overshoot and lag).
* ``gear_friction``: the gear's friction torque (zero with ``lossless_gear``). With
  ``lossless_gear``, the efficiency acts through the current, not through a friction.
* ``leg_interaction``: the part of the transmitted torque tau that comes from the forces the
  legs exert on each other through the ground. The six wheels' forces in the ground plane
  are split into the minimum-norm set that balances the same net force and yaw moment, and
  the rest. The rest is the interaction (internal) force of Kumar and Waldron, "Force
  distribution in closed kinematic chains", IEEE J. Robotics and Automation 4(6), 1988: it
  moves nothing and is what over-constrained stiff legs waste. Its torque at a joint is the
  moment of the wheel's interaction force about the joint axis (quasi-static).
* ``body_load``: the rest of tau. This is the balanced share of the ground forces (the body's
  weight on a slope, soil resistance, the body's acceleration), plus the leg's own weight
  and inertia.

The current I = |u| / torque_per_current is allocated in proportion to the signed parts:
I_c = part_c sign(u) / torque_per_current. The parts add up to I. A part opposing u is
negative: it lowers the current.

Groups: ``walking``, ``wheels`` and ``steering``. In wheel walking, ``walking`` and
``wheels`` are split into the legs of the bracing side and of the stepping side, as the
planner's gait state says at each control tick.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from exoter_core.config import LEGS, ProjectConfig
from exoter_core.onboard.planning.gait import WHEEL_WALKING, PlannerOutput
from exoter_core.rover_model import joint_sets, steering_joint, walking_joint, wheel_joint
from exoter_core.world.drives import PAPER_EQ8
from exoter_core.world.sim import ExoterSim, SimSettings

CAUSES = ("rotor_planned", "rotor_tracking", "gear_friction", "leg_interaction", "body_load")
LEFT_LEGS = ("fl", "ml", "rl")


def interaction_forces(points: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """The interaction part of in-plane contact forces (Kumar and Waldron 1988).

    ``points`` (n, 2) and ``forces`` (n, 2) in the ground plane. Returns the part of
    ``forces`` in the null space of the equilibrium map (net force and yaw moment about the
    points' centroid): it has zero net force and zero net moment, and the rest is the
    minimum-norm set with the same resultant.
    """
    p = points - points.mean(axis=0)
    n = len(points)
    a = np.zeros((3, 2 * n))
    a[0, 0::2] = 1.0
    a[1, 1::2] = 1.0
    a[2, 0::2] = -p[:, 1]
    a[2, 1::2] = p[:, 0]
    f = forces.reshape(-1)
    balanced = np.linalg.pinv(a) @ (a @ f)
    return (f - balanced).reshape(n, 2)


@dataclass
class AuditTotals:
    """Charges (A s) per (group, cause) and diagnostics, over the measured window."""

    charge: dict[tuple[str, str], float] = field(default_factory=dict)
    measured_charge: float = 0.0  # the drives' own charge integral over the window
    duration: float = 0.0
    distance: float = 0.0  # m, base_link's ground-truth travel over the window
    interaction_force: float = 0.0  # N s: integral of sum |F_int| over the wheels
    contact_force: float = 0.0  # N s: integral of sum |F| (in-plane) over the wheels
    saturated: dict[str, float] = field(default_factory=dict)  # s at the current limit, by
    # group (summed over its drives)

    def mean_current(self, group: str, cause: str) -> float:
        return self.charge.get((group, cause), 0.0) / self.duration if self.duration else 0.0


class CurrentAudit:
    """The per-step observer: call :meth:`attach` with the sim, :meth:`on_tick` each tick."""

    def __init__(self, sim: ExoterSim, control_period: float, measure_from: float) -> None:
        self.sim = sim
        self.measure_from = measure_from
        self.control_period = control_period
        sets = joint_sets(sim.rover)
        self.names = list(sim.actuated_joint_names)
        self.role = {}
        self.leg = {}
        for leg in LEGS:
            for name, role in ((wheel_joint(leg), "wheels"), (walking_joint(leg), "walking"),
                               (steering_joint(leg), "steering")):
                if name in self.names:
                    self.role[name] = role
                    self.leg[name] = leg
        self._joint_groups = [list(sets.walking), list(sets.wheels), list(sets.steering)]
        self._last_target = np.zeros(len(self.names))
        self._planned_rate = np.zeros(len(self.names))
        self._bracing: str | None = None
        self._charge_at_start: np.ndarray | None = None
        self._charge_before = np.zeros(len(self.names))
        self._x_at_start: np.ndarray | None = None
        self.totals = AuditTotals()
        sim.step_observer = self.on_step

    def on_tick(self, output: PlannerOutput) -> None:
        """The planner's output of this tick (sets the bracing side for the coming period)."""
        st = output.state
        walking = st.active_mode == WHEEL_WALKING and st.step is not None
        self._bracing = st.step.bracing_side if walking and st.step is not None else None
        target = np.array([output.targets.get(n, last) for n, last
                           in zip(self.names, self._last_target, strict=True)])
        self._planned_rate = (target - self._last_target) / self.control_period
        self._last_target = target

    def group(self, name: str) -> str:
        role = self.role[name]
        if role == "steering" or self._bracing is None:
            return role
        side = "left" if self.leg[name] in LEFT_LEGS else "right"
        return f"{role}, {'bracing' if side == self._bracing else 'stepping'}"

    def on_step(self, sim: ExoterSim) -> None:
        drives = sim.drives
        if sim.time < self.measure_from - 1e-9:
            self._charge_before = drives.charge.copy()
            return
        step = drives.last_step
        if step is None:
            return
        if self._charge_at_start is None:  # from the end of the last step before the window
            self._charge_at_start = self._charge_before
            self._x_at_start = np.array(sim.state().base_position)
        dt = sim.dt
        planned = drives.inertia * self._planned_rate
        if drives.model == PAPER_EQ8:
            planned = drives.bare_rotor_inertia * self._planned_rate
        interaction = self._interaction_torques(sim)
        parts = {
            "rotor_planned": planned,
            "rotor_tracking": step.rotor - planned,
            "gear_friction": step.friction,
            "leg_interaction": interaction,
            "body_load": step.load - interaction,
        }
        sign_u = np.sign(step.motor)
        per = drives.current_per_torque * dt
        t = self.totals
        for cause, part in parts.items():
            alloc = part * sign_u * per
            for i, name in enumerate(self.names):
                key = (self.group(name), cause)
                t.charge[key] = t.charge.get(key, 0.0) + float(alloc[i])
        at_limit = np.abs(step.motor) >= drives.max_motor_torque * (1.0 - 1e-9)
        for i in np.flatnonzero(at_limit).tolist():
            g = self.group(self.names[i])
            t.saturated[g] = t.saturated.get(g, 0.0) + dt
        t.duration += dt
        t.measured_charge = float(np.sum(drives.charge - self._charge_at_start))

    def finish(self, sim: ExoterSim) -> AuditTotals:
        if self._x_at_start is not None:
            x = np.array(sim.state().base_position)
            self.totals.distance = float(np.linalg.norm((x - self._x_at_start)[:2]))
        return self.totals

    def _interaction_torques(self, sim: ExoterSim) -> np.ndarray:
        """Joint torques (the gear's on the link) from the wheels' interaction forces.

        The split is made on each wheel's whole in-plane soil force (soil.py: shear and normal
        force at the contact point, compaction resistance at the wheel centre). A wheel's
        interaction force is an extra push or pull of the other legs through the body, which
        the soil answers with shear, so it acts at the contact point."""
        contacts = sim.wheel_contacts
        loaded = np.array([c.normal_force > 0.0 for c in contacts])
        torques = np.zeros(len(self.names))
        if loaded.sum() < 3:
            return torques
        contact_pts = np.array([c.contact_point for c in contacts])
        normals = np.array([sim.ground.at(p[0], p[1])[1] for p in contact_pts])
        # in-plane basis per wheel: e1 = world x projected on the ground, e2 = n x e1
        e1 = np.array([1.0, 0.0, 0.0]) - normals[:, 0:1] * normals
        e1 /= np.linalg.norm(e1, axis=1, keepdims=True)
        e2 = np.cross(normals, e1)

        def plane(v: np.ndarray) -> np.ndarray:
            return np.stack([np.einsum("ij,ij->i", v, e1), np.einsum("ij,ij->i", v, e2)], 1)

        total = plane(np.array([np.add(c.at_contact, c.at_axle) for c in contacts]))
        inter = np.zeros_like(total)
        inter[loaded] = interaction_forces(plane(contact_pts)[loaded], total[loaded])
        f_int = inter[:, 0:1] * e1 + inter[:, 1:2] * e2
        dt = sim.dt
        self.totals.interaction_force += float(np.sum(np.linalg.norm(inter, axis=1))) * dt
        self.totals.contact_force += float(np.sum(np.linalg.norm(total, axis=1))) * dt
        by_name = ground_torques(sim, self._joint_groups, contact_pts, f_int, list(LEGS))
        for name, tau in by_name.items():
            torques[self.names.index(name)] = tau
        return torques


def ground_torques(sim: ExoterSim, joint_groups: list[list[str]], points: np.ndarray,
                   forces: np.ndarray, legs: list[str]) -> dict[str, float]:
    """The torque each named joint's gear must apply to its link to balance ``forces``
    (m, 3), world frame, applied at ``points`` (m, 3) on the wheels of ``legs`` (m): minus
    the moment about the joint axis (quasi-static; the links' own weight and inertia
    aside)."""
    out: dict[str, float] = {}
    for names in joint_groups:
        if not names:
            continue
        pos, axes = sim.joint_frames(names)
        for j, name in enumerate(names):
            leg = name.split("_", 1)[0]
            mine = [m for m, owner in enumerate(legs) if owner == leg]
            moment = sum((np.cross(points[m] - pos[j], forces[m]) for m in mine),
                         np.zeros(3))
            out[name] = -float(np.dot(axes[j], moment))
    return out


@dataclass(frozen=True)
class AuditCase:
    terrain_id: int
    slope_deg: float
    mode: str


def audit_run(config: ProjectConfig, case: AuditCase, duration_s: float, measure_from_s: float,
              seed: int = 0) -> AuditTotals:
    """One planned run of ``case`` with the current audit attached."""
    from exoter_core.evaluation.runs import run_planned

    audit: list[CurrentAudit] = []
    period = 1.0 / config.locomotion.planner.control_rate

    def attach(sim: ExoterSim) -> None:
        audit.append(CurrentAudit(sim, period, measure_from_s))

    def on_output(output: PlannerOutput) -> None:
        audit[0].on_tick(output)

    run_planned(config, case.terrain_id, case.slope_deg, case.mode, duration_s,
                SimSettings(seed=seed), on_sim=attach, on_output=on_output,
                on_end=lambda sim: audit[0].finish(sim))
    return audit[0].totals


def groups_of(totals: Sequence[AuditTotals]) -> list[str]:
    """The groups present, in a fixed reading order."""
    order = ["walking", "walking, bracing", "walking, stepping", "wheels", "wheels, bracing",
             "wheels, stepping", "steering"]
    present = {g for t in totals for g, _ in t.charge}
    return [g for g in order if g in present]
