"""The project's configuration as one record: rover, soil model, terrains and locomotion
from the config folder, and its modified copies."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

from exoter_core.config.locomotion import POSE_SOURCES, LocomotionConfig, load_locomotion
from exoter_core.config.reading import ConfigError, config_folder
from exoter_core.config.rover import DRIVE_MODELS, RoverConfig, load_rover_config
from exoter_core.config.terrains import SoilModelConfig, TerrainConfig, load_terrains


@dataclass(frozen=True)
class ProjectConfig:
    rover: RoverConfig
    soil_model: SoilModelConfig
    terrains: dict[int, TerrainConfig]
    locomotion: LocomotionConfig
    config_dir: Path = field(default=Path("."))

    def terrain(self, terrain_id: int) -> TerrainConfig:
        if isinstance(terrain_id, bool) or not isinstance(terrain_id, int):
            raise ConfigError(f"terrain id must be an integer, got {terrain_id!r}")
        if terrain_id not in self.terrains:
            raise ConfigError(
                f"unknown terrain id {terrain_id}; known: {sorted(self.terrains)}"
            )
        return self.terrains[terrain_id]


def load_project_config(config_dir: str | Path | None = None) -> ProjectConfig:
    """Load ``rover.yaml``, ``terrains.yaml`` and ``locomotion.yaml`` from ``config_dir``.

    Default folder: :func:`default_config_dir`.
    """
    cdir = config_folder(config_dir)
    rover = load_rover_config(cdir / "rover.yaml")
    soil, terrains = load_terrains(cdir / "terrains.yaml")
    locomotion = load_locomotion(cdir / "locomotion.yaml")
    return ProjectConfig(rover=rover, soil_model=soil, terrains=terrains, locomotion=locomotion,
                         config_dir=cdir)


def with_drive_model(config: ProjectConfig, model: str) -> ProjectConfig:
    """``config`` with the joint drive model replaced (a modified copy)."""
    if model not in DRIVE_MODELS:
        raise ConfigError(f"unknown drive model {model!r}; known: {list(DRIVE_MODELS)}")
    return replace(config, rover=replace(config.rover, drive_model=model))


def with_accelerated_steps(config: ProjectConfig, factor: float, every: int) -> ProjectConfig:
    """``config`` with the accelerated-step factor k and period (every n-th full step; 0 =
    on request only) replaced (a modified copy)."""
    ww = replace(config.locomotion.wheel_walking, accelerated_step_factor=factor,
                 accelerated_step_every=every)
    return replace(config, locomotion=replace(config.locomotion, wheel_walking=ww))


def with_heading_hold(config: ProjectConfig, enabled: bool) -> ProjectConfig:
    """``config`` with the planner's heading hold on or off (a modified copy)."""
    st = replace(config.locomotion.steering, heading_hold=enabled)
    return replace(config, locomotion=replace(config.locomotion, steering=st))


def with_pose_source(config: ProjectConfig, source: str) -> ProjectConfig:
    """``config`` with the pose the heading hold and the path follower steer on
    (``steering.pose_source``: onboard_pose or filter; a modified copy); ConfigError for
    another."""
    if source not in POSE_SOURCES:
        raise ConfigError(f"pose source {source!r} is not one of {list(POSE_SOURCES)}")
    st = replace(config.locomotion.steering, pose_source=source)
    return replace(config, locomotion=replace(config.locomotion, steering=st))
