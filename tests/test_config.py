"""Config loading: every mistake gives a clear error naming the file and the key."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from exoter_core.config import ConfigError, default_config_dir, load_project_config
from exoter_core.world.ground import Ground
from exoter_core.world.sim import ExoterSim, SimSettings


@pytest.fixture
def config_copy(tmp_path: Path) -> Path:
    dst = tmp_path / "config"
    shutil.copytree(default_config_dir(), dst)
    return dst


def _edit(path: Path, old: str, new: str) -> None:
    text = path.read_text()
    assert old in text, old
    path.write_text(text.replace(old, new, 1))


def test_project_config_loads_and_matches_the_paper_tables():
    cfg = load_project_config()
    r = cfg.rover
    assert r.wheel_radius == 0.07 and r.leg_length == 0.125 and r.body_mass == 11.4
    assert r.wheel_drive.reflected_inertia == pytest.approx(0.199, abs=1e-3)
    assert r.walking_drive.reflected_inertia == pytest.approx(1.574, abs=1e-3)
    assert r.wheel_normal_load == pytest.approx(9.8 * (11.4 + 6 * 0.484) / 6)
    assert sorted(cfg.terrains) == [1, 2, 3, 4, 5, 6]
    assert cfg.terrains[4].sigma_paper == 0.4764 and cfg.terrains[4].rho_paper == 0.2142


@pytest.mark.parametrize(
    ("file", "old", "new", "message"),
    [
        ("rover.yaml", "  wheel_radius_m: 0.07", "  wheel_radus_m: 0.07", "wheel_radus_m"),
        ("rover.yaml", "  wheel_radius_m: 0.07", "  wheel_radiu: 0.07\n  x_m: 1", "unknown key"),
        ("rover.yaml", "  wheel_radius_m: 0.07", "  wheel_radius_m: seven", "must be a number"),
        ("rover.yaml", "  wheel_radius_m: 0.07", "  wheel_radius_m: .nan", "must be finite"),
        ("rover.yaml", "    chassis: 8.7", "    chassis: 9.7", "must equal body_mass_kg"),
        ("rover.yaml", "steering_legs: [fl, fr,", "steering_legs: [fl, xx,", "unknown entries"),
        ("terrains.yaml", "  - id: 2\n", "  - id: 1\n", "defined twice"),
        ("terrains.yaml", "creep_scale: 0.1", "creep_scale: -1", "outside"),
        (
            "locomotion.yaml",
            "planned_body_speed_mps: 0.08",
            "planned_body_speed: 0.08",
            "planned_body_speed",
        ),
        ("rover.yaml", "rover:\n", "rover: [\n", "not valid YAML"),
        ("locomotion.yaml", "pose_source: onboard_pose", "pose_source: gps",
         r"'steering.pose_source' must be one of \['onboard_pose', 'filter'\], got 'gps'"),
    ],
)
def test_bad_config_gives_clear_error(config_copy, file, old, new, message):
    _edit(config_copy / file, old, new)
    with pytest.raises(ConfigError, match=message) as err:
        load_project_config(config_copy)
    assert file in str(err.value) or "YAML" in str(err.value)


def test_missing_config_file_is_named(config_copy):
    (config_copy / "terrains.yaml").unlink()
    with pytest.raises(ConfigError, match="terrains.yaml"):
        load_project_config(config_copy)


def test_missing_config_folder(tmp_path):
    with pytest.raises(ConfigError, match="not found"):
        load_project_config(tmp_path / "nope")


def test_unknown_terrain_id_is_rejected():
    cfg = load_project_config()
    with pytest.raises(ConfigError, match="unknown terrain id 7"):
        ExoterSim(cfg, 7, 0.0)
    with pytest.raises(ConfigError, match="must be an integer"):
        cfg.terrain("2")  # type: ignore[arg-type]


@pytest.mark.parametrize("slope", [31.0, -45.0, float("nan")])
def test_slope_outside_model_is_rejected(slope):
    with pytest.raises(ConfigError, match="slope"):
        Ground.uniform(1, slope)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        (SimSettings(physics_rate_hz=10.0), "physics_rate_hz"),
        (SimSettings(physics_rate_hz=float("inf")), "physics_rate_hz"),
        (SimSettings(seed=-1), "seed"),
    ],
)
def test_bad_sim_settings_are_rejected(settings, message):
    with pytest.raises(ConfigError, match=message):
        ExoterSim(load_project_config(), 1, 0.0, settings)


def test_the_pose_source_is_optional_and_set_in_a_copy(config_copy):
    """steering.pose_source: onboard_pose when absent (config folders from before it);
    with_pose_source sets it in a copy and names a wrong one."""
    from exoter_core.config import with_pose_source

    _edit(config_copy / "locomotion.yaml", "  pose_source: onboard_pose\n", "")
    cfg = load_project_config(config_copy)
    assert cfg.locomotion.steering.pose_source == "onboard_pose"
    assert with_pose_source(cfg, "filter").locomotion.steering.pose_source == "filter"
    assert cfg.locomotion.steering.pose_source == "onboard_pose"
    with pytest.raises(ConfigError, match="pose source 'gps' is not one of"):
        with_pose_source(cfg, "gps")
