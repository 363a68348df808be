"""``config/rover.yaml``: the rover's dimensions, masses and joint drives (paper Tables 1-2,
DESIGN.md section 4)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from exoter_core.config.reading import ConfigError, Section, load_section

# The joint drive models of exoter_core.world.drives (its docstring says what each one is).
DRIVE_MODELS = ("physical", "paper_eq8", "lossless_gear")

LEGS = ("fl", "fr", "ml", "mr", "rl", "rr")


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


def _drive(motors: Section, name: str) -> DriveConfig:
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
    top = load_section(path)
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
