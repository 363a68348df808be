"""exoter_sim_node over DDS: started as `ros2 run` would, driven by a test-side node."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator

import pytest
from builtin_interfaces.msg import Time
from nav_msgs.msg import Odometry
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from ros_helpers import NodeProcess, TestNode
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState

from exoter_msgs.msg import MotorCurrents

pytestmark = [pytest.mark.graph, pytest.mark.timeout(60)]

LEGS = ("fl", "fr", "ml", "mr", "rl", "rr")
WHEELS = [f"{leg}_wheel_joint" for leg in LEGS]
RELIABLE_10 = QoSProfile(
    history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE
)
CLOCK_QOS = QoSProfile(
    history=HistoryPolicy.KEEP_LAST, depth=1, reliability=ReliabilityPolicy.BEST_EFFORT
)
PERIOD_NS = 20_000_000  # publish_rate_hz 50


def ns(stamp: Time) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class SimClient:
    """Test side of the graph: records every topic of the sim and sends /joint_commands."""

    def __init__(self, node: TestNode) -> None:
        self.node = node
        self.joint_states: list[JointState] = []
        self.odom: dict[int, Odometry] = {}  # ground truth, by stamp
        self.vo: list[tuple[int, Odometry]] = []  # (newest /joint_states stamp then, update)
        self.imu: list[Imu] = []
        self.currents: list[MotorCurrents] = []
        self.true_currents: list[MotorCurrents] = []
        self.clock: list[Clock] = []
        n = node.node
        n.create_subscription(JointState, "/joint_states", self.joint_states.append, RELIABLE_10)
        n.create_subscription(Odometry, "/ground_truth/odom", self._on_odom, RELIABLE_10)
        n.create_subscription(Odometry, "/visual_odometry", self._on_vo, RELIABLE_10)
        n.create_subscription(Imu, "/imu", self.imu.append, RELIABLE_10)
        n.create_subscription(MotorCurrents, "/motor_currents", self.currents.append,
                              RELIABLE_10)
        n.create_subscription(MotorCurrents, "/ground_truth/motor_currents",
                              self.true_currents.append, RELIABLE_10)
        n.create_subscription(Clock, "/clock", self.clock.append, CLOCK_QOS)
        self.commands = n.create_publisher(JointState, "/joint_commands", RELIABLE_10)

    def _on_odom(self, msg: Odometry) -> None:
        self.odom[ns(msg.header.stamp)] = msg

    def _on_vo(self, msg: Odometry) -> None:
        self.vo.append((self.latest_t_ns() or 0, msg))

    def vo_by_capture(self) -> dict[int, Odometry]:
        return {ns(m.header.stamp): m for _, m in self.vo}

    def latest_t_ns(self) -> int | None:
        return ns(self.joint_states[-1].header.stamp) if self.joint_states else None

    def send(self, t_ns: int, names: list[str], velocities: list[float]) -> None:
        msg = JointState()
        msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
        msg.name = names
        msg.velocity = velocities
        self.commands.publish(msg)

    def wait_for_state_after(self, t_ns: int, timeout: float = 10.0) -> int:
        """Spin until a /joint_states newer than ``t_ns`` arrives; its stamp."""
        return self.node.spin_until(
            lambda: (t := self.latest_t_ns()) is not None and t > t_ns and t,
            timeout,
            f"/joint_states after {t_ns} ns",
        )


@pytest.fixture
def start_sim(start_node: Callable[..., NodeProcess]) -> Callable[..., NodeProcess]:
    return lambda params: start_node("exoter_sim_node", params)


@pytest.fixture
def client(ros_domain_id: int) -> Iterator[SimClient]:
    with TestNode("sim_node_test_client", ros_domain_id) as node:
        yield SimClient(node)


LOCKSTEP = {"lockstep": True, "real_time_factor": 0.0, "terrain": 1}


def _drive(client: SimClient, until_ns: int) -> list[int]:
    """Lockstep: answer each state at t with a wheel command stamped t, until ``until_ns``;
    the stamps of the states."""
    wheel_speed = 0.08 / 0.07  # rad/s: 0.08 m/s body speed on r = 0.07 m wheels
    stamps = [0]
    while stamps[-1] < until_ns:
        client.send(stamps[-1], WHEELS, [wheel_speed] * len(WHEELS))
        stamps.append(client.wait_for_state_after(stamps[-1]))
    return stamps


def test_topics_frames_and_lockstep_drive(start_sim, client: SimClient) -> None:
    """The default (realistic) sensors: encoders, a raw IMU without orientation, sensed
    currents, VO at 1 Hz delivered 0.3 s after its capture; the ground truth apart."""
    sim = start_sim(LOCKSTEP)
    client.node.spin_until(
        lambda: (client.joint_states and client.odom and client.imu and client.clock
                 and client.currents and client.true_currents),
        20.0,
        "the first state on every topic",
    )
    first = client.joint_states[0]
    assert ns(first.header.stamp) == 0
    names = list(first.name)
    assert set(WHEELS) <= set(names)
    assert {f"{leg}_walking_joint" for leg in LEGS} <= set(names)
    assert len(names) == len(set(names)) == len(first.position) == len(first.velocity)
    assert len(first.effort) == len(names)
    odom = client.odom[0]
    assert (odom.header.frame_id, odom.child_frame_id) == ("odom", "base_link")
    imu = client.imu[0]
    assert imu.header.frame_id == "base_link"
    assert imu.orientation_covariance[0] == -1.0  # a raw IMU: no orientation
    assert imu.linear_acceleration_covariance[0] > 0.0 and imu.angular_velocity_covariance[0] > 0
    assert math.isclose(imu.linear_acceleration.z, 9.8, rel_tol=0.2)  # at rest: +g specific force
    assert not client.vo  # the first capture (t = 0) is delivered 0.3 s later

    # Lockstep: ~3.5 s of sim time.
    stamps = _drive(client, 3_500_000_000)
    assert all(b - a == PERIOD_NS for a, b in zip(stamps, stamps[1:], strict=False)), stamps
    client.node.spin_until(lambda: stamps[-1] in client.odom, 5.0, "the last ground truth")
    assert ns(client.clock[-1].clock) > 0
    # VO: captured on the whole seconds (1 Hz; one capture may fail), stamped with the
    # capture, published with the state 0.3 s later; its covariance grows with the distance
    captures = sorted(client.vo_by_capture())
    assert set(captures) <= {0, 1_000_000_000, 2_000_000_000, 3_000_000_000}
    assert len(captures) >= 3
    for heard, msg in client.vo:  # published right after the joint states of its delivery
        delivered = ns(msg.header.stamp) + 300_000_000  # (topics apart: allow one tick)
        assert delivered - PERIOD_NS <= heard <= delivered, (heard, msg.header.stamp)
    vo0 = client.vo[0][1]
    assert ns(vo0.header.stamp) == 0 and vo0.pose.covariance[0] == 0.0  # VO starts at truth
    assert (vo0.header.frame_id, vo0.child_frame_id) == ("odom", "base_link")
    last_vo = client.vo_by_capture()[captures[-1]]
    assert last_vo.pose.covariance[0] > 0.0 and last_vo.pose.covariance[14] == 1e6  # z
    truth = client.odom[captures[-1]].pose.pose.position
    assert abs(last_vo.pose.pose.position.x - truth.x) < 0.05  # close, not exact
    # the sensed currents and the true ones are both there, by drive
    assert list(client.currents[-1].name) == list(client.true_currents[-1].name)
    assert client.true_currents[-1].total_charge_as > 0.0

    end = client.odom[stamps[-1]]
    x, y = end.pose.pose.position.x, end.pose.pose.position.y
    x0 = client.odom[0].pose.pose.position.x
    # 0.08 m/s commanded on hard ground (terrain 1, ~no slip): ~0.15 m in 2 s incl. spin-up.
    assert x - x0 > 0.1, f"no forward motion: x {x0:.4f} -> {x:.4f} m"
    assert abs(y) < 0.05 * (x - x0) + 0.01
    assert end.twist.twist.linear.x > 0.05  # expressed in base_link: forward
    # The sim only moved on our ticks: nothing beyond the last one.
    assert max(ns(m.header.stamp) for m in client.joint_states) == stamps[-1]
    assert sim.stop() == 0, sim.output()


def test_ideal_sensors_give_the_exact_signals(start_sim, client: SimClient) -> None:
    """sensor_profile ideal: a VO update every tick at the true pose, stamped with the tick,
    an IMU with orientation, the sensed currents the true ones."""
    sim = start_sim({**LOCKSTEP, "sensor_profile": "ideal"})
    client.node.spin_until(lambda: client.joint_states and client.odom, 20.0, "the first state")
    stamps = _drive(client, 200_000_000)
    client.node.spin_until(
        lambda: (stamps[-1] in client.odom and stamps[-1] in client.vo_by_capture()
                 and len(client.true_currents) >= len(stamps)), 5.0, "the last tick")
    vo = client.vo_by_capture()
    assert sorted(vo) == stamps
    for t in stamps:
        a, b = vo[t].pose.pose.position, client.odom[t].pose.pose.position
        assert (a.x, a.y, a.z) == (b.x, b.y, b.z)
    assert client.imu[-1].orientation_covariance[0] > 0.0
    sensed = {ns(m.header.stamp): list(m.current_a) for m in client.currents}
    true = {ns(m.header.stamp): list(m.current_a) for m in client.true_currents}
    assert sensed == true
    assert sim.stop() == 0, sim.output()


def test_bad_commands_are_rejected_and_node_keeps_running(start_sim, client: SimClient) -> None:
    sim = start_sim(LOCKSTEP)
    client.node.spin_until(lambda: client.joint_states, 20.0, "the first /joint_states")
    bad = [
        (["no_such_joint"], [1.0], r"rejected /joint_commands: unknown joint 'no_such_joint'"),
        (["fl_wheel_joint"], [math.nan], r"rejected /joint_commands: non-finite velocity nan"),
        (WHEELS, [1.0], r"rejected /joint_commands: 6 joint names but 1 velocities"),
        (["left_bogie_joint"], [1.0], r"rejected /joint_commands: joint 'left_bogie_joint' is"),
    ]
    for names, velocities, log_line in bad:
        client.send(0, names, velocities)
        sim.wait_for_output(log_line, 10.0)
    # Rejected commands are not a lockstep tick: still at t = 0 (republished while waiting).
    client.node.spin_until(lambda: len(client.joint_states) >= 2, 5.0, "a republished state")
    assert client.latest_t_ns() == 0
    assert sim.poll() is None
    client.send(0, WHEELS, [0.5] * len(WHEELS))
    assert client.wait_for_state_after(0) == PERIOD_NS
    assert sim.stop() == 0, sim.output()


@pytest.mark.parametrize(
    ("params", "message"),
    [
        ({"terrain": 99}, r"error: unknown terrain id 99"),
        ({"slope_deg": 45.0}, r"error: parameter 'slope_deg' = 45.0 is outside"),
        ({"terrain": "rocky"}, r"error: parameter 'terrain'"),
        ({"publish_rate_hz": 30.0}, r"error: physics_rate_hz \(500.0\) must be a whole multiple"),
        ({"config_dir": "/nonexistent"}, r"error: config folder not found: /nonexistent"),
        ({"sensor_profile": "perfect"}, r"error: .*sensors.yaml.*perfect"),
        ({"sensor_faults_file": "/nonexistent/faults.yaml"}, r"error: .*faults.yaml"),
        ({"marker_rate_hz": 100.0}, r"error: marker_rate_hz \(100.0\) must be at most "
                                    r"publish_rate_hz \(50.0\)"),
        ({"marker_rate_hz": 20.0}, r"error: marker_rate_hz \(20.0\) must divide "
                                   r"publish_rate_hz \(50.0\) a whole number of times"),
    ],
    ids=["unknown-terrain", "slope-out-of-range", "terrain-not-int", "rates", "config-dir",
         "sensor-profile", "faults-file", "marker-rate", "marker-rate-divisor"],
)
def test_bad_parameter_exits_nonzero_with_one_line(start_sim, params, message) -> None:
    sim = start_sim(params)
    rc = sim.wait(20.0)
    out = sim.output()
    assert rc != 0, out
    sim.wait_for_output(message, 1.0)
    assert "Traceback" not in out


def test_free_running_follows_real_time_factor(start_sim, client: SimClient) -> None:
    import time

    start_sim({"lockstep": False, "real_time_factor": 2.0})
    client.node.spin_until(lambda: len(client.clock) > 5, 20.0, "/clock")
    t0_sim, t0_wall = ns(client.clock[-1].clock) * 1e-9, time.monotonic()
    client.node.spin_until(lambda: time.monotonic() - t0_wall > 2.0, 5.0)
    rate = (ns(client.clock[-1].clock) * 1e-9 - t0_sim) / (time.monotonic() - t0_wall)
    assert 1.5 < rate < 2.5, f"sim ran {rate:.2f}x wall time, asked 2x"


def test_physics_blowup_is_logged_and_exits_nonzero(
    monkeypatch: pytest.MonkeyPatch, capfd: pytest.CaptureFixture[str]
) -> None:
    """In-process (the console script's main), with the core's blow-up forced on the first step."""
    from exoter_core.world.sim import ExoterSim, SimulationDiverged
    from exoter_sim_node import sim_node

    def blow_up(self: ExoterSim, duration_s: float) -> None:
        raise SimulationDiverged("body speed 9.99 m/s > 5.0 m/s at t = 0.020 s (physics blow-up)")

    monkeypatch.setattr(ExoterSim, "advance", blow_up)
    rc = sim_node.main(["exoter_sim_node", "--ros-args", "-p", "real_time_factor:=0.0"])
    err = capfd.readouterr().err
    assert rc == 1
    assert "physics diverged: body speed 9.99 m/s" in err
    assert "Traceback" not in err


def test_viewer_topics_latched_description_and_course_markers_at_the_rate(
        start_sim, client: SimClient, ros_domain_id: int) -> None:
    """/robot_description and the course markers are latched: a subscriber that joins after
    the sim has run gets them; the rover markers come every 5th tick (10 Hz of 50), at the
    simulated poses; ground_truth/slip every tick."""
    from rclpy.qos import DurabilityPolicy
    from std_msgs.msg import String
    from visualization_msgs.msg import MarkerArray

    from exoter_msgs.msg import SlipTruth

    start_sim({**LOCKSTEP, "terrain": 4, "slope_deg": 3.0})
    rover: list[MarkerArray] = []
    truth: list[SlipTruth] = []
    n = client.node.node
    n.create_subscription(MarkerArray, "/ground_truth/rover_markers", rover.append, RELIABLE_10)
    n.create_subscription(SlipTruth, "/ground_truth/slip", truth.append, RELIABLE_10)
    client.node.spin_until(lambda: client.joint_states and rover and truth, 20.0,
                           "the first state, rover markers and true slip")
    _drive(client, 30 * PERIOD_NS)
    client.node.spin_until(
        lambda: ns(truth[-1].header.stamp) >= 30 * PERIOD_NS
        and ns(rover[-1].markers[0].header.stamp) >= 30 * PERIOD_NS,
        10.0, "the true slip and the rover markers of the last tick")
    stamps = sorted({ns(m.markers[0].header.stamp) for m in rover})
    assert stamps == [k * 5 * PERIOD_NS for k in range(7)]  # 0, 0.1, ... 0.6 s
    last = next(m for m in rover if ns(m.markers[0].header.stamp) == stamps[-1])
    chassis = last.markers[0]
    pose = client.odom[stamps[-1]].pose.pose.position
    assert chassis.header.frame_id == "odom" and chassis.type == chassis.CUBE
    assert (chassis.pose.position.x, chassis.pose.position.y, chassis.pose.position.z) == \
        pytest.approx((pose.x, pose.y, pose.z), abs=1e-9)
    # the chassis, 3 bogies, and per leg the leg, the steering link and the wheel
    assert len(last.markers) == len({m.id for m in last.markers}) == 1 + 3 + 6 * 3
    assert {ns(t.header.stamp) for t in truth} >= {k * PERIOD_NS for k in range(31)}
    assert {(t.terrain_id, t.slope_deg) for t in truth} == {(4, 3.0)}

    latched = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1,
                         reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL)
    with TestNode("late_viewer", ros_domain_id) as late:
        description: list[String] = []
        course: list[MarkerArray] = []
        late.node.create_subscription(String, "/robot_description", description.append, latched)
        late.node.create_subscription(MarkerArray, "/ground_truth/course_markers", course.append,
                                      latched)
        late.spin_until(lambda: description and course, 20.0, "the latched description and "
                        "course markers")
    assert description[0].data.startswith("<?xml") and "fl_rcm_joint" in description[0].data
    slab = course[0].markers[0]
    assert slab.ns == "terrain" and slab.type == slab.CUBE and slab.header.frame_id == "odom"
    # the ground rises at 3 deg: the slab is pitched by -3 deg about y (REP-103)
    assert 2.0 * math.asin(slab.pose.orientation.y) == pytest.approx(-math.radians(3.0))
