"""The paper's mode comparison (Section 5.1, Figs. 9-12) and the BLM table (Eq. 23).

Each task is one run: a terrain, a slope, a mode (normal driving or wheel walking), a
repetition (its seed draws the initial heading), 17 s by default, the planner core closing
the loop on the simulation core in one process (no DDS). Tasks are independent, so any
executor runs them: a local process pool, or a Dask cluster (exoter_cli.campaign_exec).

Per run (:mod:`exoter_core.cost`, the one cost model): mean speed = signed advance along the
course (x) / duration; charge from the drive model (I = |tau| / (G e k), integrated every
physics step); mean current = charge / duration (the same window as the speed); A s/m =
charge / advance. A run that advances slower than ``stuck_speed`` (or slides back) is stuck.
A normal-driving run also gives its wheel slip (Eq. 1 over the steady part, from
``STEADY_FROM_S`` on, as Table 4 was measured): the value the slip estimator reads on that
terrain and slope, which is how the mode selector finds its place in the table. Per cell
(terrain, slope): each mode's mean speed and mean current over its repetitions, and AV =
current / speed (:func:`exoter_core.cost.cost_per_metre`: the cell's pooled charge per
pooled metre, inf when the mean speed is below the stuck speed), exactly what a lookup of
the BLM table at that grid node gives; BLM = AV_WW - AV_ND (Eq. 23, A s/m; positive: normal
driving is better); a stuck mode cannot be the best mode; if both are stuck the cell is
stuck. A cell also keeps the normal-driving slip (:class:`BlmCell`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.cost import charge_per_metre, cost_per_metre, mean_current
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.protocols import MODE_REPS, MODE_RUN_S, MODE_SLOPES_DEG, STUCK_SPEED_MPS
from exoter_core.world.sim import SimSettings

PAPER_SLOPES = MODE_SLOPES_DEG
PAPER_REPS = MODE_REPS
PAPER_DURATION_S = MODE_RUN_S
MODES = (NORMAL_DRIVING, WHEEL_WALKING)
STEADY_FROM_S = 5.0  # s: the wheel slip of a run is measured from here on (Table 4's protocol)


@dataclass(frozen=True)
class ModeTask:
    terrain: int
    slope_deg: float
    mode: str
    rep: int
    duration_s: float = PAPER_DURATION_S
    physics_rate_hz: float = 500.0


@dataclass(frozen=True)
class ModeResult:
    terrain: int
    slope_deg: float
    mode: str
    rep: int
    speed_mps: float
    current_a: float
    charge_as: float
    distance_m: float
    as_per_m: float
    stuck: bool
    wheel_slip: float = math.nan  # ND: Eq. 1 over t >= STEADY_FROM_S; WW: NaN (legs move too)

    def row(self) -> dict[str, Any]:
        return asdict(self)


def steady_wheel_slip(t: np.ndarray, position: np.ndarray, wheel_angles: np.ndarray,
                      wheel_radius: float) -> float:
    """Eq. 1 from ``STEADY_FROM_S`` on: 1 - planar body distance / (r x mean wheel angle
    travelled); NaN if the run is shorter or the wheels did not turn."""
    m = t >= STEADY_FROM_S - 1e-9
    if np.count_nonzero(m) < 2:
        return math.nan
    p, w = position[m], wheel_angles[m]
    rolled = wheel_radius * float(np.mean(w[-1] - w[0]))
    if rolled <= 0.0:
        return math.nan
    return 1.0 - float(np.hypot(*(p[-1, :2] - p[0, :2]))) / rolled


def mode_result(task: ModeTask, t: np.ndarray, position: np.ndarray, charge: np.ndarray,
                wheel_angles: np.ndarray | None = None,
                wheel_radius: float = math.nan) -> ModeResult:
    """The figures of one run from its samples (in-process or from the node graph);
    ``position`` (T, 2 or 3) in the ground's frame, ``charge`` (T,) the cumulative drive
    charge, ``wheel_angles`` (T, 6) for the ND slip."""
    duration = float(t[-1] - t[0])
    x = position[:, 0]
    advance = float(x[-1] - x[0])  # along the course (the ground's x, uphill), forward > 0
    used = float(charge[-1] - charge[0])
    speed = advance / duration
    slip = (steady_wheel_slip(t, position, wheel_angles, wheel_radius)
            if task.mode == NORMAL_DRIVING and wheel_angles is not None else math.nan)
    return ModeResult(task.terrain, task.slope_deg, task.mode, task.rep, speed,
                      mean_current(used, duration), used, advance,
                      charge_per_metre(used, advance), speed < STUCK_SPEED_MPS, slip)


def sim_settings(task: ModeTask) -> SimSettings:
    """The simulation settings of a task: its repetition index is the seed."""
    return SimSettings(physics_rate_hz=task.physics_rate_hz, seed=task.rep)


def run_mode_task(config: ProjectConfig, task: ModeTask) -> ModeResult:
    """One run of the mode comparison, in-process (deterministic for a given task)."""
    run = run_planned(config, task.terrain, task.slope_deg, task.mode, task.duration_s,
                      sim_settings(task))
    s = run.samples
    return mode_result(task, s.t, s.base_position, s.charge, s.wheel_position,
                       config.rover.wheel_radius)


@dataclass(frozen=True)
class BlmCell:
    terrain: int
    slope_deg: float
    av_nd: float
    av_ww: float
    blm: float
    best_mode: str
    nd_slip: float = math.nan  # mean ND wheel slip (Eq. 1) over the repetitions
    speed_nd: float = math.nan  # m/s, mean over the repetitions
    speed_ww: float = math.nan
    current_nd: float = math.nan  # A, mean total drive current (charge / duration)
    current_ww: float = math.nan


def blm_table(results: list[ModeResult],
              stuck_speed_mps: float = STUCK_SPEED_MPS) -> list[BlmCell]:
    """Eq. 23 per (terrain, slope) from the runs."""
    cells = sorted({(r.terrain, r.slope_deg) for r in results})
    out = []
    for terrain, slope in cells:
        av, stuck, speed, current = {}, {}, {}, {}
        nd_slip = math.nan
        for mode in MODES:
            runs = [r for r in results if (r.terrain, r.slope_deg, r.mode) == (terrain, slope,
                                                                                  mode)]
            speed[mode] = float(np.mean([r.speed_mps for r in runs])) if runs else math.nan
            current[mode] = float(np.mean([r.current_a for r in runs])) if runs else math.nan
            if mode == NORMAL_DRIVING and runs:
                nd_slip = float(np.mean([r.wheel_slip for r in runs]))
            av[mode] = (cost_per_metre(current[mode], speed[mode], stuck_speed_mps) if runs
                        else math.inf)
            stuck[mode] = math.isinf(av[mode])
        blm = av[WHEEL_WALKING] - av[NORMAL_DRIVING]
        if stuck[NORMAL_DRIVING] and stuck[WHEEL_WALKING]:
            best, blm = "stuck", math.nan
        elif stuck[WHEEL_WALKING]:
            best = NORMAL_DRIVING
        elif stuck[NORMAL_DRIVING]:
            best = WHEEL_WALKING
        else:
            best = NORMAL_DRIVING if blm > 0 else WHEEL_WALKING
        out.append(BlmCell(terrain, slope, av[NORMAL_DRIVING], av[WHEEL_WALKING], blm, best,
                           nd_slip, speed[NORMAL_DRIVING], speed[WHEEL_WALKING],
                           current[NORMAL_DRIVING], current[WHEEL_WALKING]))
    return out


def campaign_tasks(terrains: list[int], slopes: list[float], reps: int, duration: float,
                   physics_rate: float = 500.0) -> list[ModeTask]:
    return [ModeTask(t, s, m, k, duration, physics_rate)
            for t in terrains for s in slopes for m in MODES for k in range(reps)]
