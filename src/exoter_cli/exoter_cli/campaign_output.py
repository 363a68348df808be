"""What the campaign commands share: the terrains asked for, the commit, the install line."""

from __future__ import annotations

import subprocess
from pathlib import Path

from exoter_cli.args import no_repeats


def checked_terrains(config, asked: list[int] | None) -> list[int]:  # noqa: ANN001
    """The terrains of ``--terrains`` (all of the config's by default), each checked."""
    terrains = asked or sorted(config.terrains)
    for t in terrains:
        config.terrain(t)
    no_repeats("--terrains", terrains)
    return terrains


def git_commit() -> str:
    """The checkout's short commit hash ('' outside a git checkout)."""
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True,
                              text=True, timeout=5, cwd=Path(__file__).parent).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def print_install(installed: Path, made: Path, written: bool) -> None:
    """Say whether the config file was replaced, and if not how to install the result."""
    if written:
        print(f"wrote {installed} (installed into the config folder)")
    else:
        print(f"{installed.parent} left as it is; to install the result there, re-run the "
              f"full protocol with --write (or copy {made} by hand)")
