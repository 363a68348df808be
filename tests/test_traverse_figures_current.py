"""The traverse figure's current is the cost model's: the charge over a window, not the mean
of the samples (which misses wheel walking's peaks between them)."""

from __future__ import annotations

import numpy as np
import pytest

from exoter_cli.plots.traverse import _charge_rate


def test_the_plotted_current_is_the_charge_over_the_window():
    t = np.arange(0.0, 10.0, 0.02)
    charge = np.floor(t / 0.5) * 1.2  # 1.2 A s in a peak every 0.5 s: 2.4 A on average
    rate = _charge_rate(t, charge, 2.0)
    assert rate[t > 2.5] == pytest.approx(2.4, abs=0.7)  # the window's ends on a step
    assert np.mean(rate[t > 2.5]) == pytest.approx(2.4, rel=0.03)
    assert rate[0] == 0.0
