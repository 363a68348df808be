"""The onboard per-tick inputs of a node, synchronized: /joint_states, /imu and
/exoter_planner/gait_state grouped by stamp into one
:class:`~exoter_core.onboard.estimation.estimator_inputs.TickInput` per control tick, and the
visual-odometry updates handed over just before the first tick at or after their delivery
(:mod:`exoter_ros_common.tick_sync`). One implementation for the nodes that take a tick at a
time (the slip estimator, the localization node): each gives its callbacks.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import QoSProfile
from sensor_msgs.msg import Imu, JointState

from exoter_core.onboard.estimation.estimator_inputs import GaitStateError, TickInput
from exoter_core.sensors.readings import VoSample
from exoter_msgs.msg import GaitState
from exoter_ros_common import tick_sync, topics
from exoter_ros_common.conversions import tick_input as conversions
from exoter_ros_common.matching import MatchLog
from exoter_ros_common.qos import sensor_qos

LOG_THROTTLE_S = 2.0  # wall seconds between repeated warnings of one kind
FLUSH_PERIOD_S = 0.2  # wall seconds between checks for ticks that waited long enough
TOPIC_NAMES = {  # the tick topics (tick_sync.TickBuffer)
    tick_sync.JOINT_STATES: topics.JOINT_STATES,
    tick_sync.GAIT_STATE: topics.PLANNER_GAIT_STATE,
    tick_sync.IMU: topics.IMU,
}
TOPIC_TYPES = {
    tick_sync.JOINT_STATES: JointState,
    tick_sync.GAIT_STATE: GaitState,
    tick_sync.IMU: Imu,
}
VO_TOPIC = topics.VISUAL_ODOMETRY  # apart (tick_sync.VoQueue)


class TickInputs:
    """Subscribes ``node`` to the tick topics and the visual odometry and calls ``on_vo``
    with each update just before ``on_tick`` with the tick it is due at; ``on_restart`` when
    a topic went back in time (a restarted simulation: the buffers restart empty)."""

    def __init__(self, node: Node, qos: QoSProfile, on_tick: Callable[[TickInput], None],
                 on_vo: Callable[[VoSample], None], on_restart: Callable[[str], None]) -> None:
        self._node = node
        self._on_tick, self._on_vo, self._on_restart = on_tick, on_vo, on_restart
        self.buffer = tick_sync.TickBuffer()
        self.vo = tick_sync.VoQueue()
        self._newest_joint_t = -math.inf  # s, the newest /joint_states stamp heard
        self._first_vo = self._first_input = True
        # the input names as resolved in the node's namespace, for the log
        self.shown = {key: node.resolve_topic_name(name) for key, name in TOPIC_NAMES.items()}
        self.shown[tick_sync.VISUAL_ODOMETRY] = node.resolve_topic_name(VO_TOPIC)
        # The odometry's subscription first. The events executor (the default) dispatches in
        # the order the messages arrived: the sim sends a tick's VO update before its /imu,
        # which the tick waits for. The SingleThreadedExecutor (EXOTER_EXECUTOR=single) takes
        # the ready messages in the order the subscriptions were made: the update first too.
        matches = MatchLog(node)
        sensors = sensor_qos(node, qos.depth)  # the planner's gait state stays ``qos``
        matches.watch(node.create_subscription(Odometry, VO_TOPIC, self._on_visual_odometry,
                                               sensors))
        for key, topic in TOPIC_NAMES.items():
            matches.watch(node.create_subscription(
                TOPIC_TYPES[key], topic, lambda msg, key=key: self._on_input(key, msg),
                qos if key == tick_sync.GAIT_STATE else sensors))
        # Ticks whose /imu never came are flushed on wall time, whatever the ROS clock.
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        node.create_timer(FLUSH_PERIOD_S, self._drain, clock=steady)

    def waiting_for(self) -> str:
        """The inputs, named as this node resolves them (for its start-up line)."""
        return (f"{self.shown[tick_sync.JOINT_STATES]}, {self.shown[tick_sync.GAIT_STATE]} "
                f"and {self.shown[tick_sync.VISUAL_ODOMETRY]}")

    def _on_input(self, key: str, msg: Any) -> None:
        t_ns = conversions.stamp_ns(msg.header.stamp)
        if key == tick_sync.JOINT_STATES and self._first_input:
            self._first_input = False
            self._node.get_logger().info(f"first {self.shown[tick_sync.JOINT_STATES]}, "
                                         f"stamped {t_ns / 1e9:.3f} s")
        result = self.buffer.add(key, t_ns, msg, time.monotonic())
        if result == tick_sync.RESTART:  # the buffer restarted itself, with this message
            self.vo.clear()
            self._restart(f"{self.shown[key]} went back in time (to {t_ns} ns)")
        if key == tick_sync.JOINT_STATES and result != tick_sync.STALE:
            self._newest_joint_t = max(self._newest_joint_t, conversions.ns_to_seconds(t_ns))
        self._drain()

    def _on_visual_odometry(self, msg: Odometry) -> None:
        sample = conversions.vo_sample_of(msg, self._newest_joint_t)
        if self._first_vo:
            self._first_vo = False
            self._node.get_logger().info(
                f"first {self.shown[tick_sync.VISUAL_ODOMETRY]}, captured "
                f"{sample.t_capture:.3f} s, taken at {sample.t_delivery:.3f} s")
        if self.vo.add(sample) == tick_sync.RESTART:  # the queue restarted itself, with it
            self.buffer.clear()
            self._restart(f"{self.shown[tick_sync.VISUAL_ODOMETRY]} went back in time (to "
                          f"{sample.t_capture:.3f} s)")
        self._drain()

    def _restart(self, why: str) -> None:
        self._newest_joint_t = -math.inf
        self._on_restart(why)

    def _drain(self) -> None:
        due, dropped = self.buffer.pop(time.monotonic())
        for tick in dropped:
            missing = [k for k in tick_sync.REQUIRED if k not in tick.messages]
            self._node.get_logger().warning(
                f"tick {tick.stamp_ns} ns dropped: no {' or '.join(missing)} for it",
                throttle_duration_sec=LOG_THROTTLE_S,
            )
        for tick in due:
            self._process(tick)

    def _process(self, tick: tick_sync.Tick) -> None:
        for sample in self.vo.due(conversions.ns_to_seconds(tick.stamp_ns)):
            self._on_vo(sample)
        try:
            inputs = conversions.tick_input(
                tick.stamp_ns, tick.get(tick_sync.JOINT_STATES), tick.get(tick_sync.GAIT_STATE),
                tick.get(tick_sync.IMU))
        except GaitStateError as exc:
            self._node.get_logger().warning(
                f"tick {tick.stamp_ns} ns dropped: unusable gait state: {exc}",
                throttle_duration_sec=LOG_THROTTLE_S,
            )
            return
        self._on_tick(inputs)
