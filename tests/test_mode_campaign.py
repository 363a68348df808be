"""The mode-comparison campaign: Eq. 23 cells, executors, reproducibility, bad input."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_cli.campaign_exec import TaskFailure, run_tasks
from exoter_core.evaluation.mode_campaign import ModeResult, blm_table


def _r(terrain, slope, mode, as_per_m, stuck=False, rep=0):
    # a 10 s run: speed 1 m / 10 s (0 when stuck), current = charge / 10 s
    speed = 0.0 if stuck else 0.1
    return ModeResult(terrain, slope, mode, rep, speed, as_per_m * speed, as_per_m,
                      1.0, as_per_m, stuck)


def test_blm_cells_by_hand():
    results = [
        _r(1, 0.0, "normal_driving", 5.0), _r(1, 0.0, "wheel_walking", 70.0),
        _r(4, 0.0, "normal_driving", 90.0), _r(4, 0.0, "wheel_walking", 60.0),
        _r(5, 9.0, "normal_driving", math.inf, stuck=True), _r(5, 9.0, "wheel_walking", 150.0),
        _r(6, 12.0, "normal_driving", math.inf, True), _r(6, 12.0, "wheel_walking", 1.0, True),
        # a mode is stuck in a cell when its mean speed is below the stuck speed (the
        # lookup's rule): one stuck repetition of two halves the speed, not below it
        _r(2, 3.0, "normal_driving", 4.0), _r(2, 3.0, "normal_driving", 4.0, True, rep=1),
        _r(2, 3.0, "wheel_walking", 80.0),
    ]
    cells = {(c.terrain, c.slope_deg): c for c in blm_table(results)}
    assert cells[1, 0.0].blm == pytest.approx(65.0) and cells[1, 0.0].best_mode == "normal_driving"
    assert cells[4, 0.0].blm == pytest.approx(-30.0) and cells[4, 0.0].best_mode == "wheel_walking"
    assert cells[5, 9.0].best_mode == "wheel_walking"
    assert cells[6, 12.0].best_mode == "stuck" and math.isnan(cells[6, 12.0].blm)
    # pooled: (0.4 A + 0 A) / 2 over (0.1 + 0) / 2 m/s = 4 A s/m, not the runs' mean
    assert cells[2, 3.0].best_mode == "normal_driving"
    assert cells[2, 3.0].av_nd == pytest.approx(4.0)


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
    return subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "modes",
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
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "modes",
                          "--out", str(tmp_path / "o"), *args], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 2, res.stdout + res.stderr
    assert message in res.stderr and "Traceback" not in res.stderr
    assert not (tmp_path / "o" / "modes.csv").exists()


@pytest.mark.graph
def test_ros_transport_gives_the_same_numbers_as_in_process(tmp_path: Path):
    ros = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "modes",
                          "--out", str(tmp_path / "ros"), "--terrains", "2", "--slopes", "3",
                          "--reps", "1", "--duration", "2", "--workers", "1",
                          "--transport", "ros"], capture_output=True, text=True, timeout=300)
    local = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "modes",
                            "--out", str(tmp_path / "local"), "--terrains", "2", "--slopes",
                            "3", "--reps", "1", "--duration", "2", "--workers",
                            "1"], capture_output=True, text=True, timeout=300)
    assert ros.returncode == 0, ros.stderr
    assert local.returncode == 0, local.stderr
    assert (tmp_path / "ros" / "modes.csv").read_text() == (
        tmp_path / "local" / "modes.csv").read_text()


class _Ran(Exception):
    """run_tasks was reached: every check before the campaign's tasks passed."""


def _no_tasks(*args, **kwargs):
    raise _Ran


@pytest.mark.parametrize(("args", "named"), [
    (["--terrains", "1"], "--terrains 1 (full: 1 2 3 4 5 6)"),
    (["--terrains", "1", "2", "3", "4", "5"], "--terrains 1 2 3 4 5 (full: 1 2 3 4 5 6)"),
    (["--slopes", "0"], "--slopes 0 (full: 0 3 6 9 12)"),
    (["--reps", "1"], "--reps 1 (full: 5)"),
    (["--duration", "3"], "--duration 3 (full: 17)"),
    (["--physics-rate", "1000"], "--physics-rate 1000 (full: 500)"),
])
def test_write_refuses_a_partial_protocol_before_any_task(
        tmp_path, config_copy, folder_bytes, monkeypatch, capsys, args, named):
    from exoter_cli import campaign_exec
    from exoter_cli.main import main

    monkeypatch.setattr(campaign_exec, "run_tasks", _no_tasks)
    before = folder_bytes(config_copy)
    assert main(["campaign", "modes", "--out", str(tmp_path / "o"), "--config-dir",
                 str(config_copy), "--write", *args]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --write refuses") and err.count("\n") == 1, err
    assert named in err and str(config_copy / "blm_table.yaml") in err
    assert not (tmp_path / "o").exists() and folder_bytes(config_copy) == before


@pytest.mark.parametrize("args", [
    [],
    ["--slopes", "12", "0", "9", "3", "6", "--terrains", "6", "5", "4", "3", "2", "1"],
    # the same table: ros gives the in-process CSVs; workers and scheduler only place tasks
    ["--transport", "ros", "--workers", "3", "--scheduler", "tcp://127.0.0.1:9"],
])
def test_write_accepts_the_full_protocol(tmp_path, config_copy, monkeypatch, args):
    from exoter_cli import campaign_exec
    from exoter_cli.main import main

    monkeypatch.setattr(campaign_exec, "run_tasks", _no_tasks)
    with pytest.raises(_Ran):
        main(["campaign", "modes", "--out", str(tmp_path / "o"), "--config-dir",
              str(config_copy), "--write", *args])


def test_without_write_the_config_is_untouched_and_out_holds_the_table(
        tmp_path, config_copy, folder_bytes):
    before, out = folder_bytes(config_copy), tmp_path / "o"
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "modes",
                          "--out", str(out), "--terrains", "3", "--slopes", "0", "--reps", "1",
                          "--duration", "1", "--workers", "1", "--config-dir",
                          str(config_copy)], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    assert folder_bytes(config_copy) == before
    table = (out / "blm_table.yaml").read_text()
    assert table.startswith("# Best-locomotion-mode table") and "reps: 1" in table
    assert f"wrote {out / 'blm_table.yaml'}" in res.stdout
    assert f"{config_copy} left as it is" in res.stdout and "--write" in res.stdout


def test_write_installs_the_table_of_the_full_protocol(tmp_path, config_copy, folder_bytes,
                                                       monkeypatch, capsys):
    import exoter_core.protocols as protocols
    from exoter_cli.main import main

    # a tiny "paper protocol", so that the full protocol runs in seconds
    monkeypatch.setattr(protocols, "MODE_SLOPES_DEG", (0.0, 6.0))
    monkeypatch.setattr(protocols, "MODE_REPS", 1)
    monkeypatch.setattr(protocols, "MODE_RUN_S", 1.0)
    before, out = folder_bytes(config_copy), tmp_path / "o"
    assert main(["campaign", "modes", "--out", str(out), "--config-dir", str(config_copy),
                 "--write", "--workers", "1"]) == 0
    after = folder_bytes(config_copy)
    assert {k for k in after if after[k] != before.get(k)} == {"blm_table.yaml"}
    assert after["blm_table.yaml"] == (out / "blm_table.yaml").read_bytes()
    assert f"wrote {config_copy / 'blm_table.yaml'}" in capsys.readouterr().out
