"""Figures 13 and 14 of the paper from our slip campaign."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def plot_slip_figures(out: Path, rows: list[dict], rows_eq20: list[dict],
                      factors: list[float]) -> list[Path]:
    """Fig. 13: error per terrain for each speed increment; Fig. 14: max error and turning
    radius against the speed increment. Both for the corrected and the Eq. 20 estimate."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, table, title in ((axes[0], rows_eq20, "Eq. 20 as written"),
                             (axes[1], rows, "corrected (leave one terrain out)")):
        for k in factors:
            sel = sorted((r for r in table if r["speed_factor"] == k), key=lambda r: r["terrain"])
            ax.plot([r["terrain"] for r in sel], [100 * r["error"] for r in sel], marker="o",
                    label=f"x{k:g}")
        ax.set_title(title)
        ax.set_xlabel("terrain")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("slip estimation error (%)")
    axes[1].legend(ncol=2, fontsize=8)
    fig.suptitle("Slip estimation error per terrain and speed increment (cf. paper Fig. 13)")
    fig.tight_layout()
    p13 = out / "fig13_slip_error.png"
    fig.savefig(p13, dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for table, style, label in ((rows_eq20, "s--", "Eq. 20"), (rows, "o-", "corrected")):
        errs = [100 * max(r["error"] for r in table if r["speed_factor"] == k) for k in factors]
        ax.plot(factors, errs, style, label=f"max error, {label}")
    ax.set_xlabel("speed increment k")
    ax.set_ylabel("max slip error (%)")
    ax2 = ax.twinx()
    radius = [min(r["turn_radius_m"] for r in rows if r["speed_factor"] == k) for k in factors]
    shown = [rr if math.isfinite(rr) else float("nan") for rr in radius]
    ax2.plot(factors, shown, "^:", color="tab:green", label="turning radius (Eqs. 21-22)")
    ax2.set_ylabel("turning radius (m); x1 does not turn")
    lines = ax.get_legend_handles_labels()
    lines2 = ax2.get_legend_handles_labels()
    ax.legend(lines[0] + lines2[0], lines[1] + lines2[1], fontsize=8, loc="upper center")
    ax.set_title("Max error and turning radius vs speed increment (cf. paper Fig. 14)")
    fig.tight_layout()
    p14 = out / "fig14_error_vs_turning.png"
    fig.savefig(p14, dpi=110)
    plt.close(fig)
    return [p13, p14]


def plot_slip_seed_errors(out: Path, summaries: list[dict], labels: list[str],
                          installed: list[dict] | None = None) -> Path:
    """Table 5 over seeds, side by side per sensor profile: per speed factor the mean and the
    max error (corrected, leave one terrain out) over every terrain and seed; with
    ``installed``, also the mean error with the installed correction lines."""
    fig, ax = plt.subplots(figsize=(8, 4.2))
    width = 0.8 / len(summaries)
    factors = list(summaries[0]["corrected_loo"]["per_factor"])
    xs = np.arange(len(factors))
    for i, (s, label) in enumerate(zip(summaries, labels, strict=True)):
        per = s["corrected_loo"]["per_factor"]
        mean = [100 * per[k]["mean_error"] for k in factors]
        top = [100 * per[k]["max_error"] for k in factors]
        x = xs + (i - (len(summaries) - 1) / 2) * width
        ax.bar(x, mean, width, label=f"{label}: mean", alpha=0.85)
        ax.plot(x, top, "v", color="k", ms=6, label="max" if i == 0 else None)
        if installed is not None:
            inst = [100 * installed[i][k]["mean_error"] for k in factors]
            ax.plot(x, inst, "o", mfc="none", mec="tab:red", ms=7,
                    label="mean with the installed lines" if i == 0 else None)
    seeds = len(summaries[0].get("seeds", [0]))
    ax.set_xticks(xs, [f"x{float(k):g}" for k in factors])
    ax.set_xlabel("speed factor k of the accelerated step")
    ax.set_ylabel("slip estimation error (%)")
    ax.set_title(f"Table 5 over {seeds} seeds x 6 terrains: corrected leave one terrain out "
                 "(bars, max)", fontsize=10)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = out / "slip_seed_errors.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
