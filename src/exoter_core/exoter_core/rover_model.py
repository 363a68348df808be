"""ExoTeR's multibody description (URDF) built from ``config/rover.yaml``.

Kinematic tree (REP-103, base_link at the chassis centre):
base_link -> {left,right}_bogie (passive, about y) -> fl/ml, fr/mr legs;
base_link -> rear_bogie (passive, about x) -> rl, rr legs.
Each leg: walking joint (about y) -> [steering joint (about z)] -> wheel joint
(about y). The drives' reflected rotor inertia is not in the URDF: it is part
of the drive model (:mod:`exoter_core.drives`), which acts on the joint.
"""

from __future__ import annotations

from dataclasses import dataclass

from exoter_core.config import LEGS, RoverConfig

SIDE_BOGIES = {"fl": "left_bogie", "ml": "left_bogie", "fr": "right_bogie", "mr": "right_bogie",
               "rl": "rear_bogie", "rr": "rear_bogie"}
BOGIE_JOINTS = ("left_bogie_joint", "right_bogie_joint", "rear_bogie_joint")


def walking_joint(leg: str) -> str:
    return f"{leg}_walking_joint"


def steering_joint(leg: str) -> str:
    return f"{leg}_steering_joint"


def wheel_joint(leg: str) -> str:
    return f"{leg}_wheel_joint"


def wheel_link(leg: str) -> str:
    return f"{leg}_wheel"


@dataclass(frozen=True)
class JointSets:
    """Joint names by role, in a fixed order (legs fl, fr, ml, mr, rl, rr)."""

    wheels: tuple[str, ...]
    walking: tuple[str, ...]
    steering: tuple[str, ...]
    passive: tuple[str, ...]

    @property
    def actuated(self) -> tuple[str, ...]:
        return self.wheels + self.walking + self.steering

    @property
    def all(self) -> tuple[str, ...]:
        return self.actuated + self.passive


def joint_sets(rover: RoverConfig) -> JointSets:
    return JointSets(
        wheels=tuple(wheel_joint(leg) for leg in LEGS),
        walking=tuple(walking_joint(leg) for leg in LEGS),
        steering=tuple(steering_joint(leg) for leg in LEGS if leg in rover.steering_legs),
        passive=BOGIE_JOINTS,
    )


def bogie_pivots(rover: RoverConfig) -> dict[str, tuple[float, float]]:
    """(x, y) of each bogie pivot in base_link."""
    r = rover
    return {"left_bogie": (r.side_bogie_pivot_x, r.side_bogie_pivot_y),
            "right_bogie": (r.side_bogie_pivot_x, -r.side_bogie_pivot_y),
            "rear_bogie": (r.rear_bogie_pivot_x, 0.0)}


def leg_mounts(rover: RoverConfig) -> dict[str, tuple[float, float]]:
    """(dx, dy) of each walking joint from its bogie's pivot."""
    r = rover
    return {
        "fl": (r.side_bogie_leg_offset, 0.0), "ml": (-r.side_bogie_leg_offset, 0.0),
        "fr": (r.side_bogie_leg_offset, 0.0), "mr": (-r.side_bogie_leg_offset, 0.0),
        "rl": (0.0, r.rear_bogie_leg_y), "rr": (0.0, -r.rear_bogie_leg_y),
    }


def walking_joint_positions(rover: RoverConfig) -> dict[str, tuple[float, float]]:
    """(x, y) of each walking joint in base_link with the suspension at rest."""
    pivots, mounts = bogie_pivots(rover), leg_mounts(rover)
    return {leg: (pivots[SIDE_BOGIES[leg]][0] + mounts[leg][0],
                  pivots[SIDE_BOGIES[leg]][1] + mounts[leg][1]) for leg in LEGS}


def _box_inertia(mass: float, sx: float, sy: float, sz: float) -> tuple[float, float, float]:
    return (
        mass * (sy**2 + sz**2) / 12.0,
        mass * (sx**2 + sz**2) / 12.0,
        mass * (sx**2 + sy**2) / 12.0,
    )


def _link(name: str, mass: float, inertia: tuple[float, float, float], visual: str = "") -> str:
    ixx, iyy, izz = inertia
    return (
        f'<link name="{name}"><inertial><origin xyz="0 0 0"/><mass value="{mass:.6g}"/>'
        f'<inertia ixx="{ixx:.6g}" iyy="{iyy:.6g}" izz="{izz:.6g}" ixy="0" ixz="0" iyz="0"/>'
        f"</inertial>{visual}</link>"
    )


def _joint(name: str, kind: str, parent: str, child: str, xyz: tuple[float, float, float],
           axis: str, limit: float | None = None) -> str:
    lim = (f'<limit lower="{-limit:.6g}" upper="{limit:.6g}" effort="1000" velocity="100"/>'
           if limit is not None else "")
    x, y, z = xyz
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{x:.6g} {y:.6g} {z:.6g}"/><axis xyz="{axis}"/>{lim}</joint>'
    )


def _box_visual(sx: float, sy: float, sz: float, xyz: str = "0 0 0") -> str:
    return (f'<visual><origin xyz="{xyz}"/><geometry><box size="{sx:.4g} {sy:.4g} {sz:.4g}"/>'
            f"</geometry></visual>")


def build_urdf(rover: RoverConfig) -> str:
    """The URDF text of the rover (no collision shapes: the soil model makes the contact)."""
    r = rover
    parts = ['<?xml version="1.0"?><robot name="exoter">']
    parts.append(_link("base_link", r.chassis_mass, _box_inertia(r.chassis_mass, *r.chassis_size),
                       _box_visual(*r.chassis_size)))
    bogie_inertia = _box_inertia(r.bogie_mass, 0.3, 0.03, 0.03)
    pivots = bogie_pivots(r)
    for name, axis in (("left_bogie", "0 1 0"), ("right_bogie", "0 1 0"),
                       ("rear_bogie", "1 0 0")):
        parts.append(_link(name, r.bogie_mass, bogie_inertia, _box_visual(0.03, 0.03, 0.03)))
        parts.append(_joint(f"{name}_joint", "revolute", "base_link", name,
                            (*pivots[name], 0.0), axis, r.bogie_limit))
    drop = r.pivot_above_walking_joint
    leg_mount = leg_mounts(r)
    bogie_y = {name: xy[1] for name, xy in pivots.items()}
    wr, ww = r.wheel_radius, r.wheel_width
    wheel_inertia = (
        r.wheel_mass * (3 * wr**2 + ww**2) / 12.0,
        r.wheel_inertia,
        r.wheel_mass * (3 * wr**2 + ww**2) / 12.0,
    )
    wheel_visual = (
        f'<visual><origin xyz="0 0 0" rpy="1.5708 0 0"/><geometry>'
        f'<cylinder radius="{wr:.4g}" length="{ww:.4g}"/></geometry></visual>'
    )
    for leg in LEGS:
        bogie = SIDE_BOGIES[leg]
        dx, dy = leg_mount[leg]
        joint_y_world = bogie_y[bogie] + dy
        wheel_y_world = r.wheel_y if joint_y_world > 0 else -r.wheel_y
        y_off = wheel_y_world - joint_y_world
        steers = leg in r.steering_legs
        leg_link = f"{leg}_leg"
        upper_mass = r.leg_mass / 2 if steers else r.leg_mass
        parts.append(_link(leg_link, upper_mass, _box_inertia(upper_mass, 0.03, 0.03, 0.1),
                           _box_visual(0.02, abs(y_off) + 0.02, 0.02, f"0 {y_off / 2:.4g} 0")))
        parts.append(_joint(walking_joint(leg), "revolute", bogie, leg_link, (dx, dy, -drop),
                            "0 1 0", r.walking_limit))
        parent, down = leg_link, r.leg_length
        if steers:
            steer_link = f"{leg}_steering_link"
            lower_mass = r.leg_mass / 2
            below = r.leg_length - r.steering_below_walking
            parts.append(_link(steer_link, lower_mass, _box_inertia(lower_mass, 0.03, 0.03, 0.1),
                               _box_visual(0.02, 0.02, below, f"0 0 {-below / 2:.4g}")))
            parts.append(_joint(steering_joint(leg), "revolute", leg_link, steer_link,
                                (0.0, y_off, -r.steering_below_walking), "0 0 1",
                                r.steering_limit))
            parent, down, y_off = steer_link, below, 0.0
        parts.append(_link(wheel_link(leg), r.wheel_mass, wheel_inertia, wheel_visual))
        parts.append(_joint(wheel_joint(leg), "continuous", parent, wheel_link(leg),
                            (0.0, y_off, -down), "0 1 0"))
    parts.append("</robot>")
    return "".join(parts)
