"""Starting the recorder as its own process (as `ros2 run` would) and knowing it is ready.

For launchers (``exoter run``, tests, benchmarks)::

    rec = start_recorder(bag_dir, domain_id, log_path)
    wait_recording(rec, ["/clock", "/joint_states"])   # its subscriptions exist
    wait_matched(rec, ["/clock", "/joint_states"])     # ... and receive from a publisher
    ...
    rec.stop()   # SIGINT: the recorder finalizes the bag and exits 0

Messages published before DDS matched the recorder with their publisher are not recorded
(as with rosbag2), and discovery between two processes can take from 10 ms to over a
second on a loaded machine. With the lockstep simulation: start the recorder and the sim,
wait until the recorder is matched with the sim's publishers, then start the planner: the
sim holds t = 0 until the planner answers, so the bag has every tick of the sim's topics
from t = 0. The planner's own topics are recorded from the moment the recorder is matched
with them, which can be a few ticks after the sim starts moving.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Iterable
from pathlib import Path

from exoter_bringup.processes import NodeProcess, ParamValue, start_ros2_run

PACKAGE, EXECUTABLE = "exoter_bag", "exoter_recorder"


def start_recorder(bag_dir: str | Path, domain_id: int, log_path: str | Path,
                   **params: ParamValue) -> NodeProcess:
    """Start ``exoter_recorder`` with ``bag_dir`` and further parameters."""
    return start_ros2_run(PACKAGE, EXECUTABLE, {"bag_dir": str(bag_dir), **params}, domain_id,
                          log_path)


def recording_topics(proc: NodeProcess) -> set[str]:
    """The topics the recorder has subscribed to so far (from its log)."""
    return set(re.findall(r"recording (\S+) \[", proc.output()))


def matched_topics(proc: NodeProcess, node: str | None = None) -> set[str]:
    """The topics on which a node (the recorder, a listener) has been matched with a publisher
    (its ``matched TOPIC: N publisher(s)`` log lines; with ``node``, only the lines of that
    node's logger: a process may run several nodes)."""
    who = rf"\[{re.escape(node)}\]: " if node else ""
    return set(re.findall(who + r"matched (\S+): \d+ publisher", proc.output()))


def matched_counts(proc: NodeProcess, node: str, of: str = "publisher") -> dict[str, int]:
    """Per topic, the most publishers (``of="subscription"``: subscriptions) ``node`` has
    said it matched (its ``matched TOPIC: N publisher(s)`` lines, those of its logger
    only)."""
    counts: dict[str, int] = {}
    for topic, n in re.findall(rf"\[{re.escape(node)}\]: matched (\S+): (\d+) {of}",
                               proc.output()):
        counts[topic] = max(counts.get(topic, 0), int(n))
    return counts


def _wait(proc: NodeProcess, topics: Iterable[str], seen: Callable[[NodeProcess], set[str]],
          what: str, timeout: float) -> None:
    wanted = set(topics)
    deadline = time.monotonic() + timeout
    while not wanted <= seen(proc):
        if proc.poll() is not None:
            raise AssertionError(f"the recorder exited ({proc.returncode}):\n{proc.output()}")
        if time.monotonic() > deadline:
            missing = sorted(wanted - seen(proc))
            raise AssertionError(f"the recorder was not {what} {', '.join(missing)} within "
                                 f"{timeout} s:\n{proc.output()}")
        time.sleep(0.05)


def wait_recording(proc: NodeProcess, topics: Iterable[str], timeout: float = 30.0) -> None:
    """Wait until the recorder subscribes to every one of ``topics``; AssertionError if it
    exits or the time runs out."""
    _wait(proc, topics, recording_topics, "subscribed to", timeout)


def wait_matched(proc: NodeProcess, topics: Iterable[str], timeout: float = 30.0) -> None:
    """Wait until the recorder is matched with a publisher of every one of ``topics``."""
    _wait(proc, topics, matched_topics, "matched on", timeout)
