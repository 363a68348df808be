"""The URDF's joint transforms (exoter_core.urdf_kinematics), as robot_state_publisher gives
them: composed from base_link down the rover description (build_urdf(description=True), with
the remote centre of motion as mimic joints) at the simulation's reported joint angles, every
link lands where pybullet has it, position and orientation, while the rover wheel-walks and
steers. Bad URDF gives one line naming the problem."""

from __future__ import annotations

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.onboard.planning.gait import WHEEL_WALKING, GaitPlanner
from exoter_core.rover_model import build_urdf
from exoter_core.urdf_kinematics import (
    UrdfError,
    fixed_transforms,
    joint_transform,
    moving_transforms,
    parse_joints,
)
from exoter_core.world.sim import ExoterSim


def _matrix(q) -> np.ndarray:
    """Rotation matrix of a unit quaternion (x, y, z, w): the test's own, independent of the
    module's quaternion algebra."""
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _compose(p1, r1, p2, q2):
    return np.asarray(p1) + r1 @ np.asarray(p2), r1 @ _matrix(q2)


def test_every_link_is_where_the_simulation_has_it() -> None:
    config = load_project_config()
    joints = parse_joints(build_urdf(config.rover, description=True))
    planner = GaitPlanner(config, requested_mode=WHEEL_WALKING)
    planner.set_yaw_rate(0.05)
    with ExoterSim(config, 4, 0.0) as sim:
        for _ in range(150):  # 3 s: the gait engages, the walking joints and the steering move
            s = sim.state()
            out = planner.update(s.t, dict(zip(s.joint_names, s.position.tolist(), strict=True)))
            sim.set_velocity_targets(out.targets)
            sim.advance(0.02)
        s = sim.state()
        positions = dict(zip(s.joint_names, s.position.tolist(), strict=True))
        truth = sim.link_poses()
    assert max(abs(positions[j.name]) for j in joints if "walking" in j.name) > 0.05
    base_pos, base_orn = truth["base_link"]
    frames = {"base_link": (base_pos, _matrix(base_orn))}
    pending = moving_transforms(joints, positions)
    assert {t.child for t in pending} >= set(truth) - {"base_link"}
    while pending:
        ready = [t for t in pending if t.parent in frames]
        assert ready, "the tree is not connected"
        for t in ready:
            frames[t.child] = _compose(*frames[t.parent], t.translation, t.rotation)
            pending.remove(t)
    for link, (pos, orn) in truth.items():
        got_pos, got_rot = frames[link]
        assert np.allclose(got_pos, pos, atol=1e-6), link
        assert np.allclose(got_rot, _matrix(orn), atol=1e-6), link


def test_a_fixed_and_a_prismatic_joint() -> None:
    urdf = ('<robot name="r"><link name="a"/><link name="b"/><link name="c"/>'
            '<joint name="f" type="fixed"><parent link="a"/><child link="b"/>'
            '<origin xyz="1 0 0" rpy="0 0 1.5707963267948966"/></joint>'
            '<joint name="p" type="prismatic"><parent link="b"/><child link="c"/>'
            '<axis xyz="1 0 0"/></joint></robot>')
    joints = parse_joints(urdf)
    (f,) = fixed_transforms(joints)
    assert f.translation == (1.0, 0.0, 0.0)
    assert f.rotation == pytest.approx((0.0, 0.0, np.sqrt(0.5), np.sqrt(0.5)))
    (p,) = moving_transforms(joints, {"p": 0.5, "unknown": 1.0})
    assert p.translation == pytest.approx((0.5, 0.0, 0.0))
    assert moving_transforms(joints, {"p": float("nan")}) == []
    assert joint_transform(joints[1], 0.0).translation == (0.0, 0.0, 0.0)


@pytest.mark.parametrize(("urdf", "message"), [
    ("<robot", "not valid URDF XML"),
    ("<model/>", "the root element is <model>"),
    ('<robot><joint name="j" type="ball"/></robot>', "type 'ball' is not one of"),
    ('<robot><joint name="j" type="fixed"><parent link="a"/></joint></robot>',
     "needs <parent link=...> and <child link=...>"),
    ('<robot><joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
     '<origin xyz="1 two 3"/></joint></robot>', "origin xyz: '1 two 3' is not three numbers"),
    ('<robot><joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
     '<axis xyz="0 0 0"/></joint></robot>', "a zero axis"),
])
def test_a_bad_urdf_is_one_line(urdf: str, message: str) -> None:
    with pytest.raises(UrdfError, match=message) as err:
        parse_joints(urdf)
    assert "\n" not in str(err.value)
