"""The project's one rule for DDS traffic: discovery stays on loopback.

Every process of the project (the nodes, the orchestration, the CLI, the tests) sets
``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` before its first participant exists; the shell
entry points (``scripts/ros_env.sh``, ``.ci/run``) set it for what they start. This module is
where Python code does it.
"""

from __future__ import annotations

import os
from collections.abc import MutableMapping

LOOPBACK_DISCOVERY = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}


def keep_dds_on_loopback(env: MutableMapping[str, str] | None = None) -> None:
    """Set the loopback discovery range in ``env`` (default: this process's environment,
    read by the RMW when a participant is created)."""
    (os.environ if env is None else env).update(LOOPBACK_DISCOVERY)
