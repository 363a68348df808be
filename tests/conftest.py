"""Test-session set-up: DDS on loopback only, and one ROS_DOMAIN_ID per graph test."""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from exoter_ros_common.environment import keep_dds_on_loopback

# Every test process, and every process it starts, keeps DDS traffic on loopback.
keep_dds_on_loopback()
os.environ.setdefault("RMW_IMPLEMENTATION", "rmw_fastrtps_cpp")
# rclpy's per-process log files go to a scratch folder, not ~/.ros/log.
os.environ.setdefault("ROS_LOG_DIR", tempfile.mkdtemp(prefix="exoter-ros-log-"))

from ros_helpers import (  # noqa: E402
    REPO_ROOT,
    NodeProcess,
    ParamValue,
    lease_domain_id,
    start_ros2_run,
)


@pytest.fixture
def config_copy(tmp_path: Path) -> Path:
    """A copy of the project's config folder: what a test may write into (never config/)."""
    from exoter_core.config import default_config_dir

    dst = tmp_path / "config"
    shutil.copytree(default_config_dir(), dst)
    return dst


@pytest.fixture
def folder_bytes() -> Callable[[Path], dict[str, bytes]]:
    """``folder_bytes(folder)``: every file under it and its bytes (equal snapshots: the
    folder is byte-identical)."""
    def snapshot(folder: Path) -> dict[str, bytes]:
        return {str(p.relative_to(folder)): p.read_bytes()
                for p in sorted(folder.rglob("*")) if p.is_file()}

    return snapshot


@pytest.fixture
def ros_domain_id(monkeypatch: pytest.MonkeyPatch) -> Iterator[int]:
    """A ROS_DOMAIN_ID (1..100) that no other test on this machine uses meanwhile.

    Also exported as ROS_DOMAIN_ID for the duration of the test.
    """
    with lease_domain_id() as domain_id:
        monkeypatch.setenv("ROS_DOMAIN_ID", str(domain_id))
        yield domain_id


@pytest.fixture(autouse=True)
def _graph_tests_get_own_domain(request: pytest.FixtureRequest) -> None:
    """Tests marked `graph` always run on a leased domain, even if they don't ask for it."""
    if request.node.get_closest_marker("graph") is not None:
        request.getfixturevalue("ros_domain_id")


@pytest.fixture
def start_node(tmp_path: Path, ros_domain_id: int) -> Iterator[Callable[..., NodeProcess]]:
    """``start_node(package, params, remaps=None, executable=None, extra_env=None)``: the
    package's node (its
    executable of the same name unless given) as ``ros2 run`` starts it, on the test's
    domain, with ``config/<executable>.yaml`` and ``params`` on top (and
    ``remaps`` as ``-r`` rules: a namespace), its output in
    ``tmp_path``; every node started is stopped after the test."""
    started: list[NodeProcess] = []

    def start(package: str, params: dict[str, ParamValue],
              remaps: dict[str, str] | None = None, executable: str | None = None,
              extra_env: dict[str, str] | None = None) -> NodeProcess:
        executable = executable or package
        log = tmp_path / f"{executable}_{len(started)}.log"
        proc = start_ros2_run(package, executable, params, ros_domain_id, log,
                              REPO_ROOT / "config" / f"{executable}.yaml", remaps=remaps,
                              extra_env=extra_env)
        started.append(proc)
        return proc

    yield start
    for proc in started:
        proc.stop()
