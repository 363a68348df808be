"""The steering campaign (issue 14, ROS-free): how well normal driving turns, and what the
heading hold and the path follower do on the demo course.

Turning (``turning_task``): normal driving (or wheel walking) on one flat terrain, the
planner commanded a body speed and a yaw rate (``/cmd_vel``), open loop (no heading hold:
the commanded yaw rate is what the wheels get), for ``TURN_RUN_S``; the achieved yaw rate is
the slope of the true yaw over the steady part (t >= ``TURN_STEADY_S``), the achieved speed
the true path length over it per second, the achieved turning radius their ratio. A command
at the smallest turning radius (``R_min``, :mod:`exoter_core.onboard.planning.steering`) gives the
smallest radius the rover achieves on that terrain; a point turn (v = 0) its yaw rate in place.

Heading (``heading_task``): the course traverse of :mod:`exoter_core.evaluation.traverse` in one
fixed mode, with the heading hold and the path follower on or off, on the default sensor profile:
the final heading error (the true yaw against the centreline's tangent at the rover's projection,
averaged over the last ``FINAL_WINDOW_S``: the side gait sways the heading within a step), the
largest one, and the true cross-track error (max, RMS).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.config import ProjectConfig, with_heading_hold
from exoter_core.geometry import yaw_of
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, GaitPlanner
from exoter_core.onboard.planning.steering import WheelBase
from exoter_core.sensors.profile import SensorProfile
from exoter_core.world.course import Course
from exoter_core.world.sim import ExoterSim, SimSettings

TURN_RUN_S = 30.0
TURN_STEADY_S = 10.0  # s: steering settled, speed ramped, sinkage steady
FINAL_WINDOW_S = 3.0  # s: the heading error at the end is the mean over this


@dataclass(frozen=True)
class TurnTask:
    terrain_id: int
    speed_mps: float
    yaw_rate_radps: float  # commanded
    label: str  # "turn", "r_min", "point_turn", "ww_turn"
    mode: str = NORMAL_DRIVING


@dataclass(frozen=True)
class TurnResult:
    task: TurnTask
    commanded_yaw_rate: float  # after the planner's turning-radius limit
    achieved_yaw_rate: float
    achieved_speed: float

    @property
    def commanded_radius(self) -> float:
        if self.task.speed_mps == 0.0 or self.commanded_yaw_rate == 0.0:
            return 0.0
        return self.task.speed_mps / abs(self.commanded_yaw_rate)

    @property
    def achieved_radius(self) -> float:
        if self.achieved_yaw_rate == 0.0:
            return math.inf
        return self.achieved_speed / abs(self.achieved_yaw_rate)

    def row(self) -> dict[str, float | int | str]:
        return {"terrain": self.task.terrain_id, "mode": self.task.mode,
                "label": self.task.label,
                "speed_mps": self.task.speed_mps,
                "yaw_rate_requested_radps": self.task.yaw_rate_radps,
                "yaw_rate_commanded_radps": self.commanded_yaw_rate,
                "yaw_rate_achieved_radps": self.achieved_yaw_rate,
                "yaw_rate_ratio": (self.achieved_yaw_rate / self.commanded_yaw_rate
                                   if self.commanded_yaw_rate else math.nan),
                "speed_achieved_mps": self.achieved_speed,
                "radius_commanded_m": self.commanded_radius,
                "radius_achieved_m": self.achieved_radius}


def turning_tasks(terrains: list[int], speed: float, yaw_rates: list[float],
                  base: WheelBase) -> list[TurnTask]:
    """Per terrain: in normal driving each yaw rate at ``speed``, the tightest turn (R_min)
    and a point turn at the largest yaw rate; in wheel walking each yaw rate at ``speed``
    (the stepping side steers)."""
    from exoter_core.onboard.planning.gait import WHEEL_WALKING

    tasks = []
    for t in terrains:
        tasks += [TurnTask(t, speed, w, "turn") for w in yaw_rates]
        tasks.append(TurnTask(t, speed, speed / base.min_turning_radius, "r_min"))
        tasks.append(TurnTask(t, 0.0, max(yaw_rates), "point_turn"))
        tasks += [TurnTask(t, speed, w, "ww_turn", WHEEL_WALKING) for w in yaw_rates]
    return tasks


def turning_task(config: ProjectConfig, task: TurnTask) -> TurnResult:
    cfg = with_heading_hold(config, False)
    planner = GaitPlanner(cfg)
    planner.set_speed(task.speed_mps)
    planner.set_yaw_rate(task.yaw_rate_radps)
    planner.request_mode(task.mode)
    period = 1.0 / cfg.locomotion.planner.control_rate
    ts, yaws, xy, commanded = [], [], [], []
    with ExoterSim(cfg, task.terrain_id, 0.0, SimSettings(initial_yaw_std_deg=0.0)) as sim:
        for _ in range(int(round(TURN_RUN_S / period)) + 1):
            s = sim.state()
            joints = dict(zip(s.joint_names, s.position, strict=True))
            out = planner.update(s.t, joints)
            ts.append(s.t)
            yaws.append(yaw_of(tuple(s.base_orientation_xyzw)))
            xy.append(s.base_position[:2].copy())
            if s.t >= TURN_STEADY_S:
                commanded.append(out.state.yaw_rate)
            sim.set_velocity_targets(out.targets)
            sim.advance(period)
    t, yaw, pos = np.array(ts), np.unwrap(np.array(yaws)), np.array(xy)
    steady = t >= TURN_STEADY_S
    rate = float(np.polyfit(t[steady], yaw[steady], 1)[0])
    path = float(np.sum(np.linalg.norm(np.diff(pos[steady], axis=0), axis=1)))
    speed = path / float(t[steady][-1] - t[steady][0])
    return TurnResult(task, float(np.mean(commanded)), rate, speed)


@dataclass(frozen=True)
class HeadingTask:
    mode: str
    factor: float  # k of the accelerated steps
    every: int  # every n-th full step accelerated (0: none)
    heading_hold: bool
    follow_path: bool
    seed: int = 0  # the initial heading (N(0, 1 deg)) and the sensors' noise

    @property
    def label(self) -> str:
        steps = f" k = {self.factor:g} every step" if self.every else ""
        ctl = ("hold + follower" if self.follow_path else "hold only") if self.heading_hold \
            else ("follower only" if self.follow_path else "open loop")
        return f"{self.mode}{steps}, {ctl}"


def heading_tasks(seeds: int = 1) -> list[HeadingTask]:
    """ND, WW and WW with every step accelerated at k = 2, each open loop, with the heading
    hold, and with the hold and the path follower; seeds 0 .. seeds - 1."""
    from exoter_core.onboard.planning.gait import WHEEL_WALKING

    tasks = []
    for seed in range(seeds):
        for mode, k, every in ((NORMAL_DRIVING, 1.0, 0), (WHEEL_WALKING, 1.0, 0),
                               (WHEEL_WALKING, 2.0, 1)):
            for hold, follow in ((False, False), (True, False), (True, True)):
                tasks.append(HeadingTask(mode, k, every, hold, follow, seed))
    return tasks


def summarise_heading(rows: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Per configuration (label) over the seeds: the mean and the worst of each error."""
    out = []
    for label in dict.fromkeys(r["label"] for r in rows):
        mine = [r for r in rows if r["label"] == label]
        entry: dict[str, Any] = {"label": label, "runs": len(mine),
                       "completed": sum(r["ended_by"] == "course_end" for r in mine)}
        for key in ("max_cross_track_m", "rms_cross_track_m", "final_heading_error_deg"):
            values = [abs(r[key]) for r in mine]
            entry[f"{key}_mean"] = float(np.mean(values))
            entry[f"{key}_worst"] = float(np.max(values))
        out.append(entry)
    return out


def heading_task(config: ProjectConfig, course: Course, sensors: SensorProfile | None,
                 task: HeadingTask,
                 max_duration_s: float = 400.0) -> dict[str, float | int | str | bool]:
    from exoter_core.evaluation.traverse import run_traverse

    run = run_traverse(config, course, task.mode, None, None, max_duration_s, seed=task.seed,
                       accelerated_step_factor=task.factor, accelerated_step_every=task.every,
                       sensors=sensors, heading_hold=task.heading_hold,
                       follow_path=task.follow_path)
    centreline = course.centreline()
    errors = np.array([math.remainder(yaw - centreline.project(float(x), float(y))[2],
                                      2.0 * math.pi)
                       for x, y, yaw in zip(run.x, run.y, run.yaw, strict=True)])
    # the heading error at the end, averaged over the last FINAL_WINDOW_S (two wheel-walking
    # step pairs: the side gait sways the heading within each step)
    final = run.t >= run.t[-1] - FINAL_WINDOW_S
    return {"mode": task.mode, "factor": task.factor, "every": task.every,
            "heading_hold": task.heading_hold, "follow_path": task.follow_path,
            "label": task.label, "seed": task.seed, "ended_by": run.ended_by,
            "distance_m": run.distance_m,
            "duration_s": run.duration_s, "as_per_m": run.as_per_m,
            "final_heading_error_deg": math.degrees(float(np.mean(errors[final]))),
            "max_abs_heading_error_deg": math.degrees(float(np.max(np.abs(errors)))),
            "max_cross_track_m": run.max_cross_track_m,
            "rms_cross_track_m": run.rms_cross_track_m}
