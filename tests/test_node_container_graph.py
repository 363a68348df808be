"""exoter_node_container over DDS: the sim and the planner in one process, held paused until
~/unpause, then in lockstep; a crash in a process of several nodes named by its node."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
from nav_msgs.msg import Odometry
from ros_helpers import REPO_ROOT, TestNode, ros_env, start_ros2_run
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exoter_bringup.orchestration.shared_process import write_parameter_file
from exoter_ros_common.qos import LATCHED_QOS, reliable
from exoter_ros_common.stamps import stamp_ns

pytestmark = [pytest.mark.graph, pytest.mark.timeout(120)]

SIM, PLANNER = "exoter_sim_node", "exoter_planner"
PERIOD_NS = 20_000_000


def _unpause(t: TestNode, client: object, odom: list[int]) -> list[Trigger.Response]:
    """Ask until the run's first state arrives (a request or its answer may meet an endpoint
    not matched yet); the answers received."""
    answers: list[Trigger.Response] = []
    deadline = time.monotonic() + 30.0
    while not odom:
        assert time.monotonic() < deadline, "the sim did not start on ~/unpause"
        future = client.call_async(Trigger.Request())  # type: ignore[attr-defined]
        end = time.monotonic() + 2.0
        while time.monotonic() < end and not future.done():
            t.spin_once(0.05)
        if future.done():
            answers.append(future.result())
        end = time.monotonic() + 0.25
        while time.monotonic() < end and not odom:
            t.spin_once(0.05)
    return answers


def test_sim_and_planner_share_a_process_paused_then_in_lockstep(
        tmp_path: Path, ros_domain_id: int) -> None:
    overrides = tmp_path / "shared.params.yaml"
    write_parameter_file(overrides, {
        SIM: {"terrain": 4, "lockstep": True, "real_time_factor": 0.0, "start_paused": True},
        PLANNER: {"initial_mode": "wheel_walking", "use_sim_time": True}})
    config = REPO_ROOT / "config"
    log = tmp_path / "container.log"
    proc = start_ros2_run("exoter_bringup", "exoter_node_container", None, ros_domain_id, log,
                          params_file=[config / f"{SIM}.yaml", config / f"{PLANNER}.yaml",
                                       overrides],
                          arguments=[SIM, PLANNER])
    try:
        with TestNode("container_test", ros_domain_id) as t:
            odom: list[int] = []
            modes: list[str] = []
            sub = t.node.create_subscription(
                Odometry, "/ground_truth/odom", lambda m: odom.append(stamp_ns(m.header.stamp)),
                reliable(1000))
            t.node.create_subscription(String, "/exoter_planner/active_mode",
                                       lambda m: modes.append(m.data), LATCHED_QOS)
            # each node took its own section of the parameter files
            proc.wait_for_output(rf"\[{PLANNER}\]: initial mode wheel_walking,", 60.0)
            proc.wait_for_output(rf"\[{SIM}\]: terrain 4, .* start_paused True,", 60.0)
            client = t.node.create_client(Trigger, f"/{SIM}/unpause")
            t.spin_until(client.service_is_ready, 60.0, "the sim's ~/unpause service")
            t.spin_until(lambda: {SIM, PLANNER} <= set(t.node.get_node_names()), 20.0,
                         "both nodes on the graph, each under its own name")
            t.spin_until(lambda: modes, 20.0, "the planner's latched active mode")
            t.spin_until(lambda: sub.get_publisher_count() > 0, 20.0, "the ground truth")
            # paused: the sim is matched and publishes nothing of the run
            t.spin_for(0.5)
            assert odom == [], odom[:3]
            answers = _unpause(t, client, odom)
            t.spin_until(lambda: odom[-1] >= 1_000_000_000, 30.0, "1 s of simulated time")
            # in lockstep, the planner answering from the same process: every period from 0
            assert odom[0] == 0
            assert sorted(set(odom)) == list(range(0, odom[-1] + 1, PERIOD_NS))
            # first, while a publisher of the sim has not matched every subscription on the
            # graph, "waiting for matches"; then the start (whose answer may be lost: a later
            # request is answered "not paused")
            waits = [a for a in answers if a.message.startswith("waiting for matches: ")]
            assert all(not a.success for a in waits)
            rest = answers[len(waits):]
            assert answers[:len(waits)] == waits, [a.message for a in answers]
            assert not rest or rest[0].success and rest[0].message == "starting from t = 0" \
                or not rest[0].success and "not paused" in rest[0].message, rest[0].message
            again = client.call_async(Trigger.Request())
            t.spin_until(again.done, 10.0, "the answer to a second ~/unpause")
            assert not again.result().success
            assert again.result().message.startswith("not paused: running at t = ")
        assert proc.stop() == 0, proc.output()
        text = proc.output()
        assert f"[{SIM}]: unpaused: starting from t = 0" in text
        for name in (SIM, PLANNER):  # each closed on the stop: its own timing summary
            assert f"[{name}]: timing summary: node={name}" in text
    finally:
        proc.stop()


CRASHING = """
import sys
from rclpy.node import Node
from std_msgs.msg import String
from exoter_ros_common.node_main import NodeEntry, run_nodes

FAULT = sys.argv.pop(1)

def count(node):  # a plain function: no frame of the crash says which node it was
    node.ticks += 1
    if node.ticks == 5 and FAULT == "callback":
        raise RuntimeError("boom at tick 5")

def heard(node, msg):  # a subscription's callback, a plain function too
    node.heard += 1
    if node.heard == 5 and FAULT == "subscription":
        raise RuntimeError(f"boom on {msg.data}")

class Calm(Node):
    def __init__(self):
        super().__init__("calm")
        self.pub = self.create_publisher(String, "chatter", 10)
        self.create_timer(0.02, self.tick)
    def tick(self):
        self.pub.publish(String(data="news"))

class Faulty(Node):
    def __init__(self):
        super().__init__("faulty")
        if FAULT == "start-up":
            raise KeyError("no such gait")
        self.ticks = self.heard = 0
        self.create_timer(0.02, lambda: count(self))
        self.create_subscription(String, "chatter", lambda msg: heard(self, msg), 10)

def loop(node, executor, stop):  # the calm node drives the process, as the sim does
    while not stop.is_set():
        executor.spin_once(timeout_sec=0.05)
        if FAULT == "loop" and node.get_clock().now().nanoseconds > START + 1e8:
            raise ValueError("physics diverged")
    return 0

START = 0
if FAULT == "loop":
    import time
    START = time.time_ns()
sys.exit(run_nodes([NodeEntry("calm", Calm, spin=loop), NodeEntry("faulty", Faulty)],
                   sys.argv))
"""

FAULTS = {  # where the fault is: the line that names it, the exit code
    "callback": ("[faulty] error: crashed: RuntimeError: boom at tick 5", 1),
    "subscription": ("[faulty] error: crashed: RuntimeError: boom on news", 1),
    "start-up": ("[faulty] error: crashed at start-up: KeyError: 'no such gait'", 1),
    "loop": ("[calm] error: crashed: ValueError: physics diverged", 1),
}


@pytest.mark.parametrize("executor", ["events", "single"])
@pytest.mark.parametrize("fault", sorted(FAULTS))
def test_a_crash_in_a_shared_process_names_its_node(ros_domain_id: int, executor: str,
                                                    fault: str) -> None:
    """Named by the node whose callback raised (a plain function's too), whose constructor
    raised, or that drives the process when its own loop raised."""
    env = {**ros_env(), "ROS_DOMAIN_ID": str(ros_domain_id), "EXOTER_EXECUTOR": executor}
    done = subprocess.run([sys.executable, "-c", CRASHING, fault], env=env,
                          capture_output=True, text=True, timeout=60)
    line, code = FAULTS[fault]
    assert done.returncode == code, done.stderr
    lines = done.stderr.splitlines()
    assert line in lines, done.stderr
    assert "Traceback (most recent call last):" in lines  # then where
    named = [x for x in lines if x.startswith("[") and " error:" in x]
    assert named == [line], done.stderr  # no other node is named
