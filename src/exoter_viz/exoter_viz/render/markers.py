"""The markers a viewer holds, as plain values (ROS-free): what arrived on the marker topics
with visualization_msgs/Marker's semantics applied.

A :class:`MarkerStore` keeps the markers of one topic by (namespace, id), as RViz and
Foxglove do: ADD (= MODIFY) replaces the marker of its key, DELETE removes it, DELETEALL
removes every marker of its namespace (all of them when the namespace is empty), and a marker
with a lifetime > 0 expires that long after it arrived. Poses are taken in the marker's
frame as the world frame (the project publishes every marker in ``odom`` with absolute poses:
no TF is needed, and none is read).
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import numpy as np

from exoter_core.geometry import rotation_matrix

# visualization_msgs/Marker type and action constants
ARROW, CUBE, SPHERE, CYLINDER, LINE_STRIP, LINE_LIST = 0, 1, 2, 3, 4, 5
CUBE_LIST, SPHERE_LIST, POINTS, TEXT_VIEW_FACING, MESH_RESOURCE, TRIANGLE_LIST = \
    6, 7, 8, 9, 10, 11
ADD, DELETE, DELETEALL = 0, 2, 3
SOLIDS = frozenset({CUBE, SPHERE, CYLINDER})
LINES = frozenset({LINE_STRIP, LINE_LIST})
TYPE_NAMES = {ARROW: "ARROW", CUBE: "CUBE", SPHERE: "SPHERE", CYLINDER: "CYLINDER",
              LINE_STRIP: "LINE_STRIP", LINE_LIST: "LINE_LIST", CUBE_LIST: "CUBE_LIST",
              SPHERE_LIST: "SPHERE_LIST", POINTS: "POINTS",
              TEXT_VIEW_FACING: "TEXT_VIEW_FACING", MESH_RESOURCE: "MESH_RESOURCE",
              TRIANGLE_LIST: "TRIANGLE_LIST"}

Key = tuple[str, int]


@dataclass(frozen=True)
class Marker:
    """One marker: pose in the world (position, orientation xyzw), scale, colour (0-1 rgba);
    ``points`` (N x 3) and ``colors`` (N x 4, or None) for lines; ``text`` for labels;
    ``expires_ns``: the log time it expires at (None: never)."""

    ns: str
    id: int
    type: int
    action: int
    position: tuple[float, float, float]
    orientation: tuple[float, float, float, float]
    scale: tuple[float, float, float]
    rgba: tuple[float, float, float, float]
    points: np.ndarray | None = None
    colors: np.ndarray | None = None
    text: str = ""
    lifetime_ns: int = 0
    expires_ns: int | None = None

    @property
    def key(self) -> Key:
        """(ns, id): what identifies the marker in its topic."""
        return (self.ns, self.id)

    def rotation(self) -> np.ndarray:
        """The 3 x 3 rotation matrix of the orientation (normalised; identity if zero)."""
        return rotation_matrix(self.orientation)


class MarkerStore:
    """The markers of one topic, by (ns, id); see the module docstring."""

    def __init__(self) -> None:
        self._markers: dict[Key, Marker] = {}
        self.version = 0  # counts the changes (a renderer redraws what changed)

    def __len__(self) -> int:
        return len(self._markers)

    def __iter__(self) -> Iterator[Marker]:
        return iter(self._markers.values())

    def get(self, key: Key) -> Marker | None:
        """The marker of ``key``, None if there is none."""
        return self._markers.get(key)

    def apply(self, markers: Iterable[Marker], log_time_ns: int) -> None:
        """Apply one MarkerArray's markers, in order, received at ``log_time_ns``."""
        for m in markers:
            self.version += 1
            if m.action == DELETEALL:
                if m.ns:
                    for key in [k for k in self._markers if k[0] == m.ns]:
                        del self._markers[key]
                else:
                    self._markers.clear()
            elif m.action == DELETE:
                self._markers.pop(m.key, None)
            elif m.action == ADD:
                if m.lifetime_ns > 0:
                    m = _with_expiry(m, log_time_ns + m.lifetime_ns)
                self._markers[m.key] = m
            # other actions (none defined) are ignored, as the viewers do

    def expire(self, now_ns: int) -> None:
        """Drop the markers whose lifetime is over at ``now_ns``."""
        gone = [k for k, m in self._markers.items()
                if m.expires_ns is not None and m.expires_ns < now_ns]
        for key in gone:
            del self._markers[key]
        if gone:
            self.version += 1


def _with_expiry(m: Marker, expires_ns: int) -> Marker:
    return Marker(m.ns, m.id, m.type, m.action, m.position, m.orientation, m.scale, m.rgba,
                  m.points, m.colors, m.text, m.lifetime_ns, expires_ns)
