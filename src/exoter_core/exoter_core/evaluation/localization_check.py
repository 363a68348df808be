"""Is the localization filter consistent? (issue 25; evaluation only: the filter never sees
the truth.)

Per sensor profile, terrain and seed: a normal-driving run with the planner and the slip
estimator's pipeline in ``nd_source`` filter mode on the profile's sensors (its odometry
timeout and largest gap set for the VO's rate, as the VO sweep sets them), against the ground
truth of the same run:

* the slip: each valid ND estimate (the slip over the interval between two VO captures)
  against Eq. 1 over the same interval with the true body displacement along the true
  heading at its start and the true wheel advance (the median wheel, as the filter's
  no-slip advance): the share of estimates whose 1-sigma covers the truth (68 % for an honest
  1-sigma) and the mean normalised squared error (NEES, 1 for an honest 1-sigma);
* the pose: the filter's (x, y, yaw) at the run's last tick against the truth, its NEES with
  the filter's covariance (3 degrees of freedom; the visual odometry starts at the true pose,
  so the odom frame is the world's at t = 0). The runs are independent, so the mean over them
  has a chi-square band. Beside it, the last VO update's own NEES with its stated
  covariance: the filter's position is VO's, so its NEES cannot be better than VO's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig
from exoter_core.evaluation.runs import run_planned
from exoter_core.evaluation.vo_sweep import estimator_for_rate
from exoter_core.geometry import yaw_of
from exoter_core.metrics import slip_ratio
from exoter_core.onboard.estimation.estimator_inputs import WHEEL_JOINTS, tick_input
from exoter_core.onboard.estimation.slip_estimate import SOURCE_ND, InvalidReason
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.gait import NORMAL_DRIVING
from exoter_core.sensors.profile import SensorProfile
from exoter_core.world.sim import SimSettings, SimState

SETTLED_AFTER_S = 3.0  # the start's acceleration is not steady driving


@dataclass(frozen=True)
class LocalizationCheck:
    profile: str
    terrain: int
    seed: int
    estimates: int  # valid ND estimates compared
    covered: int  # of them, the true slip within their 1-sigma
    slip_nees_sum: float  # sum of (error / 1-sigma)^2
    slip_rms_error: float
    slip_std_mean: float
    pose_nees: float  # at the last tick (3 dof)
    vo_nees: float  # the last VO update's own, with its stated covariance (a reference)

    def row(self) -> dict[str, Any]:
        return {k: (round(v, 6) if isinstance(v, float) else v)
                for k, v in self.__dict__.items()}


def _wheel_angles(state: SimState) -> dict[str, float]:
    pos = dict(zip(state.joint_names, state.position.tolist(), strict=True))
    return {n: pos[n] for n in WHEEL_JOINTS}


def true_interval_slip(a: SimState, b: SimState, wheel_radius: float) -> float:
    """Eq. 1 over [a, b]: the true advance along the true heading at a against the wheels'
    (the median wheel's angle change times r)."""
    yaw = yaw_of(tuple(a.base_orientation_xyzw))
    d = b.base_position[:2] - a.base_position[:2]
    advance = float(d[0] * math.cos(yaw) + d[1] * math.sin(yaw))
    wa, wb = _wheel_angles(a), _wheel_angles(b)
    wheels = wheel_radius * float(np.median([wb[n] - wa[n] for n in WHEEL_JOINTS]))
    return slip_ratio(wheels, advance)


def localization_check_task(config: ProjectConfig, profiles: dict[str, SensorProfile],
                            duration_s: dict[str, float],
                            task: tuple[str, int, int]) -> LocalizationCheck:
    name, terrain, seed = task
    profile = profiles[name]
    run = run_planned(config, terrain, 0.0, NORMAL_DRIVING, duration_s[name],
                      SimSettings(seed=seed), keep_states=True, sensors=profile)
    rate = profile.visual_odometry.rate_hz if not profile.visual_odometry.ideal else 50.0
    odometry = estimator_for_rate(rate)
    pipeline = EstimatorPipeline(
        config.rover, nd_source="filter",
        localization=localization_settings(config.rover, config.locomotion.steering),
        vo_timeout_s=odometry["vo_timeout_s"], max_vo_gap_s=odometry["max_vo_gap_s"])
    states = {round(s.t, 6): s for s in run.states}
    errors, stds = [], []
    previous: tuple[float, InvalidReason] | None = None
    last_vo = None
    for readings, out in zip(run.readings, run.outputs, strict=True):
        for vo in readings.vo:
            pipeline.add_visual_odometry(vo)
            last_vo = vo
        for est in pipeline.update(tick_input(readings, out.state)):
            if est.source != SOURCE_ND:
                continue
            if (est.valid and previous is not None
                    and previous[1] is not InvalidReason.VO_REJECTED
                    and previous[0] >= SETTLED_AFTER_S):
                a, b = states.get(round(previous[0], 6)), states.get(round(est.t, 6))
                if a is not None and b is not None:
                    errors.append(est.sigma - true_interval_slip(a, b, config.rover.wheel_radius))
                    stds.append(est.sigma_std)
            if est.reason_code is not InvalidReason.VO_TIMEOUT:
                previous = (est.t, est.reason_code)
    assert pipeline.filter is not None
    final = pipeline.filter.state()
    truth = run.states[-1]
    pose_nees = vo_nees = math.nan
    if final is not None and final.anchored:
        pose_nees = _nees((final.x, final.y, final.yaw), final.covariance, truth)
    at_vo = states.get(round(last_vo.t_capture, 6)) if last_vo is not None else None
    if last_vo is not None and at_vo is not None and any(last_vo.covariance):
        vo_nees = _nees((last_vo.x, last_vo.y, last_vo.yaw), last_vo.covariance, at_vo)
    e, s = np.array(errors), np.array(stds)
    return LocalizationCheck(
        name, terrain, seed, len(errors), int(np.sum(np.abs(e) <= s)),
        float(np.sum((e / s) ** 2)) if len(e) else 0.0,
        float(np.sqrt(np.mean(e ** 2))) if len(e) else math.nan,
        float(np.mean(s)) if len(s) else math.nan, pose_nees, vo_nees)


def _nees(pose: tuple[float, float, float], covariance: tuple[float, ...],
          truth: SimState) -> float:
    """(x, y, yaw) error against the truth, normalised by the covariance (3 dof)."""
    err = np.array([pose[0] - truth.base_position[0], pose[1] - truth.base_position[1],
                    math.remainder(pose[2] - yaw_of(tuple(truth.base_orientation_xyzw)),
                                   math.tau)])
    return float(err @ np.linalg.solve(np.array(covariance).reshape(3, 3), err))


def chi2_band(dof: int, p: float = 0.95) -> tuple[float, float]:
    """The two-sided ``p`` band of a chi-square with ``dof`` degrees of freedom (the
    Wilson-Hilferty approximation, within 0.1 % from 30 dof on)."""
    z = {0.95: 1.959964}[p]
    lo, hi = (dof * (1.0 - 2.0 / (9.0 * dof) + s * z * math.sqrt(2.0 / (9.0 * dof))) ** 3
              for s in (-1.0, 1.0))
    return lo, hi


def summarise(checks: list[LocalizationCheck]) -> dict[str, Any]:
    """Per profile: the slip's 1-sigma coverage and NEES over every estimate, the pose NEES
    over the runs with its 95 % band."""
    out: dict[str, Any] = {}
    for name in dict.fromkeys(c.profile for c in checks):
        cs = [c for c in checks if c.profile == name]
        n = sum(c.estimates for c in cs)
        poses = [c.pose_nees for c in cs if math.isfinite(c.pose_nees)]
        vos = [c.vo_nees for c in cs if math.isfinite(c.vo_nees)]
        lo, hi = chi2_band(3 * len(poses)) if poses else (math.nan, math.nan)
        out[name] = {
            "runs": len(cs), "slip_estimates": n,
            "slip_coverage_1sigma": round(sum(c.covered for c in cs) / n, 4) if n else None,
            "slip_nees": round(sum(c.slip_nees_sum for c in cs) / n, 3) if n else None,
            "slip_rms_error": round(float(np.sqrt(sum(c.slip_rms_error ** 2 * c.estimates
                                                      for c in cs if c.estimates) / n)), 4)
            if n else None,
            "slip_std_mean": round(float(np.mean([c.slip_std_mean for c in cs
                                                  if c.estimates])), 4) if n else None,
            "pose_nees_mean": round(float(np.mean(poses)), 3) if poses else None,
            "pose_nees_band_95": [round(lo / len(poses), 3), round(hi / len(poses), 3)]
            if poses else None,
            "vo_nees_mean": round(float(np.mean(vos)), 3) if vos else None,
        }
    return out
