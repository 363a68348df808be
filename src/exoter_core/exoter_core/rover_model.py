"""ExoTeR's multibody description (URDF) built from ``config/rover.yaml``.

Kinematic tree (REP-103, base_link at the chassis centre):
base_link -> {left,right}_bogie (passive, about y) -> fl/ml, fr/mr legs;
base_link -> rear_bogie (passive, about x) -> rl, rr legs.
Each leg: walking joint (about y) -> [steering joint (about z)] -> wheel joint
(about y). The drives' reflected rotor inertia is not in the URDF: it is part
of the drive model (:mod:`exoter_core.world.drives`), which acts on the joint.

Two variants of one tree (:func:`build_urdf`):

* the simulation's: the tree above, loaded into pybullet;
* the description (``description=True``), published on ``robot_description`` for
  robot_state_publisher, RViz and Foxglove: the same links, joints and visuals, plus, in each
  leg, a massless ``<leg>_wheel_hub`` link between the wheel's parent and the wheel, joined by
  ``<leg>_rcm_joint`` (about y, at the axle) that mimics the walking joint with multiplier -1.
  That joint is ExoTeR's remote centre of motion (DESIGN.md section 4): the linkage keeps the
  wheel hub's orientation as the leg swings, so the wheel encoder measures the wheel relative
  to the hub, not to the leg. With it, the wheel joint's angle in the description is exactly
  what ``joint_states`` carries (the encoder), and every link lands where the simulation has
  it: the simulation's URDF wheel angle is ``encoder - walking``, the description's is
  ``encoder`` after a hub turned by ``-walking`` about the same axis
  (``tests/test_robot_description.py`` checks the poses).

The visuals (:func:`link_visuals`) are the boxes and cylinders both variants draw and the 3D
markers show, coloured by :mod:`exoter_core.palette`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from exoter_core.config import LEGS, RoverConfig
from exoter_core.palette import CHASSIS_COLOUR, LEG_COLOUR, WHEEL_COLOUR, rgba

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


def rcm_joint(leg: str) -> str:
    """The description's remote-centre-of-motion joint of ``leg`` (mimics the walking joint)."""
    return f"{leg}_rcm_joint"


def hub_link(leg: str) -> str:
    return f"{leg}_wheel_hub"


@dataclass(frozen=True)
class LinkVisual:
    """One visual of a link: a box (size = x, y, z) or a cylinder (size = diameter, diameter,
    length along its own z, as a visualization_msgs/Marker's scale), placed at ``xyz`` and
    ``rpy`` in the link's frame."""

    link: str
    shape: str  # "box" | "cylinder"
    size: tuple[float, float, float]
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    rgba: tuple[float, float, float, float]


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
           axis: str, limit: float | None = None,
           mimic: tuple[str, float] | None = None) -> str:
    lim = (f'<limit lower="{-limit:.6g}" upper="{limit:.6g}" effort="1000" velocity="100"/>'
           if limit is not None else "")
    mim = f'<mimic joint="{mimic[0]}" multiplier="{mimic[1]:g}" offset="0"/>' if mimic else ""
    x, y, z = xyz
    return (
        f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{x:.6g} {y:.6g} {z:.6g}"/><axis xyz="{axis}"/>{lim}{mim}</joint>'
    )


def _visual_xml(v: LinkVisual) -> str:
    x, y, z = v.xyz
    r, p, yaw = v.rpy
    if v.shape == "box":
        geometry = f'<box size="{v.size[0]:.4g} {v.size[1]:.4g} {v.size[2]:.4g}"/>'
    else:
        geometry = f'<cylinder radius="{v.size[0] / 2:.4g}" length="{v.size[2]:.4g}"/>'
    cr, cg, cb, ca = v.rgba
    return (f'<visual><origin xyz="{x:.4g} {y:.4g} {z:.4g}" rpy="{r:.5g} {p:.5g} {yaw:.5g}"/>'
            f"<geometry>{geometry}</geometry>"
            f'<material name="{v.link}_colour"><color rgba="{cr:.3g} {cg:.3g} {cb:.3g} {ca:.3g}"/>'
            f"</material></visual>")


@dataclass(frozen=True)
class _LegGeometry:
    bogie: str
    mount: tuple[float, float, float]  # walking joint in the bogie's frame
    y_off: float  # wheel plane from the walking joint, along y
    steers: bool
    below: float  # steering joint to wheel axle (steering legs), m


def _leg_geometry(rover: RoverConfig) -> dict[str, _LegGeometry]:
    r = rover
    pivots = bogie_pivots(r)
    mounts = leg_mounts(r)
    out = {}
    for leg in LEGS:
        bogie = SIDE_BOGIES[leg]
        dx, dy = mounts[leg]
        joint_y_world = pivots[bogie][1] + dy
        wheel_y_world = r.wheel_y if joint_y_world > 0 else -r.wheel_y
        out[leg] = _LegGeometry(bogie, (dx, dy, -r.pivot_above_walking_joint),
                                wheel_y_world - joint_y_world, leg in r.steering_legs,
                                r.leg_length - r.steering_below_walking)
    return out


def link_visuals(rover: RoverConfig) -> list[LinkVisual]:
    """The visuals of every link, in the URDF's order (the chassis first)."""
    r = rover
    chassis, leg_c, wheel_c = rgba(CHASSIS_COLOUR), rgba(LEG_COLOUR), rgba(WHEEL_COLOUR)
    out = [LinkVisual("base_link", "box", r.chassis_size, (0.0, 0.0, 0.0),
                      (0.0, 0.0, 0.0), chassis)]
    for name in ("left_bogie", "right_bogie", "rear_bogie"):
        out.append(LinkVisual(name, "box", (0.03, 0.03, 0.03), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0),
                              leg_c))
    wheel_size = (2.0 * r.wheel_radius, 2.0 * r.wheel_radius, r.wheel_width)
    for leg, g in _leg_geometry(r).items():
        out.append(LinkVisual(f"{leg}_leg", "box", (0.02, abs(g.y_off) + 0.02, 0.02),
                              (0.0, g.y_off / 2, 0.0), (0.0, 0.0, 0.0), leg_c))
        if g.steers:
            out.append(LinkVisual(f"{leg}_steering_link", "box", (0.02, 0.02, g.below),
                                  (0.0, 0.0, -g.below / 2), (0.0, 0.0, 0.0), leg_c))
        out.append(LinkVisual(wheel_link(leg), "cylinder", wheel_size, (0.0, 0.0, 0.0),
                              (math.pi / 2, 0.0, 0.0), wheel_c))
    return out


def build_urdf(rover: RoverConfig, description: bool = False) -> str:
    """The URDF text of the rover (no collision shapes: the soil model makes the contact).

    ``description``: the variant for robot_state_publisher and viewers, with the remote centre
    of motion as mimic joints (see the module doc); the simulation loads the other one.
    """
    r = rover
    visuals: dict[str, list[LinkVisual]] = {}
    for v in link_visuals(r):
        visuals.setdefault(v.link, []).append(v)

    # every inertial origin is the link frame (_link): pybullet's base pose (its centre of
    # mass) is then base_link's frame, which ExoterSim.link_poses relies on
    def link(name: str, mass: float, inertia: tuple[float, float, float]) -> str:
        return _link(name, mass, inertia, "".join(_visual_xml(v) for v in visuals.get(name, ())))

    parts = ['<?xml version="1.0"?><robot name="exoter">']
    parts.append(link("base_link", r.chassis_mass, _box_inertia(r.chassis_mass, *r.chassis_size)))
    bogie_inertia = _box_inertia(r.bogie_mass, 0.3, 0.03, 0.03)
    pivots = bogie_pivots(r)
    for name, axis in (("left_bogie", "0 1 0"), ("right_bogie", "0 1 0"),
                       ("rear_bogie", "1 0 0")):
        parts.append(link(name, r.bogie_mass, bogie_inertia))
        parts.append(_joint(f"{name}_joint", "revolute", "base_link", name,
                            (*pivots[name], 0.0), axis, r.bogie_limit))
    wr, ww = r.wheel_radius, r.wheel_width
    wheel_inertia = (
        r.wheel_mass * (3 * wr**2 + ww**2) / 12.0,
        r.wheel_inertia,
        r.wheel_mass * (3 * wr**2 + ww**2) / 12.0,
    )
    for leg, g in _leg_geometry(r).items():
        y_off = g.y_off
        leg_link = f"{leg}_leg"
        upper_mass = r.leg_mass / 2 if g.steers else r.leg_mass
        parts.append(link(leg_link, upper_mass, _box_inertia(upper_mass, 0.03, 0.03, 0.1)))
        parts.append(_joint(walking_joint(leg), "revolute", g.bogie, leg_link, g.mount,
                            "0 1 0", r.walking_limit))
        parent, down = leg_link, r.leg_length
        if g.steers:
            steer_link = f"{leg}_steering_link"
            lower_mass = r.leg_mass / 2
            parts.append(link(steer_link, lower_mass, _box_inertia(lower_mass, 0.03, 0.03, 0.1)))
            parts.append(_joint(steering_joint(leg), "revolute", leg_link, steer_link,
                                (0.0, y_off, -r.steering_below_walking), "0 0 1",
                                r.steering_limit))
            parent, down, y_off = steer_link, g.below, 0.0
        wheel_origin = (0.0, y_off, -down)
        if description:
            parts.append(f'<link name="{hub_link(leg)}"/>')  # massless: no inertial
            parts.append(_joint(rcm_joint(leg), "revolute", parent, hub_link(leg), wheel_origin,
                                "0 1 0", r.walking_limit,
                                mimic=(walking_joint(leg), -1.0)))
            parent, wheel_origin = hub_link(leg), (0.0, 0.0, 0.0)
        parts.append(link(wheel_link(leg), r.wheel_mass, wheel_inertia))
        parts.append(_joint(wheel_joint(leg), "continuous", parent, wheel_link(leg),
                            wheel_origin, "0 1 0"))
    parts.append("</robot>")
    # one element a line: pybullet's URDF reader fails on a single line over ~10 kB
    return "\n".join(parts) + "\n"
