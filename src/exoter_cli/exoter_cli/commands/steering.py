"""``exoter campaign steering``: how normal driving turns per terrain, and what the heading
hold and the path follower do on a course (in-process,
:mod:`exoter_core.evaluation.steering_campaign`).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from exoter_cli.args import UsageError, finite, load_config, no_repeats


def cmd_campaign_steering(args: argparse.Namespace) -> int:
    from exoter_cli.campaign_exec import run_or_report
    from exoter_cli.csv_table import write_csv
    from exoter_cli.plots.steering import plot_turning
    from exoter_core.evaluation.steering_campaign import (
        heading_task,
        heading_tasks,
        summarise_heading,
        turning_task,
        turning_tasks,
    )
    from exoter_core.onboard.planning.steering import WheelBase
    from exoter_core.sensors.profile import load_sensor_profile
    from exoter_core.world.course import load_course

    no_repeats("--terrains", args.terrains)
    no_repeats("--yaw-rates", args.yaw_rates)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {args.out}: exists and is not a folder")
    config = load_config(args)
    for t in args.terrains:
        config.terrain(t)
    limit = config.locomotion.steering.max_yaw_rate
    if max(args.yaw_rates) > limit:
        raise UsageError(f"--yaw-rates: {max(args.yaw_rates)} rad/s is above the planner's "
                         f"limit {limit} rad/s (steering.max_yaw_rate_radps)")
    course = load_course(args.course, config)
    sensors = load_sensor_profile(config.config_dir, args.sensor_profile)
    base = WheelBase.of(config.rover)
    summary: dict = {"protocol": {
        "turning": {"terrains": args.terrains, "speed_mps": args.speed,
                    "yaw_rates_radps": args.yaw_rates, "min_turning_radius_m":
                    base.min_turning_radius, "heading_hold": False},
        "heading": {"course": course.name, "sensor_profile": sensors.name,
                    "seeds": args.seeds}}}
    out.mkdir(parents=True, exist_ok=True)
    written = []
    if "turning" in args.parts:
        tasks = turning_tasks(args.terrains, args.speed, args.yaw_rates, base)
        results = run_or_report(turning_task, (config,), tasks, args.workers,
                                label="campaign steering: turning")
        if results is None:
            return 1
        rows = [r.row() for r in results]
        write_csv(out / "turning.csv", list(rows[0]), rows)
        summary["turning"] = rows
        print(f"{'terrain':>7} {'run':<11}{'v m/s':>7}{'cmd rad/s':>10}{'got rad/s':>10}"
              f"{'ratio':>7}{'R cmd m':>8}{'R got m':>8}")
        for r in rows:
            print(f"{r['terrain']:>7} {r['label']:<11}{r['speed_mps']:>7.3f}"
                  f"{r['yaw_rate_commanded_radps']:>10.4f}{r['yaw_rate_achieved_radps']:>10.4f}"
                  f"{r['yaw_rate_ratio']:>7.2f}{r['radius_commanded_m']:>8.2f}"
                  f"{r['radius_achieved_m']:>8.2f}")
        written += [out / "turning.csv", plot_turning(out, rows)]
    if "heading" in args.parts:
        tasks = heading_tasks(args.seeds)
        results = run_or_report(heading_task, (config, course, sensors), tasks, args.workers,
                                label="campaign steering: heading")
        if results is None:
            return 1
        write_csv(out / "heading_hold_runs.csv", list(results[0]), results)
        table = summarise_heading(results)
        write_csv(out / "heading_hold.csv", list(table[0]), table)
        summary["heading"] = table
        print(f"{'run':<44}{'ended by':>11}{'dist m':>8}{'heading err deg':>16}"
              f"{'max |e| deg':>12}{'xtrack max cm':>14}{'rms cm':>8}")
        for r in results:
            print(f"{r['label']:<44}{r['ended_by']:>11}{r['distance_m']:>8.2f}"
                  f"{r['final_heading_error_deg']:>16.2f}{r['max_abs_heading_error_deg']:>12.2f}"
                  f"{100 * r['max_cross_track_m']:>14.1f}{100 * r['rms_cross_track_m']:>8.1f}")
        print(f"over {args.seeds} seed(s): {'configuration':<44}{'done':>5}"
              f"{'xtrack max cm mean/worst':>26}{'final heading deg mean/worst':>30}")
        for e in table:
            print(f"{'':<20}{e['label']:<44}{e['completed']:>3}/{e['runs']:<2}"
                  f"{100 * e['max_cross_track_m_mean']:>14.1f} / "
                  f"{100 * e['max_cross_track_m_worst']:<8.1f}"
                  f"{e['final_heading_error_deg_mean']:>18.2f} / "
                  f"{e['final_heading_error_deg_worst']:.2f}")
        written += [out / "heading_hold_runs.csv", out / "heading_hold.csv"]
    (out / "steering_summary.json").write_text(json.dumps(summary, indent=2, default=float)
                                               + "\n")
    for p in (*written, out / "steering_summary.json"):
        print(f"wrote {p}")
    return 0


def add_steering_command(kinds: argparse._SubParsersAction) -> None:
    from exoter_cli.args import add_drive_model

    s = kinds.add_parser("steering", help="turning per terrain (commanded vs achieved yaw "
                         "rate in ND and WW, smallest radius) and the heading hold on a course")
    s.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(s)
    s.add_argument("--out", required=True, help="folder for the CSVs, summary and PNG")
    s.add_argument("--parts", nargs="+", choices=["turning", "heading"],
                   default=["turning", "heading"])
    s.add_argument("--terrains", type=finite(int, 1), nargs="+", default=[1, 4, 6])
    s.add_argument("--speed", type=finite(float, 0.01, 0.25), default=0.08,
                   help="body speed of the turns, m/s")
    s.add_argument("--yaw-rates", type=finite(float, 0.001, 5.0), nargs="+",
                   default=[0.02, 0.05, 0.1], help="commanded yaw rates, rad/s")
    s.add_argument("--course", default="demo", help="course of the heading part")
    s.add_argument("--seeds", type=finite(int, 1, 100), default=5,
                   help="runs per heading configuration, seeds 0 .. n-1 (initial heading, "
                        "sensor noise)")
    s.add_argument("--sensor-profile", default="",
                   help="sensor profile of the heading part (default: config/sensors.yaml's)")
    s.add_argument("--workers", type=finite(int, 1, 64), default=2)
    s.set_defaults(func=cmd_campaign_steering)
