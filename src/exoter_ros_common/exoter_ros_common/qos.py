"""The QoS profiles the nodes choose on purpose (see the topic table in README.md)."""

from __future__ import annotations

from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from exoter_core.config import ConfigError


def reliable(depth: int) -> QoSProfile:
    """RELIABLE, KEEP_LAST ``depth``, VOLATILE: state, commands, estimates (lockstep must not
    lose a tick)."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE)


# /tf: RELIABLE, KEEP_LAST 100, VOLATILE, as tf2_ros' TransformBroadcaster (every publisher of
# the graph's transforms: the localization filter, the state publisher)
TF_QOS = reliable(100)

def latched(depth: int) -> QoSProfile:
    """RELIABLE, TRANSIENT_LOCAL, KEEP_LAST ``depth``: a late joiner gets the last ``depth``
    messages (a reader asking for volatile matches it too, without them)."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


# depth 1: latched state (a mode, the last valid estimate) that a late joiner must get
LATCHED_QOS = latched(1)

# RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 100: the per-tick links of the onboard lockstep (the
# estimator's ticks to the mode selector, its commands to the planner). Each side writes its
# next message only once the reader answered the last, so a reader in the loop loses none;
# transient local gives a reader that matched late the ticks it missed (the first ones are
# written while the graph is still matching).
LOCKSTEP_QOS = latched(100)


# How an onboard node takes the sensors' topics (/joint_states, /imu, /visual_odometry):
# "reliable" (the simulation's offer; lockstep must not lose a tick) or "best_effort" (a real
# driver's SensorDataQoS: a best-effort subscription matches a reliable publisher as well as a
# best-effort one, so the node runs on either)
SENSOR_QOS_PARAMETER = "sensor_qos"
RELIABLE, BEST_EFFORT = "reliable", "best_effort"
SENSOR_QOS_CHOICES = (RELIABLE, BEST_EFFORT)


def sensor_qos(node: Node, depth: int) -> QoSProfile:
    """The QoS of ``node``'s subscriptions to the sensors' topics, KEEP_LAST ``depth``, by its
    parameter ``sensor_qos`` (declared here once per node, default reliable); ConfigError
    naming the parameter for another value."""
    from exoter_ros_common.parameters import STRING, declare

    if node.has_parameter(SENSOR_QOS_PARAMETER):
        choice = node.get_parameter(SENSOR_QOS_PARAMETER).value
    else:
        choice = declare(node, SENSOR_QOS_PARAMETER, RELIABLE, STRING,
                         "the sensors' topics taken reliable (the simulation, lockstep) or "
                         "best_effort (a driver's SensorDataQoS; matches either publisher)")
    if choice not in SENSOR_QOS_CHOICES:
        raise ConfigError(f"parameter '{SENSOR_QOS_PARAMETER}' = {choice!r} is not one of "
                          f"{list(SENSOR_QOS_CHOICES)}")
    if choice == RELIABLE:
        return reliable(depth)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                      reliability=ReliabilityPolicy.BEST_EFFORT)
