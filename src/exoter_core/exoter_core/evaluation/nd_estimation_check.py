"""How well the normal-driving estimator does with the onboard sensors (issue 12).

Per terrain, slope and seed: a 17 s normal-driving run (the mode campaign's protocol) with
the planner and the slip estimator's pipeline on the sensors of a profile; the estimates from
t = 5 s (steady speed, as Table 4) against the ground truth of the same run: Eq. 1 with the
true wheel and body speeds (horizontal displacement, as the BLM table's slip) and Eq. 6
solved for rho with the true mean wheel torque and the true slope. The estimator never sees
the truth; this module is evaluation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.runs import run_planned
from exoter_core.metrics import driving_figures
from exoter_core.onboard.estimation.estimator_inputs import tick_input
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND
from exoter_core.onboard.estimation.slip_estimation import rolling_resistance_eq6
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import NORMAL_DRIVING
from exoter_core.protocols import MODE_RUN_S
from exoter_core.sensors.profile import SensorProfile
from exoter_core.world.sim import SimSettings

STEADY_AFTER_S = 5.0  # as the mode campaign and Table 4


@dataclass(frozen=True)
class NdCheck:
    terrain: int
    slope_deg: float
    seed: int
    sigma_true: float
    rho_true: float
    estimates: int  # valid estimates from STEADY_AFTER_S on
    sigma_mean: float
    rho_mean: float
    slope_mean_deg: float
    sigma_rms_error: float  # of the single estimates
    rho_rms_error: float
    slope_rms_error_deg: float
    sigma_std_mean: float  # the estimator's own 1-sigma, mean over the estimates

    def row(self) -> dict[str, Any]:
        return {k: (round(v, 5) if isinstance(v, float) else v)
                for k, v in self.__dict__.items()}


def nd_check_task(config: ProjectConfig, profile: SensorProfile,
                  task: tuple[int, float, int]) -> NdCheck:
    terrain, slope, seed = task
    run = run_planned(config, terrain, slope, NORMAL_DRIVING, MODE_RUN_S, SimSettings(seed=seed),
                      sensors=profile)
    pipeline = EstimatorPipeline(config.rover)
    est = []
    for readings, out in zip(run.readings, run.outputs, strict=True):
        for vo in readings.vo:
            pipeline.add_visual_odometry(vo)
        est += [e for e in pipeline.update(tick_input(readings, out.state))
                if e.source == SOURCE_ND and e.valid and e.t >= STEADY_AFTER_S]
    rover = config.rover
    steady = run.samples.window(STEADY_AFTER_S)
    truth = driving_figures(steady, rover.wheel_radius, rover.wheel_normal_load)
    torque = float(np.mean(steady.wheel_effort))
    rho_true = rolling_resistance_eq6(torque, math.radians(slope), 0.0, rover)
    nan = math.nan

    def rms(values: list[float]) -> float:
        return float(np.sqrt(np.mean(np.square(values)))) if values else nan

    sig = [e.sigma for e in est]
    rho = [e.rho for e in est]
    slo = [e.slope_deg for e in est]
    return NdCheck(
        terrain, slope, seed, truth.sigma, rho_true, len(est),
        float(np.mean(sig)) if est else nan, float(np.mean(rho)) if est else nan,
        float(np.mean(slo)) if est else nan,
        rms([s - truth.sigma for s in sig]), rms([r - rho_true for r in rho]),
        rms([s - slope for s in slo]),
        float(np.mean([e.sigma_std for e in est])) if est else nan)


def summarise(checks: list[NdCheck]) -> dict[str, Any]:
    """Per terrain and slope (over the seeds): the mean estimate's error and the single
    estimates' rms error, and the estimator's own mean 1-sigma."""
    cells: dict[tuple[int, float], list[NdCheck]] = {}
    for c in checks:
        cells.setdefault((c.terrain, c.slope_deg), []).append(c)
    out = []
    for (terrain, slope), cs in sorted(cells.items()):
        out.append({
            "terrain": terrain, "slope_deg": slope, "seeds": len(cs),
            "sigma_true": round(float(np.mean([c.sigma_true for c in cs])), 4),
            "sigma_mean_error": round(float(np.mean([abs(c.sigma_mean - c.sigma_true)
                                                     for c in cs])), 4),
            "sigma_rms_error": round(float(np.sqrt(np.mean([c.sigma_rms_error ** 2
                                                            for c in cs]))), 4),
            "sigma_std_reported": round(float(np.mean([c.sigma_std_mean for c in cs])), 4),
            "rho_true": round(float(np.mean([c.rho_true for c in cs])), 4),
            "rho_mean_error": round(float(np.mean([abs(c.rho_mean - c.rho_true)
                                                   for c in cs])), 4),
            "rho_rms_error": round(float(np.sqrt(np.mean([c.rho_rms_error ** 2
                                                          for c in cs]))), 4),
            "slope_rms_error_deg": round(float(np.sqrt(np.mean([c.slope_rms_error_deg ** 2
                                                                for c in cs]))), 3),
        })
    return {"cells": out}
