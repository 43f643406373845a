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
- **Verdicts** (:func:`verdicts`): one claim is primary, named before the data are seen
  (:data:`PRIMARY_METRIC`) and tested at level ``alpha`` alone; the others form one family with
  Holm's step-down correction (Holm 1979, "A simple sequentially rejective multiple test
  procedure"). The p-value of a difference is read off its bootstrap distribution (the smallest
  level at which the percentile interval excludes zero), so a verdict and its interval agree.
  A claim *holds* when the difference is significant in the paper's direction, *does not hold*
  when significant the other way, and otherwise there is *no difference* at this level; a claim
  without data (no validation curves, say) is *not tested*, never silently dropped. Each verdict
  also says whether the paper's effect size lies inside our interval.

All randomness comes from a :class:`numpy.random.Generator` passed in.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from p3at_mj_train.stats import percentile_interval

SAMPLES = 2000
"""Bootstrap resamples."""

ALPHA = 0.05
"""Significance level of every verdict (the intervals are ``1 - ALPHA``)."""

PRIMARY_METRIC = "val_success_auc"
"""The primary metric, named in advance: the area under the validation-success curve over
environment steps (:mod:`p3at_mj_train.bench.statistics.learning_speed`), the paper's central
claim being learning speed. Every other claim is secondary and Holm-corrected."""

VERDICTS = ("holds", "does not hold", "no difference", "not tested")
"""What a verdict can say."""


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


NOT_TESTED = Difference(math.nan, math.nan, math.nan, math.nan, False, [])
"""The difference of a claim that has no data (e.g. no validation curves): judged "not tested"."""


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
        name: Short name (``loss``, ``reward``, ``val_success_auc``, ...).
        text: What the paper says, in words.
        paper_effect: The paper's effect on the scale of the difference (relative: -0.3687 for a
            36.87% lower loss), or None where it states none.
        direction: +1 when the paper says A is higher, -1 lower.
        relative: Whether the difference is relative to B.
    """

    name: str
    text: str
    paper_effect: float | None
    direction: int
    relative: bool = False


@dataclass(frozen=True)
class Verdict:
    """A claim's verdict with the numbers behind it."""

    name: str
    text: str
    primary: bool
    point: float
    low: float
    high: float
    p_value: float
    p_adjusted: float
    verdict: str
    paper_effect: float | None
    paper_inside: bool | None
    relative: bool

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return asdict(self)


def verdicts(
    claims: Sequence[Claim],
    differences: Mapping[str, Difference],
    primary: str = PRIMARY_METRIC,
    alpha: float = ALPHA,
) -> list[Verdict]:
    """Judge every claim: the primary one at ``alpha``, the rest Holm-corrected at ``alpha``.

    Args:
        claims: The claims, each with a difference under its name in ``differences``.
        differences: Name -> difference of A (the method the paper favours) minus B.
        primary: The name of the primary claim (not in the Holm family); may be absent.
        alpha: Significance level.

    Returns:
        One verdict per claim, in order.

    Raises:
        KeyError: A claim has no difference.
    """
    secondary = {c.name: differences[c.name].p_value for c in claims if c.name != primary}
    adjusted = holm(secondary)
    out = []
    for claim in claims:
        d = differences[claim.name]
        p_adj = d.p_value if claim.name == primary else adjusted[claim.name]
        # the direction is the side of zero the interval lies on, not the point's sign
        side = 1 if d.low > 0.0 else -1 if d.high < 0.0 else 0
        if d is NOT_TESTED:
            verdict = "not tested"
        elif math.isnan(p_adj) or p_adj >= alpha or side == 0:
            verdict = "no difference"
        elif side == claim.direction:
            verdict = "holds"
        else:
            verdict = "does not hold"
        inside = None
        if claim.paper_effect is not None and not math.isnan(d.low):
            inside = bool(d.low <= claim.paper_effect <= d.high)
        out.append(
            Verdict(
                claim.name,
                claim.text,
                claim.name == primary,
                d.point,
                d.low,
                d.high,
                d.p_value,
                p_adj,
                verdict,
                claim.paper_effect,
                inside,
                claim.relative,
            )
        )
    return out


def verdict_table(rows: Sequence[Verdict]) -> str:
    """A markdown table of verdicts: claim, difference with interval, p-values, paper inside.

    Relative differences are shown in percent, absolute ones as numbers.
    """
    head = "| claim | A - B [95% interval] | p | p (Holm) | verdict | paper's effect inside? |"
    lines = [head, "| --- | --- | --- | --- | --- | --- |"]
    for r in rows:

        def fmt(v: float, pct: bool = r.relative) -> str:
            return "n/a" if math.isnan(v) else (f"{100 * v:+.1f}%" if pct else f"{v:+.3g}")

        paper = "no effect stated" if r.paper_effect is None else fmt(r.paper_effect)
        inside = "-" if r.paper_inside is None else ("yes" if r.paper_inside else "no")
        name = f"**{r.name}** (primary)" if r.primary else r.name
        lines.append(
            f"| {name} | {fmt(r.point)} [{fmt(r.low)}, {fmt(r.high)}] | {r.p_value:.3f} | "
            f"{r.p_adjusted:.3f} | {r.verdict} | {inside} ({paper}) |"
        )
    return "\n".join(lines)
