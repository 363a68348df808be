"""The 2D overlay of a video frame (ROS-free, PIL): a panel with the simulated time, the
active locomotion mode, the latest valid slip estimate and the total drive current; a
top-view inset of the course, the path coloured by mode and the rover.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
from PIL import Image, ImageDraw

from exoter_core.palette import MODE_SHORT, rgb255
from exoter_core.palette import mode_colour as palette_mode_colour
from exoter_viz.render.painter import font

MODE_NAMES = {"normal_driving": "normal driving", "wheel_walking": "wheel walking",
              "stop": "stop"}
INSET_FULL_M = 12.0  # a course up to this long is shown whole in the inset
INSET_WINDOW_M = 8.0  # else this much of it around the rover
PANEL_ALPHA = 0.55  # how much the panels darken what is under them
TEXT = (245, 245, 245)
DIM_TEXT = (185, 185, 185)
RGB = tuple[int, int, int]


def hex_rgb(hex_colour: str) -> RGB:
    """``#rrggbb`` as 0-255 integers (:func:`exoter_core.palette.rgb255`)."""
    return rgb255(hex_colour)


@dataclass(frozen=True)
class SlipReading:
    """A valid slip estimate: slip ratio, its 1-sigma (NaN if unknown), source, and when it
    arrived (s, on the overlay's clock)."""

    sigma: float
    sigma_std: float
    source: str
    t_s: float


@dataclass
class OverlayState:
    """What the panel and the inset show at one frame."""

    time_s: float
    time_label: str = "sim time"
    speed: float = 1.0
    mode: str | None = None
    slip: SlipReading | None = None
    current_a: float | None = None
    charge_as: float | None = None
    title: str = ""
    # the inset: (N x 2 points, colour, mode name or '') per path stretch; the course's
    # footprints (M x 2 polygon, colour); the rover's (x, y, heading)
    path: list[tuple[np.ndarray, RGB, str]] = field(default_factory=list)
    footprints: list[tuple[np.ndarray, RGB]] = field(default_factory=list)
    rover: tuple[float, float, float] | None = None


def mode_colour(mode: str | None) -> RGB:
    """The palette's colour of a locomotion mode (grey if unknown)."""
    return rgb255(palette_mode_colour(mode))


def _darken(frame: np.ndarray, box: tuple[int, int, int, int]) -> None:
    x0, y0, x1, y1 = box
    region = frame[y0:y1, x0:x1].astype(np.float32)
    frame[y0:y1, x0:x1] = (region * (1.0 - PANEL_ALPHA) + 12.0 * PANEL_ALPHA).astype(np.uint8)


class Overlay:
    """Draws the overlay onto frames of one size; the layout scales with the height."""

    def __init__(self, width: int, height: int) -> None:
        self.w, self.h = width, height
        self.k = height / 540.0
        self.size = max(10, round(17 * self.k))
        self.small = max(9, round(13 * self.k))
        self.pad = max(4, round(9 * self.k))
        self.line = round(self.size * 1.35)

    def _rows(self, s: OverlayState) -> list[tuple[str, str]]:
        """The panel's rows: (label, value); the mode's row gets a swatch of its colour."""
        speed = "" if abs(s.speed - 1.0) < 1e-9 else f"   (x{s.speed:g})"
        name = MODE_NAMES.get(s.mode or "", s.mode or "-")
        short = MODE_SHORT.get(s.mode or "", "")
        mode = f"{name} ({short})" if short and short != name else name
        if s.slip is None:
            slip = "-"
        else:
            src = {"normal_driving": "ND", "wheel_walking_step": "WW step"}.get(
                s.slip.source, s.slip.source)
            std = "" if not math.isfinite(s.slip.sigma_std) else \
                f" \u00b1 {100 * s.slip.sigma_std:.1f}"
            slip = f"{100 * s.slip.sigma:.1f} %{std}  ({src}, at {s.slip.t_s:.1f} s)"
        current = "-" if s.current_a is None else f"{s.current_a:.2f} A"
        if s.charge_as is not None:
            current += f"   charge {s.charge_as:.0f} A s"
        return [(s.time_label, f"{s.time_s:.1f} s{speed}"), ("mode", mode), ("slip", slip),
                ("current", current)]

    def _panel_layout(self, s: OverlayState) -> tuple[tuple[int, int, int, int], int, int]:
        """(the panel's box, the values' x offset, the swatch's size)."""
        f = font(self.size)
        rows = self._rows(s)
        col = round(max(f.getlength(label) for label, _ in rows) + 0.6 * self.size)
        sw = round(self.size * 0.8)
        swatch = sw + round(0.4 * self.size)
        # wide enough for the values as they are now and for typical ones (no jitter)
        typical = f.getlength("88.8 % \u00b1 8.8  (WW step, at 888.8 s)")
        width = col + round(max(typical, *(f.getlength(v) + (swatch if label == "mode" else 0)
                                          for label, v in rows)))
        p = self.pad
        width = min(self.w - 2 * p, width + 2 * p)
        return (p, p, p + width, p + 2 * p + len(rows) * self.line), col, sw

    def inset_box(self, state: OverlayState) -> tuple[int, int, int, int] | None:
        """The inset's pixels (x0, y0, x1, y1), bottom right, shaped like what it shows."""
        bounds = _bounds(state)
        if bounds is None:
            return None
        (xmin, xmax), (ymin, ymax) = bounds
        max_w, max_h = 0.36 * self.w, 0.30 * self.h
        legend = self.small + self.pad
        scale = min((max_w - 2 * self.pad) / (xmax - xmin),
                    (max_h - 2 * self.pad - legend) / (ymax - ymin))
        w = max(round(8 * self.small), round((xmax - xmin) * scale + 2 * self.pad))
        h = round((ymax - ymin) * scale + 2 * self.pad + legend)
        x1, y1 = self.w - self.pad, self.h - self.pad
        return (x1 - w, y1 - h, x1, y1)

    def draw(self, frame: np.ndarray, state: OverlayState) -> Image.Image:
        """Darken the panels' ground in ``frame`` (H x W x 3 uint8, in place), then draw
        the text and the inset; the frame as a PIL image."""
        panel, col, sw = self._panel_layout(state)
        inset = self.inset_box(state)
        _darken(frame, panel)
        if inset is not None:
            _darken(frame, inset)
        img = Image.fromarray(frame)
        d = ImageDraw.Draw(img)
        self._panel(d, panel, col, sw, state)
        if inset is not None:
            self._inset(d, inset, state)
        if state.title:
            d.text((self.w - self.pad, self.pad), state.title, fill=DIM_TEXT,
                   font=font(self.small), anchor="ra", stroke_width=1, stroke_fill=(0, 0, 0))
        return img

    def _panel(self, d: ImageDraw.ImageDraw, box: tuple[int, int, int, int], col: int,
               sw: int, s: OverlayState) -> None:
        f = font(self.size)
        x, y = box[0] + self.pad, box[1] + self.pad
        for label, value in self._rows(s):
            d.text((x, y), label, fill=DIM_TEXT, font=f)
            xv = x + col
            if label == "mode":
                top = y + round(0.15 * self.size)
                d.rectangle((xv, top, xv + sw, top + sw), fill=mode_colour(s.mode),
                            outline=(0, 0, 0))
                xv += sw + round(0.4 * self.size)
            d.text((xv, y), value, fill=TEXT, font=f)
            y += self.line

    def _inset(self, d: ImageDraw.ImageDraw, box: tuple[int, int, int, int],
               s: OverlayState) -> None:
        bounds = _bounds(s)
        assert bounds is not None
        (xmin, xmax), (ymin, ymax) = bounds
        x0, y0, x1, y1 = box
        legend_h = self.small + self.pad
        mx0, my0, mx1, my1 = x0 + self.pad, y0 + self.pad, x1 - self.pad, y1 - self.pad - legend_h
        scale = min((mx1 - mx0) / (xmax - xmin), (my1 - my0) / (ymax - ymin))
        cx, cy = (mx0 + mx1) / 2, (my0 + my1) / 2
        xc, yc = (xmin + xmax) / 2, (ymin + ymax) / 2

        def to_px(xy: np.ndarray) -> list[tuple[float, float]]:
            xy = np.asarray(xy, float).reshape(-1, 2)
            return list(zip((cx + (xy[:, 0] - xc) * scale).tolist(),
                            (cy - (xy[:, 1] - yc) * scale).tolist(), strict=True))

        for poly, colour in s.footprints:
            d.polygon(to_px(poly), fill=tuple(int(0.55 * c + 0.45 * 60) for c in colour))
        width = max(2, round(2.5 * self.k))
        for pts, colour, _ in s.path:
            if len(pts) >= 2:
                d.line(to_px(pts), fill=colour, width=width, joint="curve")
        if s.rover is not None:
            x, y, yaw = s.rover
            r = max(4.0, 5.5 * self.k)
            tri = np.array([[1.6 * r, 0.0], [-r, 0.9 * r], [-r, -0.9 * r]])
            c, sn = math.cos(yaw), math.sin(yaw)
            (px, py), = to_px(np.array([[x, y]]))
            pts = [(px + c * a - sn * b, py - (sn * a + c * b)) for a, b in tri]
            d.polygon(pts, fill=(255, 255, 255), outline=(0, 0, 0))
        # legend: the modes of the path, in the order they appear
        seen: list[tuple[str, RGB]] = []
        for _, colour, mode in s.path:
            if mode and all(m != mode for m, _ in seen):
                seen.append((mode, colour))
        lx, ly = x0 + self.pad, y1 - self.pad - self.small
        fs = font(self.small)
        for mode, colour in seen:
            d.rectangle((lx, ly + 2, lx + self.small - 2, ly + self.small), fill=colour)
            label = MODE_SHORT.get(mode, mode)
            d.text((lx + self.small + 2, ly), label, fill=TEXT, font=fs)
            lx += self.small + 2 + round(d.textlength(label, font=fs)) + self.pad


def _bounds(s: OverlayState) -> tuple[tuple[float, float], tuple[float, float]] | None:
    """The inset's world extent: the course if it spans at most INSET_FULL_M, else a window
    INSET_WINDOW_M wide around the rover within it; without a course, the path and the rover
    (at least 1 m)."""
    course = [np.asarray(p, float).reshape(-1, 2) for p, _ in s.footprints]
    course = [p for p in course if len(p)]
    if course:
        allp = np.concatenate(course)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        if (hi - lo).max() > INSET_FULL_M and s.rover is not None:
            half = INSET_WINDOW_M / 2
            centre = np.clip(np.asarray(s.rover[:2], float), lo + half, hi - half)
            centre = np.where(hi - lo < INSET_WINDOW_M, (lo + hi) / 2, centre)
            lo, hi = np.maximum(lo, centre - half), np.minimum(hi, centre + half)
    else:
        pts = [np.asarray(p, float).reshape(-1, 2) for p, _, _ in s.path]
        if s.rover is not None:
            pts.append(np.array([s.rover[:2]]))
        pts = [p for p in pts if len(p)]
        if not pts:
            return None
        allp = np.concatenate(pts)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
    span = np.maximum(hi - lo, 0.0)
    need = np.maximum(np.maximum(span, 1.0), 0.15 * span.max())
    mid = (lo + hi) / 2
    lo, hi = mid - need / 2 - 0.1, mid + need / 2 + 0.1
    return (float(lo[0]), float(hi[0])), (float(lo[1]), float(hi[1]))


def footprint(corners: Sequence[Sequence[float]]) -> np.ndarray:
    """The top-view outline (convex hull, counter-clockwise) of a box's corners (N x 3)."""
    pts = np.unique(np.round(np.asarray(corners, float)[:, :2], 9), axis=0)
    if len(pts) < 3:
        return pts

    def cross(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
        return float((a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]))

    lower: list[np.ndarray] = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list[np.ndarray] = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])
