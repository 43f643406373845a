"""Learning speed from validation curves: steps and seconds to a success level, and the area.

A run validates its greedy policy every ``val_every`` steps on a fixed set of worlds
(``validation.csv``: step, success rate, SPL, wall-clock seconds). Read on its own, such a curve is
noisy: with 50 worlds a success rate has a standard error of up to 7 points, so "the first
validation at or above 80%" is fooled by one lucky round, and "stable from" rules on training
episodes are fooled by late dips. Two measures that behave:

- **Steps to a level** (:func:`steps_to`): the first step at which the *isotonic* (monotone
  non-decreasing, least-squares) fit of the success curve reaches the level, interpolated linearly
  between validations. The fit at validation ``i`` is ``max_{j <= i} min_{k >= i} mean(y[j..k])``:
  it reaches the level once, from some earlier validation on, every stretch running forward
  averages at least the level. One lucky round is pooled with its neighbours; a curve that gets
  there and collapses for good never reaches it. ``inf`` when the fit never reaches it (the run
  is censored at its budget). The same crossing read on the wall-clock column gives seconds.
- **Area under the curve** (:func:`area_under_curve`): the trapezoidal mean of the raw success
  curve over the steps validated, in [0, 1]: the average success over training, noise averaging
  out. A run validates its untrained policy at step 0 and its final one at ``total_steps``, so
  every run of a benchmark covers the same range. Over the whole run it mostly measures the
  plateau a run reaches early.
- **Early area** (:func:`early_area`, :func:`early_success_auc`): the same mean over an early
  window ``[0, until]`` where learning happens, read from the run's dense early validations
  (``validation-early.csv``) when it has them: the primary metric of the benchmark
  (:data:`p3at_mj_train.bench.statistics.inference.PRIMARY_METRIC`).

Across seeds, :func:`summarize_speed` gives the median steps (and seconds) to 80% and 90% with a
bootstrap interval over seeds (a median handles censored runs: a seed that never got there is
``inf``), the fraction of seeds that got there, and the mean AUC with its interval.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj_train.run_files import EARLY_VALIDATION_FILE

LEVELS: tuple[float, ...] = (0.8, 0.9)
"""Validation success levels that steps (and seconds) are counted to."""

EARLY_FILE = EARLY_VALIDATION_FILE
"""A run's dense validations over its early window (the columns of ``validation.csv``)."""

EARLY_UNTIL = 30_000
"""The early window's end, in steps, for a run without :data:`EARLY_FILE` (or whose
configuration names no ``val_early_until``)."""


@dataclass(frozen=True)
class ValidationCurve:
    """One run's validation curve.

    Attributes:
        steps: Environment steps at each validation, increasing.
        success: Success rate at each validation, in [0, 1].
        spl: SPL at each validation.
        wall_s: Wall-clock seconds of training at each validation.
    """

    steps: NDArray[np.float64]
    success: NDArray[np.float64]
    spl: NDArray[np.float64]
    wall_s: NDArray[np.float64]


def read_validation(path: str | Path) -> ValidationCurve:
    """Read a run's ``validation.csv``.

    Raises:
        FileFormatError: Missing file, a missing column, no rows, a value that is not a number, or
            steps that do not increase.
    """
    p = Path(path)
    try:
        with p.open(newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
    except OSError as exc:
        raise FileFormatError(p, "<file>", None, f"cannot read: {exc}") from None
    if not rows:
        raise FileFormatError(p, "<rows>", None, "no validation rows")
    columns = {"steps": "step", "success": "success_rate", "spl": "spl", "wall_s": "wall_s"}
    values: dict[str, list[float]] = {k: [] for k in columns}
    for i, row in enumerate(rows):
        for key, column in columns.items():
            try:
                values[key].append(float(row[column]))
            except (KeyError, TypeError, ValueError):
                raise FileFormatError(
                    p, f"row {i + 1}.{column}", row.get(column), "expected a number"
                ) from None
    arrays = {k: np.asarray(v) for k, v in values.items()}
    if np.any(np.diff(arrays["steps"]) <= 0):
        raise FileFormatError(p, "step", values["steps"], "steps must increase")
    return ValidationCurve(**arrays)


def isotonic(values: ArrayLike) -> NDArray[np.float64]:
    """The least-squares non-decreasing fit of a sequence (pool adjacent violators)."""
    y = np.asarray(values, dtype=np.float64).ravel()
    blocks: list[list[float]] = []  # [mean, count]
    for v in y:
        blocks.append([float(v), 1.0])
        while len(blocks) > 1 and blocks[-2][0] > blocks[-1][0]:
            m2, n2 = blocks.pop()
            m1, n1 = blocks[-1]
            blocks[-1] = [(m1 * n1 + m2 * n2) / (n1 + n2), n1 + n2]
    return np.concatenate([np.full(int(n), m) for m, n in blocks]) if blocks else y


def crossing(x: ArrayLike, fit: ArrayLike, level: float) -> float:
    """Where a non-decreasing ``fit`` over ``x`` first reaches ``level``, linearly interpolated.

    Returns:
        The ``x`` of the crossing (the first ``x`` when the fit starts at or above the level);
        ``inf`` when it never reaches it.
    """
    xs, f = np.asarray(x, dtype=np.float64), np.asarray(fit, dtype=np.float64)
    above = np.flatnonzero(f >= level - 1e-12)
    if not len(above):
        return math.inf
    i = int(above[0])
    if i == 0 or f[i] == f[i - 1]:
        return float(xs[i])
    frac = (level - f[i - 1]) / (f[i] - f[i - 1])
    return float(xs[i - 1] + frac * (xs[i] - xs[i - 1]))


def steps_to(curve: ValidationCurve, level: float) -> tuple[float, float]:
    """Steps and wall-clock seconds until the isotonic fit of the success reaches ``level``.

    Returns:
        ``(steps, seconds)``; both ``inf`` when the level is never reached.
    """
    fit = isotonic(curve.success)
    steps = crossing(curve.steps, fit, level)
    if math.isinf(steps):
        return math.inf, math.inf
    return steps, float(np.interp(steps, curve.steps, curve.wall_s))


def area_under_curve(steps: ArrayLike, values: ArrayLike) -> float:
    """The trapezoidal mean of a curve over the steps it covers (NaN for fewer than 2 points)."""
    x, y = np.asarray(steps, dtype=np.float64), np.asarray(values, dtype=np.float64)
    if len(x) < 2 or x[-1] <= x[0]:
        return math.nan
    return float(np.sum((y[1:] + y[:-1]) * np.diff(x)) / 2.0 / (x[-1] - x[0]))


def early_area(curve: ValidationCurve, until: int) -> float:
    """The mean validation success over the early window of steps ``[0, until]``.

    The area under the success curve over ``[0, until]`` by the trapezoid rule on the validation
    points, divided by ``until``: a value in [0, 1], the average success over the window, which a
    run that learns sooner makes larger. The value at step 0 is the curve's first validation (a
    run validates its untrained policy at step 0; a curve whose first validation comes later is
    held at that first value back to step 0). A curve that ends before ``until`` is held at its
    last value to ``until``; one that runs past it is cut there, linearly interpolated between
    the two validations around ``until``.

    Args:
        curve: One run's validation curve (``validation-early.csv`` or ``validation.csv``).
        until: The window's end in environment steps, positive.

    Raises:
        InputError: ``until`` is not positive.
    """
    if until <= 0:
        raise InputError(f"early_area: until = {until!r}: must be a positive number of steps")
    x = np.asarray(curve.steps, dtype=np.float64)
    y = np.asarray(curve.success, dtype=np.float64)
    inside = (x > 0) & (x < until)
    grid = np.concatenate([[0.0], x[inside], [float(until)]])
    values = np.interp(grid, x, y)  # holds the first value before x[0], the last after x[-1]
    return float(np.sum((values[1:] + values[:-1]) * np.diff(grid)) / 2.0 / until)


def early_success_auc(run: Path, config: dict[str, Any] | None) -> float:
    """A run's primary metric: :func:`early_area` of its validation success.

    Read from ``run/validation-early.csv`` over ``[0, val_early_until]`` (the run's configuration)
    when the run wrote one, else from ``run/validation.csv`` over ``[0, EARLY_UNTIL]``.

    Returns:
        The mean success over the window; NaN for a run that wrote neither file.

    Raises:
        FileFormatError: A validation file that cannot be read (:func:`read_validation`).
    """
    early = run / EARLY_FILE
    until = int((config or {}).get("val_early_until") or EARLY_UNTIL)
    if early.is_file():
        return early_area(read_validation(early), until)
    if (run / "validation.csv").is_file():
        return early_area(read_validation(run / "validation.csv"), EARLY_UNTIL)
    return math.nan


def median_ci(
    values: ArrayLike, rng: np.random.Generator, samples: int = 2000, confidence: float = 0.95
) -> tuple[float, float, float]:
    """Median over seeds with a percentile-bootstrap interval; ``inf`` values allowed (censored).

    Returns:
        ``(median, low, high)``; a bound is ``inf`` when the resampled medians reach ``inf``.
    """
    x = np.asarray(values, dtype=np.float64).ravel()
    x = x[~np.isnan(x)]
    if not len(x):
        return math.nan, math.nan, math.nan
    stats = np.median(x[rng.integers(0, len(x), (samples, len(x)))], axis=1)
    alpha = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(stats, [alpha, 1.0 - alpha], method="inverted_cdf")
    return float(np.median(x)), float(lo), float(hi)


def summarize_speed(
    curves: Sequence[ValidationCurve],
    rng: np.random.Generator,
    levels: Sequence[float] = LEVELS,
    samples: int = 2000,
) -> dict[str, Any]:
    """Learning speed of one method over its seeds.

    Args:
        curves: One validation curve per seed.
        rng: Source of the resampling.
        levels: Success levels to count steps to.
        samples: Bootstrap resamples.

    Returns:
        ``{"auc": {"per_seed", "mean", "ci95"}, "spl_auc": {...}, "to_80": {"steps": {"per_seed",
        "median", "ci95"}, "seconds": {...}, "reached": fraction of seeds}, "to_90": ...}``.
    """
    from p3at_mj_train.bench.statistics.inference import mean_ci

    out: dict[str, Any] = {}
    for key, attr in (("auc", "success"), ("spl_auc", "spl")):
        per_seed = [area_under_curve(c.steps, getattr(c, attr)) for c in curves]
        finite = [a for a in per_seed if math.isfinite(a)]  # a run validated once has no area
        ci = mean_ci(finite, rng, samples=samples) if finite else None
        out[key] = {
            "per_seed": per_seed,
            "mean": ci.point if ci else math.nan,
            "ci95": [ci.low, ci.high] if ci else [math.nan, math.nan],
        }
    for level in levels:
        pairs = [steps_to(c, level) for c in curves]
        entry: dict[str, Any] = {"reached": float(np.mean([math.isfinite(s) for s, _ in pairs]))}
        for i, unit in enumerate(("steps", "seconds")):
            per_seed = [p[i] for p in pairs]
            med, lo, hi = median_ci(per_seed, rng, samples)
            entry[unit] = {"per_seed": per_seed, "median": med, "ci95": [lo, hi]}
        out[f"to_{round(100 * level)}"] = entry
    return out


def on_grid(
    curves: Sequence[ValidationCurve], attr: str, x: str, grid: ArrayLike
) -> list[NDArray[np.float64]]:
    """Each curve's ``attr`` (``success``, ``spl``) interpolated onto a common grid of ``x``.

    ``x`` is ``steps`` or ``wall_s``; beyond a curve's last point its last value is held (for
    wall-clock grids the runs finish at different times). The result feeds
    :func:`p3at_mj_train.bench.statistics.curves.curve_band` for plots with an interval across
    seeds.
    """
    g = np.asarray(grid, dtype=np.float64)
    return [np.interp(g, getattr(c, x), getattr(c, attr)) for c in curves]
