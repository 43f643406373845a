"""Two-sample tests over seed labels: an exact permutation test, a bootstrap-t interval, TOST.

A claim compares one value per run (a per-seed metric such as the early success area, the average
loss; or, for a suite metric, each run's mean over the suite's worlds) between two methods. Runs
of one method are exchangeable draws of its training seed, so under "no difference" every way of
splitting the pooled runs into groups of the two sizes is as likely as the observed one. Here:

- **Permutation test** (:func:`permutation_p`): the statistic is Welch's studentised difference of
  means; the two-sided p-value is the share of splits whose ``|t|`` exceeds the observed one,
  splits that tie with it counting one half (the mid-p value, Lancaster 1961: success rates near
  0 or 1 take few distinct values, many splits tie, and counting them whole makes the test
  conservative). Every split is enumerated when there are at most :data:`EXACT_LIMIT` of them
  (10 seeds against 10 have C(20, 10) = 184,756); otherwise :data:`RANDOM_SPLITS` random splits
  are drawn, the observed split counted among them, with the p-value's Monte Carlo standard error
  ``sqrt(p (1 - p) / splits)``. Under "the runs of the two methods are alike" every split is
  equally likely, so the test holds its level whatever the runs' distribution (Lehmann and
  Romano, "Testing Statistical Hypotheses", section 17.2); studentising keeps it near the level
  when the two methods' seeds spread differently (Janssen 1997, "Studentized permutation tests
  for non-i.i.d. hypotheses and the generalized Behrens-Fisher problem").
- **Bootstrap-t interval** (:func:`two_sample`): each method's runs are resampled on their own;
  the ``1 - alpha`` quantile ``q`` of the pivot ``|d* - d| / se*`` gives the symmetric interval
  ``d +- q se`` (Efron and Tibshirani 1993, "An Introduction to the Bootstrap", chapter 12; Hall
  1988 on the symmetric form's accuracy). ``se`` is Welch's, plus a fixed ``extra_var`` (a
  suite metric's method x world term, :mod:`p3at_mj_train.bench.statistics.twolevel`). A relative
  difference ``(mean A - mean B) / |mean B|`` is studentised by its delta-method standard error.
- **Equivalence** (TOST, Schuirmann 1987): with a smallest effect of interest ``m``, the two
  one-sided tests of ``d <= -m`` and ``d >= m`` at ``alpha`` reject together exactly when the
  ``1 - 2 alpha`` interval lies within ``+-m``; ``tost_p`` is the smallest ``alpha`` at which it
  does, read off the same pivot.
- **Welch's t** (scipy), printed beside them as a check.

Every resampling draws from a generator passed in; :func:`claim_rng` gives each claim its own,
derived from the report's seed and the claim's name, so one claim's numbers never depend on which
other claims a report holds.
"""

from __future__ import annotations

import hashlib
import itertools
import math
from dataclasses import asdict, dataclass
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import stats as scipy_stats

EXACT_LIMIT = 200_000
"""Splits enumerated at most; above it :data:`RANDOM_SPLITS` random ones are drawn."""

RANDOM_SPLITS = 100_000
"""Random splits of a permutation test too large to enumerate."""

BOOTSTRAP = 9_999
"""Bootstrap-t resamples of an interval."""

ALPHA = 0.05
"""Level of every test: intervals cover ``1 - ALPHA``, TOST's one-sided tests are each at it."""


def claim_rng(seed: int, *name: str) -> np.random.Generator:
    """A generator of its own for one claim: seeded by the report's seed and the claim's name.

    The name's parts (for instance preset, baseline, metric) are hashed with SHA-256, so the
    stream is the same on every machine and Python, and independent of every other claim's.
    """
    digest = hashlib.sha256("\x1f".join(name).encode("utf-8")).digest()
    words = [int.from_bytes(digest[i : i + 4], "little") for i in range(0, 16, 4)]
    return np.random.default_rng(np.random.SeedSequence([int(seed), *words]))


@lru_cache(maxsize=8)
def _all_splits(n: int, k: int) -> NDArray[np.intp]:
    """Every choice of ``k`` of ``n`` positions, one row each (read-only)."""
    out = np.array(list(itertools.combinations(range(n), k)), dtype=np.intp).reshape(-1, k)
    out.setflags(write=False)
    return out


Moments = tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]
"""Means and variances of two groups per split: ``(m1, v1, m2, v2)``."""


def _group_moments(pooled: NDArray[np.float64], first: NDArray[np.intp]) -> Moments:
    """Means and variances of the first group (rows of ``first``) and of the rest."""
    n, k = len(pooled), first.shape[1]
    s1 = pooled[first].sum(axis=1)
    q1 = (pooled[first] ** 2).sum(axis=1)
    s2, q2 = pooled.sum() - s1, float((pooled**2).sum()) - q1
    m1, m2 = s1 / k, s2 / (n - k)
    v1 = np.maximum(q1 - k * m1**2, 0.0) / (k - 1)
    v2 = np.maximum(q2 - (n - k) * m2**2, 0.0) / (n - k - 1)
    return m1, v1, m2, v2


def _welch_t(moments: Moments, n1: int, n2: int) -> NDArray[np.float64]:
    """Welch's studentised difference ``(m1 - m2) / sqrt(v1 / n1 + v2 / n2)``; 0 for 0 / 0."""
    m1, v1, m2, v2 = moments
    d, se = m1 - m2, np.sqrt(v1 / n1 + v2 / n2)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = d / se
    out: NDArray[np.float64] = np.where(se > 0, t, np.where(d == 0, 0.0, np.copysign(np.inf, d)))
    return out


def permutation_p(
    a: ArrayLike, b: ArrayLike, rng: np.random.Generator, splits: int | None = None
) -> tuple[float, float, int, bool]:
    """Two-sided permutation p-value of Welch's t over the splits of the pooled runs.

    Args:
        a: One value per run of A (at least 2).
        b: One value per run of B (at least 2).
        rng: Source of random splits (unused when every split is enumerated).
        splits: Random splits to draw even where enumeration fits (default: enumerate up to
            :data:`EXACT_LIMIT`, else :data:`RANDOM_SPLITS`).

    Returns:
        ``(p, its Monte Carlo standard error (0 when exact), splits used, exact)``.
    """
    xa, xb = _values(a, "a"), _values(b, "b")
    na, nb = len(xa), len(xb)
    pooled = np.concatenate([xa, xb])
    observed = abs(float(_welch_t(_group_moments(pooled, np.arange(na)[None, :]), na, nb)[0]))
    total = math.comb(na + nb, na)
    if splits is None and total <= EXACT_LIMIT:
        above, tied = _tail(pooled, _all_splits(na + nb, na), observed, na, nb)
        return (above + 0.5 * tied) / total, 0.0, total, True
    count = splits or RANDOM_SPLITS
    above = tied = 0
    for start in range(0, count, 20_000):
        rows = min(20_000, count - start)
        order = rng.permuted(np.tile(np.arange(na + nb), (rows, 1)), axis=1)[:, :na]
        more, same = _tail(pooled, order, observed, na, nb)
        above, tied = above + more, tied + same
    p = (above + 0.5 * (tied + 1)) / (count + 1.0)  # the observed split counts as one more tie
    return p, math.sqrt(p * (1.0 - p) / count), count, False


def _tail(
    pooled: NDArray[np.float64], first: NDArray[np.intp], observed: float, na: int, nb: int
) -> tuple[int, int]:
    """How many splits' ``|t|`` exceed the observed one, and how many tie with it."""
    t = np.abs(_welch_t(_group_moments(pooled, first), na, nb))
    tied = np.isclose(t, observed, rtol=1e-9, atol=1e-12)
    return int(np.sum((t > observed) & ~tied)), int(np.sum(tied))


def _values(x: ArrayLike, name: str) -> NDArray[np.float64]:
    v = np.asarray(x, dtype=np.float64).ravel()
    if len(v) < 2 or not np.isfinite(v).all():
        raise ValueError(f"{name}: expected at least 2 finite values, got {v.tolist()}")
    return v


def _resampled(
    x: NDArray[np.float64], rng: np.random.Generator, samples: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Means and variances of ``samples`` bootstrap resamples of ``x``."""
    n = len(x)
    counts = rng.multinomial(n, np.full(n, 1.0 / n), size=samples).astype(np.float64)
    m = counts @ x / n
    v = np.maximum(counts @ x**2 - n * m**2, 0.0) / (n - 1)
    return m, v


@dataclass(frozen=True)
class TwoSample:
    """A two-sample comparison, A minus B (or relative to B).

    Attributes:
        point: The difference of the means (relative: divided by ``|mean B|``).
        low: Lower end of the bootstrap-t interval.
        high: Upper end of the bootstrap-t interval.
        p_value: The permutation test's two-sided p-value of "no difference".
        p_mc_se: Its Monte Carlo standard error (0 when every split was enumerated).
        splits: Splits the p-value counts over.
        exact: Whether every split was enumerated.
        tost_p: TOST's p-value of "the difference reaches the margin" (NaN without a margin,
            or when the runs have no spread at all).
        margin: The smallest effect of interest, on the difference's scale, or None.
        welch_t: Welch's t of the absolute difference.
        welch_df: Its Welch-Satterthwaite degrees of freedom.
        welch_p: Its two-sided p-value.
        relative: Whether the difference is relative to B.
        n_a: Runs of A.
        n_b: Runs of B.
        resamples: Bootstrap-t resamples of the interval.
    """

    point: float
    low: float
    high: float
    p_value: float
    p_mc_se: float
    splits: int
    exact: bool
    tost_p: float
    margin: float | None
    welch_t: float
    welch_df: float
    welch_p: float
    relative: bool
    n_a: int
    n_b: int
    resamples: int

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return asdict(self)


def _count_p(k: NDArray[np.bool_]) -> float:
    """``(1 + hits) / (1 + resamples)``: a resampled tail that never claims 0."""
    return (1.0 + float(np.sum(k))) / (1.0 + len(k))


def two_sample(
    a: ArrayLike,
    b: ArrayLike,
    rng: np.random.Generator,
    relative: bool = False,
    margin: float | None = None,
    extra_var: float = 0.0,
    samples: int = BOOTSTRAP,
    splits: int | None = None,
    alpha: float = ALPHA,
) -> TwoSample:
    """Permutation p-value, bootstrap-t interval, TOST and Welch's t of A minus B.

    Args:
        a: One value per run of A (at least 2, finite).
        b: One value per run of B (at least 2, finite).
        rng: The claim's own generator (:func:`claim_rng`).
        relative: Compare ``(mean A - mean B) / |mean B|`` (the test is of equal means either way).
        margin: The smallest effect of interest, on the difference's scale, for TOST.
        extra_var: Variance added to the squared standard error of the absolute difference
            (a suite metric's method x world term); the permutation test does not use it.
        samples: Bootstrap-t resamples.
        splits: Random permutation splits (default: enumerate where they fit).
        alpha: Level: the interval covers ``1 - alpha``.

    Returns:
        The comparison; a relative one whose baseline mean is 0 has NaN estimates.

    Raises:
        ValueError: Fewer than 2 values on a side, or a value that is not finite.
    """
    xa, xb = _values(a, "a"), _values(b, "b")
    na, nb = len(xa), len(xb)
    p, p_se, used, exact = permutation_p(xa, xb, rng, splits)
    ma, mb = float(xa.mean()), float(xb.mean())
    va, vb = float(xa.var(ddof=1)), float(xb.var(ddof=1))
    welch_test = welch(ma - mb, va, vb, na, nb)
    rma, rva = _resampled(xa, rng, samples)
    rmb, rvb = _resampled(xb, rng, samples)
    if relative and mb == 0.0:
        nan = math.nan
        return TwoSample(
            nan, nan, nan, p, p_se, used, exact, nan, margin, *welch_test, True, na, nb, 0
        )
    point, se = _estimate(ma, va, mb, vb, na, nb, extra_var, relative)
    point, se = float(point), float(se)
    with np.errstate(divide="ignore", invalid="ignore"):
        star, star_se = _estimate(rma, rva, rmb, rvb, na, nb, extra_var, relative)
        pivot = np.where(star_se > 0, (star - point) / star_se, 0.0)
    spread = np.abs(pivot[np.isfinite(pivot)])
    half = float(np.quantile(spread, 1.0 - alpha)) * se
    low, high = point - half, point + half
    tost = math.nan
    if margin is not None and se > 0:
        # the larger one-sided p of the two, read off the symmetric pivot: P(T >= c), where
        # c = (margin - |d|) / se is negative once the difference lies beyond the margin
        c = (margin - abs(point)) / se
        tost = _count_p(spread >= c) / 2.0 if c >= 0 else 1.0 - _count_p(spread >= -c) / 2.0
    return TwoSample(
        point,
        low,
        high,
        p,
        p_se,
        used,
        exact,
        tost,
        margin,
        *welch_test,
        relative,
        na,
        nb,
        len(spread),
    )


def _estimate(
    ma: Any, va: Any, mb: Any, vb: Any, na: int, nb: int, extra: float, relative: bool
) -> tuple[Any, Any]:
    """The difference and its standard error, for scalars or arrays of resampled moments."""
    if not relative:
        return ma - mb, np.sqrt(va / na + vb / nb + extra)
    scale = np.abs(mb)
    return (ma - mb) / scale, np.sqrt(va / na + extra + (ma / mb) ** 2 * vb / nb) / scale


def welch(d: float, va: float, vb: float, na: int, nb: int) -> tuple[float, float, float]:
    """Welch's t, its Welch-Satterthwaite degrees of freedom and two-sided p-value.

    Args:
        d: The difference of the means.
        va: The variance of A's values.
        vb: The variance of B's values.
        na: A's values (at least 2).
        nb: B's values (at least 2).
    """
    ua, ub = va / na, vb / nb
    if ua + ub == 0.0:
        return (0.0 if d == 0 else math.copysign(math.inf, d)), math.nan, float(d == 0)
    t = d / math.sqrt(ua + ub)
    df = (ua + ub) ** 2 / (ua**2 / (na - 1) + ub**2 / (nb - 1))
    return t, df, float(2.0 * scipy_stats.t.sf(abs(t), df))
