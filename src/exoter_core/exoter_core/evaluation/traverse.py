"""A course traverse in one process: the same cores as the node graph, no DDS.

Per control tick (the planner's rate): the simulation's state goes through the sensor models
(:class:`~exoter_core.sensors.suite.SensorSuite`, the profile given: what the sim node
publishes); the encoders' joint angles go to the planner core, its gait state and the
readings to the slip estimator's pipeline (exactly the node's
:class:`~exoter_core.onboard.estimation.slip_pipeline.EstimatorPipeline`), the estimates, the active
mode and the visual odometry to the mode selector core; a switch becomes the planner's requested
mode, a request for an accelerated step goes to the planner. The onboard pose estimate gives the
planner its heading for the heading hold and the path follower
(:class:`~exoter_core.onboard.planning.path_following.PurePursuit`, as the ``exoter_path_follower``
node) its pose; the follower's yaw rate is the planner's. The estimate is
``steering.pose_source``'s: the onboard pose
(:class:`~exoter_core.onboard.planning.onboard_pose.OnboardPose`: the gyro, the commanded speed
and the visual odometry) or the localization filter
(:class:`~exoter_core.onboard.localization.localizer.Localizer`, what ``odometry/filtered``
publishes: the heading hold steers on the pose ahead to the tick from the filter through the
last one, the follower on the last tick's state, odometry/filtered's as the follower node takes
it; the filter takes the tick after the planner's update, as the planner node does). ``mode``
fixed (normal driving or wheel walking) runs the same loop without the selector: the fixed-mode
baselines; ``oracle`` replaces the selector by
:class:`~exoter_core.evaluation.oracle.OracleSelector`, which is told the true cell under the
rover (evaluation only). Distance, time and charge, the course end, the no-progress stop,
the path coordinate and the cross-track error come from the ground truth.

This is what the tests and a quick look at a course use; ``make demo`` runs the node graph
(``exoter run config/scenarios/demo.yaml``).
"""

from __future__ import annotations

import time
from array import array
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from exoter_core.config import (
    POSE_FILTER,
    ProjectConfig,
    with_accelerated_steps,
    with_heading_hold,
    with_pose_source,
)
from exoter_core.cost import charge_per_metre
from exoter_core.evaluation.oracle import OracleSelector
from exoter_core.evaluation.selector_protocols import CourseBaseline, OnboardSelector, is_onboard
from exoter_core.geometry import Pose2D, yaw_of
from exoter_core.onboard.estimation.estimator_inputs import tick_input
from exoter_core.onboard.estimation.slip_correction import SlipCorrection
from exoter_core.onboard.estimation.slip_estimate import SlipEstimate
from exoter_core.onboard.estimation.slip_pipeline import EstimatorPipeline
from exoter_core.onboard.localization.localizer import Localizer
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.onboard.planning.gait import NORMAL_DRIVING, STOP, WHEEL_WALKING, GaitPlanner
from exoter_core.onboard.planning.onboard_pose import onboard_pose_of, vo_variances
from exoter_core.onboard.planning.path_following import PurePursuit
from exoter_core.onboard.selection.blm_table import BlmTable
from exoter_core.onboard.selection.mode_selection import (
    Decision,
    ModeSelector,
    SelectorSettings,
    mode_estimate_of,
)
from exoter_core.onboard.selection.progress import ProgressWindow
from exoter_core.onboard.selection.selector_tick import feed_tick
from exoter_core.onboard.selection.switch_costs import SwitchCostTable
from exoter_core.protocols import STUCK_SPEED_MPS
from exoter_core.sensors.faults import SensorFault
from exoter_core.sensors.profile import IDEAL, SensorProfile, load_sensor_profile
from exoter_core.sensors.suite import SensorSuite
from exoter_core.tick_timing import PhaseTimer
from exoter_core.world.course import Course
from exoter_core.world.sim import ExoterSim, SimSettings, SimState

ADAPTIVE = "adaptive"
ORACLE = "oracle"
TRAVERSE_MODES = (ADAPTIVE, ORACLE, NORMAL_DRIVING, WHEEL_WALKING)


@dataclass
class TraverseResult:
    mode: str  # ADAPTIVE, ORACLE or the fixed mode
    ended_by: str  # "course_end" | "no_progress" | "duration" | "stopped"
    t: np.ndarray  # s, per control tick
    x: np.ndarray  # m, base_link (world)
    y: np.ndarray  # m
    path_s: np.ndarray  # m, path coordinate of base_link (world x on a straight course)
    cross_track: np.ndarray  # m, base_link's signed distance from the centreline
    yaw: np.ndarray  # rad, true heading of base_link
    total_current: np.ndarray  # A
    charge: np.ndarray  # A s, cumulative
    active_mode: list[str]
    estimates: list[SlipEstimate] = field(default_factory=list)
    decisions: list[Decision] = field(default_factory=list)

    @property
    def completed(self) -> bool:
        return self.ended_by == "course_end"

    @property
    def distance_m(self) -> float:
        """The path length along the centreline covered."""
        return float(self.path_s[-1] - self.path_s[0])

    @property
    def max_cross_track_m(self) -> float:
        return float(np.max(np.abs(self.cross_track)))

    @property
    def rms_cross_track_m(self) -> float:
        return float(np.sqrt(np.mean(self.cross_track ** 2)))

    @property
    def duration_s(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def charge_as(self) -> float:
        return float(self.charge[-1] - self.charge[0])

    @property
    def as_per_m(self) -> float:
        return charge_per_metre(self.charge_as, self.distance_m)

    @property
    def switches(self) -> list[Decision]:
        return [d for d in self.decisions if d.switched]


def run_traverse(config: ProjectConfig, course: Course, mode: str, table: BlmTable | None,
                 correction: SlipCorrection | None, max_duration_s: float,
                 selector_settings: SelectorSettings | None = None,
                 no_progress_s: float = 30.0, seed: int = 0,
                 accelerated_step_factor: float = 1.0,
                 accelerated_step_every: int = 0,
                 sensors: SensorProfile | None = None,
                 faults: Sequence[SensorFault] = (),
                 estimator: Mapping[str, Any] | None = None,
                 heading_hold: bool | None = None,
                 pose_source: str | None = None,
                 follow_path: bool = True,
                 selector: OnboardSelector | CourseBaseline | None = None,
                 switch_costs: SwitchCostTable | None = None,
                 timing: PhaseTimer | None = None) -> TraverseResult:
    """Drive ``course`` until the base passes its end, makes no progress for
    ``no_progress_s``, the selector stops it, or ``max_duration_s`` passes.

    ``sensors`` None: the ``ideal`` profile; ``estimator``: settings of the
    :class:`~exoter_core.onboard.estimation.slip_pipeline.EstimatorPipeline` by name (e.g.
    ``vo_timeout_s``); ``heading_hold`` None: the config's (``steering.heading_hold``);
    ``pose_source`` None: the config's (``steering.pose_source``: the pose the heading hold and
    the follower steer on, the onboard pose or the localization filter);
    ``follow_path``: the pure-pursuit follower steers (False: the yaw rate stays 0, open loop).
    ``selector``: any
    :class:`~exoter_core.evaluation.selector_protocols.OnboardSelector` (it sees what the onboard
    selector node sees) or :class:`~exoter_core.evaluation.selector_protocols.CourseBaseline` (told
    base_link's true path coordinate, for evaluation), ``mode`` then only names the run;
    None: ``mode`` says what drives (the selector of ``selector_settings``, the oracle, or a
    fixed mode; ``switch_costs``: the measured switch costs the selector's expected_saving
    rule weighs). ``timing``: the wall time of each part of a control tick is added to it
    (:data:`TRAVERSE_PARTS`; ``exoter bench traverse``), which changes nothing else."""
    if selector is None and mode not in TRAVERSE_MODES:
        raise ValueError(f"mode must be one of {list(TRAVERSE_MODES)}, got {mode!r}")
    cfg = with_accelerated_steps(config, accelerated_step_factor, accelerated_step_every)
    if heading_hold is not None:
        cfg = with_heading_hold(cfg, heading_hold)
    if pose_source is not None:
        cfg = with_pose_source(cfg, pose_source)
    profile = sensors if sensors is not None else load_sensor_profile(cfg.config_dir, IDEAL)
    planner = GaitPlanner(cfg)
    pipeline = EstimatorPipeline(cfg.rover, correction=correction, **dict(estimator or {}))
    onboard, oracle = _what_drives(mode, course, table, selector_settings, switch_costs,
                                   selector)
    driver = onboard if onboard is not None else oracle
    planner.request_mode(driver.mode if driver is not None else mode)
    period = 1.0 / cfg.locomotion.planner.control_rate
    log = _TraverseLog()
    pose = onboard_pose_of(cfg)
    localizer = (Localizer(localization_settings(cfg.rover, cfg.locomotion.steering),
                           cfg.rover.wheel_radius)
                 if cfg.locomotion.steering.pose_source == POSE_FILTER else None)
    pf = cfg.locomotion.path_follower
    follower = (PurePursuit(course.centreline(), pf.lookahead, pf.max_yaw_rate)
                if follow_path else None)
    centreline = course.centreline()
    body_speed = 0.0
    estimates: list[SlipEstimate] = []
    decisions: list[Decision] = []
    ended_by = "duration"
    progress = ProgressWindow(no_progress_s, STUCK_SPEED_MPS)
    with ExoterSim(cfg, settings=SimSettings(seed=seed), ground=course.ground()) as sim:
        suite = SensorSuite.for_sim(sim, profile, period, seed, faults)
        lap = _Laps(timing)
        for _ in range(int(round(max_duration_s / period)) + 1):
            lap.start()
            s = sim.state()
            readings = suite.read(s)
            lap("sensors")
            estimate: Pose2D | None
            followed: Pose2D | None  # the follower's pose for this tick
            if localizer is None:
                pose.add_imu(s.t, tuple(readings.imu_angular_velocity),
                             tuple(readings.imu_linear_acceleration), body_speed,
                             readings.imu_angular_velocity_variance)
                for vo in readings.vo:
                    pose.add_vo(vo.t_capture, vo.x, vo.y, vo.yaw, *vo_variances(vo.covariance))
                estimate = followed = pose.pose() if pose.anchored else None
            else:  # the filter through the last tick, ahead to this one
                last = localizer.state()  # odometry/filtered of the last tick: the follower's
                followed = (Pose2D(last.x, last.y, last.yaw)
                            if last is not None and last.anchored else None)
                for vo in readings.vo:
                    localizer.add_vo(vo)
                ahead = localizer.pose_ahead(s.t, readings.joint_positions,
                                             readings.specific_force, readings.angular_velocity)
                estimate = ahead if localizer.anchored else None
            lap("pose")
            if follower is not None and followed is not None:
                planner.set_yaw_rate(follower.yaw_rate(followed, planner.speed))
            lap("follower")
            out = planner.update(s.t, readings.joint_positions,
                                 heading=estimate.yaw if estimate is not None else None)
            body_speed = out.state.body_speed
            lap("planner")
            tick = tick_input(readings, out.state)
            if localizer is not None:
                localizer.tick(tick)
            lap("pose")
            x, y = float(s.base_position[0]), float(s.base_position[1])  # ground truth
            progress_s, off, _h, _i = centreline.project(x, y)
            log.add(s, x, y, progress_s, off, out.state.active_mode)
            lap("bookkeeping")
            for vo in readings.vo:
                pipeline.add_visual_odometry(vo)
            new = pipeline.update(tick)
            estimates.extend(new)
            lap("estimator")
            if onboard is not None:
                made = feed_tick(onboard, s.t, out.state.active_mode,
                                 [mode_estimate_of(e) for e in new],
                                 [(vo.t_capture, vo.x, vo.y) for vo in readings.vo])
                _obey(made, planner, decisions)
                if onboard.mode == STOP and out.state.active_mode == STOP:
                    ended_by = "stopped"
                    break
            if oracle is not None:
                told = oracle.update(s.t, progress_s, out.state.active_mode)
                _obey([told] if told is not None else [], planner, decisions, steps=False)
            lap("selector")
            if progress_s >= course.end_x:
                ended_by = "course_end"
                break
            if progress.stalled(progress.add(s.t, x, y)):
                ended_by = "no_progress"
                break
            lap("bookkeeping")
            sim.set_velocity_targets(out.targets)
            sim.advance(period)
            lap("physics")
            lap.tick()
    return log.result(mode, ended_by, estimates, decisions)


# the parts of a control tick ``timing`` names, in the order of the loop
TRAVERSE_PARTS = ("sensors", "pose", "follower", "planner", "bookkeeping", "estimator",
                  "selector", "physics")


class _Laps:
    """Adds the wall time since the last mark to ``timing`` under a part's name (nothing
    without a timer)."""

    def __init__(self, timing: PhaseTimer | None) -> None:
        self._timing = timing
        self._t = 0.0

    def start(self) -> None:
        if self._timing is not None:
            self._t = time.perf_counter()

    def __call__(self, part: str) -> None:
        if self._timing is not None:
            now = time.perf_counter()
            self._timing.add(part, now - self._t)
            self._t = now

    def tick(self) -> None:
        if self._timing is not None:
            self._timing.tick()


def _what_drives(mode: str, course: Course, table: BlmTable | None,
                 selector_settings: SelectorSettings | None,
                 switch_costs: SwitchCostTable | None,
                 selector: OnboardSelector | CourseBaseline | None
                 ) -> tuple[OnboardSelector | None, CourseBaseline | None]:
    """The run's onboard selector or course baseline (both None: a fixed mode): ``selector``
    as given, else the one ``mode`` names (the selector of ``selector_settings``, the
    oracle)."""
    if selector is None and mode in (ADAPTIVE, ORACLE) and table is None:
        raise ValueError(f"mode {mode} needs the BLM table")
    if selector is None and mode == ADAPTIVE and table is not None:
        selector = ModeSelector(table, selector_settings or SelectorSettings(), switch_costs)
    elif selector is None and mode == ORACLE and table is not None:
        selector = OracleSelector(table, course)
    if selector is None:
        return None, None
    if is_onboard(selector):
        return selector, None
    if not isinstance(selector, CourseBaseline):
        raise TypeError(f"selector {selector!r} is neither an OnboardSelector nor a "
                        "CourseBaseline (exoter_core.evaluation.selector_protocols)")
    return None, selector


def _obey(made: list[Decision], planner: GaitPlanner, decisions: list[Decision],
          steps: bool = True) -> None:
    """Log the decisions and pass what they command on to the planner (``steps``: their
    requests for an accelerated step too; a course baseline's are not: it needs no
    estimates)."""
    for d in made:
        decisions.append(d)
        if d.switched:
            planner.request_mode(d.mode)
        if steps and d.request_step:
            planner.request_accelerated_step()


@dataclass
class _TraverseLog:
    """What a traverse keeps of each control tick (ground truth, for its figures): one
    machine double per value (``array('d')``, 8 bytes, where a list of floats takes about 32),
    so an hour of simulated time at 50 Hz keeps about 13 MB."""

    ts: array[float] = field(default_factory=lambda: array("d"))
    xs: array[float] = field(default_factory=lambda: array("d"))
    ys: array[float] = field(default_factory=lambda: array("d"))
    path_s: array[float] = field(default_factory=lambda: array("d"))
    lateral: array[float] = field(default_factory=lambda: array("d"))
    yaws: array[float] = field(default_factory=lambda: array("d"))
    cur: array[float] = field(default_factory=lambda: array("d"))
    charge: array[float] = field(default_factory=lambda: array("d"))
    active: list[str] = field(default_factory=list)  # the planner's (interned) mode names

    def add(self, s: SimState, x: float, y: float, path_s: float, lateral: float,
            active_mode: str) -> None:
        self.ts.append(s.t)
        self.xs.append(x)
        self.ys.append(y)
        self.path_s.append(path_s)
        self.lateral.append(lateral)
        self.yaws.append(yaw_of(tuple(s.base_orientation_xyzw)))
        self.cur.append(float(np.sum(s.drive_current)))
        self.charge.append(float(np.sum(s.drive_charge)))
        self.active.append(active_mode)

    def result(self, mode: str, ended_by: str, estimates: list[SlipEstimate],
               decisions: list[Decision]) -> TraverseResult:
        def values(a: array[float]) -> np.ndarray:
            return np.frombuffer(a, dtype=np.float64).copy()

        return TraverseResult(mode, ended_by, values(self.ts), values(self.xs),
                              values(self.ys), values(self.path_s), values(self.lateral),
                              np.unwrap(values(self.yaws)), values(self.cur),
                              values(self.charge), self.active, estimates, decisions)
