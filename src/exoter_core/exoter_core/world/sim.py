"""ExoTeR simulation: pybullet multibody dynamics + the wheel-soil model + drives.

ROS-free. The simulation node wraps this class; campaigns and tests call it
in-process. Bullet does the multibody dynamics of the rover (no collision
shapes); the ground acts only through the wheel-soil model's forces (soil.py) applied every
physics step. The soil model and the drives run compiled, one call per physics step
(:mod:`exoter_core.world.physics_step`).
"""

from __future__ import annotations

import math
import os
import tempfile
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pybullet as pb

from exoter_core.config import ConfigError, ProjectConfig
from exoter_core.geometry import quat_conjugate, rotate
from exoter_core.rover_model import build_urdf, joint_sets, wheel_link
from exoter_core.world.drives import DriveBank
from exoter_core.world.ground import Ground
from exoter_core.world.physics_step import RUN_PARTS, CompiledStep
from exoter_core.world.soil import SoilParams, WheelContact

MAX_BODY_SPEED = 5.0  # m/s; anything faster is a physics blow-up for this rover


class CommandError(ValueError):
    """A joint command names an unknown joint or carries a non-finite value."""


class SimulationDiverged(RuntimeError):
    """The physics produced non-finite or absurd state."""


@dataclass(frozen=True)
class SimSettings:
    physics_rate_hz: float = 500.0
    gui: bool = False
    seed: int = 0
    settle_time_s: float = 0.0  # simulated before t = 0 with all drives holding still
    # The seed draws the rover's initial heading from N(0, initial_yaw_std_deg): no real
    # rover starts perfectly aligned, and repeated runs of a campaign differ by it.
    initial_yaw_std_deg: float = 1.0

    def validate(self) -> None:
        if not (math.isfinite(self.physics_rate_hz) and 100.0 <= self.physics_rate_hz <= 20000.0):
            raise ConfigError(
                f"physics_rate_hz must be in [100, 20000], got {self.physics_rate_hz}"
            )
        if not (math.isfinite(self.settle_time_s) and 0.0 <= self.settle_time_s <= 60.0):
            raise ConfigError(f"settle_time_s must be in [0, 60], got {self.settle_time_s}")
        if not (math.isfinite(self.initial_yaw_std_deg) and 0 <= self.initial_yaw_std_deg <= 90):
            raise ConfigError(
                f"initial_yaw_std_deg must be in [0, 90], got {self.initial_yaw_std_deg}")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int) or self.seed < 0:
            raise ConfigError(f"seed must be a non-negative integer, got {self.seed!r}")


@dataclass
class SimState:
    t: float
    joint_names: list[str]
    position: np.ndarray
    velocity: np.ndarray
    effort: np.ndarray
    base_position: np.ndarray
    base_orientation_xyzw: np.ndarray
    base_linear_velocity_world: np.ndarray
    base_angular_velocity_world: np.ndarray
    imu_orientation_xyzw: np.ndarray
    imu_angular_velocity: np.ndarray
    imu_linear_acceleration: np.ndarray
    drive_names: list[str] = field(default_factory=list)
    drive_current: np.ndarray = field(default_factory=lambda: np.zeros(0))  # |I|, A
    drive_current_signed: np.ndarray = field(default_factory=lambda: np.zeros(0))  # I, A
    drive_charge: np.ndarray = field(default_factory=lambda: np.zeros(0))


class ExoterSim:
    """One ExoTeR on one ground. ``advance`` steps it; ``state`` reads it."""

    def __init__(self, config: ProjectConfig, terrain_id: int = 1, slope_deg: float = 0.0,
                 settings: SimSettings | None = None, ground: Ground | None = None) -> None:
        self.config = config
        self.settings = settings or SimSettings()
        self.settings.validate()
        if ground is None:
            config.terrain(terrain_id)  # raises on an unknown id
            ground = Ground.uniform(terrain_id, slope_deg)
        for tid in ground.terrain_ids:
            config.terrain(int(tid))
        self.ground = ground
        self.dt = 1.0 / self.settings.physics_rate_hz
        rover = config.rover
        self.rover = rover
        self.joints = joint_sets(rover)
        self._rng = np.random.default_rng(self.settings.seed)

        self._client = pb.connect(pb.GUI if self.settings.gui else pb.DIRECT)
        if self._client < 0:
            raise RuntimeError("pybullet could not connect (GUI needs a display)")
        c = self._client
        pb.resetSimulation(physicsClientId=c)
        pb.setGravity(0.0, 0.0, -rover.gravity, physicsClientId=c)
        pb.setTimeStep(self.dt, physicsClientId=c)
        pb.setPhysicsEngineParameter(deterministicOverlappingPairs=1, physicsClientId=c)
        self._body = self._load_rover(ground)

        n_joints = pb.getNumJoints(self._body, physicsClientId=c)
        index = {}
        link_index = {}
        for j in range(n_joints):
            info = pb.getJointInfo(self._body, j, physicsClientId=c)
            index[info[1].decode().strip()] = j
            link_index[info[12].decode().strip()] = j
        self._joint_index = index
        self._link_index = link_index
        self._base_link = pb.getBodyInfo(self._body, physicsClientId=c)[0].decode()
        self.joint_names: list[str] = list(self.joints.all)
        self._all_idx = [index[n] for n in self.joint_names]
        self._act_names = list(self.joints.actuated)
        self._act_idx = [index[n] for n in self._act_names]
        self._act_pos = {n: i for i, n in enumerate(self._act_names)}
        self._passive_idx = [index[n] for n in self.joints.passive]
        self._wheel_links = [link_index[wheel_link(leg)] for leg in ("fl", "fr", "ml", "mr", "rl",
                                                                    "rr")]
        for j in range(-1, n_joints):
            pb.changeDynamics(self._body, j, linearDamping=0.0, angularDamping=0.0,
                              physicsClientId=c)
        for j in self._passive_idx:
            pb.changeDynamics(self._body, j, jointDamping=rover.bogie_damping, physicsClientId=c)
        pb.setJointMotorControlArray(self._body, self._passive_idx, pb.VELOCITY_CONTROL,
                                     targetVelocities=[0.0] * len(self._passive_idx),
                                     forces=[0.0] * len(self._passive_idx), physicsClientId=c)

        drives = ([rover.wheel_drive] * len(self.joints.wheels)
                  + [rover.walking_drive] * len(self.joints.walking)
                  + [rover.steering_drive] * len(self.joints.steering))
        self.drives = DriveBank(drives, rover.velocity_loop_bandwidth,
                                rover.velocity_loop_integral_ratio, rover.gear_max_torque_factor,
                                rover.drive_model)
        # Remote centre of motion (DESIGN.md section 4): ExoTeR's leg linkage keeps the wheel
        # frame's orientation as the leg swings, so a wheel drive turns the wheel relative to
        # the body, not relative to the leg. The URDF tree has no closed chain, so the wheel
        # joint is driven at (wheel drive speed - walking joint speed) and reported as
        # (URDF wheel angle + walking angle): the wheel angle relative to the RCM-held frame.
        n_wheels = len(self.joints.wheels)
        self._rcm_walk = np.array([self._act_pos[n] for n in self.joints.walking])
        self._rcm_all_wheel = np.array([self.joint_names.index(n) for n in self.joints.wheels])
        self._rcm_all_walk = np.array([self.joint_names.index(n) for n in self.joints.walking])
        self._n_wheels = n_wheels
        segment_soil = [SoilParams.from_terrain(config.terrains[int(t)], config.soil_model)
                        for t in ground.terrain_ids]
        self._physics = CompiledStep(n_wheels, rover.wheel_radius, rover.wheel_width,
                                     config.soil_model, segment_soil, ground, self.drives,
                                     self._rcm_walk)
        # a step observer's post-step joint states
        self._observed_joints: tuple[Any, ...] | None = None
        # the pybullet I/O in C (physics_step.CompiledStep.run) where it applies: a DIRECT
        # connection (the ground, straight or bent, looked up in C); else pybullet's functions
        # from Python
        if not self.settings.gui:
            self._physics.attach_bullet(c, self._body, self._wheel_links, self._act_idx,
                                        self.drives.gear_limit)
        self.time = 0.0
        self._steps = 0
        self._imu_acceleration = np.zeros(3)
        # called after every physics step (the current audit); None in normal runs
        self.step_observer: Callable[[ExoterSim], None] | None = None
        self._joint_axes: dict[tuple[int, ...], np.ndarray] = {}
        if self.settings.settle_time_s > 0.0:
            self._run_steps(int(round(self.settings.settle_time_s / self.dt)))
            self.time = 0.0
            self._steps = 0
            self.drives.charge[:] = 0.0
            if self._physics.in_c and not self._physics.reads_match():  # moved: a real check
                raise RuntimeError(
                    f"pybullet {pb.__file__}: the compiled step's reads through Bullet's C API "
                    "differ from pybullet's own (exoter_core/world/_bullet_io.c declares pybullet "
                    "3.2.7's API, which requirements.txt pins)")

    # -- set-up -------------------------------------------------------------------------------
    def _load_rover(self, ground: Ground) -> int:
        """The rover on the ground it starts on: base_link's ground point at x = y = 0, the
        body tilted with the slope there and ``nominal_base_height`` above the ground along
        its normal. (On a course whose first segment starts behind x = 0 and climbs, the
        ground at x = 0 is above the profile's origin; placing the rover for a ground through
        the origin buried it: it slid back, or the physics blew up at the first step.)"""
        c = self._client
        urdf = build_urdf(self.rover)
        fd, path = tempfile.mkstemp(suffix=".urdf", prefix="exoter_")
        try:
            with os.fdopen(fd, "w") as f:
                f.write(urdf)
            ground_z, _normal, first = ground.at(0.0, 0.0)
            alpha = math.radians(ground.segments[first].slope_deg)
            yaw = math.radians(self._rng.normal(0.0, self.settings.initial_yaw_std_deg))
            h = self.rover.nominal_base_height
            pos = (-h * math.sin(alpha), 0.0, ground_z + h * math.cos(alpha))
            slope_q = pb.getQuaternionFromEuler((0.0, -alpha, 0.0))
            yaw_q = pb.getQuaternionFromEuler((0.0, 0.0, yaw))
            _, orn = pb.multiplyTransforms((0, 0, 0), slope_q, (0, 0, 0), yaw_q)
            body = pb.loadURDF(path, pos, orn, useFixedBase=False,
                               flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=c)
        finally:
            os.unlink(path)
        return body

    # -- commands -----------------------------------------------------------------------------
    @property
    def actuated_joint_names(self) -> list[str]:
        return list(self._act_names)

    def set_velocity_targets(self, targets: Mapping[str, float]) -> None:
        """Set joint velocity targets (rad/s) by name; the whole command is checked first."""
        checked = {}
        for name, value in targets.items():
            if name not in self._act_pos:
                if name in self.joints.passive:
                    raise CommandError(f"joint '{name}' is passive and cannot be commanded")
                raise CommandError(f"unknown joint '{name}'")
            v = float(value)
            if not math.isfinite(v):
                raise CommandError(f"non-finite velocity {value} for joint '{name}'")
            checked[self._act_pos[name]] = v
        for i, v in checked.items():
            self.drives.target[i] = v

    # -- stepping -----------------------------------------------------------------------------
    def advance(self, duration_s: float) -> None:
        """Simulate ``duration_s`` seconds (rounded to whole physics steps)."""
        n = int(round(duration_s / self.dt))
        v_before = pb.getBaseVelocity(self._body, physicsClientId=self._client)[0]
        self._run_steps(n)
        v_after = self._check_finite()
        if n > 0:  # the IMU's acceleration: the mean over this advance
            self._imu_acceleration = (np.array(v_after) - np.array(v_before)) / (n * self.dt)

    def _run_steps(self, n: int) -> None:
        if self._physics.in_c and self.step_observer is None:
            self._physics.run(n, self.dt)
            self._steps += n
            self.time = self._steps * self.dt
            return
        c, body = self._client, self._body
        dt = self.dt
        wheel_links = self._wheel_links
        act_idx = self._act_idx
        gear_limit = list(self.drives.gear_limit)
        physics = self._physics.step
        # pybullet's calls with positional arguments (their keyword order): parsing keywords
        # costs about a third of a call
        get_links, get_joints = pb.getLinkStates, pb.getJointStates
        apply, world = pb.applyExternalForce, pb.WORLD_FRAME
        motors, velocity_control = pb.setJointMotorControlArray, pb.VELOCITY_CONTROL
        step = pb.stepSimulation
        joints = None  # the kernel holds the drives' joint states after the last step
        try:
            for _ in range(n):
                # (body, links, computeLinkVelocity, computeForwardKinematics, physicsClientId)
                links = get_links(body, wheel_links, 1, 1, c)
                forces, speeds = physics(links, joints, dt)
                for link, f in zip(wheel_links, forces, strict=True):
                    if f is not None:  # (body, link, forceObj, posObj, flags, physicsClientId)
                        apply(body, link, f[0], f[1], world, c)
                        apply(body, link, f[2], f[3], world, c)
                motors(body, act_idx, velocity_control, targetVelocities=speeds,
                       forces=gear_limit, physicsClientId=c)
                step(c)
                joints = get_joints(body, act_idx, c)
                self._steps += 1
                if self.step_observer is not None:
                    # the drives' arrays keep this step's inputs (the audit reads them); the
                    # new joint states go to the next step
                    self._observed_joints = joints
                    self.time = self._steps * dt
                    self.step_observer(self)
        finally:  # also when the observer raises: the kernel goes on from the last step
            self._observed_joints = None
            if joints is not None:
                self._physics.take_joints(joints)
            self.time = self._steps * dt

    def step_breakdown(self, n: int) -> dict[str, float]:
        """Run ``n`` physics steps with a timer around each part; seconds per step of each
        (physics_step.RUN_PARTS): the I/O (``state``, the link states read, with the joint
        states of the step before in C; ``forces``, the external forces; ``motor_targets``;
        ``joint_states``, in C only the last step's), ``soil`` and ``drives`` (the compiled
        step's two halves), ``step_simulation``; ``total``, the wall time of the instrumented
        loop (its remainder is the loop and the timers themselves); ``in_c``, 1.0 when the I/O
        ran in C (CompiledStep.run), 0.0 through pybullet's functions. For ``exoter bench
        sim``: the same physics as :meth:`advance`, the timers aside; the simulation goes on
        from where it leaves it."""
        if self._physics.in_c:
            timers = np.zeros(len(RUN_PARTS))
            start = time.perf_counter()
            self._physics.run(n, self.dt, timers)
            total = time.perf_counter() - start
            self._steps += n
            parts = dict(zip(RUN_PARTS, timers.tolist(), strict=True))
        else:
            total, parts = self._python_step_breakdown(n)
        self.time = self._steps * self.dt
        self._check_finite()
        out = {key: value / max(n, 1) for key, value in parts.items()}
        out["total"] = total / max(n, 1)
        out["in_c"] = 1.0 if self._physics.in_c else 0.0
        return out

    def _python_step_breakdown(self, n: int) -> tuple[float, dict[str, float]]:
        c, body, dt = self._client, self._body, self.dt
        wheel_links, act_idx = self._wheel_links, self._act_idx
        gear_limit = list(self.drives.gear_limit)
        physics = self._physics
        world, velocity_control = pb.WORLD_FRAME, pb.VELOCITY_CONTROL
        clock = time.perf_counter
        parts = dict.fromkeys(RUN_PARTS, 0.0)
        joints = None
        start = clock()
        for _ in range(n):
            t0 = clock()
            links = pb.getLinkStates(body, wheel_links, 1, 1, c)
            t1 = clock()
            forces = physics.soil(links, dt)
            t2 = clock()
            speeds = physics.drive(joints, dt)
            t3 = clock()
            for link, f in zip(wheel_links, forces, strict=True):
                if f is not None:
                    pb.applyExternalForce(body, link, f[0], f[1], world, c)
                    pb.applyExternalForce(body, link, f[2], f[3], world, c)
            t4 = clock()
            pb.setJointMotorControlArray(body, act_idx, velocity_control,
                                         targetVelocities=speeds, forces=gear_limit,
                                         physicsClientId=c)
            t5 = clock()
            pb.stepSimulation(c)
            t6 = clock()
            joints = pb.getJointStates(body, act_idx, c)
            t7 = clock()
            for key, a, b in (("state", t0, t1), ("soil", t1, t2), ("drives", t2, t3),
                              ("forces", t3, t4), ("motor_targets", t4, t5),
                              ("step_simulation", t5, t6), ("joint_states", t6, t7)):
                parts[key] += b - a
            self._steps += 1
        total = clock() - start
        if joints is not None:
            physics.take_joints(joints)
        return total, parts

    def _check_finite(self) -> tuple[float, float, float]:
        """Raise SimulationDiverged on a non-finite or absurd state; the base's linear
        velocity (world) otherwise."""
        v, w = pb.getBaseVelocity(self._body, physicsClientId=self._client)
        pos, _ = pb.getBasePositionAndOrientation(self._body, physicsClientId=self._client)
        if not all(math.isfinite(x) for x in (*v, *w, *pos)):
            raise SimulationDiverged(f"non-finite rover state at t = {self.time:.3f} s")
        speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
        if speed > MAX_BODY_SPEED:
            raise SimulationDiverged(
                f"body speed {speed:.2f} m/s > {MAX_BODY_SPEED} m/s at "
                f"t = {self.time:.3f} s (physics blow-up)"
            )
        return v

    def _base_velocity(self) -> tuple[np.ndarray, np.ndarray]:
        v, w = pb.getBaseVelocity(self._body, physicsClientId=self._client)
        return np.array(v), np.array(w)

    # -- reading ------------------------------------------------------------------------------
    def state(self) -> SimState:
        """The current state (read-only: calling it changes nothing)."""
        c, body = self._client, self._body
        js = pb.getJointStates(body, self._all_idx, physicsClientId=c)
        position = np.array([s[0] for s in js])
        velocity = np.array([s[1] for s in js])
        position[self._rcm_all_wheel] += position[self._rcm_all_walk]
        velocity[self._rcm_all_wheel] += velocity[self._rcm_all_walk]
        effort = np.zeros(len(js))
        # the gear's transmitted torques after the last step (getJointStates [3]; zero before
        # the first): the kernel keeps them for the next step (the drives' load is the last
        # step's input); a step observer is given them itself
        observed = self._observed_joints
        transmitted = np.array(self._physics.transmitted_torques() if observed is None
                               else [s[3] for s in observed])
        effort[: len(self._act_idx)] = self.drives.joint_effort(transmitted)
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=c)
        v, w = self._base_velocity()
        q = np.array(orn)[None, :]
        q_inv = quat_conjugate(q)
        specific_force = self._imu_acceleration + np.array([0.0, 0.0, self.rover.gravity])
        return SimState(
            t=self.time,
            joint_names=list(self.joint_names),
            position=position,
            velocity=velocity,
            effort=effort,
            base_position=np.array(pos),
            base_orientation_xyzw=np.array(orn),
            base_linear_velocity_world=v,
            base_angular_velocity_world=w,
            imu_orientation_xyzw=np.array(orn),
            imu_angular_velocity=rotate(q_inv, w[None, :])[0],
            imu_linear_acceleration=rotate(q_inv, specific_force[None, :])[0],
            drive_names=list(self._act_names),
            drive_current=self.drives.current.copy(),
            drive_current_signed=self.drives.signed_current,
            drive_charge=self.drives.charge.copy(),
        )

    def joint_frames(self, names: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """World positions (n, 3) and unit axes (n, 3) of the named joints, now."""
        c, body = self._client, self._body
        idx = [self._joint_index[n] for n in names]
        links = pb.getLinkStates(body, idx, computeForwardKinematics=1, physicsClientId=c)
        pos = np.array([s[4] for s in links])
        orn = np.array([s[5] for s in links])
        key = tuple(idx)
        if key not in self._joint_axes:
            self._joint_axes[key] = np.array(
                [pb.getJointInfo(body, j, physicsClientId=c)[13] for j in idx], float)
        return pos, rotate(orn, self._joint_axes[key])

    def link_poses(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Every link's frame in the world now: name -> (position (3,), orientation xyzw (4,)),
        base_link first (the URDF's link frames: the visuals of rover_model.link_visuals sit in
        them)."""
        c, body = self._client, self._body
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=c)
        out = {self._base_link: (np.array(pos), np.array(orn))}
        names = list(self._link_index)
        states = pb.getLinkStates(body, [self._link_index[n] for n in names],
                                  computeForwardKinematics=1, physicsClientId=c)
        for name, st in zip(names, states, strict=True):
            out[name] = (np.array(st[4]), np.array(st[5]))
        return out

    @property
    def wheel_contacts(self) -> list[WheelContact]:
        """The last step's contact of each wheel (fl..rr)."""
        return self._physics.wheel_contacts()

    def bare_step_benchmark(self, n: int) -> None:
        """Step Bullet alone ``n`` times (no soil model, no drives, no I/O), for benchmarks.

        The state is restored afterwards, so the simulation can go on.
        """
        c = self._client
        saved = pb.saveState(physicsClientId=c)
        for _ in range(n):
            pb.stepSimulation(physicsClientId=c)
        pb.restoreState(saved, physicsClientId=c)
        pb.removeState(saved, physicsClientId=c)

    def close(self) -> None:
        if self._client >= 0:
            physics = getattr(self, "_physics", None)
            if physics is not None and physics.in_c:  # its client handle dies with the link
                physics.detach_bullet()
            pb.disconnect(physicsClientId=self._client)
            self._client = -1

    def __enter__(self) -> ExoterSim:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown
            pass
