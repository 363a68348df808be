"""Figures 9-12 of the paper from our mode-comparison campaign."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

from exoter_core.palette import MODE_COLOURS, MODE_SHORT

MODES = {m: (MODE_SHORT[m], MODE_COLOURS[m]) for m in ("normal_driving", "wheel_walking")}


def _mean(rows: list[dict], terrain: int, slope: float, mode: str, key: str) -> float:
    vals = [r[key] for r in rows if (r["terrain"], r["slope_deg"], r["mode"]) == (terrain, slope,
                                                                                     mode)]
    vals = [v for v in vals if math.isfinite(v)]
    return float(np.mean(vals)) if vals else math.nan


def plot_mode_figures(out: Path, rows: list[dict], cells: list[dict], terrains: list[int],
                      slopes: list[float]) -> list[Path]:
    paths = []
    for number, key, ylabel, title in (
        (9, "current_a", "mean current (A)", "Mean current (cf. paper Fig. 9)"),
        (10, "speed_mps", "mean speed (m/s)", "Mean speed (cf. paper Fig. 10)"),
        (11, "as_per_m", "A s/m", "Charge per metre (cf. paper Fig. 11)"),
    ):
        fig, axes = plt.subplots(1, len(terrains), figsize=(2.6 * len(terrains), 3.4),
                                 sharey=True, squeeze=False)
        for ax, t in zip(axes[0], terrains, strict=True):
            for mode, (short, color) in MODES.items():
                vals = [_mean(rows, t, s, mode, key) for s in slopes]
                if key == "speed_mps":  # stuck runs as zero speed, as the paper plots them
                    vals = [max(v, 0.0) for v in vals]
                ax.plot(slopes, vals, "o-", color=color, label=short)
            ax.set_title(f"terrain {t}")
            ax.set_xlabel("slope (deg)")
            ax.grid(alpha=0.3)
            if key == "as_per_m":
                ax.set_yscale("log")
        axes[0][0].set_ylabel(ylabel)
        axes[0][-1].legend()
        fig.suptitle(title)
        fig.tight_layout()
        p = out / f"fig{number:02d}_{key}.png"
        fig.savefig(p, dpi=110)
        plt.close(fig)
        paths.append(p)

    # Fig. 12: BLM map, yellow ND, blue WW, grey stuck; the value of Eq. 23 in each cell
    code = {"normal_driving": 2, "wheel_walking": 0, "stuck": 1}
    grid = np.array([[code[next(c["best_mode"] for c in cells
                                if (c["terrain"], c["slope_deg"]) == (t, s))]
                      for t in terrains] for s in slopes])
    fig, ax = plt.subplots(figsize=(1.2 * len(terrains) + 2, 0.8 * len(slopes) + 1.5))
    ax.imshow(grid, cmap=ListedColormap(["#4c72b0", "#bbbbbb", "#e5c34b"]), vmin=0, vmax=2,
              origin="lower", aspect="auto")
    for i, s in enumerate(slopes):
        for j, t in enumerate(terrains):
            c = next(c for c in cells if (c["terrain"], c["slope_deg"]) == (t, s))
            if c["best_mode"] == "stuck":
                text = "stuck"
            elif math.isinf(c["av_nd"]):
                text = "ND stuck"
            elif math.isinf(c["av_ww"]):
                text = "WW stuck"
            else:
                text = f"{c['blm_as_per_m']:+.0f}"
            ax.text(j, i, text, ha="center", va="center", fontsize=8)
    ax.set_xticks(range(len(terrains)), [str(t) for t in terrains])
    ax.set_yticks(range(len(slopes)), [f"{s:g}" for s in slopes])
    ax.set_xlabel("terrain")
    ax.set_ylabel("slope (deg)")
    ax.set_title("BLM = AV_WW - AV_ND (A s/m): yellow ND, blue WW, grey stuck (cf. Fig. 12)",
                 fontsize=9)
    fig.tight_layout()
    p = out / "fig12_blm_map.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    paths.append(p)
    return paths
