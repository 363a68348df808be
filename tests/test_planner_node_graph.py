"""exoter_planner over DDS: with the simulation node in lockstep, and alone on its own domain.

Both nodes are started as `ros2 run` would start them; a test-side node plays the operator
(/locomotion_mode, /cmd_vel, the accelerated-step service) and watches the ground truth
(/ground_truth/odom) and the planner's outputs.
"""

from __future__ import annotations

import math
import re
import time
from collections.abc import Callable, Iterator
from typing import Any

import pytest
from geometry_msgs.msg import Twist, TwistStamped
from nav_msgs.msg import Odometry
from ros_helpers import NodeProcess, ParamValue, TestNode
from sensor_msgs.msg import JointState
from std_msgs.msg import String
from std_srvs.srv import Trigger

from exoter_core.config import load_project_config
from exoter_core.evaluation.runs import run_planned
from exoter_core.onboard.planning.gait import Refusal
from exoter_core.rover_model import joint_sets
from exoter_core.world.sim import SimSettings
from exoter_msgs.msg import GaitState, ModeCommand
from exoter_ros_common.qos import LATCHED_QOS, LOCKSTEP_QOS, reliable
from exoter_ros_common.stamps import ns_to_stamp, stamp_ns

pytestmark = [pytest.mark.graph, pytest.mark.timeout(60)]

LOCKSTEP = {"lockstep": True, "real_time_factor": 0.0, "terrain": 1}
# Test-side readers keep many samples: the loop runs several times faster than real time.
READER_QOS = reliable(1000)
RELIABLE_10 = reliable(10)
LATCHED = LATCHED_QOS
ns = stamp_ns
stamp = ns_to_stamp
CONFIG = load_project_config()
ACTUATED = list(joint_sets(CONFIG.rover).actuated)
ALL_JOINTS = [*ACTUATED, *joint_sets(CONFIG.rover).passive]


class Operator:
    """The test side of the graph: requests and observations."""

    def __init__(self, node: TestNode) -> None:
        self.node = node
        n = node.node
        self.odom: dict[int, Odometry] = {}
        self.gait: list[tuple[int, GaitState]] = []
        self.active_modes: list[str] = []
        self.commands: list[JointState] = []
        n.create_subscription(Odometry, "/ground_truth/odom", self._on_odom, READER_QOS)
        n.create_subscription(GaitState, "/exoter_planner/gait_state", self._on_gait,
                              READER_QOS)
        n.create_subscription(
            String, "/exoter_planner/active_mode", lambda m: self.active_modes.append(m.data),
            LATCHED
        )
        n.create_subscription(JointState, "/joint_commands", self.commands.append, READER_QOS)
        self.mode_pub = n.create_publisher(String, "/locomotion_mode", LATCHED)
        self.cmd_vel_pub = n.create_publisher(TwistStamped, "/cmd_vel", RELIABLE_10)
        self.joint_states_pub = n.create_publisher(JointState, "/joint_states", RELIABLE_10)
        self.trigger = n.create_client(Trigger, "/exoter_planner/request_accelerated_step")

    def _on_odom(self, msg: Odometry) -> None:
        self.odom[ns(msg.header.stamp)] = msg

    def _on_gait(self, msg: GaitState) -> None:
        self.gait.append((ns(msg.header.stamp), msg))

    def sim_time_ns(self) -> int:
        return max(self.odom, default=-1)

    def wait_sim_time(self, t_s: float, timeout: float = 20.0) -> None:
        target = int(round(t_s * 1e9))
        self.node.spin_until(lambda: self.sim_time_ns() >= target, timeout,
                             f"the true pose at {t_s} s")

    def wait_matched(self, publisher: Any, timeout: float = 10.0) -> None:
        self.node.spin_until(
            lambda: publisher.get_subscription_count() > 0, timeout, f"{publisher.topic_name}"
        )

    def request_mode(self, mode: str) -> None:
        self.wait_matched(self.mode_pub)
        self.mode_pub.publish(String(data=mode))

    def send_cmd_vel(self, x: float, angular_z: float = 0.0, linear_y: float = 0.0,
                     stamp_ns: int = 0) -> None:
        """A stamped command (stamp 0: the planner's next answer)."""
        self.wait_matched(self.cmd_vel_pub)
        msg = TwistStamped()
        msg.header.stamp = stamp(stamp_ns)
        t = msg.twist
        t.linear.x, t.angular.z, t.linear.y = x, angular_z, linear_y
        self.cmd_vel_pub.publish(msg)

    def request_accelerated_step(self) -> Trigger.Response:
        self.node.spin_until(self.trigger.service_is_ready, 10.0, "the Trigger service")
        future = self.trigger.call_async(Trigger.Request())
        self.node.spin_until(future.done, 10.0, "the Trigger response")
        return future.result()

    def latest_gait(self, after_ns: int = -1) -> GaitState:
        """The newest /exoter_planner/gait_state, once one stamped after ``after_ns`` has
        arrived."""
        self.node.spin_until(
            lambda: self.gait and self.gait[-1][0] > after_ns, 10.0, "/exoter_planner/gait_state"
        )
        return self.gait[-1][1]


@pytest.fixture
def operator(ros_domain_id: int) -> Iterator[Operator]:
    with TestNode("planner_test_operator", ros_domain_id) as node:
        yield Operator(node)




def start_graph(
    start_node: Callable[..., NodeProcess],
    operator: Operator,
    sim_params: dict[str, ParamValue],
    planner_params: dict[str, ParamValue] | None = None,
) -> tuple[NodeProcess, NodeProcess]:
    """The sim first (it waits at t = 0 for a command), seen by the operator, then the planner:
    the operator then sees every tick from t = 0 on."""
    sim = start_node("exoter_sim_node", sim_params)
    operator.node.spin_until(lambda: 0 in operator.odom, 20.0, "the true pose at t = 0")
    planner = start_node("exoter_planner", planner_params or {})
    return sim, planner


def odom_x(operator: Operator, t_s: float) -> float:
    return operator.odom[int(round(t_s * 1e9))].pose.pose.position.x


def test_drive_then_walk_with_an_accelerated_step(start_node, operator: Operator) -> None:
    sim, planner = start_graph(start_node, operator, LOCKSTEP)
    operator.request_mode("normal_driving")
    operator.wait_sim_time(3.0)
    steady = (odom_x(operator, 3.0) - odom_x(operator, 1.5)) / 1.5
    assert steady == pytest.approx(0.08, rel=0.05), f"steady ND speed {steady:.4f} m/s"
    gait = operator.latest_gait(after_ns=2_900_000_000)
    assert (gait.active_mode, gait.in_step, gait.has_last_step) == (
        "normal_driving", False, False)

    refused = operator.request_accelerated_step()
    assert not refused.success and refused.message.startswith(f"{Refusal.NOT_WALKING}: ")

    operator.request_mode("wheel_walking")
    operator.node.spin_until(
        lambda: operator.active_modes[-1:] == ["wheel_walking"], 20.0, "active_mode walking"
    )

    def full_steps() -> dict[int, GaitState]:
        return {g.step.index: g for _, g in operator.gait
                if g.active_mode == "wheel_walking" and g.in_step and g.step.full}

    operator.node.spin_until(lambda: len(full_steps()) >= 3, 30.0, "three full steps")
    steps = full_steps()
    indices = sorted(steps)
    for a, b in zip(indices, indices[1:], strict=False):
        assert b == a + 1
        assert steps[a].step.bracing_side != steps[b].step.bracing_side, steps
    for g in steps.values():
        assert {g.step.bracing_side, g.step.stepping_side} == {"left", "right"}
    assert not any(g.in_step and g.step.accelerated for _, g in operator.gait)  # none yet

    accepted = operator.request_accelerated_step()
    assert accepted.success, accepted.message
    t_request = float(re.search(r"requested at t = ([0-9.]+) s", accepted.message).group(1))
    operator.node.spin_until(
        lambda: any(g.in_step and g.step.accelerated for _, g in operator.gait), 20.0,
        "an accelerated step",
    )
    t_acc, acc = next((t, g) for t, g in operator.gait if g.in_step and g.step.accelerated)
    assert t_request < acc.step.start_time_s <= t_acc * 1e-9  # a later step
    assert (acc.step.full, acc.step.accel_factor) == (True, 2.0)
    # After it: the completed step is reported as the last one, with its interval.
    operator.node.spin_until(
        lambda: any(g.has_last_step and g.last_step.accelerated for _, g in operator.gait),
        20.0, "the accelerated step completed",
    )
    last = next(g for _, g in operator.gait if g.has_last_step and g.last_step.accelerated)
    assert last.last_step.index == acc.step.index
    assert last.last_step.start_time_s < last.last_step.end_time_s

    # A late joiner of /exoter_planner/active_mode gets the current value (transient local).
    late: list[str] = []
    operator.node.node.create_subscription(
        String, "/exoter_planner/active_mode", lambda m: late.append(m.data), LATCHED
    )
    operator.node.spin_until(lambda: late, 10.0, "the latched active mode")
    assert late == ["wheel_walking"]
    assert planner.stop() == 0, planner.output()
    assert sim.stop() == 0, sim.output()


def test_bad_requests_are_rejected_and_the_node_keeps_running(
    start_node, operator: Operator
) -> None:
    sim, planner = start_graph(start_node, operator, LOCKSTEP)
    operator.request_mode("fly")
    planner.wait_for_output(
        r"rejected /locomotion_mode \[unknown_mode\]: unknown locomotion mode 'fly'.*; still "
        r"normal_driving", 10.0
    )
    for speed, log_line in (
        (-0.1, r"rejected /cmd_vel \[speed_out_of_range\]: body speed -0.1 m/s outside "
               r"\[0, 0.25\]"),
        (math.nan, r"rejected /cmd_vel \[bad_speed\]: body speed must be a finite number"),
        (5.0, r"rejected /cmd_vel \[speed_out_of_range\]: body speed 5.0 m/s outside"),
    ):
        operator.send_cmd_vel(speed)
        planner.wait_for_output(log_line + r".*; still 0.08 m/s", 10.0)
    operator.send_cmd_vel(0.05, angular_z=2.0)  # a yaw rate beyond the planner's limit
    planner.wait_for_output(
        r"rejected /cmd_vel \[yaw_rate_out_of_range\]: yaw rate 2.0 rad/s outside "
        r"\[-0.5, 0.5\].*; still 0.08 m/s", 10.0)
    operator.send_cmd_vel(0.05, angular_z=0.02, linear_y=0.1)  # accepted; sideways ignored
    planner.wait_for_output(r"only linear.x .* and angular.z .* are supported", 10.0)
    planner.wait_for_output(r"planned body speed 0.05 m/s \(was 0.08\)", 10.0)
    operator.send_cmd_vel(0.05, angular_z=0.02, linear_y=0.1)
    # The planner keeps planning: its body speed ramps to the new request and it turns at
    # the yaw rate asked (the heading hold's correction on top), mode unchanged.
    operator.node.spin_until(
        lambda: operator.gait and operator.gait[-1][1].body_speed_mps == 0.05, 20.0,
        "body speed 0.05 m/s",
    )
    assert operator.gait[-1][1].requested_mode == "normal_driving"
    # (the hold adds at most max_heading_correction_radps, 0.05, where the ground slips)
    assert 0.01 < operator.gait[-1][1].yaw_rate_radps <= 0.02 + 0.05 + 1e-9
    assert planner.output().count("only linear.x") == 1  # logged once
    assert planner.poll() is None and sim.poll() is None
    assert planner.stop() == 0, planner.output()


def _joint_state(t_ns: int, names: list[str], positions: list[float]) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp(t_ns)
    msg.name = names
    msg.position = positions
    return msg


def test_bad_joint_states_get_a_zero_command_with_their_stamp(
    start_node, operator: Operator
) -> None:
    """The planner alone on its domain: the test plays the simulation."""
    planner = start_node("exoter_planner", {})

    def answer(msg: JointState) -> JointState:
        """Publish ``msg`` (again, until matched) and return the command with its stamp."""
        t_ns = ns(msg.header.stamp)
        operator.wait_matched(operator.joint_states_pub)
        deadline = time.monotonic() + 10.0
        while time.monotonic() < deadline:
            operator.joint_states_pub.publish(msg)
            for _ in range(4):
                operator.node.spin_once(0.05)
                found = [c for c in operator.commands if ns(c.header.stamp) == t_ns]
                if found:
                    return found[0]
        raise AssertionError(f"no /joint_commands stamped {t_ns} ns")

    good = answer(_joint_state(1_000_000_000, ALL_JOINTS, [0.0] * len(ALL_JOINTS)))
    assert list(good.name) == ACTUATED and len(good.velocity) == len(ACTUATED)

    partial = [n for n in ALL_JOINTS if n != "fl_walking_joint"]
    zero = answer(_joint_state(1_020_000_000, partial, [0.0] * len(partial)))
    assert list(zero.name) == ACTUATED and list(zero.velocity) == [0.0] * len(ACTUATED)
    planner.wait_for_output(
        r"rejected /joint_states stamped 1020000000 ns \[joints_missing\]: joint states miss "
        r"joint\(s\) "
        r"\['fl_walking_joint'\]; commanding zero velocities", 5.0
    )
    nan = [math.nan if n == "mr_walking_joint" else 0.0 for n in ALL_JOINTS]
    zero = answer(_joint_state(1_040_000_000, ALL_JOINTS, nan))
    assert list(zero.velocity) == [0.0] * len(ACTUATED)
    short = answer(_joint_state(1_060_000_000, ALL_JOINTS, [0.0]))
    assert list(short.velocity) == [0.0] * len(ACTUATED)
    # Still planning: a valid state is answered by the planner again (rolling forward) ...
    valid = _joint_state(1_080_000_000, ALL_JOINTS, [0.0] * len(ALL_JOINTS))
    again = answer(valid)
    assert list(again.name) == ACTUATED and any(v > 0.0 for v in again.velocity)
    # ... a repeated state (as the lockstep sim republishes) gets the same answer ...
    operator.joint_states_pub.publish(valid)
    operator.node.spin_until(
        lambda: sum(ns(c.header.stamp) == 1_080_000_000 for c in operator.commands) >= 2, 10.0,
        "the answer to the repeated state",
    )
    twice = [c for c in operator.commands if ns(c.header.stamp) == 1_080_000_000]
    assert all(list(c.velocity) == list(again.velocity) for c in twice)
    # ... and a state from the past (a restarted sim) restarts the planner, from rest.
    restart = answer(_joint_state(0, ALL_JOINTS, [0.0] * len(ALL_JOINTS)))
    assert list(restart.velocity) == [0.0] * len(ACTUATED)
    planner.wait_for_output(r"went back in time .* restarting the planner", 5.0)
    assert planner.poll() is None
    assert planner.stop() == 0, planner.output()


def test_a_stamped_command_applies_at_its_tick_and_plain_twist_on_request(
    start_node, operator: Operator, ros_domain_id: int
) -> None:
    """A TwistStamped stamped t is applied at the answer to the state stamped t (queued till
    then), not when it arrives; with enable_stamped_cmd_vel false the planner takes a plain
    Twist (a user typing commands) and applies it when it arrives."""
    sim, planner = start_graph(start_node, operator, LOCKSTEP)
    # the gait states are volatile: wait until the operator hears them (its match may come
    # after the planner's first ticks), then a second ahead of what it heard
    operator.node.spin_until(lambda: operator.gait, 20.0, "a gait state (the match)")
    operator.wait_sim_time(1.0)
    at_ns = max(operator.sim_time_ns(), operator.gait[-1][0]) + 1_000_000_000
    operator.send_cmd_vel(0.05, stamp_ns=at_ns)
    operator.node.spin_until(lambda: operator.gait and operator.gait[-1][0] > at_ns + 40_000_000,
                             20.0, "the states after the stamped command")
    speeds = {t: g.body_speed_mps for t, g in operator.gait}
    before = [v for t, v in speeds.items() if t < at_ns]
    after = [v for t, v in speeds.items() if t >= at_ns]
    assert len(before) >= 10, (at_ns, sorted(speeds)[:3], len(speeds))
    assert all(v == pytest.approx(0.08) for v in before[-10:]), before[-10:]  # steady till then
    assert after[0] < 0.08  # the ramp down starts at the stamp's tick
    assert planner.stop() == 0 and sim.stop() == 0

    plain = start_node("exoter_planner", {"enable_stamped_cmd_vel": False})
    # a context of its own: one participant may not publish two types on one topic
    with TestNode("typist", ros_domain_id) as typist:
        pub = typist.node.create_publisher(Twist, "/cmd_vel", RELIABLE_10)
        typist.spin_until(lambda: pub.get_subscription_count() > 0, 10.0, "the planner")
        pub.publish(Twist())
        plain.wait_for_output(r"planned body speed 0.0 m/s \(was 0.08\)", 10.0)
    assert plain.stop() == 0, plain.output()


def test_with_wait_for_mode_command_the_next_state_waits_for_the_selectors_answer(
    start_node, operator: Operator
) -> None:
    """wait_for_mode_command: the planner alone, the test plays the simulation and the
    selector in lockstep. The first state is answered at once; the next one only once the
    selector's answer to the first is in, and that answer (a switch to wheel walking) is applied
    at it, as the in-process loop passes a tick's decisions on; a request for an accelerated
    step rides on the command too."""
    planner = start_node("exoter_planner", {"wait_for_mode_command": True,
                                            "heading_hold": False})
    n = operator.node.node
    command_pub = n.create_publisher(ModeCommand, "/exoter_mode_selector/command",
                                     LOCKSTEP_QOS)
    operator.wait_matched(command_pub)
    operator.wait_matched(operator.joint_states_pub)
    zeros = [0.0] * len(ALL_JOINTS)

    def answered(t_ns: int) -> bool:
        return any(ns(c.header.stamp) == t_ns for c in operator.commands)

    def command(t_ns: int, mode: str, switched: bool = False, step: bool = False) -> None:
        msg = ModeCommand(mode=mode, switched=switched, request_accelerated_step=step)
        msg.header.stamp = stamp(t_ns)
        command_pub.publish(msg)

    # Until the planner's answers and gait states reach the operator (its writers may match
    # the operator's volatile readers after the planner answered): new states, each after the
    # selector's answer to the one before, until one's gait state has arrived.
    t_ns, before = 500_000_000, None
    deadline = time.monotonic() + 20.0
    while t_ns not in dict(operator.gait):
        assert time.monotonic() < deadline, "no gait state reached the operator"
        if answered(t_ns):  # answered but its gait state lost: the next state
            before, t_ns = t_ns, t_ns + 20_000_000
        if before is not None:
            command(before, "normal_driving")
        operator.joint_states_pub.publish(_joint_state(t_ns, ALL_JOINTS, zeros))
        for _ in range(5):
            operator.node.spin_once(0.02)
    command(t_ns, "normal_driving")  # the selector's answer to it: the next state goes
    first, second, third = t_ns + 20_000_000, t_ns + 40_000_000, t_ns + 60_000_000
    operator.joint_states_pub.publish(_joint_state(first, ALL_JOINTS, zeros))
    operator.node.spin_until(lambda: answered(first), 10.0, "the answer to the first state")
    operator.joint_states_pub.publish(_joint_state(second, ALL_JOINTS, zeros))
    for _ in range(20):  # held: the selector has not answered the first state yet
        operator.node.spin_once(0.02)
    assert not answered(second)
    command(first, "wheel_walking", switched=True)
    operator.node.spin_until(lambda: answered(second), 10.0, "the answer to the second state")
    operator.node.spin_until(lambda: second in dict(operator.gait), 10.0, "its gait state")
    gait = dict(operator.gait)
    assert gait[first].requested_mode == "normal_driving"
    assert gait[second].requested_mode == "wheel_walking"  # applied at the next state
    command(second, "wheel_walking", step=True)
    operator.joint_states_pub.publish(_joint_state(third, ALL_JOINTS, zeros))
    operator.node.spin_until(lambda: answered(third), 10.0, "the answer to the third state")
    planner.wait_for_output(r"accelerated step requested by /exoter_mode_selector/command at "
                            rf"t = {second / 1e9:.3f} s", 10.0)
    assert "answered without" not in planner.output()  # no state went without its answer
    assert planner.stop() == 0, planner.output()


def test_with_sensor_qos_best_effort_a_drivers_publisher_is_answered(
    start_node, operator: Operator
) -> None:
    """sensor_qos best_effort: the planner takes /joint_states from a best-effort publisher
    (a driver's SensorDataQoS), which a reliable subscription would never match, and answers
    it."""
    from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

    planner = start_node("exoter_planner", {"sensor_qos": "best_effort"})
    pub = operator.node.node.create_publisher(JointState, "/joint_states", QoSProfile(
        history=HistoryPolicy.KEEP_LAST, depth=5, reliability=ReliabilityPolicy.BEST_EFFORT))
    operator.wait_matched(pub)

    def planners() -> list[Any]:  # its endpoint, once the node that owns it is known too
        return [i for i in operator.node.node.get_subscriptions_info_by_topic("/joint_states")
                if i.node_name == "exoter_planner"]

    (info,) = operator.node.spin_until(planners, 10.0, "the planner's subscription")
    assert info.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT
    msg = _joint_state(1_000_000_000, ALL_JOINTS, [0.0] * len(ALL_JOINTS))

    def answered() -> bool:
        pub.publish(msg)  # best effort: again until the answer comes
        operator.node.spin_once(0.05)
        return any(ns(c.header.stamp) == 1_000_000_000 for c in operator.commands)

    operator.node.spin_until(answered, 10.0, "the answer to a best-effort joint state")
    assert planner.stop() == 0, planner.output()


def test_a_bad_sensor_qos_exits_2_with_one_line(start_node) -> None:
    planner = start_node("exoter_planner", {"sensor_qos": "fast"})
    assert planner.wait(20.0) == 2, planner.output()
    planner.wait_for_output(r"error: parameter 'sensor_qos' = 'fast' is not one of "
                            r"\['reliable', 'best_effort'\]", 1.0)
    assert "Traceback" not in planner.output()


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({"planned_speed_mps": -0.1}, r"error: parameter 'planned_speed_mps' = -0.1 is outside"),
        ({"planned_speed_mps": 9.0}, r"error: parameter 'planned_speed_mps' = 9.0 is outside"),
        ({"initial_mode": "fly"}, r"error: parameter 'initial_mode' = 'fly' is not a locomotion"),
        ({"accelerated_step_every": -1}, r"error: parameter 'accelerated_step_every' = -1"),
        ({"accelerated_step_factor": 0.5}, r"error: parameter 'accelerated_step_factor' = 0.5"),
        ({"accelerated_step_every": "often"}, r"error: parameter 'accelerated_step_every'"),
        ({"config_dir": "/nonexistent"}, r"error: config folder not found: /nonexistent"),
    ],
    ids=["speed-negative", "speed-absurd", "mode", "every", "factor", "every-type", "config"],
)
def test_bad_parameter_exits_2_with_one_line(start_node, params, message) -> None:
    planner = start_node("exoter_planner", params)
    rc = planner.wait(20.0)
    out = planner.output()
    assert rc == 2, out
    planner.wait_for_output(message, 1.0)
    assert "Traceback" not in out


def test_dds_graph_and_in_process_run_agree(start_node, operator: Operator) -> None:
    """2 s of normal driving on terrain 2: same sim settings, same command timing (lockstep)."""
    duration, terrain = 2.0, 2
    # the ideal sensors: the planner reads the exact joint angles, as run_planned's does
    start_graph(start_node, operator, {**LOCKSTEP, "terrain": terrain, "seed": 0,
                                       "sensor_profile": "ideal"},
                {"heading_hold": False})  # run_planned's planner is given no heading
    operator.wait_sim_time(duration)
    settings = SimSettings(physics_rate_hz=500.0, seed=0)  # the sim node's, as parameterised
    run = run_planned(CONFIG, terrain, 0.0, "normal_driving", duration, settings)
    samples = run.samples
    assert samples.t[-1] == pytest.approx(duration)
    diffs = []
    for t, pos in zip(samples.t, samples.base_position, strict=True):
        p = operator.odom[int(round(t * 1e9))].pose.pose.position
        diffs.append(max(abs(p.x - pos[0]), abs(p.y - pos[1]), abs(p.z - pos[2])))
    assert odom_x(operator, duration) - samples.base_position[0, 0] > 0.1  # it did drive
    assert odom_x(operator, duration) == pytest.approx(samples.base_position[-1, 0], abs=1e-9)
    assert max(diffs) < 1e-9, f"largest pose difference {max(diffs):.3e} m"


def test_a_bad_executor_choice_exits_2_with_one_line(start_node) -> None:
    planner = start_node("exoter_planner", {}, extra_env={"EXOTER_EXECUTOR": "multi"})
    rc = planner.wait(20.0)
    out = planner.output()
    assert rc == 2, out
    planner.wait_for_output(r"error: EXOTER_EXECUTOR='multi': expected 'events' or 'single'",
                            1.0)
    assert "Traceback" not in out
