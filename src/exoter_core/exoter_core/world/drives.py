"""Joint drives: DC motor, rotor, lossy gear and a velocity loop (audited in issue 13).

``physical`` (the default). Each actuated joint is driven by a DC motor (torque constant k)
through a gear of ratio G and efficiency e (Table 2). All torques are referred to the joint.

* The motor's electromagnetic torque is u = G k I. The velocity PI loop commands it, limited
  by the drive's current limit: |u| <= G k I_max.
* The rotor sits on the motor side of the gear. Its inertia seen at the joint is
  J_r = J_m G^2 (0.20 kg m^2 at a wheel, 1.57 kg m^2 at a walking joint). Accelerating it
  takes J_m G theta_dd / k of current, and no gear efficiency enters (the rotor's torque
  does not pass through the gear).
* The gear loses power to tooth friction: Coulomb friction whose magnitude is proportional
  to the transmitted torque tau (the gear's output torque, read back from Bullet's
  rigid-gear constraint). The loss depends on the direction of the power flow, as in
  Modelica's LossyGear (Pelchen, Schweiger and Otter, "Modeling and simulating the
  efficiency of gearboxes and of planetary gearboxes", 2nd Modelica Conference, 2002) and
  Simscape Driveline's gears with a forward and a backward efficiency:

      J_r d(omega)/dt = u - tau - c |tau| sign(omega)                                   (1)

  with c = c_f = 1/e - 1 when the motor drives the load (tau omega > 0) and
  c = c_back = 1 - e_back when the load drives the gear back (tau omega < 0).
  - Driving, the motor supplies tau / e (DESIGN.md section 6).
  - Back-driven, it supplies e_back tau. The data sheet gives e only; e_back = e (the default,
    Modelica's and Simscape's constant efficiency) is what a multi-stage planetary gearhead
    comes close to: with Coulomb friction in each of n stages of efficiency e^(1/n), the
    back-driving efficiency is (2 - e^(-1/n))^n, 0.42 for e = 0.49 over 4 stages, 0.54 for
    e = 0.6 over 3. A single worm-like mesh would give 2 - 1/e, self-locking below e = 0.5;
    ``backdrive_efficiency`` in config/rover.yaml sets e_back per drive (<= 0: self-locking).
  - At rest the gear sticks while -c(-) |tau| <= u - tau <= c(+) |tau| (Karnopp's stick-slip
    model, "Computer simulation of stick-slip friction in mechanical dynamic systems",
    ASME J. Dyn. Sys. Meas. Control 107, 1985), c(+-) the coefficient of a motion in that
    direction, so a locked wheel or a braced joint holds its load with e_back tau of motor
    torque (nothing through a self-locking gear).
* The motor current is I = |u| / (G k). The current flows whether the motor drives or
  brakes (the winding current, which the drive senses). Its integral is the charge.

At rest with a steady load, a PI loop holds whatever torque its integrator had reached when
the joint stopped; that is what a real velocity-controlled drive does too.

``paper_eq8``: the paper's Eq. 8 taken literally. The joint's inertia term is J_m theta_dd
with J_m the bare rotor's 4.36 g cm^2: no G^2, so the rotor is negligible and the joint
follows its velocity target ideally, up to the joint torque limit tau_max = G e k I_max. The
current is I = |tau + J_m theta_dd| / (G e k) in every quadrant. This is the paper's
Eqs. 7 and 17, with the physical units (DESIGN.md section 6). It is an option, so that a
user can run the paper's assumption beside the physical model.

``lossless_gear``: the model up to issue 12, kept to show what the audit changed. The rotor
equation has no gear friction, J_r d(omega)/dt = tau_m - tau, with |tau_m| <= G e k I_max,
and the current is I = |tau_m| / (G e k): the efficiency divides the rotor's torque too, and
a locked or back-driven joint pays 1/e of its load.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from exoter_core.config import DRIVE_MODELS, DriveConfig

PHYSICAL, PAPER_EQ8, LOSSLESS_GEAR = DRIVE_MODELS
STICK_SPEED = 1e-6  # rad/s at the joint: below this a rotor counts as at rest (Karnopp 1985)


@dataclass
class DriveStep:
    """One physics step's torques, referred to the joint. With ``physical``,
    motor = rotor + load + friction holds exactly, per drive (the last two are derived only
    when asked for: the current audit asks, a normal run does not)."""

    motor: np.ndarray  # u, the motor's torque (G k I, signed)
    load: np.ndarray  # tau, what the gear transmitted to the joint (one step old)
    _speed_before: np.ndarray
    _speed_after: np.ndarray
    _inertia: np.ndarray  # J_r (physical, lossless_gear) or J_m (paper_eq8)
    _dt: float
    _lossy: bool  # physical: the gear has friction

    @property
    def rotor(self) -> np.ndarray:
        """J d(omega)/dt over the step."""
        return self._inertia * (self._speed_after - self._speed_before) / self._dt

    @property
    def friction(self) -> np.ndarray:
        """The gear's friction torque (Eq. 1; the stick torque at rest)."""
        if not self._lossy:
            return np.zeros_like(self.motor)
        return self.motor - self.load - self.rotor


class DriveBank:
    """A vector of joint drives sharing one update."""

    def __init__(self, drives: list[DriveConfig], bandwidth: float, integral_ratio: float,
                 gear_factor: float, model: str = PHYSICAL) -> None:
        if model not in DRIVE_MODELS:
            raise ValueError(f"unknown drive model {model!r}; known: {list(DRIVE_MODELS)}")
        self.model = model
        gear = np.array([d.gear_ratio for d in drives])
        eff = np.array([d.efficiency for d in drives])
        k = np.array([d.torque_constant for d in drives])
        self.inertia = np.array([d.reflected_inertia for d in drives])  # J_r = J_m G^2
        self.bare_rotor_inertia = np.array([d.rotor_inertia for d in drives])  # J_m
        self.max_torque = np.array([d.max_torque for d in drives])  # G e k I_max, driving
        self.max_motor_torque = np.array([d.gear_ratio * d.torque_constant * d.max_current
                                          for d in drives])  # G k I_max
        self.friction_driving = 1.0 / eff - 1.0  # c_f of Eq. 1
        # c_back of Eq. 1
        self.friction_backdriven = 1.0 - np.array([d.backdrive_efficiency for d in drives])
        if model == LOSSLESS_GEAR:
            self.gear_limit = gear_factor * self.max_torque
            self.max_motor_torque = self.max_torque.copy()
            self.torque_per_current = gear * eff * k
        elif model == PHYSICAL:
            # the gear is rigid up to this multiple of tau_max (Bullet's constraint limit)
            self.gear_limit = gear_factor * self.max_torque
            self.torque_per_current = gear * k  # I = |u| / (G k)
        else:  # the joint itself is the velocity source, limited to tau_max
            self.gear_limit = self.max_torque.copy()
            self.max_motor_torque = self.max_torque.copy()
            self.torque_per_current = gear * eff * k  # I = |tau| / (G e k)
        self.current_per_torque = 1.0 / self.torque_per_current
        self.kp = bandwidth * self.inertia
        self.ki = self.kp * bandwidth * integral_ratio
        n = len(drives)
        # The state, updated in place (the compiled step, exoter_core.world._step_kernel, holds
        # these arrays): rotor speeds, the PI integrators, the motor torques, the targets,
        # the charge; and the last update's rotor speeds before it and its load torques.
        self.rotor_speed = np.zeros(n)
        self.integral = np.zeros(n)
        self.motor_torque = np.zeros(n)  # u (physical), tau + J_m theta_dd (paper_eq8)
        self.target = np.zeros(n)
        self.charge = np.zeros(n)  # A s, integrated |I|
        self.speed_before = np.zeros(n)
        self.load = np.zeros(n)
        self.step_dt: float | None = None  # the last update's dt; None before the first

    @property
    def last_step(self) -> DriveStep | None:
        """The last update's torques (copies), or None before the first."""
        if self.step_dt is None:
            return None
        inertia = self.bare_rotor_inertia if self.model == PAPER_EQ8 else self.inertia
        return DriveStep(self.motor_torque.copy(), self.load.copy(), self.speed_before.copy(),
                         self.rotor_speed.copy(), inertia, self.step_dt,
                         self.model == PHYSICAL)

    def update(self, load_torque: np.ndarray, dt: float) -> np.ndarray:
        """Advance the rotors by ``dt`` given the last transmitted torque; return rotor speeds.

        The reference form of the drive step: the simulation runs its compiled form
        (exoter_core.world._step_kernel, the same operations; tests/test_step_kernel.py)."""
        load = np.array(load_torque, dtype=float)
        omega = self.rotor_speed.copy()
        if self.model == PAPER_EQ8:
            new = self.target.copy()
            u = load + self.bare_rotor_inertia * (new - omega) / dt
        else:
            err = self.target - omega
            unclamped = self.kp * err + self.integral
            u = np.clip(unclamped, -self.max_motor_torque, self.max_motor_torque)
            # anti-windup: integrate only while not saturated in the direction of the error
            saturated = (u != unclamped) & (np.sign(err) == np.sign(unclamped))
            self.integral[:] = np.where(saturated, self.integral,
                                        self.integral + self.ki * err * dt)
            new = (self._rotor_step(omega, u, load, dt) if self.model == PHYSICAL
                   else omega + dt * (u - load) / self.inertia)
        self.speed_before[:] = omega
        self.load[:] = load
        self.step_dt = dt
        self.motor_torque[:] = u
        self.rotor_speed[:] = new
        self.charge += self.current * dt
        return self.rotor_speed

    def _rotor_step(self, omega: np.ndarray, u: np.ndarray, load: np.ndarray,
                    dt: float) -> np.ndarray:
        """Eq. 1 over one step from rotor speeds ``omega``, with the gear sticking at rest
        (Karnopp)."""
        net = u - load
        # the friction of a motion in the + and in the - direction: driving the load when
        # the motion goes the way tau pushes, back-driven when it goes against it
        drv, back, size = self.friction_driving, self.friction_backdriven, np.abs(load)
        f_plus = np.where(load > 0.0, drv, back) * size
        f_minus = np.where(load < 0.0, drv, back) * size
        j = self.inertia
        # from rest (Karnopp's window: |omega| below STICK_SPEED counts as rest), the gear
        # breaks away only if the net torque exceeds the friction it can hold that way
        resting = np.abs(omega) <= STICK_SPEED
        away = np.where(net > f_plus, (net - f_plus) / j,
                        np.where(net < -f_minus, (net + f_minus) / j, 0.0))
        # moving: kinetic friction against the motion; if the rotor reaches zero within the
        # step, the rest of the step starts from rest
        accel = (net - np.where(omega > 0.0, f_plus, -f_minus)) / j
        new = omega + dt * accel
        crosses = ~resting & (np.sign(new) != np.sign(omega))
        if crosses.any():  # where it crosses, accel != 0 (it changed the sign of omega)
            t_zero = np.zeros_like(omega)
            t_zero[crosses] = -omega[crosses] / accel[crosses]
            new = np.where(crosses, (dt - t_zero) * away, new)
        return np.where(resting, dt * away, new)

    @property
    def current(self) -> np.ndarray:
        """Motor currents |I|, A: |u| / (G k) (physical), |u| / (G e k) (the others)."""
        return np.abs(self.motor_torque) * self.current_per_torque

    @property
    def signed_current(self) -> np.ndarray:
        """Motor currents with their sign (the direction of the motor's torque), A."""
        return self.motor_torque / self.torque_per_current

    def joint_effort(self, transmitted: np.ndarray) -> np.ndarray:
        """The torque on each joint (``SimState.effort``): what the gear transmitted
        (``transmitted``, the latest step's), or, with ``lossless_gear``, the motor torque
        at the joint side as that model reported it."""
        if self.model == LOSSLESS_GEAR:
            return self.motor_torque.copy()
        return np.array(transmitted, dtype=float, copy=True)
