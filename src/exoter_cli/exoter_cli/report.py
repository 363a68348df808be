"""Measurements of a run, from what a rover's sensors and ground truth give.

Shared by the in-process run and the run over DDS, so both print the same figures.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.metrics import rolling_resistance, slip_ratio
from exoter_core.onboard.estimation.slip_estimation import yaw_of


@dataclass(frozen=True)
class RunReport:
    duration: float
    distance: float
    mean_speed: float
    steady_speed: float
    heading_drift_deg_per_m: float
    wheel_speed: float
    sigma: float
    rho: float
    mean_current: float | None  # None where the run has no current measurement
    charge: float | None

    @property
    def charge_per_metre(self) -> float | None:
        if self.charge is None:
            return None
        return self.charge / self.distance if self.distance > 1e-6 else math.inf


def run_report(config: ProjectConfig, times: np.ndarray, positions: np.ndarray,
               orientations: np.ndarray, wheel_angles: np.ndarray, wheel_efforts: np.ndarray,
               currents: np.ndarray | None, charge: float | None,
               steady_after: float = 5.0) -> RunReport:
    """Figures over a run sampled at the control rate (arrays indexed by sample)."""
    r, fn = config.rover.wheel_radius, config.rover.wheel_normal_load
    duration = float(times[-1] - times[0])
    distance = float(np.linalg.norm(positions[-1, :2] - positions[0, :2]))
    steady = times >= times[0] + min(steady_after, duration / 2)
    st = times[steady]
    span = float(st[-1] - st[0]) if len(st) > 1 else 0.0
    steady_dist = float(np.linalg.norm(positions[steady][-1, :2] - positions[steady][0, :2]))
    steady_speed = steady_dist / span if span > 0 else 0.0
    wheel_speed = (float(np.mean(wheel_angles[steady][-1] - wheel_angles[steady][0])) * r / span
                   if span > 0 else 0.0)
    drift = math.degrees(yaw_of(orientations[-1]) - yaw_of(orientations[0]))
    return RunReport(
        duration=duration,
        distance=distance,
        mean_speed=distance / duration if duration > 0 else 0.0,
        steady_speed=steady_speed,
        heading_drift_deg_per_m=drift / distance if distance > 1e-6 else 0.0,
        wheel_speed=wheel_speed,
        sigma=slip_ratio(wheel_speed, steady_speed) if wheel_speed > 1e-9 else math.nan,
        rho=rolling_resistance(float(np.mean(wheel_efforts[steady])), r, fn),
        mean_current=float(np.mean(currents)) if currents is not None else None,
        charge=charge,
    )


def print_run_report(rep: RunReport) -> None:
    print(f"  distance {rep.distance:.3f} m in {rep.duration:.1f} s: mean speed "
          f"{rep.mean_speed:.4f} m/s, steady speed {rep.steady_speed:.4f} m/s, heading drift "
          f"{rep.heading_drift_deg_per_m:+.3f} deg/m")
    print(f"  steady wheel speed {rep.wheel_speed:.4f} m/s: slip ratio (Eq. 1) {rep.sigma:.4f},"
          f" rolling resistance (Eq. 2) {rep.rho:.4f} (both meaningful in normal driving)")
    if rep.mean_current is None or rep.charge is None:
        print("  motor current: not measured in this run")
        return
    print(f"  motor current: mean {rep.mean_current:.3f} A, charge {rep.charge:.2f} A s, "
          f"{rep.charge_per_metre:.2f} A s/m")
