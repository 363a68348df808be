"""``exoter campaign localization``: is the localization filter consistent? Per sensor
profile, terrain and seed, a normal-driving run with the estimator in ``nd_source`` filter
mode against the ground truth (:mod:`exoter_core.evaluation.localization_check`): the slip
estimates' 1-sigma coverage and NEES, the pose's NEES with its chi-square band."""

from __future__ import annotations

import argparse
import json
import os
from pathlib import Path

from exoter_cli.args import UsageError, finite, load_config, no_repeats

PROFILES = ("ideal", "realistic", "exomars_vme")
# s of driving per run: at least a dozen VO intervals at the profile's rate
DURATION_S = {"ideal": 30.0, "realistic": 40.0, "exomars_vme": 120.0}


def add_localization_command(kinds: argparse._SubParsersAction) -> None:
    m = kinds.add_parser(
        "localization", help="the localization filter's consistency against ground truth",
        description="Per sensor profile, terrain and seed: a normal-driving run with the slip "
        "estimator on the localization filter (nd_source filter), against the ground truth: "
        "the share of slip estimates whose 1-sigma covers the true slip over their interval, "
        "their NEES, and the pose's NEES at the run's end with its 95 %% chi-square band.")
    m.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    m.add_argument("--out", required=True, help="folder for the CSV and the summary")
    m.add_argument("--sensor-profiles", nargs="+", default=list(PROFILES),
                   help=f"profiles of config/sensors.yaml (default {' '.join(PROFILES)})")
    m.add_argument("--terrains", type=finite(int, 1), nargs="+", default=[1, 3, 5])
    m.add_argument("--seeds", type=finite(int, 1, 100), default=10)
    m.add_argument("--workers", type=finite(int, 1, 256), default=os.cpu_count() or 1)
    m.set_defaults(func=cmd_campaign_localization)


def cmd_campaign_localization(args: argparse.Namespace) -> int:
    from exoter_cli.campaign_exec import run_or_report
    from exoter_cli.campaign_output import checked_terrains
    from exoter_cli.csv_table import write_csv
    from exoter_core.evaluation.localization_check import localization_check_task, summarise
    from exoter_core.sensors.profile import load_sensor_profile

    config = load_config(args)
    terrains = checked_terrains(config, args.terrains)
    no_repeats("--sensor-profiles", args.sensor_profiles)
    no_repeats("--terrains", args.terrains)
    profiles = {n: load_sensor_profile(config.config_dir, n) for n in args.sensor_profiles}
    durations = {n: DURATION_S.get(n, 60.0) for n in profiles}
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder")
    tasks = [(n, t, seed) for n in profiles for t in terrains for seed in range(args.seeds)]
    checks = run_or_report(localization_check_task, (config, profiles, durations), tasks,
                           args.workers, label="campaign localization")
    if checks is None:
        return 1
    out.mkdir(parents=True, exist_ok=True)
    rows = [c.row() for c in checks]
    write_csv(out / "localization_runs.csv", list(rows[0]), rows)
    summary = {"profiles": summarise(checks),
               "protocol": {"terrains": terrains, "seeds": args.seeds, "duration_s": durations,
                            "mode": "normal_driving", "nd_source": "filter"}}
    (out / "localization.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")
    print(f"{'profile':<13}{'runs':>5}{'estimates':>10}{'covered':>9}{'slip NEES':>10}"
          f"{'pose NEES':>10}{'VO NEES':>9}  95 % band")
    for name, s in summary["profiles"].items():
        cov = s["slip_coverage_1sigma"]
        print(f"{name:<13}{s['runs']:>5}{s['slip_estimates']:>10}"
              f"{(f'{cov:.1%}' if cov is not None else '-'):>9}"
              f"{s['slip_nees'] if s['slip_nees'] is not None else '-':>10}"
              f"{s['pose_nees_mean'] if s['pose_nees_mean'] is not None else '-':>10}"
              f"{s['vo_nees_mean'] if s['vo_nees_mean'] is not None else '-':>9}"
              f"  {s['pose_nees_band_95']}")
    for name in ("localization_runs.csv", "localization.json"):
        print(f"wrote {out / name}")
    return 0
