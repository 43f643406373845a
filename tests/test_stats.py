"""Scores over runs: the interquartile mean and its bootstrap interval."""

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
