"""Training curves across seeds: smoothing, the episode a curve is stable from, bands.

Curves (loss, reward per episode) are compared with:

* :func:`moving_average`: the trailing mean over a window of episodes;
* :func:`stable_episode`: the first episode after which the smoothed curve stays within a band
  around its final value (the rule the paper's "tends to be stable at about 270 / 200" is read
  with, see :func:`stable_episode`);
* :func:`curve_band`: the mean over seeds with a pointwise bootstrap confidence band.

All randomness comes from a :class:`numpy.random.Generator` passed in, so results are
reproducible.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike, NDArray

STABLE_WINDOW = 20
"""Episodes in the moving average of :func:`stable_episode`."""

STABLE_BAND = 0.1
"""Half-width of the stability band as a fraction of the smoothed curve's range."""


def moving_average(values: ArrayLike, window: int) -> NDArray[np.float64]:
    """Trailing moving average; the first ``window - 1`` points average what is there so far.

    Non-finite values (e.g. the loss before learning starts) are skipped: each point is the mean
    of the finite values among the last ``window``; NaN where there are none.

    Args:
        values: The curve.
        window: Points per average (>= 1).

    Returns:
        An array as long as ``values``.
    """
    if window < 1:
        raise ValueError(f"window must be >= 1, got {window}")
    x = np.asarray(values, dtype=np.float64).ravel()
    ok = np.isfinite(x)
    csum = np.concatenate([[0.0], np.cumsum(np.where(ok, x, 0.0))])
    ccount = np.concatenate([[0], np.cumsum(ok)])
    idx = np.arange(1, len(x) + 1)
    start = np.maximum(idx - window, 0)
    total = csum[idx] - csum[start]
    count = ccount[idx] - ccount[start]
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def stable_episode(
    values: ArrayLike,
    window: int = STABLE_WINDOW,
    band: float = STABLE_BAND,
    min_stable: int | None = None,
) -> int | None:
    """The episode from which a curve is stable.

    The rule: smooth the curve with a trailing moving average of ``window`` episodes; take the
    final smoothed value as the level it settles at; the stable episode is the first episode
    ``i`` such that the smoothed curve stays within ``band`` times the smoothed curve's range
    (max - min) of that final level at every episode from ``i`` to the end. A curve that has
    stayed there for fewer than ``min_stable`` episodes (default ``window``) is still moving:
    not stable.

    Args:
        values: One value per episode (non-finite values are skipped by the smoothing).
        window: Episodes in the moving average.
        band: Half-width of the band as a fraction of the smoothed range, in (0, 1].
        min_stable: Episodes the curve must have stayed in the band (default ``window``).

    Returns:
        The 0-based episode index; None when the curve is not stable, has fewer than
        ``2 * window`` episodes (too short to call anything stable) or no finite value.
    """
    if not 0.0 < band <= 1.0:
        raise ValueError(f"band must lie in (0, 1], got {band}")
    x = np.asarray(values, dtype=np.float64).ravel()
    if len(x) < 2 * window:
        return None
    smooth = moving_average(x, window)
    finite = np.isfinite(smooth)
    if not finite.any():
        return None
    final = smooth[finite][-1]
    spread = float(np.nanmax(smooth) - np.nanmin(smooth))
    tol = band * spread
    outside = finite & (np.abs(smooth - final) > tol + 1e-12 * max(abs(final), 1.0))
    outside |= ~finite  # no information yet: not stable
    bad = np.flatnonzero(outside)
    at = 0 if not len(bad) else int(bad[-1] + 1)
    return at if len(x) - at >= (window if min_stable is None else min_stable) else None


def curve_band(
    curves: Sequence[ArrayLike],
    rng: np.random.Generator,
    samples: int = 1000,
    confidence: float = 0.95,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Mean over seeds of several curves, with a pointwise bootstrap confidence band.

    The curves are cut to the length of the shortest one (runs of the same number of steps finish
    different numbers of episodes).

    Args:
        curves: One curve per seed.
        rng: Source of the resampling.
        samples: Bootstrap resamples of the seeds.
        confidence: Coverage of the band.

    Returns:
        ``(mean, low, high)``, each as long as the shortest curve (empty without curves); with one
        curve, low and high equal the mean.
    """
    arrays = [np.asarray(c, dtype=np.float64).ravel() for c in curves]
    if not arrays:
        empty = np.zeros(0)
        return empty, empty, empty
    length = min(len(a) for a in arrays)
    stack = np.stack([a[:length] for a in arrays])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # all-NaN columns (loss before learning)
        mean = np.nanmean(stack, axis=0)
        if len(arrays) < 2:
            return mean, mean.copy(), mean.copy()
        pick = rng.integers(0, len(arrays), size=(samples, len(arrays)))
        means = np.nanmean(stack[pick], axis=1)
        alpha = 100.0 * (1.0 - confidence) / 2.0
        lo, hi = np.nanpercentile(means, [alpha, 100.0 - alpha], axis=0)
    return mean, lo, hi


__all__ = ["STABLE_BAND", "STABLE_WINDOW", "curve_band", "moving_average", "stable_episode"]
