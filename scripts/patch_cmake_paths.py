#!/usr/bin/env python3
"""Point the PyPI ROS wheels' CMake exports at this machine's Python and numpy headers.

Why: the ROS 2 Jazzy wheels were built in a manylinux container, and the CMake targets
they export (``$VIRTUAL_ENV/share/<pkg>/cmake/*.cmake``, e.g. the
``<pkg>__rosidl_generator_py`` exports of std_msgs) name that builder's include folders,
``/opt/python/cp311-cp311/include/python3.11`` and
``/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include``. CMake refuses an
imported target whose INTERFACE_INCLUDE_DIRECTORIES do not exist, so building an interface
package (``rosidl_generate_interfaces``, src/exoter_msgs) against the wheels fails until
those two strings name this interpreter's include folder (``sysconfig``) and this numpy's
(``numpy.get_include()``). See DESIGN.md section 3, step 2.

Run with the venv's python (it reads its own sysconfig and numpy)::

    .venv/bin/python scripts/patch_cmake_paths.py [PREFIX]

PREFIX defaults to ``sys.prefix`` (the venv). Idempotent: files already patched are left
alone (and keep their mtime); prints how many files it rewrote.
"""

from __future__ import annotations

import sys
import sysconfig
from pathlib import Path

import numpy

BUILDER_PYTHON_INCLUDE = "/opt/python/cp311-cp311/include/python3.11"
BUILDER_NUMPY_INCLUDE = "/opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include"


def replacements() -> dict[str, str]:
    """The wheel builder's include paths -> this interpreter's and this numpy's."""
    return {
        BUILDER_NUMPY_INCLUDE: numpy.get_include(),
        BUILDER_PYTHON_INCLUDE: sysconfig.get_paths()["include"],
    }


def patch_file(path: Path, subs: dict[str, str]) -> bool:
    """Rewrite the builder paths in ``path``; True if the file changed."""
    text = path.read_text(encoding="utf-8")
    new = text
    for old, replacement in subs.items():
        if old != replacement:
            new = new.replace(old, replacement)
    if new == text:
        return False
    path.write_text(new, encoding="utf-8")
    return True


def patch_prefix(prefix: Path) -> int:
    """Patch every ``share/**/cmake/*.cmake`` under ``prefix``; the number of files rewritten."""
    subs = replacements()
    changed = 0
    for path in sorted((prefix / "share").glob("**/cmake/*.cmake")):
        if path.is_file() and patch_file(path, subs):
            changed += 1
    return changed


def main(argv: list[str]) -> int:
    if len(argv) > 1:
        print(f"usage: {Path(__file__).name} [PREFIX]", file=sys.stderr)
        return 2
    prefix = Path(argv[0]) if argv else Path(sys.prefix)
    if not (prefix / "share").is_dir():
        print(f"patch_cmake_paths: no share/ under {prefix}", file=sys.stderr)
        return 2
    changed = patch_prefix(prefix)
    print(f"patch_cmake_paths: {changed} CMake file(s) under {prefix}/share rewritten")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
