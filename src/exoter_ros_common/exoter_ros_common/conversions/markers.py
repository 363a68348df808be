"""``visualization_msgs/MarkerArray`` from the viewers' shapes (:mod:`exoter_core.world.scene`).

Every marker is in ``odom`` (REP-105: the world frame of the simulation) with an absolute pose,
so a viewer needs no TF (there is no ``tf2_msgs`` wheel for the PyPI ROS here). Markers of one
array share a namespace; a shape's id is its index in a stable order (the rover's links in the
URDF's order, the course's slabs along the course), so each republication replaces the last
(action ADD with the same ns and id), and lifetime 0 keeps a marker until it is replaced.
The first marker of a republished path array is a DELETEALL, so a stretch that no longer
exists does not linger.
"""

from __future__ import annotations

from collections.abc import Sequence

from builtin_interfaces.msg import Time
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker, MarkerArray

from exoter_core.world.scene import PathTrace, Shape
from exoter_ros_common.stamps import to_stamp

ODOM_FRAME = "odom"
_KINDS = {"box": Marker.CUBE, "cylinder": Marker.CYLINDER, "text": Marker.TEXT_VIEW_FACING}


def _colour(rgba: Sequence[float]) -> ColorRGBA:
    r, g, b, a = (float(v) for v in rgba)
    return ColorRGBA(r=r, g=g, b=b, a=a)


def _fill(m: Marker, shape: Shape, ns: str, marker_id: int, stamp: Time) -> Marker:
    m.header.frame_id = ODOM_FRAME
    m.header.stamp = stamp
    m.ns = ns
    m.id = marker_id
    m.type = _KINDS[shape.kind]
    m.action = Marker.ADD
    p, q, c = m.pose.position, m.pose.orientation, m.color
    p.x, p.y, p.z = (float(v) for v in shape.position)
    q.x, q.y, q.z, q.w = (float(v) for v in shape.orientation_xyzw)
    m.scale.x, m.scale.y, m.scale.z = (float(v) for v in shape.scale)
    c.r, c.g, c.b, c.a = (float(v) for v in shape.rgba)
    m.text = shape.text
    m.frame_locked = False
    return m


def shape_marker(shape: Shape, ns: str, marker_id: int, t: float) -> Marker:
    return _fill(Marker(), shape, ns, marker_id, to_stamp(t))


def _shape_ns(shape: Shape, ns: str) -> str:
    return f"{ns}_labels" if shape.kind == "text" else ns


def shapes_msg(shapes: Sequence[Shape], ns: str, t: float) -> MarkerArray:
    """One marker per shape, ids in order; text shapes get the namespace ``<ns>_labels``."""
    return MarkerArray(markers=[shape_marker(s, _shape_ns(s, ns), k, t)
                                for k, s in enumerate(shapes)])


class ShapesMessage:
    """:func:`shapes_msg` for a publisher that sends the same shapes again and again (the
    rover's links at 10 Hz): its markers are kept and refilled, which gives the same message
    for a sixth of the cost (constructing a ``Marker`` is most of it: 1 ms for the rover's 22).
    The message returned is valid until the next call (rclpy serializes it when it is
    published)."""

    def __init__(self, ns: str) -> None:
        self._ns = ns
        self._msg = MarkerArray()
        self._markers: list[Marker] = []

    def __call__(self, shapes: Sequence[Shape], t: float) -> MarkerArray:
        while len(self._markers) < len(shapes):
            self._markers.append(Marker())
        del self._markers[len(shapes):]
        stamp = to_stamp(t)  # one stamp object, shared by the headers
        for k, (m, s) in enumerate(zip(self._markers, shapes, strict=True)):
            _fill(m, s, _shape_ns(s, self._ns), k, stamp)
        self._msg.markers = self._markers
        return self._msg


def path_msg(trace: PathTrace, t: float, line_width_m: float, ns: str = "path") -> MarkerArray:
    """The path so far: a DELETEALL, then a LINE_STRIP per stretch of one mode, coloured by
    the mode (:mod:`exoter_core.palette`)."""
    clear = Marker(action=Marker.DELETEALL, ns=ns)
    clear.header.frame_id = ODOM_FRAME
    clear.header.stamp = to_stamp(t)
    markers = [clear]
    for k, (mode, points) in enumerate(trace.stretches()):
        if len(points) < 2:
            continue
        m = Marker(ns=ns, id=k, type=Marker.LINE_STRIP, action=Marker.ADD)
        m.header.frame_id = ODOM_FRAME
        m.header.stamp = to_stamp(t)
        m.pose.orientation.w = 1.0
        m.scale.x = float(line_width_m)
        m.color = _colour(PathTrace.colour(mode))
        m.points = [Point(x=float(x), y=float(y), z=float(z)) for x, y, z in points]
        m.text = mode
        markers.append(m)
    return MarkerArray(markers=markers)
