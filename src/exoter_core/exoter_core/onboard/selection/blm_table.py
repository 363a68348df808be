"""The best-locomotion-mode table (``config/blm_table.yaml``) and lookups in it (Eq. 23).

The table is written by ``exoter campaign modes``: one cell per (terrain, slope) with each
mode's mean speed and current and the normal-driving wheel slip (Eq. 1) measured there.

A lookup places a slip estimate in the table without knowing the terrain:

* the *terrain coordinate* ``u`` (0 = the terrain of least normal-driving slip on the flattest
  slope of the table, 1 = the next, ...; the loader orders them so) is where the estimated
  slip lies among the terrains' normal-driving slips *at the estimated slope* (each terrain's
  slip linearly interpolated over slope). Slip grows with the slope, so the flat slip of Table
  4 alone would take a slope on hard ground for loose soil. The wheel-walking step estimate,
  corrected to the normal-driving slip, reads the same value on the same ground
  (docs/RESULTS.md section 8), so both modes use this axis. When the slip is at or above the
  largest of the table at that slope (the wheels cannot propel any more), the terrains that
  reach it cannot be told apart: the lookup takes the first of them, the most favourable one,
  and says so (``saturated``);
* each mode's speed and current are interpolated bilinearly in (``u``, slope) and AV =
  current / speed (A s/m, the quantity of Figs. 11-12; :mod:`exoter_core.cost`, the one cost
  model: the cell's current is its charge over the run's duration, the window of its speed, so
  at a grid node the lookup's AV is the campaign's AV of that cell); a mode whose interpolated
  speed is below the table's stuck speed makes no progress (AV = inf). BLM = AV_WW - AV_ND (Eq.
  23): positive means normal driving is better. Interpolating speed and current rather than AV
  keeps the stuck cells (AV = inf) usable: AV grows smoothly towards them.

Slopes outside the table's range are clamped to it (and the lookup says so).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from exoter_core.config import ConfigError, Section, config_folder, load_section
from exoter_core.cost import cost_per_metre
from exoter_core.protocols import STUCK_SPEED_MPS

BLM_TABLE_FILE = "blm_table.yaml"
SATURATION_TOL = 0.01  # slips within this of the largest count as "at the largest"
CELL_KEYS = ("nd_slip", "speed_nd_mps", "speed_ww_mps", "current_nd_a", "current_ww_a")


class BlmTableError(ConfigError):
    """The BLM table is missing or malformed (the message names the file and the key)."""


@dataclass(frozen=True, kw_only=True)
class TableLookup:
    """Where an estimate falls in the table and what each mode costs there."""

    sigma: float  # the slip looked up
    slope_deg: float  # the slope used (clamped to the table)
    slope_clamped: bool
    terrain_coord: float  # u: 0 .. n_terrains - 1 (fractional between terrains)
    saturated: bool  # slip at or above the table's largest at this slope: u is a lower bound
    speed_nd: float  # m/s, interpolated
    speed_ww: float
    current_nd: float  # A
    current_ww: float
    av_nd: float  # A s/m; inf: no progress
    av_ww: float
    nearest_cell: tuple[int, float]  # (terrain id, slope) of the nearest grid point

    @property
    def nd_stuck(self) -> bool:
        return math.isinf(self.av_nd)

    @property
    def ww_stuck(self) -> bool:
        return math.isinf(self.av_ww)

    @property
    def blm(self) -> float:
        """Eq. 23, AV_WW - AV_ND (A s/m); NaN when both modes are stuck."""
        if self.nd_stuck and self.ww_stuck:
            return math.nan
        return self.av_ww - self.av_nd

    def describe(self, terrain_ids: tuple[int, ...]) -> str:
        """``terrain 4.3 (between 4 and 5), slope 6.0 deg`` for a reason text."""
        i = int(math.floor(self.terrain_coord))
        frac = self.terrain_coord - i
        if frac < 1e-6 or i + 1 >= len(terrain_ids):
            where = f"terrain {terrain_ids[min(i, len(terrain_ids) - 1)]}"
        else:
            where = (f"between terrains {terrain_ids[i]} and {terrain_ids[i + 1]} "
                     f"({frac:.2f} of the way)")
        clamp = " (clamped to the table)" if self.slope_clamped else ""
        sat = ", slip saturated (or a harder terrain)" if self.saturated else ""
        return f"{where}, slope {self.slope_deg:.1f} deg{clamp}{sat}"


@dataclass(frozen=True)
class BlmTable:
    """The grid: terrains (in the table's order) x slopes (ascending)."""

    terrain_ids: tuple[int, ...]
    slopes_deg: tuple[float, ...]
    nd_slip: np.ndarray  # (n_terrains, n_slopes)
    speed_nd: np.ndarray  # m/s
    speed_ww: np.ndarray
    current_nd: np.ndarray  # A
    current_ww: np.ndarray
    stuck_speed: float  # m/s: below this a mode makes no progress
    source: str = "<table>"

    def lookup(self, sigma: float, slope_deg: float) -> TableLookup:
        """The table at an estimated slip and slope (see the module docstring)."""
        if not (math.isfinite(sigma) and math.isfinite(slope_deg)):
            raise ValueError(f"lookup needs a finite slip and slope, got {sigma}, {slope_deg}")
        lo, hi = self.slopes_deg[0], self.slopes_deg[-1]
        slope = min(max(slope_deg, lo), hi)
        clamped = slope != slope_deg
        j, fj = _bracket(self.slopes_deg, slope)
        # every terrain's ND slip at this slope, made non-decreasing along the terrains
        slips = np.maximum.accumulate(_lerp(self.nd_slip[:, j], self.nd_slip[:, j + 1], fj)
                                      if fj else self.nd_slip[:, j])
        top = float(slips[-1])
        if sigma >= top - SATURATION_TOL:
            u, saturated = float(np.argmax(slips >= top - SATURATION_TOL)), True
        elif sigma <= slips[0]:
            u, saturated = 0.0, False
        else:
            i = int(np.searchsorted(slips, sigma, side="right")) - 1
            span = float(slips[i + 1] - slips[i])
            u, saturated = i + ((sigma - float(slips[i])) / span if span > 0 else 0.0), False
        values = [self._bilinear(grid, u, j, fj) for grid in
                  (self.speed_nd, self.speed_ww, self.current_nd, self.current_ww)]
        v_nd, v_ww, i_nd, i_ww = values
        nearest = (self.terrain_ids[int(round(u))], self.slopes_deg[j + int(round(fj))])
        return TableLookup(sigma=sigma, slope_deg=slope, slope_clamped=clamped, terrain_coord=u,
                           saturated=saturated, speed_nd=v_nd, speed_ww=v_ww, current_nd=i_nd,
                           current_ww=i_ww, av_nd=self._av(i_nd, v_nd),
                           av_ww=self._av(i_ww, v_ww), nearest_cell=nearest)

    def cell(self, terrain_id: int, slope_deg: float) -> TableLookup:
        """The table at a known terrain and slope (the oracle's view, for evaluation only:
        no rover can read its terrain id); the slope clamped to the table's."""
        if terrain_id not in self.terrain_ids:
            raise ValueError(f"terrain {terrain_id} is not in the table (has "
                             f"{list(self.terrain_ids)})")
        lo, hi = self.slopes_deg[0], self.slopes_deg[-1]
        slope = min(max(slope_deg, lo), hi)
        j, fj = _bracket(self.slopes_deg, slope)
        u = float(self.terrain_ids.index(terrain_id))
        v_nd, v_ww, i_nd, i_ww = (self._bilinear(grid, u, j, fj) for grid in
                                  (self.speed_nd, self.speed_ww, self.current_nd,
                                   self.current_ww))
        sigma = self._bilinear(self.nd_slip, u, j, fj)
        return TableLookup(sigma=sigma, slope_deg=slope, slope_clamped=slope != slope_deg,
                           terrain_coord=u, saturated=False, speed_nd=v_nd, speed_ww=v_ww,
                           current_nd=i_nd, current_ww=i_ww, av_nd=self._av(i_nd, v_nd),
                           av_ww=self._av(i_ww, v_ww),
                           nearest_cell=(terrain_id, self.slopes_deg[j + int(round(fj))]))

    def steady_nd_slip(self, terrain_id: int, slope_deg: float) -> float:
        """The steady normal-driving slip the campaign measured on ``terrain_id`` at
        ``slope_deg`` (interpolated between the table's slopes; NaN for a terrain or a slope
        outside the table): the "true slip" the figures and ground_truth/slip compare the
        estimates with."""
        if terrain_id not in self.terrain_ids or not (
                self.slopes_deg[0] <= slope_deg <= self.slopes_deg[-1]):
            return math.nan
        i = self.terrain_ids.index(terrain_id)
        return float(np.interp(slope_deg, self.slopes_deg, self.nd_slip[i]))

    def _av(self, current: float, speed: float) -> float:
        return cost_per_metre(current, speed, self.stuck_speed)

    def _bilinear(self, grid: np.ndarray, u: float, j: int, fj: float) -> float:
        i = min(int(math.floor(u)), len(self.terrain_ids) - 1)
        fi = u - i
        row = (_lerp(grid[i], grid[i + 1], fi) if fi > 0 else grid[i])
        return float(_lerp(row[j], row[j + 1], fj) if fj > 0 else row[j])


def _lerp(a: Any, b: Any, f: float) -> Any:  # floats or arrays
    return a + (b - a) * f


def _bracket(grid: tuple[float, ...], x: float) -> tuple[int, float]:
    """Index j and fraction f with x = grid[j] + f (grid[j+1] - grid[j]), f in [0, 1]
    (``x`` within the grid)."""
    if len(grid) == 1 or x <= grid[0]:
        return 0, 0.0
    j = min(int(np.searchsorted(grid, x, side="right")) - 1, len(grid) - 2)
    return j, (x - grid[j]) / (grid[j + 1] - grid[j])


def blm_table_path(table_file: str | Path = "", config_dir: str | Path = "") -> Path:
    """``table_file``, else ``blm_table.yaml`` in ``config_dir`` (or the default config
    folder); ConfigError if that folder does not exist."""
    if str(table_file):
        return Path(table_file).expanduser()
    return config_folder(str(config_dir)) / BLM_TABLE_FILE


def save_blm_table(path: Path, provenance: dict[str, Any], terrains: list[dict[str, Any]],
                   slopes_deg: list[float], cells: list[dict[str, Any]]) -> None:
    """Write the table :func:`load_blm_table` reads: ``cells`` one mapping per (terrain,
    slope) with ``CELL_KEYS`` and the campaign's AV / BLM columns."""
    table = {
        "provenance": provenance,
        "terrains": terrains,
        "slopes_deg": list(slopes_deg),
        "cells": [{k: (float(v) if isinstance(v, float) else v) for k, v in c.items()}
                  for c in cells],
    }
    path.write_text("# Best-locomotion-mode table (Eq. 23), written by `exoter campaign "
                    "modes`;\n# do not edit by hand. blm_as_per_m > 0: normal driving is "
                    "better.\n" + yaml.safe_dump(table, sort_keys=False))


def load_blm_table(path: str | Path) -> BlmTable:
    """Read and validate a BLM table; :class:`BlmTableError` names the problem."""
    p = Path(path)
    try:
        top = load_section(p)
    except ConfigError as exc:
        raise BlmTableError(f"{exc} (the BLM table is written by `exoter campaign modes`)"
                            ) from None
    try:
        return _parse(top, str(p))
    except BlmTableError:
        raise
    except ConfigError as exc:
        raise BlmTableError(str(exc)) from None


def _parse(top: Section, source: str) -> BlmTable:
    terrains = [t.integer("id", lo=1) for t in top.items("terrains")]
    if len(set(terrains)) != len(terrains):
        raise BlmTableError(f"{source}: 'terrains' lists an id twice: {terrains}")
    raw_slopes = top.data.get("slopes_deg")
    if not isinstance(raw_slopes, list) or not raw_slopes:
        raise BlmTableError(f"{source}: 'slopes_deg' must be a non-empty list of numbers")
    slopes = top.numbers("slopes_deg", len(raw_slopes))
    if any(b <= a for a, b in zip(slopes, slopes[1:], strict=False)):
        raise BlmTableError(f"{source}: 'slopes_deg' must be strictly ascending, got {slopes}")
    protocol = top.section("provenance").section("protocol") if "provenance" in top.data \
        else None
    stuck = (protocol.number("stuck_speed_mps", lo=0.0, default=STUCK_SPEED_MPS) if protocol
             else STUCK_SPEED_MPS)
    if stuck <= 0.0:
        raise BlmTableError(f"{source}: 'provenance.protocol.stuck_speed_mps' = {stuck} must "
                            "be > 0 (below it a mode makes no progress; some cells are 0 m/s)")
    grids = {k: np.full((len(terrains), len(slopes)), math.nan) for k in CELL_KEYS}
    for cell in top.items("cells"):
        tid = cell.integer("terrain", lo=1)
        slope = cell.number("slope_deg")
        if tid not in terrains:
            raise BlmTableError(f"{source}: '{cell.path}.terrain' = {tid} is not in "
                                f"'terrains' {terrains}")
        if slope not in slopes:
            raise BlmTableError(f"{source}: '{cell.path}.slope_deg' = {slope} is not in "
                                f"'slopes_deg' {slopes}")
        i, j = terrains.index(tid), slopes.index(slope)
        if not math.isnan(grids[CELL_KEYS[0]][i, j]):
            raise BlmTableError(f"{source}: cell terrain {tid}, slope {slope} appears twice")
        missing = [k for k in CELL_KEYS if k not in cell.data]
        if missing:
            raise BlmTableError(f"{source}: '{cell.path}' has no {missing}: the table is "
                                "from an older `exoter campaign modes`; run it again")
        grids["nd_slip"][i, j] = cell.number("nd_slip", lo=-1.0, hi=2.0)
        for k in CELL_KEYS[1:]:
            grids[k][i, j] = cell.number(k, lo=-1.0 if k.startswith("speed") else 0.0)
    holes = [(terrains[i], slopes[j]) for i, j in zip(*np.nonzero(np.isnan(grids["nd_slip"])),
                                                       strict=True)]
    if holes:
        raise BlmTableError(f"{source}: the grid misses the cells (terrain, slope) {holes[:5]}"
                            f"{' ...' if len(holes) > 5 else ''}")
    # the terrain axis runs from the least to the most slipping terrain (on the flattest
    # slope of the table), whatever order the campaign ran them in
    flattest = int(np.argmin(np.abs(np.asarray(slopes))))
    order = np.argsort(grids["nd_slip"][:, flattest], kind="stable")
    g = {k: grid[order] for k, grid in grids.items()}
    return BlmTable(tuple(terrains[i] for i in order), tuple(slopes), g["nd_slip"],
                    np.maximum(g["speed_nd_mps"], 0.0), np.maximum(g["speed_ww_mps"], 0.0),
                    g["current_nd_a"], g["current_ww_a"], stuck, source)
