"""``render_run``: the video of a recorded run (RUN_DIR/bag) as an MP4 (H.264 through
imageio-ffmpeg's bundled ffmpeg), and optionally one frame of it as a PNG.

Frame k shows the latest state at log time t0 + k * speed / fps, t0 the first rover markers;
the last frame is the last one at or before the bag's last message. The bag is read once, in
order. For more than a few frames the solids are drawn in a worker process
(:class:`~exoter_viz.render.solids.SolidWorker`), one frame ahead: pybullet draws frame k + 1
while this process composites, overlays and encodes frame k (the pixels are the same either
way). The files are written under temporary names beside their targets and renamed when the
video is complete, so a failed or interrupted render leaves no partial file, and an existing
file (``overwrite``) is replaced only by a complete one.
"""

from __future__ import annotations

import contextlib
import math
import os
import time
from collections.abc import Callable, Generator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from exoter_bag.storage.metadata import METADATA_FILE
from exoter_bag.storage.reader import open_bag
from exoter_core.geometry import yaw_of
from exoter_viz.render.camera import Camera, ChaseCamera, ChaseSettings
from exoter_viz.render.frame import FrameRenderer, Trail, path_stretches
from exoter_viz.render.markers import SOLIDS
from exoter_viz.render.overlay import OverlayState
from exoter_viz.render.playback import (
    COURSE_MARKERS,
    PATH_MARKERS,
    ROVER_MARKERS,
    Playback,
    RunError,
    end_time_ns,
    first_time_ns,
    resolve_topics,
)
from exoter_viz.render.solids import InlineSolids, SolidWorker

MIN_SIZE, MAX_SIZE = 64, 3840
MAX_FPS = 120.0
WORKER_MIN_FRAMES = 40  # below this, starting the solids' worker process costs more than it saves


@dataclass(frozen=True)
class RenderOptions:
    """What to render: frame rate, playback speed, size, the still, the rover's namespace."""

    fps: float = 10.0
    speed: float = 1.0
    width: int = 960
    height: int = 540
    still: Path | None = None
    still_at_s: float | None = None  # on the overlay's clock; None = mid-run
    overwrite: bool = False
    namespace: str | None = None
    supersample: int = 2
    workers: int | None = None  # processes drawing the solids: 0 or 1; None = as it pays
    camera: ChaseSettings = field(default_factory=ChaseSettings)

    def validate(self) -> None:
        """RunError naming the first option out of range."""
        if not (math.isfinite(self.fps) and 0 < self.fps <= MAX_FPS):
            raise RunError(f"--fps must be in (0, {MAX_FPS:g}], got {self.fps:g}")
        if not (math.isfinite(self.speed) and self.speed > 0):
            raise RunError(f"--speed must be > 0, got {self.speed:g}")
        for name, v in (("--width", self.width), ("--height", self.height)):
            if not MIN_SIZE <= v <= MAX_SIZE or v % 2:
                raise RunError(f"{name} must be an even number of pixels in "
                               f"[{MIN_SIZE}, {MAX_SIZE}], got {v}")
        if self.still_at_s is not None and not math.isfinite(self.still_at_s):
            raise RunError("--still-at must be finite")
        if self.still_at_s is not None and self.still is None:
            raise RunError("--still-at needs --still FILE.png")
        if self.supersample not in (1, 2, 3, 4):
            raise RunError(f"supersample must be 1 to 4, got {self.supersample}")
        if self.workers not in (None, 0, 1):
            raise RunError(f"workers must be 0 or 1, got {self.workers}")


@dataclass
class RenderResult:
    """What was written, how long it took (wall s, in all and per stage of this process),
    and the markers of types not drawn."""

    out: Path
    still: Path | None
    frames: int
    fps: float
    width: int
    height: int
    first_s: float  # the overlay clock of the first and last frames
    last_s: float
    wall_s: float
    stage_s: dict[str, float]
    messages_read: int
    not_drawn: dict[str, int]  # marker types seen and not drawn: count of markers

    @property
    def per_frame_s(self) -> float:
        """Wall seconds per frame, all included."""
        return self.wall_s / max(1, self.frames)


def find_bag(run_dir: Path) -> Path:
    """RUN_DIR/bag, or RUN_DIR itself if it is a bag folder; RunError otherwise."""
    if not run_dir.exists():
        raise RunError(f"no run folder at {run_dir}")
    if not run_dir.is_dir():
        raise RunError(f"{run_dir} is not a run folder")
    if (run_dir / "bag").is_dir():
        return run_dir / "bag"
    if (run_dir / METADATA_FILE).is_file():
        return run_dir
    raise RunError(f"{run_dir} has no bag (no {run_dir / 'bag'} folder)")


def check_output(path: Path, suffix: str, option: str, overwrite: bool) -> None:
    """RunError if ``path`` cannot be (over)written as asked."""
    if path.suffix.lower() != suffix:
        raise RunError(f"{option} {path}: the file name must end in {suffix}")
    if path.is_dir():
        raise RunError(f"{option} {path} is a folder")
    if path.exists() and not overwrite:
        raise RunError(f"{option} {path} exists (--force overwrites it)")
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    if not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        raise RunError(f"{option} {path}: cannot write into {parent}")


def _first_line(exc: BaseException) -> str:
    return (str(exc).strip().splitlines() or [type(exc).__name__])[0]


def _try_writing(pairs: list[tuple[Path, Path]]) -> None:
    """RunError if a temporary file cannot be created (it is created empty; ffmpeg and PIL
    write it later); none is left behind on failure."""
    made: list[Path] = []
    try:
        for target, tmp in pairs:
            try:
                tmp.open("wb").close()
            except OSError as exc:
                raise RunError(f"cannot write {target}: {exc.strerror}") from None
            made.append(tmp)
    except RunError:
        for tmp in made:
            with contextlib.suppress(OSError):
                tmp.unlink()
        raise


def _partial(path: Path) -> Path:
    return path.with_name(f".{path.stem}.partial{path.suffix}")


def _open_writer(path: Path, opts: RenderOptions) -> Generator[None, bytes, None]:
    """imageio-ffmpeg's frame writer (a generator, primed): H.264, yuv420p (even sizes, no
    rescaling to macro blocks), crf 23."""
    import imageio_ffmpeg

    writer = imageio_ffmpeg.write_frames(
        str(path), (opts.width, opts.height), fps=opts.fps, codec="libx264",
        pix_fmt_in="rgb24", pix_fmt_out="yuv420p", quality=None, macro_block_size=2,
        ffmpeg_log_level="error",
        output_params=["-preset", "veryfast", "-crf", "23", "-movflags", "+faststart"])
    writer.send(None)
    return writer


def render_run(run_dir: str | Path, out: str | Path, opts: RenderOptions | None = None,
               progress: Callable[[int, int], None] | None = None) -> RenderResult:
    """Render RUN_DIR's bag into ``out`` (see the module docstring); RunError (or BagError
    for a damaged bag) on anything the user can fix."""
    opts = opts or RenderOptions()
    opts.validate()
    run_dir, out = Path(run_dir), Path(out)
    bag_dir = find_bag(run_dir)
    check_output(out, ".mp4", "--out", opts.overwrite)
    if opts.still is not None:
        check_output(Path(opts.still), ".png", "--still", opts.overwrite)
        if Path(opts.still).resolve() == out.resolve():
            raise RunError("--still and --out name the same file")

    started = time.perf_counter()
    with open_bag(bag_dir) as bag:
        topics = resolve_topics(bag, opts.namespace)
        rover_topic = topics[ROVER_MARKERS]
        assert rover_topic is not None
        t0 = first_time_ns(bag, rover_topic)
        if t0 is None:
            raise RunError(f"{bag_dir}: no messages on {rover_topic}")
        t_end = max(t0, end_time_ns(bag))
        step = opts.speed * 1e9 / opts.fps  # ns of log time per frame
        n = int(math.floor((t_end - t0) / step + 1e-9)) + 1
        sim_clock = (bag.metadata.custom_data or {}).get("exoter_time_source") == "sim"
        origin = 0 if sim_clock else bag.metadata.starting_time_ns
        label = "sim time" if sim_clock else "time"

        def clock(t_ns: int) -> float:
            return (t_ns - origin) * 1e-9

        def frame_time(k: int) -> int:
            return t0 + int(round(k * step))

        k_still = None
        if opts.still is not None:
            if opts.still_at_s is None:
                k_still = (n - 1) // 2
            else:
                k_still = int(round((opts.still_at_s * 1e9 + origin - t0) / step))
                if not 0 <= k_still < n:
                    raise RunError(f"--still-at {opts.still_at_s:g} s is outside the run "
                                   f"({clock(t0):.2f} to {clock(frame_time(n - 1)):.2f} s)")

        for target in [out] + ([Path(opts.still)] if opts.still is not None else []):
            try:
                target.parent.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                raise RunError(f"cannot create {target.parent}: {exc.strerror}") from None
        title = (bag_dir.parent if bag_dir.name == "bag" else bag_dir).resolve().name
        playback = Playback(bag, topics, origin)
        renderer = FrameRenderer(opts.width, opts.height)
        chase = ChaseCamera(opts.width, opts.height, opts.camera)
        trail = Trail()
        not_drawn: dict[str, int] = {}
        t_bag = t_wait = t_encode = 0.0
        writer = None
        solids: InlineSolids | SolidWorker | None = None
        tmp_out = _partial(out)
        tmp_still = _partial(Path(opts.still)) if opts.still is not None else None
        _try_writing([(out, tmp_out)] + ([(Path(opts.still), tmp_still)] if tmp_still else []))

        def prepare(k: int) -> _Pending:
            """Frame k up to the solids: the state, the camera, the ground layer; the solids
            submitted to their renderer."""
            nonlocal t_bag
            tk = frame_time(k)
            ta = time.perf_counter()
            playback.advance_to(tk)
            state = _overlay_state(playback, tk, clock, label, opts.speed, title)
            t_bag += time.perf_counter() - ta
            stores = playback.stores
            camera = chase.update(tk * 1e-9, *_camera_target(playback))
            if state.rover is not None:
                trail.add(state.rover[0], state.rover[1], state.mode)
            state.path = path_stretches(stores[PATH_MARKERS]) or trail.stretches()
            if k == 0 or k == n - 1:
                _count_not_drawn(playback, not_drawn)
            rover, course, path = (stores[ROVER_MARKERS], stores[COURSE_MARKERS],
                                   stores[PATH_MARKERS])
            assert solids is not None
            solids.submit(renderer.solids(rover, course, path), camera, opts.supersample)
            return _Pending(state, camera, renderer.paint(camera, rover, course, path))

        try:
            solids = _solids_backend(opts, n)
            try:
                writer = _open_writer(tmp_out, opts)
            except (OSError, RuntimeError) as exc:
                raise RunError(f"cannot start ffmpeg for {out}: {_first_line(exc)}") from None
            pending = prepare(0)
            for k in range(n):
                current = pending
                # the next frame's solids are drawn (in the worker) while this one finishes
                if k + 1 < n:
                    pending = prepare(k + 1)
                tw = time.perf_counter()
                solid = solids.result()
                t_wait += time.perf_counter() - tw
                img = renderer.finish(current.frame, solid, current.camera, current.state)
                tc = time.perf_counter()
                try:
                    writer.send(img.tobytes())
                except (OSError, RuntimeError) as exc:
                    raise RunError(f"ffmpeg failed writing {out}: {_first_line(exc)}") from None
                t_encode += time.perf_counter() - tc
                if k == k_still and tmp_still is not None:
                    img.save(tmp_still, format="PNG")
                if progress is not None:
                    progress(k + 1, n)
            writer.close()
            writer = None
            os.replace(tmp_out, out)
            if tmp_still is not None:
                os.replace(tmp_still, Path(opts.still))
        finally:
            if solids is not None:
                solids.close()
            if writer is not None:
                with contextlib.suppress(Exception):
                    writer.close()
            for tmp in (tmp_out, tmp_still):
                if tmp is not None:
                    with contextlib.suppress(FileNotFoundError):
                        tmp.unlink()
    stages = renderer.times.as_dict()
    stages["solids wait"] = t_wait
    stages["bag"] = t_bag
    stages["encode"] = t_encode
    return RenderResult(out, Path(opts.still) if opts.still is not None else None, n, opts.fps,
                        opts.width, opts.height, clock(t0), clock(frame_time(n - 1)),
                        time.perf_counter() - started, stages, playback.messages_read,
                        not_drawn)


@dataclass
class _Pending:
    """A frame waiting for its solids."""

    state: OverlayState
    camera: Camera
    frame: np.ndarray


def _solids_backend(opts: RenderOptions, frames: int) -> InlineSolids | SolidWorker:
    """A worker process when it pays (several cores, more than a few frames)."""
    workers = opts.workers
    if workers is None:
        workers = 1 if (os.cpu_count() or 1) >= 2 and frames >= WORKER_MIN_FRAMES else 0
    return SolidWorker() if workers else InlineSolids()


def _camera_target(playback: Playback) -> tuple[tuple[float, float, float], float]:
    """The rover's true position and heading (ground_truth/odom); before the first odometry
    the middle of its solid markers."""
    pose = playback.pose()
    if pose is not None:
        return pose.position, yaw_of(pose.orientation)
    pts = [m.position for m in playback.stores[ROVER_MARKERS] if m.type in SOLIDS]
    if not pts:
        return (0.0, 0.0, 0.0), 0.0
    c = np.mean(np.asarray(pts, float), axis=0)
    return (float(c[0]), float(c[1]), float(c[2])), 0.0


def _overlay_state(playback: Playback, t_ns: int, clock: Callable[[int], float], label: str,
                   speed: float, title: str) -> OverlayState:
    current, charge = playback.current()
    pose = playback.pose()
    rover = None
    if pose is not None:
        rover = (pose.position[0], pose.position[1], yaw_of(pose.orientation))
    return OverlayState(time_s=clock(t_ns), time_label=label, speed=speed,
                        mode=playback.mode(), slip=playback.slip, current_a=current,
                        charge_as=charge, title=title, rover=rover)


def _count_not_drawn(playback: Playback, counts: dict[str, int]) -> None:
    """Note the markers of types the renderer does not draw (arrows, meshes, lists, points):
    per type, the most seen at once."""
    from exoter_viz.render.markers import LINES, TEXT_VIEW_FACING, TYPE_NAMES

    now: dict[str, int] = {}
    for store in playback.stores.values():
        for m in store:
            if m.type not in SOLIDS and m.type not in LINES and m.type != TEXT_VIEW_FACING:
                name = TYPE_NAMES.get(m.type, str(m.type))
                now[name] = now.get(name, 0) + 1
    for name, n in now.items():
        counts[name] = max(counts.get(name, 0), n)
