"""The mode-comparison campaign: Eq. 23 cells, executors, reproducibility, bad input."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_bringup.campaign_exec import TaskFailure, run_tasks
from exoter_core.mode_campaign import ModeResult, blm_table


def _r(terrain, slope, mode, as_per_m, stuck=False, rep=0):
    return ModeResult(terrain, slope, mode, rep, 0.05, 1.0, 10.0, 1.0, as_per_m, stuck)


def test_blm_cells_by_hand():
    results = [
        _r(1, 0.0, "normal_driving", 5.0), _r(1, 0.0, "wheel_walking", 70.0),
        _r(4, 0.0, "normal_driving", 90.0), _r(4, 0.0, "wheel_walking", 60.0),
        _r(5, 9.0, "normal_driving", math.inf, stuck=True), _r(5, 9.0, "wheel_walking", 150.0),
        _r(6, 12.0, "normal_driving", math.inf, True), _r(6, 12.0, "wheel_walking", 1.0, True),
        # one stuck repetition disqualifies the mode in that cell
        _r(2, 3.0, "normal_driving", 4.0), _r(2, 3.0, "normal_driving", 4.0, True, rep=1),
        _r(2, 3.0, "wheel_walking", 80.0),
    ]
    cells = {(c.terrain, c.slope_deg): c for c in blm_table(results)}
    assert cells[1, 0.0].blm == pytest.approx(65.0) and cells[1, 0.0].best_mode == "normal_driving"
    assert cells[4, 0.0].blm == pytest.approx(-30.0) and cells[4, 0.0].best_mode == "wheel_walking"
    assert cells[5, 9.0].best_mode == "wheel_walking"
    assert cells[6, 12.0].best_mode == "stuck" and math.isnan(cells[6, 12.0].blm)
    assert cells[2, 3.0].best_mode == "wheel_walking"


def _maybe_crash(scale: float, task: int) -> float:
    if task == 3:
        raise RuntimeError("boom")
    return scale * task


@pytest.mark.parametrize("workers", [1, 2])
def test_a_crashed_task_is_reported_and_the_rest_finish(workers):
    results = run_tasks(_maybe_crash, (2.0,), list(range(6)), workers, label="test")
    assert [r for r in results if not isinstance(r, TaskFailure)] == [0, 2, 4, 8, 10]
    (fail,) = [r for r in results if isinstance(r, TaskFailure)]
    assert fail.task == 3 and "boom" in fail.error


def _campaign(out: Path, *extra: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "exoter_bringup.cli", "campaign", "modes",
                           "--out", str(out), "--terrains", "3", "--slopes", "0", "6",
                           "--reps", "2", "--duration", "3", *extra],
                          capture_output=True, text=True, timeout=300)


def test_same_seeds_give_byte_identical_csvs(tmp_path: Path):
    a, b = _campaign(tmp_path / "a", "--workers", "2"), _campaign(tmp_path / "b", "--workers", "1")
    assert a.returncode == 0 and b.returncode == 0, a.stderr + b.stderr
    for name in ("modes.csv", "blm.csv"):
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes()
    lines = (tmp_path / "a" / "modes.csv").read_text().splitlines()
    assert lines[0] == ("terrain,slope_deg,mode,rep,speed_mps,current_a,charge_as,distance_m,"
                        "as_per_m,stuck,wheel_slip")
    assert len(lines) == 1 + 2 * 2 * 2
    for fig in ("fig09_current_a", "fig10_speed_mps", "fig11_as_per_m", "fig12_blm_map"):
        assert (tmp_path / "a" / f"{fig}.png").stat().st_size > 5_000


def test_dask_local_cluster_gives_the_same_numbers(tmp_path: Path):
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster:
        dask_run = _campaign(tmp_path / "dask", "--scheduler", cluster.scheduler_address)
    local = _campaign(tmp_path / "local", "--workers", "1")
    assert dask_run.returncode == 0, dask_run.stderr
    assert local.returncode == 0, local.stderr
    assert (tmp_path / "dask" / "modes.csv").read_bytes() == (
        tmp_path / "local" / "modes.csv").read_bytes()


@pytest.mark.parametrize(("args", "message"), [
    (["--terrains", "9"], "unknown terrain id 9"),
    (["--duration", "-5"], "outside"),
    (["--slopes", "45"], "outside"),
    (["--scheduler", "tcp://127.0.0.1:9"], "cannot reach the Dask scheduler"),
])
def test_bad_input_is_a_clear_error_before_any_work(tmp_path: Path, args, message):
    res = subprocess.run([sys.executable, "-m", "exoter_bringup.cli", "campaign", "modes",
                          "--out", str(tmp_path / "o"), *args], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2, res.stdout + res.stderr
    assert message in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o" / "modes.csv").exists()


@pytest.mark.graph
def test_ros_transport_gives_the_same_numbers_as_in_process(tmp_path: Path):
    ros = subprocess.run([sys.executable, "-m", "exoter_bringup.cli", "campaign", "modes",
                          "--out", str(tmp_path / "ros"), "--terrains", "2", "--slopes", "3",
                          "--reps", "1", "--duration", "2", "--workers", "1",
                          "--transport", "ros"], capture_output=True, text=True, timeout=300)
    local = subprocess.run([sys.executable, "-m", "exoter_bringup.cli", "campaign", "modes",
                            "--out", str(tmp_path / "local"), "--terrains", "2", "--slopes",
                            "3", "--reps", "1", "--duration", "2", "--workers",
                            "1"], capture_output=True, text=True, timeout=300)
    assert ros.returncode == 0, ros.stderr
    assert local.returncode == 0, local.stderr
    assert (tmp_path / "ros" / "modes.csv").read_text() == (
        tmp_path / "local" / "modes.csv").read_text()
