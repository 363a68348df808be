"""The paper's slip-estimation experiment (Section 5.2, Table 5, Figs. 13-14), in-process.

For each terrain and speed increment k: a 20.6 s wheel-walking run on flat ground with an
accelerated step every ``every`` full steps; the estimator (Eqs. 18-22) turns each
accelerated step into an estimate; the run's estimate is the mean over its valid steps.
:func:`analyse_slip_campaign` turns the runs into Table 5 (the CLI writes it).
The true slip is the terrain's flat normal-driving slip measured with the Table 4 protocol
(:func:`exoter_core.evaluation.calibration.measure_flat_nd`) on the same configuration.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig, with_accelerated_steps
from exoter_core.evaluation.calibration import measure_flat_nd
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.estimation.estimator_inputs import tick_input
from exoter_core.onboard.estimation.slip_correction import (
    LinearCorrection,
    SlipCorrection,
    fit_line,
    leave_one_out,
)
from exoter_core.onboard.estimation.slip_estimate import SOURCE_WW, SlipEstimate
from exoter_core.onboard.estimation.slip_estimation import turning_radius_eq21
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.planning.gait import WHEEL_WALKING
from exoter_core.protocols import SLIP_ACCELERATED_EVERY, SLIP_RUN_S, SLIP_SPEED_FACTORS
from exoter_core.sensors.profile import IDEAL, SensorProfile, load_sensor_profile
from exoter_core.world.sim import SimSettings

PAPER_SPEED_FACTORS = SLIP_SPEED_FACTORS
PAPER_RUN_S = SLIP_RUN_S


@dataclass(frozen=True)
class SlipRun:
    terrain: int
    speed_factor: float
    steps: list[SlipEstimate]  # the pipeline's step estimates, uncorrected (Eq. 20)
    seed: int = 0

    @property
    def valid(self) -> list[SlipEstimate]:
        return [s for s in self.steps if s.valid]

    @property
    def sigma_est(self) -> float:
        v = self.valid
        return float(np.mean([s.sigma for s in v])) if v else math.nan

    @property
    def turn_radius(self) -> float:
        v = [s.turn_radius_m for s in self.valid]
        return float(np.mean(v)) if v else math.nan

    @property
    def turn_radius_measured(self) -> float:
        v = [s.turn_radius_measured_m for s in self.valid]
        return float(np.median(v)) if v else math.nan


def run_slip_estimation(config: ProjectConfig, terrain: int, factor: float,
                        duration: float = PAPER_RUN_S, every: int = SLIP_ACCELERATED_EVERY,
                        settings: SimSettings | None = None,
                        sensors: SensorProfile | None = None,
                        estimator: Mapping[str, Any] | None = None) -> SlipRun:
    """One wheel-walking run with accelerated steps; the estimator's pipeline (uncorrected:
    Eq. 20) fed every control tick with the sensors of ``sensors`` (None: ``ideal``) and their
    visual odometry as it is delivered (it only reads the run, so it runs over the recorded
    ticks)."""
    cfg = with_accelerated_steps(config, factor, every)
    profile = sensors if sensors is not None else load_sensor_profile(cfg.config_dir, IDEAL)
    run = run_planned(cfg, terrain, 0.0, WHEEL_WALKING, duration, settings, sensors=profile)
    pipeline = EstimatorPipeline(cfg.rover, **dict(estimator or {}))
    steps: list[SlipEstimate] = []
    for readings, out in zip(run.readings, run.outputs, strict=True):
        for vo in readings.vo:
            pipeline.add_visual_odometry(vo)
        steps.extend(e for e in pipeline.update(tick_input(readings, out.state))
                     if e.source == SOURCE_WW)
    seed = settings.seed if settings is not None else 0
    return SlipRun(terrain, factor, steps, seed)


def true_slip_task(config: ProjectConfig, terrain: int) -> float:
    """One campaign task: the terrain's flat normal-driving slip (Eq. 1), the reference."""
    return measure_flat_nd(config, terrain).sigma


def slip_run_task(config: ProjectConfig, duration: float, every: int,
                  sensors: SensorProfile | None, task: tuple[int, float, int]) -> SlipRun:
    """One campaign task: :func:`run_slip_estimation` on (terrain, speed factor k, seed)."""
    terrain, factor, seed = task
    return run_slip_estimation(config, terrain, factor, duration, every,
                               SimSettings(seed=seed), sensors)


SLIP_ROW_COLUMNS = ("terrain", "speed_factor", "sigma_true", "sigma_est", "error",
                    "turn_radius_m")


@dataclass(frozen=True)
class SlipCampaignResult:
    """The campaign's tables (rows of :data:`SLIP_ROW_COLUMNS`), correction lines, summary."""

    rows: list[dict[str, Any]]  # leave-one-terrain-out corrected estimates (Table 5)
    rows_eq20: list[dict[str, Any]]  # the raw Eq. 20 estimates
    lines: dict[float, LinearCorrection]  # per k: the line fitted on all terrains
    summary: dict[str, Any]  # per table: per factor max error and turning radius, the best factor


def analyse_slip_campaign(config: ProjectConfig, terrains: list[int], factors: list[float],
                          true_slips: list[float], runs: list[SlipRun]) -> SlipCampaignResult:
    """Table 5 from the runs: per k and terrain the estimate (corrected leave-one-terrain-out,
    and raw Eq. 20), its error against the true flat slip, and the turning radius of
    Eqs. 21-22 with that estimate; per k the correction line over all terrains; the best
    factor (smallest max error, then the largest turning radius)."""
    truth = dict(zip(terrains, true_slips, strict=True))
    raw = {(r.terrain, r.speed_factor): r for r in runs}
    speed, half_track = config.locomotion.planned_body_speed, config.rover.wheel_y
    rows: list[dict[str, Any]] = []
    rows_eq20: list[dict[str, Any]] = []
    lines: dict[float, LinearCorrection] = {}
    for k in factors:
        raw_k = {t: raw[t, k].sigma_est for t in terrains}
        loo = leave_one_out(raw_k, truth, k)
        finite_t = [t for t in terrains if math.isfinite(raw_k[t])]
        if len(finite_t) >= 2:
            lines[k] = fit_line([raw_k[t] for t in finite_t], [truth[t] for t in finite_t], k)
        for t in terrains:
            for table, est in ((rows, loo[t]), (rows_eq20, raw_k[t])):
                # Eqs. 21-22 with this row's slip estimate
                radius = (turning_radius_eq21(speed, k, min(max(est, 0.0), 1.0), half_track)
                          if math.isfinite(est) else math.nan)
                table.append({"terrain": t, "speed_factor": k, "sigma_true": round(truth[t], 5),
                              "sigma_est": round(est, 5), "error": round(abs(est - truth[t]), 5),
                              "turn_radius_m": round(radius, 4)})
    summary: dict[str, Any] = {}
    for label, table in (("corrected_loo", rows), ("eq20", rows_eq20)):
        per_k = {}
        for k in factors:
            sel = [r for r in table if r["speed_factor"] == k]
            errs = [r["error"] for r in sel]
            per_k[str(k)] = {
                "max_error": max(errs) if all(math.isfinite(e) for e in errs) else math.nan,
                "turn_radius_m": float(min(r["turn_radius_m"] for r in sel)),
                # odometry, per step: includes the side gait's own yaw oscillation
                "turn_radius_measured_median_m": float(sorted(
                    raw[r["terrain"], k].turn_radius_measured for r in sel)[len(sel) // 2]),
            }
        best = min(per_k, key=lambda k: (per_k[k]["max_error"], -per_k[k]["turn_radius_m"]))
        summary[label] = {"per_factor": per_k, "best_factor": float(best),
                          "best_max_error": per_k[best]["max_error"],
                          "best_turn_radius_m": per_k[best]["turn_radius_m"]}
    summary["sigma_true"] = {str(t): truth[t] for t in terrains}
    return SlipCampaignResult(rows, rows_eq20, lines, summary)


def analyse_slip_seeds(config: ProjectConfig, terrains: list[int], factors: list[float],
                       true_slips: list[float], runs: list[SlipRun]
                       ) -> tuple[dict[int, SlipCampaignResult], dict[str, Any]]:
    """Table 5 over several seeds (sensor noise and initial heading): each seed's campaign
    analysed on its own (:func:`analyse_slip_campaign`, its own leave-one-terrain-out lines),
    then per speed factor the mean and the max error over every terrain and seed, and the
    mean reported 1-sigma of the steps' Eq. 20 slip (what the estimator claims of itself)
    beside the spread of the runs' errors."""
    seeds = sorted({r.seed for r in runs})
    per_seed = {s: analyse_slip_campaign(config, terrains, factors, true_slips,
                                         [r for r in runs if r.seed == s]) for s in seeds}
    summary: dict[str, Any] = {"seeds": seeds}
    for label in ("corrected_loo", "eq20"):
        per_k = {}
        for k in factors:
            errs = [row["error"] for res in per_seed.values()
                    for row in (res.rows if label == "corrected_loo" else res.rows_eq20)
                    if row["speed_factor"] == k]
            finite = [e for e in errs if math.isfinite(e)]
            stds = [s.sigma_std for r in runs if r.speed_factor == k for s in r.valid
                    if math.isfinite(s.sigma_std)]
            per_k[str(k)] = {
                "mean_error": float(np.mean(finite)) if finite else math.nan,
                "max_error": max(finite) if len(finite) == len(errs) and finite else math.nan,
                "runs": len(errs),
                "runs_without_estimate": len(errs) - len(finite),
                "mean_step_sigma_std": float(np.mean(stds)) if stds else math.nan,
            }
        best = min(per_k, key=lambda k: (per_k[k]["max_error"]
                                         if math.isfinite(per_k[k]["max_error"]) else math.inf))
        summary[label] = {"per_factor": per_k, "best_factor": float(best),
                          "best_max_error": per_k[best]["max_error"],
                          "best_mean_error": per_k[best]["mean_error"]}
    return per_seed, summary


def errors_with_lines(rows_eq20: list[dict[str, Any]],
                      correction: SlipCorrection) -> dict[str, dict[str, Any]]:
    """Per speed factor, the mean and max error of the runs' Eq. 20 estimates (rows of
    ``slip_estimation_eq20.csv``) corrected with ``correction``'s lines: what the online
    estimator, which uses the installed lines, would have reported."""
    errs: dict[float, list[float]] = {}
    for row in rows_eq20:
        k = float(row["speed_factor"])
        line = correction.for_factor(k)
        raw = float(row["sigma_est"])
        if line is None or not math.isfinite(raw):
            continue
        errs.setdefault(k, []).append(abs(line.apply(raw) - float(row["sigma_true"])))
    return {str(k): {"mean_error": float(np.mean(v)), "max_error": float(max(v)),
                     "runs": len(v)} for k, v in sorted(errs.items())}
