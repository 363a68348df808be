"""The command-line side of issue 12: sensor profiles and faults on `exoter traverse`,
`exoter campaign nd-estimator`, `exoter sweep-vo`; bad input is one clear line."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest


def _exoter(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "exoter_cli.main", *args],
                          capture_output=True, text=True, timeout=300)


def test_nd_estimator_campaign_reports_errors_against_ground_truth(tmp_path):
    run = _exoter("campaign", "nd-estimator", "--terrains", "2", "--slopes", "3",
                  "--seeds", "1", "--workers", "1", "--out", str(tmp_path))
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "nd_estimator.json").read_text())
    (cell,) = summary["cells"]
    assert summary["protocol"]["sensor_profile"] == "realistic"
    assert cell["terrain"] == 2 and cell["slope_deg"] == 3.0
    assert 0.0 < cell["sigma_rms_error"] < 0.08 and 0.0 < cell["sigma_std_reported"] < 0.08
    assert cell["slope_rms_error_deg"] < 0.5


@pytest.mark.parametrize(("args", "message"), [
    (["traverse", "--sensor-profile", "perfect"], "unknown sensor profile"),
    (["traverse", "--sensor-faults", "/nonexistent/faults.yaml"], "not found"),
    (["sweep-vo", "--out", "OUT", "--sensor-profile", "ideal"], "nothing to scale"),
    (["campaign", "slip", "--out", "OUT", "--sensor-profile", "perfect"],
     "unknown sensor profile"),
    (["campaign", "nd-estimator", "--out", "OUT", "--sensor-profile", "perfect"],
     "unknown sensor profile"),
    (["sweep-vo", "--out", "OUT", "--nd-sources", "filter", "filter"], "--nd-sources"),
    (["campaign", "localization", "--out", "OUT", "--sensor-profiles", "perfect"],
     "unknown sensor profile"),
    (["campaign", "localization", "--out", "OUT", "--terrains", "9"], "terrain"),
    (["traverse", "--nd-source", "kalman"], "invalid choice"),
    (["plot", "slip-seeds", "--out", "OUT"], "slip-seeds needs --summaries"),
    (["plot", "slip-seeds", "--out", "OUT", "--summaries", "/nonexistent.json"],
     "cannot read it"),
])
def test_bad_sensor_input_is_one_clear_error(tmp_path, args, message):
    args = [str(tmp_path / "o") if a == "OUT" else a for a in args]
    run = _exoter(*args)
    assert run.returncode == 2, run.stdout + run.stderr
    # (pybullet prints its build time on import; the rest is the one error line)
    err = [line for line in run.stderr.splitlines() if not line.startswith("pybullet build")]
    assert len(err) == 1 and err[0].startswith("error:") and message in err[0], run.stderr
    assert "Traceback" not in run.stderr
    assert not (tmp_path / "o").exists()


def test_localization_campaign_reports_the_filters_consistency(tmp_path):
    run = _exoter("campaign", "localization", "--sensor-profiles", "realistic", "--terrains",
                  "3", "--seeds", "2", "--workers", "1", "--out", str(tmp_path))
    assert run.returncode == 0, run.stderr
    summary = json.loads((tmp_path / "localization.json").read_text())
    s = summary["profiles"]["realistic"]
    assert s["runs"] == 2 and s["slip_estimates"] > 50
    # the slip's 1-sigma is honest here (a broken one covers 0 % or 100 %)
    assert 0.4 < s["slip_coverage_1sigma"] < 0.9 and 0.3 < s["slip_nees"] < 3.0
    assert s["pose_nees_mean"] < 3 * s["pose_nees_band_95"][1]


def test_plot_slip_seeds_applies_the_installed_lines_to_the_raw_estimates(tmp_path):
    from exoter_core.config import default_config_dir
    from exoter_core.onboard.estimation.slip_correction import SlipCorrection

    line = SlipCorrection.load(default_config_dir() / "slip_correction.yaml").for_factor(1.0)
    camp = tmp_path / "camp"
    camp.mkdir()
    per = {"mean_error": 0.01, "max_error": 0.02}
    (camp / "slip_summary.json").write_text(json.dumps(
        {"seeds": [0, 1], "corrected_loo": {"per_factor": {"1.0": per}}}))
    raw = [0.6, 0.62]  # two runs whose corrected values miss the truth by known amounts
    truth = line.apply(0.6) + 0.01
    (camp / "slip_estimation_eq20.csv").write_text(
        "seed,terrain,speed_factor,sigma_true,sigma_est,error,turn_radius_m\n"
        + "".join(f"{i},1,1.0,{truth},{r},0,inf\n" for i, r in enumerate(raw)))
    run = _exoter("plot", "slip-seeds", "--summaries", str(camp / "slip_summary.json"),
                  "--labels", "x", "--out", str(tmp_path / "o"))
    assert run.returncode == 0, run.stderr
    got = json.loads((tmp_path / "o" / "slip_seed_errors.json").read_text())
    inst = got["profiles"]["x"]["installed_lines"]["1.0"]
    errors = [abs(line.apply(r) - truth) for r in raw]
    assert inst["mean_error"] == pytest.approx(sum(errors) / 2)
    assert inst["max_error"] == pytest.approx(max(errors)) and inst["runs"] == 2
    assert (tmp_path / "o" / "slip_seed_errors.png").stat().st_size > 10_000
