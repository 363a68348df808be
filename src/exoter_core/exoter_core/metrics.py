"""Terramechanic figures from recorded run samples: Eq. 1 slip, Eq. 2 rolling resistance."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def slip_ratio(wheel_speed: float, body_speed: float) -> float:
    """Eq. 1: sigma = (v_d - v_r) / v_d, v_d the wheels' linear speed, v_r the body's."""
    if wheel_speed == 0.0:
        raise ValueError("slip ratio undefined for zero wheel speed")
    return (wheel_speed - body_speed) / wheel_speed


def rolling_resistance(mean_drive_torque: float, wheel_radius: float, normal_load: float) -> float:
    """Eq. 2 with F_r = tau / r: rho = tau / (r F_N) (how the authors measured Table 4)."""
    return mean_drive_torque / (wheel_radius * normal_load)


@dataclass
class RunSamples:
    """A run sampled at a fixed rate (from the simulation or from a bag)."""

    t: np.ndarray  # (T,)
    base_position: np.ndarray  # (T,3)
    wheel_position: np.ndarray  # (T,6) rad
    wheel_effort: np.ndarray  # (T,6) N m
    total_current: np.ndarray  # (T,) A
    charge: np.ndarray  # (T,) A s, cumulative
    base_orientation: np.ndarray | None = None  # (T,4) xyzw, where the source keeps it

    def window(self, t_start: float) -> RunSamples:
        m = self.t >= t_start - 1e-9
        q = self.base_orientation
        return RunSamples(self.t[m], self.base_position[m], self.wheel_position[m],
                          self.wheel_effort[m], self.total_current[m], self.charge[m],
                          q[m] if q is not None else None)


@dataclass(frozen=True)
class DrivingFigures:
    wheel_speed: float  # m/s, v_d = r * mean wheel rate
    body_speed: float  # m/s, ground-truth displacement / time (horizontal)
    sigma: float
    rho: float
    mean_current: float  # A
    distance: float  # m


def driving_figures(samples: RunSamples, wheel_radius: float, normal_load: float) -> DrivingFigures:
    """Eq. 1 and Eq. 2 over a whole sample window, as the authors computed Table 4."""
    duration = samples.t[-1] - samples.t[0]
    if duration <= 0.0:
        raise ValueError("need at least two samples spanning a positive time")
    wheel_rate = float(np.mean(samples.wheel_position[-1] - samples.wheel_position[0])) / duration
    v_d = wheel_radius * wheel_rate
    disp = samples.base_position[-1, :2] - samples.base_position[0, :2]
    distance = float(np.linalg.norm(disp))
    v_r = distance / duration
    tau = float(np.mean(samples.wheel_effort))
    return DrivingFigures(
        wheel_speed=v_d,
        body_speed=v_r,
        sigma=slip_ratio(v_d, v_r),
        rho=rolling_resistance(tau, wheel_radius, normal_load),
        mean_current=float(np.mean(samples.total_current)),
        distance=distance,
    )
