"""The compiled physics step: the wheel-soil model of every wheel and every joint drive in
one call (ROS-free).

:class:`CompiledStep` wraps ``exoter_core._step_kernel`` (C, built by ``make setup``), the
compiled form of :meth:`exoter_core.soil.WheelSoilModel.step_wheel` (the lumped Bekker /
Janosi-Hanamoto model of soil.py), :meth:`exoter_core.ground.Ground.at` on a straight ground
and :meth:`exoter_core.drives.DriveBank.update` (Eq. 1 of drives.py, the paper's Eqs. 7-8
with the physical rotor and gear). It computes the same floating-point operations in the same
order, so the simulation gives the same numbers to the last bit as the Python reference
(tests/test_step_kernel.py). One physics step of the simulation is then::

    links = getLinkStates(wheels)            # pybullet, one call
    forces, speeds = step.step(links, joints, dt)
    applyExternalForce x 2 per loaded wheel  # pybullet has no batched form
    setJointMotorControlArray(speeds)        # one call
    stepSimulation()
    joints = getJointStates(drives)          # one call, read by the next step

The drive state lives in the :class:`~exoter_core.drives.DriveBank`'s arrays (updated in
place), the soil state in this object's.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from exoter_core.config import SoilModelConfig
from exoter_core.drives import LOSSLESS_GEAR, PAPER_EQ8, PHYSICAL, STICK_SPEED, DriveBank
from exoter_core.ground import Ground
from exoter_core.soil import CONTACT_ROW, SoilParams, WheelContact

try:
    from exoter_core._step_kernel import StepKernel
except ImportError as exc:  # a source tree without its build step
    raise ImportError(
        "exoter_core._step_kernel (the compiled physics step, exoter_core/_step_kernel.c) is "
        "not built: run `make setup` (or `colcon build`, or `pip install -e src/exoter_core`)"
    ) from exc

MODEL_CODES = {PHYSICAL: 0, PAPER_EQ8: 1, LOSSLESS_GEAR: 2}

# pybullet's rows: getLinkStates(computeLinkVelocity=1) per wheel, getJointStates per drive
LinkStates = tuple
JointStates = Sequence[tuple] | None
Forces = tuple  # per wheel: None, or (at_contact, contact_point, at_axle, centre)


class CompiledStep:
    """The soil state of ``n_wheels`` wheels and the kernel over them and ``drives``.

    ``rcm_walk``: per wheel, the index among the drives of its leg's walking joint (the
    remote centre of motion: a wheel's joint target is its drive speed less the walking
    joint's velocity, sim.py).
    """

    def __init__(self, n_wheels: int, radius: float, width: float, model: SoilModelConfig,
                 segment_soil: list[SoilParams], ground: Ground, drives: DriveBank,
                 rcm_walk: Sequence[int]) -> None:
        self.shear = np.zeros((n_wheels, 2))  # the shear displacement j per wheel
        self.resistance = np.zeros(n_wheels)  # the compaction travel state s per wheel
        self.contacts = np.zeros((n_wheels, CONTACT_ROW))
        self.ground = ground
        self.straight = ground.centreline is None  # else the ground is looked up in Python
        soil = np.array([(p.bekker_modulus, p.shear_coeff, p.creep) for p in segment_soil],
                        dtype=float)
        rows = ground.segment_rows()
        starts = np.array([r[0] for r in rows[1:]], dtype=float)
        self._arrays = (soil, np.array([r[1:] for r in rows], dtype=float), starts)
        constants = (radius, width, model.normal_stiffness, model.normal_damping,
                     model.sinkage_exponent, model.min_contact_length,
                     model.shear_modulus_per_patch, model.resistance_build_distance,
                     STICK_SPEED)
        self.drives = drives
        self._act_velocity = np.zeros(len(drives.target))
        self._kernel = StepKernel(
            constants, MODEL_CODES[drives.model], tuple(int(i) for i in rcm_walk),
            self.shear.reshape(-1), self.resistance, self.contacts.reshape(-1),
            soil.reshape(-1), self._arrays[1].reshape(-1), starts,
            drives.target, drives.rotor_speed, drives.integral, drives.motor_torque,
            drives.charge, drives.speed_before, drives.load, self._act_velocity,
            drives.kp, drives.ki, drives.max_motor_torque, drives.inertia,
            drives.bare_rotor_inertia, drives.friction_driving, drives.friction_backdriven,
            drives.current_per_torque)

    def step(self, links: LinkStates, joints: JointStates, dt: float) -> tuple[Forces, list]:
        """One physics step of the soil model and the drives: (forces per wheel, the joint
        velocity targets). ``joints``: getJointStates after the last step (the gear's
        transmitted torques and the joint velocities), None before the first."""
        self.drives.step_dt = dt
        if self.straight:
            return self._kernel.step(links, joints, dt)
        at = self.ground.at
        grounds = [at(s[4][0], s[4][1]) for s in links]
        return self._kernel.step(links, joints, dt, grounds)

    def soil(self, links: LinkStates, dt: float, grounds: list | None = None) -> Forces:
        """The soil half of :meth:`step` (the benchmark's breakdown, the tests); ``grounds``
        per wheel (height, normal, segment), None to look them up (a straight ground)."""
        if grounds is None and not self.straight:
            grounds = [self.ground.at(s[4][0], s[4][1]) for s in links]
        if grounds is None:
            return self._kernel.soil(links, dt)
        return self._kernel.soil(links, dt, grounds)

    def drive(self, joints: JointStates, dt: float) -> list:
        """The drive half of :meth:`step`: the joint velocity targets."""
        self.drives.step_dt = dt
        return self._kernel.drives(joints, dt)

    def wheel_contacts(self) -> list[WheelContact]:
        """The last step's contact of each wheel."""
        return [WheelContact.from_row(row) for row in self.contacts.tolist()]
