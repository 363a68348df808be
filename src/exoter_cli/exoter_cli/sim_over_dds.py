"""`exoter sim --ros` (and `campaign modes --transport ros`): the sim and planner nodes as
their own processes, started by the scenario runner, and the figures of that run.

The graph is started, followed and stopped by :func:`run_scenario` (the one way to start
it): a scenario of exoter_sim_node (lockstep, as fast as possible, so the run is
deterministic; its sensors on the ``ideal`` profile, so /joint_states holds the exact joint
states `exoter sim` reports on) and exoter_planner (its mode and speed as start-up
parameters), recorded into an out folder. The report is computed from what the run recorded,
one sample per control tick (t = 0 included, the stamps that all three sources hold): the
true poses (/ground_truth/odom) and the true total current and charge
(/ground_truth/motor_currents) from the :class:`RunResult` (the runner's observer keeps
them), the wheel angles and efforts from the bag's /joint_states.

Why the bag and not one more subscription in the runner's observer: the bag is the run's
record (the report says what the recorded run holds, and can be computed again from the out
folder), and the observer, which shares the CPU with the nodes in every scenario run, does
not take every joint's state at the control rate in the runs that do not need it.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from exoter_bringup.orchestration import RunResult, Scenario, parse_scenario, run_scenario
from exoter_bringup.orchestration.registry import PLANNER_NODE, SIM_NODE
from exoter_cli.report import print_run_report, run_report
from exoter_core.config import ProjectConfig

IDEAL_PROFILE = "ideal"  # exact sensor signals: the report evaluates the simulation itself


class GraphFailure(RuntimeError):
    """The run failed (a node died, the graph stalled) or left no usable record."""


@dataclass
class GraphRun:
    """A run of the node graph: the runner's result and its samples, one per control tick."""

    result: RunResult
    t: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    wheel_angles: np.ndarray
    wheel_efforts: np.ndarray
    total_current: np.ndarray
    charge: np.ndarray  # cumulative total charge, A s


def graph_scenario(config: ProjectConfig, *, terrain: int, slope: float, speed: float,
                   duration: float, physics_rate: float, seed: int, mode: str) -> Scenario:
    """The scenario of one sim + planner run, recorded (validated as a scenario file is)."""
    cdir = str(config.config_dir)
    return parse_scenario({
        "name": "sim_over_dds",
        "duration_s": float(duration),
        "record": True,
        "nodes": {
            SIM_NODE: {"terrain": terrain, "slope_deg": float(slope),
                       "physics_rate_hz": float(physics_rate),
                       "publish_rate_hz": float(config.locomotion.planner.control_rate),
                       "seed": seed, "config_dir": cdir, "sensor_profile": IDEAL_PROFILE},
            # exoter sim's protocol (the campaigns' straight line): no heading hold, as the
            # in-process planner, which is given no heading
            PLANNER_NODE: {"initial_mode": mode, "planned_speed_mps": float(speed),
                           "config_dir": cdir, "heading_hold": False},
        },
    }, source="exoter sim --ros", config_dir=config.config_dir)


def run_graph(config: ProjectConfig, *, terrain: int, slope: float, speed: float,
              duration: float, physics_rate: float, seed: int, mode: str,
              out_dir: str | Path, domain_id: int | None = None) -> GraphRun:
    """Run sim + planner through the scenario runner for ``duration`` s of sim time, the run
    (bag, logs, summary.json) in ``out_dir``.

    Raises :class:`GraphFailure` when the run fails or its bag cannot be read; a mistake
    found before anything starts raises as in :func:`run_scenario` (a ConfigError).
    """
    scenario = graph_scenario(config, terrain=terrain, slope=slope, speed=speed,
                              duration=duration, physics_rate=physics_rate, seed=seed, mode=mode)
    result = run_scenario(scenario, out_dir, domain_id=domain_id)
    logs = Path(out_dir) / "logs"
    if not result.ok:
        raise GraphFailure(f"{result.error} (node logs in {logs})")
    return GraphRun(result, *samples_of(result))


def samples_of(result: RunResult) -> tuple[np.ndarray, ...]:
    """(t, position, orientation, wheel angles, wheel efforts, total current, charge) at
    the stamps that /ground_truth/odom, /ground_truth/motor_currents (from ``result``) and
    the bag's /joint_states all hold."""
    joints = _wheel_joint_states(result.bag_dir)
    poses = {p.t_ns: p for p in result.poses}
    currents = {c.t_ns: c for c in result.currents}
    stamps = sorted(s for s in poses if s in joints and s in currents)
    if len(stamps) < 2:
        raise GraphFailure(f"the run recorded {len(stamps)} control tick(s) on "
                           f"/ground_truth/odom, /ground_truth/motor_currents and "
                           f"/joint_states alike (out folder "
                           f"{result.out_dir})")
    return (np.array(stamps) * 1e-9,
            np.array([poses[s].position for s in stamps]),
            np.array([poses[s].orientation_xyzw for s in stamps]),
            np.array([joints[s][0] for s in stamps]),
            np.array([joints[s][1] for s in stamps]),
            np.array([currents[s].current_a for s in stamps]),
            np.array([currents[s].charge_as for s in stamps]))


def _wheel_joint_states(bag_dir: Path | None) -> dict[int, tuple[list[float], list[float]]]:
    """Stamp -> (wheel angles, wheel efforts) of the bag's /joint_states (the first message
    of a stamp: the lockstep sim republishes its state while it waits)."""
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import JointState

    from exoter_bag.storage.errors import BagError
    from exoter_bag.storage.reader import open_bag
    from exoter_ros_common import topics
    from exoter_ros_common.stamps import stamp_ns

    if bag_dir is None:
        raise GraphFailure("the run was not recorded (no bag to read /joint_states from)")
    topic = topics.absolute(topics.JOINT_STATES)
    out: dict[int, tuple[list[float], list[float]]] = {}
    try:
        with open_bag(bag_dir) as bag:
            for m in bag.messages(bag.check_topics([topic])):
                msg = deserialize_message(m.data, JointState)
                t_ns = stamp_ns(msg.header.stamp)
                if t_ns in out:
                    continue
                idx = [i for i, n in enumerate(msg.name) if n.endswith("_wheel_joint")]
                out[t_ns] = ([msg.position[i] for i in idx], [msg.effort[i] for i in idx])
    except BagError as exc:
        raise GraphFailure(f"cannot read the run's bag: {exc}") from None
    return out


def run_sim_over_dds(config: ProjectConfig, *, terrain: int, slope: float, speed: float,
                     duration: float, physics_rate: float, seed: int, mode: str,
                     out: str | None = None, domain_id: int | None = None) -> int:
    """`exoter sim --ros`: run the graph, recorded into ``out`` (default a new temporary
    folder), and print the same report as in-process."""
    out_dir = Path(out) if out else Path(tempfile.mkdtemp(prefix="exoter-sim-ros-"))
    try:
        run = run_graph(config, terrain=terrain, slope=slope, speed=speed, duration=duration,
                        physics_rate=physics_rate, seed=seed, mode=mode, out_dir=out_dir,
                        domain_id=domain_id)
    except GraphFailure as exc:
        print(f"error: {exc}")
        return 1
    res = run.result
    span = float(run.t[-1] - run.t[0])
    rtf = "?" if res.real_time_factor is None else f"{res.real_time_factor:.1f}"
    print(f"ExoTeR over DDS (exoter_sim_node + exoter_planner as processes, started by the "
          f"scenario runner, lockstep, domain {res.domain_id}): {mode} at {speed} m/s on "
          f"terrain {terrain}, slope {slope} deg; {span:.1f} s simulated, real-time factor "
          f"{rtf} while the simulation ran ({res.wall_time_s:.1f} s wall with start and "
          f"stop); run recorded in {out_dir}")
    print_run_report(run_report(config, run.t, run.position, run.orientation, run.wheel_angles,
                                run.wheel_efforts, run.total_current,
                                float(run.charge[-1] - run.charge[0])))
    return 0
