"""The one cost model of a locomotion mode: charge per metre (A s/m, the paper's AV, Eq. 23).

Everything that prices a mode uses these three functions: the mode campaign's runs and
cells, the BLM table's lookups (the selectors, the oracle and the plan), the switch costs,
the traverses and the selector benchmark's report.

* A run's or a window's **current** is the time average of its integrated charge over the
  window (``charge / duration``), not the mean of currents sampled once per control period:
  wheel walking's current peaks between two samples (the rotor reversals), so the sampled
  mean is 28 % below the charge it stands for (docs/RESULTS.md section 7).
* Its **speed** is the advance along the course over the same window.
* Its **cost** is charge / advance = current / speed, infinite where the speed is below the
  stuck speed (no progress: no charge buys a metre there).

A table cell's current and speed are the means over its repetitions, each over the whole
run (0 .. 17 s, the paper's protocol); the same durations make current / speed the pooled
charge per pooled metre of the cell.
"""

from __future__ import annotations

import math


def mean_current(charge_as: float, duration_s: float) -> float:
    """A: the time average of the drive current over a window, from its integrated charge."""
    if not duration_s > 0.0:
        raise ValueError(f"a current needs a positive window, got {duration_s} s")
    return charge_as / duration_s


def cost_per_metre(current_a: float, speed_mps: float, stuck_speed_mps: float) -> float:
    """AV = current / speed (A s/m); inf when the speed is below ``stuck_speed_mps``."""
    return current_a / speed_mps if speed_mps >= stuck_speed_mps else math.inf


def charge_per_metre(charge_as: float, distance_m: float) -> float:
    """A s/m of a run that covered ``distance_m`` for ``charge_as``: inf without progress
    (the same quotient as :func:`cost_per_metre` over one window)."""
    return charge_as / distance_m if distance_m > 0.0 else math.inf
