"""The nodes a scenario can start: name -> package, executable, parameter file, readiness.

A node is *up* when this process sees it on the ROS graph with publishers on all its
``up_topics`` (a node without any, like the recorder, as soon as its name is on the graph);
a recording run also waits until the recorder is matched with those publishers. The
parameters a scenario may override are exactly those of the node's parameter file
``config/<params_file>`` (which lists all of them), plus the ``use_sim_time`` every ROS node
has.

To add a node: one :class:`NodeSpec` in :data:`NODES` and its parameter file in
``config/``. A run starts every process at once (the recorder first), the sim paused until
all have matched (:func:`match_targets`), and stops them in :func:`stop_order`: the nodes
with ``drives_sim`` (those the lockstep sim waits for) first, the recorder last.
"""

from __future__ import annotations

import signal
from collections import Counter
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from exoter_bringup.processes import ParamValue
from exoter_core.config import POSE_FILTER, ConfigError
from exoter_ros_common import topics

SIM_NODE = "exoter_sim_node"
RECORDER_NAME = "exoter_recorder"
PLANNER_NODE = topics.PLANNER_NODE
SLIP_ESTIMATOR_NODE = topics.SLIP_ESTIMATOR_NODE
MODE_SELECTOR_NODE = topics.MODE_SELECTOR_NODE
PATH_FOLLOWER_NODE = topics.PATH_FOLLOWER_NODE
LOCALIZATION_NODE = topics.LOCALIZATION_NODE
PATH_MARKER_NODE = "exoter_path_marker"
STATE_PUBLISHER_NODE = topics.STATE_PUBLISHER_NODE
FOXGLOVE_BRIDGE_NODE = "exoter_foxglove_bridge"
BUILTIN_PARAMETERS: dict[str, ParamValue] = {"use_sim_time": False}


@dataclass(frozen=True)
class NodeSpec:
    """How to start one node and how to tell that it is up."""

    name: str  # the scenario's key and the ROS node name
    package: str
    executable: str
    params_file: str | None  # file name in the config folder; None: no parameter file
    up_topics: tuple[str, ...] = ()  # topics the node publishes once it is ready
    # parameters the orchestration sets unless the scenario does
    defaults: dict[str, ParamValue] = field(default_factory=dict)
    # The signal that asks the node to stop (then SIGINT, SIGTERM, SIGKILL as in
    # NodeProcess.stop). SIGTERM for the rclpy nodes: rclpy shuts the context down on it
    # without raising KeyboardInterrupt, whereas a SIGINT that lands while a busy node takes
    # a message makes rclpy raise RuntimeError out of spin() (exit code 1), about once in 15
    # stops here. The recorder finalizes its bag on either.
    stop_signal: signal.Signals = signal.SIGTERM
    # The lockstep sim waits for this node's answers: its events at 0 s are start-up
    # parameters, and it is stopped first (the loop stops before any listener does).
    drives_sim: bool = False
    # events at 0 s become these start-up parameters (event kind -> parameter)
    event_params: dict[str, str] = field(default_factory=dict)
    # Topics this node subscribes to and logs its matches on (``matched TOPIC: N
    # publisher(s)``, exoter_ros_common.matching): before the run starts it is waited for
    # until it has matched the publishers of those the scenario's other nodes publish.
    # Seeing a publisher on the graph does not mean every subscriber has matched it (a
    # listener matched the planner's gait state up to a second late under load).
    matches: tuple[str, ...] = ()
    # a parameter that changes what the node subscribes to: (its name, value -> the topics
    # it then matches instead of ``matches``)
    matches_by_parameter: tuple[str, dict[str, tuple[str, ...]]] | None = None
    # topics the node publishes only with a parameter's value: (its name, value -> topics),
    # beside ``up_topics`` (the selector's lockstep answers)
    publishes_by_parameter: tuple[str, dict[str, tuple[str, ...]]] | None = None
    # the module whose ``ENTRY`` (exoter_ros_common.node_main.NodeEntry) runs the node, alone
    # or beside others in one process (exoter_node_container); None: it keeps a process of
    # its own (it needs the single-threaded executor)
    module: str | None = None

    def publishes_with(self, params: dict[str, ParamValue]) -> tuple[str, ...]:
        """The topics the node publishes with these (effective) parameters."""
        if self.publishes_by_parameter is None:
            return self.up_topics
        name, by_value = self.publishes_by_parameter
        return self.up_topics + by_value.get(str(params.get(name)), ())

    def matches_with(self, params: dict[str, ParamValue]) -> tuple[str, ...]:
        """The topics the node matches with these (effective) parameters."""
        if self.matches_by_parameter is None:
            return self.matches
        name, by_value = self.matches_by_parameter
        return by_value.get(str(params.get(name)), self.matches)


def _root(*names: str) -> tuple[str, ...]:
    """The absolute names of a run's topics: a scenario runs one rover, in the root
    namespace."""
    return tuple(topics.absolute(n) for n in names)


NODES: dict[str, NodeSpec] = {
    spec.name: spec
    for spec in (
        NodeSpec(
            SLIP_ESTIMATOR_NODE, "exoter_slip_estimator", "exoter_slip_estimator",
            "exoter_slip_estimator.yaml",
            module="exoter_slip_estimator.estimator_node",
            up_topics=_root(topics.SLIP_ESTIMATE, topics.SLIP_LAST_VALID,
                            topics.SLIP_ESTIMATOR_TICK),
            defaults={"use_sim_time": True},
            matches=_root(topics.JOINT_STATES, topics.VISUAL_ODOMETRY, topics.IMU,
                          topics.PLANNER_GAIT_STATE),
        ),
        # a listener (odometry/filtered for the bag and the viewers): up before the sim, so
        # its filter starts at t = 0
        NodeSpec(
            LOCALIZATION_NODE, "exoter_localization", "exoter_localization",
            "exoter_localization.yaml",
            module="exoter_localization.localization_node",
            up_topics=_root(topics.FILTERED_ODOMETRY),
            defaults={"use_sim_time": True},
            matches=_root(topics.JOINT_STATES, topics.VISUAL_ODOMETRY, topics.IMU,
                          topics.PLANNER_GAIT_STATE),
        ),
        # a listener (it commands /locomotion_mode, latched): up before the sim, so it hears
        # the run from t = 0 and the planner gets its mode when it starts
        NodeSpec(
            MODE_SELECTOR_NODE, "exoter_mode_selector", "exoter_mode_selector",
            "exoter_mode_selector.yaml",
            module="exoter_mode_selector.selector_node",
            up_topics=_root(topics.LOCOMOTION_MODE, topics.MODE_DECISION),
            defaults={"use_sim_time": True},
            matches=_root(topics.SLIP_ESTIMATE, topics.PLANNER_ACTIVE_MODE,
                          topics.VISUAL_ODOMETRY),
            # in lockstep it takes the estimator's ticks instead, and answers each
            matches_by_parameter=("lockstep", {"True": _root(topics.SLIP_ESTIMATOR_TICK)}),
            publishes_by_parameter=("lockstep", {"True": _root(topics.MODE_COMMAND)}),
        ),
        # a listener (it commands /cmd_vel): up before the sim, so it hears the IMU from t = 0
        NodeSpec(
            PATH_FOLLOWER_NODE, "exoter_planner", "exoter_path_follower",
            "exoter_path_follower.yaml",
            module="exoter_planner.path_follower_node",
            up_topics=_root(topics.CMD_VEL),
            defaults={"use_sim_time": True},
            matches=_root(topics.IMU, topics.VISUAL_ODOMETRY),
            # on the localization filter (its own copy) it takes the filter's inputs
            matches_by_parameter=("pose_source",
                                  {POSE_FILTER: _root(topics.IMU, topics.JOINT_STATES,
                                                      topics.VISUAL_ODOMETRY,
                                                      topics.PLANNER_GAIT_STATE)}),
        ),
        # a viewer's listener (the true path by mode, for Foxglove, RViz and the videos): up
        # before the sim, so its path starts at t = 0
        NodeSpec(
            PATH_MARKER_NODE, "exoter_viz", "exoter_path_marker", "exoter_path_marker.yaml",
            module="exoter_viz.path_marker_node",
            up_topics=_root(topics.GROUND_TRUTH_PATH_MARKERS),
            defaults={"use_sim_time": True},
            matches=_root(topics.GROUND_TRUTH_ODOM, topics.PLANNER_ACTIVE_MODE),
        ),
        # a viewer's listener (the links on /tf from /joint_states, as robot_state_publisher):
        # up before the sim, so /tf starts at t = 0
        NodeSpec(
            STATE_PUBLISHER_NODE, "exoter_viz", "exoter_state_publisher",
            "exoter_state_publisher.yaml",
            module="exoter_viz.state_publisher_node",
            up_topics=_root(topics.TF),
            defaults={"use_sim_time": True},
            matches=_root(topics.JOINT_STATES),
        ),
        # the graph's topics on a Foxglove WebSocket server (`exoter run --foxglove`): up once
        # on the graph (a port in use: it exits 2 and the run fails, naming it); it subscribes
        # to a topic only while a client watches it
        NodeSpec(
            FOXGLOVE_BRIDGE_NODE, "exoter_viz", "exoter_foxglove_bridge",
            "exoter_foxglove_bridge.yaml",
        ),
        NodeSpec(
            PLANNER_NODE, "exoter_planner", "exoter_planner", "exoter_planner.yaml",
            module="exoter_planner.planner_node",
            up_topics=_root(topics.JOINT_COMMANDS, topics.PLANNER_ACTIVE_MODE,
                            topics.PLANNER_GAIT_STATE),
            defaults={"use_sim_time": True},
            drives_sim=True,
            event_params={"mode": "initial_mode", "speed_mps": "planned_speed_mps"},
            # what the lockstep answer waits for (the selector's answers, the follower's
            # commands) must reach it from t = 0, or the first ticks go without them
            matches=_root(topics.LOCOMOTION_MODE, topics.CMD_VEL),
            matches_by_parameter=("wait_for_mode_command",
                                  {"True": _root(topics.MODE_COMMAND, topics.CMD_VEL)}),
        ),
        NodeSpec(
            SIM_NODE, "exoter_sim_node", "exoter_sim_node", "exoter_sim_node.yaml",
            module="exoter_sim_node.sim_node",
            # the sensors and the ground truth (the observer's clock and figures)
            up_topics=_root(topics.CLOCK, topics.JOINT_STATES, topics.IMU,
                            topics.MOTOR_CURRENTS, topics.VISUAL_ODOMETRY,
                            topics.GROUND_TRUTH_ODOM, topics.GROUND_TRUTH_MOTOR_CURRENTS),
            # deterministic and as fast as possible (the sim is the clock: no use_sim_time)
            defaults={"lockstep": True, "real_time_factor": 0.0},
        ),
    )
}

# The nodes a scenario runs in one process unless it says otherwise (``processes``), each
# group where the scenario has 2 or more of its nodes: the lockstep loop's own, the sim and
# the nodes it waits for each tick (measured: docs/RESULTS.md section 19.4)
DEFAULT_PROCESSES: tuple[tuple[str, ...], ...] = (
    (SIM_NODE, PLANNER_NODE, PATH_FOLLOWER_NODE),)

RECORDER = NodeSpec(RECORDER_NAME, "exoter_bag", "exoter_recorder", None,
                    stop_signal=signal.SIGINT)


class ParameterFileError(ConfigError):
    """A node's parameter file is missing or malformed."""


def node_keys(name: str) -> tuple[str, ...]:
    """The keys of a parameter file that hold node ``name``'s parameters (in the root
    namespace): ``/**/name`` (the node in any namespace, as the project's files write it),
    ``name`` and ``/name`` (the node in the root namespace), ``/**`` (every node)."""
    return (f"/**/{name}", name, f"/{name}", "/**")


def parameter_file(spec: NodeSpec, config_dir: Path) -> Path | None:
    """Where ``spec``'s parameter file is: ``config_dir/<file>`` (the source tree's config/,
    or a config folder of the user's), else the one its package installed in
    ``share/<package>/config`` (a workspace without the sources); None: it has none."""
    if spec.params_file is None:
        return None
    path = config_dir / spec.params_file
    if path.is_file():
        return path
    try:
        from ament_index_python.packages import get_package_share_directory

        installed = Path(get_package_share_directory(spec.package)) / "config" / spec.params_file
    except Exception:  # noqa: BLE001 - not installed, or no ament index: the first place
        return path
    return installed if installed.is_file() else path


def known_parameters(spec: NodeSpec, config_dir: Path) -> dict[str, ParamValue]:
    """The parameters of ``spec`` with their values in its parameter file (and built-ins)."""
    params: dict[str, ParamValue] = dict(BUILTIN_PARAMETERS)
    path = parameter_file(spec, config_dir)
    if path is None:
        return params
    try:
        data: Any = yaml.safe_load(path.read_text())
    except OSError as exc:
        raise ParameterFileError(f"{path}: cannot read the parameter file of {spec.name}: "
                                 f"{exc.strerror}") from None
    except yaml.YAMLError as exc:
        raise ParameterFileError(f"{path}: not valid YAML: {exc}") from None
    # as rcl reads a parameter file: every section whose key matches the node (/**/name,
    # name, /name, /**) applies, a later one over an earlier one
    keys = set(node_keys(spec.name))
    sections = [section for key, section in data.items() if key in keys] \
        if isinstance(data, dict) else []
    found = [s.get("ros__parameters") for s in sections if isinstance(s, dict)]
    if not found or not all(isinstance(v, dict) for v in found):
        raise ParameterFileError(f"{path}: no '/**/{spec.name}: ros__parameters:' mapping")
    for values in found:
        params.update(values)
    return params


def match_targets(specs: list[NodeSpec], params: Mapping[str, dict[str, ParamValue]],
                  runner_publishes: Iterable[str] = ()) -> dict[str, dict[str, int]]:
    """Per node that logs its matches, the publishers it must have matched before a run
    starts: for each topic of its ``matches_with`` (with its effective ``params``) that a
    node of the run publishes (``publishes_with``), how many publish it, the runner's own
    event publishers on it (``runner_publishes``) included."""
    by_nodes = Counter(t for spec in specs for t in spec.publishes_with(params[spec.name]))
    publishers = by_nodes + Counter(runner_publishes)
    return {spec.name: {t: publishers[t] for t in spec.matches_with(params[spec.name])
                        if by_nodes[t]}
            for spec in specs if spec.matches or spec.matches_by_parameter}


def stop_order(started: list[str], drivers: set[str], sim: str = SIM_NODE,
               recorder: str = RECORDER_NAME) -> list[str]:
    """The order a run stops its nodes (``started``: in the order they started): the
    drivers, then the other nodes in reverse start order, the sim, the recorder last. A
    process stops at the turn of the first of its nodes in it, so the lockstep loop stops
    first (a driver's answers end, or the sim's process stops with the drivers it shares)
    and every node still running has had every state until then."""
    rest = [n for n in reversed(started) if n not in (sim, recorder)]
    order = [n for n in rest if n in drivers] + [n for n in rest if n not in drivers]
    return order + [n for n in (sim, recorder) if n in started]
