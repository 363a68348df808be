"""`exoter sim --ros`: the simulation node and the planner node as their own processes.

Both are started as `ros2 run` would start them, on a leased ROS_DOMAIN_ID, the sim in
lockstep (so the run is deterministic) and as fast as possible. This process joins the
graph as an observer: it latches the requested mode on /locomotion_mode, records /odom,
/joint_states and /motor_currents until the sim time reaches the duration, stops both
nodes and prints the same figures as the in-process `exoter sim` (exoter_cli.report).
"""

from __future__ import annotations

import contextlib
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from exoter_bringup.processes import lease_domain_id, start_ros2_run
from exoter_cli.report import print_run_report, run_report
from exoter_core.config import ProjectConfig
from exoter_ros_common.graph_client import GraphClient

STARTUP_TIMEOUT_S = 60.0
STALL_TIMEOUT_S = 30.0  # wall seconds without a new state: the graph is stuck


class GraphFailure(RuntimeError):
    """A node died or the graph stopped making progress."""


@dataclass
class GraphRun:
    """Samples of a run of the node graph, one per control tick (t = 0 included)."""

    domain_id: int
    wall_s: float
    logs: Path
    t: np.ndarray
    position: np.ndarray
    orientation: np.ndarray
    wheel_angles: np.ndarray
    wheel_efforts: np.ndarray
    total_current: np.ndarray
    charge: np.ndarray  # cumulative total charge, A s


def run_graph(config: ProjectConfig, terrain: int, slope: float, speed: float,
              duration: float, physics_rate: float, seed: int, domain_id: int | None,
              mode: str) -> GraphRun:
    """Run sim + planner as processes in lockstep for ``duration`` s of sim time.

    Raises :class:`GraphFailure` when a node dies or the graph stops making progress.
    """
    with contextlib.ExitStack() as stack:
        if domain_id is None:
            domain_id = stack.enter_context(lease_domain_id())
        logs = Path(tempfile.mkdtemp(prefix="exoter-graph-run-"))
        observer = stack.enter_context(_Observer(domain_id, mode))

        def start_sim():
            return stack.enter_context(start_ros2_run(
                "exoter_sim_node", "exoter_sim_node",
                {"terrain": terrain, "slope_deg": float(slope),
                 "physics_rate_hz": float(physics_rate), "lockstep": True,
                 "real_time_factor": 0.0, "seed": seed, "config_dir": str(config.config_dir)},
                domain_id, logs / "exoter_sim_node.log"))

        def start_planner():
            return stack.enter_context(start_ros2_run(
                "exoter_planner", "exoter_planner",
                {"planned_speed_mps": float(speed), "initial_mode": mode,
                 "config_dir": str(config.config_dir)},
                domain_id, logs / "exoter_planner.log"))

        t0 = time.perf_counter()
        try:
            # the observer listens before the sim starts; the sim holds t = 0 (lockstep)
            # until the planner answers, so no tick is missed
            procs = [start_sim()]
            observer.wait(lambda: all(0 in d for d in (observer.odom, observer.joints,
                                                        observer.currents)),
                          procs, "the sim's first state on every topic")
            procs.append(start_planner())
            end_ns = int(round(duration * 1e9))
            observer.wait(lambda: all(max(d, default=-1) >= end_ns for d in (
                observer.odom, observer.joints, observer.currents)),
                procs, f"{duration} s of simulated time")
        except GraphFailure as exc:
            raise GraphFailure(f"{exc} (node logs in {logs})") from exc
        wall = time.perf_counter() - t0
        return GraphRun(domain_id, wall, logs, *observer.samples(end_ns))


def run_sim_over_dds(config: ProjectConfig, terrain: int, slope: float, speed: float,
                     duration: float, physics_rate: float, seed: int,
                     domain_id: int | None, mode: str) -> int:
    """`exoter sim --ros`: run the graph and print the same report as in-process."""
    try:
        run = run_graph(config, terrain, slope, speed, duration, physics_rate, seed,
                        domain_id, mode)
    except GraphFailure as exc:
        print(f"error: {exc}")
        return 1
    span = float(run.t[-1] - run.t[0])
    print(f"ExoTeR over DDS (exoter_sim_node + exoter_planner as processes, lockstep, domain "
          f"{run.domain_id}): {mode} at {speed} m/s on terrain {terrain}, slope {slope} deg; "
          f"{span:.1f} s simulated in {run.wall_s:.1f} s wall (real-time factor "
          f"{span / run.wall_s:.1f}, start-up included); node logs in {run.logs}")
    print_run_report(run_report(config, run.t, run.position, run.orientation, run.wheel_angles,
                                run.wheel_efforts, run.total_current,
                                float(run.charge[-1] - run.charge[0])))
    return 0


class _Observer:
    """This process's rclpy node: latches the mode, records /odom and /joint_states."""

    def __init__(self, domain_id: int, mode: str) -> None:
        self.domain_id, self.mode = domain_id, mode
        self.odom: dict[int, tuple] = {}
        self.joints: dict[int, tuple] = {}
        self.currents: dict[int, tuple[float, float]] = {}  # total current, total charge

    def __enter__(self) -> _Observer:
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String

        from exoter_msgs.msg import MotorCurrents
        from exoter_ros_common import topics
        from exoter_ros_common.qos import LATCHED_QOS, reliable
        from exoter_ros_common.stamps import stamp_ns

        self._stamp_ns = stamp_ns
        self.client = GraphClient("exoter_sim_over_dds_observer", self.domain_id)
        self.node = self.client.node
        qos = reliable(50)
        self.node.create_subscription(Odometry, topics.ODOM, self._on_odom, qos)
        self.node.create_subscription(JointState, topics.JOINT_STATES, self._on_joints, qos)
        self.node.create_subscription(MotorCurrents, topics.MOTOR_CURRENTS, self._on_currents,
                                      qos)
        self._mode_pub = self.node.create_publisher(String, topics.LOCOMOTION_MODE, LATCHED_QOS)
        self._mode_pub.publish(String(data=self.mode))
        return self

    def __exit__(self, *exc: object) -> None:
        self.client.close()

    def _stamp(self, msg) -> int:
        return self._stamp_ns(msg.header.stamp)

    def _on_odom(self, msg) -> None:
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        self.odom[self._stamp(msg)] = ((p.x, p.y, p.z), (q.x, q.y, q.z, q.w))

    def _on_joints(self, msg) -> None:
        idx = [i for i, n in enumerate(msg.name) if n.endswith("_wheel_joint")]
        self.joints[self._stamp(msg)] = ([msg.position[i] for i in idx],
                                         [msg.effort[i] for i in idx])

    def _on_currents(self, msg) -> None:
        self.currents[self._stamp(msg)] = (msg.total_current_a, msg.total_charge_as)

    def wait(self, done, processes: list, what: str) -> None:
        """Spin until ``done()``; GraphFailure if a node exits or nothing new arrives."""
        last_progress, last_count = time.monotonic(), len(self.odom)
        while not (self.odom and done()):
            self.client.spin_once()
            for proc in processes:
                if proc.poll() is not None:
                    raise GraphFailure(f"{Path(proc.args[0]).name} exited with code "
                                       f"{proc.returncode}: {proc.output().strip()[-500:]}")
            if len(self.odom) != last_count:
                last_count, last_progress = len(self.odom), time.monotonic()
            limit = STALL_TIMEOUT_S if self.odom else STARTUP_TIMEOUT_S
            if time.monotonic() - last_progress > limit:
                raise GraphFailure(f"no new /odom for {limit:.0f} s while waiting for {what}")

    def samples(self, end_ns: int) -> tuple:
        stamps = sorted(s for s in self.odom
                        if s in self.joints and s in self.currents and s <= end_ns)
        return (np.array(stamps) * 1e-9,
                np.array([self.odom[s][0] for s in stamps]),
                np.array([self.odom[s][1] for s in stamps]),
                np.array([self.joints[s][0] for s in stamps]),
                np.array([self.joints[s][1] for s in stamps]),
                np.array([self.currents[s][0] for s in stamps]),
                np.array([self.currents[s][1] for s in stamps]))
