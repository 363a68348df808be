"""`exoter render RUN_DIR --out FILE.mp4`: a video of a recorded run, rendered headless from
its bag (:mod:`exoter_viz.render`)."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from exoter_cli.args import UsageError, finite


def cmd_render(args: argparse.Namespace) -> int:
    """Render the run; print what was written and the cost per frame."""
    from exoter_viz.render import RenderOptions, RunError, render_run

    opts = RenderOptions(fps=args.fps, speed=args.speed, width=args.width, height=args.height,
                         still=Path(args.still) if args.still else None,
                         still_at_s=args.still_at, overwrite=args.force,
                         namespace=args.namespace)
    tty = sys.stderr.isatty()

    def progress(k: int, n: int) -> None:
        if tty and (k == n or k % 10 == 0):
            print(f"\rframe {k}/{n}", end="" if k < n else "\n", file=sys.stderr, flush=True)

    try:
        result = render_run(args.run_dir, args.out, opts, progress=progress)
    except RunError as exc:
        raise UsageError(str(exc)) from None
    video_s = result.frames / result.fps
    print(f"wrote {result.out}: {result.frames} frames {result.width}x{result.height} at "
          f"{result.fps:g} fps ({video_s:.1f} s of video; {result.first_s:.1f} to "
          f"{result.last_s:.1f} s of the run at x{args.speed:g})")
    if result.still is not None:
        print(f"wrote {result.still}")
    stages = ", ".join(f"{k} {1000 * v / max(1, result.frames):.1f}"
                       for k, v in result.stage_s.items())
    print(f"{1000 * result.per_frame_s:.1f} ms per frame ({result.wall_s:.1f} s in all; "
          f"ms per frame: {stages})")
    if result.not_drawn:
        shown = ", ".join(f"{n} {t}" for t, n in sorted(result.not_drawn.items()))
        print(f"note: markers of types not drawn: {shown}")
    return 0


def add_commands(sub: argparse._SubParsersAction) -> None:
    """Add ``exoter render``."""
    p = sub.add_parser(
        "render", help="a video (MP4) of a recorded run, rendered headless from its bag",
        description="Render RUN_DIR/bag (a run of `exoter run`, recorded with the "
        "simulation's markers) as Foxglove's 3D panel shows it: the rover, course and path "
        "markers seen by a camera following the true pose, with the simulated time, the "
        "locomotion mode, the latest valid slip estimate and the total current, and a top "
        "view of the path by mode. Frame k shows the state at t0 + k * speed / fps.")
    p.add_argument("run_dir", metavar="RUN_DIR", help="run folder (with bag/), or a bag folder")
    p.add_argument("--out", required=True, metavar="FILE.mp4", help="the video file to write")
    p.add_argument("--fps", type=finite(float, 0.1, 120.0), default=10.0,
                   help="frames per second of video (default 10)")
    p.add_argument("--speed", type=finite(float, 0.01, 1000.0), default=1.0,
                   help="playback speed: simulated seconds per second of video (default 1)")
    p.add_argument("--width", type=finite(int, 64, 3840), default=960,
                   help="frame width, even (default 960)")
    p.add_argument("--height", type=finite(int, 64, 3840), default=540,
                   help="frame height, even (default 540)")
    p.add_argument("--still", default=None, metavar="FILE.png",
                   help="also write one frame as a PNG")
    p.add_argument("--still-at", type=finite(float), default=None, metavar="S",
                   help="the still's time on the overlay's clock, s (default: mid-run)")
    p.add_argument("--namespace", default=None,
                   help="the rover's namespace in the bag (default: the one with rover markers)")
    p.add_argument("--force", action="store_true", help="overwrite existing files")
    p.set_defaults(func=cmd_render)
