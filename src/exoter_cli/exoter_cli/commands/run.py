"""``exoter run SCENARIO.yaml``: run a scenario (the node graph as processes over DDS)."""

from __future__ import annotations

import argparse
import signal
import sys
import time
from dataclasses import replace
from pathlib import Path
from types import FrameType
from typing import TYPE_CHECKING, Any

from exoter_cli.args import finite, require_ros_environment

if TYPE_CHECKING:
    from exoter_bringup.orchestration import Scenario

DEFAULT_OUT_ROOT = Path("out") / "runs"


def add_commands(sub: Any) -> None:
    """Register ``exoter run`` on the ``exoter`` subparsers."""
    p = sub.add_parser(
        "run",
        help="run a scenario: the node graph as processes over DDS, recorded into a bag",
        description="Run a scenario (config/scenarios/*.yaml): the recorder and every node "
        "as processes over DDS on their own ROS_DOMAIN_ID (the scenario's 'processes' say "
        "which nodes share one), for duration_s of simulated time, "
        "with the scenario's events, until a stop_when condition if any; leaves DIR/bag, "
        "DIR/logs/<node>.log, DIR/summary.json, and with baselines DIR/baseline_<mode>/ (the "
        "same scenario in one fixed mode, without the mode selector). Exit code 1 if the run "
        "fails (a baseline that fails or does not complete the course is reported, not a "
        "failure).",
    )
    p.add_argument("scenario", help="scenario file (YAML)")
    p.add_argument("--out", default=None,
                   help=f"output folder (default {DEFAULT_OUT_ROOT}/<name>-<date>-<time>)")
    p.add_argument("--domain-id", type=finite(int, 0, 232), default=None,
                   help="ROS_DOMAIN_ID (default: a free one)")
    p.add_argument("--foxglove", action="store_true",
                   help="also start exoter_foxglove_bridge: the graph's topics on a Foxglove "
                   "WebSocket server (default ws://127.0.0.1:8765, "
                   "config/exoter_foxglove_bridge.yaml) to watch the run in the Foxglove app")
    p.add_argument("--separate-processes", action="store_true",
                   help="every node in a process of its own (overrides the scenario's "
                   "'processes'; by default the sim, the planner and the path follower "
                   "share one)")
    p.set_defaults(func=cmd_run)


def _interrupt_on_sigterm(signum: int, frame: FrameType | None) -> None:
    raise KeyboardInterrupt


def with_foxglove_bridge(scenario: Scenario) -> tuple[Scenario, str]:
    """``scenario`` with exoter_foxglove_bridge among its nodes (its parameters from its
    file unless the scenario sets them), and the URL it serves on."""
    from exoter_bringup.orchestration.registry import (
        FOXGLOVE_BRIDGE_NODE,
        NODES,
        known_parameters,
    )
    from exoter_viz.foxglove_bridge.server import ws_url

    nodes = {**scenario.nodes, FOXGLOVE_BRIDGE_NODE: scenario.nodes.get(FOXGLOVE_BRIDGE_NODE, {})}
    params = {**known_parameters(NODES[FOXGLOVE_BRIDGE_NODE], scenario.config_dir),
              **nodes[FOXGLOVE_BRIDGE_NODE]}
    ordered = {name: nodes[name] for name in NODES if name in nodes}  # registry order
    return replace(scenario, nodes=ordered), ws_url(str(params["host"]), int(params["port"]))


def cmd_run(args: argparse.Namespace) -> int:
    require_ros_environment()
    from exoter_bringup.orchestration import load_scenario, run_scenario

    scenario = load_scenario(args.scenario)
    if args.separate_processes:
        scenario = replace(scenario, processes=())
    foxglove_url = None
    if args.foxglove:
        scenario, foxglove_url = with_foxglove_bridge(scenario)
    out = Path(args.out) if args.out else (
        DEFAULT_OUT_ROOT / f"{scenario.name}-{time.strftime('%Y%m%d-%H%M%S')}")
    stops = [c for c, on in (("course end", scenario.stop_when.course_end),
                             (f"no progress over {scenario.stop_when.no_progress_s} s",
                              scenario.stop_when.no_progress_s is not None)) if on]
    print(f"scenario {scenario.name} ({scenario.source}): {scenario.duration_s} s of "
          f"simulated time{' at most, until ' + ' or '.join(stops) if stops else ''}, "
          f"nodes {', '.join(scenario.nodes)}"
          f"{', recorded' if scenario.record else ''}"
          f"{''.join('; ' + '+'.join(g) + ' in one process' for g in scenario.processes)}"
          f"{'; baselines ' + ', '.join(scenario.baselines) if scenario.baselines else ''}; "
          f"out {out}", flush=True)
    if foxglove_url:
        print(f"foxglove: {foxglove_url} (Foxglove app: Open connection > Foxglove WebSocket)",
              flush=True)
    previous = signal.signal(signal.SIGTERM, _interrupt_on_sigterm)  # stop the nodes cleanly
    try:
        result = run_scenario(scenario, out, args.domain_id,
                              log=lambda msg: print(f"  {msg}", flush=True))
    finally:
        signal.signal(signal.SIGTERM, previous)
    if not result.ok:
        print(f"error: {result.error}", file=sys.stderr)
        node = result.nodes.get(result.failed_node or "")
        if node is not None and node.last_log_lines:
            print(f"last lines of {node.last_log_of or node.log}:", file=sys.stderr)
            for line in node.last_log_lines:
                print(f"  {line}", file=sys.stderr)
        print(f"wrote {result.summary_path}", file=sys.stderr)
        return 1
    pose = result.final_pose
    switches = ", ".join(f"{s.to_mode} at {s.t_s:.2f} s" if s.t_s is not None else s.to_mode
                         for s in result.mode_switches) or "none"
    rtf = f"{result.real_time_factor:.1f}" if result.real_time_factor else "?"
    steady = result.steady_real_time_factor
    print(f"{result.simulated_s:.2f} s simulated in {result.wall_time_s:.1f} s wall "
          f"(real-time factor {rtf} while running"
          f"{f', {steady:.1f} over its second half' if steady else ''}), "
          f"domain {result.domain_id}")
    if pose is not None:
        print(f"distance {result.distance_m:.3f} m; final pose x {pose.position[0]:.3f} "
              f"y {pose.position[1]:.3f} z {pose.position[2]:.3f} m")
    print(f"mode: {result.initial_mode}; switches: {switches}")
    completed = "" if result.completed is None else (
        ", course completed" if result.completed else ", course not completed")
    print(f"ended by {result.ended_by}{completed}; charge {_num(result.charge_as, 2)} A s, "
          f"{_num(result.as_per_m, 2)} A s/m")
    if result.bag_dir is not None:
        print(f"bag {result.bag_dir}")
    if result.baselines:
        print(baseline_table(result))
    from exoter_cli.demo_report import (
        add_to_summary,
        aim_check,
        oracle_baseline,
        write_traverse_figures,
    )

    figures = write_traverse_figures(result)
    aim = aim_check(result)
    oracle = oracle_baseline(result)
    add_to_summary(result, figures, aim, oracle)
    for p in figures:
        print(f"wrote {p}")
    if aim is not None:
        verdict = {True: "met", False: "not met", None: f"undecided ({aim.get('undecided')})"}
        print(f"aim (completes; A s/m <= the better fixed mode's; time <= the slower one's): "
              f"{verdict[aim['met']]}")
    if oracle is not None:
        ratio = (f"adaptive / oracle: A s/m {oracle['adaptive_as_per_m_ratio']:.2f}, time "
                 f"{oracle['adaptive_duration_ratio']:.2f}"
                 if "adaptive_as_per_m_ratio" in oracle else "no ratio (a run did not complete)")
        print(f"oracle (in-process, told the true terrain and slope; {oracle['sensor_profile']}"
              f" sensors): {oracle['ended_by']}, {oracle['duration_s']:.1f} s, "
              f"{oracle['charge_as']:.1f} A s; {ratio}")
    print(f"wrote {result.summary_path}")
    failed = [mode for mode, run in result.baselines.items() if not run.ok]
    if failed:
        print(f"error: the {' and '.join(failed)} baseline run(s) failed (see the table above)",
              file=sys.stderr)
        return 1
    return 0


def baseline_table(result: Any) -> str:
    """The run (``adaptive``) and its baselines, one line each."""
    rows = [("adaptive", result)] + list(result.baselines.items())
    lines = [f"{'mode':<16}{'completed':>10}{'distance m':>12}{'duration s':>12}"
             f"{'charge A s':>12}{'A s/m':>10}"]
    for mode, run in rows:
        done = {None: "-", True: "yes", False: "no"}[run.completed]
        line = (f"{mode:<16}{done:>10}{_num(run.distance_m, 3):>12}"
                f"{_num(run.simulated_s, 2):>12}{_num(run.charge_as, 2):>12}"
                f"{_num(run.as_per_m, 2):>10}")
        if not run.ok:
            line += f"  failed: {run.error} (see {run.summary_path})"
        lines.append(line)
    return "\n".join(lines)


def _num(value: float | None, digits: int) -> str:
    return "?" if value is None else f"{value:.{digits}f}"
