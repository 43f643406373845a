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
(the worlds stay paired; it asks whether the methods differ on these worlds, exact for any seed
spread), and the bootstrap-t interval with the world term added to its standard error (what the
difference is over worlds drawn like these). Resampling the crossed table instead counts the
episode noise once per level and leaves ten seeds under-dispersed
(:mod:`p3at_mj_train.bench.statistics.calibration` measures both).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from p3at_mj_train.bench.statistics.inference import score_matrix
from p3at_mj_train.bench.statistics.permutation import BOOTSTRAP, TwoSample, two_sample


def world_term(a: ArrayLike, b: ArrayLike) -> float:
    """The method x world term of the difference's variance, ``sigma2_wm / W`` (0 for one world).

    Args:
        a: ``(seeds_a, worlds)`` scores of A (at least 2 seeds).
        b: ``(seeds_b, worlds)`` scores of B on the same worlds.
    """
    xa, xb = score_matrix(a, "a"), score_matrix(b, "b")
    worlds = int(xa.shape[1])
    if worlds < 2:
        return 0.0
    per_world: NDArray[np.float64] = xa.mean(axis=0) - xb.mean(axis=0)
    noise = _residual_ms(xa) / int(xa.shape[0]) + _residual_ms(xb) / int(xb.shape[0])
    return max(0.0, float(per_world.var(ddof=1)) - noise) / worlds


def _residual_ms(x: ArrayLike) -> float:
    """The residual mean square of a two-way (seeds x worlds) table without replication."""
    m = score_matrix(x)
    s, w = m.shape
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
