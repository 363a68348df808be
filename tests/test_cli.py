"""The `exoter` command line: outputs, files, and clear errors for user mistakes."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_cli.main import main
from exoter_core.config import load_project_config


def exoter(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "exoter_cli.main", *args],
                          capture_output=True, text=True, cwd=cwd, timeout=300)


def test_calibrate_writes_json_and_config(tmp_path, config_copy):
    # spoil terrain 3's fitted values: calibration must find them again from scratch
    text = (config_copy / "terrains.yaml").read_text()
    lines = text.splitlines(keepends=True)
    i = next(k for k, line in enumerate(lines) if line.strip() == "- id: 3")
    j = next(k for k in range(i, len(lines)) if "fitted:" in lines[k])
    lines[j] = "    fitted: {bekker_modulus: 1.0e+3, shear_strength_coeff: 0.1}\n"
    (config_copy / "terrains.yaml").write_text("".join(lines))
    out = tmp_path / "cal"
    res = exoter("calibrate", "--out", str(out), "--terrains", "3", "--write", "--config-dir",
                 str(config_copy))
    assert res.returncode == 0, res.stdout + res.stderr
    report = json.loads((out / "calibration.json").read_text())
    (t3,) = report["terrains"]
    assert t3["id"] == 3 and t3["sigma_paper"] == 0.1985 and t3["rho_paper"] == 0.118
    assert abs(t3["sigma"] - 0.1985) <= 0.03 and abs(t3["rho"] - 0.118) <= 0.0118
    # the fitted parameters went into the config copy, comments kept, and it loads
    new = (config_copy / "terrains.yaml").read_text()
    assert "# Six calibrated deformable terrains" in new
    cfg = load_project_config(config_copy)
    assert cfg.terrains[3].bekker_modulus == pytest.approx(t3["bekker_modulus"], rel=1e-5)
    assert cfg.terrains[2] == load_project_config().terrains[2]  # others untouched


@pytest.fixture
def fake_calibration(monkeypatch):
    """calibrate_terrain without a simulation: made-up fitted values, accepted; the
    terrains it was asked for are listed in the returned list."""
    import exoter_core.evaluation.calibration as calibration
    from exoter_core.metrics import DrivingFigures

    asked = []

    def fake(config, tid, settings, log=print):
        asked.append(tid)
        t = config.terrains[tid]
        return calibration.TerrainCalibration(
            tid, 1.234e6 * tid, 0.5, DrivingFigures(0.08, 0.08, t.sigma_paper, t.rho_paper,
                                                    1.0, 1.0), t.sigma_paper, t.rho_paper, 1)

    monkeypatch.setattr(calibration, "calibrate_terrain", fake)
    return asked


def _changed_lines(a: Path, b: Path) -> list[str]:
    return [y for x, y in zip(a.read_text().splitlines(), b.read_text().splitlines(),
                              strict=True) if x != y]


def test_calibrate_without_write_leaves_config_alone(tmp_path, config_copy, folder_bytes,
                                                     fake_calibration, capsys):
    before, out = folder_bytes(config_copy), tmp_path / "c"
    assert main(["calibrate", "--out", str(out), "--terrains", "3", "5",
                 "--config-dir", str(config_copy)]) == 0
    assert fake_calibration == [3, 5]
    assert folder_bytes(config_copy) == before
    # the fitted parameters are in OUT: the config's terrains.yaml with their lines replaced
    assert _changed_lines(config_copy / "terrains.yaml", out / "terrains.yaml") == [
        "    fitted: {bekker_modulus: 3.702000e+06, shear_strength_coeff: 0.500000}",
        "    fitted: {bekker_modulus: 6.170000e+06, shear_strength_coeff: 0.500000}"]
    assert (out / "calibration.json").exists()
    stdout = capsys.readouterr().out
    assert f"{config_copy} left as it is" in stdout and "--write" in stdout


def test_calibrate_write_with_a_subset_changes_only_those_terrains(
        tmp_path, config_copy, folder_bytes, fake_calibration, capsys):
    before, out = folder_bytes(config_copy), tmp_path / "c"
    assert main(["calibrate", "--out", str(out), "--terrains", "4", "--write",
                 "--config-dir", str(config_copy)]) == 0
    after = folder_bytes(config_copy)
    assert {k for k in after if after[k] != before.get(k)} == {"terrains.yaml"}
    assert after["terrains.yaml"] == (out / "terrains.yaml").read_bytes()
    new, old = load_project_config(config_copy).terrains, load_project_config().terrains
    assert new[4].bekker_modulus == pytest.approx(4.936e6)
    assert all(new[t] == old[t] for t in old if t != 4)
    assert f"into {config_copy / 'terrains.yaml'}" in capsys.readouterr().out


def test_calibrate_write_refuses_another_physics_rate_before_any_run(
        tmp_path, config_copy, folder_bytes, fake_calibration, capsys):
    before = folder_bytes(config_copy)
    assert main(["calibrate", "--out", str(tmp_path / "c"), "--write", "--physics-rate",
                 "1000", "--config-dir", str(config_copy)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --write refuses") and err.count("\n") == 1
    assert "--physics-rate 1000 (full: 500)" in err
    assert fake_calibration == [] and not (tmp_path / "c").exists()
    assert folder_bytes(config_copy) == before


def test_sim_prints_measurements():
    res = exoter("sim", "--terrain", "4", "--duration", "6")
    assert res.returncode == 0, res.stderr
    assert "slip ratio (Eq. 1)" in res.stdout and "rolling resistance (Eq. 2)" in res.stdout


def test_bench_sim_reports_both_figures():
    res = exoter("bench", "sim", "--duration", "2")
    assert res.returncode == 0, res.stderr
    assert "real-time factor" in res.stdout and "full / bare" in res.stdout


def test_bench_traverse_reports_every_part_of_a_tick():
    """exoter bench traverse: the real-time factor and each part of the traverse's tick (the
    parts of exoter_core.evaluation.traverse.TRAVERSE_PARTS, which the command also checks),
    the resident memory over the run."""
    res = exoter("bench", "traverse", "--duration", "21", "--mode", "normal_driving")
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert "in-process traverse: course demo, normal_driving, realistic sensors" in out
    for part in ("physics (", "state and sensor models", "planner (", "slip estimator",
                 "selector (", "onboard pose", "path follower", "bookkeeping", "the rest"):
        assert part in out, part
    assert "x real time on one core" in out and "the physics alone would allow" in out
    assert "memory: resident" in out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["bench", "traverse", "--course", "nowhere"], "courses/nowhere.yaml"),
        (["bench", "traverse", "--sensor-profile", "bogus"], "unknown sensor profile 'bogus'"),
        (["sim", "--terrain", "9"], "unknown terrain id 9"),
        (["sim", "--slope", "45"], "outside"),
        (["sim", "--duration", "nan"], "must be finite"),
        (["sim", "--terrain", "two"], "not a int"),
        (["calibrate"], "--out"),
        (["calibrate", "--out", "x", "--terrains", "0"], "outside"),
        (["sim", "--config-dir", "/nonexistent"], "config folder not found"),
        (["bogus"], "invalid choice"),
        (["campaign", "modes", "--out", "x", "--slopes", "0", "6", "0"],
         "--slopes lists 0 twice"),
        (["campaign", "modes", "--out", "x", "--terrains", "1", "2", "1"],
         "--terrains lists 1 twice"),
        (["campaign", "slip", "--out", "x", "--factors", "2", "2", "3"],
         "--factors lists 2 twice"),
    ],
)
def test_user_mistakes_give_one_line_error_and_exit_2(args, message):
    res = exoter(*args)
    assert res.returncode == 2
    assert message in res.stderr
    assert "Traceback" not in res.stderr


def test_broken_config_is_a_clear_error(config_copy):
    (config_copy / "rover.yaml").write_text("rover: {}\nmotors: {}\n")
    res = exoter("sim", "--config-dir", str(config_copy))
    assert res.returncode == 2 and "missing key" in res.stderr and "Traceback" not in res.stderr
