"""Full message definitions for ``ros2msg`` schemas, as rosbag2 builds them.

rosbag2 (``rosbag2_cpp::LocalMessageDefinitionSource``) stores, per message type, the type's
``.msg`` text followed by every type it depends on, depth first, each dependency once, in the
sorted order of the field types of the message that names it first::

    <text of pkg/msg/Type.msg>
    ================================================================================
    MSG: other_pkg/Dependency
    <text of other_pkg/msg/Dependency.msg>
    ...

The ``.msg`` files are read from ``<prefix>/share/<pkg>/msg/`` under the AMENT_PREFIX_PATH
prefixes (the venv prefix holds those of the PyPI ROS wheels), then under ``sys.prefix``.
A type without a ``.msg`` file falls back to its ``.idl`` files (encoding ``ros2idl``), as in
rosbag2; a type with neither gets encoding ``unknown`` and an empty definition.
"""

from __future__ import annotations

import functools
import os
import re
import sys
from pathlib import Path

DELIMITER = "=" * 80 + "\n"
MSG_ENCODING = "ros2msg"
IDL_ENCODING = "ros2idl"
UNKNOWN_ENCODING = "unknown"
MAX_DEPTH = 50

# The first word of each line that is a type ("foo_msgs/Bar" in "foo_msgs/Bar[] bar"):
# rosbag2's MSG_FIELD_TYPE_REGEX, which skips comments and blank lines.
_MSG_FIELD_TYPE = re.compile(r"(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+")
_IDL_INCLUDE = re.compile(r'(?:^|\n)#include\s+(?:"|<)([a-zA-Z0-9_/]+)\.idl(?:"|>)')
_PRIMITIVES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16",
    "int32", "uint32", "int64", "uint64", "string", "wstring",
})
_NAME = r"[a-zA-Z][a-zA-Z0-9_]*"
_TYPE_2 = re.compile(rf"^({_NAME})/({_NAME})$")
_TYPE_3 = re.compile(rf"^({_NAME})/({_NAME})/({_NAME})$")


class DefinitionNotFound(LookupError):
    """No definition file for a type under any prefix."""


def share_prefixes() -> list[Path]:
    """The prefixes searched for ``share/<pkg>/``: AMENT_PREFIX_PATH, then sys.prefix."""
    prefixes = [Path(p) for p in os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep) if p]
    if Path(sys.prefix) not in prefixes:
        prefixes.append(Path(sys.prefix))
    return prefixes


def _split_type(type_name: str) -> tuple[str, str, str]:
    """``pkg/Type`` or ``pkg/msg/Type`` -> (pkg, msg, Type); ValueError otherwise."""
    if m := _TYPE_2.match(type_name):
        return m.group(1), "msg", m.group(2)
    if m := _TYPE_3.match(type_name):
        return m.group(1), m.group(2), m.group(3)
    raise ValueError(f"not a ROS message type name: {type_name!r}")


@functools.lru_cache(maxsize=512)
def _read_definition(type_name: str, extension: str, prefixes: tuple[Path, ...]) -> str:
    pkg, namespace, name = _split_type(type_name)
    for prefix in prefixes:
        path = prefix / "share" / pkg / namespace / f"{name}{extension}"
        if path.is_file():
            return path.read_text(encoding="utf-8")
    raise DefinitionNotFound(type_name)


def _dependencies(text: str, extension: str, package: str) -> list[str]:
    """The types a definition refers to, sorted (rosbag2 keeps them in a std::set)."""
    deps: set[str] = set()
    if extension == ".msg":
        for field_type in _MSG_FIELD_TYPE.findall(text):
            if field_type in _PRIMITIVES:
                continue
            deps.add(field_type if "/" in field_type else f"{package}/{field_type}")
    else:
        deps.update(_IDL_INCLUDE.findall(text))
    return sorted(deps)


def _full_text(root: str, extension: str, prefixes: tuple[Path, ...]) -> str:
    seen: set[str] = set()
    label = "MSG: " if extension == ".msg" else "IDL: "

    def append(type_name: str, depth: int) -> str:
        if depth <= 0:
            raise ValueError(f"message definitions nest too deep resolving {root}")
        text = _read_definition(type_name, extension, prefixes)
        result = text
        for dep in _dependencies(text, extension, _split_type(type_name)[0]):
            if dep not in seen:
                seen.add(dep)
                result += "\n" + DELIMITER + label + dep + "\n" + append(dep, depth - 1)
        return result

    if extension == ".msg":
        return append(root, MAX_DEPTH)
    return DELIMITER + label + root + "\n" + append(root, MAX_DEPTH)


def full_definition(type_name: str) -> tuple[str, str]:
    """(schema encoding, full definition text) of ``pkg/msg/Type``, as rosbag2 writes them."""
    prefixes = tuple(share_prefixes())
    for extension, encoding in ((".msg", MSG_ENCODING), (".idl", IDL_ENCODING)):
        try:
            return encoding, _full_text(type_name, extension, prefixes)
        except DefinitionNotFound:
            continue
        except ValueError:  # a malformed type name
            break
    return UNKNOWN_ENCODING, ""
