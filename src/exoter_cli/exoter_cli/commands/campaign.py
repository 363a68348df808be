"""`exoter campaign ...`: the paper's experiments, run in-process (ROS-free cores)."""

from __future__ import annotations

import argparse
import csv
import datetime
import json
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from exoter_cli.args import (
    PHYSICS_RATE_HZ,
    UsageError,
    add_common,
    add_drive_model,
    drive_model_deviation,
    finite,
    load_config,
    no_repeats,
    refuse_partial_write,
    shown,
)
from exoter_cli.campaign_output import checked_terrains, git_commit, print_install
from exoter_cli.csv_table import write_csv
from exoter_core.protocols import SLIP_ACCELERATED_EVERY

if TYPE_CHECKING:
    from exoter_core.config import ProjectConfig
    from exoter_core.evaluation.mode_campaign import ModeResult, ModeTask
    from exoter_core.sensors.profile import SensorProfile


def cmd_campaign_slip(args: argparse.Namespace) -> int:
    """``exoter campaign slip``: check the request, run it, write and report the results."""
    from exoter_cli.campaign_exec import TaskFailure
    from exoter_core.sensors.profile import load_sensor_profile

    config = load_config(args)
    terrains = checked_terrains(config, args.terrains)
    no_repeats("--factors", args.factors)
    if len(terrains) < 3:
        raise UsageError("the leave-one-terrain-out correction needs at least 3 terrains")
    sensors = load_sensor_profile(config.config_dir, args.sensor_profile)
    if args.write:
        _check_slip_write(args, config, terrains, sensors.name)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    slips, runs = _run_slip_campaign(args, config, terrains, sensors)
    failed = [r for r in (*slips, *runs) if isinstance(r, TaskFailure)]
    for f in failed:
        print(f"error: task {f.task} crashed: {f.error}", file=sys.stderr)
    if failed:
        return 1
    written, summary = _write_slip_campaign(args, config, terrains, sensors.name, out, slips,
                                            runs)
    _report_slip_campaign(args, config, out, summary, written)
    return 0


def _check_slip_write(args: argparse.Namespace, config: ProjectConfig, terrains: list[int],
                      sensor_profile: str) -> None:
    """--write replaces config/slip_correction.yaml: only with the paper's full protocol."""
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE
    from exoter_core.protocols import SLIP_RUN_S, SLIP_SPEED_FACTORS

    # What config/slip_correction.yaml was made with (see its provenance). Every option
    # that changes the fitted lines must be the paper's; --workers only schedules.
    partial = []
    if sorted(terrains) != sorted(config.terrains):  # the lines are fitted on all terrains
        partial.append(f"--terrains {shown(terrains)} (full: {shown(sorted(config.terrains))})")
    if sorted(args.factors) != sorted(SLIP_SPEED_FACTORS):  # one line per speed factor
        partial.append(f"--factors {shown(args.factors)} (full: {shown(SLIP_SPEED_FACTORS)})")
    if args.duration != SLIP_RUN_S:  # the run's length sets its number of steps
        partial.append(f"--duration {args.duration:g} (full: {SLIP_RUN_S:g})")
    if args.every != SLIP_ACCELERATED_EVERY:  # which steps are accelerated: every estimate
        partial.append(f"--every {args.every} (full: {SLIP_ACCELERATED_EVERY})")
    if args.physics_rate != PHYSICS_RATE_HZ:  # the slip tasks ignore it and run at 500 Hz:
        # a table asked for at another rate would not be what it claims
        partial.append(f"--physics-rate {args.physics_rate:g} (full: {PHYSICS_RATE_HZ:g})")
    if sensor_profile != "ideal":  # the shipped lines are the method's, with exact signals
        partial.append(f"--sensor-profile {sensor_profile} (full: ideal)")
    if args.seeds != 1:  # one line per factor from one campaign
        partial.append(f"--seeds {args.seeds} (full: 1)")
    partial += drive_model_deviation(args, config)  # the lines go with the config's model
    refuse_partial_write(f"{config.config_dir / CORRECTION_FILE}", partial)


def _run_slip_campaign(args: argparse.Namespace, config: ProjectConfig, terrains: list[int],
                       sensors: SensorProfile) -> tuple[list[Any], list[Any]]:
    """The true slips per terrain, then every (seed, terrain, factor) run: results or
    TaskFailures, in the tasks' order."""
    from exoter_cli.campaign_exec import run_tasks
    from exoter_core.evaluation.slip_campaign import slip_run_task, true_slip_task

    slips = run_tasks(true_slip_task, (config,), terrains, args.workers,
                      label="campaign slip: true slips")
    tasks = [(t, k, seed) for seed in range(args.seeds) for t in terrains for k in args.factors]
    runs = run_tasks(slip_run_task, (config, args.duration, args.every, sensors), tasks,
                     args.workers, label="campaign slip: runs")
    return slips, runs


def _write_slip_campaign(args: argparse.Namespace, config: ProjectConfig, terrains: list[int],
                         sensor_profile: str, out: Path, slips: list[Any], runs: list[Any]
                         ) -> tuple[list[Path], dict[str, Any]]:
    """The tables, the summary, the figures and the correction lines into ``out`` (and into
    the config folder with --write): the files written and the summary."""
    from exoter_cli.plots.slip import plot_slip_figures
    from exoter_core.evaluation.slip_campaign import (
        SLIP_ROW_COLUMNS,
        analyse_slip_campaign,
        analyse_slip_seeds,
    )
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection

    if args.seeds == 1:
        result = analyse_slip_campaign(config, terrains, args.factors, slips, runs)
        rows, rows_eq20, lines, summary = (result.rows, result.rows_eq20, result.lines,
                                           result.summary)
        columns = list(SLIP_ROW_COLUMNS)
    else:  # every seed's rows, the summary over all of them; the lines of seed 0
        per_seed, summary = analyse_slip_seeds(config, terrains, args.factors, slips, runs)
        rows = [{"seed": s, **row} for s, res in per_seed.items() for row in res.rows]
        rows_eq20 = [{"seed": s, **row} for s, res in per_seed.items() for row in res.rows_eq20]
        lines = per_seed[0].lines
        columns = ["seed", *SLIP_ROW_COLUMNS]
        summary["sigma_true"] = per_seed[0].summary["sigma_true"]
    for name, table in (("slip_estimation.csv", rows), ("slip_estimation_eq20.csv", rows_eq20)):
        with open(out / name, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=columns)
            w.writeheader()
            w.writerows(table)
    summary["protocol"] = {"duration_s": args.duration, "accelerated_step_every": args.every,
                           "factors": args.factors, "terrains": terrains}
    if sensor_profile != "ideal" or args.seeds != 1:  # (the shipped ideal summary stays)
        summary["protocol"].update({"sensor_profile": sensor_profile, "seeds": args.seeds})
    (out / "slip_summary.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")
    figs = plot_slip_figures(out, [r for r in rows if r.get("seed", 0) == 0],
                             [r for r in rows_eq20 if r.get("seed", 0) == 0], args.factors)
    correction = SlipCorrection(lines, {
        "date": datetime.date.today().isoformat(), "commit": git_commit(),
        "protocol": "flat wheel walking, accelerated step every "
                    f"{args.every} full steps, {args.duration} s per run",
        "terrains": terrains, "drive_model": config.rover.drive_model})
    correction.save(out / CORRECTION_FILE)  # to inspect, or to install by hand
    if args.write:
        correction.save(config.config_dir / CORRECTION_FILE)
    written = [out / "slip_estimation.csv", out / "slip_estimation_eq20.csv",
               out / "slip_summary.json", *figs, out / CORRECTION_FILE]
    return written, summary


def _report_slip_campaign(args: argparse.Namespace, config: ProjectConfig, out: Path,
                          summary: dict[str, Any], written: list[Path]) -> None:
    """The best speed factor of each estimate, the files, and whether the table was installed."""
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE

    for label, s in summary.items():
        if label in ("corrected_loo", "eq20"):
            radius = (f", turning radius (Eqs. 21-22) {s['best_turn_radius_m']:.2f} m"
                      if "best_turn_radius_m" in s else
                      f", mean error {s['best_mean_error'] * 100:.2f} % over {args.seeds} seeds")
            print(f"{label}: best speed factor x{s['best_factor']:g}: max error "
                  f"{s['best_max_error'] * 100:.2f} %{radius}")
    for p in written:
        print(f"wrote {p}")
    print_install(config.config_dir / CORRECTION_FILE, out / CORRECTION_FILE, args.write)


def cmd_campaign_nd_estimator(args: argparse.Namespace) -> int:
    from exoter_cli.campaign_exec import run_or_report
    from exoter_core.evaluation.nd_estimation_check import nd_check_task, summarise
    from exoter_core.sensors.profile import load_sensor_profile

    config = load_config(args)
    terrains = checked_terrains(config, args.terrains)
    no_repeats("--slopes", args.slopes)
    profile = load_sensor_profile(config.config_dir, args.sensor_profile)
    tasks = [(t, s, seed) for seed in range(args.seeds) for t in terrains for s in args.slopes]
    checks = run_or_report(nd_check_task, (config, profile), tasks, args.workers,
                           label="campaign nd-estimator")
    if checks is None:
        return 1
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    rows = [c.row() for c in checks]
    write_csv(out / "nd_estimator_runs.csv", list(rows[0]), rows)
    summary = summarise(checks)
    summary["protocol"] = {"sensor_profile": profile.name, "seeds": args.seeds,
                           "terrains": terrains, "slopes_deg": args.slopes,
                           "steady_after_s": 5.0}
    write_csv(out / "nd_estimator.csv", list(summary["cells"][0]), summary["cells"])
    (out / "nd_estimator.json").write_text(json.dumps(summary, indent=2, default=float) + "\n")
    print(f"{'terrain':>7}{'slope':>7}{'sigma':>8}{'err mean':>10}{'err rms':>9}{'std rep':>9}"
          f"{'rho':>8}{'err mean':>10}{'err rms':>9}{'slope rms':>10}")
    for c in summary["cells"]:
        print(f"{c['terrain']:>7}{c['slope_deg']:>7g}{c['sigma_true']:>8.3f}"
              f"{c['sigma_mean_error']:>10.4f}{c['sigma_rms_error']:>9.4f}"
              f"{c['sigma_std_reported']:>9.4f}{c['rho_true']:>8.3f}{c['rho_mean_error']:>10.4f}"
              f"{c['rho_rms_error']:>9.4f}{c['slope_rms_error_deg']:>10.3f}")
    for name in ("nd_estimator_runs.csv", "nd_estimator.csv", "nd_estimator.json"):
        print(f"wrote {out / name}")
    return 0


def _factors(text: str) -> float:
    return finite(float, 1.0, 10.0)(text)


def add_commands(sub: argparse._SubParsersAction) -> None:
    from exoter_core.protocols import SLIP_RUN_S as PAPER_RUN_S
    from exoter_core.protocols import SLIP_SPEED_FACTORS as PAPER_SPEED_FACTORS

    p = sub.add_parser("campaign", help="the paper's experiments (in-process, no DDS)")
    kinds = p.add_subparsers(dest="campaign", required=True)
    s = kinds.add_parser("slip", help="slip estimation in wheel walking (Table 5, Figs. 13-14)")
    add_common(s)
    s.add_argument("--out", required=True, help="folder for the CSVs, summary and PNGs")
    s.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    s.add_argument("--factors", type=_factors, nargs="+", default=list(PAPER_SPEED_FACTORS),
                   help="speed increments k (default: the paper's x1 ... x5)")
    s.add_argument("--duration", type=finite(float, 2.0, 600.0), default=PAPER_RUN_S,
                   help=f"s per run (default {PAPER_RUN_S}, the paper's)")
    s.add_argument("--every", type=finite(int, 1, 100), default=SLIP_ACCELERATED_EVERY,
                   help="accelerated step every n-th full step (default 3: sides alternate)")
    s.add_argument("--workers", type=finite(int, 1, 64), default=2)
    s.add_argument("--sensor-profile", default="ideal",
                   help="sensor profile of config/sensors.yaml the estimator reads (default "
                        "ideal: exact signals, the paper's experiment)")
    s.add_argument("--seeds", type=finite(int, 1, 100), default=1,
                   help="runs per terrain and factor, seeds 0 .. n-1 (sensor noise, initial "
                        "heading); with more than 1 the summary gives mean and max errors")
    s.add_argument("--write", action="store_true",
                   help="also install the correction as config/slip_correction.yaml (only "
                        "with the full protocol: all terrains, the paper's factors and "
                        "duration, --every 3, the ideal profile, one seed); without it only "
                        "--out is written")
    s.set_defaults(func=cmd_campaign_slip)
    n = kinds.add_parser("nd-estimator", help="the ND slip estimator's errors against ground "
                         "truth per terrain and slope, on a sensor profile")
    n.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    add_drive_model(n)
    n.add_argument("--out", required=True, help="folder for the CSVs and the summary")
    n.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    n.add_argument("--slopes", type=finite(float, -30.0, 30.0), nargs="+",
                   default=[0.0, 3.0, 6.0, 9.0, 12.0], help="deg (default the mode campaign's)")
    n.add_argument("--seeds", type=finite(int, 1, 100), default=3)
    n.add_argument("--sensor-profile", default="",
                   help="profile of config/sensors.yaml (default: its default_profile)")
    n.add_argument("--workers", type=finite(int, 1, 64), default=2)
    n.set_defaults(func=cmd_campaign_nd_estimator)
    add_mode_commands(kinds)
    from exoter_cli.commands.steering import add_steering_command

    add_steering_command(kinds)
    from exoter_cli.commands.switches import add_switches_command

    add_switches_command(kinds)
    from exoter_cli.commands.localization import add_localization_command

    add_localization_command(kinds)


def _mode_task_in_process(config: ProjectConfig, task: ModeTask) -> ModeResult:
    from exoter_core.evaluation.mode_campaign import run_mode_task

    return run_mode_task(config, task)


def _mode_task_over_ros(config: ProjectConfig, task: ModeTask) -> ModeResult:
    """One task through the real node graph: sim + planner as processes started by the
    scenario runner, own domain, recorded into a temporary folder (removed once the figures
    are out; a failed run's folder stays, its name in the error)."""
    import shutil
    import tempfile

    from exoter_cli.sim_over_dds import run_graph
    from exoter_core.evaluation.mode_campaign import mode_result

    out = Path(tempfile.mkdtemp(prefix="exoter-mode-task-"))
    run = run_graph(config, terrain=task.terrain, slope=task.slope_deg,
                    speed=config.locomotion.planned_body_speed, duration=task.duration_s,
                    physics_rate=task.physics_rate_hz, seed=task.rep, mode=task.mode,
                    out_dir=out)
    shutil.rmtree(out, ignore_errors=True)
    return mode_result(task, run.t, run.position, run.charge, run.wheel_angles,
                       config.rover.wheel_radius)


def cmd_campaign_modes(args: argparse.Namespace) -> int:
    """``exoter campaign modes``: check the request, run it, write and report the results."""
    from exoter_cli.campaign_exec import TaskFailure

    config = load_config(args)
    if args.drive_model is not None and args.transport == "ros":
        raise UsageError("--drive-model applies in-process; the nodes of --transport ros read "
                         "drive_model from the rover.yaml of --config-dir")
    terrains = checked_terrains(config, args.terrains)
    no_repeats("--slopes", args.slopes)
    args.slopes = sorted(args.slopes)  # the table's slope axis ascends
    if args.write:
        _check_modes_write(args, config, terrains)
    out = Path(args.out)
    results, wall = _run_mode_campaign(args, config, terrains)
    failed = [r for r in results if isinstance(r, TaskFailure)]
    ok = [r for r in results if not isinstance(r, TaskFailure)]
    out.mkdir(parents=True, exist_ok=True)
    cells, figs = _write_mode_results(args, terrains, out, ok)
    simulated = len(ok) * args.duration
    print(f"{len(ok)} runs ({simulated:.0f} s simulated) in {wall:.0f} s wall: real-time "
          f"factor {simulated / wall:.1f} with "
          f"{args.workers if not args.scheduler else 'dask'} worker(s)")
    for f in failed:
        print(f"error: task {f.task} crashed: {f.error}", file=sys.stderr)
    tables = _write_mode_table(args, config, terrains, out, cells, ok, failed, wall)
    _report_mode_campaign(args, config, out, figs, tables, failed)
    return 1 if failed else 0


def _check_modes_write(args: argparse.Namespace, config: ProjectConfig,
                       terrains: list[int]) -> None:
    """--write replaces config/blm_table.yaml: only with the paper's full protocol."""
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE
    from exoter_core.protocols import MODE_REPS, MODE_RUN_S, MODE_SLOPES_DEG

    # What config/blm_table.yaml was made with (see its provenance). Allowed as they are:
    # --transport (ros gives the same CSVs as in-process), --workers and --scheduler
    # (they only place the tasks; same seeds give byte-identical results).
    partial = []
    if sorted(terrains) != sorted(config.terrains):  # the table's slip axis
        partial.append(f"--terrains {shown(terrains)} (full: {shown(sorted(config.terrains))})")
    if args.slopes != sorted(MODE_SLOPES_DEG):  # the table's slope axis
        partial.append(f"--slopes {shown(args.slopes)} (full: {shown(MODE_SLOPES_DEG)})")
    if args.reps != MODE_REPS:  # the cells average over the repetitions
        partial.append(f"--reps {args.reps} (full: {MODE_REPS})")
    if args.duration != MODE_RUN_S:  # speed, current and stuck are measured over the run
        partial.append(f"--duration {args.duration:g} (full: {MODE_RUN_S:g})")
    if args.physics_rate != PHYSICS_RATE_HZ:  # the nodes run the physics at 500 Hz
        partial.append(f"--physics-rate {args.physics_rate:g} (full: {PHYSICS_RATE_HZ:g})")
    partial += drive_model_deviation(args, config)  # the table goes with the config's
    refuse_partial_write(f"{config.config_dir / BLM_TABLE_FILE}", partial)


def _run_mode_campaign(args: argparse.Namespace, config: ProjectConfig,
                       terrains: list[int]) -> tuple[list[Any], float]:
    """Every (terrain, slope, mode, rep) run, in-process or over ROS: the results (or
    TaskFailures) in the tasks' order, and the wall time."""
    from exoter_cli.campaign_exec import run_tasks
    from exoter_core.evaluation.mode_campaign import campaign_tasks

    tasks = campaign_tasks(terrains, args.slopes, args.reps, args.duration, args.physics_rate)
    fn = _mode_task_over_ros if args.transport == "ros" else _mode_task_in_process
    t0 = time.perf_counter()
    results = run_tasks(fn, (config,), tasks, args.workers, args.scheduler,
                        label="campaign modes")
    return results, time.perf_counter() - t0


def _write_mode_results(args: argparse.Namespace, terrains: list[int], out: Path,
                        ok: list[ModeResult]) -> tuple[list[dict[str, Any]], list[Path]]:
    """modes.csv (every run), blm.csv (the cells) and the figures: the cells and the figures."""
    from exoter_cli.plots.modes import plot_mode_figures
    from exoter_core.evaluation.mode_campaign import blm_table

    rows = [r.row() for r in ok]
    write_csv(out / "modes.csv", ["terrain", "slope_deg", "mode", "rep", "speed_mps",
                                   "current_a", "charge_as", "distance_m", "as_per_m", "stuck",
                                   "wheel_slip"], rows)
    cells = [{"terrain": c.terrain, "slope_deg": c.slope_deg, "av_nd": c.av_nd,
              "av_ww": c.av_ww, "blm_as_per_m": c.blm, "best_mode": c.best_mode,
              "nd_slip": c.nd_slip, "speed_nd_mps": c.speed_nd, "speed_ww_mps": c.speed_ww,
              "current_nd_a": c.current_nd, "current_ww_a": c.current_ww}
             for c in blm_table(ok)]
    write_csv(out / "blm.csv", list(cells[0]) if cells else ["terrain"], cells)
    figs = plot_mode_figures(out, rows, cells, terrains, args.slopes) if cells else []
    return cells, figs


def _write_mode_table(args: argparse.Namespace, config: ProjectConfig, terrains: list[int],
                      out: Path, cells: list[dict[str, Any]], ok: list[ModeResult],
                      failed: list[Any], wall: float) -> list[Path]:
    """The BLM table (into ``out``, and the config folder with --write; none when a run
    crashed: a table with holes is no table) and campaign_modes.json: the tables written."""
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, save_blm_table
    from exoter_core.protocols import STUCK_SPEED_MPS

    protocol = {"terrains": terrains, "slopes_deg": args.slopes, "reps": args.reps,
                "duration_s": args.duration, "physics_rate_hz": args.physics_rate,
                "transport": args.transport, "stuck_speed_mps": STUCK_SPEED_MPS,
                "drive_model": config.rover.drive_model}
    installed = config.config_dir / BLM_TABLE_FILE
    tables = []
    if not failed:
        tables = [out / BLM_TABLE_FILE, *([installed] if args.write else [])]
    for path in tables:
        save_blm_table(
            path,
            {"date": datetime.date.today().isoformat(), "commit": git_commit(),
             "command": "exoter campaign modes", "protocol": protocol},
            [{"id": t, "sigma": config.terrains[t].sigma_paper,
              "rho": config.terrains[t].rho_paper} for t in terrains],
            args.slopes, cells)
    simulated = len(ok) * args.duration
    (out / "campaign_modes.json").write_text(json.dumps(
        {"protocol": protocol, "wall_s": wall, "runs": len(ok), "failed": len(failed),
         "real_time_factor": simulated / wall if wall > 0 else None}, indent=2) + "\n")
    return tables


def _report_mode_campaign(args: argparse.Namespace, config: ProjectConfig, out: Path,
                          figs: list[Path], tables: list[Path], failed: list[Any]) -> None:
    """The files written, and whether the table was installed."""
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE

    installed = config.config_dir / BLM_TABLE_FILE
    for p in (out / "modes.csv", out / "blm.csv", *figs, out / "campaign_modes.json",
              *tables[:1]):
        print(f"wrote {p}")
    if failed:
        print(f"no BLM table written ({len(failed)} run(s) crashed); {installed.parent} left "
              "as it is")
    else:
        print_install(installed, out / BLM_TABLE_FILE, args.write)


def add_mode_commands(kinds: argparse._SubParsersAction) -> None:
    from exoter_core.protocols import MODE_REPS as PAPER_REPS
    from exoter_core.protocols import MODE_RUN_S as PAPER_DURATION_S
    from exoter_core.protocols import MODE_SLOPES_DEG as PAPER_SLOPES

    m = kinds.add_parser("modes", help="ND vs WW on terrains x slopes, BLM table (Figs. 9-12)")
    add_common(m)
    m.add_argument("--out", required=True, help="folder for modes.csv, blm.csv and the PNGs")
    m.add_argument("--reps", type=finite(int, 1, 100), default=PAPER_REPS)
    m.add_argument("--duration", type=finite(float, 1.0, 600.0), default=PAPER_DURATION_S,
                   help="s per run")
    m.add_argument("--slopes", type=finite(float, -30.0, 30.0), nargs="+",
                   default=list(PAPER_SLOPES), help="deg")
    m.add_argument("--terrains", type=finite(int, 1), nargs="+", default=None)
    m.add_argument("--workers", type=finite(int, 1, 256), default=os.cpu_count() or 1)
    m.add_argument("--scheduler", default=None,
                   help="address of a Dask distributed scheduler to run the tasks on")
    m.add_argument("--transport", choices=["inprocess", "ros"], default="inprocess",
                   help="ros: every task through the node graph (processes over DDS)")
    m.add_argument("--write", action="store_true",
                   help="also install the table as config/blm_table.yaml (only with the full "
                        "protocol: all terrains, the paper's slopes, reps and duration); "
                        "without it only --out is written")
    m.set_defaults(func=cmd_campaign_modes)
