"""Starting the project's nodes as separate processes, as `ros2 run` would (no ros2 CLI).

* :func:`ros_env` is the environment `scripts/ros_env.sh` makes (venv, LOCALHOST discovery,
  Fast DDS, AMENT_PREFIX_PATH, ros_ws/install sourced), computed once per process.
* :func:`lease_domain_id` hands out a ROS_DOMAIN_ID in 1..100 held by a file lock, so
  concurrent runs on this machine (tests, benchmarks, scenarios) never share a domain.
* :func:`executable_path` resolves ``<package> <executable>`` like `ros2 run`:
  ``get_package_prefix(package)/lib/<package>/<executable>`` via the ament index, falling back
  to the colcon workspace ``ros_ws/install``.
* :func:`start_ros2_run` starts ``ros2 run <package> <executable> --ros-args ...``;
  :meth:`NodeProcess.stop` stops it with SIGINT (as Ctrl-C), then SIGTERM, then SIGKILL.

Every started process gets ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` and its
``ROS_DOMAIN_ID``: DDS traffic stays on loopback.
"""

from __future__ import annotations

import contextlib
import fcntl
import functools
import itertools
import os
import re
import signal
import subprocess
import tempfile
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import IO

from exoter_ros_common.environment import keep_dds_on_loopback

ParamValue = bool | int | float | str | Sequence[bool | int | float | str]

DOMAIN_ID_MIN = 1
DOMAIN_ID_MAX = 100
_LOCK_DIR = Path(tempfile.gettempdir()) / "exoter-ros-domain-locks"
_domain_counter = itertools.count()


def find_repo_root() -> Path | None:
    """The project checkout this module runs from (holds scripts/ros_env.sh), or None."""
    for parent in Path(__file__).resolve().parents:
        if (parent / "scripts" / "ros_env.sh").is_file() and (parent / "src").is_dir():
            return parent
    return None


REPO_ROOT = find_repo_root()
ROS_ENV_SCRIPT = REPO_ROOT / "scripts" / "ros_env.sh" if REPO_ROOT else None
INSTALL_DIR = REPO_ROOT / "ros_ws" / "install" if REPO_ROOT else None


@functools.cache
def ros_env() -> dict[str, str]:
    """The environment of `scripts/ros_env.sh` (colcon install sourced), without ROS_DOMAIN_ID.

    Outside a checkout (no script) it is this process's environment.
    """
    if ROS_ENV_SCRIPT is None:
        env = dict(os.environ)
    else:
        result = subprocess.run(
            [str(ROS_ENV_SCRIPT), "env", "-0"], capture_output=True, check=False, cwd=REPO_ROOT
        )
        if result.returncode != 0:
            raise RuntimeError(
                f"scripts/ros_env.sh failed ({result.returncode}): "
                f"{result.stderr.decode(errors='replace').strip()} -- run 'make setup'"
            )
        env = {}
        for item in result.stdout.split(b"\0"):
            if item:
                key, _, value = item.decode(errors="replace").partition("=")
                env[key] = value
    env.pop("ROS_DOMAIN_ID", None)
    keep_dds_on_loopback(env)
    return env


@contextlib.contextmanager
def lease_domain_id() -> Iterator[int]:
    """Yield a ROS_DOMAIN_ID in [1, 100] that no other leaseholder on this machine holds."""
    _LOCK_DIR.mkdir(parents=True, exist_ok=True)
    span = DOMAIN_ID_MAX - DOMAIN_ID_MIN + 1
    start = (os.getpid() * 31 + next(_domain_counter) * 7) % span
    for offset in range(span):
        domain_id = DOMAIN_ID_MIN + (start + offset) % span
        handle = open(_LOCK_DIR / f"{domain_id}.lock", "w")  # held while leased
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.close()
            continue
        try:
            yield domain_id
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
            handle.close()
        return
    raise RuntimeError(f"all ROS domain ids {DOMAIN_ID_MIN}..{DOMAIN_ID_MAX} are leased")


def executable_path(package: str, executable: str) -> Path:
    """Where `ros2 run` finds an executable: ``<prefix of package>/lib/<package>/<exe>``.

    The prefix comes from the ament index (AMENT_PREFIX_PATH of this process); without one,
    or when it has no such executable, the colcon workspace ``ros_ws/install/<package>``.
    """
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_prefix

        try:
            exe = Path(get_package_prefix(package)) / "lib" / package / executable
        except (PackageNotFoundError, OSError, ValueError):  # OSError: AMENT_PREFIX_PATH unset
            exe = None
    except ImportError:
        exe = None
    if exe is not None and os.access(exe, os.X_OK):
        return exe
    if INSTALL_DIR is not None:
        fallback = INSTALL_DIR / package / "lib" / package / executable
        if os.access(fallback, os.X_OK):
            return fallback
    raise FileNotFoundError(
        f"no executable {executable!r} of package {package!r} (ament index or ros_ws/install); "
        "run 'make setup'"
    )


def format_param_value(value: ParamValue) -> str:
    """A parameter value as the YAML text `-p name:=value` expects (typed as declared)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)  # always has '.', 'e', 'inf' or 'nan', so it parses as a double
    if isinstance(value, str):
        return "'" + value.replace("'", "''") + "'"
    return "[" + ", ".join(format_param_value(v) for v in value) + "]"


ParamsFiles = str | Path | Sequence[str | Path] | None


def ros_args(
    params: Mapping[str, ParamValue] | None = None, params_file: ParamsFiles = None,
    remaps: Mapping[str, str] | None = None,
) -> list[str]:
    """The `--ros-args [-r from:=to ...] [--params-file F ...] -p name:=value ...` part of a
    node's command line (``remaps`` may hold ``__ns`` and ``__node``; ``params_file``: one
    file or several, a later one over an earlier one)."""
    args = ["--ros-args"]
    for source, target in (remaps or {}).items():
        args += ["-r", f"{source}:={target}"]
    files = [params_file] if isinstance(params_file, str | Path) else list(params_file or [])
    for path in files:
        args += ["--params-file", str(path)]
    for name, value in (params or {}).items():
        args += ["-p", f"{name}:={format_param_value(value)}"]
    return args


class NodeProcess(subprocess.Popen):  # type: ignore[type-arg]
    """A node started by :func:`start_ros2_run`; stdout and stderr go to ``log_path``."""

    def __init__(self, args: list[str], env: dict[str, str], log_path: Path) -> None:
        self.log_path = log_path
        self._log: IO[bytes] = open(log_path, "wb")  # closed in stop()
        super().__init__(
            args,
            env=env,
            cwd=REPO_ROOT,
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
        )

    def output(self) -> str:
        """Everything the node printed so far."""
        return self.log_path.read_text(errors="replace")

    def wait_for_output(self, pattern: str, timeout: float) -> re.Match[str]:
        """Wait until the output matches ``pattern`` (regex); raise if it exits or times out."""
        deadline = time.monotonic() + timeout
        regex = re.compile(pattern)
        while True:
            match = regex.search(self.output())
            if match:
                return match
            if self.poll() is not None:
                raise AssertionError(
                    f"node exited ({self.returncode}) before printing {pattern!r}:\n"
                    + self.output()
                )
            if time.monotonic() > deadline:
                raise AssertionError(f"no {pattern!r} within {timeout} s:\n" + self.output())
            time.sleep(0.05)

    def stop(self, timeout: float = 10.0) -> int:
        """SIGINT (as Ctrl-C under `ros2 run`), then SIGTERM, then SIGKILL; the exit code."""
        for sig, wait_s in ((signal.SIGINT, timeout), (signal.SIGTERM, 5.0)):
            if self.poll() is not None:
                break
            self.send_signal(sig)
            try:
                self.wait(wait_s)
            except subprocess.TimeoutExpired:
                continue
        if self.poll() is None:
            self.kill()
            self.wait()
        self._log.close()
        return self.returncode

    def __exit__(self, *exc: object) -> None:
        self.stop()


def start_ros2_run(
    package: str,
    executable: str,
    params: Mapping[str, ParamValue] | None,
    domain_id: int,
    log_path: str | Path,
    params_file: ParamsFiles = None,
    extra_env: Mapping[str, str] | None = None,
    remaps: Mapping[str, str] | None = None,
    arguments: Sequence[str] = (),
) -> NodeProcess:
    """Start ``ros2 run <package> <executable> [arguments] --ros-args ...`` without the ros2
    CLI.

    The executable is resolved by :func:`executable_path`; the environment is
    :func:`ros_env` plus ``ROS_DOMAIN_ID`` (and ``extra_env``); ``remaps`` become ``-r``
    rules (a namespace: ``exoter_ros_common.topics.namespace_remaps``).
    """
    exe = executable_path(package, executable)
    env = dict(ros_env())
    env["ROS_DOMAIN_ID"] = str(domain_id)
    keep_dds_on_loopback(env)
    # log lines reach the log at once: the orchestration waits for some of them
    env.setdefault("RCUTILS_LOGGING_BUFFERED_STREAM", "0")
    env.update(extra_env or {})
    return NodeProcess([str(exe), *arguments, *ros_args(params, params_file, remaps)], env,
                       Path(log_path))
