"""Planner core: kinematic identities (Eqs. 12, 15, 16), gait timing, transitions, bad input."""

from __future__ import annotations

import math

import numpy as np
import pytest

from exoter_core.config import LEGS, load_project_config
from exoter_core.onboard.planning.gait import (
    NORMAL_DRIVING,
    STOP,
    WHEEL_WALKING,
    GaitPlanner,
    PlannerInputError,
    Refusal,
    gait_offset,
    walking_joint_rate,
    wheel_rate,
)
from exoter_core.rover_model import walking_joint, wheel_joint


@pytest.fixture(scope="module")
def config():
    return load_project_config()


def test_gait_offset_profile_is_continuous_and_returns():
    d = 0.06
    phis = np.linspace(0.0, 1.0, 20001)
    p = np.array([gait_offset(f, d)[0] for f in phis])
    dp = np.array([gait_offset(f, d)[1] for f in phis])
    assert p[0] == pytest.approx(-d / 2) and gait_offset(0.5, d)[0] == pytest.approx(d / 2)
    assert gait_offset(0.25, d)[0] == pytest.approx(0.0, abs=1e-12)
    assert gait_offset(0.75, d)[0] == pytest.approx(0.0, abs=1e-12)
    assert np.max(np.abs(np.diff(p))) < 1e-4  # continuous
    numeric = np.gradient(p, phis)
    assert np.allclose(numeric[5:-5], dp[5:-5], atol=2e-3 * d * 20)
    # the bracing half sweeps +d, the stepping half returns -d
    assert np.trapezoid(dp[phis < 0.5], phis[phis < 0.5]) == pytest.approx(d, rel=1e-3)
    # dp/dphi is continuous too (no velocity jump at the swaps)
    assert gait_offset(0.5 - 1e-9, d)[1] == pytest.approx(gait_offset(0.5 + 1e-9, d)[1],
                                                           rel=1e-6)


def test_eq12_bracing_leg_and_locked_wheel(config):
    leg, r, v = config.rover.leg_length, config.rover.wheel_radius, 0.08
    for theta in (-0.2, 0.0, 0.2):
        assert walking_joint_rate(v, theta, leg) == pytest.approx(v / (leg * math.cos(theta)))
    assert wheel_rate(v, v, r) == 0.0  # the bracing wheel is locked


def test_eq15_eq16_stepping_wheel_rolls_at_2v_over_r_on_average(config):
    leg, r, v, d = config.rover.leg_length, config.rover.wheel_radius, 0.08, 0.06
    # Eq. 15: x_dot_b = x_dot_w + l theta_dot cos theta with x_dot_w = r omega (no slip)
    theta, p_dot = 0.1, -0.1
    omega = wheel_rate(v, p_dot, r)
    theta_dot = walking_joint_rate(p_dot, theta, leg)
    assert r * omega + leg * theta_dot * math.cos(theta) == pytest.approx(v)
    # Eq. 16 on average over the stepping half: time fraction dphi, p_dot = dp/dphi phi_dot
    phi_dot = v / (2 * d)
    phis = np.linspace(0.5, 1.0, 10001)
    rates = [wheel_rate(v, gait_offset(f, d)[1] * phi_dot, r) for f in phis]
    assert np.mean(rates) == pytest.approx(2 * v / r, rel=1e-3)


def _drive(planner: GaitPlanner, seconds: float, t0: float = 0.0, positions=None,
           dt: float = 0.02):
    """Close the loop with a perfect joint follower (positions integrate the commands)."""
    names = list(planner._joints.actuated)
    positions = positions if positions is not None else {n: 0.0 for n in names}
    log = []
    t = t0
    for _ in range(int(round(seconds / dt))):
        out = planner.update(t, positions)
        log.append((t, out, dict(positions)))
        for n, v in out.targets.items():
            positions[n] += v * dt
        t += dt
    return log, positions, t


def test_wheel_walking_timing_sides_and_speed(config):
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    log, _, _ = _drive(planner, 12.0)
    steps = {}
    for _, out, _ in log:
        s = out.state.last_step
        if s is not None:
            steps[s.index] = s
    full = [s for s in steps.values() if s.full]
    assert len(full) >= 10
    durations = [s.end - s.start for s in full[1:]]
    # a full step covers d at the planned speed: d / v = 0.06 / 0.08 = 0.75 s (+- one tick)
    assert np.allclose(durations, planner.step_length / 0.08, atol=0.021)
    sides = [s.bracing_side for s in sorted(full, key=lambda s: s.index)]
    assert all(a != b for a, b in zip(sides, sides[1:], strict=False))  # sides alternate
    # bracing legs' wheels locked, stepping wheels faster on average (2 v / r)
    t, out, _ = log[-10]
    assert out.state.active_mode == WHEEL_WALKING and out.state.gait_rate == 1.0


def test_leg_amplitude_is_theta_s_at_the_step_boundaries(config):
    """Legs swap at +-theta_s (d_min = 2 l sin theta_s = 0.06 m, Eq. 18); while reversing,
    a leg overshoots by d/16 because its velocity is continuous (no jump)."""
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    log, _, _ = _drive(planner, 8.0)
    theta_s = config.locomotion.wheel_walking.step_amplitude
    leg, d = config.rover.leg_length, planner.step_length
    at_swaps = [abs(pos[walking_joint("fl")]) for (t, out, pos), (_, prev, _) in
                zip(log[1:], log[:-1], strict=True)
                if t > 2.0 and out.state.step is not prev.state.step]
    assert at_swaps and np.allclose(at_swaps, theta_s, atol=0.02)
    angles = np.array([pos[walking_joint("fl")] for t, _, pos in log if t > 2.0])
    assert np.max(np.abs(angles)) <= math.asin((d / 2 + d / 16) / leg) + 0.01


def test_commands_respect_the_slew_limit(config):
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    log, positions, t = _drive(planner, 5.0)
    planner.request_mode(NORMAL_DRIVING)
    log2, positions, t = _drive(planner, 5.0, t, positions)
    planner.request_mode(STOP)
    log3, _, _ = _drive(planner, 3.0, t, positions)
    seq = [out.targets for _, out, _ in log + log2 + log3]
    for a, b in zip(seq, seq[1:], strict=False):
        for name in a:
            assert abs(b[name] - a[name]) <= planner._accel[name] * 0.02 + 1e-9, name


def test_accelerated_step_on_request_and_every_nth(config):
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    assert GaitPlanner(config).request_accelerated_step() is Refusal.NOT_WALKING
    assert planner.request_accelerated_step() is None  # entering WW counts as walking
    log, _, _ = _drive(planner, 6.0)
    accelerated = {out.state.step.index for _, out, _ in log
                   if out.state.step is not None and out.state.step.accelerated}
    assert len(accelerated) == 1
    idx = accelerated.pop()
    k = config.locomotion.wheel_walking.accelerated_step_factor
    # during it, the stepping side's wheels run at k x the plain plan
    for _, out, _ in log:
        step = out.state.step
        if step is not None and step.index == idx and 0.3 < out.state.phase < 0.7:
            leg = "fl" if step.stepping_side == "left" else "fr"
            v = out.state.body_speed
            assert out.targets[wheel_joint(leg)] > 1.5 * 2 * v / config.rover.wheel_radius * (
                k / 2)
    import dataclasses

    every3 = dataclasses.replace(config, locomotion=dataclasses.replace(
        config.locomotion, wheel_walking=dataclasses.replace(
            config.locomotion.wheel_walking, accelerated_step_every=3)))
    planner = GaitPlanner(every3)
    planner.request_mode(WHEEL_WALKING)
    log, _, _ = _drive(planner, 12.0)
    full = {}
    for _, out, _ in log:
        s = out.state.step
        if s is not None and s.full:
            full[s.index] = s.accelerated
    flags = [full[i] for i in sorted(full)]
    assert flags[2] and flags[5] and not any(flags[i] for i in (0, 1, 3, 4))


def test_exit_to_normal_driving_lands_on_neutral_legs(config):
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    log, positions, t = _drive(planner, 4.1)
    planner.request_mode(NORMAL_DRIVING)
    log, positions, _ = _drive(planner, 4.0, t, positions)
    modes = [out.state.active_mode for _, out, _ in log]
    assert modes[0] == WHEEL_WALKING  # still executing the gait: differs from the request
    assert modes[-1] == NORMAL_DRIVING
    for leg in LEGS:
        assert abs(positions[walking_joint(leg)]) < 0.03
    assert log[-1][1].targets[wheel_joint("fl")] == pytest.approx(0.08 / 0.07, rel=1e-3)


def test_stop_ramps_everything_to_zero_and_marks_the_step(config):
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    log, positions, t = _drive(planner, 3.3)
    planner.request_mode(STOP)
    log, _, _ = _drive(planner, 2.0, t, positions)
    last = log[-1][1]
    assert last.state.active_mode == STOP
    assert all(abs(v) < 1e-3 for v in last.targets.values())
    assert last.state.step.interrupted


@pytest.mark.parametrize("mode", ["driving", "", "WHEEL_WALKING"])
def test_unknown_mode_is_rejected(config, mode):
    planner = GaitPlanner(config)
    with pytest.raises(PlannerInputError, match="unknown locomotion mode") as err:
        planner.request_mode(mode)
    assert err.value.code is Refusal.UNKNOWN_MODE
    assert planner.requested_mode == NORMAL_DRIVING


@pytest.mark.parametrize(("speed", "code"), [
    (-0.01, Refusal.SPEED_OUT_OF_RANGE), (5.0, Refusal.SPEED_OUT_OF_RANGE),
    (math.nan, Refusal.BAD_SPEED), (math.inf, Refusal.BAD_SPEED)])
def test_bad_speed_is_rejected(config, speed, code):
    planner = GaitPlanner(config)
    with pytest.raises(PlannerInputError, match="body speed") as err:
        planner.set_speed(speed)
    assert err.value.code is code
    assert planner.speed == 0.08


def test_joint_states_missing_joints_are_rejected(config):
    planner = GaitPlanner(config)
    with pytest.raises(PlannerInputError, match="miss joint") as err:
        planner.update(0.0, {"fl_walking_joint": 0.0})
    assert err.value.code is Refusal.JOINTS_MISSING
    positions = {n: 0.0 for n in planner._joints.actuated}
    positions["fr_walking_joint"] = math.nan
    with pytest.raises(PlannerInputError, match="fr_walking_joint") as err:
        planner.update(0.0, positions)
    assert err.value.code is Refusal.JOINT_NOT_FINITE


def test_repeated_stamp_gives_the_same_answer_and_time_cannot_go_back(config):
    planner = GaitPlanner(config)
    positions = {n: 0.0 for n in planner._joints.actuated}
    planner.update(0.0, positions)
    a = planner.update(0.02, positions)
    b = planner.update(0.02, positions)
    assert a is b
    with pytest.raises(PlannerInputError, match="backwards") as err:
        planner.update(0.01, positions)
    assert err.value.code is Refusal.TIME_BACKWARDS


def test_restart_is_a_new_planner_with_the_same_requests(config):
    """Time went back (a restarted simulation, a replayed bag): the planner starts afresh,
    keeping the requested mode and speed."""
    planner = GaitPlanner(config)
    planner.request_mode(WHEEL_WALKING)
    planner.set_speed(0.05)
    _drive(planner, 3.0)
    planner.restart()
    fresh = GaitPlanner(config, requested_mode=WHEEL_WALKING)
    fresh.set_speed(0.05)
    again, _, _ = _drive(planner, 3.0)
    reference, _, _ = _drive(fresh, 3.0)
    assert [o.targets for _, o, _ in again] == [o.targets for _, o, _ in reference]
    assert [o.state for _, o, _ in again] == [o.state for _, o, _ in reference]
    assert again[-1][1].state.active_mode == WHEEL_WALKING


def test_hold_makes_the_next_command_ramp_from_rest(config):
    planner = GaitPlanner(config)
    log, positions, t = _drive(planner, 2.0)
    assert log[-1][1].targets[wheel_joint("fl")] > 1.0
    planner.hold(t)
    out = planner.update(t + 0.02, positions)
    limit = planner._accel[wheel_joint("fl")] * 0.02
    assert abs(out.targets[wheel_joint("fl")]) <= limit + 1e-9


def test_bad_initial_mode_and_bool_speed_are_rejected(config):
    with pytest.raises(PlannerInputError, match="unknown locomotion mode"):
        GaitPlanner(config, requested_mode="fly")
    with pytest.raises(PlannerInputError, match="body speed") as err:
        GaitPlanner(config).set_speed(True)  # type: ignore[arg-type]
    assert err.value.code is Refusal.BAD_SPEED
