"""The selector benchmark's figures: performance profiles and each onboard selector's A s/m
against the better fixed mode's."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from exoter_core.evaluation.benchmark_report import PROFILE_TAUS, Instance

STYLE = {"normal_driving": ("tab:orange", "--"), "wheel_walking": ("tab:blue", "--"),
         "oracle": ("tab:gray", ":"), "plan": ("black", "-"),
         "paper_eq23": ("tab:purple", "-."), "adaptive": ("tab:green", "-")}


def plot_profiles(path: Path, summary: dict, selectors: list[str]) -> Path:
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key, what in ((axes[0], "profile_as_per_m", "A s/m"),
                          (axes[1], "profile_time", "time")):
        for s in selectors:
            colour, ls = STYLE.get(s, (None, "-"))
            ax.step(PROFILE_TAUS, [100 * v for v in summary[s][key]], where="post", label=s,
                    color=colour, linestyle=ls)
        ax.set_xlabel(f"tau: {what} / the reference's")
        ax.set_ylabel("instances with ratio <= tau (%)")
        ax.set_xlim(1.0, 2.0)
        ax.set_ylim(0, 101)
        ax.grid(alpha=0.3)
        ax.set_title(f"Performance profile, {what}")
    axes[0].legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def plot_ratio_scatter(path: Path, insts: list[Instance], selectors: list[str]) -> Path:
    fig, ax = plt.subplots(figsize=(6, 5))
    top = 1.0
    for s in selectors:
        xs, ys = [], []
        for i in insts:
            r = i.records.get(s)
            if not i.feasible or r is None or not math.isfinite(i.better_fixed_as_per_m):
                continue
            mine = r["as_per_m"] if r["completed"] and r["as_per_m"] is not None else math.nan
            xs.append(i.better_fixed_as_per_m)
            ys.append(mine)
        colour, _ = STYLE.get(s, (None, "-"))
        ax.scatter(xs, ys, s=10, alpha=0.7, label=s, color=colour)
        top = max([top, *[v for v in xs + ys if math.isfinite(v)]])
    ax.plot([0.1, top], [0.1, top], color="k", lw=0.8)
    ax.plot([0.1, top], [0.105, 1.05 * top], color="k", lw=0.6, ls=":", label="+5 %")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("better fixed mode's A s/m")
    ax.set_ylabel("selector's A s/m (completed runs)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title("Each instance: the selector against the better fixed mode")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
