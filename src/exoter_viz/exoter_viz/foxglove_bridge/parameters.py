"""The Foxglove bridge's ROS parameters: declaration (with descriptors) and validation.

All parameters are read once at start-up (read-only), from the defaults, a ``--params-file``
(config/exoter_foxglove_bridge.yaml) or ``-p name:=value`` overrides. A bad value is a
:class:`~exoter_core.config.ConfigError` with a one-line message naming the parameter (the
node then exits 2).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from rclpy.node import Node

from exoter_core.config import ConfigError
from exoter_ros_common.parameters import DOUBLE, INTEGER, STRING, declare

PORT_RANGE = (1, 65535)
QUEUE_DEPTH_RANGE = (1, 100_000)

# name: (default, type, description, (lo, hi) range or None)
PARAMETERS: dict[str, tuple[Any, int, str, tuple[float, float] | None]] = {
    "host": ("127.0.0.1", STRING,
             "the address the WebSocket server listens on (127.0.0.1: this machine only)",
             None),
    "port": (8765, INTEGER, "the TCP port of the WebSocket server (ws://host:port)",
             PORT_RANGE),
    "scan_period_s": (0.5, DOUBLE,
                      "wall seconds between graph scans for topics that appeared or went",
                      (0.05, 60.0)),
    "queue_depth": (100, INTEGER,
                    "KEEP_LAST depth of each topic's subscription (the slack while the bridge "
                    "is busy)", QUEUE_DEPTH_RANGE),
}


@dataclass(frozen=True)
class BridgeSettings:
    """The bridge's validated parameters (see :data:`PARAMETERS`)."""

    host: str = "127.0.0.1"
    port: int = 8765
    scan_period_s: float = 0.5
    queue_depth: int = 100

    @property
    def url(self) -> str:
        """The address a client connects to."""
        return f"ws://{self.host}:{self.port}"

    def validate(self) -> None:
        """ConfigError naming the first bad parameter."""
        if not self.host.strip():
            raise ConfigError("parameter 'host' must name an address, e.g. 127.0.0.1")
        integer("port", self.port, PORT_RANGE)
        integer("queue_depth", self.queue_depth, QUEUE_DEPTH_RANGE)


def integer(name: str, value: Any, value_range: tuple[int, int]) -> int:
    """``value`` as an integer inside ``value_range``, or ConfigError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, int):
        raise ConfigError(f"parameter '{name}' must be an integer, got {value!r}")
    lo, hi = value_range
    if not lo <= value <= hi:
        raise ConfigError(f"parameter '{name}' = {value} is outside [{lo}, {hi}]")
    return value


def declare_and_read(node: Node) -> BridgeSettings:
    """Declare every parameter on ``node`` and return the validated settings.

    Raises :class:`ConfigError` with a one-line message naming the parameter.
    """
    values = {name: declare(node, name, default, ptype, description, value_range)
              for name, (default, ptype, description, value_range) in PARAMETERS.items()}
    settings = BridgeSettings(**values)
    settings.validate()
    return settings
