"""Helpers for tests that run ROS 2 processes over DDS (loopback only, one domain per test).

The process launcher is the product's (:mod:`exoter_bringup.processes`, re-exported here):
:func:`ros_env`, :func:`lease_domain_id`, :func:`start_ros2_run` / :class:`NodeProcess`,
:func:`ros_args`, :func:`format_param_value`, :func:`executable_path`. Test-specific here:

* :class:`TestNode` is a test-side rclpy node in its own context on a given domain (the
  product's graph client);
* :func:`bag_typestore`: a `rosbags` type store that decodes a bag from the ``ros2msg``
  schemas the bag itself carries (as Foxglove and ``ros2 bag`` read our own types);
* :func:`frozen`: a process stopped (SIGSTOP) for a while (the product starts its runs with the
  sim's ``start_paused`` instead).
"""

from __future__ import annotations

import contextlib
import re
import signal
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from exoter_bringup.processes import (
    NodeProcess,
    ParamValue,
    executable_path,
    format_param_value,
    lease_domain_id,
    ros_args,
    ros_env,
    start_ros2_run,
)
from exoter_ros_common.graph_client import GraphClient

REPO_ROOT = Path(__file__).resolve().parent.parent

__all__ = [
    "REPO_ROOT",
    "NodeProcess",
    "ParamValue",
    "TestNode",
    "bag_typestore",
    "executable_path",
    "format_param_value",
    "frozen",
    "lease_domain_id",
    "ros_args",
    "ros_env",
    "start_ros2_run",
]


@contextlib.contextmanager
def frozen(proc: NodeProcess, hold: bool) -> Iterator[None]:
    """The process stopped (SIGSTOP) meanwhile, continued (SIGCONT) however this ends."""
    if not hold:
        yield
        return
    proc.send_signal(signal.SIGSTOP)
    try:
        yield
    finally:
        if proc.poll() is None:
            proc.send_signal(signal.SIGCONT)


class TestNode(GraphClient):
    """A test-side rclpy node in its own context on ``domain_id``: the product's
    :class:`~exoter_ros_common.graph_client.GraphClient` (``spin_until`` raises
    :class:`~exoter_ros_common.graph_client.GraphTimeout`, which fails the test)."""

    __test__ = False  # not a pytest test class

    def __init__(self, name: str, domain_id: int) -> None:
        super().__init__(name, domain_id)


def bag_typestore(reader: Any) -> Any:
    """A Jazzy type store plus the types of ``reader``'s (a rosbags ``Reader``) connections
    that it lacks (our own exoter_msgs), parsed from the bag's schemas."""
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    typestore = get_typestore(Stores.ROS2_JAZZY)
    for c in reader.connections:
        if c.msgtype not in typestore.fielddefs:
            # the ros2msg schema: the type, then each dependency after a "=====" line and
            # "MSG: pkg/Name"
            main, *deps = re.split(r"\n=+\n", c.msgdef.data)
            types = get_types_from_msg(main, c.msgtype)
            for dep in deps:
                head, _, text = dep.partition("\n")
                pkg, name = head.removeprefix("MSG: ").strip().split("/")
                types.update(get_types_from_msg(text, f"{pkg}/msg/{name}"))
            typestore.register(types)
    return typestore
