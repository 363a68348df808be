"""Poses and rotations in the odometry frame (REP-105 ``odom``, REP-103 axes): planar poses
shared by the sensor models, the estimator and the selector, and the quaternion helpers
(x, y, z, w, Hamilton product) of the simulation, the viewers' shapes and the renderer."""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Pose2D:
    """Body pose in the odometry frame (x, y in m, yaw in rad)."""

    x: float
    y: float
    yaw: float

    @classmethod
    def from_pose(cls, position: Sequence[float], quat_xyzw: Sequence[float]) -> Pose2D:
        """The planar part of a 3-D pose (position, orientation quaternion x, y, z, w)."""
        x, y, z, w = (float(v) for v in quat_xyzw)
        return cls(float(position[0]), float(position[1]), yaw_of((x, y, z, w)))

    def point(self, bx: float, by: float) -> tuple[float, float]:
        """A point given in base_link (x forward, y left), in the odometry frame."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return self.x + c * bx - s * by, self.y + s * bx + c * by


def yaw_of(quat_xyzw: Sequence[float]) -> float:
    """The heading (yaw about z) of an orientation quaternion (x, y, z, w)."""
    x, y, z, w = (float(v) for v in quat_xyzw)
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def rotate(quat_xyzw: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``v`` rotated by the unit quaternion ``quat_xyzw``: one (4,) and (3,), or batches (n, 4)
    and (n, 3)."""
    q = np.asarray(quat_xyzw, float)
    v = np.asarray(v, float)
    if q.size == 4 and v.size == 3 and q.ndim == v.ndim:  # one vector: the same operations
        # as np.cross below, in scalars (numpy's per-call cost is most of the work here)
        x, y, z, w = q.ravel().tolist()
        a, b, c = v.ravel().tolist()
        t0, t1, t2 = 2.0 * (y * c - z * b), 2.0 * (z * a - x * c), 2.0 * (x * b - y * a)
        return np.array([a + w * t0 + (y * t2 - z * t1), b + w * t1 + (z * t0 - x * t2),
                         c + w * t2 + (x * t1 - y * t0)]).reshape(v.shape)
    u, w = q[..., :3], q[..., 3:4]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def quat_multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """The Hamilton product ``a * b`` (rotate by ``b``, then by ``a``)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return np.array([aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx,
                     aw * bz + ax * by - ay * bx + az * bw,
                     aw * bw - ax * bx - ay * by - az * bz])


def quat_conjugate(q: np.ndarray) -> np.ndarray:
    """The inverse rotation of a unit quaternion (batches too)."""
    return np.asarray(q, float) * np.array([-1.0, -1.0, -1.0, 1.0])


def quat_from_rpy(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """xyzw of R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF's and REP-103's convention)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return np.array([sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                     cr * cp * sy - sr * sp * cy, cr * cp * cy + sr * sp * sy])


def rotation_matrix(quat_xyzw: Iterable[float]) -> np.ndarray:
    """The rotation matrix of a quaternion (x, y, z, w), normalised; identity if it is zero."""
    x, y, z, w = (float(v) for v in quat_xyzw)
    n = x * x + y * y + z * z + w * w
    if n < 1e-12:
        return np.eye(3)
    s = 2.0 / n
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ])
