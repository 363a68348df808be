"""The compiled physics step: the wheel-soil model of every wheel and every joint drive in
one call (ROS-free).

:class:`CompiledStep` wraps ``exoter_core.world._step_kernel`` (C, built by ``make setup``), the
compiled form of :meth:`exoter_core.world.soil.WheelSoilModel.step_wheel` (the lumped Bekker /
Janosi-Hanamoto model of soil.py), :meth:`exoter_core.world.ground.Ground.at` (on a bent ground
with the centreline projection of :meth:`exoter_core.centreline.Centreline.project`) and
:meth:`exoter_core.world.drives.DriveBank.update` (Eq. 1 of drives.py, the paper's Eqs. 7-8
with the physical rotor and gear). It computes the same floating-point operations in the same
order, so the simulation gives the same numbers to the last bit as the Python reference
(tests/test_step_kernel.py). One physics step of the simulation through pybullet is::

    links = getLinkStates(wheels)            # pybullet, one call
    forces, speeds = step.step(links, joints, dt)
    applyExternalForce x 2 per loaded wheel  # pybullet has no batched form
    setJointMotorControlArray(speeds)        # one call
    stepSimulation()
    joints = getJointStates(drives)          # one call, read by the next step

:meth:`CompiledStep.run` does the same steps with the pybullet I/O in C as well
(``_bullet_io.c``): the same commands through Bullet's C API, which pybullet's functions call,
on a physics client handle of the same simulation that pybullet gives a plugin (pybullet's
``loadPlugin``: the extension is its own plugin, ``_exoter_step``). The server then receives
the same commands with the same numbers, so the two give the same simulation to the last bit
(tests/test_step_kernel.py), without a Python object per value: one command per force, as
pybullet sends them (Bullet 3.2.7 misplaces all but the first force of a batched command), and
the joint states of step k come with the link states of step k + 1 (one state request;
nothing changes the state between the two). A disconnected simulation's handle is cleared
(the plugin's exitPlugin), so a run after it fails with a clear error. A DIRECT connection
uses it, on a straight ground or a bent one (its centreline's pieces are handed to the kernel:
:meth:`StepKernel.set_centreline`; ``ground_in_kernel`` False keeps the lookup in Python, the
reference the tests compare with); pybullet's GUI runs its physics server in another thread.

The drive state lives in the :class:`~exoter_core.world.drives.DriveBank`'s arrays (updated in
place), the soil state in this object's.
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from typing import Any

import numpy as np
import pybullet as pb

from exoter_core.config import SoilModelConfig
from exoter_core.world.drives import LOSSLESS_GEAR, PAPER_EQ8, PHYSICAL, STICK_SPEED, DriveBank
from exoter_core.world.ground import Ground
from exoter_core.world.soil import CONTACT_ROW, SoilParams, WheelContact

try:
    from exoter_core.world import _step_kernel
    from exoter_core.world._step_kernel import StepKernel
except ImportError as exc:  # a source tree without its build step
    raise ImportError(
        "exoter_core.world._step_kernel (the compiled physics step, "
        "exoter_core/world/_step_kernel.c) is not built: run `make setup` (or `colcon build`, "
        "or `pip install -e src/exoter_core`)"
    ) from exc

MODEL_CODES = {PHYSICAL: 0, PAPER_EQ8: 1, LOSSLESS_GEAR: 2}

# pybullet's rows: getLinkStates(computeLinkVelocity=1) per wheel, getJointStates per drive
LinkStates = tuple[Any, ...]
JointStates = Sequence[tuple[Any, ...]] | None
Forces = tuple[Any, ...]  # per wheel: None, or (at_contact, contact_point, at_axle, centre)

# the extension as a pybullet plugin: its entry points are initPlugin_exoter_step, ...
PLUGIN_POSTFIX = "_exoter_step"
# run()'s timers, in its order (step_breakdown)
RUN_PARTS = ("state", "soil", "drives", "forces", "motor_targets", "step_simulation",
             "joint_states")
# the plugin hands its client handle over through one static slot: one hand-over at a time
_HANDOVER = threading.Lock()


class CompiledStep:
    """The soil state of ``n_wheels`` wheels and the kernel over them and ``drives``.

    ``rcm_walk``: per wheel, the index among the drives of its leg's walking joint (the
    remote centre of motion: a wheel's joint target is its drive speed less the walking
    joint's velocity, sim.py).
    """

    def __init__(self, n_wheels: int, radius: float, width: float, model: SoilModelConfig,
                 segment_soil: list[SoilParams], ground: Ground, drives: DriveBank,
                 rcm_walk: Sequence[int] | np.ndarray, ground_in_kernel: bool = True) -> None:
        self.shear = np.zeros((n_wheels, 2))  # the shear displacement j per wheel
        self.resistance = np.zeros(n_wheels)  # the compaction travel state s per wheel
        self.contacts = np.zeros((n_wheels, CONTACT_ROW))
        self.ground = ground
        # the kernel looks the ground up itself (a straight one, or a bent one whose
        # centreline it is given below); else Python does, per wheel and step
        self.straight = ground.centreline is None or ground_in_kernel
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
        self.bullet_plugin: int | None = None  # the plugin's id while attached (run)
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
        if ground.centreline is not None and ground_in_kernel:
            pieces = np.array([(p.s0, p.length, p.x0, p.y0, p.heading0, p.turn)
                               for p in ground.centreline.pieces], dtype=float)
            sin, cos = ground.slope_sin_cos()
            self._centreline = (pieces, np.array(sin, dtype=float), np.array(cos, dtype=float))
            self._kernel.set_centreline(*self._centreline)

    # -- the whole step in C ------------------------------------------------------------------
    def attach_bullet(self, client: int, body: int, wheel_links: Sequence[int],
                      joints: Sequence[int], max_forces: Sequence[float]) -> bool:
        """Do the pybullet I/O of :meth:`run` in C, on simulation ``client`` (DIRECT) and rover
        ``body``: ``wheel_links`` per wheel, ``joints`` per drive (with ``max_forces``, the
        motors' force limits). False, leaving the pybullet path, on a straight-ground-less
        set-up or a pybullet this extension does not match (its plugin refused, or the first
        state read differs from pybullet's own)."""
        if not self.straight:
            return False
        if pb.getConnectionInfo(physicsClientId=client).get("connectionMethod") != pb.DIRECT:
            return False  # the GUI's physics server runs in another thread
        dofs = tuple(pb.getJointInfo(body, j, physicsClientId=client)[4] for j in joints)
        with _HANDOVER:
            plugin = pb.loadPlugin(_step_kernel.__file__, PLUGIN_POSTFIX, physicsClientId=client)
            if plugin < 0:
                return False
            pb.executePluginCommand(plugin, physicsClientId=client)
            try:
                self._kernel.attach_bullet(pb.__file__, body, tuple(wheel_links),
                                           tuple(joints), dofs,
                                           tuple(float(f) for f in max_forces))
            except RuntimeError:  # a pybullet without this C API: its functions, then
                pb.unloadPlugin(plugin, physicsClientId=client)
                return False
        self.bullet_plugin = plugin
        self._checked = (client, body, tuple(wheel_links), tuple(joints))
        if not self.reads_match():
            self.detach_bullet()
            return False
        return True

    def reads_match(self) -> bool:
        """Whether the C reads give pybullet's numbers now (the check of the declarations in
        _bullet_io.c against the loaded pybullet; at attach time the rover is at rest, so
        ExoterSim checks again once it has moved)."""
        client, body, wheel_links, joints = self._checked
        return self._reads_match(client, body, wheel_links, joints)

    def _reads_match(self, client: int, body: int, wheel_links: Sequence[int],
                     joints: Sequence[int]) -> bool:
        """Whether the C reads give pybullet's numbers here (a check of the declarations in
        _bullet_io.c against the loaded pybullet): a zero-step run reads the joint states."""
        links, velocity, torque = self._kernel.read_state()
        py_links = pb.getLinkStates(body, list(wheel_links), 1, 1, client)
        py_joints = pb.getJointStates(body, list(joints), client)
        return (links == tuple(tuple(row[4:8]) for row in py_links)
                and velocity == tuple(s[1] for s in py_joints)
                and torque == tuple(s[3] for s in py_joints))

    def detach_bullet(self) -> None:
        """Back to the pybullet path (before the simulation disconnects: the handle dies with
        it)."""
        self._kernel.detach_bullet()
        self.bullet_plugin = None

    @property
    def in_c(self) -> bool:
        """Whether :meth:`run` is available (the pybullet I/O in C)."""
        return self.bullet_plugin is not None

    def run(self, n: int, dt: float, timers: np.ndarray | None = None) -> None:
        """``n`` whole physics steps in C (after :meth:`attach_bullet`); ``timers``: None or
        len(RUN_PARTS) float64 accumulating each part's seconds."""
        self.drives.step_dt = dt
        self._kernel.run(n, dt, timers)

    def take_joints(self, joints: JointStates) -> None:
        """The pybullet path's last getJointStates of the drives, for the next step (the
        drives' arrays keep the last step's input until then)."""
        self._kernel.take_joints(joints)

    def transmitted_torques(self) -> tuple[float, ...]:
        """The drives' motor torques after the last step (getJointStates [3]; 0 before the
        first), whichever path stepped."""
        return self._kernel.transmitted_torques()

    def step(self, links: LinkStates, joints: JointStates, dt: float) -> tuple[Forces, list[float]]:
        """One physics step of the soil model and the drives: (forces per wheel, the joint
        velocity targets). ``joints``: getJointStates after the last step (the gear's
        transmitted torques and the joint velocities), None before the first."""
        self.drives.step_dt = dt
        if self.straight:
            return self._kernel.step(links, joints, dt)
        at = self.ground.at
        grounds = [at(s[4][0], s[4][1]) for s in links]
        return self._kernel.step(links, joints, dt, grounds)

    def soil(self, links: LinkStates, dt: float, grounds: list[Any] | None = None) -> Forces:
        """The soil half of :meth:`step` (the benchmark's breakdown, the tests); ``grounds``
        per wheel (height, normal, segment), None to look them up (a straight ground)."""
        if grounds is None and not self.straight:
            grounds = [self.ground.at(s[4][0], s[4][1]) for s in links]
        if grounds is None:
            return self._kernel.soil(links, dt)
        return self._kernel.soil(links, dt, grounds)

    def drive(self, joints: JointStates, dt: float) -> list[float]:
        """The drive half of :meth:`step`: the joint velocity targets."""
        self.drives.step_dt = dt
        return self._kernel.drives(joints, dt)

    def wheel_contacts(self) -> list[WheelContact]:
        """The last step's contact of each wheel."""
        return [WheelContact.from_row(row) for row in self.contacts.tolist()]
