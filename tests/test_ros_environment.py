"""`exoter` from the activated venv (issue 26): `make setup` hooks the project's ROS environment
(scripts/ros_env.bash) into .venv/bin/activate, once; a command that runs nodes without that
environment says so in one line and exits 2, before it starts anything."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_cli import main as cli_main
from exoter_cli.args import UsageError, require_ros_environment

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "scripts"))
import hook_activate  # noqa: E402

BARE_ENV = {"HOME": os.environ.get("HOME", "/root"), "PATH": "/usr/bin:/bin", "LANG": "C.UTF-8"}


def test_the_hook_is_added_once_and_replaced_in_place(tmp_path: Path) -> None:
    env = tmp_path / "ros_env.bash"
    env.write_text("export X=1\n")
    text = "# a venv's activate\nhash -r\n"
    once = hook_activate.hooked(text, env)
    assert once.startswith(text) and once.count(hook_activate.BEGIN) == 1
    assert f'. "{env}"' in once
    assert hook_activate.hooked(once, env) == once  # a second make setup changes nothing
    moved = hook_activate.hooked(once, tmp_path / "elsewhere.bash")
    assert moved.count(hook_activate.BEGIN) == 1 and "elsewhere.bash" in moved
    assert hook_activate.main([str(tmp_path / "none"), str(env)]) == 2


def test_the_activated_venv_has_the_ros_environment() -> None:
    """From a bare shell: `. .venv/bin/activate` then the interface package and rclpy import,
    and DDS stays on loopback."""
    script = ("set -e; . .venv/bin/activate; cd /; python -c 'import os, rclpy, exoter_msgs.msg; "
              "print(os.environ[\"ROS_AUTOMATIC_DISCOVERY_RANGE\"], "
              "os.environ[\"RMW_IMPLEMENTATION\"])'; command -v exoter")
    out = subprocess.run(["bash", "-c", script], cwd=ROOT, env=BARE_ENV, capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.split()
    assert lines[:2] == ["LOCALHOST", "rmw_fastrtps_cpp"]
    assert lines[2] == str(ROOT / ".venv" / "bin" / "exoter")


def test_without_the_environment_a_run_says_so_in_one_line() -> None:
    out = subprocess.run([str(ROOT / ".venv" / "bin" / "exoter"), "run",
                          str(ROOT / "config" / "scenarios" / "smoke.yaml")],
                         cwd="/", env=BARE_ENV, capture_output=True, text=True, timeout=120)
    assert out.returncode == 2, out.stderr
    # (pybullet's own banner, which every command prints when its parser imports the sim)
    lines = [ln for ln in out.stderr.strip().splitlines()
             if not ln.startswith("pybullet build time")]
    assert lines == [
        "error: the ROS environment is not set up (no module 'exoter_msgs'): after `make "
        "setup`, `. .venv/bin/activate` (or run it as `scripts/ros_env.sh exoter ...`)"]


def test_a_missing_ros_module_is_one_line_anywhere(monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    def fails(_args: object) -> int:
        raise ModuleNotFoundError("No module named 'exoter_msgs'", name="exoter_msgs")

    monkeypatch.setattr(cli_main.argparse.ArgumentParser, "parse_args",
                        lambda self, argv=None: type("A", (), {"func": staticmethod(fails)})())
    assert cli_main.main([]) == 2
    assert capsys.readouterr().err.startswith(
        "error: the ROS environment is not set up (no module 'exoter_msgs')")

    def other(_args: object) -> int:
        raise ModuleNotFoundError("No module named 'numpyy'", name="numpyy")

    monkeypatch.setattr(cli_main.argparse.ArgumentParser, "parse_args",
                        lambda self, argv=None: type("A", (), {"func": staticmethod(other)})())
    with pytest.raises(ModuleNotFoundError):  # not the environment: a bug, shown as one
        cli_main.main([])


def test_the_check_passes_here() -> None:
    require_ros_environment()  # the tests run in the ROS environment
    assert issubclass(UsageError, Exception)
