"""The difference of two methods on a suite: seeds by worlds, crossed, the worlds paired.

A suite cell is a ``(seeds, worlds)`` matrix: every run of a method played every world of the
suite, and both methods played the same worlds. Write a score as
``x = mu_m + seed + world_m + e`` (``world_m``: the world's effect for method ``m``; ``e``: the
episode's own noise, seed x world included). The difference of the two methods' means over the
cell is the difference of their runs' means over the worlds, so

    Var(d) = v_A / S_A + v_B / S_B + sigma2_wm / W

with ``v_m`` the variance of method ``m``'s run means (seed spread plus the episode noise over W
worlds, each counted once) and ``sigma2_wm`` the variance of the method x world term
``world_A - world_B``: the part of the difference that another draw of worlds would change.

:func:`world_term` estimates ``sigma2_wm / W`` by the method of moments: the variance over worlds
of the per-world difference of the seed means, less what the episode noise puts into it (each
method's residual mean square of the two-way table over its seeds), floored at 0.
:func:`crossed_difference` then compares the run means with
:func:`p3at_mj_train.bench.statistics.permutation.two_sample`: the permutation test of seed labels
(the worlds stay paired; it asks whether the methods' runs are alike on these worlds: exact
under identical seed distributions, and as a test of equal means above its level when few seeds
spread very differently, about 8% at 5% for 5 seeds a side whose spreads are 7 times apart, in a
review's simulation), and the bootstrap-t interval with the world term added to its standard
error (what the difference is over worlds drawn like these). Resampling the crossed table
instead counts the episode noise once per level and leaves ten seeds under-dispersed
(:mod:`p3at_mj_train.bench.statistics.calibration` measures both).

A deterministic method (a planner) is one run: a ``(1, worlds)`` row with no seed level. Its
episode noise cannot be told from its world effects, so the whole of its per-world spread stays in
the world term. :func:`fixed_difference` compares a method's cell with such a row: the seeds'
differences ``d_s = mean_w (x_sw - p_w)`` are one sample whose mean is the difference, with
``Var(d) = v_d / S + sigma2_wm / W``. A sign-flip test of the ``d_s`` would be exact only if their
distribution were symmetric about 0, which a success rate bounded by 0 and 1, or a seed that never
learns, breaks; and it would leave out the world term, which the planner's single run makes large
(its one outcome per world is a draw of its own). The test is therefore Student's t with both
terms in the standard error and Welch-Satterthwaite degrees of freedom (``S - 1`` for the seeds,
``W - 1`` for the worlds); its interval and TOST read the same t.

Where the planner fails on only a few worlds (success near 1, the easy suite), the per-world
differences are a few rare events and the moment estimate of the world term is small exactly when
the planner happened to fail rarely: the t is then too large (8-9% false positives at 5% for
success 0.985, 13-14% at 0.99). :data:`DISCORDANT_WORLD` adds one discordant world's variance,
``1 / W**2`` for scores in [0, 1], to the term, in the manner of the Agresti-Caffo correction for
paired proportions; :mod:`p3at_mj_train.bench.statistics.calibration` measures the level and
coverage it restores.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import stats as scipy_stats

from p3at_mj_train.bench.statistics.inference import score_matrix
from p3at_mj_train.bench.statistics.permutation import (
    ALPHA,
    BOOTSTRAP,
    TwoSample,
    two_sample,
    welch,
)


def world_term(a: ArrayLike, b: ArrayLike) -> float:
    """The method x world term of the difference's variance, ``sigma2_wm / W`` (0 for one world).

    Args:
        a: ``(seeds_a, worlds)`` scores of A (at least 2 seeds).
        b: ``(seeds_b, worlds)`` scores of B on the same worlds (one row: a deterministic method,
            whose per-world spread is all world term).
    """
    xa, xb = score_matrix(a, "a"), score_matrix(b, "b")
    worlds = int(xa.shape[1])
    if worlds < 2:
        return 0.0
    per_world: NDArray[np.float64] = xa.mean(axis=0) - xb.mean(axis=0)
    noise = _residual_ms(xa) / int(xa.shape[0]) + _residual_ms(xb) / int(xb.shape[0])
    return max(0.0, float(per_world.var(ddof=1)) - noise) / worlds


def _residual_ms(x: ArrayLike) -> float:
    """The residual mean square of a two-way (seeds x worlds) table without replication.

    A table of one row has no residual: 0.
    """
    m = score_matrix(x)
    s, w = m.shape
    if s < 2:
        return 0.0
    r = m - m.mean(axis=1, keepdims=True) - m.mean(axis=0, keepdims=True) + m.mean()
    return float((r**2).sum() / ((s - 1) * (w - 1)))


def crossed_difference(
    a: ArrayLike,
    b: ArrayLike,
    rng: np.random.Generator,
    margin: float | None = None,
    samples: int = BOOTSTRAP,
    splits: int | None = None,
) -> TwoSample:
    """A minus B over a suite's cell, worlds paired: permutation p-value, bootstrap-t interval.

    Args:
        a: ``(seeds_a, worlds)`` scores of A (at least 2 seeds, finite).
        b: ``(seeds_b, worlds)`` scores of B, the same worlds in the same order.
        rng: The claim's own :class:`numpy.random.Generator`.
        margin: The smallest effect of interest for TOST, or None.
        samples: Bootstrap-t resamples.
        splits: Random permutation splits (default: enumerate where they fit).

    Raises:
        ValueError: Mismatched worlds, fewer than 2 seeds on a side, or a value not finite.
    """
    xa, xb = score_matrix(a, "a"), score_matrix(b, "b")
    if xa.shape[1] != xb.shape[1]:
        raise ValueError(f"a and b must cover the same worlds: {xa.shape[1]} and {xb.shape[1]}")
    return two_sample(
        xa.mean(axis=1),
        xb.mean(axis=1),
        rng,
        margin=margin,
        extra_var=world_term(xa, xb) if min(xa.shape[0], xb.shape[0]) > 1 else 0.0,
        samples=samples,
        splits=splits,
    )


DISCORDANT_WORLD = 1.0
"""The squared score difference of one discordant world (scores in [0, 1]), divided by ``W**2``
and added to :func:`fixed_difference`'s world term."""


def fixed_difference(
    a: ArrayLike, fixed: ArrayLike, margin: float | None = None, alpha: float = ALPHA
) -> TwoSample:
    """A minus a deterministic method over a suite's cell, worlds paired: Student's t.

    Args:
        a: ``(seeds, worlds)`` scores of A (at least 2 seeds, finite, in [0, 1]: success, SPL).
        fixed: ``(1, worlds)`` scores of the deterministic method, the same worlds in the same
            order.
        margin: The smallest effect of interest for TOST, or None.
        alpha: Level: the interval covers ``1 - alpha``.

    Returns:
        The comparison: ``p_value`` and ``welch_*`` are the t-test's (two-sided, nothing
        resampled: ``splits`` and ``resamples`` 0), ``n_b`` is 1.

    Raises:
        ValueError: Mismatched worlds, fewer than 2 seeds, more than one row of the fixed method,
            or a value not finite.
    """
    xa, xb = score_matrix(a, "a"), score_matrix(fixed, "fixed")
    seeds, worlds = (int(n) for n in xa.shape)
    if xb.shape != (1, worlds) or seeds < 2:
        raise ValueError(f"expected (seeds >= 2, W) and (1, W) scores, got {xa.shape}, {xb.shape}")
    per_seed = xa.mean(axis=1) - float(xb.mean())
    point = float(per_seed.mean())
    term = world_term(xa, xb) + DISCORDANT_WORLD / worlds**2
    # the world term as a second "sample" of W values: Welch's df is then Satterthwaite's
    t, df, p = welch(point, float(per_seed.var(ddof=1)), term * worlds, seeds, max(worlds, 2))
    se = math.sqrt(float(per_seed.var(ddof=1)) / seeds + term)
    low = high = point
    tost = math.nan
    if se > 0:
        half = float(scipy_stats.t.ppf(1.0 - alpha / 2.0, df)) * se
        low, high = point - half, point + half
        if margin is not None:
            tost = float(scipy_stats.t.sf((margin - abs(point)) / se, df))
    return TwoSample(point, low, high, p, 0.0, 0, False, tost, margin, t, df, p, False, seeds, 1, 0)
