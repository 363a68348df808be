"""Helpers for tests that run ROS 2 processes over DDS (loopback only, one domain per test).

The process launcher is the product's (:mod:`exoter_bringup.processes`, re-exported here):
:func:`ros_env`, :func:`lease_domain_id`, :func:`start_ros2_run` / :class:`NodeProcess`,
:func:`ros_args`, :func:`format_param_value`, :func:`executable_path`. Test-specific here:

* :class:`TestNode` is a test-side rclpy node in its own context on a given domain (the
  product's graph client).
"""

from __future__ import annotations

from pathlib import Path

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
    "executable_path",
    "format_param_value",
    "lease_domain_id",
    "ros_args",
    "ros_env",
    "start_ros2_run",
]


class TestNode(GraphClient):
    """A test-side rclpy node in its own context on ``domain_id``: the product's
    :class:`~exoter_ros_common.graph_client.GraphClient` (``spin_until`` raises
    :class:`~exoter_ros_common.graph_client.GraphTimeout`, which fails the test)."""

    __test__ = False  # not a pytest test class

    def __init__(self, name: str, domain_id: int) -> None:
        super().__init__(name, domain_id)
