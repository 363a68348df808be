"""Injected sensor faults, for robustness tests of the onboard software.

Each fault acts on [start_s, start_s + duration_s) (``duration_s`` may be ``.inf``: to the end):

* ``vo_outage``: no VO image pair is captured (no update; the next one after the outage
  measures from the last successful capture).
* ``imu_bias_step``: ``gyro_bias`` (rad/s) and ``accel_bias`` (m/s^2) added to the IMU's
  output (base_link axes).
* ``encoder_freeze``: joint ``target``'s position reading is held at its value at the start,
  its velocity reads 0.
* ``current_dropout``: drive ``target``'s current and effort read NaN, its onboard charge
  stops integrating.

A fault file (``config/faults/*.yaml``)::

    faults:
      - {kind: vo_outage, start_s: 30.0, duration_s: 8.0}
      - {kind: encoder_freeze, target: fl_wheel_joint, start_s: 10.0, duration_s: 5.0}
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from exoter_core.config import ConfigError, Section, load_section

FAULT_KINDS = ("vo_outage", "imu_bias_step", "encoder_freeze", "current_dropout")
_TARGETED = {"encoder_freeze": "joint", "current_dropout": "drive"}
Vector3 = tuple[float, float, float]


@dataclass(frozen=True)
class SensorFault:
    kind: str
    start_s: float
    duration_s: float
    target: str = ""
    accel_bias: Vector3 = (0.0, 0.0, 0.0)
    gyro_bias: Vector3 = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        if self.kind not in FAULT_KINDS:
            raise ConfigError(
                f"unknown sensor fault kind {self.kind!r}; known: {list(FAULT_KINDS)}")
        if not (math.isfinite(self.start_s) and self.start_s >= 0.0):
            raise ConfigError(f"sensor fault {self.kind}: start_s must be >= 0, got {self.start_s}")
        if not (self.duration_s > 0.0):  # inf allowed (permanent)
            raise ConfigError(f"sensor fault {self.kind}: duration_s must be > 0 (or .inf), "
                              f"got {self.duration_s}")
        if (self.kind in _TARGETED) != bool(self.target):
            need = (f"needs a {_TARGETED[self.kind]} name as target" if self.kind in _TARGETED
                    else "takes no target")
            raise ConfigError(f"sensor fault {self.kind}: {need}, got target {self.target!r}")

    def active(self, t: float) -> bool:
        """Whether the fault acts at time ``t``: start_s <= t < start_s + duration_s."""
        return self.start_s - 1e-9 <= t < self.start_s + self.duration_s - 1e-9


def validate_fault_targets(faults: Sequence[SensorFault], joint_names: Sequence[str],
                           drive_names: Sequence[str]) -> None:
    """ConfigError naming the first fault whose target is not a joint / drive of the rover."""
    for i, f in enumerate(faults):
        if f.kind == "encoder_freeze" and f.target not in joint_names:
            raise ConfigError(f"sensor fault {i} ({f.kind}): unknown joint {f.target!r}; "
                              f"known: {list(joint_names)}")
        if f.kind == "current_dropout" and f.target not in drive_names:
            raise ConfigError(f"sensor fault {i} ({f.kind}): unknown drive {f.target!r}; "
                              f"known: {list(drive_names)}")


def _duration(item: Section) -> float:
    value = item._raw("duration_s")
    if isinstance(value, (int, float)) and not isinstance(value, bool) and value == math.inf:
        return math.inf
    return item.number("duration_s", lo=0.0)


def load_sensor_faults(path: str | Path) -> tuple[SensorFault, ...]:
    """The faults of a fault file (``faults: [...]``); one-line ConfigError naming the file and
    the bad entry. Targets are checked against the rover when the suite is built."""
    path = Path(path)
    top = load_section(path)
    top.check_no_unknown({"faults"})
    faults = []
    for item in top.items("faults"):
        kind = item._raw("kind")
        if kind not in FAULT_KINDS:
            raise ConfigError(f"{path}: '{item.path}.kind' = {kind!r} is not a sensor fault kind; "
                              f"known: {list(FAULT_KINDS)}")
        known = {"kind", "start_s", "duration_s"}
        if kind in _TARGETED:
            known.add("target")
        if kind == "imu_bias_step":
            known |= {"accel_bias", "gyro_bias"}
        item.check_no_unknown(known)
        target = item.data.get("target", "")
        if kind in _TARGETED and not (isinstance(target, str) and target):
            raise ConfigError(f"{path}: '{item.path}.target' must name a {_TARGETED[kind]}, "
                              f"got {target!r}")
        vec = {k: (tuple(item.numbers(k, 3)) if k in item.data else (0.0, 0.0, 0.0))
               for k in ("accel_bias", "gyro_bias")}
        try:
            faults.append(SensorFault(kind=kind, start_s=item.number("start_s", lo=0.0),
                                      duration_s=_duration(item), target=target,
                                      accel_bias=vec["accel_bias"],  # type: ignore[arg-type]
                                      gyro_bias=vec["gyro_bias"]))  # type: ignore[arg-type]
        except ConfigError as exc:
            raise ConfigError(f"{path}: '{item.path}': {exc}") from None
    return tuple(faults)
