"""Simulated benchmarks with a known answer: how often a difference test errs, how often it covers.

A simulated suite cell draws binary outcomes the way a real one arises: world ``w`` has a
difficulty, seed ``s`` a skill, and the episode succeeds with probability
``sigmoid(mu + delta_m + skill_s + difficulty_w)`` (both normal on the logit scale; ``delta_m`` the
method's effect). A :class:`Regime` fixes the population's success rate and the spread of its
seeds' success rates on a suite of 200 worlds (the *seed-mean SD*, episode noise included, as a
report's per-seed numbers show it), the two numbers the committed reports vary in;
:func:`logit_params` finds ``mu`` and the skill spread that give them. Each simulated benchmark
draws its own worlds (shared by the two methods: paired) and each method its own seeds.

:func:`false_positive_rate` runs A/A benchmarks (both methods alike) and counts the p-values
below the level; :func:`coverage` gives method A an effect and counts the intervals that contain
the population difference. Both take the comparison as a function, so the same simulation
measures the calibrated :func:`p3at_mj_train.bench.statistics.twolevel.crossed_difference` and
the percentile bootstrap of :func:`p3at_mj_train.bench.statistics.inference.difference`
(``benchmarks/calibration.py`` prints both; ``tests/test_calibration.py`` checks the first).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

WORLD_SD = 1.5
"""Spread of the worlds' difficulty on the logit scale."""

SUITE_WORLDS = 200
"""Worlds of a suite (the frozen suites'): the seed-mean SD is the one such a suite shows."""

NODES = 201
"""Quadrature nodes per level (seeds, worlds) of the population's moments."""

Comparison = Callable[
    [NDArray[np.float64], NDArray[np.float64], np.random.Generator], tuple[float, float, float]
]
"""A difference test on two ``(seeds, worlds)`` cells: ``(p-value, low, high)`` of A minus B."""


@dataclass(frozen=True)
class Regime:
    """A population of runs: its mean success and the SD of its seeds' mean success."""

    success: float
    seed_sd: float


REGIMES: tuple[Regime, ...] = (
    Regime(0.05, 0.02),
    Regime(0.15, 0.10),
    Regime(0.40, 0.15),
    Regime(0.50, 0.05),
    Regime(0.80, 0.10),
    Regime(0.90, 0.04),
    Regime(0.98, 0.02),
    Regime(0.99, 0.01),
)
"""The regimes checked: seed-mean SD 0.01-0.15 and success 0.05-0.99, the pairs the committed
reports show (near 0 and 1 a success rate cannot spread far: their seeds spread 0.006-0.021 at
0.98-0.99)."""


def _nodes() -> NDArray[np.float64]:
    """Standard normal quantiles at the midpoints of NODES equal-probability bins."""
    from scipy.stats import norm

    out: NDArray[np.float64] = norm.ppf((np.arange(NODES) + 0.5) / NODES)
    return out


def _moments(mu: float, skill_sd: float, delta: float = 0.0) -> tuple[float, float]:
    """The population's mean success and the seed-mean SD a suite of SUITE_WORLDS worlds shows.

    The SD of the seeds' success rates on a suite holds the spread of their skill and the
    episodes' own noise over the suite's worlds, as a report's per-seed numbers do.
    """
    z = _nodes()
    logits = mu + delta + skill_sd * z[:, None] + WORLD_SD * z[None, :]
    p = 1.0 / (1.0 + np.exp(-logits))
    seed_means = p.mean(axis=1)
    noise = float((p * (1.0 - p)).mean()) / SUITE_WORLDS
    return float(seed_means.mean()), float(np.sqrt(seed_means.var() + noise))


@lru_cache(maxsize=128)
def _mu_for(success: float, skill_sd: float) -> float:
    """The logit mean whose population, with this skill SD, has this mean success (bisection)."""
    lo, hi = -15.0, 15.0
    for _ in range(60):
        mid = (lo + hi) / 2.0
        lo, hi = (mid, hi) if _moments(mid, skill_sd)[0] < success else (lo, mid)
    return (lo + hi) / 2.0


@lru_cache(maxsize=64)
def logit_params(success: float, seed_sd: float) -> tuple[float, float]:
    """``(mu, skill SD)`` of the population with this success rate and seed-mean SD (bisection)."""
    lo, hi = 0.0, 8.0  # a seed-mean SD below the episode noise alone gives a skill SD of 0
    for _ in range(40):
        mid = (lo + hi) / 2.0
        lo, hi = (mid, hi) if _moments(_mu_for(success, mid), mid)[1] < seed_sd else (lo, mid)
    skill_sd = (lo + hi) / 2.0
    return _mu_for(success, skill_sd), skill_sd


def draw_cell(
    rng: np.random.Generator,
    regime: Regime,
    difficulty: NDArray[np.float64],
    seeds: int,
    delta: float = 0.0,
) -> NDArray[np.float64]:
    """One method's ``(seeds, worlds)`` outcomes on worlds of the given logit difficulty."""
    mu, skill_sd = logit_params(regime.success, regime.seed_sd)
    skill = rng.normal(0.0, skill_sd, seeds)
    p = 1.0 / (1.0 + np.exp(-(mu + delta + skill[:, None] + difficulty[None, :])))
    return (rng.random(p.shape) < p).astype(np.float64)


def draw_fixed(
    rng: np.random.Generator, regime: Regime, difficulty: NDArray[np.float64]
) -> NDArray[np.float64]:
    """A deterministic method's ``(1, worlds)`` outcomes: no seed level, the regime's success.

    A planner has no skill to draw: its logit mean is the one that gives it the population's mean
    success with no skill spread, so that it equals the population's runs in expectation.
    """
    p = 1.0 / (1.0 + np.exp(-(_mu_for(regime.success, 0.0) + difficulty[None, :])))
    return (rng.random(p.shape) < p).astype(np.float64)


def population_difference(regime: Regime, delta: float) -> float:
    """The population's mean success with the effect ``delta`` less without it."""
    mu, skill_sd = logit_params(regime.success, regime.seed_sd)
    return _moments(mu, skill_sd, delta)[0] - _moments(mu, skill_sd)[0]


def _benchmarks(
    compare: Comparison,
    regime: Regime,
    rng: np.random.Generator,
    benchmarks: int,
    seeds: int,
    worlds: int,
    delta: float,
    fixed_b: bool = False,
) -> NDArray[np.float64]:
    """``(p, low, high)`` of ``benchmarks`` simulated comparisons, one row each.

    With ``fixed_b``, B is a deterministic method (:func:`draw_fixed`), else a method like A.
    """
    out = np.empty((benchmarks, 3))
    for i in range(benchmarks):
        difficulty = rng.normal(0.0, WORLD_SD, worlds)
        a = draw_cell(rng, regime, difficulty, seeds, delta)
        b = (
            draw_fixed(rng, regime, difficulty)
            if fixed_b
            else draw_cell(rng, regime, difficulty, seeds)
        )
        out[i] = compare(a, b, rng)
    return out


def false_positive_rate(
    compare: Comparison,
    regime: Regime,
    rng: np.random.Generator,
    benchmarks: int,
    seeds: int = 10,
    worlds: int = 200,
    alpha: float = 0.05,
    fixed_b: bool = False,
) -> float:
    """The share of A/A benchmarks whose p-value is below ``alpha``.

    With ``fixed_b``, B is a deterministic method equal to A's population in expectation.
    """
    rows = _benchmarks(compare, regime, rng, benchmarks, seeds, worlds, 0.0, fixed_b)
    return float(np.mean(rows[:, 0] < alpha))


def coverage(
    compare: Comparison,
    regime: Regime,
    rng: np.random.Generator,
    benchmarks: int,
    delta: float = 0.3,
    seeds: int = 10,
    worlds: int = 200,
    fixed_b: bool = False,
) -> float:
    """The share of benchmarks with an effect ``delta`` whose interval holds the population's.

    With ``fixed_b``, B is a deterministic method equal to A's population without the effect in
    expectation, so the difference to cover is the same.
    """
    truth = population_difference(regime, delta)
    rows = _benchmarks(compare, regime, rng, benchmarks, seeds, worlds, delta, fixed_b)
    return float(np.mean((rows[:, 1] <= truth) & (truth <= rows[:, 2])))
