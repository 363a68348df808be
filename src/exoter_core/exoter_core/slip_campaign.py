"""The paper's slip-estimation experiment (Section 5.2, Table 5, Figs. 13-14), in-process.

For each terrain and speed increment k: a 20.6 s wheel-walking run on flat ground with an
accelerated step every ``every`` full steps; the estimator (Eqs. 18-22) turns each
accelerated step into an estimate; the run's estimate is the mean over its valid steps.
:func:`analyse_slip_campaign` turns the runs into Table 5 (the CLI writes it).
The true slip is the terrain's flat normal-driving slip measured with the Table 4 protocol
(:func:`exoter_core.calibration.measure_flat_nd`) on the same configuration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from exoter_core.calibration import measure_flat_nd
from exoter_core.config import ProjectConfig, with_accelerated_steps
from exoter_core.gait import WHEEL_WALKING
from exoter_core.protocols import SLIP_ACCELERATED_EVERY, SLIP_RUN_S, SLIP_SPEED_FACTORS
from exoter_core.runs import run_planned
from exoter_core.sim import SimSettings
from exoter_core.slip_correction import LinearCorrection, fit_line, leave_one_out
from exoter_core.slip_estimation import (
    AcceleratedStepTracker,
    Pose2D,
    StepSlipEstimate,
    turning_radius_eq21,
)

PAPER_SPEED_FACTORS = SLIP_SPEED_FACTORS
PAPER_RUN_S = SLIP_RUN_S


@dataclass(frozen=True)
class SlipRun:
    terrain: int
    speed_factor: float
    steps: list[StepSlipEstimate]

    @property
    def valid(self) -> list[StepSlipEstimate]:
        return [s for s in self.steps if s.valid]

    @property
    def sigma_est(self) -> float:
        v = self.valid
        return float(np.mean([s.sigma for s in v])) if v else math.nan

    @property
    def turn_radius(self) -> float:
        v = [s.turn_radius for s in self.valid]
        return float(np.mean(v)) if v else math.nan

    @property
    def turn_radius_measured(self) -> float:
        v = [s.turn_radius_measured for s in self.valid]
        return float(np.median(v)) if v else math.nan


def run_slip_estimation(config: ProjectConfig, terrain: int, factor: float,
                        duration: float = PAPER_RUN_S, every: int = SLIP_ACCELERATED_EVERY,
                        settings: SimSettings | None = None) -> SlipRun:
    """One wheel-walking run with accelerated steps, the estimator fed every control tick
    (it only reads the run, so it runs over the recorded ticks)."""
    cfg = with_accelerated_steps(config, factor, every)
    run = run_planned(cfg, terrain, 0.0, WHEEL_WALKING, duration, settings, keep_states=True)
    tracker = AcceleratedStepTracker(cfg.rover)
    speed = cfg.locomotion.planned_body_speed
    steps: list[StepSlipEstimate] = []
    for s, out in zip(run.states, run.outputs, strict=True):
        joints = dict(zip(s.joint_names, s.position.tolist(), strict=True))
        pose = Pose2D.from_pose(s.base_position, s.base_orientation_xyzw)
        est = tracker.update(s.t, out.state.step, joints, pose, speed)
        if est is not None:
            steps.append(est)
    return SlipRun(terrain, factor, steps)


def true_slip_task(config: ProjectConfig, terrain: int) -> float:
    """One campaign task: the terrain's flat normal-driving slip (Eq. 1), the reference."""
    return measure_flat_nd(config, terrain).sigma


def slip_run_task(config: ProjectConfig, duration: float, every: int,
                  task: tuple[int, float]) -> SlipRun:
    """One campaign task: :func:`run_slip_estimation` on (terrain, speed factor k)."""
    terrain, factor = task
    return run_slip_estimation(config, terrain, factor, duration, every)


SLIP_ROW_COLUMNS = ("terrain", "speed_factor", "sigma_true", "sigma_est", "error",
                    "turn_radius_m")


@dataclass(frozen=True)
class SlipCampaignResult:
    """The campaign's tables (rows of :data:`SLIP_ROW_COLUMNS`), correction lines, summary."""

    rows: list[dict]  # leave-one-terrain-out corrected estimates (Table 5)
    rows_eq20: list[dict]  # the raw Eq. 20 estimates
    lines: dict[float, LinearCorrection]  # per k: the line fitted on all terrains
    summary: dict  # per table: per factor max error and turning radius, the best factor


def analyse_slip_campaign(config: ProjectConfig, terrains: list[int], factors: list[float],
                          true_slips: list[float], runs: list[SlipRun]) -> SlipCampaignResult:
    """Table 5 from the runs: per k and terrain the estimate (corrected leave-one-terrain-out,
    and raw Eq. 20), its error against the true flat slip, and the turning radius of
    Eqs. 21-22 with that estimate; per k the correction line over all terrains; the best
    factor (smallest max error, then the largest turning radius)."""
    truth = dict(zip(terrains, true_slips, strict=True))
    raw = {(r.terrain, r.speed_factor): r for r in runs}
    speed, half_track = config.locomotion.planned_body_speed, config.rover.wheel_y
    rows: list[dict] = []
    rows_eq20: list[dict] = []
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
    summary: dict = {}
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
