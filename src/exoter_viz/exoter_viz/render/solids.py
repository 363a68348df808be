"""The solid markers (CUBE, SPHERE, CYLINDER) as pybullet visual-only bodies, drawn by pybullet's
software TinyRenderer in DIRECT mode (no display, no GPU; ROS-free).

One body per marker key, created when the key is first seen (again when its shape or size
changes), moved with ``resetBasePositionAndOrientation``, recoloured with
``changeVisualShape``, removed when the marker is. A sphere of unequal scales is drawn with
their mean diameter, a cylinder's diameter is the mean of scale.x and scale.y (pybullet has
no ellipsoids); a fully transparent marker (alpha 0) is not drawn.

:meth:`SolidScene.render` draws only a window of the image (the part the bodies cover), at
``supersample`` times its resolution, and returns its colours and eye depths.

The software renderer holds the GIL while it draws, so :class:`SolidWorker` runs a
:class:`SolidScene` in a child process: it draws one frame while this process paints and
encodes the one before (:class:`InlineSolids` is the same interface in this process).
"""

from __future__ import annotations

import contextlib
import multiprocessing
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

import numpy as np

from exoter_core.geometry import rotation_matrix
from exoter_viz.render.camera import Camera, gl_list
from exoter_viz.render.markers import CUBE, CYLINDER, SPHERE, Key, Marker

# TinyRenderer's lighting (its defaults are ambient 0.6, diffuse 0.35, specular 0.05)
LIGHT_DIRECTION = (0.45, -0.6, 1.0)  # towards the light
AMBIENT, DIFFUSE, SPECULAR = 0.55, 0.45, 0.05
MIN_ALPHA = 0.01

# pybullet, imported by the first scene (not by the command's checks of its arguments: its
# import prints a banner)
pb: Any = None


def _pybullet() -> Any:
    global pb
    if pb is None:
        import pybullet

        pb = pybullet
    return pb


@dataclass
class _Body:
    uid: int
    shape: tuple
    rgba: tuple[float, float, float, float]
    pose: tuple
    half_extents: np.ndarray  # of its bounding box, in its own frame


def _shape_of(m: Marker) -> tuple | None:
    """(geometry, size parameters) of a solid marker; None if it has no size."""
    sx, sy, sz = (abs(float(v)) for v in m.scale)
    if m.type == CUBE:
        return (CUBE, round(sx, 5), round(sy, 5), round(sz, 5)) if min(sx, sy, sz) > 0 else None
    if m.type == SPHERE:
        d = (sx + sy + sz) / 3.0
        return (SPHERE, round(d, 5)) if d > 0 else None
    if m.type == CYLINDER:
        d = (sx + sy) / 2.0
        return (CYLINDER, round(d, 5), round(sz, 5)) if d > 0 and sz > 0 else None
    return None


def _half_extents(shape: tuple) -> np.ndarray:
    if shape[0] == CUBE:
        return np.array(shape[1:4]) / 2.0
    if shape[0] == SPHERE:
        return np.full(3, shape[1] / 2.0)
    return np.array([shape[1] / 2.0, shape[1] / 2.0, shape[2] / 2.0])


@dataclass(frozen=True)
class SolidImage:
    """A rendered window [x0, x1) x [y0, y1) of the image at ``supersample`` times its
    resolution: colours (uint8, h x w x 4, the 4th channel unused), eye depth (h x w; inf
    where nothing is drawn)."""

    x0: int
    y0: int
    x1: int
    y1: int
    supersample: int
    rgba: np.ndarray
    depth: np.ndarray


class SolidScene:
    """The pybullet scene of the solid markers; see the module docstring."""

    def __init__(self) -> None:
        _pybullet()
        self._client = pb.connect(pb.DIRECT)
        if self._client < 0:
            raise RuntimeError("pybullet could not start (DIRECT)")
        self._bodies: dict[Key, _Body] = {}

    def __len__(self) -> int:
        return len(self._bodies)

    def sync(self, markers: Iterable[Marker]) -> None:
        """Make the bodies those of ``markers`` (solids only), at their poses and colours."""
        c = self._client
        seen: set[Key] = set()
        for m in markers:
            shape = _shape_of(m)
            if shape is None or m.rgba[3] < MIN_ALPHA:
                continue
            key = m.key
            if key in seen:
                continue
            seen.add(key)
            body = self._bodies.get(key)
            rgba = tuple(float(min(1.0, max(0.0, v))) for v in m.rgba)
            pose = (tuple(m.position), tuple(m.orientation))
            if body is not None and body.shape != shape:
                pb.removeBody(body.uid, physicsClientId=c)
                body = None
            if body is None:
                self._bodies[key] = self._create(shape, rgba, pose)
                continue
            if body.rgba != rgba:
                pb.changeVisualShape(body.uid, -1, rgbaColor=list(rgba), physicsClientId=c)
                body.rgba = rgba
            if body.pose != pose:
                pb.resetBasePositionAndOrientation(body.uid, pose[0], _unit(pose[1]),
                                                   physicsClientId=c)
                body.pose = pose
        for key in [k for k in self._bodies if k not in seen]:
            pb.removeBody(self._bodies.pop(key).uid, physicsClientId=c)

    def _create(self, shape: tuple, rgba: tuple[float, float, float, float],
                pose: tuple) -> _Body:
        c = self._client
        if shape[0] == CUBE:
            vs = pb.createVisualShape(pb.GEOM_BOX, halfExtents=list(_half_extents(shape)),
                                      rgbaColor=list(rgba), physicsClientId=c)
        elif shape[0] == SPHERE:
            vs = pb.createVisualShape(pb.GEOM_SPHERE, radius=shape[1] / 2.0,
                                      rgbaColor=list(rgba), physicsClientId=c)
        else:
            vs = pb.createVisualShape(pb.GEOM_CYLINDER, radius=shape[1] / 2.0, length=shape[2],
                                      rgbaColor=list(rgba), physicsClientId=c)
        uid = pb.createMultiBody(baseMass=0.0, baseCollisionShapeIndex=-1,
                                 baseVisualShapeIndex=vs, basePosition=list(pose[0]),
                                 baseOrientation=_unit(pose[1]), physicsClientId=c)
        return _Body(uid, shape, rgba, pose, _half_extents(shape))

    def corners(self) -> np.ndarray:
        """The corners of every body's bounding box in the world (8 per body, N x 3)."""
        if not self._bodies:
            return np.zeros((0, 3))
        signs = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)],
                         float)
        out = []
        for b in self._bodies.values():
            r = rotation_matrix(b.pose[1])
            out.append((signs * b.half_extents) @ r.T + np.asarray(b.pose[0]))
        return np.concatenate(out)

    def window(self, camera: Camera, margin_px: int = 3) -> tuple[int, int, int, int] | None:
        """The pixels the bodies may cover, (x0, y0, x1, y1), clipped to the image; the whole
        image if a body reaches behind the near plane; None if nothing is in view."""
        pts = self.corners()
        if len(pts) == 0:
            return None
        px, depth = camera.project(pts)
        w, h = camera.width, camera.height
        if np.all(depth < camera.near):
            return None
        if np.any(depth < camera.near):
            return (0, 0, w, h)
        x0 = int(max(0, np.floor(px[:, 0].min()) - margin_px))
        y0 = int(max(0, np.floor(px[:, 1].min()) - margin_px))
        x1 = int(min(w, np.ceil(px[:, 0].max()) + margin_px))
        y1 = int(min(h, np.ceil(px[:, 1].max()) + margin_px))
        if x1 - x0 < 1 or y1 - y0 < 1:
            return None
        return (x0, y0, x1, y1)

    def render(self, camera: Camera, supersample: int = 1) -> SolidImage | None:
        """Draw the bodies' window of ``camera``'s image (None if none is in view)."""
        win = self.window(camera)
        if win is None:
            return None
        x0, y0, x1, y1 = win
        ss = max(1, int(supersample))
        w, h = (x1 - x0) * ss, (y1 - y0) * ss
        img = pb.getCameraImage(
            w, h, gl_list(camera.view), gl_list(camera.window_proj(x0, y0, x1, y1)),
            lightDirection=list(LIGHT_DIRECTION), lightColor=[1.0, 1.0, 1.0], shadow=0,
            lightAmbientCoeff=AMBIENT, lightDiffuseCoeff=DIFFUSE,
            lightSpecularCoeff=SPECULAR, renderer=pb.ER_TINY_RENDERER,
            flags=pb.ER_NO_SEGMENTATION_MASK, physicsClientId=self._client)
        rgba = np.ascontiguousarray(np.asarray(img[2], np.uint8).reshape(h, w, 4))
        buf = np.asarray(img[3], np.float32).reshape(h, w)
        depth = camera.linear_depth(buf).astype(np.float32)
        depth[buf >= 1.0 - 1e-6] = np.inf
        return SolidImage(x0, y0, x1, y1, ss, rgba, depth)

    def close(self) -> None:
        if self._client >= 0:
            try:
                pb.disconnect(physicsClientId=self._client)
            except pb.error:
                pass
            self._client = -1

    def __enter__(self) -> SolidScene:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _unit(q: Iterable[float]) -> list[float]:
    v = np.asarray(list(q), float)
    n = float(np.linalg.norm(v))
    return [0.0, 0.0, 0.0, 1.0] if n < 1e-12 else (v / n).tolist()


class InlineSolids:
    """Draws the solids in this process: ``submit`` draws, ``result`` returns the drawing."""

    def __init__(self) -> None:
        self.scene = SolidScene()
        self._results: list[SolidImage | None] = []

    def submit(self, markers: list[Marker], camera: Camera, supersample: int) -> None:
        """Draw ``markers`` (solids) seen by ``camera``."""
        self.scene.sync(markers)
        self._results.append(self.scene.render(camera, supersample))

    def result(self) -> SolidImage | None:
        """The oldest drawing not yet taken."""
        return self._results.pop(0)

    def close(self) -> None:
        self.scene.close()


def _serve(conn: Any) -> None:
    """The worker: draw each (markers, camera, supersample) received until None."""
    scene = SolidScene()
    try:
        while True:
            request = conn.recv()
            if request is None:
                break
            markers, camera, ss = request
            try:
                scene.sync(markers)
                conn.send(scene.render(camera, ss))
            except Exception as exc:  # noqa: BLE001 - reported to the parent, which raises
                conn.send(RuntimeError(f"solid renderer: {type(exc).__name__}: {exc}"))
    except (EOFError, KeyboardInterrupt, BrokenPipeError):
        pass
    finally:
        scene.close()
        conn.close()


class SolidWorker:
    """Draws the solids in a spawned child process; ``submit`` returns at once, ``result``
    waits for the drawings in the order they were submitted."""

    def __init__(self) -> None:
        ctx = multiprocessing.get_context("spawn")  # no fork: nothing of this process leaks
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_serve, args=(child,), name="exoter-render-solids",
                                 daemon=True)
        self._proc.start()
        child.close()

    def submit(self, markers: list[Marker], camera: Camera, supersample: int) -> None:
        """Ask for ``markers`` (solids) seen by ``camera``; returns at once."""
        self._conn.send((markers, camera, supersample))

    def result(self) -> SolidImage | None:
        """The oldest drawing not yet taken (waits for it)."""
        try:
            out = self._conn.recv()
        except EOFError:
            raise RuntimeError("the solid renderer's process ended unexpectedly") from None
        if isinstance(out, BaseException):
            raise out
        return out

    def close(self) -> None:
        """Stop the worker (terminated if it does not stop within 5 s)."""
        with contextlib.suppress(OSError, BrokenPipeError):
            self._conn.send(None)
        self._proc.join(timeout=5.0)
        if self._proc.is_alive():
            self._proc.terminate()
            self._proc.join(timeout=5.0)
        self._conn.close()
