"""The topic and service names of the ExoTeR graph, in one place (the graph's contract).

Every name is relative, so a namespace moves a whole rover (``-r __ns:=/rover1``, or the
launch files' ``namespace`` argument): ``joint_states`` is ``/rover1/joint_states``. What a
node publishes about itself is private to it: the planner publishes ``~/gait_state``, which
resolves to ``<namespace>/exoter_planner/gait_state``; the other nodes subscribe to that
resolved name relative to their namespace (:data:`PLANNER_GAIT_STATE`);
``tests/test_namespaces_graph.py`` checks that each private name and its relative counterpart
resolve alike.

``/clock`` is the exception: rclpy's time source listens on the absolute ``/clock``, as every
ROS 2 tool does. Several rovers in one domain each remap it into their namespace (``-r
/clock:=/rover1/clock``, :func:`namespace_remaps`), as multi-robot
set-ups do.

Ground truth is apart, under ``ground_truth/`` (:data:`GROUND_TRUTH_ODOM`,
:data:`GROUND_TRUTH_MOTOR_CURRENTS`): for evaluation only. The onboard nodes (planner, slip
estimator, mode selector, path follower) take what the rover's sensors give;
``tests/test_onboard_inputs_graph.py`` checks that none of them subscribes to a ground-truth topic.
"""

from __future__ import annotations

PLANNER_NODE = "exoter_planner"
SLIP_ESTIMATOR_NODE = "exoter_slip_estimator"
MODE_SELECTOR_NODE = "exoter_mode_selector"
PATH_FOLLOWER_NODE = "exoter_path_follower"
LOCALIZATION_NODE = "exoter_localization"
STATE_PUBLISHER_NODE = "exoter_state_publisher"

CLOCK = "/clock"

# the simulation: what the rover's sensors give (the onboard nodes read only these) and
# the drives' commands
JOINT_STATES = "joint_states"  # encoders and sensed drive torques
IMU = "imu"  # gyro and accelerometer (orientation only if the IMU gives one)
MOTOR_CURRENTS = "motor_currents"  # sensed drive currents and the charge integrated onboard
VISUAL_ODOMETRY = "visual_odometry"  # one message per VO update, stamped with its capture
JOINT_COMMANDS = "joint_commands"
FILTERED_ODOMETRY = "odometry/filtered"  # the localization filter (as robot_localization)
# the URDF the simulation builds (std_msgs/String, transient local), as robot_state_publisher
# publishes it
ROBOT_DESCRIPTION = "robot_description"
# the transforms (tf2_msgs/TFMessage), relative like every topic here so a namespace moves a
# rover (tf2's listeners take /tf: in the root namespace these are /tf and /tf_static):
# odom -> base_link from the localization filter (REP-105: odometry owns it), the links from
# the description and /joint_states (the state publisher, as robot_state_publisher), the
# ground truth as a frame of its own (the simulation)
TF = "tf"
TF_STATIC = "tf_static"
# every node's health (diagnostic_msgs/DiagnosticArray: exoter_ros_common.diagnostics)
DIAGNOSTICS = "diagnostics"

# the simulation's ground truth, for evaluation only (the orchestration, the recorder, the
# reports): no onboard node subscribes to anything under GROUND_TRUTH
GROUND_TRUTH = "ground_truth"
GROUND_TRUTH_ODOM = f"{GROUND_TRUTH}/odom"  # the exact pose and twist of base_link
GROUND_TRUTH_MOTOR_CURRENTS = f"{GROUND_TRUTH}/motor_currents"  # the true currents, charge
# the simulation's view for viewers (Foxglove, RViz, `exoter render`): markers in odom at
# the simulation's poses; no onboard node reads them
GROUND_TRUTH_ROVER_MARKERS = f"{GROUND_TRUTH}/rover_markers"  # the links at their poses
GROUND_TRUTH_COURSE_MARKERS = f"{GROUND_TRUTH}/course_markers"  # terrain patches (latched)
GROUND_TRUTH_PATH_MARKERS = f"{GROUND_TRUTH}/path_markers"  # the path so far, by mode
GROUND_TRUTH_SLIP = f"{GROUND_TRUTH}/slip"  # the true slip under the rover
# bags recorded before the sensor models (issue 12) hold the ground-truth pose here
LEGACY_ODOM = "odom"

# the locomotion requests (the mode selector or a user -> the planner)
LOCOMOTION_MODE = "locomotion_mode"
CMD_VEL = "cmd_vel"

# the planner's own: published as "~/<name>", read by the others as "exoter_planner/<name>"
ACTIVE_MODE = "active_mode"
GAIT_STATE = "gait_state"
REQUEST_ACCELERATED_STEP = "request_accelerated_step"  # a service
# the slip estimator's own
ESTIMATE = "estimate"
LAST_VALID = "last_valid"
TICK = "tick"  # each tick as the estimator took it (exoter_msgs/EstimatorTick): lockstep
# the mode selector's own
DECISION = "decision"
COMMAND = "command"  # its answer to each tick (exoter_msgs/ModeCommand): lockstep


def private(name: str) -> str:
    """``~/<name>``: the name as the node that owns it creates it."""
    return f"~/{name}"


def of_node(node: str, name: str) -> str:
    """``<node>/<name>``: a node's private name as the other nodes of its namespace use it."""
    return f"{node}/{name}"


PLANNER_ACTIVE_MODE = of_node(PLANNER_NODE, ACTIVE_MODE)
PLANNER_GAIT_STATE = of_node(PLANNER_NODE, GAIT_STATE)
PLANNER_REQUEST_ACCELERATED_STEP = of_node(PLANNER_NODE, REQUEST_ACCELERATED_STEP)
SLIP_ESTIMATE = of_node(SLIP_ESTIMATOR_NODE, ESTIMATE)
SLIP_LAST_VALID = of_node(SLIP_ESTIMATOR_NODE, LAST_VALID)
SLIP_ESTIMATOR_TICK = of_node(SLIP_ESTIMATOR_NODE, TICK)
MODE_DECISION = of_node(MODE_SELECTOR_NODE, DECISION)
MODE_COMMAND = of_node(MODE_SELECTOR_NODE, COMMAND)


def absolute(name: str, namespace: str = "") -> str:
    """The absolute name of a relative ``name`` in ``namespace`` ('' or '/' = the root), as
    rcl resolves it for a node there (absolute names are returned unchanged)."""
    if name.startswith("/"):
        return name
    ns = namespace.strip("/")
    return f"/{ns}/{name}" if ns else f"/{name}"


def is_ground_truth(name: str, namespace: str = "") -> bool:
    """Whether ``name`` (relative, resolved in ``namespace``, or absolute) is a ground-truth
    topic: one under a ``ground_truth`` namespace, of any rover."""
    return GROUND_TRUTH in absolute(name, namespace).split("/")[:-1]


def namespace_remaps(namespace: str) -> dict[str, str]:
    """The remappings that move a node into ``namespace`` with that namespace's own clock
    (``__ns`` and ``/clock``); none for the root namespace."""
    ns = namespace.strip("/")
    if not ns:
        return {}
    return {"__ns": f"/{ns}", CLOCK: f"/{ns}/clock"}
