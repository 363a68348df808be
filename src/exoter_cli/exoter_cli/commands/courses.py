"""``exoter courses generate``: courses drawn from a documented distribution.

The distribution and the seeding are :mod:`exoter_core.evaluation.course_generation`'s.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from exoter_cli.args import UsageError, finite, load_config

MAX_COURSES = 100_000


def add_commands(sub: Any) -> None:
    p = sub.add_parser("courses", help="course files: generate a set from a distribution")
    kinds = p.add_subparsers(dest="courses", required=True)
    g = kinds.add_parser(
        "generate", help="N courses drawn from the documented distribution, reproducible "
        "from the seed",
        description="Write N course files (segments, lengths, terrains, slopes, optional "
        "bends; exoter_core.evaluation.course_generation documents the distribution) and "
        "courses.json (what they were made with). Course i depends only on the seed and i.")
    g.add_argument("--n", type=finite(int, 1, MAX_COURSES), required=True,
                   help="number of courses")
    g.add_argument("--seed", type=finite(int, 0, 2**63 - 1), required=True,
                   help="the set's seed (a non-negative integer)")
    g.add_argument("--out", required=True, help="folder for the course files (new or empty)")
    g.add_argument("--bend-fraction", type=finite(float, 0.0, 1.0), default=0.0,
                   help="probability that an interior segment bends (default 0: straight)")
    g.add_argument("--config-dir", default=None, help="config folder (default: the project's)")
    g.set_defaults(func=cmd_courses_generate)


def cmd_courses_generate(args: argparse.Namespace) -> int:
    from exoter_core.evaluation.course_generation import CourseDistribution, write_generated
    from exoter_core.world.course import load_course

    out = Path(args.out)
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise UsageError(f"--out {out}: exists and is not an empty folder (courses are never "
                         "written over)")
    config = load_config(args)
    dist = CourseDistribution(bend_fraction=args.bend_fraction)
    unknown = sorted(set(dist.terrains) - set(config.terrains))
    if unknown:
        raise UsageError(f"the distribution's terrains {unknown} are not in "
                         f"{config.config_dir / 'terrains.yaml'}")
    paths = write_generated(out, args.n, args.seed, dist)
    # what was written loads (the loader's own check)
    lengths = [load_course(p, config).length for p in paths]
    print(f"wrote {len(paths)} courses (seed {args.seed}) into {out}: "
          f"{min(lengths):.2f}-{max(lengths):.2f} m, mean {sum(lengths) / len(lengths):.2f} m; "
          f"{out / 'courses.json'}")
    return 0
