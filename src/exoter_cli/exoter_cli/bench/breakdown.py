"""Where a control period's wall time goes, per node (``exoter bench graph``).

ROS-free: formats the timing summaries the sim node and the planner log on stop
(:mod:`exoter_core.tick_timing`) and the runner's observer keeps over the run.
"""

from __future__ import annotations

from exoter_core.tick_timing import TimingSummary

# phase -> what it is, in the order printed (phases a node did not report are left out)
SIM_PHASES = (
    ("advance", "physics (sim.advance)"),
    ("sensors", "state + sensor models"),
    ("convert", "message conversion"),
    ("publish", "publish calls"),
    ("unheard", "topics without a subscriber, skipped"),
    ("spin0", "spin_once(0) before the step"),
    ("wait", "waiting for the command (planner + DDS both ways + spin)"),
)
SIM_WAIT_PART = ("command", "of which the command callback")
PLANNER_PHASES = (
    ("states", "/joint_states callbacks"),
    ("imu", "/imu callbacks"),
    ("vo", "/visual_odometry callbacks"),
    # an answer runs in the /imu callback of its stamp (the heading hold), else in /joint_states
    ("update", "in them, the answers' planner update"),
    ("convert", "in them, the answers' message conversion"),
    ("publish", "in them, the answers' publish calls"),
)
PLANNER_CALLBACKS = ("states", "imu", "vo")
OBSERVER_PHASES = (
    ("spin", "spin_once (idle waits included)"),
    ("callbacks", "  of which callbacks"),
    ("checks", "the loop's checks"),
)


def _ms(seconds: float, ticks: int) -> str:
    return f"{seconds / ticks * 1e3:.3f}" if ticks else "nan"


def _phase_lines(s: TimingSummary, phases: tuple[tuple[str, str], ...], ticks: int,
                 indent: str = "    ") -> list[str]:
    lines = []
    for name, what in phases:
        if name in s.phases:
            total, count = s.phases[name]
            lines.append(f"{indent}{what}: {_ms(total, ticks)} ms/tick ({count} calls)")
    return lines


def _cpu_line(s: TimingSummary, ticks: int, wall_s: float | None = None) -> str:
    wall = s.wall_s if wall_s is None else wall_s
    share = f", {s.cpu_s / wall * 100:.0f} % of a core" if wall > 0 else ""
    return f"    CPU (all threads): {_ms(s.cpu_s, ticks)} ms/tick{share}"


def breakdown_lines(sim: TimingSummary | None, planner: TimingSummary | None,
                    observer: TimingSummary | None, run_ticks: int,
                    shared: bool = False) -> list[str]:
    """The report: per node, ms per control period by phase, and CPU per period
    (``shared``: the sim and the planner in one process, whose CPU both report).

    The sim's and the planner's figures are over their own ticks (the sim's control periods,
    the planner's answers: a few more than the run's, as the nodes go on until stopped); the
    observer's over the run's ``run_ticks``, from the release of the sim to its end.
    """
    lines = ["per control period (ms/tick, wall unless CPU; the nodes' own timers):"]
    if sim is None:
        lines.append("  sim node: no timing summary in its log")
    else:
        lines.append(f"  {sim.node}: {sim.ticks} ticks, {_ms(sim.wall_s, sim.ticks)} ms/tick "
                     f"wall")
        lines += _phase_lines(sim, SIM_PHASES, sim.ticks)
        lines += _phase_lines(sim, (SIM_WAIT_PART,), sim.ticks, indent="      ")
        lines.append(_cpu_line(sim, sim.ticks))
    if planner is None:
        lines.append("  planner: no timing summary in its log")
    else:
        callbacks = sum(planner.phases.get(n, (0.0, 0))[0] for n in PLANNER_CALLBACKS)
        lines.append(f"  {planner.node}: {planner.ticks} answers, "
                     f"{_ms(planner.wall_s, planner.ticks)} ms/tick wall")
        lines += _phase_lines(planner, PLANNER_PHASES, planner.ticks)
        lines.append(_cpu_line(planner, planner.ticks)
                     + (" (the process's, shared with the sim)" if shared else ""))
        if not shared:
            lines.append(f"    CPU outside its callbacks (executor, /clock, DDS): "
                         f"{_ms(max(planner.cpu_s - callbacks, 0.0), planner.ticks)} ms/tick")
    if observer is None:
        lines.append("  observer: no timing")
    else:
        lines.append(f"  runner's observer: over the run's {run_ticks} ticks, "
                     f"{_ms(observer.wall_s, run_ticks)} ms/tick wall")
        lines += _phase_lines(observer, OBSERVER_PHASES, run_ticks)
        lines.append(_cpu_line(observer, run_ticks))
    return lines
