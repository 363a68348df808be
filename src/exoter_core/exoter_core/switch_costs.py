"""What a mode switch costs, measured (``exoter campaign switches``), and the table of it.

A switch is not free. Normal driving -> wheel walking brings the legs to neutral and walks
an entry half-step before the first full step; wheel walking -> normal driving walks on to
the next step boundary and lands the legs in a quarter cycle. Both draw charge and take
time that the BLM table (steady runs of one mode, Eq. 23) does not hold.

The measurement, per terrain (flat ground) and direction A -> B, paired by seed:

* a **switch run**: mode A from rest, B requested at ``SWITCH_AT_S`` (8 s: past the start
  ramp and the estimator's settling), on until ``SWITCH_AT_S + WINDOW_S``;
* a **reference run**: mode B from rest for the same time.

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
from pathlib import Path

import numpy as np
import yaml

from exoter_core.config import ConfigError, ProjectConfig, _read_yaml, _Section, config_folder
from exoter_core.cost import charge_per_metre
from exoter_core.gait import NORMAL_DRIVING, WHEEL_WALKING
from exoter_core.runs import run_planned
from exoter_core.sim import SimSettings

SWITCH_COSTS_FILE = "switch_costs.yaml"
SWITCH_AT_S = 8.0
WINDOW_S = 10.0
SWITCH_REPS = 3
DIRECTIONS = ((NORMAL_DRIVING, WHEEL_WALKING), (WHEEL_WALKING, NORMAL_DRIVING))


class SwitchCostsError(ConfigError):
    """The switch-cost table is missing or malformed (the message names the file and key)."""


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
    transition_s: float  # from the request until the planner's active mode was to_mode

    def row(self) -> dict:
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
    modes: list[str] = []
    run = run_planned(config, task.terrain, task.slope_deg, start, SWITCH_AT_S + WINDOW_S,
                      SimSettings(seed=task.rep), mode_changes=changes,
                      on_output=lambda out: modes.append(out.state.active_mode))
    s = run.samples
    i0 = int(np.searchsorted(s.t, SWITCH_AT_S - 1e-9))
    transition = 0.0
    if task.from_mode:
        done = [k for k in range(i0, len(modes)) if modes[k] == task.to_mode]
        transition = float(s.t[done[0]] - s.t[i0]) if done else math.inf
    return WindowFigures(task, float(s.charge[-1] - s.charge[i0]),
                         float(s.base_position[-1, 0] - s.base_position[i0, 0]), transition)


@dataclass(frozen=True)
class SwitchCost:
    terrain: int
    from_mode: str
    to_mode: str
    charge_as: float  # beyond the target mode's steady cost over the same distance
    time_s: float  # beyond the target mode's steady time over the same distance
    transition_s: float  # request -> the planner's active mode is the target (mean)
    reps: int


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


@dataclass(frozen=True)
class SwitchCostTable:
    """Measured switch costs by terrain; between terrains (a selector's fractional terrain
    coordinate) linearly interpolated in the BLM table's terrain order."""

    costs: tuple[SwitchCost, ...]
    source: str = "<switch costs>"

    def cost(self, terrain: int, from_mode: str, to_mode: str) -> SwitchCost:
        for c in self.costs:
            if (c.terrain, c.from_mode, c.to_mode) == (terrain, from_mode, to_mode):
                return c
        raise KeyError(f"{self.source}: no switch cost for terrain {terrain}, "
                       f"{from_mode} -> {to_mode}")

    def charge(self, terrain: int, from_mode: str, to_mode: str) -> float:
        return self.cost(terrain, from_mode, to_mode).charge_as

    def charge_at(self, terrain_ids: tuple[int, ...], coord: float, from_mode: str,
                  to_mode: str) -> float:
        """The switch charge at a fractional terrain coordinate ``coord`` of the BLM
        table's terrain axis ``terrain_ids`` (0 = its first terrain)."""
        i = min(max(int(math.floor(coord)), 0), len(terrain_ids) - 1)
        a = self.charge(terrain_ids[i], from_mode, to_mode)
        if i + 1 >= len(terrain_ids) or coord <= i:
            return a
        b = self.charge(terrain_ids[i + 1], from_mode, to_mode)
        return a + (b - a) * (coord - i)

    @property
    def terrains(self) -> list[int]:
        return sorted({c.terrain for c in self.costs})


def save_switch_costs(path: Path, provenance: dict, costs: list[SwitchCost]) -> None:
    body = {"provenance": provenance, "switch_at_s": SWITCH_AT_S, "window_s": WINDOW_S,
            "costs": [{"terrain": c.terrain, "from": c.from_mode, "to": c.to_mode,
                       "charge_as": c.charge_as, "time_s": c.time_s,
                       "transition_s": c.transition_s, "reps": c.reps} for c in costs]}
    path.write_text("# Measured mode-switch costs, written by `exoter campaign switches`; do "
                    "not edit by hand.\n# charge_as, time_s: beyond the target mode's steady "
                    "cost over the same distance\n# (exoter_core/switch_costs.py).\n"
                    + yaml.safe_dump(body, sort_keys=False))


def switch_costs_path(path: str | Path = "", config_dir: str | Path = "") -> Path:
    if str(path):
        return Path(path).expanduser()
    return config_folder(str(config_dir)) / SWITCH_COSTS_FILE


def load_switch_costs(path: str | Path) -> SwitchCostTable:
    """Read and validate a switch-cost table; :class:`SwitchCostsError` names the problem."""
    p = Path(path)
    try:
        top = _Section(_read_yaml(p), str(p))
        costs = []
        for item in top.items("costs"):
            item.check_no_unknown({"terrain", "from", "to", "charge_as", "time_s",
                                   "transition_s", "reps"})
            pair = (item.data.get("from"), item.data.get("to"))
            if pair not in DIRECTIONS:
                known = [f"{a} -> {b}" for a, b in DIRECTIONS]
                raise SwitchCostsError(f"{p}: '{item.path}' switches {pair[0]!r} -> "
                                       f"{pair[1]!r}; known: {known}")
            costs.append(SwitchCost(item.integer("terrain", lo=1), pair[0], pair[1],
                                    item.number("charge_as"), item.number("time_s"),
                                    item.number("transition_s", lo=0.0),
                                    item.integer("reps", lo=1)))
    except SwitchCostsError:
        raise
    except ConfigError as exc:
        raise SwitchCostsError(f"{exc} (the switch costs are written by `exoter campaign "
                               "switches`)") from None
    table = SwitchCostTable(tuple(costs), str(p))
    for t in table.terrains:
        for a, b in DIRECTIONS:
            try:
                table.cost(t, a, b)
            except KeyError as exc:
                raise SwitchCostsError(str(exc).strip("'\"")) from None
    return table
