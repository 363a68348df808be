"""The onboard localization filter (exoter_core.onboard.localization.filter) on synthetic
drives with a known truth: the slip state and the interval slip converge to the true slip with
an honest 1-sigma, a late capture gives what a timely one gives, an outlier is gated and said
so, the pose is consistent (NEES) over seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from exoter_core.config import load_project_config
from exoter_core.onboard.localization.filter import (
    FilterStatus,
    LocalizationFilter,
    no_slip_advance,
)
from exoter_core.onboard.localization.settings import localization_settings
from exoter_core.sensors.readings import VoSample

DT = 0.02
WHEEL_SPEED = 0.08  # m/s without slip
GYRO_STD = 1e-4  # rad/s per sample
VO_POS_STD = 0.002  # m per update (a random walk, as the stated covariance says)
VO_YAW_STD = 0.001  # rad per update


@pytest.fixture(scope="module")
def settings():
    config = load_project_config()
    return localization_settings(config.rover, config.locomotion.steering)


def _drive(settings, seed: int, slip_of, duration: float = 40.0, vo_period: float = 1.0,
           latency: float = 0.0, outlier_at: float | None = None):
    """Drive along a gentle curve; the truth advances by (1 - slip) of the wheels. Returns the
    filter, the truth by tick and the filter's state at each used capture."""
    rng = np.random.default_rng(seed)
    filt = LocalizationFilter(settings)
    x = y = psi = 0.0
    vo_x = vo_y = vo_psi = 0.0
    var_pos = var_yaw = 0.0
    pending: list[tuple[float, VoSample]] = []
    truth: dict[float, tuple[float, float, float]] = {}
    captures = []
    n = int(round(duration / DT))
    every = int(round(vo_period / DT))
    for i in range(n + 1):
        t = round(i * DT, 9)
        rate = 0.02 * math.sin(0.1 * t)
        if i:
            d = WHEEL_SPEED * DT * (1.0 - slip_of(t))
            x += d * math.cos(psi)
            y += d * math.sin(psi)
            psi += rate * DT
        truth[t] = (x, y, psi)
        filt.predict(t, rate + rng.normal(0.0, GYRO_STD), GYRO_STD ** 2,
                     no_slip_advance("normal_driving", [WHEEL_SPEED * DT / 0.07], 0.07, 0.0,
                                     DT), "normal_driving")
        if i % every == 0:
            # VO: the truth plus an accumulated random walk, its covariance stated
            vo_x += rng.normal(0.0, VO_POS_STD)
            vo_y += rng.normal(0.0, VO_POS_STD)
            vo_psi += rng.normal(0.0, VO_YAW_STD)
            var_pos += VO_POS_STD ** 2
            var_yaw += VO_YAW_STD ** 2
            jump = 0.5 if outlier_at is not None and abs(t - outlier_at) < 1e-9 else 0.0
            sample = VoSample(t, t + latency, x + vo_x, y + vo_y + jump, 0.0, psi + vo_psi,
                              (var_pos, 0, 0, 0, var_pos, 0, 0, 0, var_yaw))
            pending.append((t + latency, sample))
        for due, sample in [p for p in pending if p[0] <= t + 1e-9]:
            pending.remove((due, sample))
            if filt.add_vo(sample):
                captures.append(filt.state_at(sample.t_capture))
    return filt, truth, captures


def test_the_interval_slip_finds_the_true_slip_with_an_honest_sigma(settings):
    def slip(t: float) -> float:
        return 0.2 if t < 20.0 else 0.7  # a patch boundary at 20 s

    _, _, caps = _drive(settings, 1, slip)
    late = [c for c in caps if 5.0 < c.t < 20.0 or c.t > 22.0]
    errors = [(c.interval_slip - slip(c.t - 0.5)) / c.interval_slip_std for c in late]
    assert len(late) > 30
    assert np.sqrt(np.mean(np.square(errors))) < 2.0  # the 1-sigma is about right
    assert all(0.0 < c.interval_slip_std < 0.1 for c in late)
    # the slip state follows the boundary within two updates (no gate against a new ground)
    after = [c for c in caps if 22.0 <= c.t <= 23.0]
    assert after and all(abs((1.0 - c.slip_state) - 0.7) < 0.1 for c in after)


def test_a_late_capture_gives_what_a_timely_one_gives(settings):
    def slip(t: float) -> float:
        return 0.4

    timely, _, a = _drive(settings, 2, slip, duration=20.0)
    late, _, b = _drive(settings, 2, slip, duration=20.0, latency=0.3)
    assert [c.t for c in a[:-1]] == [c.t for c in b[: len(a) - 1]]
    for ca, cb in zip(a[:-1], b, strict=False):
        assert cb.interval_slip == pytest.approx(ca.interval_slip, abs=1e-9, nan_ok=True)
        assert (cb.x, cb.y, cb.yaw) == pytest.approx((ca.x, ca.y, ca.yaw), abs=1e-9)
    # the late filter is at the same tick, its last captures propagated to it (it misses
    # only the capture at 20 s, which arrives after the drive)
    assert late.state().t == timely.state().t == 20.0
    assert late.state().x == pytest.approx(timely.state().x, abs=0.01)


def test_an_outlier_is_gated_and_said_so(settings):
    filt, truth, caps = _drive(settings, 3, lambda t: 0.3, duration=20.0, outlier_at=10.0)
    assert filt.rejected == 1 and filt.reanchors == 0
    assert all(abs(c.t - 10.0) > 1e-9 for c in caps)  # not used
    assert filt.status is FilterStatus.TRACKING  # the next capture was used again
    state = filt.state()
    assert abs(state.y - truth[round(state.t, 9)][1]) < 0.02


def test_before_the_first_capture_the_pose_is_in_the_start_frame(settings):
    filt = LocalizationFilter(settings)
    filt.predict(0.0, 0.0, 0.0, 0.0, "normal_driving")
    filt.predict(0.02, 0.0, 0.0, 0.002, "normal_driving")
    st = filt.state()
    assert not st.anchored and st.status is FilterStatus.NOT_ANCHORED
    assert st.x == pytest.approx(0.002) and math.isnan(st.interval_slip)
    assert not filt.add_vo(VoSample(-5.0, 0.0, 0.0, 0.0, 0.0, 0.0, (0.0,) * 9))  # too old
    assert filt.add_vo(VoSample(0.02, 0.02, 1.0, 2.0, 0.0, 0.5, (0.0,) * 9))
    st = filt.state()
    assert st.anchored and (st.x, st.y, st.yaw) == pytest.approx((1.0, 2.0, 0.5))
    assert st.vo_updates_in_mode == 0  # an anchoring is no evidence of the slip


def test_a_change_of_mode_resets_the_slip_state(settings):
    filt, _, _ = _drive(settings, 4, lambda t: 0.6, duration=10.0)
    assert filt.state().slip_state_std < 0.1
    filt.predict(10.02, 0.0, 0.0, 0.001, "wheel_walking")
    st = filt.state()
    assert st.vo_updates_in_mode == 0 and st.slip_state == pytest.approx(1.0)
    assert st.slip_state_std == pytest.approx(0.5, rel=0.01)


def test_the_pose_is_consistent_over_seeds(settings):
    """NEES of (x, y, yaw) at the last tick over 20 seeds: within the 95 % band of the
    chi-square mean with 3 x 20 degrees of freedom."""
    nees = []
    for seed in range(20):
        filt, truth, _ = _drive(settings, 100 + seed, lambda t: 0.3, duration=20.0)
        st = filt.state()
        tx, ty, tpsi = truth[round(st.t, 9)]
        err = np.array([st.x - tx, st.y - ty, math.remainder(st.yaw - tpsi, math.tau)])
        cov = np.array(st.covariance).reshape(3, 3)
        nees.append(float(err @ np.linalg.solve(cov, err)))
    mean = float(np.mean(nees))
    # chi2(60) / 20: 95 % between 40.5 / 20 and 83.3 / 20
    assert 40.5 / 20 < mean < 83.3 / 20, nees


def test_no_slip_advance_per_mode():
    assert no_slip_advance("normal_driving", [0.1, 0.1, 0.0, 0.1, 0.1, 0.1], 0.07, 0.0,
                           0.02) == pytest.approx(0.007)  # a frozen wheel: the median
    assert no_slip_advance("wheel_walking", [], 0.07, 0.05, 0.02) == pytest.approx(0.001)
    assert no_slip_advance("stop", [0.1], 0.07, 0.05, 0.02) == 0.0
    with pytest.raises(ValueError, match="unknown mode"):
        no_slip_advance("crawl", [], 0.07, 0.0, 0.02)


def test_the_interval_slip_is_eq1_as_the_metrics_define_it(settings):
    """One definition of a slip: the filter's interval slip is metrics.slip_ratio (Eq. 1) of
    the interval's no-slip advance and the body's advance, here with an exact VO."""
    from exoter_core.metrics import slip_ratio

    filt = LocalizationFilter(settings)
    wheel, body = 0.0016, 0.0012  # m per tick: slip 0.25
    x = 0.0
    for i in range(60):
        t = round(i * DT, 9)
        if i:
            x += body
        filt.predict(t, 0.0, 0.0, wheel if i else 0.0, "normal_driving")
        if i % 10 == 0:
            assert filt.add_vo(VoSample(t, t, x, 0.0, 0.0, 0.0, (0.0,) * 9))
            st = filt.state_at(t)
            if i:
                assert st.interval_slip == pytest.approx(
                    slip_ratio(10 * wheel, 10 * body), abs=1e-6)
