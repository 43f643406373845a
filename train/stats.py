"""Scores over runs: the interquartile mean and its percentile-bootstrap interval.

Following Agarwal et al. 2021, "Deep Reinforcement Learning at the Edge of the Statistical
Precipice" (NeurIPS), a method's score over seeds is summarised by its interquartile mean (IQM: the
mean of the middle 50% of the runs) with a percentile-bootstrap confidence interval over runs,
rather than by a mean alone. Evaluation's intervals (:mod:`p3at_mj_train.evaluate`) and the
benchmark's statistics (:mod:`p3at_mj_train.bench.statistics`) use them.

All randomness comes from a :class:`numpy.random.Generator` passed in, so results are
reproducible.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def _finite(values: ArrayLike) -> NDArray[np.float64]:
    x = np.asarray(values, dtype=np.float64).ravel()
    return x[np.isfinite(x)]


def iqm(values: ArrayLike) -> float:
    """Interquartile mean: the mean of the values between the 25th and 75th percentiles.

    The lowest and highest quarter of the sorted values are dropped (``floor(n / 4)`` from each
    end, as :func:`scipy.stats.trim_mean` with ``proportiontocut=0.25`` does), and the rest are
    averaged. Non-finite values are ignored.

    Args:
        values: The sample (e.g. one score per seed).

    Returns:
        The IQM; NaN for an empty sample.
    """
    x = np.sort(_finite(values))
    n = len(x)
    if n == 0:
        return float("nan")
    cut = n // 4
    return float(x[cut : n - cut].mean())


def _iqm_rows(samples: NDArray[np.float64]) -> NDArray[np.float64]:
    """IQM of every row of a 2-D array (vectorised, for the bootstrap)."""
    n = samples.shape[-1]
    cut = n // 4
    iqms: NDArray[np.float64] = np.sort(samples, axis=-1)[..., cut : n - cut].mean(axis=-1)
    return iqms


def bootstrap_ci(
    values: ArrayLike,
    rng: np.random.Generator,
    statistic: str = "iqm",
    samples: int = 2000,
    confidence: float = 0.95,
) -> tuple[float, float]:
    """Percentile bootstrap confidence interval of a statistic over runs.

    Args:
        values: The sample (one score per seed); non-finite values are ignored.
        rng: Source of the resampling.
        statistic: ``iqm`` or ``mean``.
        samples: Bootstrap resamples.
        confidence: Coverage of the interval.

    Returns:
        ``(low, high)``; both equal the statistic for fewer than two values (NaN for none).

    Raises:
        ValueError: For an unknown statistic or a confidence outside (0, 1).
    """
    if statistic not in ("iqm", "mean"):
        raise ValueError(f"statistic must be iqm or mean, got {statistic!r}")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence}")
    x = _finite(values)
    point = iqm(x) if statistic == "iqm" else (float(x.mean()) if len(x) else float("nan"))
    if len(x) < 2:
        return point, point
    resampled = x[rng.integers(0, len(x), size=(samples, len(x)))]
    stats = _iqm_rows(resampled) if statistic == "iqm" else resampled.mean(axis=1)
    return percentile_interval(stats, confidence)


def percentile_interval(stats: NDArray[np.float64], confidence: float) -> tuple[float, float]:
    """The central ``confidence`` interval of bootstrap statistics (every bootstrap here uses it).

    Raises:
        ValueError: For a confidence outside (0, 1).
    """
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must lie in (0, 1), got {confidence}")
    alpha = 100.0 * (1.0 - confidence) / 2.0
    lo, hi = np.percentile(stats, [alpha, 100.0 - alpha])
    return float(lo), float(hi)


__all__ = ["bootstrap_ci", "iqm", "percentile_interval"]
