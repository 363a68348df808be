"""The paper's slip-estimation experiment (Section 5.2, Table 5, Figs. 13-14), in-process.

For each terrain and speed increment k: a 20.6 s wheel-walking run on flat ground with an
accelerated step every ``every`` full steps; the estimator (Eqs. 18-22) turns each
accelerated step into an estimate; the run's estimate is the mean over its valid steps.
The true slip is the terrain's flat normal-driving slip measured with the Table 4 protocol
(:func:`exoter_core.calibration.measure_flat_nd`) on the same configuration.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .calibration import measure_flat_nd
from .config import ProjectConfig, with_accelerated_steps
from .gait import WHEEL_WALKING
from .protocols import SLIP_RUN_S, SLIP_SPEED_FACTORS
from .runs import run_planned
from .sim import SimSettings
from .slip_estimation import AcceleratedStepTracker, Pose2D, StepSlipEstimate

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
                        duration: float = PAPER_RUN_S, every: int = 3,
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
