"""Linear correction of the step estimate (Eq. 20) to the flat normal-driving slip.

With our physics the Eq. 20 ratio of a wheel-walking step is biased but monotonic in the
terrain's slip (docs/RESULTS.md). A straight line per speed factor k,
``sigma = a_k + b_k sigma_eq20``, maps it to the normal-driving slip. The constants are the
estimator's own, fitted by the slip campaign on flat runs: evaluated leave-one-terrain-out
(the line used for a terrain is fitted on the other five), and stored fitted on all six in
``config/slip_correction.yaml`` for the online estimator.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from exoter_core.config import ACCELERATED_STEP_FACTOR_RANGE, ConfigError, load_section

CORRECTION_FILE = "slip_correction.yaml"


@dataclass(frozen=True)
class LinearCorrection:
    factor: float
    offset: float  # a_k
    gain: float  # b_k

    def apply(self, sigma_eq20: float) -> float:
        return self.offset + self.gain * sigma_eq20


def fit_line(raw: list[float], truth: list[float], factor: float) -> LinearCorrection:
    if len(raw) < 2 or len(set(np.round(raw, 12))) < 2:
        raise ValueError("need at least two distinct estimates to fit a line")
    gain, offset = np.polyfit(np.asarray(raw), np.asarray(truth), 1)
    return LinearCorrection(factor, float(offset), float(gain))


def leave_one_out(raw: dict[int, float], truth: dict[int, float],
                  factor: float) -> dict[int, float]:
    """Corrected estimate of each terrain with the line fitted on the other terrains."""
    out = {}
    for held in raw:
        others = [t for t in raw if t != held and math.isfinite(raw[t])]
        if len(others) < 2 or not math.isfinite(raw[held]):
            out[held] = math.nan
            continue
        line = fit_line([raw[t] for t in others], [truth[t] for t in others], factor)
        out[held] = line.apply(raw[held])
    return out


@dataclass(frozen=True)
class SlipCorrection:
    lines: dict[float, LinearCorrection]
    provenance: dict[str, Any]

    def for_factor(self, factor: float) -> LinearCorrection | None:
        """The line of the closest fitted speed factor (within 1e-6), or None."""
        for k, line in self.lines.items():
            if abs(k - factor) < 1e-6:
                return line
        return None

    def no_line_for(self, factor: float) -> str | None:
        """None if ``factor`` has a line, else why not (naming the fitted factors)."""
        if self.for_factor(factor) is not None:
            return None
        known = ", ".join(f"{k:g}" for k in sorted(self.lines))
        return f"no correction line for k = {factor:g} in {CORRECTION_FILE} (has {known})"

    def save(self, path: Path) -> None:
        data = {"provenance": self.provenance,
                "lines": [{"speed_factor": k, "offset": line.offset, "gain": line.gain}
                          for k, line in sorted(self.lines.items())]}
        header = ("# Written by `exoter campaign slip` (do not edit by hand): the slip\n"
                  "# estimator's correction sigma = offset + gain * sigma_eq20 per speed\n"
                  "# factor, fitted on all terrains of the campaign (flat ground).\n")
        path.write_text(header + yaml.safe_dump(data, sort_keys=False))

    @classmethod
    def load(cls, path: Path) -> SlipCorrection:
        """Read ``slip_correction.yaml``; ConfigError names the file and the key."""
        if not path.is_file():
            raise ConfigError(f"slip correction file not found: {path} (run "
                              "`exoter campaign slip` to make it)")
        top = load_section(path)
        lines = {}
        for item in top.items("lines"):
            k = item.number("speed_factor", lo=ACCELERATED_STEP_FACTOR_RANGE[0],
                            hi=ACCELERATED_STEP_FACTOR_RANGE[1])
            if k in lines:
                raise ConfigError(f"{path}: '{item.path}.speed_factor' = {k:g} appears twice")
            lines[k] = LinearCorrection(k, item.number("offset"), item.number("gain"))
        provenance = top.data.get("provenance") or {}
        if not isinstance(provenance, dict):
            raise ConfigError(f"{path}: 'provenance' must be a mapping")
        return cls(lines, dict(provenance))
