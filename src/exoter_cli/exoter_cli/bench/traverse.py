"""``exoter bench traverse``: where an in-process traverse's control tick goes, part by part,
and its real-time factor (issue 27). ROS-free: the traverse's own timer
(:func:`exoter_core.evaluation.traverse.run_traverse` with ``timing``), which changes nothing
else in the run."""

from __future__ import annotations

import time

from exoter_cli.bench.sim_and_graph import machine_description
from exoter_core.config import ProjectConfig
from exoter_core.tick_timing import PhaseTimer

# part -> what it is, in the order printed
PART_NAMES = {
    "physics": "physics (set the targets, sim.advance: the compiled step)",
    "sensors": "state and sensor models (sim.state, SensorSuite.read)",
    "planner": "planner (GaitPlanner.update)",
    "estimator": "slip estimator (EstimatorPipeline)",
    "selector": "selector (feed_tick, the decisions to the planner)",
    "pose": "onboard pose (OnboardPose, or the localization filter)",
    "follower": "path follower (PurePursuit)",
    "bookkeeping": "bookkeeping (ground truth: centreline, log, progress)",
}


MEMORY_EVERY = 500  # ticks between two readings of the resident memory (10 s simulated)


def resident_mb() -> float:
    """This process's resident memory (VmRSS of /proc/self/status), MB; NaN where there is no
    /proc."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return float("nan")


class _TimerWithMemory(PhaseTimer):
    """The traverse's timer, reading the resident memory every MEMORY_EVERY ticks."""

    def __init__(self) -> None:
        super().__init__("traverse")
        self.memory: list[tuple[int, float]] = []  # (tick, MB)

    def tick(self) -> None:
        super().tick()
        if self.ticks % MEMORY_EVERY == 0:
            self.memory.append((self.ticks, resident_mb()))


def bench_traverse(config: ProjectConfig, course_name: str, mode: str, sensor_profile: str,
                   duration: float) -> int:
    """One traverse of ``course_name`` in ``mode`` (as ``exoter traverse`` drives it), timed
    part by part; prints the breakdown and the real-time factor."""
    from exoter_cli.commands.traverse import (
        estimator_settings,
        selector_settings,
        selector_switch_costs,
    )
    from exoter_core.evaluation.traverse import TRAVERSE_PARTS, run_traverse
    from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
    from exoter_core.onboard.selection.blm_table import BLM_TABLE_FILE, load_blm_table
    from exoter_core.sensors.profile import load_sensor_profile
    from exoter_core.world.course import load_course

    assert set(TRAVERSE_PARTS) == set(PART_NAMES)
    course = load_course(course_name, config)
    table = load_blm_table(config.config_dir / BLM_TABLE_FILE)
    correction = SlipCorrection.load(config.config_dir / CORRECTION_FILE)
    settings = selector_settings(config.config_dir)
    sensors = load_sensor_profile(config.config_dir, sensor_profile)
    costs = selector_switch_costs(config.config_dir, settings) if mode == "adaptive" else None
    timing = _TimerWithMemory()
    t0, c0 = time.perf_counter(), time.process_time()
    run = run_traverse(config, course, mode, table, correction, duration, settings,
                       sensors=sensors, estimator=estimator_settings(config.config_dir),
                       switch_costs=costs, timing=timing)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    ticks = len(run.t)
    print(f"machine: {machine_description()}")
    print(f"in-process traverse: course {course.name}, {mode}, {sensors.name} sensors: "
          f"{run.duration_s:.2f} s simulated ({run.ended_by}) in {wall:.2f} s wall, "
          f"{cpu:.2f} s CPU: {run.duration_s / wall:.1f}x real time on one core "
          f"({ticks} control ticks, {wall / ticks * 1e3:.3f} ms per tick)")
    timed = 0.0
    for part in sorted(TRAVERSE_PARTS, key=lambda p: -timing.totals.get(p, 0.0)):
        total = timing.totals.get(part, 0.0)
        timed += total
        print(f"  {PART_NAMES[part]:<58} {total / ticks * 1e3:7.3f} ms/tick "
              f"{100.0 * total / wall:5.1f} %")
    rest = wall - timed
    print(f"  {'the rest (set-up, the loop itself, the result)':<58} "
          f"{rest / ticks * 1e3:7.3f} ms/tick {100.0 * rest / wall:5.1f} %")
    physics = timing.totals.get("physics", 0.0)
    if physics > 0.0:
        print(f"the physics alone would allow {run.duration_s / physics:.1f}x real time")
    if len(timing.memory) >= 2:
        (t0_tick, first), (t1_tick, last) = timing.memory[0], timing.memory[-1]
        period = 1.0 / config.locomotion.planner.control_rate
        print(f"memory: resident {first:.1f} MB at {t0_tick * period:.0f} s simulated, "
              f"{last:.1f} MB at {t1_tick * period:.0f} s (largest "
              f"{max(mb for _, mb in timing.memory):.1f}): {last - first:+.1f} MB over "
              f"{(t1_tick - t0_tick) * period:.0f} s simulated")
    return 0
