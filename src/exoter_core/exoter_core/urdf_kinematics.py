"""A URDF's joints and the transform of each at given joint positions, as robot_state_publisher
gives them (ROS-free): what the state publisher node puts on /tf from /joint_states.

Each joint's transform, parent link to child link, is its origin (``xyz``, then ``rpy`` as
fixed-axis roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll)) followed by the joint's motion
about (revolute, continuous) or along (prismatic) its unit ``axis``. A mimic joint moves as
``multiplier x source + offset`` (the rover description's remote centre of motion, Eqs. 21-22
of the paper's wheel walking, is one). Fixed joints do not move: robot_state_publisher puts
them on /tf_static.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping
from dataclasses import dataclass

Vector = tuple[float, float, float]
Quaternion = tuple[float, float, float, float]  # x, y, z, w

MOVING = ("revolute", "continuous", "prismatic")
KINDS = (*MOVING, "fixed")


class UrdfError(ValueError):
    """A URDF this module cannot read (one line, naming the problem)."""


@dataclass(frozen=True)
class UrdfJoint:
    name: str
    kind: str  # one of KINDS
    parent: str
    child: str
    xyz: Vector
    rpy: Vector
    axis: Vector  # unit
    mimic: tuple[str, float, float] | None = None  # (source joint, multiplier, offset)


@dataclass(frozen=True)
class JointTransform:
    """parent -> child at the joint's position."""

    joint: str
    parent: str
    child: str
    translation: Vector
    rotation: Quaternion


def _floats(text: str | None, default: Vector, what: str) -> Vector:
    if text is None:
        return default
    try:
        values = tuple(float(v) for v in text.split())
    except ValueError:
        raise UrdfError(f"{what}: {text!r} is not three numbers") from None
    if len(values) != 3 or not all(math.isfinite(v) for v in values):
        raise UrdfError(f"{what}: {text!r} is not three finite numbers")
    return values[0], values[1], values[2]


def parse_joints(urdf: str) -> list[UrdfJoint]:
    """The joints of a URDF text, in its order; UrdfError for what cannot be read."""
    try:
        root = ET.fromstring(urdf)
    except ET.ParseError as exc:
        raise UrdfError(f"not valid URDF XML: {exc}") from None
    if root.tag != "robot":
        raise UrdfError(f"the root element is <{root.tag}>, not <robot>")
    out = []
    for j in root.iter("joint"):
        name, kind = j.get("name"), j.get("type")
        where = f"joint {name!r}"
        if not name or kind not in KINDS:
            raise UrdfError(f"{where}: type {kind!r} is not one of {list(KINDS)}")
        parent, child = j.find("parent"), j.find("child")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise UrdfError(f"{where}: needs <parent link=...> and <child link=...>")
        origin = j.find("origin")
        xyz = _floats(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0),
                      f"{where} origin xyz")
        rpy = _floats(origin.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0),
                      f"{where} origin rpy")
        axis_el = j.find("axis")
        axis = _floats(axis_el.get("xyz") if axis_el is not None else None, (1.0, 0.0, 0.0),
                       f"{where} axis")
        norm = math.sqrt(sum(a * a for a in axis))
        if kind != "fixed" and norm == 0.0:
            raise UrdfError(f"{where}: a zero axis")
        axis = (axis[0] / norm, axis[1] / norm, axis[2] / norm) if norm else axis
        mimic_el = j.find("mimic")
        mimic = None
        if mimic_el is not None:
            try:
                mimic = (str(mimic_el.get("joint")), float(mimic_el.get("multiplier", "1")),
                         float(mimic_el.get("offset", "0")))
            except ValueError:
                raise UrdfError(f"{where}: a mimic multiplier or offset is not a number") \
                    from None
        out.append(UrdfJoint(name, kind, str(parent.get("link")), str(child.get("link")),
                             xyz, rpy, axis, mimic))
    return out


def _rpy_quaternion(r: float, p: float, y: float) -> Quaternion:
    cr, sr = math.cos(r / 2), math.sin(r / 2)
    cp, sp = math.cos(p / 2), math.sin(p / 2)
    cy, sy = math.cos(y / 2), math.sin(y / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy)


def _multiply(a: Quaternion, b: Quaternion) -> Quaternion:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by, aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw, aw * bw - ax * bx - ay * by - az * bz)


def _rotate(q: Quaternion, v: Vector) -> Vector:
    x, y, z, w = q
    vx, vy, vz = v
    # v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    return (vx + 2 * (w * cx + y * cz - z * cy), vy + 2 * (w * cy + z * cx - x * cz),
            vz + 2 * (w * cz + x * cy - y * cx))


def joint_transform(joint: UrdfJoint, position: float = 0.0) -> JointTransform:
    """parent -> child of ``joint`` at ``position`` (rad or m; ignored for a fixed joint)."""
    origin = _rpy_quaternion(*joint.rpy)
    translation, rotation = joint.xyz, origin
    if joint.kind in ("revolute", "continuous"):
        s, c = math.sin(position / 2), math.cos(position / 2)
        ax, ay, az = joint.axis
        rotation = _multiply(origin, (ax * s, ay * s, az * s, c))
    elif joint.kind == "prismatic":
        dx, dy, dz = _rotate(origin, tuple(a * position for a in joint.axis))  # type: ignore[arg-type]
        translation = (joint.xyz[0] + dx, joint.xyz[1] + dy, joint.xyz[2] + dz)
    return JointTransform(joint.name, joint.parent, joint.child, translation, rotation)


def moving_transforms(joints: list[UrdfJoint], positions: Mapping[str, float]
                      ) -> list[JointTransform]:
    """The transforms of the moving joints whose position is known (given, or its mimic
    source given), in the URDF's order; a non-finite position is left out."""
    out = []
    for j in joints:
        if j.kind not in MOVING:
            continue
        if j.mimic is not None and j.name not in positions:
            source, multiplier, offset = j.mimic
            if source not in positions:
                continue
            q = multiplier * positions[source] + offset
        elif j.name in positions:
            q = positions[j.name]
        else:
            continue
        if math.isfinite(q):
            out.append(joint_transform(j, q))
    return out


def fixed_transforms(joints: list[UrdfJoint]) -> list[JointTransform]:
    """The transforms of the fixed joints (robot_state_publisher's /tf_static)."""
    return [joint_transform(j) for j in joints if j.kind == "fixed"]
