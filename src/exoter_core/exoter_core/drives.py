"""Joint drives: DC motor + gear with reflected rotor inertia and a velocity loop.

Each actuated joint is driven through a rigid gear by a rotor whose inertia
seen at the joint is J_r = J_m G^2 (Table 2): 0.20 kg m^2 at a wheel and
1.57 kg m^2 at a walking joint, far above the links' own inertia. The rotor
speed is a state integrated here,

    J_r d(omega_r)/dt = tau_m - tau_load,

where tau_m is the motor torque at the joint side (velocity PI loop, limited
to tau_max = k I_max G e) and tau_load is the torque the gear transmitted to
the link in the last physics step (read back from Bullet). Bullet keeps the
joint at the rotor speed with a stiff velocity constraint (the rigid gear).
This is stable because J_r dominates the inertia the joint sees.

Motor current (DESIGN.md section 6): I = |tau_m| / (G e k); the paper's
Eqs. 7/17 write tau k e / G, which is not dimensionally a current.
"""

from __future__ import annotations

import numpy as np

from exoter_core.config import DriveConfig


class DriveBank:
    """A vector of joint drives sharing one update."""

    def __init__(self, drives: list[DriveConfig], bandwidth: float, integral_ratio: float,
                 gear_factor: float) -> None:
        self.inertia = np.array([d.reflected_inertia for d in drives])
        self.max_torque = np.array([d.max_torque for d in drives])
        self.gear_limit = gear_factor * self.max_torque
        self.current_per_torque = np.array(
            [1.0 / (d.gear_ratio * d.efficiency * d.torque_constant) for d in drives]
        )
        self.kp = bandwidth * self.inertia
        self.ki = self.kp * bandwidth * integral_ratio
        n = len(drives)
        self.rotor_speed = np.zeros(n)
        self.integral = np.zeros(n)
        self.motor_torque = np.zeros(n)
        self.target = np.zeros(n)
        self.charge = np.zeros(n)  # A s, integrated |I|

    def update(self, load_torque: np.ndarray, dt: float) -> np.ndarray:
        """Advance the rotors by ``dt`` given the last transmitted torque; return rotor speeds."""
        err = self.target - self.rotor_speed
        unclamped = self.kp * err + self.integral
        tau = np.clip(unclamped, -self.max_torque, self.max_torque)
        # anti-windup: integrate only while not saturated in the direction of the error
        saturated = (tau != unclamped) & (np.sign(err) == np.sign(unclamped))
        self.integral = np.where(saturated, self.integral, self.integral + self.ki * err * dt)
        self.motor_torque = tau
        self.rotor_speed = self.rotor_speed + dt * (tau - load_torque) / self.inertia
        self.charge += self.current * dt
        return self.rotor_speed

    @property
    def current(self) -> np.ndarray:
        """Motor currents I = |tau_m| / (G e k), A."""
        return np.abs(self.motor_torque) * self.current_per_torque
