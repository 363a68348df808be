"""The campaigns' CSV tables: one header row, then one row per record, numbers as the
shipped tables print them (6 decimals; nan, inf, -inf; true / false)."""

from __future__ import annotations

import csv
import math
from pathlib import Path
from typing import Any


def format_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return f"{value:.6f}"
    return str(value)


def write_csv(path: Path, columns: list[str], rows: list[dict]) -> None:
    """``rows`` (mappings with at least ``columns``) under a header of ``columns``."""
    with open(path, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(columns)
        for r in rows:
            w.writerow([format_value(r[c]) for c in columns])
