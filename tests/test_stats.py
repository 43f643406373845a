"""Statistics of the benchmark: IQM, bootstrap intervals, relative change, stability rule."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats as sps

from p3at_mj_train import stats


def test_iqm_known_arrays() -> None:
    assert stats.iqm([1, 2, 3, 4]) == pytest.approx(2.5)  # drops 1 and 4
    assert stats.iqm([0, 1, 2, 3, 4, 5, 6, 100]) == pytest.approx(3.5)  # outlier gone
    assert stats.iqm([7.0]) == 7.0
    assert stats.iqm([1.0, 3.0]) == 2.0  # n < 4: nothing trimmed
    assert stats.iqm([1, 2, 3, 4, 5]) == pytest.approx(3.0)
    assert math.isnan(stats.iqm([]))
    assert stats.iqm([1.0, float("nan"), 3.0]) == 2.0
    rng = np.random.default_rng(1)
    for n in (4, 5, 9, 20, 101):
        x = rng.normal(size=n)
        assert stats.iqm(x) == pytest.approx(sps.trim_mean(x, 0.25))


@pytest.mark.parametrize("statistic", ["iqm", "mean"])
def test_bootstrap_ci_contains_true_value(statistic: str) -> None:
    rng = np.random.default_rng(0)
    covered = 0
    trials = 200
    for _ in range(trials):
        x = rng.normal(loc=3.0, scale=1.0, size=40)
        lo, hi = stats.bootstrap_ci(x, rng, statistic=statistic, samples=500)
        assert lo <= hi
        covered += lo <= 3.0 <= hi
    assert covered / trials > 0.85  # nominal 95%, percentile bootstrap slightly under


def test_bootstrap_ci_edge_cases() -> None:
    rng = np.random.default_rng(0)
    assert stats.bootstrap_ci([2.0], rng) == (2.0, 2.0)
    lo, hi = stats.bootstrap_ci([], rng)
    assert math.isnan(lo) and math.isnan(hi)
    assert stats.bootstrap_ci([5.0, 5.0, 5.0], rng) == (5.0, 5.0)
    with pytest.raises(ValueError):
        stats.bootstrap_ci([1.0, 2.0], rng, statistic="median")
    a = stats.bootstrap_ci([1, 2, 3, 9], np.random.default_rng(3))
    assert a == stats.bootstrap_ci([1, 2, 3, 9], np.random.default_rng(3))  # seeded


def test_moving_average_skips_nan() -> None:
    x = [np.nan, np.nan, 1.0, 3.0, 5.0]
    ma = stats.moving_average(x, 2)
    assert math.isnan(ma[0]) and math.isnan(ma[1])
    np.testing.assert_allclose(ma[2:], [1.0, 2.0, 4.0])
    np.testing.assert_allclose(stats.moving_average([1, 2, 3], 5), [1.0, 1.5, 2.0])
    with pytest.raises(ValueError):
        stats.moving_average([1.0], 0)


def test_stable_episode_on_synthetic_curves() -> None:
    # A step: noise-free, level 0 until episode 100, then 10. The 20-episode trailing average
    # reaches 10 - band (band = 10% of range 10 = 1) at episode 117 (18 of its 20 episodes at 10).
    step = np.concatenate([np.zeros(100), np.full(200, 10.0)])
    assert stats.stable_episode(step, window=20, band=0.1) == 117
    # A flat curve is stable from the start.
    assert stats.stable_episode(np.ones(100)) == 0
    # An exponential approach: stable where it has come within 10% of its range.
    t = np.arange(500)
    curve = 1.0 - np.exp(-t / 50.0)
    at = stats.stable_episode(curve, window=1, band=0.1)
    assert at == int(np.ceil(50 * np.log(1 / (0.1 * (1 - np.exp(-499 / 50)) + np.exp(-499 / 50)))))
    # Faster convergence is stable earlier.
    fast = 1.0 - np.exp(-t / 20.0)
    assert stats.stable_episode(fast) < stats.stable_episode(curve)
    # A late excursion resets the stable episode past it.
    late = np.ones(300)
    late[250] = 100.0
    assert stats.stable_episode(late, window=5, band=0.1) == 255
    # Still rising at the end: it has not stayed anywhere long enough.
    assert stats.stable_episode(np.arange(200.0)) is None
    assert stats.stable_episode(np.arange(200.0), min_stable=1) == 181  # 181 - 9.5 >= 0.9 * 189.5
    # Too short, or empty of finite values.
    assert stats.stable_episode(np.ones(39), window=20) is None
    assert stats.stable_episode(np.full(100, np.nan)) is None
    # Leading NaN (loss before learning starts) is not stable.
    loss = np.concatenate([np.full(30, np.nan), np.ones(100)])
    assert stats.stable_episode(loss) == 30


def test_curve_band() -> None:
    rng = np.random.default_rng(0)
    curves = [np.arange(10.0), np.arange(10.0) + 2.0, np.arange(12.0) + 4.0]
    mean, lo, hi = stats.curve_band(curves, rng, samples=300)
    assert len(mean) == 10
    np.testing.assert_allclose(mean, np.arange(10.0) + 2.0)
    assert np.all(lo <= mean) and np.all(mean <= hi) and np.all(hi - lo > 0)
    one = stats.curve_band([np.ones(5)], rng)
    np.testing.assert_array_equal(one[1], one[2])
    assert len(stats.curve_band([], rng)[0]) == 0
