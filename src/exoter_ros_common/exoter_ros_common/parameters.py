"""Typed, read-only node parameters with one-line errors naming the parameter."""

from __future__ import annotations

import difflib
import math
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.exceptions import ParameterException
from rclpy.node import Node

from exoter_core.config import ConfigError

DOUBLE = ParameterType.PARAMETER_DOUBLE
INTEGER = ParameterType.PARAMETER_INTEGER
BOOL = ParameterType.PARAMETER_BOOL
STRING = ParameterType.PARAMETER_STRING


def descriptor(name: str, ptype: int, description: str,
               value_range: tuple[float, float] | None = None) -> ParameterDescriptor:
    """A read-only descriptor; doubles accept integer literals (`-p x:=0`), checked later."""
    d = ParameterDescriptor(name=name, description=description, read_only=True)
    if ptype == DOUBLE:
        d.dynamic_typing = True
    else:
        d.type = ptype
    if value_range is not None:
        d.additional_constraints = f"a number in [{value_range[0]}, {value_range[1]}]"
    return d


def as_double(name: str, value: Any, value_range: tuple[float, float] | None = None) -> float:
    """``value`` as a finite float inside ``value_range``, or ConfigError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ConfigError(f"parameter '{name}' must be a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ConfigError(f"parameter '{name}' must be finite, got {value}")
    if value_range is not None and not value_range[0] <= value <= value_range[1]:
        raise ConfigError(
            f"parameter '{name}' = {value} is outside [{value_range[0]}, {value_range[1]}]")
    return value


def declare(node: Node, name: str, default: Any, ptype: int, description: str,
            value_range: tuple[float, float] | None = None) -> Any:
    """Declare one parameter and return its validated value (doubles as float)."""
    try:
        value = node.declare_parameter(
            name, default, descriptor(name, ptype, description, value_range)).value
    except ParameterException as exc:
        raise ConfigError(f"parameter '{name}': {exc}") from None
    return as_double(name, value, value_range) if ptype == DOUBLE else value


RCLPY_INTERNAL = ("start_type_description_service",)  # declared by rclpy on every node


def unknown_overrides(node: Node, siblings: tuple[Node, ...] = ()) -> str | None:
    """A warning naming the parameter overrides (``-p``, ``--params-file``) that ``node`` did
    not declare, which rclpy ignores silently (a misspelt ``-p hysterisis:=0.9`` would leave
    the default in force); None if there are none. ``siblings``: the other nodes of its
    process, whose parameters a process-wide ``-p`` also carries (not unknown, then)."""
    overrides = getattr(node, "_parameter_overrides", {})  # rclpy has no public view of them
    unknown = sorted(name for name in overrides if not node.has_parameter(name)
                     and not any(other.has_parameter(name) for other in siblings))
    if not unknown:
        return None
    known = sorted(n for n in node.get_parameters_by_prefix("") if n not in RCLPY_INTERNAL)
    hints = [f"{name} (did you mean {close[0]}?)" if (close := difflib.get_close_matches(
        name, known, n=1)) else name for name in unknown]
    return (f"unknown parameter(s) ignored: {', '.join(hints)}; this node's parameters: "
            f"{', '.join(known)}")
