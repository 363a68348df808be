"""Sensor profiles: ``config/sensors.yaml``.

::

    default_profile: realistic
    profiles:
      ideal: {imu: ideal, encoders: ideal, current_sensing: ideal, visual_odometry: ideal}
      realistic: {imu: {...}, encoders: {...}, current_sensing: {...}, visual_odometry: {...}}
      other: {base: realistic, visual_odometry: {rate_hz: 0.1}}   # overrides of a base

A sensor is either ``ideal`` (exact signals, today's) or a mapping of its figures; a profile
with ``base`` starts from that profile and replaces the keys it gives (per sensor). Every
unknown key, profile name or bad value is a one-line ConfigError naming it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from exoter_core.config import ConfigError, Section, config_folder, load_section
from exoter_core.sensors.current_sensing import CurrentSensingSpec
from exoter_core.sensors.encoders import EncoderSpec
from exoter_core.sensors.imu import ImuSpec
from exoter_core.sensors.visual_odometry import VisualOdometrySpec

SENSORS = ("imu", "encoders", "current_sensing", "visual_odometry")
IDEAL = "ideal"
# the sweep's range (scaled_visual_odometry)
VO_ERROR_SCALE_RANGE = (0.1, 10.0)
VO_RATE_RANGE_HZ = (0.01, 100.0)


@dataclass(frozen=True)
class SensorProfile:
    name: str
    imu: ImuSpec
    encoders: EncoderSpec
    current_sensing: CurrentSensingSpec
    visual_odometry: VisualOdometrySpec

    @property
    def is_ideal(self) -> bool:
        return all(getattr(self, s).ideal for s in SENSORS)


IDEAL_PROFILE = SensorProfile(IDEAL, ImuSpec(ideal=True), EncoderSpec(ideal=True),
                              CurrentSensingSpec(ideal=True), VisualOdometrySpec(ideal=True))


def _imu(s: Section) -> ImuSpec:
    s.check_no_unknown({"gyro_noise_density", "gyro_bias_random_walk", "gyro_turn_on_bias_std",
                        "accel_noise_density", "accel_bias_random_walk",
                        "accel_turn_on_bias_std"})
    return ImuSpec(
        gyro_noise_density=s.number("gyro_noise_density", lo=0.0, hi=1.0),
        gyro_bias_random_walk=s.number("gyro_bias_random_walk", lo=0.0, hi=1.0),
        gyro_turn_on_bias_std=s.number("gyro_turn_on_bias_std", lo=0.0, hi=1.0),
        accel_noise_density=s.number("accel_noise_density", lo=0.0, hi=10.0),
        accel_bias_random_walk=s.number("accel_bias_random_walk", lo=0.0, hi=10.0),
        accel_turn_on_bias_std=s.number("accel_turn_on_bias_std", lo=0.0, hi=10.0),
    )


def _encoders(s: Section) -> EncoderSpec:
    s.check_no_unknown({"wheel_cpt", "wheel_quadrature", "walking_bits", "steering_bits",
                        "bogie_bits"})
    quadrature = s.integer("wheel_quadrature", lo=1, hi=4)
    if quadrature not in (1, 2, 4):
        raise ConfigError(f"{s.file}: '{s._key('wheel_quadrature')}' must be 1, 2 or 4, "
                          f"got {quadrature}")
    return EncoderSpec(
        wheel_cpt=s.integer("wheel_cpt", lo=1, hi=1_000_000),
        wheel_quadrature=quadrature,
        walking_bits=s.integer("walking_bits", lo=1, hi=32),
        steering_bits=s.integer("steering_bits", lo=1, hi=32),
        bogie_bits=s.integer("bogie_bits", lo=1, hi=32),
    )


def _current(s: Section) -> CurrentSensingSpec:
    s.check_no_unknown({"noise_std_a", "adc_bits", "adc_range_a", "filter_cutoff_hz"})
    return CurrentSensingSpec(
        noise_std_a=s.number("noise_std_a", lo=0.0, hi=10.0),
        adc_bits=s.integer("adc_bits", lo=1, hi=32),
        adc_range_a=s.number("adc_range_a", lo=1e-3, hi=100.0),
        filter_cutoff_hz=s.number("filter_cutoff_hz", lo=1e-3, hi=1e6),
    )


def _vo(s: Section) -> VisualOdometrySpec:
    s.check_no_unknown({"rate_hz", "latency_s", "position_error_per_m", "position_error_floor_m",
                        "yaw_error_per_m", "failure_probability"})
    rate = s.number("rate_hz", lo=VO_RATE_RANGE_HZ[0], hi=VO_RATE_RANGE_HZ[1])
    return VisualOdometrySpec(
        rate_hz=rate,
        latency_s=s.number("latency_s", lo=0.0, hi=60.0),
        position_error_per_m=s.number("position_error_per_m", lo=0.0, hi=1.0),
        position_error_floor_m=s.number("position_error_floor_m", lo=0.0, hi=1.0),
        yaw_error_per_m=s.number("yaw_error_per_m", lo=0.0, hi=1.0),
        failure_probability=s.number("failure_probability", lo=0.0, hi=0.99),
    )


_BUILDERS = {"imu": (_imu, ImuSpec), "encoders": (_encoders, EncoderSpec),
             "current_sensing": (_current, CurrentSensingSpec),
             "visual_odometry": (_vo, VisualOdometrySpec)}


def _merged_sensors(profiles: Section, name: str, chain: tuple[str, ...] = ()) -> dict[str, Any]:
    """The raw sensor sections of profile ``name``, its ``base`` chain resolved."""
    if name not in profiles.data:
        raise ConfigError(f"{profiles.file}: unknown sensor profile {name!r}; "
                          f"known: {sorted(profiles.data)}")
    if name in chain:
        raise ConfigError(f"{profiles.file}: profile {name!r} inherits from itself "
                          f"({' -> '.join((*chain, name))})")
    p = profiles.section(name)
    p.check_no_unknown({"base", *SENSORS})
    raw: dict[str, Any] = {}
    if "base" in p.data:
        base = p.data["base"]
        if not isinstance(base, str):
            raise ConfigError(f"{p.file}: '{p._key('base')}' must be a profile name, got {base!r}")
        raw = _merged_sensors(profiles, base, (*chain, name))
    for sensor in SENSORS:
        if sensor not in p.data:
            continue
        value = p.data[sensor]
        if isinstance(value, dict) and isinstance(raw.get(sensor), dict):
            raw[sensor] = {**raw[sensor], **value}
        else:
            raw[sensor] = value
    return raw


def _spec(raw: Any, file: str, path: str, sensor: str) -> Any:
    build, cls = _BUILDERS[sensor]
    if raw == IDEAL:
        return cls(ideal=True)
    if not isinstance(raw, dict):
        raise ConfigError(f"{file}: '{path}' must be '{IDEAL}' or a mapping, got {raw!r}")
    return build(Section(raw, file, path))


def load_sensor_profile(config_dir: str | Path | None = None, name: str = "") -> SensorProfile:
    """Profile ``name`` ('' = ``default_profile``) of ``<config_dir>/sensors.yaml``."""
    path = config_folder(config_dir) / "sensors.yaml"
    top = load_section(path)
    top.check_no_unknown({"default_profile", "profiles"})
    profiles = top.section("profiles")
    if not name:
        name = top._raw("default_profile")
        if not isinstance(name, str):
            raise ConfigError(f"{path}: 'default_profile' must be a profile name, got {name!r}")
    raw = _merged_sensors(profiles, name)
    missing = [s for s in SENSORS if s not in raw]
    if missing:
        raise ConfigError(f"{path}: profile {name!r} misses sensor(s) {missing}")
    specs = {s: _spec(raw[s], str(path), f"profiles.{name}.{s}", s) for s in SENSORS}
    return SensorProfile(name=name, **specs)


def scaled_visual_odometry(profile: SensorProfile, error_scale: float,
                           rate_hz: float) -> SensorProfile:
    """A copy of ``profile`` with its VO errors (k_pos, floor, k_yaw) times ``error_scale`` and
    its rate set to ``rate_hz``, for a sensitivity sweep (e.g. x0.5..x4, 0.1-2 Hz). Whether the
    rate divides the control rate is checked when the suite is built."""
    vo = profile.visual_odometry
    if vo.ideal:
        raise ConfigError(f"profile {profile.name!r}: an ideal VO has no errors to scale")
    lo, hi = VO_ERROR_SCALE_RANGE
    if not lo <= error_scale <= hi:
        raise ConfigError(f"VO error scale {error_scale} outside [{lo}, {hi}]")
    lo, hi = VO_RATE_RANGE_HZ
    if not lo <= rate_hz <= hi:
        raise ConfigError(f"VO rate {rate_hz} Hz outside [{lo}, {hi}]")
    scaled = replace(vo, rate_hz=float(rate_hz),
                     position_error_per_m=vo.position_error_per_m * error_scale,
                     position_error_floor_m=vo.position_error_floor_m * error_scale,
                     yaw_error_per_m=vo.yaw_error_per_m * error_scale)
    return replace(profile, name=f"{profile.name}+vo_x{error_scale:g}@{rate_hz:g}Hz",
                   visual_odometry=scaled)
