"""The slip campaign (Table 5 protocol) and the leave-one-terrain-out correction."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_core.config import ConfigError
from exoter_core.onboard.estimation.slip_correction import SlipCorrection, fit_line, leave_one_out


def test_fit_line_and_leave_one_out_by_hand():
    line = fit_line([0.5, 0.6, 0.7], [0.0, 0.2, 0.4], 1.0)
    assert line.gain == pytest.approx(2.0) and line.offset == pytest.approx(-1.0)
    raw = {1: 0.5, 2: 0.6, 3: 0.7, 4: 0.9}
    truth = {1: 0.0, 2: 0.2, 3: 0.4, 4: 0.5}  # terrain 4 is off the others' line
    loo = leave_one_out(raw, truth, 1.0)
    assert loo[4] == pytest.approx(0.8)  # predicted from terrains 1-3 only
    assert loo[1] != pytest.approx(0.0)  # its own point was left out of its fit


def test_correction_file_round_trip_and_errors(tmp_path: Path):
    corr = SlipCorrection({1.0: fit_line([0.1, 0.2], [0.0, 0.1], 1.0)}, {"date": "x"})
    path = tmp_path / "c.yaml"
    corr.save(path)
    back = SlipCorrection.load(path)
    assert back.for_factor(1.0).apply(0.2) == pytest.approx(0.1)
    assert back.for_factor(2.0) is None
    with pytest.raises(ConfigError, match="not found"):
        SlipCorrection.load(tmp_path / "missing.yaml")


@pytest.mark.parametrize(("text", "message"), [
    ("lines: [{speed_factor: 1}]\n", "missing key 'lines[0].offset'"),
    ("lines: [{speed_factor: true, offset: 0, gain: 1}]\n",
     "'lines[0].speed_factor' must be a number, got True"),
    ("lines: [{speed_factor: 0.5, offset: 0, gain: 1}]\n",
     "'lines[0].speed_factor' = 0.5 outside [1.0, 10.0]"),
    ("lines: [{speed_factor: 1, offset: .nan, gain: 1}]\n", "'lines[0].offset' must be finite"),
    ("lines:\n- {speed_factor: 2, offset: 0, gain: 1}\n- {speed_factor: 2.0, offset: 1, gain: 1}\n",
     "'lines[1].speed_factor' = 2 appears twice"),
    ("lines: []\n", "'lines' must be a non-empty list"),
    ("- 1\n", "top level must be a mapping"),
    ("lines: [\n", "not valid YAML"),
])
def test_a_malformed_correction_file_names_the_key(tmp_path: Path, text: str, message: str):
    path = tmp_path / "slip_correction.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        SlipCorrection.load(path)
    assert str(err.value).startswith(str(path)) and message in str(err.value)


def test_campaign_slip_writes_the_table_and_figures(tmp_path: Path, config_copy, folder_bytes):
    out, before = tmp_path / "slip", folder_bytes(config_copy)
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "slip",
                          "--out", str(out), "--terrains", "2", "4", "6", "--factors", "1", "2",
                          "--duration", "6", "--workers", "2", "--config-dir", str(config_copy)],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr
    # without --write the config is byte-identical; the correction is in --out
    assert folder_bytes(config_copy) == before
    assert sorted(SlipCorrection.load(out / "slip_correction.yaml").lines) == [1.0, 2.0]
    assert f"{config_copy} left as it is" in res.stdout and "--write" in res.stdout
    with open(out / "slip_estimation.csv") as f:
        rows = list(csv.DictReader(f))
    assert list(rows[0]) == ["terrain", "speed_factor", "sigma_true", "sigma_est", "error",
                             "turn_radius_m"]
    assert len(rows) == 6
    for r in rows:
        assert float(r["error"]) == pytest.approx(
            abs(float(r["sigma_est"]) - float(r["sigma_true"])), abs=2e-5)
        if float(r["speed_factor"]) == 1.0:
            assert math.isinf(float(r["turn_radius_m"]))
        elif float(r["sigma_est"]) < 0.9:  # Eq. 21-22: R -> inf as the slip -> 1
            assert 0.3 < float(r["turn_radius_m"]) < 10.0
    summary = json.loads((out / "slip_summary.json").read_text())
    assert set(summary) >= {"corrected_loo", "eq20", "sigma_true", "protocol"}
    assert (out / "fig13_slip_error.png").stat().st_size > 10_000
    assert (out / "fig14_error_vs_turning.png").stat().st_size > 10_000


@pytest.mark.parametrize(("args", "message"), [
    (["--terrains", "1", "2"], "at least 3 terrains"),
    (["--terrains", "7", "1", "2"], "unknown terrain id 7"),
    (["--factors", "0.5"], "outside"),
    (["--duration", "-1"], "outside"),
])
def test_campaign_slip_bad_input(tmp_path: Path, args, message):
    res = subprocess.run([sys.executable, "-m", "exoter_cli.main", "campaign", "slip",
                          "--out", str(tmp_path / "o"), *args], capture_output=True, text=True,
                         timeout=60)
    assert res.returncode == 2 and message in res.stderr and "Traceback" not in res.stderr


@pytest.fixture
def fake_slip_tasks(monkeypatch):
    """campaign_exec.run_tasks without a simulation: made-up true slips and estimates; the
    tasks it was given are listed in the returned list."""
    from types import SimpleNamespace

    from exoter_cli import campaign_exec
    from exoter_core.evaluation.slip_campaign import true_slip_task

    given = []

    def fake(fn, common, tasks, workers, scheduler=None, label=""):
        given.extend(tasks)
        if fn is true_slip_task:
            return [0.15 * t for t in tasks]
        return [SimpleNamespace(terrain=t, speed_factor=k, sigma_est=0.3 + 0.1 * t + 0.01 * k,
                                turn_radius_measured=1.0 / k, seed=seed, valid=[])
                for t, k, seed in tasks]

    monkeypatch.setattr(campaign_exec, "run_tasks", fake)
    return given


@pytest.mark.parametrize(("args", "named"), [
    (["--terrains", "1", "2", "3"], "--terrains 1 2 3 (full: 1 2 3 4 5 6)"),
    (["--factors", "1", "2"], "--factors 1 2 (full: 1 1.25 1.5 1.75 2 3 4 5)"),
    (["--duration", "6"], "--duration 6 (full: 20.6)"),
    (["--every", "2"], "--every 2 (full: 3)"),
    (["--physics-rate", "1000"], "--physics-rate 1000 (full: 500)"),
    (["--sensor-profile", "realistic"], "--sensor-profile realistic (full: ideal)"),
    (["--seeds", "3"], "--seeds 3 (full: 1)"),
])
def test_write_refuses_a_partial_protocol_before_any_task(
        tmp_path, config_copy, folder_bytes, fake_slip_tasks, capsys, args, named):
    from exoter_cli.main import main

    before = folder_bytes(config_copy)
    assert main(["campaign", "slip", "--out", str(tmp_path / "o"), "--config-dir",
                 str(config_copy), "--write", *args]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --write refuses") and err.count("\n") == 1, err
    assert named in err and str(config_copy / "slip_correction.yaml") in err
    assert fake_slip_tasks == [] and not (tmp_path / "o").exists()
    assert folder_bytes(config_copy) == before


def test_write_installs_the_correction_of_the_full_protocol(
        tmp_path, config_copy, folder_bytes, fake_slip_tasks, capsys):
    from exoter_cli.main import main

    before, out = folder_bytes(config_copy), tmp_path / "o"
    # the paper's factors in another order and --workers are still the full protocol
    assert main(["campaign", "slip", "--out", str(out), "--config-dir", str(config_copy),
                 "--write", "--workers", "1", "--factors", "5", "4", "3", "2", "1.75", "1.5",
                 "1.25", "1"]) == 0
    assert len(fake_slip_tasks) == 6 + 6 * 8
    after = folder_bytes(config_copy)
    assert {k for k in after if after[k] != before.get(k)} == {"slip_correction.yaml"}
    assert after["slip_correction.yaml"] == (out / "slip_correction.yaml").read_bytes()
    assert len(SlipCorrection.load(config_copy / "slip_correction.yaml").lines) == 8
    assert f"wrote {config_copy / 'slip_correction.yaml'}" in capsys.readouterr().out


def test_seeds_give_mean_and_max_errors_over_all_of_them(tmp_path, config_copy,
                                                         fake_slip_tasks, capsys):
    import json

    from exoter_cli.main import main

    out = tmp_path / "o"
    assert main(["campaign", "slip", "--out", str(out), "--config-dir", str(config_copy),
                 "--seeds", "3", "--factors", "1", "2", "--sensor-profile", "realistic"]) == 0
    assert sorted({task[2] for task in fake_slip_tasks if isinstance(task, tuple)}) == [0, 1, 2]
    summary = json.loads((out / "slip_summary.json").read_text())
    assert summary["seeds"] == [0, 1, 2]
    assert summary["protocol"]["sensor_profile"] == "realistic"
    per_k = summary["corrected_loo"]["per_factor"]["1.0"]
    assert per_k["runs"] == 3 * 6 and per_k["max_error"] >= per_k["mean_error"] >= 0.0
    header = (out / "slip_estimation.csv").read_text().splitlines()[0]
    assert header.startswith("seed,terrain,speed_factor")
