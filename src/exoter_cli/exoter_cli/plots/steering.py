"""The steering campaign's figure: achieved against commanded yaw rate per terrain."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.ticker import NullFormatter, ScalarFormatter


def plot_turning(out: Path, rows: list[dict]) -> Path:
    """Left: achieved vs commanded yaw rate (turns at the speed, the R_min turn, the point
    turn); right: achieved turning radius vs commanded, per terrain."""
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(11, 4.6))
    terrains = sorted({r["terrain"] for r in rows})
    colors = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    top = max(abs(r["yaw_rate_commanded_radps"]) for r in rows) * 1.1
    ax.plot([0, top], [0, top], color="0.6", lw=1, ls="--", label="achieved = commanded")
    for k, t in enumerate(terrains):
        c = colors[k % len(colors)]
        mine = [r for r in rows if r["terrain"] == t]
        for label, marker in (("turn", "o"), ("r_min", "s"), ("point_turn", "^"),
                              ("ww_turn", "x")):
            pts = [r for r in mine if r["label"] == label]
            if not pts:
                continue
            ax.plot([r["yaw_rate_commanded_radps"] for r in pts],
                    [r["yaw_rate_achieved_radps"] for r in pts], marker=marker, color=c,
                    ls={"turn": "-", "ww_turn": ":"}.get(label, "none"),
                    label={"turn": f"terrain {t} ND", "ww_turn": f"terrain {t} WW"}.get(label))
        moving = [r for r in mine if r["label"] in ("turn", "r_min")]
        ax2.plot([r["radius_commanded_m"] for r in moving],
                 [min(r["radius_achieved_m"], 50.0) for r in moving], marker="o", color=c,
                 label=f"terrain {t}")
    ax.set_xlabel("commanded yaw rate (rad/s)")
    ax.set_ylabel("achieved yaw rate (rad/s, true yaw)")
    ax.set_title("ND: o turns at the speed, s at R_min, ^ point turn; WW: x (stepping side "
                 "steered)", fontsize=9)
    ax.legend(fontsize=8)
    lim = max(r["radius_commanded_m"] for r in rows) * 1.1
    ax2.plot([0, lim], [0, lim], color="0.6", lw=1, ls="--", label="achieved = commanded")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    for axis in (ax2.xaxis, ax2.yaxis):
        axis.set_major_formatter(ScalarFormatter())
        axis.set_minor_formatter(NullFormatter())
    ticks = [0.3, 0.5, 1.0, 2.0, 4.0]
    ax2.set_xticks(ticks)
    ax2.set_yticks(ticks)
    ax2.set_xlabel("commanded turning radius (m)")
    ax2.set_ylabel("achieved turning radius (m; capped at 50)")
    ax2.set_title("normal driving: turning radius (the smallest: the R_min command)",
                  fontsize=9)
    ax2.legend(fontsize=8)
    fig.tight_layout()
    path = out / "fig_turning.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
