"""Two rovers in one ROS domain: a sim + planner pair under /rover1 and one under /rover2,
each with its /clock remapped into its namespace (as multi-robot set-ups do). Every topic
name of the nodes is relative, so the namespace moves the whole rover: no crosstalk, and
one recorder in the root namespace records both."""

from __future__ import annotations

from pathlib import Path

import pytest
from nav_msgs.msg import Odometry
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from ros_helpers import TestNode, start_ros2_run

from exoter_bag.info import TIME_SOURCE_KEY
from exoter_bag.storage.reader import open_bag
from exoter_bringup.recorder_process import matched_topics, start_recorder, wait_matched
from exoter_ros_common import topics
from exoter_ros_common.graph_client import GraphClient

pytestmark = [pytest.mark.graph, pytest.mark.timeout(180)]

# what rmw reports as an endpoint's node namespace before it has discovered that node
UNKNOWN_NAMESPACE = "_NODE_NAMESPACE_UNKNOWN_"
ROVERS = {"rover1": 1, "rover2": 6}  # namespace -> terrain (firm ground vs loose sand)
SIM_S = 3.0
MATCH_MARGIN_S = 2.0  # simulated time both sims run after the recorders match the planners
READER_QOS = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=1000,
                        reliability=ReliabilityPolicy.RELIABLE)
ROVER_TOPICS = (topics.CLOCK, topics.JOINT_STATES, topics.IMU, topics.MOTOR_CURRENTS,
                topics.VISUAL_ODOMETRY, topics.GROUND_TRUTH_ODOM,
                topics.GROUND_TRUTH_MOTOR_CURRENTS, topics.JOINT_COMMANDS,
                topics.PLANNER_GAIT_STATE, topics.PLANNER_ACTIVE_MODE)
PLANNER_TOPICS = (topics.JOINT_COMMANDS, topics.PLANNER_GAIT_STATE)  # published every tick


def names_in(namespace: str) -> list[str]:
    """The absolute names of a rover's topics (its /clock remapped into its namespace)."""
    return [topics.absolute(t.lstrip("/"), namespace) for t in ROVER_TOPICS]


def test_the_namespace_remap_rules() -> None:
    assert topics.namespace_remaps("") == {}
    assert topics.namespace_remaps("/rover1") == {"__ns": "/rover1", "/clock": "/rover1/clock"}
    assert topics.absolute(topics.PLANNER_GAIT_STATE, "rover1") == (
        "/rover1/exoter_planner/gait_state")
    assert topics.absolute(topics.CLOCK, "rover1") == "/clock"


@pytest.mark.parametrize(("owner", "name", "as_others_see_it"), [
    (topics.PLANNER_NODE, topics.ACTIVE_MODE, topics.PLANNER_ACTIVE_MODE),
    (topics.PLANNER_NODE, topics.GAIT_STATE, topics.PLANNER_GAIT_STATE),
    (topics.PLANNER_NODE, topics.REQUEST_ACCELERATED_STEP,
     topics.PLANNER_REQUEST_ACCELERATED_STEP),
    (topics.SLIP_ESTIMATOR_NODE, topics.ESTIMATE, topics.SLIP_ESTIMATE),
    (topics.SLIP_ESTIMATOR_NODE, topics.LAST_VALID, topics.SLIP_LAST_VALID),
    (topics.MODE_SELECTOR_NODE, topics.DECISION, topics.MODE_DECISION),
])
def test_private_names_resolve_as_the_others_use_them(
        ros_domain_id: int, owner: str, name: str, as_others_see_it: str) -> None:
    with GraphClient(owner, ros_domain_id, namespace="/rover1") as own, \
            GraphClient("someone_else", ros_domain_id, namespace="/rover1") as other:
        resolved = own.node.resolve_topic_name(topics.private(name))
        assert resolved == other.node.resolve_topic_name(as_others_see_it)
        assert resolved == topics.absolute(as_others_see_it, "/rover1")


def test_two_rovers_share_a_domain(start_node, ros_domain_id: int, tmp_path: Path) -> None:
    bag_dir = tmp_path / "bag"
    recorder = start_recorder(bag_dir, ros_domain_id, tmp_path / "recorder.log",
                              time_source="wall")
    # rover1's own recorder, in its namespace: its topics only, on its clock (sim time)
    rover1_bag = tmp_path / "rover1_bag"
    rover1_recorder = start_ros2_run(
        "exoter_bag", "exoter_recorder", {"bag_dir": str(rover1_bag)}, ros_domain_id,
        tmp_path / "rover1_recorder.log", remaps=topics.namespace_remaps("rover1"))
    sims = {}
    try:
        with TestNode("two_rover_observer", ros_domain_id) as observer:
            odom: dict[str, list[Odometry]] = {ns: [] for ns in ROVERS}
            for ns in ROVERS:
                observer.node.create_subscription(
                    Odometry, f"/{ns}/ground_truth/odom", odom[ns].append, READER_QOS)
            for ns, terrain in ROVERS.items():
                sims[ns] = start_node("exoter_sim_node", {
                    "terrain": terrain, "lockstep": True, "real_time_factor": 0.0},
                    remaps=topics.namespace_remaps(ns))
            # Each sim holds t = 0 until its own planner answers: the recorder hears both
            # from the start.
            wait_matched(recorder, [f"/{ns}/joint_states" for ns in ROVERS]
                         + [f"/{ns}/clock" for ns in ROVERS])
            wait_matched(rover1_recorder, ["/rover1/joint_states", "/rover1/clock"])
            # this observer hears each sim's held state at t = 0 (it republishes while it waits)
            observer.spin_until(lambda: all(odom[ns] for ns in ROVERS), 60.0,
                                "both sims' ground truth at t = 0")
            assert all(odom[ns][0].header.stamp.sec == 0 and odom[ns][0].header.stamp.nanosec
                       == 0 for ns in ROVERS)
            for ns in ROVERS:
                start_node("exoter_planner", {"use_sim_time": True},
                           remaps=topics.namespace_remaps(ns))

            def stamp(m: Odometry) -> int:
                return m.header.stamp.sec * 1_000_000_000 + m.header.stamp.nanosec

            # The planners' topics are recorded from the moment the recorders match them,
            # which in lockstep can be after SIM_S of simulated time on a loaded machine.
            # The observer spins (its odometry stays current) until both recorders have
            # matched the planners; then both sims run MATCH_MARGIN_S more, so that the
            # planners' writers, which discover the recorders on their own, match them too.
            wanted = {rec: {topics.absolute(t.lstrip("/"), ns) for t in PLANNER_TOPICS
                            for ns in namespaces}
                      for rec, namespaces in ((recorder, ROVERS), (rover1_recorder, ["rover1"]))}

            def recorders_alive() -> None:
                for rec in wanted:
                    assert rec.poll() is None, f"a recorder exited:\n{rec.output()}"

            observer.spin_until(
                lambda: all(w <= matched_topics(rec) for rec, w in wanted.items()), 60.0,
                "the recorders matched with both planners", check=recorders_alive)
            matched_ns = max((stamp(odom[ns][-1]) for ns in ROVERS if odom[ns]), default=0)
            end_ns = max(int(SIM_S * 1e9), matched_ns + int(MATCH_MARGIN_S * 1e9))
            observer.spin_until(
                lambda: all(odom[ns] and stamp(odom[ns][-1]) >= end_ns for ns in ROVERS),
                120.0, f"both rovers at {end_ns / 1e9:.2f} s of their own simulated time")
            n = observer.node
            # this observer's own view of the graph fills in as it discovers each endpoint
            # (discovery is not symmetric: the recorders matching the planners does not mean
            # it has seen their publishers yet), and an endpoint can be known before the node
            # that owns it (rmw then names its namespace _NODE_NAMESPACE_UNKNOWN_): wait until
            # it sees a publisher on every topic and knows the node of every endpoint
            def graph_known() -> bool:
                names = [name for ns in ROVERS for name in names_in(ns)]
                if not all(n.get_publishers_info_by_topic(name) for name in names):
                    return False
                return all(i.node_namespace != UNKNOWN_NAMESPACE for name in names
                           for i in (*n.get_publishers_info_by_topic(name),
                                     *n.get_subscriptions_info_by_topic(name)))

            observer.spin_until(graph_known, 30.0,
                                "this observer knowing the publishers and readers of each "
                                "rover's topics")
            for ns in ROVERS:
                for name in names_in(ns):
                    pubs = n.get_publishers_info_by_topic(name)
                    assert [p.node_namespace for p in pubs] == [f"/{ns}"], (
                        f"{name}: one publisher, the rover's own")
                    # its readers: the rover's own nodes, and the recorder and this observer
                    # in the root namespace
                    readers = {s.node_namespace for s in n.get_subscriptions_info_by_topic(name)}
                    assert readers <= {f"/{ns}", "/"}, (name, readers)
            # nothing in the root namespace but the recorder and this observer
            assert n.count_publishers("/clock") == 0
            assert n.count_publishers("/joint_states") == 0
            assert n.count_publishers("/joint_commands") == 0
            # Each sim ran its own ground: firm terrain 1 goes farther than loose terrain 6.
            x = {ns: odom[ns][-1].pose.pose.position.x - odom[ns][0].pose.pose.position.x
                 for ns in ROVERS}
            assert x["rover1"] > x["rover2"] > 0.0, x
    finally:
        for proc in sims.values():
            proc.stop()
        assert recorder.stop() == 0, recorder.output()
        assert rover1_recorder.stop() == 0, rover1_recorder.output()
    with open_bag(rover1_bag) as bag:
        own = set(bag.topic_names())
        assert (bag.metadata.custom_data or {}).get(TIME_SOURCE_KEY) == "sim"
    assert set(names_in("rover1")) <= own and all(t.startswith("/rover1/") for t in own), own
    with open_bag(bag_dir) as bag:
        recorded = set(bag.topic_names())
        counts = {t.name: t.message_count for t in bag.metadata.topics}
    for ns in ROVERS:
        for name in names_in(ns):
            assert name in recorded, f"{name} not recorded: {sorted(recorded)}"
            assert counts[name] > 0, name
