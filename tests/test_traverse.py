"""The closed loop in one process (sim, planner, estimator pipeline, selector cores)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from exoter_core.config import default_config_dir, load_project_config
from exoter_core.evaluation.traverse import ADAPTIVE, ORACLE, run_traverse
from exoter_core.onboard.estimation.slip_correction import CORRECTION_FILE, SlipCorrection
from exoter_core.onboard.selection.blm_table import load_blm_table
from exoter_core.onboard.selection.mode_selection import DecisionCode
from exoter_core.sensors.profile import load_sensor_profile
from exoter_core.world.course import load_course

# hard flat ground, then loose soil (terrain 5) at 6 deg: in the BLM table normal driving
# stalls there and wheel walking climbs
TWO_SEGMENTS = """name: hard_then_loose_slope
start_x_m: -1.0
segments:
  - {length_m: 1.5, terrain: 1, slope_deg: 0.0}
  - {length_m: 3.0, terrain: 5, slope_deg: 6.0}
"""


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    config = load_project_config()
    path = Path(tmp_path_factory.mktemp("course")) / "two.yaml"
    path.write_text(TWO_SEGMENTS)
    return (config, load_course(path, config),
            load_blm_table(config.config_dir / "blm_table.yaml"),
            SlipCorrection.load(config.config_dir / CORRECTION_FILE))


def test_adaptive_run_switches_once_to_wheel_walking_on_the_loose_slope(setup):
    config, course, table, correction = setup
    run = run_traverse(config, course, ADAPTIVE, table, correction, max_duration_s=25.0)
    assert [d.mode for d in run.switches] == ["wheel_walking"]
    (switch,) = run.switches
    x_at_switch = run.x[int(round(switch.t * 50))]
    assert x_at_switch > 0.5  # on the slope (it starts at x = 0.5)
    assert switch.code is DecisionCode.SWITCH
    assert "terrain 5" in switch.reason or "terrains 4 and 5" in switch.reason
    assert run.active_mode[-1] == "wheel_walking"
    assert any(d.request_step for d in run.decisions)  # it asked for accelerated steps
    assert run.ended_by == "duration" and run.x[-1] > x_at_switch + 0.2  # and climbs


def test_with_the_realistic_sensors_it_still_switches_once_on_the_slope(setup):
    config, course, table, correction = setup
    sensors = load_sensor_profile(config.config_dir, "realistic")
    run = run_traverse(config, course, ADAPTIVE, table, correction, max_duration_s=25.0,
                       sensors=sensors)
    assert [d.mode for d in run.switches] == ["wheel_walking"]
    assert run.x[int(round(run.switches[0].t * 50))] > 0.5
    nd = [e for e in run.estimates if e.source == "normal_driving" and e.valid]
    # one ND estimate per visual-odometry update (1 Hz), each with its uncertainty
    assert 5 <= len(nd) <= 25 and all(0.0 < e.sigma_std < 0.1 for e in nd)
    assert "+-" in run.switches[0].reason


def test_the_oracle_switches_where_the_ground_changes(setup):
    config, course, table, correction = setup
    run = run_traverse(config, course, ORACLE, table, correction, max_duration_s=25.0)
    assert [d.mode for d in run.switches] == ["wheel_walking"]
    (switch,) = run.switches
    assert switch.code is DecisionCode.PLANNED and "terrain 5, slope 6 deg" in switch.reason
    assert run.x[int(round(switch.t * 50))] == pytest.approx(0.5, abs=0.01)
    assert not run.estimates or all(e.source for e in run.estimates)


def test_fixed_normal_driving_stalls_on_the_loose_slope(setup):
    config, course, table, correction = setup
    run = run_traverse(config, course, "normal_driving", table, correction,
                       max_duration_s=60.0, no_progress_s=10.0)
    assert run.ended_by == "no_progress" and not run.decisions
    assert 0.5 < run.x[-1] < 1.0


def test_unknown_mode_is_refused(setup):
    config, course, table, correction = setup
    with pytest.raises(ValueError, match="adaptive"):
        run_traverse(config, course, "crawl", table, correction, 1.0)


def _exoter(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "exoter_cli.main", *args],
                          capture_output=True, text=True, timeout=300)


def test_traverse_command_drives_a_course_and_writes_its_figures(tmp_path):
    course = tmp_path / "two.yaml"
    course.write_text(TWO_SEGMENTS)
    run = _exoter("traverse", "--course", str(course), "--modes", "adaptive",
                  "--max-duration", "20", "--out", str(tmp_path / "figs"))
    assert run.returncode == 0, run.stderr
    assert "-> wheel_walking" in run.stdout and "accelerated-step request" in run.stdout
    assert (tmp_path / "figs" / "traverse_slip.png").stat().st_size > 10_000


@pytest.mark.parametrize(("args", "message"), [
    (["--course", "nope"], "config file not found"),
    (["--stale-after", "-1"], "--stale-after: -1.0 outside"),
    (["--modes", "crawl"], "invalid choice: 'crawl'"),
    (["--modes", "adaptive", "adaptive"], "--modes lists adaptive twice"),
    (["--modes", "normal_driving", "--out", "figs"], "--out writes the adaptive run's figures: "
     "add adaptive to --modes"),
    (["--out", __file__], f"--out {__file__}: exists and is not a folder"),
    (["--factor", "1.3"], "--factor 1.3: "),
])
def test_traverse_command_bad_input_is_one_clear_error(args, message):
    run = _exoter("traverse", *args)
    assert run.returncode == 2 and message in run.stderr and "Traceback" not in run.stderr
    assert run.stdout == ""  # refused before any run


def test_a_bad_selector_parameter_file_is_named(tmp_path):
    config = tmp_path / "config"
    shutil.copytree(default_config_dir(), config)
    params = config / "exoter_mode_selector.yaml"
    params.write_text(params.read_text().replace("hysteresis: 0.2", "hysteresis: high"))
    run = _exoter("traverse", "--config-dir", str(config), "--modes", "adaptive")
    assert run.returncode == 2 and "Traceback" not in run.stderr, run.stderr
    assert f"error: {params}: hysteresis = 'high' must be a number" in run.stderr
