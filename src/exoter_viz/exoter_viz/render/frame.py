"""One video frame from the markers and the run's state (ROS-free): the course slabs, lines
and labels painted with PIL, the solids drawn by pybullet's TinyRenderer in the window they
cover (supersampled, so their edges are smooth; :mod:`.solids`) and composited with the
ground's occlusion, then the overlay.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from PIL import Image, ImageDraw

from exoter_viz.render.camera import Camera, times
from exoter_viz.render.markers import LINES, SOLIDS, Marker, MarkerStore
from exoter_viz.render.overlay import Overlay, OverlayState, footprint, mode_colour
from exoter_viz.render.painter import (
    Ground,
    Occluders,
    draw_labels,
    draw_lines,
    hidden_by_ground,
    slab_of,
    to_rgb255,
)
from exoter_viz.render.solids import SolidImage

SKY_TOP, SKY_HORIZON = (46, 56, 72), (104, 116, 133)


def sky(width: int, height: int) -> Image.Image:
    """The background: a vertical gradient."""
    t = np.linspace(0.0, 1.0, height)[:, None, None]
    top, bottom = np.array(SKY_TOP, float), np.array(SKY_HORIZON, float)
    column = (top * (1 - t) + bottom * t).astype(np.uint8)
    return Image.fromarray(np.repeat(column, width, axis=1))


@dataclass
class FrameTimes:
    """Wall seconds spent per stage of this process, summed over the frames."""

    ground: float = 0.0
    composite: float = 0.0
    overlay: float = 0.0
    frames: int = 0

    def as_dict(self) -> dict[str, float]:
        """Stage name -> seconds."""
        return {"ground": self.ground, "composite": self.composite, "overlay": self.overlay}


class FrameRenderer:
    """Paints and finishes frames of one size: :meth:`paint` draws the ground layer (the
    course boxes, lines and labels), :meth:`finish` composites the solids drawn meanwhile
    (:meth:`solids` lists them) and the overlay."""

    def __init__(self, width: int, height: int) -> None:
        self.width, self.height = width, height
        self.overlay = Overlay(width, height)
        self._sky = sky(width, height)
        self._course_version = -1
        self._ground = Ground([])
        self._course_solids: list[Marker] = []
        self._footprints: list[tuple[np.ndarray, tuple[int, int, int]]] = []
        self.times = FrameTimes()

    def _course(self, course: MarkerStore) -> Ground:
        if course.version != self._course_version:
            slabs = [b for b in (slab_of(m) for m in course) if b is not None]
            self._course_solids = [m for m in course
                                   if m.type in SOLIDS and slab_of(m) is None]
            self._ground = Ground(slabs)
            self._footprints = [(footprint(b.corners()), to_rgb255(b.rgba)) for b in slabs]
            self._course_version = course.version
        return self._ground

    def footprints(self) -> list[tuple[np.ndarray, tuple[int, int, int]]]:
        """The course's boxes seen from above, (outline, colour) each."""
        return self._footprints

    def solids(self, rover: MarkerStore, course: MarkerStore, path: MarkerStore
               ) -> list[Marker]:
        """The markers pybullet draws: every solid but the course's slabs (painted)."""
        self._course(course)
        return ([m for m in rover if m.type in SOLIDS] + self._course_solids
                + [m for m in path if m.type in SOLIDS])

    def paint(self, camera: Camera, rover: MarkerStore, course: MarkerStore,
              path: MarkerStore) -> np.ndarray:
        """The ground layer of the frame (H x W x 3 uint8): the course's boxes with their
        grid, the line markers and the labels of the three stores."""
        t0 = time.perf_counter()
        ground = self._course(course)
        img = self._sky.copy()
        draw = ImageDraw.Draw(img)
        ground.draw(draw, camera)
        stores = (course, path, rover)
        draw_lines(draw, camera, (m for s in stores for m in s))
        draw_labels(draw, camera, (m for s in stores for m in s))
        frame = np.array(img)
        self.times.ground += time.perf_counter() - t0
        return frame

    def finish(self, frame: np.ndarray, solid: SolidImage | None, camera: Camera,
               state: OverlayState) -> Image.Image:
        """The painted ``frame`` with the solids (hidden where the course is in front of
        them) and the overlay."""
        t0 = time.perf_counter()
        if solid is not None:
            composite(frame, solid, camera, self._ground.occluders)
        t1 = time.perf_counter()
        if not state.footprints:
            state.footprints = self._footprints
        out = self.overlay.draw(frame, state)
        t2 = time.perf_counter()
        self.times.composite += t1 - t0
        self.times.overlay += t2 - t1
        self.times.frames += 1
        return out


def composite(frame: np.ndarray, solid: SolidImage, camera: Camera, occ: Occluders) -> None:
    """Blend the solids' window into ``frame`` (in place): a sub-pixel shows a solid where one
    was drawn and no ground box is in front of it; a pixel's cover is the share of its
    sub-pixels that do (box-filtered by PIL's reduce, premultiplied)."""
    ss = solid.supersample
    drawn = np.isfinite(solid.depth)
    if not drawn.any():
        return
    if occ.groups:
        h, w = solid.depth.shape
        xs = solid.x0 + (np.arange(w) + 0.5) / ss
        ys = solid.y0 + (np.arange(h) + 0.5) / ss
        drawn &= ~hidden_by_ground(camera, occ, xs, ys, solid.depth)
    rgba = solid.rgba * drawn[:, :, None]
    rgba[:, :, 3] = drawn * np.uint8(255)
    if ss > 1:
        small = np.asarray(Image.fromarray(rgba, "RGBA").reduce(ss), np.float32)
    else:
        small = rgba.astype(np.float32)
    alpha = small[:, :, 3:] / 255.0
    y0, y1, x0, x1 = solid.y0, solid.y1, solid.x0, solid.x1
    under = frame[y0:y1, x0:x1].astype(np.float32)
    frame[y0:y1, x0:x1] = np.clip(under * (1.0 - alpha) + small[:, :, :3] + 0.5, 0,
                                  255).astype(np.uint8)


def path_stretches(path: MarkerStore) -> list[tuple[np.ndarray, tuple[int, int, int], str]]:
    """The inset's path: the line markers' top-view points, colours and modes (their text)."""
    out = []
    for m in sorted(path, key=lambda m: (m.ns, m.id)):
        if m.points is None or len(m.points) < 2 or m.type not in LINES:
            continue
        pts = times(np.asarray(m.points, float), m.rotation().T) + np.asarray(m.position, float)
        out.append((pts[:, :2], to_rgb255(m.rgba), m.text))
    return out


class Trail:
    """The rover's track at the frames (the inset's path when the bag has no path markers),
    cut into stretches of one mode."""

    def __init__(self, min_step_m: float = 0.01) -> None:
        self.min_step = min_step_m
        self._stretches: list[tuple[str, list[tuple[float, float]]]] = []

    def add(self, x: float, y: float, mode: str | None) -> None:
        """The rover at (x, y) in ``mode`` (a point once it moved ``min_step_m``)."""
        mode = mode or ""
        if self._stretches:
            last_mode, pts = self._stretches[-1]
            if last_mode == mode:
                lx, ly = pts[-1]
                if (x - lx) ** 2 + (y - ly) ** 2 >= self.min_step ** 2:
                    pts.append((x, y))
                return
            pts.append((x, y))
        self._stretches.append((mode, [(x, y)]))

    def stretches(self) -> list[tuple[np.ndarray, tuple[int, int, int], str]]:
        """(points, colour, mode) of each stretch of one mode with two points or more."""
        return [(np.array(pts), mode_colour(mode), mode)
                for mode, pts in self._stretches if len(pts) >= 2]
