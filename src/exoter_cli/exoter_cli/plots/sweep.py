"""The visual-odometry sweep's figure: the adaptive run's A s/m and time against the VO's
error scale and rate, the oracle and the fixed modes as lines."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

BASELINES = {"oracle": ("oracle", "tab:green"), "normal_driving": ("fixed ND", "tab:orange"),
             "wheel_walking": ("fixed WW", "tab:blue")}


SOURCES = {"window": ("adaptive, ND window (before)", "k", "o-", 0.93),
           "filter": ("adaptive, ND filter (after)", "tab:purple", "s-", 0.78)}


def plot_vo_sweep(out: Path, rows: list[dict]) -> Path:
    base_rate = next(r["vo_rate_hz"] for r in rows if r["mode"] != "adaptive")
    fig, axes = plt.subplots(2, 2, figsize=(11, 7.5), sharey="row")
    for source, (name, color, style, mark_y) in SOURCES.items():
        adaptive = [r for r in rows if r["mode"] == "adaptive"
                    and r.get("nd_source", "window") == source]
        if not adaptive:
            continue
        by_scale = sorted((r for r in adaptive if r["vo_rate_hz"] == base_rate),
                          key=lambda r: r["vo_error_scale"])
        by_rate = sorted((r for r in adaptive if r["vo_error_scale"] == 1.0),
                         key=lambda r: r["vo_rate_hz"])
        for col, (series, key) in enumerate(((by_scale, "vo_error_scale"),
                                             (by_rate, "vo_rate_hz"))):
            for row, metric in enumerate(("as_per_m", "time_s")):
                ax = axes[row][col]
                xs = [r[key] for r in series]
                ys = [r[metric] if r["ended_by"] == "course_end" else math.nan for r in series]
                ax.plot(xs, ys, style, color=color, label=f"{name}, completed")
                for r in (r for r in series if r["ended_by"] != "course_end"):
                    # a run that did not complete has no A s/m and no course time
                    ax.plot([r[key]], [mark_y], "x", color=color, ms=10, mew=2,
                            transform=ax.get_xaxis_transform())
                    ax.annotate(f"{source}: did not complete\n({r['ended_by']}, x = "
                                f"{r['distance_m']:.2f} m)", (r[key], mark_y - 0.04),
                                xycoords=("data", "axes fraction"), ha="left", va="top",
                                fontsize=7, color=color)
    for col, (key, label) in enumerate((
            ("vo_error_scale", f"VO error scale (at {base_rate:g} Hz)"),
            ("vo_rate_hz", "VO rate, Hz (errors x1)"))):
        for row, (metric, unit) in enumerate((("as_per_m", "A s/m"), ("time_s", "time, s"))):
            ax = axes[row][col]
            xs = sorted({r[key] for r in rows if r["mode"] == "adaptive"
                         and (r["vo_error_scale"] == 1.0 if key == "vo_rate_hz"
                              else r["vo_rate_hz"] == base_rate)})
            for r in rows:
                if r["mode"] in BASELINES:
                    name, color = BASELINES[r["mode"]]
                    if r["ended_by"] == "course_end" and math.isfinite(r[metric]):
                        ax.axhline(r[metric], color=color, ls="--", lw=1, label=name)
                    else:  # no line: it has no figure for the whole course
                        ax.plot([], [], ls="none", label=f"{name}: did not complete "
                                f"({r['ended_by']} at x = {r['distance_m']:.2f} m)")
            ax.set_xscale("log", base=2)
            ax.set_xticks(xs, [f"{x:g}" for x in xs])
            ax.set_xlabel(label)
            ax.set_ylabel(unit)
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.suptitle("Adaptive mode selection on the demo course vs visual-odometry quality")
    fig.tight_layout()
    path = out / "vo_sweep.png"
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
