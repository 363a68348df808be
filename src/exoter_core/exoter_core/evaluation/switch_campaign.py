"""What a mode switch costs, measured: ``exoter campaign switches``.

A switch is not free. Normal driving -> wheel walking brings the legs to neutral and walks
an entry half-step before the first full step; wheel walking -> normal driving walks on to
the next step boundary and lands the legs in a quarter cycle. Both draw charge and take
time that the BLM table (steady runs of one mode, Eq. 23) does not hold.

The measurement, per terrain (flat ground) and direction A -> B, paired by seed:

* a **switch run**: mode A from rest, B requested at ``SWITCH_AT_S`` (8 s: past the start
  ramp and the estimator's settling), on until ``SWITCH_AT_S + WINDOW_S``;
* a **reference run**: mode B from rest for the same time.

The transition time runs from the request until the planner is in B's steady gait (normal
driving: its active mode; wheel walking: its first full step, after the entry half-step).

Over the window [``SWITCH_AT_S``, ``SWITCH_AT_S + WINDOW_S``] (``WINDOW_S`` = 10 s, well
beyond the longest transition, about 2 s) the switch run spends charge Q and advances d; the
reference run gives B's steady cost there, AV_B = Q_ref / d_ref (A s/m,
:mod:`exoter_core.cost`) and speed v_B = d_ref / WINDOW_S. Then

    switch charge = Q - AV_B d      (A s: beyond what B would have spent on that distance)
    switch time   = WINDOW_S - d / v_B   (s: beyond the time B would have taken)

so that a stretch driven in B after a switch costs AV_B x its length + the switch charge:
what the plan baseline and the selector add to a stretch's cost. Negative values are
possible (the transition moves at A's speed for a moment, a faster A shortens the time).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.cost import charge_per_metre
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING, PlannerOutput
from exoter_core.onboard.selection.switch_costs import DIRECTIONS, SwitchCost
from exoter_core.world.sim import SimSettings

SWITCH_AT_S = 8.0
WINDOW_S = 10.0
SWITCH_REPS = 3


@dataclass(frozen=True)
class SwitchTask:
    terrain: int
    from_mode: str  # "" for a reference run of to_mode alone
    to_mode: str
    rep: int
    slope_deg: float = 0.0


@dataclass(frozen=True)
class WindowFigures:
    """One run's window after the switch time."""

    task: SwitchTask
    charge_as: float
    advance_m: float
    transition_s: float  # from the request until the planner is in to_mode's steady gait

    def row(self) -> dict[str, Any]:
        return {**asdict(self.task), "charge_as": self.charge_as, "advance_m": self.advance_m,
                "transition_s": self.transition_s}


def switch_tasks(terrains: list[int], reps: int = SWITCH_REPS) -> list[SwitchTask]:
    """Per terrain and seed: the two reference runs, then the two switches."""
    out = []
    for t in terrains:
        for k in range(reps):
            out += [SwitchTask(t, "", NORMAL_DRIVING, k), SwitchTask(t, "", WHEEL_WALKING, k)]
            out += [SwitchTask(t, a, b, k) for a, b in DIRECTIONS]
    return out


def run_switch_task(config: ProjectConfig, task: SwitchTask) -> WindowFigures:
    """One run of the switch-cost campaign, in-process (deterministic for a task)."""
    start = task.from_mode or task.to_mode
    changes = [(SWITCH_AT_S, task.to_mode)] if task.from_mode else []
    steady: list[bool] = []  # per control tick: the planner in to_mode's steady gait

    def seen(out: PlannerOutput) -> None:
        st = out.state
        steady.append(st.active_mode == task.to_mode and (
            task.to_mode != WHEEL_WALKING or (st.step is not None and st.step.full)))

    run = run_planned(config, task.terrain, task.slope_deg, start, SWITCH_AT_S + WINDOW_S,
                      SimSettings(seed=task.rep), mode_changes=changes, on_output=seen)
    s = run.samples
    i0 = int(np.searchsorted(s.t, SWITCH_AT_S - 1e-9))
    transition = 0.0
    if task.from_mode:
        done = [k for k in range(i0, len(steady)) if steady[k]]
        transition = float(s.t[done[0]] - s.t[i0]) if done else math.inf
    return WindowFigures(task, float(s.charge[-1] - s.charge[i0]),
                         float(s.base_position[-1, 0] - s.base_position[i0, 0]), transition)


def switch_costs(figures: list[WindowFigures]) -> list[SwitchCost]:
    """The cost of each (terrain, direction), the mean over the seeds (module docstring)."""
    ref = {(f.task.terrain, f.task.to_mode, f.task.rep): f for f in figures
           if not f.task.from_mode}
    out = []
    for terrain in sorted({f.task.terrain for f in figures}):
        for a, b in DIRECTIONS:
            charges, times, transitions = [], [], []
            for f in figures:
                if (f.task.terrain, f.task.from_mode, f.task.to_mode) != (terrain, a, b):
                    continue
                r = ref[(terrain, b, f.task.rep)]
                av = charge_per_metre(r.charge_as, r.advance_m)
                speed = r.advance_m / WINDOW_S
                if math.isinf(av) or speed <= 0.0:
                    continue  # the target mode makes no progress here: no switch to it
                charges.append(f.charge_as - av * f.advance_m)
                times.append(WINDOW_S - f.advance_m / speed)
                transitions.append(f.transition_s)
            if charges:
                out.append(SwitchCost(terrain, a, b, float(np.mean(charges)),
                                      float(np.mean(times)), float(np.mean(transitions)),
                                      len(charges)))
    return out
