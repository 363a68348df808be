"""The visual-odometry sensitivity sweep (issue 12): the demo course driven by the adaptive
selector with the VO's errors scaled and its rate changed, beside the oracle and the fixed
modes. Where does the selector's choice start to cost charge or time?

One :func:`sweep_task` per point, in-process (the cores of the node graph); the estimator's
odometry timeout and largest gap follow the rate (``vo_timeout_s`` = 3 update periods,
``max_vo_gap_s`` = 2.5, at least the 1 Hz defaults), as a user sets them for their VO. The
adaptive runs are made for each of the estimator's normal-driving sources (``nd_source``:
``window``, Eq. 1 over a window; ``filter``, the localization filter, issue 25), so the figure
shows both.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.traverse import ADAPTIVE, run_traverse
from exoter_core.onboard.estimation.slip_correction import SlipCorrection
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import SelectorSettings
from exoter_core.onboard.selection.switch_costs import SwitchCostTable
from exoter_core.sensors.profile import SensorProfile, scaled_visual_odometry
from exoter_core.world.course import Course

VO_ERROR_SCALES = (0.5, 1.0, 2.0, 4.0)
VO_RATES_HZ = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0)
ND_SOURCES = ("window", "filter")


@dataclass(frozen=True)
class SweepPoint:
    mode: str  # ADAPTIVE, or a baseline (oracle, normal_driving, wheel_walking)
    error_scale: float  # the VO errors x this (1: the profile's own)
    rate_hz: float  # the VO rate
    nd_source: str = "window"  # the estimator's normal-driving slip (adaptive runs)


@dataclass(frozen=True)
class SweepResult:
    point: SweepPoint
    ended_by: str
    distance_m: float
    duration_s: float
    charge_as: float
    as_per_m: float
    switches: int
    switch_times_s: tuple[float, ...] = ()  # the selector's switch decisions
    switch_x_m: tuple[float, ...] = ()  # base_link x (ground truth) at them


def sweep_points(profile: SensorProfile,
                 nd_sources: tuple[str, ...] = ND_SOURCES) -> list[SweepPoint]:
    """The baselines at the profile's own VO, then the adaptive runs for each ND source:
    every error scale at the profile's rate, every rate at its own errors (the shared point
    once)."""
    rate = profile.visual_odometry.rate_hz
    points = [SweepPoint(m, 1.0, rate) for m in ("oracle", "normal_driving", "wheel_walking")]
    grid = [(s, rate) for s in VO_ERROR_SCALES] + [(1.0, r) for r in VO_RATES_HZ]
    for source in nd_sources:
        for scale, r in dict.fromkeys(grid):
            points.append(SweepPoint(ADAPTIVE, scale, r, source))
    return points


def estimator_for_rate(rate_hz: float) -> dict[str, float]:
    period = 1.0 / rate_hz
    return {"vo_timeout_s": max(3.0, 3.0 * period), "max_vo_gap_s": max(2.5, 2.5 * period)}


def estimator_of(config: ProjectConfig, point: SweepPoint) -> dict[str, Any]:
    """The estimator's settings of a point: the rate's, and its ND source."""
    out: dict[str, Any] = dict(estimator_for_rate(point.rate_hz))
    if point.nd_source != "window":
        out["nd_source"] = point.nd_source
        out["localization"] = localization_settings(config.rover, config.locomotion.steering)
    return out


def sweep_task(config: ProjectConfig, course: Course, table: BlmTable,
               correction: SlipCorrection, settings: SelectorSettings,
               switch_costs: SwitchCostTable | None, profile: SensorProfile,
               max_duration_s: float, seed: int, point: SweepPoint) -> SweepResult:
    """One point of the sweep: the course driven with the scaled profile."""
    vo = profile.visual_odometry
    sensors = (profile if (point.error_scale == 1.0 and point.rate_hz == vo.rate_hz) else
               scaled_visual_odometry(profile, point.error_scale, point.rate_hz))
    run = run_traverse(config, course, point.mode, table, correction, max_duration_s,
                       settings, seed=seed, sensors=sensors,
                       estimator=estimator_of(config, point), switch_costs=switch_costs)
    xs = [float(run.x[min(int(round(d.t / (run.t[1] - run.t[0]))), len(run.x) - 1)])
          for d in run.switches] if len(run.t) > 1 else []
    return SweepResult(point, run.ended_by, run.distance_m, run.duration_s, run.charge_as,
                       run.as_per_m, len(run.switches),
                       tuple(round(d.t, 2) for d in run.switches), tuple(round(x, 3) for x in xs))
