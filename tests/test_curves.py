"""Training curves: the moving average, the stability rule, the band over seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p3at_mj_train.bench.statistics.curves import curve_band, moving_average, stable_episode


def test_moving_average_skips_nan() -> None:
    x = [np.nan, np.nan, 1.0, 3.0, 5.0]
    ma = moving_average(x, 2)
    assert math.isnan(ma[0]) and math.isnan(ma[1])
    np.testing.assert_allclose(ma[2:], [1.0, 2.0, 4.0])
    np.testing.assert_allclose(moving_average([1, 2, 3], 5), [1.0, 1.5, 2.0])
    with pytest.raises(ValueError):
        moving_average([1.0], 0)


def test_stable_episode_on_synthetic_curves() -> None:
    # A step: noise-free, level 0 until episode 100, then 10. The 20-episode trailing average
    # reaches 10 - band (band = 10% of range 10 = 1) at episode 117 (18 of its 20 episodes at 10).
    step = np.concatenate([np.zeros(100), np.full(200, 10.0)])
    assert stable_episode(step, window=20, band=0.1) == 117
    # A flat curve is stable from the start.
    assert stable_episode(np.ones(100)) == 0
    # An exponential approach: stable where it has come within 10% of its range.
    t = np.arange(500)
    curve = 1.0 - np.exp(-t / 50.0)
    at = stable_episode(curve, window=1, band=0.1)
    assert at == int(np.ceil(50 * np.log(1 / (0.1 * (1 - np.exp(-499 / 50)) + np.exp(-499 / 50)))))
    # Faster convergence is stable earlier.
    fast = 1.0 - np.exp(-t / 20.0)
    assert stable_episode(fast) < stable_episode(curve)
    # A late excursion resets the stable episode past it.
    late = np.ones(300)
    late[250] = 100.0
    assert stable_episode(late, window=5, band=0.1) == 255
    # Still rising at the end: it has not stayed anywhere long enough.
    assert stable_episode(np.arange(200.0)) is None
    assert stable_episode(np.arange(200.0), min_stable=1) == 181  # 181 - 9.5 >= 0.9 * 189.5
    # Too short, or empty of finite values.
    assert stable_episode(np.ones(39), window=20) is None
    assert stable_episode(np.full(100, np.nan)) is None
    # Leading NaN (loss before learning starts) is not stable.
    loss = np.concatenate([np.full(30, np.nan), np.ones(100)])
    assert stable_episode(loss) == 30


def test_curve_band() -> None:
    rng = np.random.default_rng(0)
    curves = [np.arange(10.0), np.arange(10.0) + 2.0, np.arange(12.0) + 4.0]
    mean, lo, hi = curve_band(curves, rng, samples=300)
    assert len(mean) == 10
    np.testing.assert_allclose(mean, np.arange(10.0) + 2.0)
    assert np.all(lo <= mean) and np.all(mean <= hi) and np.all(hi - lo > 0)
    one = curve_band([np.ones(5)], rng)
    np.testing.assert_array_equal(one[1], one[2])
    assert len(curve_band([], rng)[0]) == 0
