"""The measured mode-switch costs (``config/switch_costs.yaml``) and lookups in them.

Written by ``exoter campaign switches`` (:mod:`exoter_core.evaluation.switch_campaign`, which says
how they are measured): per terrain and direction, the charge (A s) and time (s) a switch costs
beyond the target mode's steady cost over the same distance, and how long the transition takes. Read
by the ``adaptive`` selector (:mod:`exoter_core.onboard.selection.mode_selection`) and the plan
baseline (:mod:`exoter_core.evaluation.plan_baseline`). ROS-free and simulator-free: the onboard
selector reads it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from exoter_core.config import ConfigError, config_folder, load_section
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, WHEEL_WALKING

SWITCH_COSTS_FILE = "switch_costs.yaml"
DIRECTIONS = ((NORMAL_DRIVING, WHEEL_WALKING), (WHEEL_WALKING, NORMAL_DRIVING))


class SwitchCostsError(ConfigError):
    """The switch-cost table is missing or malformed (the message names the file and key)."""


@dataclass(frozen=True)
class SwitchCost:
    terrain: int
    from_mode: str
    to_mode: str
    charge_as: float  # beyond the target mode's steady cost over the same distance
    time_s: float  # beyond the target mode's steady time over the same distance
    transition_s: float  # request -> the planner's active mode is the target (mean)
    reps: int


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


def save_switch_costs(path: Path, provenance: dict[str, Any], costs: list[SwitchCost]) -> None:
    body = {"provenance": provenance,
            "costs": [{"terrain": c.terrain, "from": c.from_mode, "to": c.to_mode,
                       "charge_as": c.charge_as, "time_s": c.time_s,
                       "transition_s": c.transition_s, "reps": c.reps} for c in costs]}
    path.write_text("# Measured mode-switch costs, written by `exoter campaign switches`; do "
                    "not edit by hand.\n# charge_as, time_s: beyond the target mode's steady "
                    "cost over the same distance\n# (exoter_core/evaluation/switch_campaign.py).\n"
                    + yaml.safe_dump(body, sort_keys=False))


def switch_costs_path(path: str | Path = "", config_dir: str | Path = "") -> Path:
    if str(path):
        return Path(path).expanduser()
    return config_folder(str(config_dir)) / SWITCH_COSTS_FILE


def load_switch_costs(path: str | Path) -> SwitchCostTable:
    """Read and validate a switch-cost table; :class:`SwitchCostsError` names the problem."""
    p = Path(path)
    try:
        top = load_section(p)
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
