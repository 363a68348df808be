"""``exoter benchmark selectors``: every selector on every course, scored against a per-course
reference (in-process, :mod:`exoter_core.evaluation.selector_benchmark`).

Each run's record is written to ``OUT/runs/<course>__<selector>__s<seed>.json`` as soon as it
finishes, so a killed benchmark loses only the runs in flight; ``--resume`` runs only the
missing ones (with the same set-up: ``OUT/setup.json``). A run that crashes is recorded as
such, named in the report, and costs no other result. The report (``results.csv``,
``summary.json``, ``report.md``, figures) is written from the records alone
(:mod:`exoter_cli.benchmark_files`), so it comes out the same from a local pool or a Dask
cluster.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING, Any

from exoter_cli.args import UsageError, finite, load_config, no_repeats

if TYPE_CHECKING:
    from exoter_core.config import ProjectConfig
    from exoter_core.evaluation.selector_benchmark import BenchmarkSetup, BenchmarkTask
    from exoter_core.evaluation.selector_registry import SelectorInputs
    from exoter_core.world.course import Course

SETUP_FILE = "setup.json"
RUNS_DIR = "runs"
# the config files a run reads (besides the switch costs, named by the selector's file)
SETUP_FILES = ("blm_table.yaml", "slip_correction.yaml", "terrains.yaml", "rover.yaml",
               "locomotion.yaml", "sensors.yaml", "exoter_mode_selector.yaml",
               "exoter_slip_estimator.yaml")


def _recorded(path: Path, task: Any) -> bool:
    """Whether ``path`` holds a finished record of ``task``: of the same course (a course
    file edited since is run again) and not a crash (retried)."""
    from exoter_core.evaluation.selector_benchmark import course_record

    if not path.is_file():
        return False
    record = json.loads(path.read_text())
    return not record.get("error") and record.get("course_def") == course_record(task.course)


def add_commands(sub: Any) -> None:
    from exoter_core.evaluation.selector_registry import BUILTIN

    p = sub.add_parser("benchmark", help="benchmarks of the onboard software: selectors")
    kinds = p.add_subparsers(dest="benchmark", required=True)
    s = kinds.add_parser(
        "selectors", help="every selector on every course, against a reference that knows "
        "the course",
        description="Drive every course with every selector in-process (the node graph's "
        "cores, the sensor profile given), then score each against the per-course reference "
        "(the best measured of fixed ND, fixed WW, the oracle and the plan): OUT/results.csv, "
        "summary.json, report.md and figures.")
    src = s.add_mutually_exclusive_group(required=True)
    src.add_argument("--courses", default=None,
                     help="a folder of course files (every *.yaml in it)")
    src.add_argument("--generate", type=finite(int, 1, 100_000), default=None, metavar="N",
                     help="generate N courses (exoter courses generate) into OUT/courses")
    s.add_argument("--seed", type=finite(int, 0, 2**63 - 1), default=None,
                   help="with --generate: the courses' seed")
    s.add_argument("--selectors", nargs="+", default=list(BUILTIN),
                   help=f"built-in {' '.join(BUILTIN)} or package.module:Name (default: all "
                        "built-in)")
    s.add_argument("--sensor-profile", default="realistic",
                   help="sensor profile of config/sensors.yaml (default realistic)")
    s.add_argument("--seeds", type=finite(int, 1, 100), default=1,
                   help="runs per course and selector, seeds 0 .. K-1 (default 1)")
    s.add_argument("--workers", type=finite(int, 1, 256), default=os.cpu_count() or 1)
    s.add_argument("--scheduler", default=None,
                   help="address of a Dask distributed scheduler to run the tasks on")
    s.add_argument("--out", required=True, help="folder for the runs and the report")
    s.add_argument("--resume", action="store_true",
                   help="go on with the benchmark in OUT: run only what has no record yet")
    s.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    s.set_defaults(func=cmd_benchmark_selectors)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:16]


def _courses(args: argparse.Namespace, out: Path, config: Any) -> list[Any]:
    from exoter_core.evaluation.course_generation import write_generated
    from exoter_core.world.course import load_course

    if args.generate is not None:
        if args.seed is None:
            raise UsageError("--generate needs --seed (the courses' seed)")
        folder = out / "courses"
        if not (args.resume and folder.is_dir()):
            write_generated(folder, args.generate, args.seed)
    else:
        if args.seed is not None:
            raise UsageError("--seed goes with --generate (a --courses folder has its own)")
        folder = Path(args.courses)
        if not folder.is_dir():
            raise UsageError(f"--courses {folder}: no such folder")
    files = sorted(folder.glob("*.yaml"))  # (courses.json, the index, is not one)
    if not files:
        raise UsageError(f"--courses {folder}: no course files (*.yaml) in it")
    courses = [load_course(p, config) for p in files]  # ConfigError names a bad one
    names: dict[str, Path] = {}
    for c, p in zip(courses, files, strict=True):
        if c.name in names:
            raise UsageError(f"{p}: course name {c.name!r} is also {names[c.name]}'s: names "
                             "must be unique (they name the runs)")
        names[c.name] = p
    return courses


def _inputs(config: Any) -> Any:
    import dataclasses

    from exoter_cli.commands.traverse import selector_settings, switch_costs_file
    from exoter_core.evaluation.selector_registry import SelectorInputs
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, load_blm_table
    from exoter_core.onboard.selection.mode_selection import EXPECTED_SAVING, PAPER_EQ23
    from exoter_core.onboard.selection.switch_costs import load_switch_costs

    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    switches = load_switch_costs(switch_costs_file(config.config_dir))
    node = selector_settings(config.config_dir)  # the node's parameter file
    paper = dataclasses.replace(node, rule=PAPER_EQ23)
    adaptive = dataclasses.replace(node, rule=EXPECTED_SAVING)
    return SelectorInputs(table, switches, paper, adaptive)


def cmd_benchmark_selectors(args: argparse.Namespace) -> int:
    """``exoter benchmark selectors``: check the request, run what is not recorded yet (each
    record written as it finishes), then the report."""
    from exoter_cli.campaign_exec import connect_dask
    from exoter_core.evaluation.selector_benchmark import BenchmarkTask

    out = _checked_out(args)
    config = load_config(args)
    inputs = _inputs(config)
    setup, setup_record = _checked_setup(args, config, inputs, out)
    if args.scheduler:  # reachable before anything is written
        connect_dask(args.scheduler).close()
    courses = _courses(args, out, config)
    _check_selectors_make(args.selectors, inputs, courses[0])
    runs = out / RUNS_DIR
    runs.mkdir(parents=True, exist_ok=True)
    (out / SETUP_FILE).write_text(json.dumps(setup_record, indent=2) + "\n")
    tasks = [BenchmarkTask(c, s, k) for c in courses for s in args.selectors
             for k in range(args.seeds)]
    todo = [t for t in tasks if not _recorded(runs / f"{t.key}.json", t)]
    print(f"{len(courses)} courses x {len(args.selectors)} selectors x {args.seeds} seed(s): "
          f"{len(tasks)} runs, {len(tasks) - len(todo)} already recorded in {runs}, "
          f"{len(todo)} to run; sensors {setup.sensors.name}", flush=True)
    wall = _run_benchmark(args, setup, todo, runs)
    return _report_benchmark(args, out, runs, tasks, len(todo), wall)


def _checked_out(args: argparse.Namespace) -> Path:
    """--out, checked against --resume before anything is read or run."""
    no_repeats("--selectors", args.selectors)
    out = Path(args.out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"--out {out}: exists and is not a folder")
    if args.resume and not (out / SETUP_FILE).is_file():
        raise UsageError(f"--resume: {out} holds no benchmark ({SETUP_FILE} missing)")
    if not args.resume and out.exists() and any(out.iterdir()):
        raise UsageError(f"--out {out}: not empty (add --resume to go on with the benchmark "
                         "in it, or choose a new folder)")
    return out


def _checked_setup(args: argparse.Namespace, config: ProjectConfig, inputs: SelectorInputs,
                   out: Path) -> tuple[BenchmarkSetup, dict[str, str]]:
    """The selectors named, the sensors, the correction, and what every record depends on
    besides its course (a resume must run with the same)."""
    from exoter_cli.commands.traverse import estimator_settings, switch_costs_file
    from exoter_core.evaluation.selector_benchmark import BenchmarkSetup
    from exoter_core.evaluation.selector_registry import SelectorSpecError, check_selector
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
    from exoter_core.sensors.profile import load_sensor_profile

    for spec in args.selectors:
        try:
            check_selector(spec, inputs)
        except SelectorSpecError as exc:
            raise UsageError(str(exc)) from None
    sensors = load_sensor_profile(config.config_dir, args.sensor_profile)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    setup_record = {"sensor_profile": sensors.name, "drive_model": config.rover.drive_model}
    setup_record |= {name: _digest(config.config_dir / name) for name in SETUP_FILES}
    setup_record["switch_costs"] = _digest(switch_costs_file(config.config_dir))
    if args.resume:
        before = json.loads((out / SETUP_FILE).read_text())
        changed = [f"{k} {before.get(k)!r} -> {v!r}" for k, v in setup_record.items()
                   if before.get(k) != v]
        if changed:
            raise UsageError(f"--resume: {out} was run with another set-up ({'; '.join(changed)})"
                             "; its records would not compare: choose a new folder")
    setup = BenchmarkSetup(config, inputs, correction, sensors,
                           estimator_settings(config.config_dir))
    return setup, setup_record


def _check_selectors_make(selectors: list[str], inputs: SelectorInputs, course: Course) -> None:
    """What each selector is made of, checked once, before anything runs."""
    from exoter_core.evaluation.selector_registry import make_selector

    for spec in selectors:
        try:
            make_selector(spec, inputs, course)
        except ValueError as exc:  # a selector's settings against the tables
            raise UsageError(f"selector {spec}: {exc}") from None


def _run_benchmark(args: argparse.Namespace, setup: BenchmarkSetup, todo: list[BenchmarkTask],
                   runs: Path) -> float:
    """Every task of ``todo``, each record written whole as it finishes: the wall time."""
    from exoter_cli.campaign_exec import TaskFailure, run_tasks
    from exoter_core.evaluation.selector_benchmark import crash_record, run_record

    def write(i: int, result: Any) -> None:
        task = todo[i]
        record = (crash_record(task, result.error) if isinstance(result, TaskFailure)
                  else result)
        tmp = runs / f".{task.key}.json.tmp"
        tmp.write_text(json.dumps(record, indent=1, allow_nan=False) + "\n")
        tmp.replace(runs / f"{task.key}.json")  # whole or not at all

    start = time.perf_counter()
    if todo:
        run_tasks(run_record, (setup,), todo, args.workers, args.scheduler,
                  label="benchmark selectors", on_result=write)
    return time.perf_counter() - start


def _report_benchmark(args: argparse.Namespace, out: Path, runs: Path,
                      tasks: list[BenchmarkTask], ran: int, wall: float) -> int:
    """The report of every task's record, the timing, the files and the crashed runs: exit 1
    while any record is a crash."""
    from exoter_cli.benchmark_files import write_report

    records = [json.loads((runs / f"{t.key}.json").read_text()) for t in tasks]
    crashed = [t for t, r in zip(tasks, records, strict=True) if r.get("error")]
    written = write_report(out, records, args.selectors)
    (out / "timing.json").write_text(json.dumps(
        {"runs": ran, "wall_s": wall, "workers": "dask" if args.scheduler
         else args.workers}, indent=2) + "\n")
    for p in written:
        print(f"wrote {p}")
    for t in crashed:
        print(f"error: run {t} crashed (see its record in {runs})", file=sys.stderr)
    return 1 if crashed else 0
