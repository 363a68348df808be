"""exoter_state_publisher: the rover's links on /tf from the description and /joint_states, as
robot_state_publisher gives them (a small equivalent where that package is not installed; the
rclpy shell around :mod:`exoter_core.urdf_kinematics`).

Subscribes (relative names; the root namespace shown):
  /joint_states  sensor_msgs/JointState  the encoders (RELIABLE, depth 100, as the simulation
                                         publishes them)
Publishes:
  /tf            tf2_msgs/TFMessage      per /joint_states: every moving joint's parent ->
                                         child transform at that stamp (the mimic joints of the
                                         description from their source joints); RELIABLE,
                                         depth 100
  /tf_static     tf2_msgs/TFMessage      the fixed joints, once (latched), if there are any

Parameters (read once at start-up), as robot_state_publisher names them:
``robot_description`` (the URDF text; '' = the rover's description built from ``config_dir``'s
rover.yaml, the one the simulation publishes on /robot_description), ``frame_prefix`` (before
every frame name; ''), ``config_dir``. A joint state that names none of the URDF's joints is
logged once and skipped; a URDF that cannot be read ends the node with one line (exit 2).
odom -> base_link is not this node's: the localization filter publishes it (REP-105).
"""

from __future__ import annotations

import sys

from rclpy.node import Node
from sensor_msgs.msg import JointState

from exoter_core.config import ConfigError, config_folder, load_rover_config
from exoter_core.rover_model import build_urdf
from exoter_core.urdf_kinematics import (
    UrdfError,
    fixed_transforms,
    moving_transforms,
    parse_joints,
)
from exoter_ros_common import topics
from exoter_ros_common.conversions.transforms import joint_transforms_msg
from exoter_ros_common.diagnostics import OK, WARN, DiagnosticsPublisher, Health
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.node_main import NodeEntry, run_nodes
from exoter_ros_common.parameters import STRING, declare
from exoter_ros_common.qos import LATCHED_QOS, TF_QOS, reliable, sensor_qos
from tf2_msgs.msg import TFMessage

NODE_NAME = topics.STATE_PUBLISHER_NODE
STATE_QOS = reliable(100)  # as the simulation publishes /joint_states


class StatePublisherNode(Node):
    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        description = declare(self, "robot_description", "", STRING,
                              "the URDF text; '' = the rover's description from config_dir")
        self.frame_prefix = declare(self, "frame_prefix", "", STRING,
                                    "prefix of every frame name")
        config_dir = declare(self, "config_dir", "", STRING,
                             "project config folder (rover.yaml); '' = the default")
        if not description:
            rover = load_rover_config(config_folder(config_dir) / "rover.yaml")
            description = build_urdf(rover, description=True)
        try:
            self.joints = parse_joints(description)
        except UrdfError as exc:
            raise ConfigError(f"parameter 'robot_description': {exc}") from None
        self._names = {j.name for j in self.joints}
        self._warned = False
        self._states = 0  # joint states turned into transforms
        self._skipped = 0
        self.diagnostics = DiagnosticsPublisher(self, "state publisher", self._health)
        self._pub = self.create_publisher(TFMessage, topics.TF, TF_QOS)
        fixed = fixed_transforms(self.joints)
        if fixed:
            static = self.create_publisher(TFMessage, topics.TF_STATIC, LATCHED_QOS)
            static.publish(joint_transforms_msg(self.get_clock().now().to_msg(), fixed,
                                                self.frame_prefix))
        MatchLog(self).watch(self.create_subscription(
            JointState, topics.JOINT_STATES, self._on_joint_states,
            sensor_qos(self, STATE_QOS.depth)))
        moving = sum(1 for j in self.joints if j.kind != "fixed")
        self.get_logger().info(
            f"{len(self.joints)} joints ({moving} moving, {len(fixed)} fixed); publishing "
            f"{self.resolve_topic_name(topics.TF)} per "
            f"{self.resolve_topic_name(topics.JOINT_STATES)}")

    def _on_joint_states(self, msg: JointState) -> None:
        if len(msg.position) != len(msg.name):
            self.get_logger().warning(
                f"joint state with {len(msg.name)} names and {len(msg.position)} positions: "
                "skipped", throttle_duration_sec=5.0)
            self._skipped += 1
            return
        positions = dict(zip(msg.name, msg.position, strict=True))
        if not self._names & positions.keys():
            if not self._warned:
                self._warned = True
                self.get_logger().warning("a joint state names none of the description's "
                                          "joints: skipped (logged once)")
            self._skipped += 1
            return
        transforms = moving_transforms(self.joints, positions)
        if transforms:
            self._pub.publish(joint_transforms_msg(msg.header.stamp, transforms,
                                                   self.frame_prefix))
            self._states += 1

    def _health(self) -> Health:
        values = {"joints": len(self.joints), "joint_states": self._states,
                  "skipped": self._skipped}
        if self._skipped:
            return Health(WARN, f"{self._skipped} joint state(s) skipped", values)
        return Health(OK, f"{self._states} joint state(s) on tf", values)


# how a process runs this node, alone (main) or beside others (exoter_node_container)
ENTRY = NodeEntry(NODE_NAME, StatePublisherNode)


def main(args: list[str] | None = None) -> int:
    """Run until SIGINT or SIGTERM; 0 on a normal stop, 2 on a bad parameter."""
    # the events executor unless EXOTER_EXECUTOR=single (exoter_ros_common.executors)
    return run_nodes([ENTRY], args)


if __name__ == "__main__":
    sys.exit(main())
