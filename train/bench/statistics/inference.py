"""Statistics of the difference between two methods over seeds and worlds.

A benchmark cell is a matrix of scores, one row per training seed and one column per world of a
suite (every seed is evaluated on the same worlds, in the same order). Both are samples: the seeds
of all the runs a method could have had, the worlds of all the worlds its difficulty class could
have drawn. An interval that resamples seeds only describes those particular worlds; the
intervals here resample both.

- **Two-level bootstrap** (:func:`mean_ci`): each resample draws seeds with replacement and,
  independently, worlds with replacement; the statistic is the mean over the drawn (seed, world)
  cells. Seeds and worlds are *crossed* (every seed ran every world), so the drawn worlds are the
  same for every drawn seed: resampling worlds separately within each seed would treat the worlds
  as nested in seeds and shrink the world part of the variance by the number of seeds. The
  mean over drawn cells is ``c_s^T X c_w / (S W)`` with ``c_s``, ``c_w`` the multinomial counts of
  the draws, so a resample costs one matrix product.
- **Paired differences** (:func:`difference`): two methods ran on the same worlds, so one draw of
  worlds serves both, with seeds drawn for each method independently (their runs are unrelated).
  The per-world differences of the seed means are kept for inspection. A difference can be
  absolute or relative to the baseline, the form the paper states its effects in.
- **Probability of improvement** (:func:`probability_of_improvement`): after Agarwal et al. 2021,
  "Deep Reinforcement Learning at the Edge of the Statistical Precipice" (NeurIPS), and its
  library rliable: on each world, the probability that a random run of A scores higher than a
  random run of B, ties counting one half (the Mann-Whitney U statistic over the product of the
  seeds), averaged over worlds; its interval from the same two-level bootstrap.
- **Performance profiles** (:func:`performance_profile`): the fraction of (seed, world) cells with
  a score above each threshold tau, with pointwise two-level bootstrap bands (Agarwal et al. 2021,
  section 4.1).
- **Verdicts** (:func:`judge`): a claim's test is
  :func:`p3at_mj_train.bench.statistics.permutation.two_sample` (per-seed metrics) or
  :func:`p3at_mj_train.bench.statistics.twolevel.crossed_difference` (suite metrics), its p-value
  adjusted over the claim's family (:mod:`p3at_mj_train.bench.statistics.family`, Holm 1979, "A
  simple sequentially rejective multiple test procedure"). A significant difference reads
  *faster* / *better* in the paper's direction, *slower* / *worse* against it; otherwise
  *equivalent* when TOST puts it within the claim's smallest effect of interest, else
  *inconclusive*; a claim without data is *not tested*, never silently dropped. Each verdict
  also says whether the paper's effect size lies inside the interval.

The bootstrap intervals above (:func:`mean_ci`, :func:`difference`) describe; they are not the
tests the verdicts use: with 10 seeds a percentile bootstrap's level is off in both directions
(:mod:`p3at_mj_train.bench.statistics.calibration`).

All randomness comes from a :class:`numpy.random.Generator` passed in.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from p3at_mj_train.bench.statistics.permutation import ALPHA, TwoSample
from p3at_mj_train.stats import percentile_interval

SAMPLES = 2000
"""Bootstrap resamples."""

PRIMARY_METRIC = "early_success_auc"
"""The primary metric, named in advance: the mean validation success over the early window
(:func:`p3at_mj_train.bench.statistics.learning_speed.early_success_auc`), the paper's central
claim being learning speed."""

VERDICTS = ("faster", "slower", "better", "worse", "equivalent", "inconclusive", "not tested")
"""What a verdict can say (:func:`judge`)."""


def score_matrix(values: ArrayLike, name: str = "scores") -> NDArray[np.float64]:
    """Scores as a finite ``(seeds, worlds)`` matrix; a 1-D input is one score per seed.

    Raises:
        ValueError: Not 1-D or 2-D, empty, or with a non-finite value.
    """
    x = np.asarray(values, dtype=np.float64)
    if x.ndim == 1:
        x = x[:, None]
    if x.ndim != 2 or x.size == 0:
        raise ValueError(f"{name}: expected a non-empty (seeds, worlds) matrix, got {x.shape}")
    if not np.isfinite(x).all():
        raise ValueError(f"{name}: every score must be finite")
    return x


def draw_counts(rng: np.random.Generator, n: int, samples: int) -> NDArray[np.float64]:
    """How often each of ``n`` items is drawn in each of ``samples`` resamples of size ``n``."""
    if n == 1:
        return np.ones((samples, 1))
    return rng.multinomial(n, np.full(n, 1.0 / n), size=samples).astype(np.float64)


def crossed_means(
    x: NDArray[np.float64], seed_counts: NDArray[np.float64], world_counts: NDArray[np.float64]
) -> NDArray[np.float64]:
    """The mean over drawn (seed, world) cells of ``x`` for every resample."""
    s, w = x.shape
    means: NDArray[np.float64] = np.einsum("bs,sw,bw->b", seed_counts, x, world_counts) / (s * w)
    return means


def bootstrap_p_value(stats: NDArray[np.float64]) -> float:
    """Two-sided p-value of "no difference" from bootstrap differences.

    The smallest level at which the percentile interval excludes zero,
    ``2 min(P(d* <= 0), P(d* >= 0))`` capped at 1, with each tail counted as ``(k + 1) / (n + 1)``
    so that a finite number of resamples never claims p = 0 (which Holm could not adjust).
    """
    n = len(stats)
    low = (float(np.sum(stats <= 0.0)) + 1.0) / (n + 1.0)
    high = (float(np.sum(stats >= 0.0)) + 1.0) / (n + 1.0)
    return min(1.0, 2.0 * min(low, high))


@dataclass(frozen=True)
class Interval:
    """A point estimate with its bootstrap interval."""

    point: float
    low: float
    high: float

    def contains(self, value: float) -> bool:
        """Whether ``value`` lies in ``[low, high]``."""
        return self.low <= value <= self.high


def mean_ci(
    values: ArrayLike,
    rng: np.random.Generator,
    samples: int = SAMPLES,
    confidence: float = 1.0 - ALPHA,
) -> Interval:
    """The mean over seeds and worlds with its two-level (crossed) bootstrap interval.

    Args:
        values: ``(seeds, worlds)`` scores (1-D: one per seed).
        rng: Source of the resampling.
        samples: Bootstrap resamples.
        confidence: Coverage of the interval.
    """
    x = score_matrix(values)
    s, w = x.shape
    stats = crossed_means(x, draw_counts(rng, s, samples), draw_counts(rng, w, samples))
    return Interval(float(x.mean()), *percentile_interval(stats, confidence))


@dataclass(frozen=True)
class Difference:
    """A (paired over worlds) difference of means, A minus B, or relative to B.

    Attributes:
        point: The difference of the means (relative: divided by ``|mean B|``).
        low: Lower end of the interval.
        high: Upper end of the interval.
        p_value: Two-sided bootstrap p-value of "no difference".
        relative: Whether the difference is relative to B.
        per_world: Per-world differences of the seed means (absolute).
    """

    point: float
    low: float
    high: float
    p_value: float
    relative: bool
    per_world: list[float]

    @property
    def interval(self) -> Interval:
        """The point and interval alone."""
        return Interval(self.point, self.low, self.high)


def _check_pair(a: ArrayLike, b: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    xa, xb = score_matrix(a, "a"), score_matrix(b, "b")
    if xa.shape[1] != xb.shape[1]:
        raise ValueError(
            f"a and b must cover the same worlds: {xa.shape[1]} and {xb.shape[1]} columns"
        )
    return xa, xb


def difference(
    a: ArrayLike,
    b: ArrayLike,
    rng: np.random.Generator,
    relative: bool = False,
    samples: int = SAMPLES,
    confidence: float = 1.0 - ALPHA,
) -> Difference:
    """The difference of method A's mean and method B's, paired over the worlds.

    Args:
        a: ``(seeds_a, worlds)`` scores of A (1-D: one per seed).
        b: ``(seeds_b, worlds)`` scores of B, the same worlds in the same order.
        rng: Source of the resampling.
        relative: Divide by ``|mean B|`` (the paper's -36.87% loss is such a change).
        samples: Bootstrap resamples.
        confidence: Coverage of the interval.

    Returns:
        The difference; for a relative one whose baseline mean is 0, NaN throughout.
    """
    xa, xb = _check_pair(a, b)
    worlds = draw_counts(rng, xa.shape[1], samples)
    ma = crossed_means(xa, draw_counts(rng, xa.shape[0], samples), worlds)
    mb = crossed_means(xb, draw_counts(rng, xb.shape[0], samples), worlds)
    per_world = (xa.mean(axis=0) - xb.mean(axis=0)).tolist()
    point_b = float(xb.mean())
    if relative:
        if point_b == 0.0:
            return Difference(math.nan, math.nan, math.nan, math.nan, True, per_world)
        with np.errstate(divide="ignore", invalid="ignore"):
            stats = (ma - mb) / np.abs(mb)
        stats = stats[np.isfinite(stats)]
        point = (float(xa.mean()) - point_b) / abs(point_b)
    else:
        stats = ma - mb
        point = float(xa.mean()) - point_b
    p = bootstrap_p_value(stats)
    return Difference(point, *percentile_interval(stats, confidence), p, relative, per_world)


def probability_of_improvement(
    a: ArrayLike,
    b: ArrayLike,
    rng: np.random.Generator,
    samples: int = SAMPLES,
    confidence: float = 1.0 - ALPHA,
) -> Interval:
    """P(A > B): on each world the chance a run of A beats a run of B, averaged over worlds.

    Ties count one half, so two methods that do the same have 0.5 (Agarwal et al. 2021).

    Args:
        a: ``(seeds_a, worlds)`` scores of A.
        b: ``(seeds_b, worlds)`` scores of B on the same worlds.
        rng: Source of the resampling.
        samples: Bootstrap resamples.
        confidence: Coverage of the interval.
    """
    xa, xb = _check_pair(a, b)
    (sa, w), sb = xa.shape, xb.shape[0]
    wins = (xa.T[:, :, None] > xb.T[:, None, :]) + 0.5 * (xa.T[:, :, None] == xb.T[:, None, :])
    point = float(wins.mean())
    ca, cb = draw_counts(rng, sa, samples), draw_counts(rng, sb, samples)
    cw = draw_counts(rng, w, samples)
    left = np.einsum("ba,wac->bwc", ca, wins)  # (samples, worlds, seeds of B)
    per_world = np.einsum("bwc,bc->bw", left, cb) / (sa * sb)
    stats = (per_world * cw).sum(axis=1) / w
    return Interval(point, *percentile_interval(stats, confidence))


def performance_profile(
    values: ArrayLike,
    taus: ArrayLike,
    rng: np.random.Generator,
    samples: int = SAMPLES,
    confidence: float = 1.0 - ALPHA,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """The fraction of (seed, world) scores above each threshold, with bootstrap bands.

    Args:
        values: ``(seeds, worlds)`` scores (for instance each episode's SPL).
        taus: Thresholds.
        rng: Source of the resampling.
        samples: Bootstrap resamples (one draw of seeds and worlds serves every threshold).
        confidence: Coverage of the band.

    Returns:
        ``(fraction, low, high)``, each as long as ``taus``.
    """
    x = score_matrix(values)
    t = np.asarray(taus, dtype=np.float64).ravel()
    cs, cw = draw_counts(rng, x.shape[0], samples), draw_counts(rng, x.shape[1], samples)
    frac, lo, hi = np.empty(len(t)), np.empty(len(t)), np.empty(len(t))
    for i, tau in enumerate(t):
        above = (x > tau).astype(np.float64)
        frac[i] = above.mean()
        lo[i], hi[i] = percentile_interval(crossed_means(above, cs, cw), confidence)
    return frac, lo, hi


def holm(p_values: Mapping[str, float]) -> dict[str, float]:
    """Holm's step-down adjusted p-values (Holm 1979).

    The ``k``-th smallest of ``m`` p-values is multiplied by ``m - k + 1``; adjusted values are
    made non-decreasing in that order and capped at 1. A hypothesis is rejected at level alpha
    when its adjusted p-value is below alpha, which is Holm's procedure.

    Args:
        p_values: Name -> unadjusted p-value (NaN stays NaN and does not count in ``m``).

    Returns:
        Name -> adjusted p-value.
    """
    finite = sorted((p, name) for name, p in p_values.items() if not math.isnan(p))
    m = len(finite)
    out = {name: math.nan for name in p_values}
    running = 0.0
    for k, (p, name) in enumerate(finite):
        running = max(running, min(1.0, (m - k) * p))
        out[name] = running
    return out


@dataclass(frozen=True)
class Claim:
    """A claim of the paper, tested as a difference of a metric between two methods.

    Attributes:
        name: Short name (``early_success_auc``, ``avg_loss``, ...).
        text: What the paper says, in words.
        paper_effect: The paper's effect on the scale of the difference (relative: -0.3687 for a
            36.87% lower loss), or None where it states none.
        direction: +1 when the paper says A is higher, -1 lower.
        relative: Whether the difference is relative to B.
        margin: The smallest effect of interest, on the difference's scale: within ``+-margin``
            the two methods count as equivalent (TOST).
        better: The verdict when A differs in the paper's direction (``faster``, ``better``).
        worse: The verdict when A differs against it (``slower``, ``worse``).
    """

    name: str
    text: str
    paper_effect: float | None
    direction: int
    relative: bool = False
    margin: float | None = None
    better: str = "better"
    worse: str = "worse"


@dataclass(frozen=True)
class Verdict:
    """A claim's verdict: its test, the family's adjusted p-value, and the words.

    ``verdict`` is one of :data:`VERDICTS`; ``equivalent`` is within ``+-test.margin``.
    """

    name: str
    text: str
    primary: bool
    family: str
    test: TwoSample
    p_adjusted: float
    verdict: str
    paper_effect: float | None
    paper_inside: bool | None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form: the test's fields beside the verdict's own."""
        own = {k: v for k, v in asdict(self).items() if k != "test"}
        return {**self.test.to_dict(), **own}


def judge(claim: Claim, test: TwoSample | None, p_adjusted: float, alpha: float = ALPHA) -> str:
    """A claim's verdict from its test and its family-adjusted p-value.

    Significant (adjusted p below ``alpha``): ``claim.better`` when the difference lies in the
    paper's direction, else ``claim.worse``. Otherwise ``equivalent`` when TOST puts it within
    ``+-margin`` at ``alpha``, else ``inconclusive``: a test that did not reject is never read as
    "no difference". No test: ``not tested``.
    """
    if test is None or math.isnan(test.point) or math.isnan(p_adjusted):
        return "not tested"
    if p_adjusted < alpha:
        return claim.better if math.copysign(1, test.point) == claim.direction else claim.worse
    if not math.isnan(test.tost_p) and test.tost_p < alpha:
        return "equivalent"
    return "inconclusive"


def verdict_of(
    claim: Claim, test: TwoSample | None, p_adjusted: float, primary: bool, family: str
) -> Verdict:
    """The :class:`Verdict` of a claim (``test`` None: not tested, NaN throughout)."""
    t = test or UNTESTED
    inside = None
    if claim.paper_effect is not None and not math.isnan(t.low):
        inside = bool(t.low <= claim.paper_effect <= t.high)
    p_adj = p_adjusted if test is not None else math.nan
    verdict = judge(claim, test, p_adjusted)
    return Verdict(
        claim.name, claim.text, primary, family, t, p_adj, verdict, claim.paper_effect, inside
    )


UNTESTED = TwoSample(*(math.nan,) * 5, 0, False, math.nan, None, *(math.nan,) * 3, False, 0, 0, 0)
"""The test of a claim without data."""


def shown(value: float, relative: bool) -> str:
    """A difference as the report prints it: percent when relative, 3 digits otherwise."""
    if math.isnan(value):
        return "n/a"
    return f"{100 * value:+.1f}%" if relative else f"{value:+.3g}"


def verdict_words(v: Verdict) -> str:
    """The verdict as the report reads it (``equivalent within +-X``)."""
    margin = v.test.margin
    if v.verdict == "equivalent" and margin is not None:
        return f"equivalent within ±{shown(margin, v.test.relative).lstrip('+')}"
    return v.verdict


def p_text(p: float) -> str:
    """A p-value to four decimals, or in exponent form below 0.0001 (``n/a`` for NaN)."""
    if math.isnan(p):
        return "n/a"
    return f"{p:.4f}" if p >= 1e-4 else f"{p:.1e}"


def p_shown(p: float, mc_se: float, exact: bool) -> str:
    """A p-value with its Monte Carlo standard error (none when every split was enumerated)."""
    if math.isnan(p) or exact:
        return p_text(p)
    return f"{p_text(p)} ± {mc_se:.4f}"


def verdict_table(rows: Sequence[Verdict]) -> str:
    """A markdown table of verdicts: difference and interval, p-values, TOST, Welch, verdict."""
    head = (
        "| claim | A - B [95% interval] | p (permutation) | p (Holm) | TOST p | Welch p "
        "| verdict | paper's effect inside? |"
    )
    lines = [head, "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        t, rel = r.test, r.test.relative
        paper = "no effect stated" if r.paper_effect is None else shown(r.paper_effect, rel)
        inside = "-" if r.paper_inside is None else ("yes" if r.paper_inside else "no")
        name = f"**{r.name}** (primary)" if r.primary else r.name
        lines.append(
            f"| {name} | {shown(t.point, rel)} [{shown(t.low, rel)}, {shown(t.high, rel)}] | "
            f"{p_shown(t.p_value, t.p_mc_se, t.exact)} | {p_text(r.p_adjusted)} | "
            f"{p_text(t.tost_p)} | {p_text(t.welch_p)} | {verdict_words(r)} | {inside} ({paper}) |"
        )
    return "\n".join(lines)
