"""The project's configuration (``config/``): one loader for every node and tool, each file's
sections in their own module, every error naming the file and the key.

* :mod:`.reading`: the loader (:class:`~.reading.Section`, :func:`~.reading.load_section`), the
  config folder, :class:`~.reading.ConfigError`;
* :mod:`.rover`: ``rover.yaml``; :mod:`.terrains`: ``terrains.yaml``; :mod:`.locomotion`:
  ``locomotion.yaml``;
* :mod:`.project`: all three as one :class:`~.project.ProjectConfig`.

This face is how the rest of the code imports them.
"""

from exoter_core.config.locomotion import (
    ACCELERATED_STEP_FACTOR_RANGE,
    POSE_FILTER,
    POSE_ONBOARD,
    POSE_SOURCES,
    CalibrationConfig,
    LocomotionConfig,
    PathFollowerConfig,
    PlannerConfig,
    SteeringConfig,
    WheelWalkingConfig,
    load_locomotion,
)
from exoter_core.config.project import (
    ProjectConfig,
    load_project_config,
    with_accelerated_steps,
    with_drive_model,
    with_heading_hold,
    with_pose_source,
)
from exoter_core.config.reading import (
    ConfigError,
    Section,
    config_folder,
    default_config_dir,
    load_section,
    read_yaml,
)
from exoter_core.config.rover import DRIVE_MODELS, LEGS, DriveConfig, RoverConfig, load_rover_config
from exoter_core.config.terrains import SoilModelConfig, TerrainConfig, load_terrains

__all__ = [
    "ACCELERATED_STEP_FACTOR_RANGE", "DRIVE_MODELS", "LEGS", "POSE_FILTER", "POSE_ONBOARD",
    "POSE_SOURCES", "CalibrationConfig", "ConfigError",
    "DriveConfig", "LocomotionConfig", "PathFollowerConfig", "PlannerConfig", "ProjectConfig",
    "RoverConfig", "Section", "SoilModelConfig", "SteeringConfig", "TerrainConfig",
    "WheelWalkingConfig", "config_folder", "default_config_dir", "load_locomotion",
    "load_project_config", "load_rover_config", "load_section", "load_terrains", "read_yaml",
    "with_accelerated_steps", "with_drive_model", "with_heading_hold", "with_pose_source",
]
