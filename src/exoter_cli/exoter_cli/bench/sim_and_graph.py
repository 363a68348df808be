"""Benchmarks (``exoter bench``): speed figures, measured, never asserted in tests."""

from __future__ import annotations

import os
import platform
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING

from exoter_cli.bench.breakdown import breakdown_lines
from exoter_cli.bench.step_breakdown import step_breakdown_lines
from exoter_core.config import ProjectConfig
from exoter_core.tick_timing import TimingSummary, parse_summary

if TYPE_CHECKING:
    from exoter_bringup.orchestration.summary import RunResult


def machine_description() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"


def bench_sim(config: ProjectConfig, duration: float, physics_rate: float, terrain: int) -> int:
    """Real-time factor of the in-process simulation; full step vs bare stepSimulation; and
    where a step's time goes (ExoterSim.step_breakdown: an instrumented pass after the two)."""
    from exoter_core.world.sim import ExoterSim, SimSettings  # pybullet prints on import

    with ExoterSim(config, terrain, 0.0, SimSettings(physics_rate_hz=physics_rate)) as sim:
        sim.set_velocity_targets(
            {
                n: config.locomotion.planned_body_speed / config.rover.wheel_radius
                for n in sim.joints.wheels
            }
        )
        sim.advance(1.0)  # warm up, reach steady driving
        steps = int(round(duration * physics_rate))
        t0 = time.perf_counter()
        sim.advance(duration)
        full = time.perf_counter() - t0
        t0 = time.perf_counter()
        sim.bare_step_benchmark(steps)
        bare = time.perf_counter() - t0
        parts = sim.step_breakdown(steps)
    print(f"machine: {machine_description()}")
    print(
        f"simulation, terrain {terrain}, normal driving, physics {physics_rate:.0f} Hz, "
        f"{duration:.0f} s simulated on one core:"
    )
    print(
        f"  full step (soil model, drives, I/O): {full / steps * 1e6:.1f} us/step, "
        f"real-time factor {duration / full:.1f}"
    )
    print(f"  bare stepSimulation of the same model: {bare / steps * 1e6:.1f} us/step")
    print(
        f"  full / bare = {full / bare:.2f} (soil model + drives + I/O add "
        f"{(full / bare - 1) * 100:.0f} %)"
    )
    for line in step_breakdown_lines(parts, steps):
        print(line)
    return 0


# /clock, /joint_states, /imu (the planner's), /ground_truth/odom, /ground_truth/motor_currents
# (the observer's; /visual_odometry at its own, lower rate: not counted). The sim node sends only
# topics with a subscriber: /motor_currents, /ground_truth/slip and the markers have none here.
SIM_TOPICS_PER_TICK = 5
PLANNER_TOPICS_PER_TICK = 2  # /joint_commands, /exoter_planner/gait_state
RUNNER_OBSERVER = ("the runner's observer follows /ground_truth/odom, "
                   "/ground_truth/motor_currents, the planner's mode "
                   "and gait state and the estimator's and selector's topics (reliable), "
                   "more than the former bench observer (the latest /clock, /joint_commands, "
                   "the planner's mode): it shares the CPU with the nodes, the figures are "
                   "as measured")


def bench_graph(config: ProjectConfig, duration: float, physics_rate: float, terrain: int,
                domain_id: int | None = None, separate: bool = False) -> int:
    """Real-time factor of the whole loop over DDS: sim node (lockstep, as fast as possible)
    and planner node (wheel walking from its start), in one process (the runner's default,
    DEFAULT_PROCESSES) or, with ``separate``, one process each, started by the scenario runner
    (no recording) for ``duration`` s of simulated time.

    The real-time factor is the runner's (RunResult.real_time_factor): simulated time over the wall
    time from the release of the held sim to the last /ground_truth/odom of the run, so start-up and
    stop are out but the first simulated second (the gait engaging) is in. Control ticks per second:
    the ticks of the simulated time over that wall time; messages per second: that times the topics
    the two nodes publish per tick. In lockstep the sim steps once per /joint_commands, so the
    /ground_truth/odom stamps this process heard count the commands the sim took. The runner's
    observer subscribes to more than the former bench observer did (see RUNNER_OBSERVER, printed
    with the figures): more load on the machine it measures, not corrected for.
    """
    from exoter_bringup.orchestration import parse_scenario, run_scenario
    from exoter_bringup.orchestration.registry import PLANNER_NODE, SIM_NODE
    from exoter_core.onboard.planning.gait import WHEEL_WALKING

    out = Path(tempfile.mkdtemp(prefix="exoter-bench-graph-"))
    control = config.locomotion.planner.control_rate
    cdir = str(config.config_dir)
    scenario = parse_scenario({
        "name": "bench_graph", "duration_s": float(duration), "record": False,
        "nodes": {
            SIM_NODE: {"terrain": terrain, "physics_rate_hz": float(physics_rate),
                       "publish_rate_hz": float(control), "config_dir": cdir},
            PLANNER_NODE: {"initial_mode": WHEEL_WALKING, "config_dir": cdir},
        },
        **({"processes": []} if separate else {}),
    }, source="exoter bench graph", config_dir=config.config_dir)
    res = run_scenario(scenario, out, domain_id=domain_id)
    if not res.ok or not res.real_time_factor:
        print(f"error: {res.error or 'the run measured no real-time factor'} "
              f"(node logs in {out / 'logs'})")
        return 1
    simulated, rtf = res.simulated_s, res.real_time_factor
    wall = simulated / rtf
    period = 1.0 / control
    n_ticks = round(simulated / period)
    ticks = n_ticks / wall
    seen = sum(1 for p in res.poses if p.t_ns > 0)
    timeline = res.mode_timeline
    mode = timeline[-1][1] if timeline else "?"
    per_tick = SIM_TOPICS_PER_TICK + PLANNER_TOPICS_PER_TICK
    print(f"machine: {machine_description()}")
    layout = ("one process each" if not scenario.processes else
              "one process: " + ", ".join("+".join(g) for g in scenario.processes))
    print(f"node graph over DDS, started by the scenario runner (exoter_sim_node in lockstep, "
          f"real_time_factor 0, and exoter_planner, {layout}; domain {res.domain_id}), "
          f"terrain {terrain}, {WHEEL_WALKING} (planner reports {mode}), physics "
          f"{physics_rate:.0f} Hz, control {control:.0f} Hz:")
    print(f"  {simulated:.1f} s simulated in {wall:.2f} s wall: real-time factor {rtf:.1f} "
          f"(the runner's, from t = 0 while the simulation ran; start-up and stop excluded: "
          f"{res.wall_time_s - wall:.1f} s wall)")
    steady = res.steady_real_time_factor
    print(f"  steady state: real-time factor {steady:.1f} over the second half of the "
          f"simulated time ({simulated / 2:.1f} s)" if steady else
          "  steady state: not measured (too few poses)")
    print(f"  loop: {ticks:.0f} control ticks/s, {1e3 / ticks:.2f} ms per tick (physics "
          f"period + state out + planner update + command back)")
    print(f"  messages: {ticks * per_tick:.0f} /s on the graph ({SIM_TOPICS_PER_TICK} sim + "
          f"{PLANNER_TOPICS_PER_TICK} planner topics per tick); /ground_truth/odom seen here: "
          f"{seen} for "
          f"{n_ticks} ticks (lockstep: one tick per /joint_commands)")
    sim_timing = _node_timing(res, SIM_NODE)
    if sim_timing is not None and sim_timing.ticks:
        sent, skipped = (sim_timing.phases.get(k, (0.0, 0))[1] for k in ("publish", "unheard"))
        print(f"  sim node: {sent / sim_timing.ticks:.2f} messages sent per tick, "
              f"{skipped / sim_timing.ticks:.2f} skipped (no subscriber)")
    print(f"  observer: {RUNNER_OBSERVER}")
    for line in breakdown_lines(sim_timing, _node_timing(res, PLANNER_NODE),
                                res.observer_timing, n_ticks, shared=bool(scenario.processes)):
        print(f"  {line}")
    print(f"  node logs in {out / 'logs'}")
    return 0


def _node_timing(res: RunResult, name: str) -> TimingSummary | None:
    """The timing summary node ``name`` logged when it stopped (None without one)."""
    rec = res.nodes.get(name)
    try:
        return parse_summary(rec.log.read_text(errors="replace")) if rec else None
    except OSError:
        return None
