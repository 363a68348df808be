"""``exoter traverse``: a course driven in one process (adaptive and/or fixed modes).

The same cores as the node graph (:mod:`exoter_core.evaluation.traverse`), without DDS: a quick look
at a course or at selector settings before a full ``exoter run``.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from exoter_cli.args import UsageError, add_drive_model, finite, load_config, no_repeats
from exoter_core.config.locomotion import POSE_SOURCES

MODES = ("adaptive", "oracle", "normal_driving", "wheel_walking")


def add_commands(sub: Any) -> None:
    p = sub.add_parser(
        "traverse",
        help="drive a course in-process: the mode selector's closed loop and/or fixed modes",
        description="Drive a course (config/courses) with the simulation, planner, slip "
        "estimator and mode selector cores in one process (no DDS), in the adaptive mode and/or "
        "fixed modes; print distance, time, charge, A s/m and the selector's switches; with "
        "--out also the traverse figures. The run ends at the end of the course, after "
        "--no-progress s without progress, when the selector stops the rover, or after "
        "--max-duration s.",
    )
    p.add_argument("--course", default="demo", help="a course name or file (default demo)")
    p.add_argument("--modes", nargs="+", choices=MODES, default=list(MODES))
    p.add_argument("--max-duration", type=finite(float, 1.0, 3600.0), default=400.0,
                   help="s of simulated time at most (default 400)")
    p.add_argument("--no-progress", type=finite(float, 1.0, 600.0), default=30.0,
                   help="s without progress that end a run (default 30)")
    p.add_argument("--factor", type=finite(float, 1.0, 5.0), default=1.0,
                   help="accelerated-step speed factor k (default 1)")
    p.add_argument("--every", type=finite(int, 0, 100), default=0,
                   help="every n-th full WW step accelerated; 0 = only when the selector asks")
    p.add_argument("--stale-after", type=finite(float, 0.0, 600.0), default=None,
                   help="the selector's stale_after_s (default: config/exoter_mode_selector.yaml)")
    p.add_argument("--single-estimate-sigmas", type=finite(float, 0.0, 10.0), default=None,
                   help="the selector's single_estimate_sigmas (default: its parameter "
                   "file's)")
    p.add_argument("--request-interval", type=finite(float, 0.0, 600.0), default=None,
                   help="the selector's request_interval_s (default: the parameter file's)")
    p.add_argument("--seed", type=finite(int, 0), default=0,
                   help="the simulation's and the sensors' seed (default 0)")
    p.add_argument("--sensor-profile", default="",
                   help="sensor profile of config/sensors.yaml (default: its default_profile)")
    p.add_argument("--sensor-faults", default=None,
                   help="a sensor-fault file (config/faults/*.yaml) injected into the run")
    p.add_argument("--vo-timeout", type=finite(float, 0.1, 600.0), default=None,
                   help="the estimator's vo_timeout_s (default: its parameter file's)")
    p.add_argument("--max-vo-gap", type=finite(float, 0.05, 600.0), default=None,
                   help="the estimator's max_vo_gap_s (default: its parameter file's)")
    p.add_argument("--nd-source", choices=("window", "filter"), default=None,
                   help="the estimator's nd_source: the normal-driving slip by Eq. 1 over a "
                   "window, or from the localization filter per VO update (default: its "
                   "parameter file's)")
    p.add_argument("--no-follow", action="store_true",
                   help="without the path follower (the yaw rate stays 0: open loop, or the "
                        "heading hold alone)")
    p.add_argument("--no-heading-hold", action="store_true",
                   help="without the planner's heading hold (steering.heading_hold)")
    p.add_argument("--pose-source", choices=POSE_SOURCES, default=None,
                   help="the pose the heading hold and the path follower steer on: the "
                   "onboard pose or the localization filter (default: steering.pose_source "
                   "of locomotion.yaml)")
    p.add_argument("--out", default=None, help="folder for the traverse figures")
    p.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(p)
    p.set_defaults(func=cmd_traverse)


def selector_settings(config_dir: Path, **overrides: float | None) -> Any:
    """The selector settings of config/exoter_mode_selector.yaml, with ``overrides``."""
    from exoter_bringup.orchestration.registry import (
        MODE_SELECTOR_NODE,
        NODES,
        known_parameters,
        parameter_file,
    )
    from exoter_core.onboard.selection.mode_selection import SelectorSettings, SelectorSettingsError

    params = known_parameters(NODES[MODE_SELECTOR_NODE], config_dir)
    params.update({k: v for k, v in overrides.items() if v is not None})
    try:
        return SelectorSettings.from_parameters(params)
    except SelectorSettingsError as exc:
        raise UsageError(f"{parameter_file(NODES[MODE_SELECTOR_NODE], config_dir)}: {exc}"
                         ) from None


def switch_costs_file(config_dir: Path) -> Path:
    """The switch-cost table the selector node reads: its ``switch_costs_file`` parameter
    (config/exoter_mode_selector.yaml), '' = ``<config_dir>/switch_costs.yaml``."""
    from exoter_bringup.orchestration.registry import MODE_SELECTOR_NODE, NODES, known_parameters
    from exoter_core.onboard.selection.switch_costs import switch_costs_path

    params = known_parameters(NODES[MODE_SELECTOR_NODE], config_dir)
    return switch_costs_path(str(params.get("switch_costs_file") or ""), config_dir)


def selector_switch_costs(config_dir: Path, settings: Any) -> Any:
    """The measured switch costs the selector's expected_saving rule weighs (the node's
    file, :func:`switch_costs_file`); None for the paper_eq23 rule."""
    from exoter_core.onboard.selection.mode_selection import EXPECTED_SAVING
    from exoter_core.onboard.selection.switch_costs import load_switch_costs

    if settings.rule != EXPECTED_SAVING:
        return None
    return load_switch_costs(switch_costs_file(config_dir))


def estimator_settings(config_dir: Path, nd_source: str | None = None,
                       **overrides: float | None) -> dict[str, Any]:
    """The slip estimator's odometry settings of config/exoter_slip_estimator.yaml (those
    the in-process pipeline takes), with ``overrides`` (and ``nd_source``); with nd_source
    filter the localization filter's settings too, as the node reads them."""
    from exoter_bringup.orchestration.registry import NODES, SLIP_ESTIMATOR_NODE, known_parameters
    from exoter_core.config import load_locomotion, load_rover_config
    from exoter_core.onboard.localization.settings import localization_settings

    params = known_parameters(NODES[SLIP_ESTIMATOR_NODE], config_dir)
    names = ("nd_window_s", "settle_s", "vo_timeout_s", "max_vo_gap_s")
    out: dict[str, Any] = {k: float(params[k]) for k in names if k in params}
    out.update({k: float(v) for k, v in overrides.items() if v is not None})
    source = nd_source if nd_source is not None else str(params.get("nd_source", "window"))
    if source != "window":
        out["nd_source"] = source
        out["localization"] = localization_settings(
            load_rover_config(config_dir / "rover.yaml"),
            load_locomotion(config_dir / "locomotion.yaml").steering)
    return out


def ratio(value: float, reference: float) -> str:
    return f"{value / reference:.2f}" if reference > 0 else "n/a"


def cmd_traverse(args: argparse.Namespace) -> int:
    from exoter_cli.plots.traverse import plot_traverse, trace_of_traverse
    from exoter_core.evaluation.traverse import run_traverse
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, load_blm_table
    from exoter_core.sensors.faults import load_sensor_faults
    from exoter_core.sensors.profile import load_sensor_profile
    from exoter_core.world.course import load_course

    no_repeats("--modes", args.modes)
    if args.out is not None:
        if "adaptive" not in args.modes:
            raise UsageError("--out writes the adaptive run's figures: add adaptive to --modes")
        if Path(args.out).exists() and not Path(args.out).is_dir():
            raise UsageError(f"--out {args.out}: exists and is not a folder")
    config = load_config(args)
    course = load_course(args.course, config)
    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    why = correction.no_line_for(args.factor)
    if why and args.modes != ["normal_driving"]:
        raise UsageError(f"--factor {args.factor:g}: {why} in {config.config_dir}: the step "
                         "estimates would all be invalid")
    settings = selector_settings(config.config_dir, stale_after_s=args.stale_after,
                                 request_interval_s=args.request_interval,
                                 single_estimate_sigmas=args.single_estimate_sigmas)
    estimator = estimator_settings(config.config_dir, args.nd_source,
                                   vo_timeout_s=args.vo_timeout, max_vo_gap_s=args.max_vo_gap)
    sensors = load_sensor_profile(config.config_dir, args.sensor_profile)
    faults = load_sensor_faults(Path(args.sensor_faults)) if args.sensor_faults else ()
    print(f"course {course.name}: {len(course.segments)} segments, end x = {course.end_x:.2f} m;"
          f" k = {args.factor:g}, every {args.every}; selector stale_after_s "
          f"{settings.stale_after_s:g}, request_interval_s {settings.request_interval_s:g}, "
          f"rule {settings.rule}; estimator nd_source {estimator.get('nd_source', 'window')}; "
          f"pose source {args.pose_source or config.locomotion.steering.pose_source}; "
          f"sensors {sensors.name}" + (f", faults {args.sensor_faults}" if faults else ""))
    runs = {}
    print(f"{'mode':<16}{'ended by':>12}{'distance m':>12}{'time s':>9}{'charge A s':>12}"
          f"{'A s/m':>9}{'xtrack max m':>14}{'rms m':>8}")
    switch_costs = (selector_switch_costs(config.config_dir, settings)
                    if "adaptive" in args.modes else None)
    for mode in args.modes:
        run = run_traverse(config, course, mode, table, correction, args.max_duration,
                           settings, args.no_progress, args.seed, args.factor, args.every,
                           sensors, faults, estimator,
                           heading_hold=False if args.no_heading_hold else None,
                           pose_source=args.pose_source,
                           follow_path=not args.no_follow, switch_costs=switch_costs)
        runs[mode] = run
        print(f"{mode:<16}{run.ended_by:>12}{run.distance_m:>12.3f}{run.duration_s:>9.1f}"
              f"{run.charge_as:>12.1f}{run.as_per_m:>9.2f}{run.max_cross_track_m:>14.3f}"
              f"{run.rms_cross_track_m:>8.3f}")
        for d in run.switches:
            x = float(run.path_s[min(int(round(d.t * config.locomotion.planner.control_rate)),
                                     len(run.path_s) - 1)])
            print(f"    t {d.t:7.2f} s  at {x:6.3f} m  -> {d.mode}: {d.reason}")
        requests = sum(d.request_step for d in run.decisions)
        if mode == "adaptive":
            print(f"    {requests} accelerated-step request(s)")
    if "adaptive" in runs and "oracle" in runs:
        a, o = runs["adaptive"], runs["oracle"]
        print(f"adaptive / oracle: A s/m {ratio(a.as_per_m, o.as_per_m)}, time "
              f"{ratio(a.duration_s, o.duration_s)}"
              + ("" if a.completed and o.completed else " (not both completed the course)"))
    if args.out and "adaptive" in runs:
        labels = {"normal_driving": "fixed ND", "wheel_walking": "fixed WW", "oracle": "oracle"}
        baselines = [trace_of_traverse(labels[m], r) for m, r in runs.items() if m != "adaptive"]
        for p in plot_traverse(Path(args.out), course, table,
                               trace_of_traverse("adaptive", runs["adaptive"]), baselines):
            print(f"wrote {p}")
    return 0
