"""exoter_node_container: several of the project's nodes in one process, on one executor.

    ros2 run exoter_bringup exoter_node_container exoter_sim_node exoter_planner \\
        --ros-args --params-file config/exoter_sim_node.yaml \\
        --params-file config/exoter_planner.yaml

As rclcpp's component containers do (rclpy has none), each node stays a ROS node of its own,
with its own name, parameters, logger and topics, and talks to the others only through them:
the same nodes run one per process or together, and nothing in them knows which. They share
one DDS participant and one executor (rclpy's events executor): a 21-joint message between
two nodes of one process took 169 us per round trip against 296 us between two processes
(issue 27). Parameters: a ``--params-file`` applies to the nodes its sections name
(``/**/exoter_planner:``), so give each node's file, or one with a section per node; a
``-p name:=value`` applies to every node of the process. The simulation, if it is one of
them, drives the executor with its own loop (in lockstep: the others' callbacks run while it
waits for its command). Not every node can join: the recorder and the Foxglove bridge take
their messages themselves and need the single-threaded executor.

Exit codes: 0 on a normal stop; 2 for a node name that is unknown, cannot share a process or
cannot be loaded, malformed ``--ros-args``, or a node's start-up error (named
``[node] error: ...``); 1 when a node crashed (``[node] error: crashed: ...`` names it, then
the traceback: in its constructor, a callback or the sim's loop) or the physics diverged.
"""

from __future__ import annotations

import importlib
import sys

from exoter_bringup.orchestration.registry import NODES, RECORDER
from exoter_ros_common.node_main import NodeEntry, bad_ros_args, fail, run_nodes

EXECUTABLE = "exoter_node_container"


def shareable_nodes() -> list[str]:
    """The nodes this container can host (those with a ``module`` in the registry)."""
    return [name for name, spec in NODES.items() if spec.module is not None]


def entries_of(names: list[str]) -> list[NodeEntry]:
    """The :class:`NodeEntry` of each named node; ValueError naming an unknown one or one
    that keeps a process of its own."""
    entries = []
    for name in names:
        spec = {**NODES, RECORDER.name: RECORDER}.get(name)
        if spec is None or spec.module is None:
            why = "is not a node of this project" if spec is None else \
                "cannot share a process (it needs the single-threaded executor)"
            raise ValueError(f"{name!r} {why}; nodes that can: {', '.join(shareable_nodes())}")
        try:
            entries.append(importlib.import_module(spec.module).ENTRY)
        except ImportError as exc:  # a package of the workspace not built or not sourced
            raise ValueError(f"{name} cannot be loaded: {exc} (is the workspace built and "
                             "sourced?)") from exc
    return entries


def main(args: list[str] | None = None) -> int:
    """Run the nodes named on the command line (before ``--ros-args``) until SIGINT or
    SIGTERM."""
    from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
    from rclpy.utilities import remove_ros_args

    argv = list(sys.argv if args is None else args)
    try:
        names = remove_ros_args(argv)[1:]
    except _rclpy.RCLInvalidROSArgsError as exc:
        return fail(EXECUTABLE, bad_ros_args(exc), 2)
    if not names or names[0] in ("-h", "--help"):
        print(f"usage: {EXECUTABLE} NODE [NODE ...] [--ros-args ...]\n"
              f"nodes: {', '.join(shareable_nodes())}", file=sys.stderr)
        return 0 if names else 2
    try:
        entries = entries_of(names)
    except ValueError as exc:
        return fail(EXECUTABLE, str(exc), 2)
    return run_nodes(entries, argv)


if __name__ == "__main__":
    sys.exit(main())
