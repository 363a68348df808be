"""The compiled physics step (exoter_core.world._step_kernel via exoter_core.world.physics_step)
computes what the Python reference computes, to the last bit: the soil model (soil.WheelSoilModel),
the straight ground's lookup (ground.Ground.at), the drives (drives.DriveBank.update, all three
drive models) and, end to end, the simulation's physics loop."""

from __future__ import annotations

import math
import random
from dataclasses import replace

import numpy as np
import pybullet as pb
import pytest

from exoter_core.config import load_project_config
from exoter_core.rover_model import joint_sets
from exoter_core.world._step_kernel import hypot
from exoter_core.world.drives import DRIVE_MODELS, DriveBank
from exoter_core.world.ground import Ground, Segment
from exoter_core.world.physics_step import CompiledStep
from exoter_core.world.sim import ExoterSim, SimSettings
from exoter_core.world.soil import SoilParams, WheelContact, WheelSoilModel

CFG = load_project_config()
ROVER = CFG.rover


def test_hypot_is_pythons_to_the_last_bit() -> None:
    rng = random.Random(3)
    for _ in range(200_000):
        x = rng.uniform(-1, 1) * 10 ** rng.uniform(-12, 3)
        y = rng.uniform(-1, 1) * 10 ** rng.uniform(-12, 3)
        assert hypot(x, y) == math.hypot(x, y), (x, y)
    for x, y in [(0.0, 0.0), (0.0, -3.0), (5e-320, 1e-321), (math.inf, math.nan), (3.0, 4.0)]:
        assert hypot(x, y) == math.hypot(x, y)
    assert math.isnan(hypot(math.nan, 1.0))


def _drives(model: str) -> DriveBank:
    d = ([ROVER.wheel_drive] * 6 + [ROVER.walking_drive] * 6 + [ROVER.steering_drive] * 6)
    return DriveBank(d, ROVER.velocity_loop_bandwidth, ROVER.velocity_loop_integral_ratio,
                     ROVER.gear_max_torque_factor, model)


def _ground() -> Ground:
    return Ground([Segment(0.0, 2, 0.0), Segment(0.3, 5, 8.0), Segment(0.6, 1, -12.0)])


def _segment_soil(ground: Ground) -> list[SoilParams]:
    return [SoilParams.from_terrain(CFG.terrains[int(t)], CFG.soil_model)
            for t in ground.terrain_ids]


def _link_row(rng: np.random.Generator, ground: Ground) -> tuple:
    """A wheel's getLinkStates row near the ground: (.., .., .., .., centre, orientation,
    velocity, angular velocity)."""
    x, y = rng.uniform(-0.2, 0.9), rng.uniform(-0.3, 0.3)
    h = ground.at(x, y)[0]
    centre = (x, y, h + ROVER.wheel_radius + rng.uniform(-0.01, 0.004))
    q = rng.normal(size=4) * np.array([0.05, 0.05, 0.5, 1.0])
    q = tuple(float(v) for v in q / np.linalg.norm(q))
    vel = tuple(float(v) for v in rng.normal(0.0, 0.05, 3))
    omega = tuple(float(v) for v in rng.normal(0.0, 1.0, 3))
    return ((0.0,) * 3, (0.0, 0.0, 0.0, 1.0), (0.0,) * 3, (0.0, 0.0, 0.0, 1.0), centre, q, vel,
            omega)


@pytest.mark.parametrize("seed", [1, 2])
def test_soil_and_ground_match_the_reference_bit_for_bit(seed: int) -> None:
    rng = np.random.default_rng(seed)
    ground = _ground()
    soil = _segment_soil(ground)
    reference = WheelSoilModel(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model)
    step = CompiledStep(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model, soil, ground,
                        _drives("physical"), range(6, 12))
    loaded = 0
    # the same wheel evolves over steps with small moves, so the shear state builds up
    rows = [_link_row(rng, ground) for _ in range(6)]
    for _ in range(300):
        rows = [r if rng.random() < 0.2 else (*r[:6], tuple(v + rng.normal(0, 0.01) for v in r[6]),
                                              r[7]) for r in rows]
        links = tuple(rows)
        forces = step.soil(links, 0.002)
        for k, row in enumerate(links):
            h, normal, seg = ground.at(row[4][0], row[4][1])
            c = reference.step_wheel(k, 0.002, row[4], row[5], row[6], row[7], h, normal,
                                     soil[seg])
            got = step.wheel_contacts()[k]
            assert got == c, k
            if c.normal_force > 0.0:
                loaded += 1
                assert forces[k] == (c.at_contact, c.contact_point, c.at_axle, row[4])
            else:
                assert forces[k] is None
            assert tuple(step.shear[k]) == tuple(reference.shear_state[k])
            assert step.resistance[k] == reference.resistance_state[k]
    assert 300 < loaded < 1800 - 300  # both branches taken


def test_a_ground_given_per_wheel_is_used_as_given() -> None:
    rng = np.random.default_rng(5)
    ground = _ground()
    soil = _segment_soil(ground)
    def fresh() -> CompiledStep:
        return CompiledStep(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model, soil,
                            ground, _drives("physical"), range(6, 12))

    step = fresh()
    links = tuple(_link_row(rng, ground) for _ in range(6))
    given = [ground.at(r[4][0], r[4][1]) for r in links]
    a = step.soil(links, 0.002, given)
    b = fresh().soil(links, 0.002)
    assert a == b
    with pytest.raises(ValueError, match="segment index out of range"):
        step.soil(links, 0.002, [(0.0, (0.0, 0.0, 1.0), 9)] * 6)
    with pytest.raises(ValueError, match="one getLinkStates row per wheel"):
        step.soil(links[:5], 0.002)


@pytest.mark.parametrize("model", DRIVE_MODELS)
def test_drives_match_the_reference_bit_for_bit(model: str) -> None:
    rng = np.random.default_rng(7)
    reference, compiled = _drives(model), _drives(model)
    step = CompiledStep(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model,
                        _segment_soil(_ground()), _ground(), compiled, range(6, 12))
    for i in range(400):
        if i % 40 == 0:
            target = rng.normal(0.0, 1.0, 18) * (rng.random(18) < 0.7)
            reference.target[:] = target
            compiled.target[:] = target
        load = rng.normal(0.0, 3.0, 18) * (rng.random(18) < 0.8)
        velocity = rng.normal(0.0, 0.5, 18)
        joints = tuple((0.0, float(v), (0.0,) * 6, float(t)) for v, t in zip(velocity, load,
                                                                             strict=True))
        speeds = step.drive(joints, 0.002)
        expected = reference.update(load, 0.002).copy()
        expected[:6] -= velocity[6:12]
        assert speeds == expected.tolist()
        for name in ("rotor_speed", "integral", "motor_torque", "charge", "speed_before", "load"):
            assert getattr(compiled, name).tolist() == getattr(reference, name).tolist(), name
    assert compiled.last_step is not None
    np.testing.assert_array_equal(compiled.last_step.rotor, reference.last_step.rotor)


def _reference_steps(sim: ExoterSim, n: int) -> None:
    """The physics loop as it was in Python before the compiled step (issue 16), on ``sim``'s
    pybullet body, with the Python soil model and drives."""
    c, body, dt = sim._client, sim._body, sim.dt
    if not hasattr(sim, "_ref"):
        segment_soil = [SoilParams.from_terrain(CFG.terrains[int(t)], CFG.soil_model)
                        for t in sim.ground.terrain_ids]
        sim._ref = (WheelSoilModel(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model),
                    segment_soil, np.zeros(18), np.zeros(18))
    soil, segment_soil, load, act_velocity = sim._ref
    for _ in range(n):
        states = pb.getLinkStates(body, sim._wheel_links, computeLinkVelocity=1,
                                  computeForwardKinematics=1, physicsClientId=c)
        for k, link in enumerate(sim._wheel_links):
            s = states[k]
            h, normal, seg = sim.ground.at(s[4][0], s[4][1])
            f = soil.step_wheel(k, dt, s[4], s[5], s[6], s[7], h, normal, segment_soil[seg])
            if f.normal_force > 0.0:
                pb.applyExternalForce(body, link, f.at_contact, f.contact_point, pb.WORLD_FRAME,
                                      physicsClientId=c)
                pb.applyExternalForce(body, link, f.at_axle, s[4], pb.WORLD_FRAME,
                                      physicsClientId=c)
        speeds = sim.drives.update(load, dt).copy()
        speeds[:6] -= act_velocity[sim._rcm_walk]
        pb.setJointMotorControlArray(body, sim._act_idx, pb.VELOCITY_CONTROL,
                                     targetVelocities=speeds, forces=list(sim.drives.gear_limit),
                                     physicsClientId=c)
        pb.stepSimulation(physicsClientId=c)
        js = pb.getJointStates(body, sim._act_idx, physicsClientId=c)
        load[:] = [s[3] for s in js]
        act_velocity[:] = [s[1] for s in js]


@pytest.mark.parametrize(("model", "io"), [("physical", "c"), ("paper_eq8", "c"),
                                           ("physical", "pybullet")])
def test_the_simulation_runs_as_the_python_reference_bit_for_bit(model: str, io: str) -> None:
    """The whole step in C (CompiledStep.run, the default) and the pybullet path (a bent
    course, the GUI, a step observer) against the Python loop from before issue 16."""
    cfg = replace(CFG, rover=replace(ROVER, drive_model=model))
    j = joint_sets(cfg.rover)
    settings = SimSettings(seed=4)
    with ExoterSim(cfg, 4, 6.0, settings) as fast, ExoterSim(cfg, 4, 6.0, settings) as ref:
        assert fast._physics.in_c
        if io == "pybullet":
            fast._physics.detach_bullet()
            assert not fast._physics.in_c
        start = fast.state().base_position
        for k in range(3):
            targets = {**{n: 1.2 - 0.5 * k for n in j.wheels},
                       **{n: 0.2 * (-1) ** k for n in j.walking}, **{n: 0.1 for n in j.steering}}
            fast.set_velocity_targets(targets)
            ref.set_velocity_targets(targets)
            fast.advance(0.2)
            _reference_steps(ref, 100)
            a = pb.getBasePositionAndOrientation(fast._body, physicsClientId=fast._client)
            b = pb.getBasePositionAndOrientation(ref._body, physicsClientId=ref._client)
            assert a == b, k
            assert fast.drives.charge.tolist() == ref.drives.charge.tolist()
            js_a = pb.getJointStates(fast._body, fast._all_idx, physicsClientId=fast._client)
            js_b = pb.getJointStates(ref._body, ref._all_idx, physicsClientId=ref._client)
            assert js_a == js_b
        assert all(isinstance(w, WheelContact) for w in fast.wheel_contacts)
        assert sum(w.normal_force > 0.0 for w in fast.wheel_contacts) >= 4
        assert np.linalg.norm(np.array(a[0]) - start) > 0.005  # it drove


def test_bad_buffers_are_named() -> None:
    from exoter_core.world._step_kernel import StepKernel

    drives = _drives("physical")
    step = CompiledStep(6, ROVER.wheel_radius, ROVER.wheel_width, CFG.soil_model,
                        _segment_soil(_ground()), _ground(), drives, range(6, 12))
    assert step is not None
    with pytest.raises(ValueError, match="constants"):
        StepKernel((1.0,), 0, (), *([np.zeros(1)] * 22))
    with pytest.raises(ValueError, match="model"):
        StepKernel((1.0,) * 9, 7, (), *([np.zeros(1)] * 22))
    with pytest.raises(TypeError, match="initialised once"):
        step._kernel.__init__((1.0,) * 9, 0, (), *([np.zeros(1)] * 22))


@pytest.mark.parametrize("io", ["c", "pybullet"])
def test_the_benchmarks_breakdown_runs_the_same_physics(io: str) -> None:
    from exoter_cli.bench.step_breakdown import step_breakdown_lines

    j = joint_sets(ROVER)
    with ExoterSim(CFG, 2, 3.0) as a, ExoterSim(CFG, 2, 3.0) as b:
        if io == "pybullet":
            b._physics.detach_bullet()
        for sim in (a, b):
            sim.set_velocity_targets({n: 1.0 for n in j.wheels})
        a.advance(0.1)
        parts = b.step_breakdown(50)
        assert a.time == b.time
        assert a.state().position.tolist() == b.state().position.tolist()
        assert a.state().drive_charge.tolist() == b.state().drive_charge.tolist()
        assert a.state().effort.tolist() == b.state().effort.tolist()
    assert set(parts) == {"state", "soil", "drives", "forces", "motor_targets",
                          "step_simulation", "joint_states", "total", "in_c"}
    assert parts["in_c"] == (1.0 if io == "c" else 0.0)
    timed = {k: v for k, v in parts.items() if k not in ("total", "in_c")}
    assert all(v > 0.0 for v in timed.values())
    assert parts["total"] >= sum(timed.values())
    text = "\n".join(step_breakdown_lines(parts, 50))
    assert "stepSimulation" in text and "soil model, 6 wheels" in text
    assert ("Bullet's C API" in text) == (io == "c")


def test_a_step_observer_sees_the_pybullet_path_and_the_same_physics() -> None:
    """An observer (the current audit) runs every step through pybullet's functions, seeing
    the drives' inputs of the step; the simulation is the same as in C."""
    j = joint_sets(ROVER)
    seen: list[tuple[list[float], list[float]]] = []  # (load, the torques after the step)
    with ExoterSim(CFG, 4, 0.0) as a, ExoterSim(CFG, 4, 0.0) as b:
        b.step_observer = lambda sim: seen.append(
            (sim.drives.load.tolist(), [s[3] for s in sim._observed_joints]))
        for sim in (a, b):
            sim.set_velocity_targets({n: 1.0 for n in j.wheels})
            sim.advance(0.05)
        assert len(seen) == 25
        assert a.state().effort.tolist() == b.state().effort.tolist()
        assert a.state().position.tolist() == b.state().position.tolist()
        # inside the observer the load is the step's input: the torques after the step before
        assert any(any(v != 0.0 for v in after) for _, after in seen)
        for k in range(1, len(seen)):
            assert seen[k][0] == seen[k - 1][1], k
        # after a run, whichever path: the load is the last step's input in both
        assert a.drives.load.tolist() == seen[-1][0] == b.drives.load.tolist()
        assert a._physics.transmitted_torques() == tuple(seen[-1][1])
        b.step_observer = None
        a.advance(0.05)
        b.advance(0.05)
        assert a.state().velocity.tolist() == b.state().velocity.tolist()
        assert a.drives.load.tolist() == b.drives.load.tolist()


def test_an_observer_that_raises_leaves_a_consistent_simulation() -> None:
    j = joint_sets(ROVER)
    with ExoterSim(CFG, 4, 0.0) as a, ExoterSim(CFG, 4, 0.0) as b:
        def fail(sim: ExoterSim) -> None:
            if sim._steps == 3:
                raise ValueError("observer failed")

        b.step_observer = fail
        for sim in (a, b):
            sim.set_velocity_targets({n: 1.0 for n in j.wheels})
        with pytest.raises(ValueError, match="observer failed"):
            b.advance(0.05)
        b.step_observer = None
        a.advance(3 * a.dt)
        assert b._observed_joints is None
        assert a.state().effort.tolist() == b.state().effort.tolist()
        a.advance(0.05)
        b.advance(0.05)
        assert a.state().position.tolist() == b.state().position.tolist()


def test_settling_in_c_is_settling_through_pybullet(monkeypatch: pytest.MonkeyPatch) -> None:
    """The settle before t = 0 runs in C and is checked against pybullet's reads once the
    rover has moved; it gives the simulation the pybullet path gives."""
    settings = SimSettings(settle_time_s=0.3)
    with ExoterSim(CFG, 4, 6.0, settings) as fast:
        assert fast._physics.in_c
        monkeypatch.setattr(CompiledStep, "attach_bullet", lambda self, *a: False)
        with ExoterSim(CFG, 4, 6.0, settings) as slow:
            assert not slow._physics.in_c
            for sim in (fast, slow):
                sim.set_velocity_targets({n: 0.8 for n in sim.joints.wheels})
                sim.advance(0.1)
            assert fast.state().position.tolist() == slow.state().position.tolist()
            assert fast.state().effort.tolist() == slow.state().effort.tolist()


def test_a_disconnected_simulation_is_a_clear_error() -> None:
    sim = ExoterSim(CFG, 4, 0.0)
    physics = sim._physics
    pb.disconnect(physicsClientId=sim._client)  # not through close(): the handle dies
    with pytest.raises(RuntimeError, match="connection is closed"):
        physics.run(1, sim.dt)
    sim._client = -1


def test_the_kernels_bent_ground_is_ground_at_bit_for_bit() -> None:
    """A bent ground looked up in C (the centreline's projection, then the segment, height and
    normal) gives Ground.at's numbers to the last bit, on and off the course, on the S-bend
    and on generated bent courses."""
    import random

    from exoter_core.evaluation.course_generation import CourseDistribution, generate_course
    from exoter_core.world.course import load_course

    courses = [load_course(CFG.config_dir / "courses" / "s_bend.yaml", CFG)]
    bent = CourseDistribution(bend_fraction=0.8)
    courses += [c for c in (generate_course(31, i, bent) for i in range(12))
                if c.centreline().bends][:4]
    assert len(courses) == 5
    rnd = random.Random(7)
    for course in courses:
        ground = course.ground()
        with ExoterSim(CFG, 1, 0.0, ground=ground) as sim:
            kernel = sim._physics._kernel
            end = course.end_x
            points = [(rnd.uniform(course.start_x - 2.0, end + 2.0), rnd.uniform(-3.0, 3.0))
                      for _ in range(20_000)]
            for x, y in points:
                h, normal, seg = ground.at(x, y)
                assert kernel.ground(x, y) == (h, tuple(normal), seg), (course.name, x, y)


def test_a_bent_course_runs_in_c_as_through_pybullet_with_the_ground_in_python(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """A bent course takes the whole step in C (the ground looked up in the kernel) and gives
    the simulation of the pybullet path with the ground looked up in Python, to the last bit."""
    from exoter_core.world.course import load_course

    course = load_course(CFG.config_dir / "courses" / "s_bend.yaml", CFG)
    with ExoterSim(CFG, 1, 0.0, ground=course.ground()) as fast:
        assert fast._physics.in_c and fast._physics.straight
        init = CompiledStep.__init__

        def python_ground(self: CompiledStep, *args: object, **kw: object) -> None:
            init(self, *args, **{**kw, "ground_in_kernel": False})  # type: ignore[arg-type]

        monkeypatch.setattr(CompiledStep, "__init__", python_ground)
        with ExoterSim(CFG, 1, 0.0, ground=course.ground()) as slow:
            assert not slow._physics.in_c and not slow._physics.straight
            for k in range(4):  # driving and turning, over the first bend's start
                for sim in (fast, slow):
                    sim.set_velocity_targets({**{n: 1.5 for n in sim.joints.wheels},
                                              **{n: 0.2 * (-1) ** k
                                                 for n in sim.joints.steering}})
                    sim.advance(0.5)
                assert fast.state().position.tolist() == slow.state().position.tolist(), k
                assert fast.state().base_position.tolist() == \
                    slow.state().base_position.tolist()
                assert fast.state().effort.tolist() == slow.state().effort.tolist()
            assert fast.state().base_position[0] > 0.05  # it drove


def test_the_c_reads_are_checked_against_pybullets() -> None:
    with ExoterSim(CFG, 4, 0.0) as sim:
        sim.set_velocity_targets({n: 1.0 + 0.1 * i for i, n in enumerate(sim.joints.wheels)})
        sim.advance(0.1)
        physics, c, body = sim._physics, sim._client, sim._body
        assert physics._reads_match(c, body, sim._wheel_links, sim._act_idx)
        # the drives in another order: other numbers than pybullet's for these joints
        assert not physics._reads_match(c, body, sim._wheel_links, sim._act_idx[::-1])
        assert not physics._reads_match(c, body, sim._wheel_links[::-1], sim._act_idx)


def test_the_c_io_needs_its_handle() -> None:
    with ExoterSim(CFG, 4, 0.0) as sim:
        kernel = sim._physics._kernel
        sim._physics.detach_bullet()
        with pytest.raises(RuntimeError, match="no Bullet I/O attached"):
            kernel.run(1, sim.dt)
        with pytest.raises(RuntimeError, match="no physics client handle"):
            kernel.attach_bullet(pb.__file__, sim._body, tuple(sim._wheel_links),
                                 tuple(sim._act_idx), tuple(range(18)), (1.0,) * 18)
        with pytest.raises(ValueError, match="wheel_links"):
            kernel.attach_bullet(pb.__file__, sim._body, (), (), (), ())
