"""The robot description and the viewers' shapes (issue 15), ROS-free: the description URDF
puts every link where the simulation has it from the joint angles that joint_states carries
(the remote centre of motion as mimic joints); the rover's shapes sit on its links; the
course's slabs lie on the ground; the path is cut by mode; the true slip of Eq. 1."""

from __future__ import annotations

import math
import os
import tempfile
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest

from exoter_core.config import LEGS, load_project_config
from exoter_core.evaluation.slip_truth import slip_truth
from exoter_core.geometry import rotate
from exoter_core.onboard.selection.blm_table import blm_table_path, load_blm_table
from exoter_core.palette import CHASSIS_COLOUR, rgba, terrain_colour
from exoter_core.rover_model import (
    build_urdf,
    hub_link,
    joint_sets,
    link_visuals,
    rcm_joint,
    walking_joint,
)
from exoter_core.world.course import load_course
from exoter_core.world.scene import (
    SLAB_THICKNESS_M,
    SLAB_WIDTH_M,
    PathTrace,
    course_shapes,
    rover_shapes,
)
from exoter_core.world.sim import ExoterSim, SimSettings

CONFIG = load_project_config()
ROVER = CONFIG.rover


@pytest.fixture(scope="module")
def walked_sim():
    """A simulation whose legs have swung (walking joints at different angles), wheels and
    steering turned."""
    sim = ExoterSim(CONFIG, terrain_id=1, settings=SimSettings(seed=3))
    j = joint_sets(ROVER)
    targets = {n: 0.3 * (1 if k % 2 else -1) for k, n in enumerate(j.walking)}
    targets.update({n: 1.0 for n in j.wheels})
    targets.update({n: 0.2 for n in j.steering})
    sim.set_velocity_targets(targets)
    sim.advance(0.4)
    yield sim
    sim.close()


def test_the_description_is_the_simulations_tree_plus_the_rcm_mimic_joints() -> None:
    sim_tree = ET.fromstring(build_urdf(ROVER))
    desc = ET.fromstring(build_urdf(ROVER, description=True))
    sim_joints = {j.get("name") for j in sim_tree.iter("joint")}
    desc_joints = {j.get("name"): j for j in desc.iter("joint")}
    assert set(desc_joints) == sim_joints | {rcm_joint(leg) for leg in LEGS}
    for leg in LEGS:
        mimic = desc_joints[rcm_joint(leg)].find("mimic")
        assert mimic is not None and mimic.get("joint") == walking_joint(leg)
        assert float(mimic.get("multiplier")) == -1.0
        assert desc_joints[f"{leg}_wheel_joint"].find("parent").get("link") == hub_link(leg)
    # every link has its colour; the hubs are massless and invisible
    for link in desc.iter("link"):
        if link.get("name").endswith("_wheel_hub"):
            assert link.find("inertial") is None and link.find("visual") is None
        else:
            assert link.find("visual/material/color") is not None


def test_the_description_puts_every_link_where_the_simulation_has_it(walked_sim) -> None:
    """joint_states' angles (the wheel relative to the hub) in the description, with each rcm
    joint at -walking as robot_state_publisher computes a mimic joint, give the simulation's
    link poses; the simulation's own wheel joint angle is encoder - walking."""
    state = walked_sim.state()
    walking = {n: state.position[state.joint_names.index(n)]
               for n in joint_sets(ROVER).walking}
    assert min(abs(v) for v in walking.values()) > 0.05  # the legs did swing
    fd, path = tempfile.mkstemp(suffix=".urdf")
    with os.fdopen(fd, "w") as f:
        f.write(build_urdf(ROVER, description=True))
    client = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(path, useFixedBase=True, physicsClientId=client)
        pb.resetBasePositionAndOrientation(body, state.base_position.tolist(),
                                           state.base_orientation_xyzw.tolist(),
                                           physicsClientId=client)
        links = {}
        for j in range(pb.getNumJoints(body, physicsClientId=client)):
            info = pb.getJointInfo(body, j, physicsClientId=client)
            name, child = info[1].decode(), info[12].decode()
            links[child] = j
            if name in state.joint_names:
                value = state.position[state.joint_names.index(name)]
            else:  # an rcm joint: the mimic of its leg's walking joint, multiplier -1
                value = -walking[walking_joint(name.removesuffix("_rcm_joint"))]
            pb.resetJointState(body, j, value, physicsClientId=client)
        truth = walked_sim.link_poses()
        for link, (pos, orn) in truth.items():
            if link == "base_link":
                continue
            st = pb.getLinkState(body, links[link], computeForwardKinematics=1,
                                 physicsClientId=client)
            assert np.allclose(st[4], pos, atol=1e-6), link
            # same orientation (q and -q are one rotation) to pybullet's float precision:
            # the angle between them under 1 mrad (a wrong mimic sign is 0.1-0.6 rad)
            angle = 2.0 * math.acos(min(1.0, abs(float(np.dot(st[5], orn)))))
            assert angle < 1e-3, link
    finally:
        pb.disconnect(client)
        os.unlink(path)


def test_the_rover_shapes_sit_on_their_links(walked_sim) -> None:
    poses = walked_sim.link_poses()
    shapes = rover_shapes(link_visuals(ROVER), poses)
    assert len(shapes) == len(link_visuals(ROVER))
    chassis = shapes[0]
    assert chassis.rgba == rgba(CHASSIS_COLOUR) and chassis.scale == tuple(ROVER.chassis_size)
    assert np.allclose(chassis.position, poses["base_link"][0])
    for leg in LEGS:
        wheel = next(s for s in shapes if s.key.startswith(f"{leg}_wheel/"))
        pos, orn = poses[f"{leg}_wheel"]
        assert np.allclose(wheel.position, pos)
        # the cylinder's axis (its z) is the wheel's axle (the link's y)
        axis = rotate(np.array(wheel.orientation_xyzw), np.array([0.0, 0.0, 1.0]))
        axle = rotate(np.array(orn), np.array([0.0, 1.0, 0.0]))
        assert abs(abs(float(np.dot(axis, axle))) - 1.0) < 1e-4
        assert wheel.scale == pytest.approx((2 * ROVER.wheel_radius, 2 * ROVER.wheel_radius,
                                             ROVER.wheel_width))


@pytest.mark.parametrize("course_name", ["demo", "s_bend"])
def test_the_course_slabs_lie_on_the_ground(course_name: str) -> None:
    course = load_course(course_name, CONFIG)
    ground = course.ground()
    slabs = [s for s in course_shapes(course, ground) if s.kind == "box"]
    labels = [s for s in course_shapes(course, ground) if s.kind == "text"]
    assert len(labels) == len(course.segments)
    assert len(slabs) >= len(course.segments)
    for s in slabs:
        q = np.array(s.orientation_xyzw)
        top = np.array(s.position) + rotate(q, np.array([0.0, 0.0, SLAB_THICKNESS_M / 2]))
        for u in (-0.45, 0.0, 0.45):  # along the slab, its top face is the ground's surface
            p = top + rotate(q, np.array([u * s.scale[0], 0.0, 0.0]))
            h, _n, seg = ground.at(float(p[0]), float(p[1]))
            assert p[2] == pytest.approx(h, abs=2e-3), s.key
        h, _n, seg = ground.at(*top[:2])
        assert s.rgba == rgba(terrain_colour(ground.segments[seg].terrain_id)), s.key


def test_a_uniform_ground_is_one_sloped_slab() -> None:
    sim_ground = ExoterSim(CONFIG, terrain_id=4, slope_deg=6.0).ground
    slab, label = course_shapes(None, sim_ground)
    q = np.array(slab.orientation_xyzw)
    along = rotate(q, np.array([1.0, 0.0, 0.0]))
    assert math.degrees(math.atan2(along[2], along[0])) == pytest.approx(6.0)
    assert slab.rgba == rgba(terrain_colour(4)) and label.text == "T4 6 deg"


def test_the_path_is_cut_into_stretches_of_one_mode_without_gaps() -> None:
    trace = PathTrace(min_spacing_m=0.1)
    for k in range(30):
        trace.add(0.05 * k, 0.0, 0.0, "normal_driving" if k < 15 else "wheel_walking")
    stretches = trace.stretches()
    assert [m for m, _ in stretches] == ["normal_driving", "wheel_walking"]
    nd, ww = stretches[0][1], stretches[1][1]
    assert nd[-1] == ww[0]  # joined
    # points every >= 0.1 m within a mode (spacing 0.05 m: every other one), the switch kept
    assert all(b[0] - a[0] >= 0.1 - 1e-12 for a, b in zip(nd[:-2], nd[1:-1], strict=True))
    assert ww[0][0] == pytest.approx(0.75)


def test_the_true_slip_is_eq1_with_the_true_speed() -> None:
    table = load_blm_table(blm_table_path())
    with ExoterSim(CONFIG, terrain_id=4, settings=SimSettings(seed=1)) as sim:
        j = joint_sets(ROVER)
        omega = 0.08 / ROVER.wheel_radius
        sim.set_velocity_targets({n: omega for n in j.wheels})
        sim.advance(6.0)
        x0 = sim.state().base_position.copy()
        sim.advance(0.5)
        st = sim.state()
        truth = slip_truth(st, sim.ground, j.wheels, j.walking, ROVER.wheel_radius, table)
    # the body's speed measured independently: the distance moved over the last 0.5 s
    v = float(np.linalg.norm(st.base_position[:2] - x0[:2])) / 0.5
    assert truth.terrain_id == 4 and truth.slope_deg == 0.0 and not truth.legs_walking
    assert truth.body_speed_mps == pytest.approx(v, rel=0.05)
    assert truth.sigma == pytest.approx(1.0 - v / (0.08 * 1.0), abs=0.05)
    assert truth.wheel_speed_mps == pytest.approx(0.08, rel=0.05)
    # steady ND on terrain 4 slips as the table measured it (Table 4's 0.48)
    assert truth.sigma == pytest.approx(truth.sigma_steady, abs=0.1)
    assert truth.sigma_steady == pytest.approx(table.steady_nd_slip(4, 0.0))


def test_a_stretch_of_no_length_takes_the_next_mode() -> None:
    """The path marker hears the first odometry before the planner's first mode: that single
    point is not drawn as a stretch of its own."""
    trace = PathTrace(min_spacing_m=0.02)
    trace.add(0.0, 0.0, 0.2, "unknown")
    trace.add(0.001, 0.0, 0.2, "normal_driving")
    trace.add(0.05, 0.0, 0.2, "normal_driving")
    assert [m for m, _ in trace.stretches()] == ["normal_driving"]
    # a mode change after a real stretch starts a new one at the same place
    trace.add(0.051, 0.0, 0.2, "wheel_walking")
    trace.add(0.1, 0.0, 0.2, "wheel_walking")
    assert [m for m, _ in trace.stretches()] == ["normal_driving", "wheel_walking"]


def test_the_chords_of_a_bend_leave_no_gap() -> None:
    """Consecutive slabs of an arc overlap at their outer corners."""
    course = load_course("s_bend", CONFIG)
    slabs = [s for s in course_shapes(course, course.ground())
             if s.kind == "box" and s.key.startswith("segment 1/")]
    assert len(slabs) > 2
    for a, b in zip(slabs, slabs[1:], strict=False):
        for side in (-1.0, 1.0):
            qa, qb = np.array(a.orientation_xyzw), np.array(b.orientation_xyzw)
            end_a = np.array(a.position) + rotate(qa, np.array(
                [a.scale[0] / 2, side * SLAB_WIDTH_M / 2, 0.0]))
            # a's far corner lies inside b (along b's axis, at or past b's start)
            local = rotate(qb * np.array([-1, -1, -1, 1]), end_a - np.array(b.position))
            assert local[0] >= -b.scale[0] / 2 - 1e-9
