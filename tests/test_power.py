"""The power of the primary metric: the effect of a speed-up, power, MDE and the seed count."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from p3at_mj_train.bench.power import (
    PAPER_SPEEDUP,
    compressed,
    compression_effect,
    minimum_detectable_effect,
    pooled_sd,
    power,
    power_table,
    seeds_for,
)
from p3at_mj_train.bench.statistics.learning_speed import ValidationCurve, early_area


def ramp(rise: float, steps: list[float], noise: float = 0.0, seed: int = 0) -> ValidationCurve:
    """Success rising linearly from 0 at step 0 to 1 at ``rise``, then flat."""
    x = np.asarray(steps, dtype=np.float64)
    y = np.clip(x / rise, 0.0, 1.0) + np.random.default_rng(seed).normal(0, noise, len(x))
    return ValidationCurve(steps=x, success=y, spl=y, wall_s=x / 1000.0)


def test_a_speed_up_is_translated_exactly_for_a_piecewise_linear_curve() -> None:
    # a ramp to 1 at 20k: over [0, 30k] its mean is (10k + 10k) / 30k; twice as fast (to 1 at
    # 10k) (5k + 20k) / 30k. The validations are sparse (every 5000), the answer still exact.
    curve = ramp(20_000, [0, 5_000, 10_000, 15_000, 20_000, 40_000, 60_000])
    assert early_area(curve, 30_000) == pytest.approx(2 / 3)
    assert compression_effect([curve], 30_000, 2.0) == pytest.approx(25 / 30 - 2 / 3)
    assert compression_effect([curve], 30_000, 1.0) == pytest.approx(0.0, abs=1e-12)
    # 1.35x: the ramp reaches 1 at 20k / 1.35
    rise = 20_000 / PAPER_SPEEDUP
    expected = (rise / 2 + 30_000 - rise) / 30_000 - 2 / 3
    assert compression_effect([curve], 30_000, PAPER_SPEEDUP) == pytest.approx(expected)
    assert pytest.approx(270 / 200) == PAPER_SPEEDUP


def test_the_effect_is_of_the_mean_curve_over_seeds() -> None:
    grid = [0, 2_000, 4_000, 8_000, 16_000, 32_000, 64_000]
    early, late = ramp(8_000, grid), ramp(24_000, grid)
    both = compression_effect([early, late], 30_000, 1.5)
    mean = ValidationCurve(
        steps=np.asarray(grid, float),
        success=(early.success + late.success) / 2,
        spl=(early.spl + late.spl) / 2,
        wall_s=early.wall_s,
    )
    assert both == pytest.approx(compression_effect([mean], 30_000, 1.5))
    fast = compressed(mean, 1.5)
    assert fast.success[2] == pytest.approx(np.interp(6_000, grid, mean.success))


def test_power_is_the_rejection_rate_of_the_t_test() -> None:
    assert power(0.0, 1.0, 10) == pytest.approx(0.05, abs=1e-9)
    rng = np.random.default_rng(0)
    n, effect, trials = 10, 1.0, 4000
    a = rng.normal(0.0, 1.0, (trials, n))
    b = rng.normal(effect, 1.0, (trials, n))
    rejected = float(np.mean(stats.ttest_ind(a, b, axis=1).pvalue < 0.05))
    assert rejected == pytest.approx(power(effect, 1.0, n), abs=0.025)
    assert power(-effect, 1.0, n) == power(effect, 1.0, n)  # two-sided
    with pytest.raises(ValueError, match="n >= 2 and sd > 0"):
        power(0.1, 0.0, 10)


def test_the_minimum_detectable_effect_and_the_seed_count_meet_the_target() -> None:
    sd = 0.03
    mdes = [minimum_detectable_effect(sd, n) for n in (5, 10, 20, 40)]
    assert all(
        power(m, sd, n) == pytest.approx(0.8, abs=1e-6)
        for m, n in zip(mdes, (5, 10, 20, 40), strict=True)
    )
    assert mdes == sorted(mdes, reverse=True)
    # about 2.8 standard errors of the difference at large n
    assert mdes[-1] == pytest.approx(2.80 * sd * np.sqrt(2 / 40), rel=0.03)
    n = seeds_for(0.026, sd)
    assert power(0.026, sd, n) >= 0.8 > power(0.026, sd, n - 1)
    with pytest.raises(ValueError, match="do not reach"):
        seeds_for(0.001, sd, most=30)
    rows = power_table(sd, [0.026, 0.05], [5, 30])
    assert [r.seeds for r in rows] == [5, 30] and rows[1].power[1] > rows[1].power[0]


def test_pooled_sd_takes_each_group_about_its_own_mean() -> None:
    a, b = [1.0, 2.0, 3.0], [11.0, 12.0, 13.0, float("nan")]
    assert pooled_sd([a, b]) == pytest.approx(1.0)
    with pytest.raises(ValueError, match="two values"):
        pooled_sd([[1.0]])
