"""The current audit's stacked bars: mean current by drive group and by cause."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

SHORT = {"normal_driving": "ND", "wheel_walking": "WW"}
GROUP_COLORS = {"walking": "tab:cyan", "walking, bracing": "tab:blue",
                "walking, stepping": "lightskyblue", "wheels": "tab:brown",
                "wheels, bracing": "tab:orange", "wheels, stepping": "navajowhite",
                "steering": "tab:gray"}
CAUSE_COLORS = {"rotor_planned": "tab:red", "rotor_tracking": "lightsalmon",
                "gear_friction": "tab:purple", "leg_interaction": "tab:green",
                "body_load": "tab:olive"}


def _stack(ax: Axes, labels: list[str], parts: dict[str, np.ndarray], colors: dict[str, str],
           totals: np.ndarray) -> tuple[float, float]:
    """Stacked bars (parts above and below zero apart); returns the data's (bottom, top)."""
    x = np.arange(len(labels))
    pos = np.zeros(len(labels))
    neg = np.zeros(len(labels))
    for name, vals in parts.items():
        up = np.where(vals > 0, vals, 0.0)
        down = np.where(vals < 0, vals, 0.0)
        ax.bar(x, up, bottom=pos, color=colors[name], label=name, width=0.7)
        ax.bar(x, down, bottom=neg, color=colors[name], width=0.7)
        pos += up
        neg += down
    ax.plot(x, totals, "k_", markersize=18, markeredgewidth=2, label="measured total")
    ax.axhline(0.0, color="k", lw=0.6)
    ax.set_xticks(x)
    ax.set_xticklabels(labels, rotation=0, fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    return float(min(neg.min(), 0.0)), float(max(pos.max(), totals.max()))


def plot_current_audit(path: Path, rows: list[dict], summary: list[dict]) -> Path:
    models = list(dict.fromkeys(r["drive_model"] for r in summary))
    fig, axes = plt.subplots(len(models), 2, figsize=(13, 3.6 * len(models)), squeeze=False,
                             sharey="row")
    for row, model in enumerate(models):
        runs = [s for s in summary if s["drive_model"] == model]
        labels = [f"T{s['terrain']} {s['slope_deg']:g}°\n{SHORT[s['mode']]}" for s in runs]
        keys = [(s["terrain"], s["slope_deg"], s["mode"]) for s in runs]
        mine = [r for r in rows if r["drive_model"] == model]
        spans = []
        for col, (field, colors) in enumerate((("group", GROUP_COLORS),
                                               ("cause", CAUSE_COLORS))):
            names = [n for n in colors if any(r[field] == n for r in mine)]
            parts = {n: np.array([sum(r["mean_current_a"] for r in mine
                                      if (r["terrain"], r["slope_deg"], r["mode"]) == k
                                      and r[field] == n) for k in keys]) for n in names}
            ax = axes[row][col]
            spans.append(_stack(ax, labels, parts, colors,
                                np.array([s["mean_current_a"] for s in runs])))
            ax.set_title(f"{model}: by {'drive group' if field == 'group' else 'cause'}",
                         fontsize=10)
            if col == 0:
                ax.set_ylabel("mean current (A)")
            ax.legend(fontsize=7, loc="upper left")
        bottom, top = min(b for b, _ in spans), max(t for _, t in spans)
        axes[row][0].set_ylim(bottom - 0.05 * (top - bottom), top + 0.1 * (top - bottom))
    fig.suptitle("Where the motor current goes (exoter audit currents; parts below zero "
                 "oppose the motor's torque)", fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
