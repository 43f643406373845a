"""The power of the benchmark's primary metric: the paper's effect in its units, and seeds.

The primary metric of learning speed is the early area, the mean validation success over the
early window ``[0, until]`` (:func:`p3at_mj_train.bench.statistics.learning_speed.early_area`). The
paper's claim is about time: the improved DQN's loss is stable after about 200 episodes, the
classic one's after about 270 (:data:`p3at_mj_train.bench.report.scores.PAPER`), i.e. the same
curve run :data:`PAPER_SPEEDUP` times faster. :func:`compression_effect` turns such a speed-up into
the metric's units: the early area of the mean baseline curve compressed in time by the factor,
minus that of the curve itself. With the metric's per-seed standard deviation,
:func:`power` gives the power of a two-sided two-sample test at level ``alpha`` with ``n`` seeds per
method (Student's t, noncentral; the exact permutation test of the seed labels has about the same
power at these sizes), :func:`minimum_detectable_effect` the effect found with 80% power, and
:func:`power_table` both for a range of seed counts. ``benchmarks/power.py`` prints the table from a
benchmark's results; ``docs/benchmark.md`` holds the one the default seed count was chosen from.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import optimize, stats

from p3at_mj_train.bench.report.scores import PAPER
from p3at_mj_train.bench.statistics.learning_speed import ValidationCurve, early_area

PAPER_SPEEDUP = PAPER["loss_stable"]["classic"] / PAPER["loss_stable"]["improved"]
"""The paper's speed-up: 270 episodes to a stable loss for classic DQN, 200 for the improved one."""

TARGET_POWER = 0.8
"""The power a seed count must reach against an effect to be said to see it."""

ALPHA = 0.05
"""The level of the primary test (two-sided)."""

_NONCENTRALITY_CAP = 12.0
"""Above this noncentrality the power is 1 to within 1e-9 for every seed count of the table (and
scipy's noncentral t loses precision there)."""


def mean_curve(curves: Sequence[ValidationCurve], grid: Sequence[float]) -> ValidationCurve:
    """The mean success over seeds on a grid of steps (each curve held at its ends).

    Args:
        curves: One validation curve per seed.
        grid: Increasing steps.

    Returns:
        A curve on ``grid`` (its SPL and wall-clock columns are the means likewise).
    """
    g = np.asarray(grid, dtype=np.float64)
    if not curves:
        raise ValueError("mean_curve: no curves")

    def mean(attr: str) -> NDArray[np.float64]:
        values = np.asarray([np.interp(g, c.steps, getattr(c, attr)) for c in curves])
        out: NDArray[np.float64] = values.mean(axis=0)
        return out

    return ValidationCurve(steps=g, success=mean("success"), spl=mean("spl"), wall_s=mean("wall_s"))


def compressed(curve: ValidationCurve, factor: float) -> ValidationCurve:
    """The curve a method ``factor`` times faster would draw.

    Success (and SPL) at step ``s`` is the curve's at ``factor * s``, held at its last value
    beyond its end.
    """
    if factor <= 0:
        raise ValueError(f"compressed: factor must be > 0, got {factor}")
    success = np.interp(curve.steps * factor, curve.steps, curve.success)
    spl = np.interp(curve.steps * factor, curve.steps, curve.spl)
    return ValidationCurve(steps=curve.steps, success=success, spl=spl, wall_s=curve.wall_s)


def compression_effect(curves: Sequence[ValidationCurve], until: int, factor: float) -> float:
    """The early area gained by running the mean curve ``factor`` times faster.

    Args:
        curves: The baseline's validation curves, one per seed; they should reach
            ``factor * until`` steps (beyond their last validation they are held).
        until: The early window's end.
        factor: The speed-up (1: none; :data:`PAPER_SPEEDUP`: the paper's).

    Returns:
        ``early_area(compressed mean) - early_area(mean)``.
    """
    # The mean of the linearly interpolated curves is piecewise linear, with corners at the
    # validation steps; its compression has them at those steps over the factor: with both in
    # the grid, both curves are exact between its points.
    points = {0.0, float(until), float(until) * factor}
    points |= {float(s) for c in curves for s in c.steps}
    grid = sorted(points | {p / factor for p in points})
    mean = mean_curve(curves, grid)
    return early_area(compressed(mean, factor), until) - early_area(mean, until)


def power(effect: float, sd: float, n: int, alpha: float = ALPHA) -> float:
    """Power of the two-sided two-sample t-test with ``n`` seeds per method.

    Args:
        effect: The true difference of the means.
        sd: The per-seed standard deviation (equal in both methods).
        n: Seeds per method (at least 2).
        alpha: The level.

    Returns:
        The probability of a significant difference.
    """
    if n < 2 or sd <= 0:
        raise ValueError(f"power: needs n >= 2 and sd > 0, got n={n}, sd={sd}")
    df = 2 * n - 2
    nc = abs(effect) / (sd * math.sqrt(2.0 / n))
    if nc > _NONCENTRALITY_CAP:
        return 1.0
    crit = float(stats.t.ppf(1.0 - alpha / 2.0, df))
    # P(T > crit) + P(T < -crit); the lower tail as the upper one of -T (scipy's noncentral t
    # cdf returns NaN for some large noncentralities, its survival function does not)
    return float(stats.nct.sf(crit, df, nc) + stats.nct.sf(crit, df, -nc))


def minimum_detectable_effect(
    sd: float, n: int, target: float = TARGET_POWER, alpha: float = ALPHA
) -> float:
    """The smallest difference the test finds with power ``target`` (``n`` seeds per method)."""
    hi = sd * _NONCENTRALITY_CAP * math.sqrt(2.0 / n)
    return float(optimize.brentq(lambda d: power(d, sd, n, alpha) - target, 0.0, hi, xtol=1e-9))


@dataclass(frozen=True)
class PowerRow:
    """One seed count of the power table.

    Attributes:
        seeds: Seeds per method.
        mde: The minimum detectable effect at :data:`TARGET_POWER`.
        power: Power against each named effect, in the table's order.
    """

    seeds: int
    mde: float
    power: tuple[float, ...]


def power_table(sd: float, effects: Sequence[float], seeds: Sequence[int]) -> list[PowerRow]:
    """The minimum detectable effect and the power against each effect, per seed count."""
    return [
        PowerRow(n, minimum_detectable_effect(sd, n), tuple(power(e, sd, n) for e in effects))
        for n in seeds
    ]


def seeds_for(effect: float, sd: float, target: float = TARGET_POWER, most: int = 100) -> int:
    """The fewest seeds per method that reach ``target`` power against ``effect`` (up to ``most``).

    Raises:
        ValueError: When even ``most`` seeds fall short.
    """
    for n in range(2, most + 1):
        if power(effect, sd, n) >= target:
            return n
    raise ValueError(f"seeds_for: {most} seeds per method do not reach power {target}")


def pooled_sd(groups: Sequence[Sequence[float]]) -> float:
    """The pooled standard deviation of several groups (each with its own mean)."""
    finite = [np.asarray([v for v in g if math.isfinite(v)], dtype=np.float64) for g in groups]
    finite = [g for g in finite if len(g) >= 2]
    if not finite:
        raise ValueError("pooled_sd: needs a group of two values or more")
    ss = sum(float(np.sum((g - g.mean()) ** 2)) for g in finite)
    return math.sqrt(ss / sum(len(g) - 1 for g in finite))


__all__ = [
    "ALPHA",
    "PAPER_SPEEDUP",
    "TARGET_POWER",
    "PowerRow",
    "compressed",
    "compression_effect",
    "mean_curve",
    "minimum_detectable_effect",
    "pooled_sd",
    "power",
    "power_table",
    "seeds_for",
]
