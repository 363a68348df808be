"""What the renderer draws as 2D shapes with PIL (ROS-free): the slabs of the course (the
ground) by the painter's algorithm, with a grid draped over their top faces, the line markers
(the path), the text labels; and the ground's occlusion of the rover.

The course slabs are large and cover most of the picture: filling them in pybullet's software
renderer would cost ~0.1 s per 960 x 540 frame, projecting their faces and filling them as
polygons costs a few milliseconds (:class:`Ground`: the side faces of all slabs, then their top
faces, farthest first; flat-shaded by the same light as the solids; faces reaching behind the
camera clipped at the near plane). A slab is a thin CUBE marker lying flat
(:func:`slab_of`); other course CUBEs are drawn as solids. :func:`hidden_by_ground` tells
which of the solids' pixels a slab lies in front of, so the rover's parts below the ground
(its wheels sunk into the soil) stay hidden, as in a z-buffered 3D view.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from PIL import ImageDraw, ImageFont

from exoter_viz.render.camera import Camera, times
from exoter_viz.render.markers import CUBE, LINE_LIST, LINE_STRIP, TEXT_VIEW_FACING, Marker
from exoter_viz.render.solids import AMBIENT, DIFFUSE, LIGHT_DIRECTION

GRID_SPACING_M = 0.25
GRID_DARKEN = 0.86  # grid line colour = face colour x this
GRID_LIFT_M = 0.001
_LIGHT = np.asarray(LIGHT_DIRECTION, float) / np.linalg.norm(LIGHT_DIRECTION)
# the faces of a unit box: (normal axis, sign) and the corner order (counter-clockwise seen
# from outside)
_SIGNS = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)], float)
_FACES = (  # corner indices into _SIGNS (x major, then y, then z)
    ((0, 1), (4, 5, 7, 6)),  # +x
    ((0, -1), (0, 2, 3, 1)),  # -x
    ((1, 1), (2, 6, 7, 3)),  # +y
    ((1, -1), (0, 1, 5, 4)),  # -y
    ((2, 1), (1, 3, 7, 5)),  # +z
    ((2, -1), (0, 4, 6, 2)),  # -z
)


def to_rgb255(rgba: Sequence[float], factor: float = 1.0) -> tuple[int, int, int]:
    """A 0-1 colour (times ``factor``, clipped) as 0-255 integers."""
    return tuple(int(round(255 * min(1.0, max(0.0, float(c) * factor)))) for c in rgba[:3])


@dataclass(frozen=True)
class Box:
    """A slab of the ground: centre, rotation (3 x 3, columns = its axes in the world), half
    extents, colour, and ``up``: the axis of its upward face (its thinnest)."""

    centre: np.ndarray
    rot: np.ndarray
    half: np.ndarray
    rgba: tuple[float, float, float, float]
    up: int

    def corners(self) -> np.ndarray:
        """The 8 corners in the world (8 x 3)."""
        return (_SIGNS * self.half) @ self.rot.T + self.centre

    def top_normal(self) -> np.ndarray:
        """The outward normal of the upward face."""
        n = self.rot[:, self.up]
        return n if n[2] > 0 else -n


def slab_of(m: Marker) -> Box | None:
    """A CUBE marker as a ground slab: a box whose thinnest side is at most half each other
    side and faces up (within 60 deg); None for any other marker (drawn as a solid)."""
    if m.type != CUBE or m.rgba[3] < 0.01:
        return None
    half = np.abs(np.asarray(m.scale, float)) / 2.0
    if half.min() <= 0:
        return None
    up = int(np.argmin(half))
    if any(half[up] > 0.5 * half[a] for a in range(3) if a != up):
        return None
    rot = m.rotation()
    if abs(rot[2, up]) < 0.5:
        return None
    return Box(np.asarray(m.position, float), rot, half, tuple(m.rgba), up)


def _top_grid(b: Box) -> np.ndarray:
    """Segments of the world grid (lines x = k s and y = k s) on the box's upward face."""
    sign = 1 if b.rot[2, b.up] > 0 else -1
    idx = [c for (ax, sg), corners in _FACES if ax == b.up and sg == sign for c in corners]
    face = (_SIGNS[idx] * b.half) @ b.rot.T + b.centre + np.array([0.0, 0.0, GRID_LIFT_M])
    segs = []
    for dim in (0, 1):
        lo, hi = face[:, dim].min(), face[:, dim].max()
        for k in range(math.ceil(lo / GRID_SPACING_M), math.floor(hi / GRID_SPACING_M) + 1):
            seg = _polygon_cut(face, dim, k * GRID_SPACING_M)
            if seg is not None:
                segs.append(seg)
    return np.array(segs).reshape(-1, 2, 3)


def _polygon_cut(poly: np.ndarray, dim: int, value: float) -> np.ndarray | None:
    """Where the plane (coordinate ``dim`` = ``value``) cuts a convex polygon: 2 x 3 or None."""
    pts = []
    n = len(poly)
    for i in range(n):
        a, b = poly[i], poly[(i + 1) % n]
        da, db = a[dim] - value, b[dim] - value
        if da == 0.0:
            pts.append(a)
        if da * db < 0.0:
            pts.append(a + (b - a) * (da / (da - db)))
    if len(pts) < 2:
        return None
    p = np.array(pts)
    # the two farthest apart (a vertex on the plane may appear twice)
    i, j = max(((i, j) for i in range(len(p)) for j in range(i + 1, len(p))),
               key=lambda ij: float(np.linalg.norm(p[ij[0]] - p[ij[1]])))
    if np.linalg.norm(p[i] - p[j]) < 1e-6:
        return None
    return np.array([p[i], p[j]])


def _clip_near(eye_poly: np.ndarray, near: float) -> np.ndarray:
    """A polygon (eye coordinates) clipped to depth >= near (Sutherland-Hodgman)."""
    out = []
    n = len(eye_poly)
    for i in range(n):
        a, b = eye_poly[i], eye_poly[(i + 1) % n]
        da, db = -a[2] - near, -b[2] - near
        if da >= 0:
            out.append(a)
        if da * db < 0:
            out.append(a + (b - a) * (da / (da - db)))
    return np.array(out).reshape(-1, 3)


def _clip_segments(e0: np.ndarray, e1: np.ndarray, near: float
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Segments (eye coordinates, N x 3 each) clipped to depth >= near: (a, b, kept mask)."""
    d0, d1 = -e0[:, 2] - near, -e1[:, 2] - near
    keep = (d0 >= 0) | (d1 >= 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(d0 != d1, d0 / (d0 - d1), 0.0)[:, None]
    cut = e0 + (e1 - e0) * t
    a = np.where((d0 < 0)[:, None], cut, e0)
    b = np.where((d1 < 0)[:, None], cut, e1)
    return a, b, keep


def _shade(normal: np.ndarray) -> float:
    return AMBIENT + DIFFUSE * max(0.0, float(normal @ _LIGHT))


class Ground:
    """The course's slabs, prepared once: their faces (flat-shaded: the light is fixed), the
    grid on their top faces, and their ``occluders`` (:func:`hidden_by_ground`).

    :meth:`draw` paints the side faces of all slabs first, then their top faces with their
    grids, each pass farthest slab first: the slabs of a ground meet edge to edge (and overlap
    on the inside of a bend), and a top face lies above every slab's sides.
    """

    def __init__(self, boxes: Sequence[Box]) -> None:
        self.boxes = list(boxes)
        faces, normals, colours, tops, owners = [], [], [], [], []
        grid, grid_owner, grid_colours = [], [], []
        for k, b in enumerate(self.boxes):
            top_sign = 1 if b.rot[2, b.up] > 0 else -1
            for (axis, sign), idx in _FACES:
                normal = b.rot[:, axis] * sign
                faces.append((_SIGNS[list(idx)] * b.half) @ b.rot.T + b.centre)
                normals.append(normal)
                colours.append(to_rgb255(b.rgba, _shade(normal)))
                tops.append(axis == b.up and sign == top_sign)
                owners.append(k)
            segs = _top_grid(b)
            grid.append(segs)
            grid_owner.extend([k] * len(segs))
            grid_colours.append(to_rgb255(b.rgba, _shade(b.top_normal()) * GRID_DARKEN))
        self.faces = np.array(faces).reshape(-1, 4, 3)
        self.normals = np.array(normals).reshape(-1, 3)
        self.centres = self.faces.mean(axis=1)
        self.colours = colours
        self.is_top = np.array(tops, bool)
        self.owner = np.array(owners, int)
        self.grid = np.concatenate(grid) if grid else np.zeros((0, 2, 3))
        self.grid_owner = np.array(grid_owner, int)
        self.grid_colours = grid_colours
        self.box_centres = np.array([b.centre for b in self.boxes]).reshape(-1, 3)
        self.occluders = occluders(self.boxes)

    def draw(self, draw: ImageDraw.ImageDraw, camera: Camera) -> None:
        """Paint the slabs seen by ``camera`` (see the class docstring)."""
        if not self.boxes:
            return
        eye = camera.eye
        facing = np.einsum("ij,ij->i", eye - self.centres, self.normals) > 0.0
        verts = camera.to_eye(self.faces.reshape(-1, 3)).reshape(-1, 4, 3)
        vdepth = -verts[:, :, 2]
        in_front = vdepth >= camera.near
        show = facing & in_front.any(axis=1)
        px, _ = camera.eye_to_pixels(verts.reshape(-1, 3))
        px = px.reshape(-1, 4, 2)
        w, h = camera.width, camera.height
        whole = in_front.all(axis=1)
        off = whole & ((px[:, :, 0].max(axis=1) < 0) | (px[:, :, 0].min(axis=1) > w)
                       | (px[:, :, 1].max(axis=1) < 0) | (px[:, :, 1].min(axis=1) > h))
        show &= ~off
        box_depth = -camera.to_eye(self.box_centres)[:, 2]
        rank = np.argsort(-box_depth[self.owner], kind="stable")  # far to near
        # grid segments, clipped and projected once; drawn after their box's top face
        if len(self.grid):
            a, b, keep = _clip_segments(camera.to_eye(self.grid[:, 0]),
                                        camera.to_eye(self.grid[:, 1]), camera.near)
            ga, _ = camera.eye_to_pixels(a)
            gb, _ = camera.eye_to_pixels(b)
            seg_px = np.concatenate([ga, gb], axis=1).tolist()
            by_box: dict[int, list[int]] = {}
            for i in np.flatnonzero(keep).tolist():
                by_box.setdefault(int(self.grid_owner[i]), []).append(i)
        else:
            seg_px, by_box = [], {}
        pxl = px.tolist()
        for top_pass in (False, True):
            for f in rank[(self.is_top[rank] == top_pass) & show[rank]].tolist():
                if whole[f]:
                    poly = pxl[f]
                else:
                    clipped = _clip_near(verts[f], camera.near)
                    if len(clipped) < 3:
                        continue
                    poly = camera.eye_to_pixels(clipped)[0].tolist()
                draw.polygon([(x, y) for x, y in poly], fill=self.colours[f])
                if top_pass:
                    box = int(self.owner[f])
                    colour = self.grid_colours[box]
                    for i in by_box.get(box, ()):
                        draw.line(seg_px[i], fill=colour, width=1)


def _world_points(m: Marker) -> np.ndarray:
    pts = np.asarray(m.points, float).reshape(-1, 3)
    return times(pts, m.rotation().T) + np.asarray(m.position, float)


def draw_lines(draw: ImageDraw.ImageDraw, camera: Camera, markers: Iterable[Marker]) -> None:
    """LINE_STRIP and LINE_LIST markers, width scale.x (metres) at their median depth."""
    for m in markers:
        if m.type not in (LINE_STRIP, LINE_LIST) or m.points is None or len(m.points) < 2:
            continue
        if m.rgba[3] < 0.01 and m.colors is None:
            continue
        pts = _world_points(m)
        if m.type == LINE_STRIP:
            i0 = np.arange(len(pts) - 1)
            i1 = i0 + 1
        else:
            i0 = np.arange(0, len(pts) - 1, 2)
            i1 = i0 + 1
        a, b, keep = _clip_segments(camera.to_eye(pts[i0]), camera.to_eye(pts[i1]),
                                    camera.near)
        if not keep.any():
            continue
        depth = -a[keep, 2]
        width = int(round(min(12.0, max(2.0, float(m.scale[0]) * camera.focal_px
                                        / float(np.median(depth))))))
        pa, _ = camera.eye_to_pixels(a)
        pb_, _ = camera.eye_to_pixels(b)
        per_vertex = m.colors is not None and len(m.colors) == len(pts)
        if per_vertex or m.type == LINE_LIST:
            colours = (m.colors[i0] if per_vertex else np.tile(m.rgba, (len(i0), 1)))
            for k in np.flatnonzero(keep):
                draw.line([tuple(pa[k]), tuple(pb_[k])], fill=to_rgb255(colours[k]),
                          width=width)
            continue
        # a strip: one polyline per run of kept segments (joints drawn round); a run breaks
        # where a segment is left out or cut at the near plane
        colour = to_rgb255(m.rgba)
        idx = np.flatnonzero(keep)
        d0 = -camera.to_eye(pts[i0[idx]])[:, 2] < camera.near
        d1 = -camera.to_eye(pts[i1[idx]])[:, 2] < camera.near
        brk = np.ones(len(idx), bool)
        brk[1:] = (np.diff(idx) != 1) | d0[1:] | d1[:-1]
        bounds = np.append(np.flatnonzero(brk), len(idx))
        for r0, r1 in zip(bounds[:-1].tolist(), bounds[1:].tolist(), strict=True):
            seg = idx[r0:r1]
            xy = np.vstack([pa[seg[:1]], pb_[seg]]).ravel().tolist()
            draw.line(xy, fill=colour, width=width, joint="curve")


@lru_cache(maxsize=32)
def font(size_px: int) -> ImageFont.FreeTypeFont | ImageFont.ImageFont:
    """Pillow's built-in font at ``size_px``."""
    return ImageFont.load_default(size=size_px)


def draw_labels(draw: ImageDraw.ImageDraw, camera: Camera, markers: Iterable[Marker]) -> None:
    """TEXT_VIEW_FACING markers centred at their positions, scale.z metres tall (between 10
    and 26 px at a height of 540 px)."""
    k = camera.height / 540.0
    for m in markers:
        if m.type != TEXT_VIEW_FACING or not m.text or m.rgba[3] < 0.01:
            continue
        px, depth = camera.project(np.asarray(m.position, float)[None])
        if depth[0] < camera.near:
            continue
        x, y = px[0]
        if not (-200 < x < camera.width + 200 and -50 < y < camera.height + 50):
            continue
        size = int(min(26 * k, max(10 * k, round(float(m.scale[2]) * camera.focal_px
                                                  / depth[0]))))
        colour = to_rgb255(m.rgba)
        halo = (255, 255, 255) if sum(colour) < 384 else (0, 0, 0)
        draw.text((float(x), float(y)), m.text, fill=colour, font=font(size), anchor="mm",
                  stroke_width=max(1, size // 8), stroke_fill=halo)


@dataclass(frozen=True)
class Occluders:
    """The boxes grouped by the plane of their upward face (n . x = d, n the face's outward
    normal): a box lies below that plane, so it cannot hide a point from an eye when both are
    above it. Boxes without an upward face form groups of their own (``plane`` None)."""

    groups: tuple[tuple[tuple[np.ndarray, float] | None, tuple[Box, ...]], ...]


def occluders(boxes: Sequence[Box]) -> Occluders:
    """The boxes grouped by their top faces' planes."""
    groups: dict[tuple, tuple[tuple[np.ndarray, float] | None, list[Box]]] = {}
    for k, b in enumerate(boxes):
        n = b.top_normal()
        if n[2] < 0.3:
            groups[("box", k)] = (None, [b])
            continue
        d = float(n @ b.centre + b.half[b.up])
        key = (*np.round(n, 4).tolist(), round(d, 4))
        groups.setdefault(key, ((n, d), []))[1].append(b)
    return Occluders(tuple((plane, tuple(bs)) for plane, bs in groups.values()))


def ray_box_entry(origin: np.ndarray, dirs: np.ndarray, b: Box) -> np.ndarray:
    """Per ray (origin + t dirs, N x 3): the t at which it enters the box (inf: never; 0 if the
    origin is inside). The slab test, one box axis at a time (columns, not N x 3 reductions:
    those are slow along a short axis)."""
    o = b.rot.T @ (origin - b.centre)
    x, y, z = dirs[:, 0], dirs[:, 1], dirs[:, 2]
    t_near = np.full(len(dirs), -np.inf)
    t_far = np.full(len(dirs), np.inf)
    for j in range(3):
        d = x * b.rot[0, j] + y * b.rot[1, j] + z * b.rot[2, j]  # the ray along axis j
        d = np.where(np.abs(d) < 1e-12, 1e-12, d)
        t1 = (-b.half[j] - o[j]) / d
        t2 = (b.half[j] - o[j]) / d
        t_near = np.maximum(t_near, np.minimum(t1, t2))
        t_far = np.minimum(t_far, np.maximum(t1, t2))
    hit = t_far >= np.maximum(t_near, 0.0)
    return np.where(hit, np.maximum(t_near, 0.0), np.inf)


def _screen_rects(camera: Camera, boxes: Sequence[Box]) -> np.ndarray:
    """Per box, the pixel rectangle (x0, x1, y0, y1) it projects into; (-inf, inf, -inf, inf)
    where it reaches behind the near plane (it may cover any pixel)."""
    corners = np.concatenate([b.corners() for b in boxes])
    px, depth = camera.project(corners)
    px, depth = px.reshape(-1, 8, 2), depth.reshape(-1, 8)
    rects = np.stack([px[:, :, 0].min(axis=1), px[:, :, 0].max(axis=1),
                      px[:, :, 1].min(axis=1), px[:, :, 1].max(axis=1)], axis=1)
    rects[(depth < camera.near).any(axis=1)] = (-np.inf, np.inf, -np.inf, np.inf)
    return rects


def hidden_by_ground(camera: Camera, occ: Occluders, xs: np.ndarray, ys: np.ndarray,
                     depth: np.ndarray, tolerance_m: float = 1e-3) -> np.ndarray:
    """For a grid of pixel coordinates (columns ``xs``, rows ``ys``) and the eye depth drawn
    at each (``depth``, len(ys) x len(xs), inf where nothing is): whether a box lies between
    the eye and the point drawn (the part of a wheel sunk into the ground, the rover behind a
    crest). When the eye is above a group's plane only the points below it are candidates;
    a box is traced only for the candidates inside its projection."""
    hidden = np.zeros(depth.shape, bool)
    rows, cols = np.nonzero(np.isfinite(depth))
    if rows.size == 0 or not occ.groups:
        return hidden
    eye = camera.eye
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    px, py, dz = xs[cols], ys[rows], depth[rows, cols].astype(float)
    # the ray through each drawn pixel, in the world: R^T (ex, ey, -1), parameter = depth
    ex = (2.0 * px / camera.width - 1.0 + camera.proj[0, 2]) / camera.proj[0, 0]
    ey = (1.0 - 2.0 * py / camera.height + camera.proj[1, 2]) / camera.proj[1, 1]
    rot = camera.view[:3, :3]
    dirs = np.stack([ex * rot[0, j] + ey * rot[1, j] - rot[2, j] for j in range(3)], axis=1)
    rects = _screen_rects(camera, [b for _, boxes in occ.groups for b in boxes])
    gone = np.zeros(rows.size, bool)
    k = 0
    for plane, boxes in occ.groups:
        if plane is not None and float(plane[0] @ eye) > plane[1]:
            height = float(plane[0] @ eye) - plane[1]
            cand = np.flatnonzero(~gone & (height + dz * times(dirs, plane[0]) < tolerance_m))
        else:
            cand = np.flatnonzero(~gone)
        for b in boxes:
            x0, x1, y0, y1 = rects[k]
            k += 1
            cand = cand[~gone[cand]]
            if cand.size == 0:
                continue
            cx, cy = px[cand], py[cand]
            sel = cand[(cx >= x0 - 1) & (cx <= x1 + 1) & (cy >= y0 - 1) & (cy <= y1 + 1)]
            if sel.size:
                gone[sel[ray_box_entry(eye, dirs[sel], b) < dz[sel] - tolerance_m]] = True
    hidden[rows[gone], cols[gone]] = True
    return hidden
