"""Nodes that share a process (exoter_node_container): its name, its parameter file, and
telling its nodes apart in its log (ROS-free).

Every line a node logs carries its logger's name (``[INFO] [stamp] [exoter_planner]: ...``),
and a node whose callback raised is named ``[exoter_planner] error: crashed: ...``
(exoter_ros_common.node_main.run_nodes); lines without a node's name (a traceback, a
library's banner) belong to every node of the process.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from pathlib import Path

import yaml

from exoter_bringup.processes import ParamValue

CONTAINER_PACKAGE = "exoter_bringup"
CONTAINER_EXECUTABLE = "exoter_node_container"
LABEL_SEPARATOR = "+"


def process_label(names: list[str]) -> str:
    """A process's name in the run's logs: its node, or its nodes joined by '+'."""
    return LABEL_SEPARATOR.join(names)


def write_parameter_file(path: Path, params: Mapping[str, Mapping[str, ParamValue]]) -> None:
    """A ``--params-file`` with a section per node (``/**/<node>: ros__parameters:``)."""
    data = {f"/**/{name}": {"ros__parameters": {k: list(v) if isinstance(v, tuple) else v
                                                for k, v in values.items()}}
            for name, values in params.items()}
    path.write_text(yaml.safe_dump(data, sort_keys=False))


def _tag(name: str) -> re.Pattern[str]:
    return re.compile(rf"\[{re.escape(name)}\](:| error:)")


def node_of_line(line: str, names: list[str]) -> str | None:
    """The node of ``names`` a log line names (None: none of them, or more than one)."""
    found = [n for n in names if _tag(n).search(line)]
    return found[0] if len(found) == 1 else None


def node_lines(text: str, name: str, shared: bool = True) -> str:
    """The lines of a process's log that are ``name``'s: those naming it and those naming no
    node (all of them for a process of its own)."""
    if not shared:
        return text
    tagged = re.compile(r"^\[[A-Z]+\] \[[0-9.]+\] \[[^\]]+\]:|^\[[^\]]+\] error:")
    keep = [line for line in text.splitlines(keepends=True)
            if _tag(name).search(line) or not tagged.search(line)]
    return "".join(keep)


def blamed_node(text: str, names: list[str], exit_code: int) -> str | None:
    """The node a dead process's log blames: the last one that said ``[node] error:``;
    else, if the process exited with an error code (not a signal: a node's earlier error line
    says nothing of who was killed), the last that logged an error or fatal line; None if
    none did."""
    patterns = [r"^\[({})\] error:"]
    if exit_code > 0:
        patterns.append(r"^\[(?:ERROR|FATAL)\] \[[0-9.]+\] \[({})\]:")
    for pattern in patterns:
        regex = re.compile(pattern.format("|".join(re.escape(n) for n in names)), re.M)
        hits = regex.findall(text)
        if hits:
            return str(hits[-1])
    return None


def split_process_log(process_log: Path, node_logs: Mapping[str, Path]) -> None:
    """Write each node's lines of a shared process's log into its own log."""
    try:
        text = process_log.read_text(errors="replace")
    except OSError:
        return
    for name, path in node_logs.items():
        if path != process_log:
            path.write_text(node_lines(text, name))
