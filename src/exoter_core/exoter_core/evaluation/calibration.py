"""Calibration of the soil parameters to the paper's Table 4.

For each terrain: steady normal driving on flat ground at the planned speed,
sigma by Eq. 1 and rho by Eq. 2 measured exactly as the authors did
(:func:`exoter_core.metrics.driving_figures`); the two soil parameters of the
terrain (Bekker modulus k -> rho, shear strength coefficient mu -> sigma) are
fitted so that the simulated figures match Table 4.

The fit inverts the steady-state of the soil model analytically (below) and
corrects that inversion by what the full simulation measures, until the
simulation is within tolerance. Only these two parameters per terrain change.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from exoter_core.config import ConfigError, ProjectConfig, TerrainConfig
from exoter_core.evaluation.runs import RunSpec, run_normal_driving
from exoter_core.metrics import DrivingFigures, driving_figures
from exoter_core.world.sim import SimSettings
from exoter_core.world.soil import bekker_sinkage, compaction_resistance


@dataclass(frozen=True)
class SteadyRollingModel:
    """Steady flat rolling of one wheel under the mean load F_N, from the soil model.

    rho(k) = R_c(z(F_N)) / F_N (Bekker). For the shear state at steady rolling
    with slip sigma and rim speed v: j = (sigma v - c F) L / (2 v) and K = kappa L,
    so with F = rho F_N the Janosi law gives
    sigma = c rho F_N / v - 2 kappa ln(1 - rho / mu).
    """

    config: ProjectConfig

    def rho(self, bekker_modulus: float) -> float:
        r, m = self.config.rover, self.config.soil_model
        fn = r.wheel_normal_load
        z = bekker_sinkage(fn, bekker_modulus, m.sinkage_exponent, r.wheel_width,
                           2 * r.wheel_radius)
        return compaction_resistance(z, bekker_modulus, m.sinkage_exponent, r.wheel_width) / fn

    def modulus_for_rho(self, rho: float) -> float:
        """Invert :meth:`rho` (rho ~ k^(-1/(2n+1)), monotonic) by bisection in log k."""
        lo, hi = math.log(1.0), math.log(1e14)
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            if self.rho(math.exp(mid)) > rho:
                lo = mid
            else:
                hi = mid
        return math.exp(0.5 * (lo + hi))

    def creep_slip(self, terrain: TerrainConfig, rho: float) -> float:
        r, m = self.config.rover, self.config.soil_model
        speed = self.config.locomotion.planned_body_speed
        return m.creep_scale * terrain.vortex_slip * rho * r.wheel_normal_load / speed

    def sigma(self, terrain: TerrainConfig, rho: float, mu: float) -> float:
        if rho >= mu:
            return 1.0
        kappa = self.config.soil_model.shear_modulus_per_patch
        return self.creep_slip(terrain, rho) - 2.0 * kappa * math.log(1.0 - rho / mu)

    def mu_for_sigma(self, terrain: TerrainConfig, rho: float, sigma: float,
                     bounds: tuple[float, float]) -> float:
        kappa = self.config.soil_model.shear_modulus_per_patch
        janosi = sigma - self.creep_slip(terrain, rho)
        if janosi <= 0.0:
            return bounds[1]
        mu = rho / -math.expm1(-janosi / (2.0 * kappa))
        return min(max(mu, bounds[0]), bounds[1])


@dataclass(frozen=True)
class TerrainCalibration:
    terrain_id: int
    bekker_modulus: float
    shear_strength_coeff: float
    measured: DrivingFigures
    sigma_paper: float
    rho_paper: float
    iterations: int

    @property
    def sigma_error(self) -> float:
        return self.measured.sigma - self.sigma_paper

    @property
    def rho_error(self) -> float:
        return self.measured.rho - self.rho_paper

    @property
    def accepted(self) -> bool:
        """Acceptance of issue 2: |d sigma| <= 0.03, |d rho| <= max(10 %, 0.005)."""
        return (abs(self.sigma_error) <= 0.03
                and abs(self.rho_error) <= max(0.1 * self.rho_paper, 0.005))

    def as_json(self) -> dict[str, Any]:
        return {
            "id": self.terrain_id,
            "sigma": round(float(self.measured.sigma), 5),
            "rho": round(float(self.measured.rho), 5),
            "sigma_paper": self.sigma_paper,
            "rho_paper": self.rho_paper,
            "body_speed_mps": round(float(self.measured.body_speed), 5),
            "wheel_speed_mps": round(float(self.measured.wheel_speed), 5),
            "bekker_modulus": float(f"{self.bekker_modulus:.6g}"),
            "shear_strength_coeff": float(f"{self.shear_strength_coeff:.6g}"),
            "iterations": self.iterations,
            "accepted": bool(self.accepted),
        }


def measure_flat_nd(config: ProjectConfig, terrain_id: int,
                    settings: SimSettings | None = None) -> DrivingFigures:
    """Table 4 protocol: steady ND on flat ground; sigma (Eq. 1), rho (Eq. 2)."""
    cal = config.locomotion.calibration
    spec = RunSpec(terrain_id=terrain_id, slope_deg=0.0,
                   wheel_speed_mps=config.locomotion.planned_body_speed,
                   duration_s=cal.run_duration, sample_rate_hz=cal.sample_rate)
    samples = run_normal_driving(config, spec, settings).window(cal.measure_after)
    return driving_figures(samples, config.rover.wheel_radius, config.rover.wheel_normal_load)


def with_terrain_params(config: ProjectConfig, terrain_id: int, bekker_modulus: float,
                        shear_coeff: float) -> ProjectConfig:
    terrains = dict(config.terrains)
    terrains[terrain_id] = replace(terrains[terrain_id], bekker_modulus=bekker_modulus,
                                   shear_strength_coeff=shear_coeff)
    return replace(config, terrains=terrains)


def calibrate_terrain(config: ProjectConfig, terrain_id: int,
                      settings: SimSettings | None = None,
                      log: Callable[[str], None] = lambda _m: None) -> TerrainCalibration:
    """Fit (k, mu) of one terrain so the flat ND run reproduces Table 4."""
    cal = config.locomotion.calibration
    terrain = config.terrain(terrain_id)
    model = SteadyRollingModel(config)
    rho_t, sigma_t = terrain.rho_paper, terrain.sigma_paper
    # targets handed to the analytic inversion, corrected by what the simulation measures
    rho_aim, sigma_aim = rho_t, sigma_t
    k = model.modulus_for_rho(rho_aim)
    mu = model.mu_for_sigma(terrain, rho_t, sigma_aim, cal.shear_coeff_bounds)
    figures = None
    for it in range(1, cal.max_iterations + 1):
        trial = with_terrain_params(config, terrain_id, k, mu)
        figures = measure_flat_nd(trial, terrain_id, settings)
        log(f"terrain {terrain_id} iter {it}: k={k:.4g} mu={mu:.4g} -> "
            f"sigma={figures.sigma:.4f} (paper {sigma_t}) rho={figures.rho:.4f} (paper {rho_t})")
        sigma_ok = abs(figures.sigma - sigma_t) <= cal.sigma_tolerance or (
            mu >= cal.shear_coeff_bounds[1] and figures.sigma <= sigma_t + cal.sigma_tolerance)
        rho_ok = abs(figures.rho / rho_t - 1.0) <= cal.rho_rel_tolerance
        if sigma_ok and rho_ok:
            break
        rho_aim *= rho_t / figures.rho
        sigma_aim += sigma_t - figures.sigma
        k = model.modulus_for_rho(rho_aim)
        mu = model.mu_for_sigma(terrain, rho_t, sigma_aim, cal.shear_coeff_bounds)
    assert figures is not None
    return TerrainCalibration(terrain_id, k, mu, figures, sigma_t, rho_t, it)


_ID_LINE = re.compile(r"^\s*-\s*id:\s*(\d+)\s*$")
_FITTED_LINE = re.compile(r"^(\s*)fitted:\s*\{.*\}\s*$")


def write_fitted_params(path: Path, fitted: dict[int, tuple[float, float]]) -> None:
    """Rewrite the ``fitted:`` line of each calibrated terrain, keeping the file's comments."""
    lines = path.read_text().splitlines(keepends=True)
    current, done = None, set()
    for i, line in enumerate(lines):
        m = _ID_LINE.match(line)
        if m:
            current = int(m.group(1))
            continue
        f = _FITTED_LINE.match(line)
        if f and current in fitted:
            k, mu = fitted[current]
            lines[i] = (f"{f.group(1)}fitted: {{bekker_modulus: {k:.6e}, "
                        f"shear_strength_coeff: {mu:.6f}}}\n")
            done.add(current)
    missing = set(fitted) - done
    if missing:
        raise ConfigError(f"{path}: no 'fitted:' line found for terrain(s) {sorted(missing)}")
    path.write_text("".join(lines))
