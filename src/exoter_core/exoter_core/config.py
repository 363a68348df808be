"""Loading and validation of the project's YAML configuration (``config/``).

One loader for every node and tool. Every error names the file and the key.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import yaml

# The joint drive models of exoter_core.world.drives (its docstring says what each one is).
DRIVE_MODELS = ("physical", "paper_eq8", "lossless_gear")

# k of an accelerated wheel-walking step (Section 3): the loader's bounds, also the node's
ACCELERATED_STEP_FACTOR_RANGE = (1.0, 10.0)

LEGS = ("fl", "fr", "ml", "mr", "rl", "rr")


class ConfigError(ValueError):
    """A configuration file is missing, malformed or has a bad value."""


def default_config_dir() -> Path:
    """The config folder: ``$EXOTER_CONFIG_DIR``, the source tree, or the installed share dir."""
    env = os.environ.get("EXOTER_CONFIG_DIR")
    if env:
        return Path(env)
    here = Path(__file__).resolve()
    for parent in here.parents:
        if (parent / "config" / "rover.yaml").is_file():
            return parent / "config"
    try:  # colcon / ament install: share/exoter_core/config
        from ament_index_python.packages import get_package_share_directory

        return Path(get_package_share_directory("exoter_core")) / "config"
    except Exception as exc:  # noqa: BLE001 - any failure means "not found"
        raise ConfigError(
            "cannot find the config folder: set EXOTER_CONFIG_DIR or pass config_dir"
        ) from exc


def config_folder(config_dir: str | Path | None = None) -> Path:
    """``config_dir`` ('' or None: :func:`default_config_dir`), which must exist."""
    cdir = Path(config_dir).expanduser() if config_dir else default_config_dir()
    if not cdir.is_dir():
        raise ConfigError(f"config folder not found: {cdir}")
    return cdir


class _Section:
    """A mapping read from one YAML file, with the key path for error messages."""

    def __init__(self, data: Any, file: str, path: str = "") -> None:
        if not isinstance(data, dict):
            where = path or "top level"
            raise ConfigError(f"{file}: {where} must be a mapping, got {type(data).__name__}")
        self.data = data
        self.file = file
        self.path = path

    def _key(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def _raw(self, key: str) -> Any:
        if key not in self.data:
            raise ConfigError(f"{self.file}: missing key '{self._key(key)}'")
        return self.data[key]

    def section(self, key: str) -> _Section:
        return _Section(self._raw(key), self.file, self._key(key))

    def number(
        self, key: str, lo: float | None = None, hi: float | None = None, default: Any = None
    ) -> float:
        if default is not None and key not in self.data:
            return float(default)
        value = self._raw(key)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be a number, got {value!r}"
            )
        value = float(value)
        if not math.isfinite(value):
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be finite, got {value}")
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' = {value} outside [{lo}, {hi}]"
            )
        return value

    def integer(self, key: str, lo: int | None = None, hi: int | None = None) -> int:
        value = self._raw(key)
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be an integer, got {value!r}"
            )
        if (lo is not None and value < lo) or (hi is not None and value > hi):
            raise ConfigError(f"{self.file}: '{self._key(key)}' = {value} outside [{lo}, {hi}]")
        return value

    def numbers(self, key: str, length: int) -> list[float]:
        value = self._raw(key)
        if not isinstance(value, list) or len(value) != length:
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' must be a list of {length} numbers"
            )
        sub = _Section({str(i): v for i, v in enumerate(value)}, self.file, self._key(key))
        return [sub.number(str(i)) for i in range(length)]

    def items(self, key: str) -> list[_Section]:
        value = self._raw(key)
        if not isinstance(value, list) or not value:
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be a non-empty list")
        return [_Section(v, self.file, f"{self._key(key)}[{i}]") for i, v in enumerate(value)]

    def string_list(self, key: str, allowed: tuple[str, ...]) -> list[str]:
        value = self._raw(key)
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{self.file}: '{self._key(key)}' must be a list of strings")
        bad = [v for v in value if v not in allowed]
        if bad:
            raise ConfigError(
                f"{self.file}: '{self._key(key)}' has unknown entries {bad}; "
                f"allowed {list(allowed)}"
            )
        return list(value)

    def choice(self, key: str, allowed: tuple[str, ...], default: str) -> str:
        """An optional string that must be one of ``allowed``."""
        if key not in self.data:
            return default
        value = self._raw(key)
        if not isinstance(value, str) or value not in allowed:
            raise ConfigError(f"{self.file}: {self._key(key)} must be one of {list(allowed)}, "
                              f"got {value!r}")
        return value

    def check_no_unknown(self, known: set[str]) -> None:
        unknown = sorted(set(self.data) - known)
        if unknown:
            where = f"in '{self.path}'" if self.path else "at top level"
            raise ConfigError(f"{self.file}: unknown key(s) {unknown} {where} (mistyped?)")


def _read_yaml(path: Path) -> Any:
    if not path.is_file():
        raise ConfigError(f"config file not found: {path}")
    try:
        return yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise ConfigError(f"{path}: not valid YAML: {exc}") from exc


@dataclass(frozen=True)
class DriveConfig:
    """One joint drive (Table 2): motor + gear."""

    gear_ratio: float
    efficiency: float
    torque_constant: float
    rotor_inertia: float
    max_current: float  # the drive's current limit (peak), A
    backdrive_efficiency: float = math.nan  # e_back (drives.py); NaN: = efficiency

    def __post_init__(self) -> None:
        if math.isnan(self.backdrive_efficiency):
            object.__setattr__(self, "backdrive_efficiency", self.efficiency)

    @property
    def reflected_inertia(self) -> float:
        """Rotor inertia seen at the joint, J_m G^2 (kg m^2)."""
        return self.rotor_inertia * self.gear_ratio**2

    @property
    def max_torque(self) -> float:
        """Joint torque limit tau_max = k I_max G e (N m)."""
        return self.torque_constant * self.max_current * self.gear_ratio * self.efficiency



@dataclass(frozen=True)
class RoverConfig:
    """Rover dimensions, masses and drives (Tables 1-2, DESIGN.md section 4)."""

    wheel_radius: float
    wheel_width: float
    leg_length: float
    gravity: float
    wheel_mass: float
    body_mass: float
    wheel_inertia: float
    chassis_mass: float
    bogie_mass: float
    leg_mass: float
    chassis_size: tuple[float, float, float]
    wheel_x: tuple[float, float, float]
    wheel_y: float
    side_bogie_pivot_x: float
    side_bogie_pivot_y: float
    side_bogie_leg_offset: float
    rear_bogie_pivot_x: float
    rear_bogie_leg_y: float
    pivot_above_walking_joint: float
    steering_below_walking: float
    steering_legs: tuple[str, ...]
    bogie_damping: float
    bogie_limit: float
    walking_limit: float
    steering_limit: float
    wheel_drive: DriveConfig
    walking_drive: DriveConfig
    steering_drive: DriveConfig
    velocity_loop_bandwidth: float
    velocity_loop_integral_ratio: float
    gear_max_torque_factor: float
    drive_model: str = "physical"  # exoter_core.world.drives.DRIVE_MODELS

    @property
    def total_mass(self) -> float:
        return self.body_mass + 6 * self.wheel_mass

    @property
    def wheel_normal_load(self) -> float:
        """F_N = g (m_b + 6 m_w) / 6, the authors' normalisation of rho (DESIGN.md section 5)."""
        return self.gravity * self.total_mass / 6.0

    @property
    def nominal_base_height(self) -> float:
        """Height of base_link above flat ground with legs vertical and no sinkage."""
        return self.wheel_radius + self.leg_length + self.pivot_above_walking_joint


@dataclass(frozen=True)
class SoilModelConfig:
    """Global constants of the wheel-soil model (not fitted)."""

    sinkage_exponent: float
    shear_modulus_per_patch: float
    min_contact_length: float
    creep_scale: float
    normal_stiffness: float
    normal_damping: float
    resistance_build_distance: float


@dataclass(frozen=True)
class TerrainConfig:
    """One terrain: the paper's Table 3/4 values and our fitted soil parameters."""

    id: int
    vortex_slip: float
    vortex_friction: float
    sigma_paper: float
    rho_paper: float
    bekker_modulus: float
    shear_strength_coeff: float


@dataclass(frozen=True)
class CalibrationConfig:
    run_duration: float
    measure_after: float
    sample_rate: float
    max_iterations: int
    sigma_tolerance: float
    rho_rel_tolerance: float
    shear_coeff_bounds: tuple[float, float]


@dataclass(frozen=True)
class WheelWalkingConfig:
    step_amplitude: float  # theta_s, rad
    accelerated_step_factor: float  # k
    accelerated_step_every: int  # n (0 = only on request)
    first_bracing_side: str  # "left" or "right"


@dataclass(frozen=True)
class PlannerConfig:
    control_rate: float
    joint_position_gain: float
    neutral_return_speed: float
    accel_limit_fraction: float
    body_accel: float
    max_body_speed: float


@dataclass(frozen=True)
class SteeringConfig:
    """Steering of the planner (exoter_core.onboard.planning.steering): rate limit, the wheels'
    wait, the heading hold."""

    max_steering_rate: float  # rad/s, the steering joints' commanded rate limit
    max_yaw_rate: float  # rad/s: commanded yaw rates beyond are rejected
    settle_threshold: float  # rad: wheels stopped while a steering joint is farther off
    heading_hold: bool  # hold the commanded heading from the onboard heading estimate
    heading_gain: float  # 1/s: yaw-rate correction per rad of heading error
    max_heading_correction: float  # rad/s: cap of that correction
    gyro_bias_std: float  # rad/s: the onboard pose estimate's gyro bias (data sheet)
    lateral_slip_std: float  # m/m: its allowance for side slip (dead reckoning sideways)


@dataclass(frozen=True)
class PathFollowerConfig:
    """Pure pursuit on the course centreline (exoter_core.onboard.planning.path_following)."""

    lookahead: float  # m
    max_yaw_rate: float  # rad/s


@dataclass(frozen=True)
class LocomotionConfig:
    planned_body_speed: float
    calibration: CalibrationConfig
    wheel_walking: WheelWalkingConfig
    planner: PlannerConfig
    steering: SteeringConfig
    path_follower: PathFollowerConfig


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


def _drive(motors: _Section, name: str) -> DriveConfig:
    d = motors.section(name)
    d.check_no_unknown({"gear_ratio", "efficiency", "backdrive_efficiency"})
    efficiency = d.number("efficiency", lo=0.01, hi=1.0)
    return DriveConfig(
        gear_ratio=d.number("gear_ratio", lo=1.0),
        efficiency=efficiency,
        torque_constant=motors.number("torque_constant_nm_per_a", lo=1e-6),
        rotor_inertia=motors.number("rotor_inertia_kgm2", lo=1e-12),
        max_current=motors.number("max_continuous_current_a", lo=1e-3)
        * motors.number("peak_current_factor", lo=1.0, hi=10.0),
        backdrive_efficiency=d.number("backdrive_efficiency", lo=-1.0, hi=1.0,
                                      default=efficiency),
    )


def load_rover_config(path: Path) -> RoverConfig:
    top = _Section(_read_yaml(path), str(path))
    top.check_no_unknown({"rover", "motors"})
    r = top.section("rover")
    r.check_no_unknown(
        {
            "wheel_radius_m", "wheel_width_m", "leg_length_m", "gravity_mps2", "wheel_mass_kg",
            "body_mass_kg", "wheel_inertia_kgm2", "mass_split_kg", "chassis_size_m", "geometry",
            "steering_legs", "bogie_damping_nms", "bogie_limit_rad", "walking_limit_rad",
            "steering_limit_rad",
        }
    )
    split = r.section("mass_split_kg")
    split.check_no_unknown({"chassis", "bogie", "leg"})
    g = r.section("geometry")
    g.check_no_unknown(
        {
            "wheel_x_m", "wheel_y_m", "side_bogie_pivot_x_m", "side_bogie_pivot_y_m",
            "side_bogie_leg_offset_m", "rear_bogie_pivot_x_m", "rear_bogie_leg_y_m",
            "pivot_above_walking_joint_m", "steering_below_walking_m",
        }
    )
    m = top.section("motors")
    m.check_no_unknown(
        {
            "max_continuous_current_a", "peak_current_factor", "rotor_inertia_kgm2",
            "torque_constant_nm_per_a",
            "wheel", "walking", "steering", "velocity_loop_bandwidth_radps",
            "velocity_loop_integral_ratio", "gear_max_torque_factor", "drive_model",
        }
    )
    body_mass = r.number("body_mass_kg", lo=0.1)
    chassis, bogie, leg = (split.number(k, lo=0.0) for k in ("chassis", "bogie", "leg"))
    if abs(chassis + 3 * bogie + 6 * leg - body_mass) > 1e-6:
        raise ConfigError(
            f"{path}: mass_split_kg (chassis + 3 bogies + 6 legs = "
            f"{chassis + 3 * bogie + 6 * leg:.4f}) must equal body_mass_kg = {body_mass}"
        )
    leg_length = r.number("leg_length_m", lo=0.01, hi=1.0)
    steer_below = g.number("steering_below_walking_m", lo=0.0)
    if steer_below >= leg_length:
        raise ConfigError(f"{path}: steering_below_walking_m must be below leg_length_m")
    size = r.numbers("chassis_size_m", 3)
    return RoverConfig(
        wheel_radius=r.number("wheel_radius_m", lo=0.01, hi=1.0),
        wheel_width=r.number("wheel_width_m", lo=0.005, hi=1.0),
        leg_length=leg_length,
        gravity=r.number("gravity_mps2", lo=0.1, hi=30.0),
        wheel_mass=r.number("wheel_mass_kg", lo=0.01),
        body_mass=body_mass,
        wheel_inertia=r.number("wheel_inertia_kgm2", lo=1e-7),
        chassis_mass=chassis,
        bogie_mass=bogie,
        leg_mass=leg,
        chassis_size=(size[0], size[1], size[2]),
        wheel_x=tuple(g.numbers("wheel_x_m", 3)),  # type: ignore[arg-type]
        wheel_y=g.number("wheel_y_m", lo=0.01),
        side_bogie_pivot_x=g.number("side_bogie_pivot_x_m"),
        side_bogie_pivot_y=g.number("side_bogie_pivot_y_m", lo=0.0),
        side_bogie_leg_offset=g.number("side_bogie_leg_offset_m", lo=0.0),
        rear_bogie_pivot_x=g.number("rear_bogie_pivot_x_m"),
        rear_bogie_leg_y=g.number("rear_bogie_leg_y_m", lo=0.0),
        pivot_above_walking_joint=g.number("pivot_above_walking_joint_m", lo=0.0),
        steering_below_walking=steer_below,
        steering_legs=tuple(r.string_list("steering_legs", LEGS)),
        bogie_damping=r.number("bogie_damping_nms", lo=0.0),
        bogie_limit=r.number("bogie_limit_rad", lo=0.0, hi=1.5),
        walking_limit=r.number("walking_limit_rad", lo=0.0, hi=1.5),
        steering_limit=r.number("steering_limit_rad", lo=0.0, hi=3.2),
        wheel_drive=_drive(m, "wheel"),
        walking_drive=_drive(m, "walking"),
        steering_drive=_drive(m, "steering"),
        velocity_loop_bandwidth=m.number("velocity_loop_bandwidth_radps", lo=0.1),
        velocity_loop_integral_ratio=m.number("velocity_loop_integral_ratio", lo=0.0),
        gear_max_torque_factor=m.number("gear_max_torque_factor", lo=1.0),
        drive_model=m.choice("drive_model", DRIVE_MODELS, default="physical"),
    )


def load_terrains(path: Path) -> tuple[SoilModelConfig, dict[int, TerrainConfig]]:
    top = _Section(_read_yaml(path), str(path))
    top.check_no_unknown({"soil_model", "terrains"})
    s = top.section("soil_model")
    s.check_no_unknown(
        {
            "sinkage_exponent", "shear_modulus_per_patch", "min_contact_length_m", "creep_scale",
            "normal_stiffness_npm", "normal_damping_nspm", "resistance_build_distance_m",
        }
    )
    soil = SoilModelConfig(
        sinkage_exponent=s.number("sinkage_exponent", lo=0.2, hi=2.0),
        shear_modulus_per_patch=s.number("shear_modulus_per_patch", lo=1e-3, hi=10.0),
        min_contact_length=s.number("min_contact_length_m", lo=1e-4, hi=0.2),
        creep_scale=s.number("creep_scale", lo=0.0, hi=10.0),
        normal_stiffness=s.number("normal_stiffness_npm", lo=10.0),
        normal_damping=s.number("normal_damping_nspm", lo=0.0),
        resistance_build_distance=s.number("resistance_build_distance_m", lo=1e-5, hi=0.1),
    )
    terrains: dict[int, TerrainConfig] = {}
    for t in top.items("terrains"):
        t.check_no_unknown({"id", "table3", "table4", "fitted"})
        tid = t.integer("id", lo=1)
        if tid in terrains:
            raise ConfigError(f"{path}: terrain id {tid} defined twice")
        t3, t4, fit = t.section("table3"), t.section("table4"), t.section("fitted")
        t4.check_no_unknown({"sigma", "rho"})
        fit.check_no_unknown({"bekker_modulus", "shear_strength_coeff"})
        terrains[tid] = TerrainConfig(
            id=tid,
            vortex_slip=t3.number("slip", lo=0.0),
            vortex_friction=t3.number("friction", lo=0.0),
            sigma_paper=t4.number("sigma", lo=0.0, hi=1.0),
            rho_paper=t4.number("rho", lo=0.0, hi=2.0),
            bekker_modulus=fit.number("bekker_modulus", lo=1.0),
            shear_strength_coeff=fit.number("shear_strength_coeff", lo=1e-3, hi=10.0),
        )
    return soil, terrains


def load_locomotion(path: Path) -> LocomotionConfig:
    top = _Section(_read_yaml(path), str(path))
    top.check_no_unknown({"locomotion", "calibration", "wheel_walking", "planner", "steering",
                          "path_follower"})
    lo = top.section("locomotion")
    lo.check_no_unknown({"planned_body_speed_mps"})
    c = top.section("calibration")
    c.check_no_unknown(
        {
            "run_duration_s", "measure_after_s", "sample_rate_hz", "max_iterations",
            "sigma_tolerance", "rho_rel_tolerance", "shear_coeff_bounds",
        }
    )
    duration = c.number("run_duration_s", lo=1.0, hi=600.0)
    after = c.number("measure_after_s", lo=0.0)
    if after >= duration:
        raise ConfigError(f"{path}: calibration.measure_after_s must be < run_duration_s")
    bounds = c.numbers("shear_coeff_bounds", 2)
    if not 0.0 < bounds[0] < bounds[1]:
        raise ConfigError(f"{path}: calibration.shear_coeff_bounds must be 0 < low < high")
    ww = top.section("wheel_walking")
    ww.check_no_unknown({"step_amplitude_deg", "accelerated_step_factor",
                         "accelerated_step_every", "first_bracing_side"})
    side = ww._raw("first_bracing_side")
    if side not in ("left", "right"):
        raise ConfigError(f"{path}: 'wheel_walking.first_bracing_side' must be left or right, "
                          f"got {side!r}")
    pl = top.section("planner")
    pl.check_no_unknown({"control_rate_hz", "joint_position_gain_per_s",
                         "neutral_return_speed_radps", "accel_limit_fraction",
                         "body_accel_mps2", "max_body_speed_mps"})
    st = top.section("steering")
    st.check_no_unknown({"max_steering_rate_radps", "max_yaw_rate_radps",
                         "settle_threshold_rad", "heading_hold",
                         "heading_gain_per_s", "max_heading_correction_radps",
                         "gyro_bias_std_radps", "lateral_slip_std_per_m"})
    hold = st._raw("heading_hold")
    if not isinstance(hold, bool):
        raise ConfigError(f"{path}: 'steering.heading_hold' must be true or false, got {hold!r}")
    pf = top.section("path_follower")
    pf.check_no_unknown({"lookahead_m", "max_yaw_rate_radps"})
    return LocomotionConfig(
        steering=SteeringConfig(
            max_steering_rate=st.number("max_steering_rate_radps", lo=0.01, hi=5.0),
            max_yaw_rate=st.number("max_yaw_rate_radps", lo=0.001, hi=5.0),
            settle_threshold=st.number("settle_threshold_rad", lo=0.001, hi=1.0),
            heading_hold=hold,
            heading_gain=st.number("heading_gain_per_s", lo=0.0, hi=20.0),
            max_heading_correction=st.number("max_heading_correction_radps", lo=0.0, hi=2.0),
            gyro_bias_std=st.number("gyro_bias_std_radps", lo=0.0, hi=1.0),
            lateral_slip_std=st.number("lateral_slip_std_per_m", lo=0.0, hi=1.0),
        ),
        path_follower=PathFollowerConfig(
            lookahead=pf.number("lookahead_m", lo=0.05, hi=10.0),
            max_yaw_rate=pf.number("max_yaw_rate_radps", lo=0.001, hi=2.0),
        ),
        wheel_walking=WheelWalkingConfig(
            step_amplitude=math.radians(ww.number("step_amplitude_deg", lo=1.0, hi=40.0)),
            accelerated_step_factor=ww.number("accelerated_step_factor",
                                              lo=ACCELERATED_STEP_FACTOR_RANGE[0],
                                              hi=ACCELERATED_STEP_FACTOR_RANGE[1]),
            accelerated_step_every=ww.integer("accelerated_step_every", lo=0),
            first_bracing_side=side,
        ),
        planner=PlannerConfig(
            control_rate=pl.number("control_rate_hz", lo=1.0, hi=1000.0),
            joint_position_gain=pl.number("joint_position_gain_per_s", lo=0.0, hi=100.0),
            neutral_return_speed=pl.number("neutral_return_speed_radps", lo=0.01, hi=10.0),
            accel_limit_fraction=pl.number("accel_limit_fraction", lo=0.01, hi=1.0),
            body_accel=pl.number("body_accel_mps2", lo=0.001, hi=10.0),
            max_body_speed=pl.number("max_body_speed_mps", lo=0.001, hi=2.0),
        ),
        planned_body_speed=lo.number("planned_body_speed_mps", lo=0.001, hi=1.0),
        calibration=CalibrationConfig(
            run_duration=duration,
            measure_after=after,
            sample_rate=c.number("sample_rate_hz", lo=1.0, hi=1000.0),
            max_iterations=c.integer("max_iterations", lo=1, hi=50),
            sigma_tolerance=c.number("sigma_tolerance", lo=1e-5, hi=0.5),
            rho_rel_tolerance=c.number("rho_rel_tolerance", lo=1e-5, hi=0.5),
            shear_coeff_bounds=(bounds[0], bounds[1]),
        ),
    )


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
