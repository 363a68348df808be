"""The camera of the rendered video (ROS-free): OpenGL-style view and projection matrices
(as pybullet takes them), projection of world points to pixels, the projection of a
sub-window of the image (to render only the part the rover covers), and the chase camera that
follows the rover.

Conventions: the eye looks along its -z axis; eye depth = -z_eye (> 0 in front); pixel
(column, row) with row 0 at the top, pixel centres at +0.5; normalised device coordinates
x, y in [-1, 1] over the image, y up.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

UP = np.array([0.0, 0.0, 1.0])


def look_at(eye: Sequence[float], target: Sequence[float],
            up: Sequence[float] = (0.0, 0.0, 1.0)) -> np.ndarray:
    """The 4 x 4 world-to-eye matrix of an eye at ``eye`` looking at ``target``."""
    eye_v, target_v, up_v = (np.asarray(a, float) for a in (eye, target, up))
    f = target_v - eye_v
    f /= np.linalg.norm(f)
    s = np.cross(f, up_v)
    if np.linalg.norm(s) < 1e-9:  # looking along up: any side will do
        s = np.cross(f, np.array([1.0, 0.0, 0.0]))
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = s, u, -f
    view[:3, 3] = -view[:3, :3] @ eye_v
    return view


def perspective(fovy_deg: float, aspect: float, near: float, far: float) -> np.ndarray:
    """The 4 x 4 OpenGL projection matrix (vertical field of view ``fovy_deg``)."""
    t = 1.0 / math.tan(math.radians(fovy_deg) / 2.0)
    return np.array([[t / aspect, 0.0, 0.0, 0.0],
                     [0.0, t, 0.0, 0.0],
                     [0.0, 0.0, (far + near) / (near - far), 2.0 * far * near / (near - far)],
                     [0.0, 0.0, -1.0, 0.0]])


def times(rows: np.ndarray, m: np.ndarray) -> np.ndarray:
    """``rows @ m`` for many rows (N x 3) and a small matrix (3 x k, or a 3-vector), without
    BLAS: its threads would spin on the cores the solids' worker and ffmpeg need."""
    m = np.asarray(m, float)
    x, y, z = rows[:, 0], rows[:, 1], rows[:, 2]
    if m.ndim == 1:
        return x * m[0] + y * m[1] + z * m[2]
    return np.stack([x * m[0, j] + y * m[1, j] + z * m[2, j] for j in range(m.shape[1])],
                    axis=1)


def gl_list(m: np.ndarray) -> list[float]:
    """A 4 x 4 matrix as the 16 column-major floats pybullet takes."""
    return [float(v) for v in m.T.ravel()]


@dataclass(frozen=True)
class Camera:
    """A pinhole camera: world-to-eye ``view``, ``proj``ection, image size, clip planes."""

    view: np.ndarray
    proj: np.ndarray
    width: int
    height: int
    near: float
    far: float

    @property
    def eye(self) -> np.ndarray:
        """The eye's position in the world."""
        r, t = self.view[:3, :3], self.view[:3, 3]
        return -r.T @ t

    @property
    def focal_px(self) -> float:
        """Pixels per unit of (lateral offset / depth), vertically."""
        return float(self.proj[1, 1] * self.height / 2.0)

    def to_eye(self, points: np.ndarray) -> np.ndarray:
        """World points (N x 3) in eye coordinates (N x 3)."""
        p = np.asarray(points, float).reshape(-1, 3)
        return times(p, self.view[:3, :3].T) + self.view[:3, 3]

    def eye_to_pixels(self, eye_pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Eye points (N x 3, in front of the eye) -> (pixel coordinates N x 2, eye depth N)."""
        e = np.asarray(eye_pts, float).reshape(-1, 3)
        depth = -e[:, 2]
        safe = np.where(np.abs(depth) < 1e-12, 1e-12, depth)
        x_ndc = (self.proj[0, 0] * e[:, 0] + self.proj[0, 2] * e[:, 2]) / safe
        y_ndc = (self.proj[1, 1] * e[:, 1] + self.proj[1, 2] * e[:, 2]) / safe
        px = np.column_stack(((x_ndc + 1.0) * 0.5 * self.width,
                              (1.0 - y_ndc) * 0.5 * self.height))
        return px, depth

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (N x 3) -> (pixel coordinates N x 2, eye depth N); a depth below
        ``near`` means behind the near plane (the pixels are then meaningless)."""
        return self.eye_to_pixels(self.to_eye(points))

    def window_proj(self, x0: int, y0: int, x1: int, y1: int) -> np.ndarray:
        """The projection whose image is the pixels [x0, x1) x [y0, y1) of this one's."""
        a, b = 2.0 * x0 / self.width - 1.0, 2.0 * x1 / self.width - 1.0
        top, bottom = 1.0 - 2.0 * y0 / self.height, 1.0 - 2.0 * y1 / self.height
        m = np.eye(4)
        m[0, 0], m[0, 3] = 2.0 / (b - a), -(a + b) / (b - a)
        m[1, 1], m[1, 3] = 2.0 / (top - bottom), -(top + bottom) / (top - bottom)
        return m @ self.proj

    def pixel_rays(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        """World directions (N x 3) through pixel coordinates (xs, ys), scaled so that a
        step of 1 along one is a step of 1 in eye depth (ray parameter = eye depth)."""
        x_ndc = 2.0 * np.asarray(xs, float) / self.width - 1.0
        y_ndc = 1.0 - 2.0 * np.asarray(ys, float) / self.height
        ex = (x_ndc + self.proj[0, 2]) / self.proj[0, 0]
        ey = (y_ndc + self.proj[1, 2]) / self.proj[1, 1]
        d_eye = np.column_stack((ex, ey, -np.ones_like(ex)))
        return times(d_eye, self.view[:3, :3])  # R^T applied to each row

    def linear_depth(self, buffer: np.ndarray) -> np.ndarray:
        """Eye depth from a depth buffer in [0, 1] (pybullet's; 1 = nothing drawn)."""
        n, f = self.near, self.far
        return f * n / (f - (f - n) * np.asarray(buffer, np.float64))


@dataclass(frozen=True)
class ChaseSettings:
    """Where the chase camera sits relative to the rover (its smoothed pose)."""

    distance_m: float = 2.1  # from the target
    elevation_deg: float = 27.0  # above the horizontal
    azimuth_deg: float = 230.0  # from the rover's heading, counter-clockwise (180 = behind)
    target_up_m: float = -0.05  # the target point relative to base_link, vertically
    fovy_deg: float = 45.0
    near_m: float = 0.05
    far_m: float = 80.0
    position_tau_s: float = 0.4  # smoothing time constants (simulated time)
    heading_tau_s: float = 2.5


class ChaseCamera:
    """A camera behind and to the side of the rover, above it, following its true pose with
    first-order smoothing (so the wheel-walking gait's sway does not shake the picture).
    Deterministic: it depends only on the poses and times it is given."""

    def __init__(self, width: int, height: int, settings: ChaseSettings | None = None) -> None:
        self.width, self.height = width, height
        self.s = settings or ChaseSettings()
        self._target: np.ndarray | None = None
        self._heading = 0.0
        self._t: float | None = None
        self.proj = perspective(self.s.fovy_deg, width / height, self.s.near_m, self.s.far_m)

    def update(self, t_s: float, position: Sequence[float], heading_rad: float) -> Camera:
        """The camera at time ``t_s`` for the rover at ``position`` heading ``heading_rad``."""
        p = np.asarray(position, float) + np.array([0.0, 0.0, self.s.target_up_m])
        if self._target is None or self._t is None:
            self._target, self._heading = p, heading_rad
        else:
            dt = max(0.0, t_s - self._t)
            a_p = 1.0 - math.exp(-dt / self.s.position_tau_s) if self.s.position_tau_s > 0 else 1
            a_h = 1.0 - math.exp(-dt / self.s.heading_tau_s) if self.s.heading_tau_s > 0 else 1
            self._target = self._target + a_p * (p - self._target)
            dh = math.atan2(math.sin(heading_rad - self._heading),
                            math.cos(heading_rad - self._heading))
            self._heading += a_h * dh
        self._t = t_s
        az = self._heading + math.radians(self.s.azimuth_deg)
        el = math.radians(self.s.elevation_deg)
        d = self.s.distance_m
        offset = np.array([d * math.cos(el) * math.cos(az), d * math.cos(el) * math.sin(az),
                           d * math.sin(el)])
        view = look_at(self._target + offset, self._target)
        return Camera(view, self.proj, self.width, self.height, self.s.near_m, self.s.far_m)
