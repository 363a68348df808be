"""Steering (issue 14): the Ackermann / point-turn geometry, the steering rate limit and the
wheels' wait, the heading hold on a synthetic yaw error, the onboard heading estimate, the
centreline of a course that bends, and pure pursuit. ROS-free."""

from __future__ import annotations

import math

import pytest

from exoter_core.centreline import Centreline
from exoter_core.config import ConfigError, load_project_config, with_heading_hold
from exoter_core.geometry import Pose2D
from exoter_core.onboard.planning.gait import (
    NORMAL_DRIVING,
    WHEEL_WALKING,
    GaitPlanner,
    PlannerInputError,
    Refusal,
)
from exoter_core.onboard.planning.onboard_pose import OnboardPose, yaw_rate
from exoter_core.onboard.planning.path_following import PurePursuit
from exoter_core.onboard.planning.steering import (
    HOLD_WINDUP_RAD,
    HeadingHold,
    WheelBase,
    limit_yaw_rate,
    steering_rates,
    steering_settled,
    wheel_commands,
)
from exoter_core.rover_model import joint_sets, steering_joint, wheel_joint
from exoter_core.world.course import load_course

CONFIG = load_project_config()
BASE = WheelBase.of(CONFIG.rover)
DT = 1.0 / CONFIG.locomotion.planner.control_rate


def test_straight_is_every_wheel_straight_at_the_body_speed() -> None:
    wc = wheel_commands(0.08, 0.0, BASE)
    assert set(wc.angles.values()) == {0.0} and set(wc.speeds.values()) == {0.08}


@pytest.mark.parametrize(("v", "omega"), [(0.08, 0.05), (0.08, -0.1), (0.05, 0.02)])
def test_every_wheel_rolls_about_the_icr(v: float, omega: float) -> None:
    wc = wheel_commands(v, omega, BASE)
    radius = v / omega  # ICR at (0, R) on the middle axle's line
    for leg, (x, y) in BASE.positions.items():
        heading = (math.cos(wc.angles[leg]), math.sin(wc.angles[leg]))
        # the wheel's heading is perpendicular to the ray from the ICR
        assert x * heading[0] + (y - radius) * heading[1] == pytest.approx(0.0, abs=1e-12)
        # and its speed is |omega| times its distance from the ICR, forward
        assert wc.speeds[leg] == pytest.approx(abs(omega) * math.hypot(x, y - radius))
        assert abs(wc.angles[leg]) < BASE.steering_limit
    # the middle wheels do not steer; the outer side runs faster
    assert wc.angles["ml"] == wc.angles["mr"] == 0.0
    inner, outer = ("ml", "mr") if omega > 0 else ("mr", "ml")
    assert wc.speeds[outer] > v > wc.speeds[inner]


def test_point_turn_at_zero_speed() -> None:
    wc = wheel_commands(0.0, 0.2, BASE)
    x, y = BASE.positions["fl"]
    # the wheels tangent to the circle about base_link, folded into +-90 deg
    assert wc.angles["fl"] == pytest.approx(-math.atan(x / y))
    assert wc.angles["fr"] == pytest.approx(math.atan(x / y))
    assert wc.angles["rl"] == pytest.approx(math.atan(x / y))
    for leg, (x, y) in BASE.positions.items():
        # the wheel's own velocity: omega x r, along its heading (speed signed)
        along = (wc.speeds[leg] * math.cos(wc.angles[leg]),
                 wc.speeds[leg] * math.sin(wc.angles[leg]))
        assert along == pytest.approx((-0.2 * y, 0.2 * x), abs=1e-12)
    assert limit_yaw_rate(0.0, 0.2, BASE) == 0.2  # a point turn is not radius-limited


def test_the_turning_radius_limit() -> None:
    r_min = BASE.min_turning_radius
    x, y = max(BASE.positions.values())  # front left
    assert r_min == pytest.approx(abs(y) + abs(x) / math.tan(CONFIG.rover.steering_limit))
    assert limit_yaw_rate(0.08, 1.0, BASE) == pytest.approx(0.08 / r_min)
    assert limit_yaw_rate(0.08, -1.0, BASE) == pytest.approx(-0.08 / r_min)
    assert limit_yaw_rate(0.08, 0.01, BASE) == 0.01
    # at R_min the inner front wheel is at the steering limit
    wc = wheel_commands(0.08, 1.0, BASE)
    assert wc.omega == pytest.approx(0.08 / r_min)
    assert abs(wc.angles["fl"]) == pytest.approx(CONFIG.rover.steering_limit)


def test_steering_rates_are_capped_and_settling_has_a_threshold() -> None:
    rates = steering_rates({"fl": 0.5, "fr": -0.01}, {"fl": 0.0, "fr": 0.0}, 4.0, 0.3)
    assert rates == {"fl": 0.3, "fr": pytest.approx(-0.04)}
    assert steering_settled({"fl": 0.5}, {"fl": 0.46}, 0.05)
    assert not steering_settled({"fl": 0.5}, {"fl": 0.44}, 0.05)


def _planner(mode: str = NORMAL_DRIVING, hold: bool = True) -> GaitPlanner:
    p = GaitPlanner(with_heading_hold(CONFIG, hold))
    p.request_mode(mode)
    return p


def _neutral() -> dict[str, float]:
    return {n: 0.0 for n in joint_sets(CONFIG.rover).all}


def test_the_wheels_wait_for_the_steering_and_the_steering_rate_is_limited() -> None:
    p = _planner()
    p.set_yaw_rate(0.1)
    pos = _neutral()
    target = wheel_commands(p.speed, 0.1, BASE).angles
    limit = CONFIG.locomotion.steering.max_steering_rate
    t, waited, drove = 0.0, 0, False
    for _ in range(400):
        out = p.update(t, pos)
        for leg in target:
            rate = out.targets[steering_joint(leg)]
            assert abs(rate) <= limit + 1e-12
            pos[steering_joint(leg)] += rate * DT  # ideal steering drives
        wheels = [out.targets[wheel_joint(leg)] for leg in target]
        if out.state.waiting_for_steering:
            waited += 1
            assert wheels == [0.0] * 6 and out.state.body_speed == 0.0
        elif any(wheels):
            drove = True
        t += DT
    assert waited > 0.4 / limit / DT  # fl turns 0.5 rad at <= 0.3 rad/s
    assert drove and not out.state.waiting_for_steering
    for leg in target:
        assert pos[steering_joint(leg)] == pytest.approx(target[leg], abs=0.01)
    # driving: the wheel speeds of the Ackermann turn at the planned speed
    speeds = wheel_commands(p.speed, 0.1, BASE).speeds
    for leg in target:
        assert out.targets[wheel_joint(leg)] == pytest.approx(
            speeds[leg] / CONFIG.rover.wheel_radius, rel=1e-6)


def test_a_yaw_rate_request_is_checked() -> None:
    p = _planner()
    with pytest.raises(PlannerInputError, match="yaw rate") as err:
        p.set_yaw_rate(math.nan)
    assert err.value.code is Refusal.BAD_YAW_RATE
    with pytest.raises(PlannerInputError, match="max_yaw_rate_radps") as err:
        p.set_yaw_rate(10.0)
    assert err.value.code is Refusal.YAW_RATE_OUT_OF_RANGE
    assert p.yaw_rate == 0.0


def test_heading_hold_corrects_a_synthetic_yaw_error() -> None:
    st = CONFIG.locomotion.steering
    hold = HeadingHold(st.heading_gain, st.max_heading_correction)
    assert hold.update(DT, 0.08, 0.0, 0.0) == 0.0  # the reference is taken
    # the rover yawed 0.01 rad to the left: turn right, gain x error
    assert hold.update(DT, 0.08, 0.0, 0.01) == pytest.approx(-st.heading_gain * 0.01)
    # a large error: the correction is capped
    assert hold.update(DT, 0.08, 0.0, 0.2) == pytest.approx(-st.max_heading_correction)
    # a commanded turn moves the reference: no correction when the rover turns as told
    hold.reset()
    hold.update(DT, 0.08, 0.05, 0.0)
    assert hold.update(DT, 0.08, 0.05, 0.05 * DT) == pytest.approx(0.05)
    # no estimate: open loop
    assert hold.update(DT, 0.08, 0.05, None) == 0.05
    # windup: the reference never runs farther than HOLD_WINDUP_RAD from the estimate
    for _ in range(2000):
        hold.update(DT, 0.08, 0.1, 0.0)
    assert abs(hold.reference) <= HOLD_WINDUP_RAD + 1e-12


def _drive(p: GaitPlanner, ticks: int, heading, t: float = 0.0,
           pos: dict[str, float] | None = None):
    """Run the planner ``ticks`` control periods with ideal steering drives (the steering
    joints move as commanded); ``heading(t)`` is the onboard estimate."""
    pos = _neutral() if pos is None else pos
    for _ in range(ticks):
        out = p.update(t, pos, heading=heading(t))
        for name in joint_sets(CONFIG.rover).steering:
            pos[name] += out.targets[name] * DT
        t += DT
    return out, t, pos


def test_the_planner_holds_its_heading_in_both_modes() -> None:
    gain = CONFIG.locomotion.steering.heading_gain
    for mode in (NORMAL_DRIVING, WHEEL_WALKING):
        p = _planner(mode)
        out, t, pos = _drive(p, 200, lambda _t: 0.0)  # up to speed, heading 0
        assert out.state.yaw_rate == 0.0
        # yawed 0.02 rad to the left: the yaw rate turns it back right, gain x error (the
        # wheels may wait a few ticks in normal driving while the steering moves)
        out, t, pos = _drive(p, 25, lambda _t: 0.02, t, pos)
        assert out.state.yaw_rate == pytest.approx(-gain * 0.02, rel=0.05)
        assert not out.state.waiting_for_steering
        off = _planner(mode, hold=False)
        out, _t, _pos = _drive(off, 225, lambda t: 0.0 if t < 4.0 else 0.02)
        assert out.state.yaw_rate == 0.0  # heading hold off: no correction


def test_wheel_walking_steers_the_stepping_side_only() -> None:
    p = _planner(WHEEL_WALKING, hold=False)
    p.set_yaw_rate(0.05)
    pos, t = _neutral(), 0.0
    seen_stepping = set()
    for _ in range(400):
        out = p.update(t, pos)
        step = out.state.step
        # (past the step's first ticks: the slew limiter ramps the last step's rates down)
        if step is not None and out.state.gait_rate > 0.0 and out.state.phase > 0.1:
            from exoter_core.onboard.planning.gait import SIDES

            for leg in SIDES[step.bracing_side]:
                assert out.targets[steering_joint(leg)] == 0.0
            for leg in SIDES[step.stepping_side]:
                if leg not in ("ml", "mr"):
                    seen_stepping.add(leg)
                    assert out.targets[steering_joint(leg)] != 0.0
        t += DT
    assert seen_stepping == {"fl", "rl", "fr", "rr"}


def test_gyro_yaw_rate_on_a_tilted_body() -> None:
    # level: psi_dot = r
    assert yaw_rate((0.0, 0.0, 0.1), (0.0, 0.0, 9.8)) == pytest.approx(0.1)
    # pitched 6 deg (uphill): a yaw about the vertical shows as q = 0, r = psi_dot cos(6)
    pitch = math.radians(6.0)
    force = (9.8 * math.sin(pitch), 0.0, 9.8 * math.cos(pitch))
    assert yaw_rate((0.0, 0.0, 0.1 * math.cos(pitch)), force) == pytest.approx(0.1)


def test_onboard_pose_integrates_the_gyro_and_rebases_on_vo() -> None:
    est = OnboardPose()
    for k in range(101):  # 2 s turning at 0.05 rad/s, 0.1 m/s
        est.add_imu(k * DT, (0.0, 0.0, 0.05), (0.0, 0.0, 9.8), 0.1)
    assert not est.anchored  # the rover's own start frame until a VO fix
    assert est.pose().yaw == pytest.approx(0.1, rel=1e-9)
    assert est.pose().x == pytest.approx(0.2, rel=0.02)
    # VO captured at t = 1 s says the heading then was 0.3 rad at (5, 5): the estimate now is
    # that, plus the gyro's turn since and the dead-reckoned displacement since
    est.add_vo(1.0, 5.0, 5.0, 0.3)
    assert est.anchored
    pose = est.pose()
    assert pose.yaw == pytest.approx(0.3 + 0.05, rel=1e-9)
    assert math.hypot(pose.x - 5.0, pose.y - 5.0) == pytest.approx(0.1, rel=0.02)
    assert math.atan2(pose.y - 5.0, pose.x - 5.0) == pytest.approx(0.325, abs=0.01)
    with pytest.raises(ValueError, match="backwards"):
        est.add_imu(0.5, (0.0, 0.0, 0.0), (0.0, 0.0, 9.8), 0.0)


def test_a_centreline_with_bends() -> None:
    cl = Centreline(-1.0, [2.0, math.pi, 1.0], [0.0, math.pi / 2, 0.0])  # R = 2 m left
    x, y, h = cl.point(1.0 + math.pi)  # end of the arc
    assert (x, y, h) == pytest.approx((1.0 + 2.0, 2.0, math.pi / 2))
    for s in (-2.0, 0.0, 1.5, 2.0, 3.5, 4.5, 6.0):
        px, py, ph = cl.point(s)
        for off in (-0.4, 0.0, 0.3):
            q = (px - off * math.sin(ph), py + off * math.cos(ph))
            ps, lateral, heading, _ = cl.project(*q)
            assert (ps, lateral, heading) == pytest.approx((s, off, ph), abs=1e-9)
    straight = Centreline(-1.0, [3.0], [0.0])
    assert straight.project(1.3, -0.2)[:2] == (1.3, -0.2)


def test_a_point_is_on_the_first_piece_whose_end_is_beyond_it() -> None:
    """piece_at's search (bisect over the pieces' ends) is the linear rule it replaced: the
    first piece whose end s0 + length is beyond s, the last one past the course's end; at
    every join and on random points of a course of 242 pieces."""
    import random

    from exoter_core.config import load_project_config
    from exoter_core.world.course import load_course

    cl = load_course("long", load_project_config()).centreline()

    def linear(s: float) -> int:
        return next((i for i, p in enumerate(cl.pieces) if s < p.s0 + p.length),
                    len(cl.pieces) - 1)

    rnd = random.Random(11)
    points = [rnd.uniform(cl.start_x - 5.0, cl.end_s + 5.0) for _ in range(20_000)]
    points += [p.s0 for p in cl.pieces] + [p.s0 + p.length for p in cl.pieces]
    assert len(cl.pieces) == 242
    assert [cl.piece_at(s) for s in points] == [linear(s) for s in points]


def test_the_ground_follows_a_bend(tmp_path) -> None:
    path = tmp_path / "bend.yaml"
    path.write_text("start_x_m: -1.0\nsegments:\n"
                    "  - {length_m: 2.0, terrain: 1, slope_deg: 0}\n"
                    "  - {length_m: 3.1416, terrain: 5, slope_deg: 0, turn_deg: 90}\n"
                    "  - {length_m: 2.0, terrain: 4, slope_deg: 10}\n")
    course = load_course(path, CONFIG)
    ground = course.ground()
    # on the last segment, heading +y after the bend, climbing along +y
    x, y, _ = course.centreline().point(5.1416)
    h0, n0, i0 = ground.at(x, y)
    h1, n1, i1 = ground.at(x, y + 0.5)
    assert i0 == i1 == 2 and h1 - h0 == pytest.approx(0.5 * math.tan(math.radians(10)))
    assert n0 == pytest.approx((0.0, -math.sin(math.radians(10)), math.cos(math.radians(10))))
    # across the path it is level
    assert ground.at(x + 0.3, y)[0] == pytest.approx(h0)
    # the terrain of the bend under a point beside it
    bx, by, bh = course.centreline().point(2.5)
    assert ground.at(bx + 0.3 * math.sin(bh), by - 0.3 * math.cos(bh))[2] == 1
    assert course.progress(bx, by) == pytest.approx((2.5, 0.0), abs=1e-9)


@pytest.mark.parametrize(("segments", "message"), [
    ("  - {length_m: 2.0, terrain: 1, slope_deg: 0}\n"
     "  - {length_m: 0.5, terrain: 1, slope_deg: 0, turn_deg: 90}\n"
     "  - {length_m: 1.0, terrain: 1, slope_deg: 0}\n", "radius of 0.32 m; it must be >= 1.0"),
    ("  - {length_m: 2.0, terrain: 1, slope_deg: 0, turn_deg: 10}\n"
     "  - {length_m: 1.0, terrain: 1, slope_deg: 0}\n", "the first segment must be straight"),
    ("  - {length_m: 2.0, terrain: 1, slope_deg: 0}\n"
     "  - {length_m: 3.0, terrain: 1, slope_deg: 0, turn_deg: 10}\n", "last segment"),
])
def test_bad_bends_are_refused_with_one_line(tmp_path, segments: str, message: str) -> None:
    path = tmp_path / "bad.yaml"
    path.write_text("start_x_m: -1.0\nsegments:\n" + segments)
    with pytest.raises(ConfigError, match=message) as err:
        load_course(path, CONFIG)
    assert "\n" not in str(err.value)


def test_pure_pursuit() -> None:
    straight = PurePursuit(Centreline(-1.0, [10.0], [0.0]), 0.5, 0.1)
    assert straight.yaw_rate(Pose2D(1.0, 0.0, 0.0), 0.08) == 0.0
    left_of_it = straight.yaw_rate(Pose2D(1.0, 0.05, 0.0), 0.08)
    assert left_of_it < 0.0  # steer right, back to the line
    # the goal at (L, -0.05) in base_link: kappa = 2 y / (x^2 + y^2)
    assert left_of_it == pytest.approx(0.08 * 2 * -0.05 / (0.5 ** 2 + 0.05 ** 2), rel=0.01)
    assert straight.yaw_rate(Pose2D(1.0, 0.5, 0.0), 0.08) == -0.1  # kappa -2/m: capped
    # on a circle of radius 2 m, tangent to it: kappa = 1 / R (chord to the goal)
    arc = PurePursuit(Centreline(-1.0, [1.0, 6.0, 1.0], [0.0, 3.0, 0.0]), 0.5, 1.0)
    x, y, h = arc.centreline.point(2.0)
    assert arc.curvature(Pose2D(x, y, h)) == pytest.approx(0.5, rel=0.01)


def test_small_corrections_steer_while_driving_large_ones_wait() -> None:
    p = _planner()
    out, t, pos = _drive(p, 200, lambda _t: 0.0)
    # a 0.005 rad heading error: the curvature is slewed, the wheels never stop
    for _ in range(50):
        out, t, pos = _drive(p, 1, lambda _t: 0.005, t, pos)
        assert not out.state.waiting_for_steering and out.state.body_speed > 0.07
    assert out.state.yaw_rate == pytest.approx(-0.005 * CONFIG.locomotion.steering.heading_gain)
    # an operator's sharp turn: steer, then drive
    p.set_yaw_rate(0.1)
    out, t, pos = _drive(p, 1, lambda _t: 0.005, t, pos)
    assert out.state.waiting_for_steering


def test_normal_driving_turns_as_commanded_on_hard_ground() -> None:
    """The whole chain in the simulation: a 1.6 m radius commanded on terrain 1 (firm, 0.2 %
    slip) is driven at the commanded yaw rate and speed."""
    from exoter_core.evaluation.steering_campaign import TurnTask, turning_task

    result = turning_task(CONFIG, TurnTask(1, 0.08, 0.05, "turn"))
    assert result.commanded_yaw_rate == pytest.approx(0.05)
    assert result.achieved_yaw_rate == pytest.approx(0.05, rel=0.02)
    assert result.achieved_radius == pytest.approx(1.6, rel=0.02)


def test_onboard_pose_weighs_the_gyro_against_vo_by_their_variances() -> None:
    """The rover drives straight along x; the gyro says so, the VO's heading walks by 0.01 rad
    per update and it integrates its (correct) body-frame displacements along that heading."""
    def run(vo_yaw_var_per_s: float) -> Pose2D:
        est = OnboardPose(gyro_bias_std=1e-5)
        vo_x = vo_y = vo_yaw = 0.0
        for k in range(501):  # 10 s at 0.1 m/s, VO at 1 Hz
            t = k * DT
            est.add_imu(t, (0.0, 0.0, 0.0), (0.0, 0.0, 9.8), 0.1, rate_variance=1e-8)
            if k % 50 == 0:
                est.add_vo(t, vo_x, vo_y, vo_yaw, vo_yaw_var_per_s * t)
                vo_x += 0.1 * math.cos(vo_yaw)
                vo_y += 0.1 * math.sin(vo_yaw)
                vo_yaw += 0.01
        return est.pose()

    exact = run(0.0)  # an exact VO (zero variance): its heading and its position
    assert exact.yaw == pytest.approx(0.10, abs=1e-9)
    assert exact.y == pytest.approx(sum(0.1 * math.sin(0.01 * k) for k in range(10)))
    # a VO far noisier than the gyro: the gyro's heading, nearly, and the VO's displacements
    # turned by it: straight along x
    noisy = run(1e-4)
    assert abs(noisy.yaw) < 0.10 * 0.01
    assert noisy.x == pytest.approx(1.0, abs=0.002) and abs(noisy.y) < 0.002


def _exoter(*args: str):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "exoter_cli.main", *args],
                          capture_output=True, text=True, timeout=300)


def test_the_steering_campaign_command(tmp_path) -> None:
    out = tmp_path / "steering"
    run = _exoter("campaign", "steering", "--out", str(out), "--parts", "turning",
                  "--terrains", "1", "--yaw-rates", "0.05", "--workers", "1")
    assert run.returncode == 0, run.stderr
    import csv
    import json

    rows = list(csv.DictReader(open(out / "turning.csv")))
    assert [r["label"] for r in rows] == ["turn", "r_min", "point_turn", "ww_turn"]
    assert float(rows[0]["yaw_rate_achieved_radps"]) == pytest.approx(0.05, rel=0.02)
    assert (out / "fig_turning.png").stat().st_size > 10_000
    assert "turning" in json.loads((out / "steering_summary.json").read_text())


@pytest.mark.parametrize(("args", "message"), [
    (["--yaw-rates", "0.9"], "--yaw-rates: 0.9 rad/s is above the planner's limit"),
    (["--terrains", "9"], "unknown terrain id 9"),
    (["--yaw-rates", "0.05", "0.05"], "--yaw-rates lists 0.05 twice"),
    (["--course", "nowhere"], "config file not found"),
])
def test_the_steering_campaign_refuses_bad_input_with_one_line(tmp_path, args,
                                                               message: str) -> None:
    run = _exoter("campaign", "steering", "--out", str(tmp_path / "x"), *args)
    assert run.returncode == 2 and message in run.stderr, run.stderr
    assert "Traceback" not in run.stderr and run.stdout == ""


def test_the_hold_does_not_run_ahead_while_the_wheels_wait() -> None:
    """A point turn from rest: the wheels wait while the corner wheels steer to 40.5 deg;
    the heading (a plant that turns at the commanded yaw rate) then follows the request
    without overshooting it."""
    p = _planner()
    p.set_speed(0.0)
    p.set_yaw_rate(0.1)
    pos, t, heading = _neutral(), 0.0, 0.0
    rates = []
    for _ in range(500):
        out = p.update(t, pos, heading=heading)
        for name in joint_sets(CONFIG.rover).steering:
            pos[name] += out.targets[name] * DT
        heading += out.state.yaw_rate * DT
        rates.append(out.state.yaw_rate)
        t += DT
    # never more than a few per cent faster than asked (the reference once ran ahead by the
    # whole wait: 50 % too fast for 2 s after it)
    assert max(rates) <= 0.1 * 1.03
    assert rates[-1] == pytest.approx(0.1, rel=1e-3)


def test_wheel_walking_does_not_point_turn() -> None:
    p = _planner(WHEEL_WALKING, hold=False)
    out, t, pos = _drive(p, 100, lambda _t: None)
    p.set_speed(0.0)
    p.set_yaw_rate(0.1)
    out, t, pos = _drive(p, 300, lambda _t: None, t, pos)
    assert out.state.yaw_rate == 0.0
    assert all(abs(pos[n]) < 0.01 for n in joint_sets(CONFIG.rover).steering)
