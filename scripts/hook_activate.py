"""Add the project's ROS environment to a venv's activate script (``make setup``).

    python scripts/hook_activate.py VENV/bin/activate scripts/ros_env.bash

Appends one marked block that sources ``ros_env.bash`` (by its absolute path) at the end of
the activate script, or replaces the block already there, so a second run changes nothing.
"""

from __future__ import annotations

import sys
from pathlib import Path

BEGIN = "# >>> exoter ROS environment (make setup: scripts/hook_activate.py) >>>"
END = "# <<< exoter ROS environment <<<"


def hooked(text: str, env_script: Path) -> str:
    """``text`` (an activate script) with the block sourcing ``env_script``, once."""
    block = (f"{BEGIN}\n"
             f"# the workspace, loopback-only DDS and the RMW, as scripts/ros_env.sh sets them\n"
             f'if [ -n "${{BASH_VERSION:-}}" ]; then\n'
             f'    . "{env_script}"\n'
             f"else\n"
             f'    echo "exoter: the ROS environment needs bash; run commands through '
             f'scripts/ros_env.sh" >&2\n'
             f"fi\n"
             f"{END}\n")
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        tail = rest.split(END, 1)[1].lstrip("\n")
        return head + block + tail
    return text.rstrip("\n") + "\n\n" + block


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print("usage: hook_activate.py VENV/bin/activate ENV_SCRIPT", file=sys.stderr)
        return 2
    activate, env_script = Path(argv[0]), Path(argv[1]).resolve()
    if not activate.is_file() or not env_script.is_file():
        print(f"error: {activate if not activate.is_file() else env_script}: no such file",
              file=sys.stderr)
        return 2
    text = activate.read_text()
    new = hooked(text, env_script)
    if new != text:
        activate.write_text(new)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
