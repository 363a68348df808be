"""Benchmarks (``exoter bench``): speed figures, measured, never asserted in tests."""

from __future__ import annotations

import contextlib
import os
import platform
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

from exoter_bringup.processes import NodeProcess, lease_domain_id, start_ros2_run
from exoter_core.config import ProjectConfig
from exoter_ros_common.graph_client import GraphClient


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
    """Real-time factor of the in-process simulation; full step vs bare stepSimulation."""
    from exoter_core.sim import ExoterSim, SimSettings  # pybullet prints on import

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
    return 0


GRAPH_WARMUP_S = 1.0  # sim seconds before the measurement: wheel walking engaged
GRAPH_STALL_S = 30.0  # wall seconds without sim progress: the graph is stuck
SIM_TOPICS_PER_TICK = 4  # /clock, /joint_states, /odom, /imu
PLANNER_TOPICS_PER_TICK = 2  # /joint_commands, /exoter_planner/gait_state


class _GraphObserver:
    """This process on the graph: latches the mode, follows /clock, records the stamps of
    /joint_commands. It subscribes to little (it shares the CPU with the nodes it measures).
    """

    def __init__(self, domain_id: int, mode: str) -> None:
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import JointState
        from std_msgs.msg import String

        from exoter_ros_common import topics
        from exoter_ros_common.qos import LATCHED_QOS, reliable
        from exoter_ros_common.stamps import stamp_ns

        self.client = GraphClient("exoter_bench_graph", domain_id)
        self.node = self.client.node
        self.sim_ns = -1
        self.command_stamps: list[int] = []
        self.active_mode = ""
        self._stamp_ns = stamp_ns
        n = self.node
        # the clock only as the latest time (best effort, depth 1: cheap); every command
        n.create_subscription(Clock, topics.CLOCK, self._on_clock, QoSProfile(
            history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.BEST_EFFORT))
        n.create_subscription(JointState, topics.JOINT_COMMANDS, self._on_command, reliable(1000))
        n.create_subscription(String, topics.PLANNER_ACTIVE_MODE, self._on_mode, LATCHED_QOS)
        n.create_publisher(String, topics.LOCOMOTION_MODE, LATCHED_QOS).publish(String(data=mode))

    def _on_clock(self, msg: Any) -> None:  # rosgraph_msgs/Clock
        self.sim_ns = max(self.sim_ns, self._stamp_ns(msg.clock))

    def _on_command(self, msg: Any) -> None:  # sensor_msgs/JointState
        self.command_stamps.append(self._stamp_ns(msg.header.stamp))

    def _on_mode(self, msg: Any) -> None:  # std_msgs/String
        self.active_mode = msg.data

    def last_command_ns(self) -> int:
        return max(self.command_stamps, default=-1)

    def spin_until(self, done: Callable[[], Any], processes: list[NodeProcess],
                   timeout: float) -> None:
        """Spin until ``done()``; RuntimeError if a node dies or the sim time stalls for
        ``timeout`` wall seconds."""
        last, last_wall = self.sim_ns, time.monotonic()
        while not done():
            self.client.spin_once()
            for proc in processes:
                if proc.poll() is not None:
                    raise RuntimeError(f"{Path(proc.args[0]).name} exited with code "
                                       f"{proc.returncode}: {proc.output().strip()[-500:]}")
            if self.sim_ns != last:
                last, last_wall = self.sim_ns, time.monotonic()
            elif time.monotonic() - last_wall > timeout:
                raise RuntimeError(f"no sim progress for {timeout:.0f} s "
                                   f"(sim time {max(self.sim_ns, 0) * 1e-9:.2f} s)")

    def close(self) -> None:
        self.client.close()


def bench_graph(config: ProjectConfig, duration: float, physics_rate: float, terrain: int,
                domain_id: int | None = None) -> int:
    """Real-time factor of the whole loop over DDS: sim node (lockstep, as fast as possible)
    and planner node as separate processes, in wheel walking."""
    from exoter_core.gait import WHEEL_WALKING

    logs = Path(tempfile.mkdtemp(prefix="exoter-bench-graph-"))
    with contextlib.ExitStack() as stack:
        if domain_id is None:
            domain_id = stack.enter_context(lease_domain_id())
        observer = _GraphObserver(domain_id, WHEEL_WALKING)
        stack.callback(observer.close)
        t_start = time.perf_counter()
        sim = stack.enter_context(start_ros2_run(
            "exoter_sim_node", "exoter_sim_node",
            {"terrain": terrain, "physics_rate_hz": float(physics_rate),
             "publish_rate_hz": float(config.locomotion.planner.control_rate), "lockstep": True,
             "real_time_factor": 0.0, "config_dir": str(config.config_dir)},
            domain_id, logs / "exoter_sim_node.log"))
        planner = stack.enter_context(start_ros2_run(
            "exoter_planner", "exoter_planner", {"config_dir": str(config.config_dir)},
            domain_id, logs / "exoter_planner.log"))
        procs = [sim, planner]
        try:
            # Warm-up: the planner walks and this observer hears it (discovery is complete).
            observer.spin_until(
                lambda: observer.sim_ns >= GRAPH_WARMUP_S * 1e9 and observer.command_stamps
                and observer.active_mode == WHEEL_WALKING, procs, GRAPH_STALL_S * 2)
            startup = time.perf_counter() - t_start
            sim0, wall0 = observer.sim_ns, time.perf_counter()
            observer.spin_until(lambda: observer.sim_ns >= sim0 + duration * 1e9, procs,
                                GRAPH_STALL_S)
            sim1, wall = observer.sim_ns, time.perf_counter() - wall0
            # One writer, one reader: in order, so once sim1's command is in, all before it are.
            observer.spin_until(lambda: observer.last_command_ns() >= sim1, procs,
                                GRAPH_STALL_S)
        except RuntimeError as exc:
            print(f"error: {exc} (node logs in {logs})")
            return 1
        simulated = (sim1 - sim0) * 1e-9
        commands = sum(1 for s in observer.command_stamps if sim0 <= s < sim1)
        mode = observer.active_mode
    period = 1.0 / config.locomotion.planner.control_rate
    n_ticks = round(simulated / period)
    ticks = n_ticks / wall
    per_tick = SIM_TOPICS_PER_TICK + PLANNER_TOPICS_PER_TICK
    print(f"machine: {machine_description()}")
    print(f"node graph over DDS (exoter_sim_node in lockstep, real_time_factor 0, and "
          f"exoter_planner as processes, domain {domain_id}), terrain {terrain}, "
          f"{WHEEL_WALKING} (planner reports {mode or '?'}), physics {physics_rate:.0f} Hz, "
          f"control {1 / period:.0f} Hz:")
    print(f"  {simulated:.1f} s simulated in {wall:.2f} s wall: real-time factor "
          f"{simulated / wall:.1f} (start-up and warm-up excluded: {startup:.1f} s wall, "
          f"{sim0 * 1e-9:.1f} s sim)")
    print(f"  loop: {ticks:.0f} control ticks/s, {1e3 / ticks:.2f} ms per tick (physics "
          f"period + state out + planner update + command back)")
    print(f"  messages: {ticks * per_tick:.0f} /s on the graph ({SIM_TOPICS_PER_TICK} sim + "
          f"{PLANNER_TOPICS_PER_TICK} planner topics per tick); /joint_commands seen here: "
          f"{commands} for {n_ticks} ticks")
    print(f"  node logs in {logs}")
    return 0
