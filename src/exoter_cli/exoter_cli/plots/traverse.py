"""Figures of a course traverse: the path coloured by mode, estimated vs true slip, current.

The figures take :class:`TraverseTrace` objects, built from an in-process run
(:func:`trace_of_traverse`) or from a node-graph run's observations (the orchestration's
run result, see :mod:`exoter_cli.demo_report`). "True slip" is what the estimator
estimates: the steady normal-driving slip (Eq. 1) that the mode campaign measured on the
terrain and slope of the segment under base_link (``nd_slip`` of the BLM table cell); the
estimator never sees it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from exoter_core.onboard.estimation.slip_estimate import SOURCE_MODES
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.palette import MODE_COLOURS, MODE_SHORT, TERRAIN_COLOURS
from exoter_core.world.course import Course

# the shared palette (exoter_core.palette): the same colours as the markers and the videos
MODE_STYLE = {mode: (MODE_SHORT[mode], colour) for mode, colour in MODE_COLOURS.items()}
TERRAIN_SHADES = TERRAIN_COLOURS


@dataclass
class TraverseTrace:
    """One run along the course, as plain arrays."""

    label: str  # "adaptive", "fixed ND", ...
    t: np.ndarray  # s: poses
    x: np.ndarray  # m: base_link's path coordinate at t (world x on a straight course)
    modes: list[tuple[float, str]]  # (t from which, active mode)
    current_t: np.ndarray  # s
    current: np.ndarray  # A, total
    charge: np.ndarray  # A s, cumulative (the drive model's, integrated at the physics rate)
    estimates: list[tuple[float, str, float]] = field(default_factory=list)  # (t, mode, sigma)
    switches: list[tuple[float, str]] = field(default_factory=list)  # (t, new commanded mode)
    xy: np.ndarray | None = None  # (n, 2) m: base_link's true world position at t

    def x_at(self, t: np.ndarray | float) -> np.ndarray:
        return np.interp(t, self.t, self.x)

    def mode_at(self, t: float) -> str:
        mode = self.modes[0][1] if self.modes else "normal_driving"
        for t0, m in self.modes:
            if t0 <= t:
                mode = m
        return mode


def trace_of_traverse(label: str, run) -> TraverseTrace:  # noqa: ANN001 - TraverseResult
    """A :class:`~exoter_core.evaluation.traverse.TraverseResult` as a trace."""
    modes: list[tuple[float, str]] = []
    for t, m in zip(run.t, run.active_mode, strict=True):
        if not modes or modes[-1][1] != m:
            modes.append((float(t), m))
    est = [(e.t, SOURCE_MODES[e.source], e.sigma) for e in run.estimates if e.valid]
    return TraverseTrace(label, run.t, run.path_s, modes, run.t, run.total_current, run.charge,
                         est, [(d.t, d.mode) for d in run.switches],
                         np.column_stack([run.x, run.y]))


def true_slip(course: Course, table: BlmTable, x: np.ndarray) -> np.ndarray:
    """The campaign's steady ND slip of the segment under each ``x`` (see the module doc)."""
    segments = [course.segments[course.segment_at(float(xi))] for xi in x]
    return np.array([table.steady_nd_slip(s.terrain_id, s.slope_deg) for s in segments])


def _shade_segments(ax, course: Course) -> None:  # noqa: ANN001
    x0 = course.start_x
    for seg in course.segments:
        ax.axvspan(x0, x0 + seg.length, color=TERRAIN_SHADES.get(seg.terrain_id, "#dddddd"),
                   zorder=0)
        ax.text(x0 + seg.length / 2, 1.0, f"T{seg.terrain_id}\n{seg.slope_deg:g} deg",
                transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)
        x0 += seg.length


def _by_mode(ax, trace: TraverseTrace, xs: np.ndarray, ys: np.ndarray, ts: np.ndarray,  # noqa: ANN001
             lw: float = 2.5, labelled: set | None = None) -> None:
    modes = np.array([trace.mode_at(float(t)) for t in ts])
    labelled = set() if labelled is None else labelled
    start = 0
    for k in range(1, len(ts) + 1):
        if k == len(ts) or modes[k] != modes[start]:
            short, color = MODE_STYLE.get(modes[start], (modes[start], "k"))
            label = short if short not in labelled else None
            labelled.add(short)
            ax.plot(xs[start:k + 1], ys[start:k + 1], color=color, lw=lw, label=label)
            start = k


def plot_path(out: Path, course: Course, adaptive: TraverseTrace,
              baselines: list[TraverseTrace]) -> Path:
    ground = course.ground()
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True,
                                  gridspec_kw={"height_ratios": [1, 1.4]})
    xg = np.linspace(course.start_x, course.end_x, 400)
    ax.plot(xg, [ground.height_along(float(v)) for v in xg], color="0.4", lw=1)
    x = adaptive.x
    z = np.array([ground.height_along(float(v)) for v in x])
    _by_mode(ax, adaptive, x, z + 0.02, adaptive.t, lw=4)
    for k, (t_sw, mode) in enumerate(adaptive.switches):
        xs = float(adaptive.x_at(t_sw))
        ax.plot([xs], [ground.height_along(xs) + 0.02], "kv", ms=7)
        ax.annotate(f"selector: -> {MODE_STYLE.get(mode, (mode,))[0]} at {t_sw:.0f} s",
                    (xs, 0.0), xycoords=("data", "axes fraction"),
                    xytext=(3, 4 + 12 * (k % 3)),  # stacked: switches can be close
                    textcoords="offset points", fontsize=8)
    _shade_segments(ax, course)
    ax.set_ylabel("ground height (m)")
    ax.set_title(f"{course.name}: the adaptive run's path, coloured by the planner's active "
                 "mode", pad=24)
    ax.legend(loc="upper left", fontsize=8)
    labelled: set = set()
    _by_mode(ax2, adaptive, adaptive.x, adaptive.t, adaptive.t, labelled=labelled)
    ax2.text(float(adaptive.x[-1]), float(adaptive.t[-1]), f" {adaptive.label}", fontsize=8)
    for b in baselines:
        _by_mode(ax2, b, b.x, b.t, b.t, lw=1.2, labelled=labelled)
        ax2.text(float(b.x[-1]), float(b.t[-1]), f" {b.label}", fontsize=8)
    _shade_segments(ax2, course)
    ax2.set_xlabel("base_link along the course (m)")
    ax2.set_ylabel("time (s)")
    ax2.set_xlim(course.start_x, course.end_x)
    ax2.legend(loc="upper left", fontsize=8)
    return _save(fig, out / "traverse_path_modes.png")


def plot_slip(out: Path, course: Course, table: BlmTable, adaptive: TraverseTrace) -> Path:
    fig, ax = plt.subplots(figsize=(9, 4))
    xg = np.linspace(course.start_x, course.end_x, 600)
    ax.plot(xg, true_slip(course, table, xg), color="k", lw=1.5,
            label="true: campaign's steady ND slip of the segment")
    for mode, marker, size in (("normal_driving", ".", 3), ("wheel_walking", "D", 25)):
        pts = [(t, s) for t, m, s in adaptive.estimates if m == mode]
        if pts:
            ts, sig = np.array(pts).T
            short, color = MODE_STYLE[mode]
            name = "ND estimate (Eq. 1)" if mode == "normal_driving" else \
                "WW accelerated-step estimate (Eq. 20, corrected)"
            ax.scatter(adaptive.x_at(ts), sig, s=size, marker=marker, color=color, label=name,
                       zorder=3)
    _shade_segments(ax, course)
    ax.set_xlim(course.start_x, course.end_x)
    ax.set_xlabel("base_link along the course (m)")
    ax.set_ylabel("slip")
    ax.set_title("Estimated vs true slip (adaptive run)", pad=24)
    ax.legend(loc="upper left", fontsize=8)
    return _save(fig, out / "traverse_slip.png")


def plot_current(out: Path, course: Course, traces: list[TraverseTrace]) -> Path:
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    styles = ["-", "--", ":"]
    for k, tr in enumerate(traces):
        x = tr.x_at(tr.current_t)
        ax.plot(x, _charge_rate(tr.current_t, tr.charge, 2.0), styles[k % 3], lw=1.2,
                label=tr.label)
        ax2.plot(x, tr.charge - tr.charge[0], styles[k % 3], label=tr.label)
    for a in (ax, ax2):
        _shade_segments(a, course)
        a.legend(loc="upper left", fontsize=8)
    ax.set_ylabel("total drive current (A):\ncharge over the last 2 s")
    ax.set_title("Drive current along the course", pad=24)
    ax2.set_ylabel("charge (A s)")
    ax2.set_xlabel("base_link along the course (m)")
    ax2.set_xlim(course.start_x, course.end_x)
    return _save(fig, out / "traverse_current.png")


def _save(fig, path: Path) -> Path:  # noqa: ANN001 - a matplotlib Figure
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def _charge_rate(t: np.ndarray, charge: np.ndarray, window_s: float) -> np.ndarray:
    """The current as the cost model defines it (exoter_core.cost): the charge over the last
    ``window_s`` divided by it (the samples' own mean would miss wheel walking's peaks
    between them); over the first window, from the start."""
    if len(t) < 2:
        return np.zeros_like(charge)
    lo = np.searchsorted(t, t - window_s + 1e-9)
    span = t - t[lo]
    with np.errstate(invalid="ignore", divide="ignore"):
        rate = (charge - charge[lo]) / span
    return np.where(span > 0, rate, 0.0)


def plot_traverse(out: Path, course: Course, table: BlmTable, adaptive: TraverseTrace,
                  baselines: list[TraverseTrace]) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    figures = [plot_path(out, course, adaptive, baselines),
               plot_slip(out, course, table, adaptive),
               plot_current(out, course, [adaptive, *baselines])]
    if course.bends and adaptive.xy is not None:
        figures.append(plot_plan(out, course, adaptive, baselines))
    return figures


def plot_plan(out: Path, course: Course, adaptive: TraverseTrace,
              baselines: list[TraverseTrace]) -> Path:
    """Top: the course's terrain patches along its centreline and the rover's true path over
    them, coloured by mode (the adaptive run thick, the baselines thin). Bottom: each run's
    true cross-track error along the course (the top view cannot show centimetres)."""
    centreline = course.centreline()
    half_width = 0.45  # m drawn each side of the centreline (the rover is 0.62 m wide)
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(10, 7.5),
                                  gridspec_kw={"height_ratios": [1.5, 1]})
    for i, seg in enumerate(course.segments):
        p = centreline.pieces[i]
        u = np.linspace(0.0, p.length, 40)
        pts = np.array([p.point(float(v)) for v in u])
        nx, ny = -np.sin(pts[:, 2]), np.cos(pts[:, 2])
        left = np.column_stack([pts[:, 0] + half_width * nx, pts[:, 1] + half_width * ny])
        right = np.column_stack([pts[:, 0] - half_width * nx, pts[:, 1] - half_width * ny])
        poly = np.vstack([left, right[::-1]])
        ax.fill(poly[:, 0], poly[:, 1], color=TERRAIN_SHADES.get(seg.terrain_id, "#dddddd"),
                ec="0.6", lw=0.5, zorder=0)
        mid = p.point(p.length / 2)
        ax.annotate(f"T{seg.terrain_id} {seg.slope_deg:g} deg"
                    + (f"\nturn {seg.turn_deg:+g} deg" if seg.turn_deg else ""),
                    (mid[0] + 0.3 * np.sin(mid[2]), mid[1] - 0.3 * np.cos(mid[2])),
                    ha="center", va="center", fontsize=8, zorder=3)
        ax.plot(pts[:, 0], pts[:, 1], color="0.5", lw=0.8, ls="--", zorder=1)
    labelled: set = set()
    labelled2: set = set()
    for trace, lw in ([(adaptive, 3.0)] + [(b, 1.2) for b in baselines]):
        if trace.xy is None:
            continue
        _by_mode(ax, trace, trace.xy[:, 0], trace.xy[:, 1], trace.t, lw=lw, labelled=labelled)
        lateral = np.array([course.progress(float(x), float(y))[1] for x, y in trace.xy])
        _by_mode(ax2, trace, trace.x, 100.0 * lateral, trace.t, lw=lw, labelled=labelled2)
        ax2.text(float(trace.x[-1]), 100.0 * float(lateral[-1]), f" {trace.label}", fontsize=8,
                 va="center")
    ax.set_aspect("equal")
    ax.set_xlabel("world x (m)")
    ax.set_ylabel("world y (m)")
    ax.set_title(f"{course.name}: the true paths over the ground (top view), coloured by the "
                 "planner's active mode; dashed: the centreline", fontsize=10)
    ax.legend(loc="upper left", fontsize=8)
    ax2.axhline(0.0, color="0.5", lw=0.8, ls="--")
    x0 = course.start_x
    for seg in course.segments:
        if seg.turn_deg:
            ax2.axvspan(x0, x0 + seg.length, color="0.92", zorder=0)
            ax2.text(x0 + seg.length / 2, 1.0, f"bend {seg.turn_deg:+g} deg",
                     transform=ax2.get_xaxis_transform(), ha="center", va="bottom", fontsize=8)
        x0 += seg.length
    ax2.set_xlim(course.start_x, course.end_x + 0.8)
    ax2.set_xlabel("base_link along the course (m)")
    ax2.set_ylabel("cross-track error (cm, left +)")
    ax2.set_title("true cross-track error: adaptive thick, fixed modes thin (labelled at "
                  "their ends)", fontsize=9, pad=14)
    ax2.legend(loc="upper left", fontsize=8)
    return _save(fig, out / "traverse_plan_modes.png")
