"""Episode metrics compared over comparable episodes: SPL, the BARN score, and paired path metrics.

A method that crashes on the hard worlds and solves only the easy ones has short paths and few
turning points; averaging path length over each method's own successes compares the methods on
different worlds. Here:

- **Over all episodes**: success, SPL (Anderson et al. 2018, "On Evaluation of Embodied Navigation
  Agents"; 0 for a failure) and the **BARN score** (:func:`p3at_mj_train.barn.barn_score`) are
  defined for every episode, so they are compared as ``(seeds, worlds)`` matrices with the
  two-level bootstrap of :mod:`p3at_mj_train.bench.statistics.inference`.
- **On worlds both methods solve** (:func:`paired_on_solved`): path length, turning points and time
  to goal. A world's value for a method is the mean over its seeds that reached the goal there; a
  world counts when both methods reached it with at least one seed; the statistic is the mean of
  the per-world differences over those worlds. The bootstrap resamples each method's seeds and
  the worlds as :func:`p3at_mj_train.bench.statistics.inference.difference` does, recomputing
  which worlds are comparable in every resample.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.bench.statistics.inference import (
    ALPHA,
    SAMPLES,
    Difference,
    bootstrap_p_value,
    difference,
    draw_counts,
)
from p3at_mj_train.stats import percentile_interval

ALL_EPISODES = ("success", "spl", "barn_score")
"""Metrics defined for every episode."""

ON_SOLVED = ("path_length", "turning_points", "time_to_goal")
"""Metrics compared on the worlds both methods solve."""


def episode_value(episode: Mapping[str, Any], key: str) -> float:
    """One metric of an episode dict (``Episode.to_dict()``); NaN where it is undefined."""
    success = episode["outcome"] == "success"
    if key == "success":
        return float(success)
    if key == "collision":
        return float(episode["outcome"] == "collision")
    if key in ON_SOLVED and not success:
        return math.nan
    value = episode[key]
    return math.nan if value is None else float(value)


def runs_matrix(
    runs: Sequence[Sequence[Mapping[str, Any]]], key: str, worlds: Sequence[str]
) -> NDArray[np.float64]:
    """A ``(seeds, worlds)`` matrix of one metric: one episode per world per run.

    Args:
        runs: Per seed, its episode dicts (``metrics.json``'s ``episode_results``).
        key: The metric (:data:`ALL_EPISODES`, ``collision`` or :data:`ON_SOLVED`).
        worlds: The world ids, in column order.

    Raises:
        ValueError: A run lacks a world or has two episodes on one.
    """
    out = np.full((len(runs), len(worlds)), np.nan)
    column = {w: j for j, w in enumerate(worlds)}
    for i, episodes in enumerate(runs):
        seen = set()
        for ep in episodes:
            wid = ep["world_id"]
            if wid in seen:
                raise ValueError(f"run {i}: two episodes on world {wid}")
            seen.add(wid)
            if wid in column:
                out[i, column[wid]] = episode_value(ep, key)
        missing = [w for w in worlds if w not in seen]
        if missing:
            raise ValueError(f"run {i}: no episode on world {missing[0]}")
    return out


def paired_on_solved(
    a: NDArray[np.float64],
    b: NDArray[np.float64],
    rng: np.random.Generator,
    samples: int = SAMPLES,
    confidence: float = 1.0 - ALPHA,
) -> tuple[Difference, int]:
    """Mean per-world difference of A and B on the worlds both solve.

    Args:
        a: ``(seeds_a, worlds)`` values of A, NaN where A's seed failed.
        b: ``(seeds_b, worlds)`` values of B on the same worlds.
        rng: Source of the resampling.
        samples: Bootstrap resamples.
        confidence: Coverage of the interval.

    Returns:
        The difference (``per_world`` NaN on worlds not both solved) and the number of such
        worlds; with none, NaN throughout.
    """
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"a and b must cover the same worlds: {a.shape[1]} and {b.shape[1]}")
    ok_a, ok_b = np.isfinite(a), np.isfinite(b)
    va, vb = np.where(ok_a, a, 0.0), np.where(ok_b, b, 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_a = va.sum(0) / ok_a.sum(0)
        mean_b = vb.sum(0) / ok_b.sum(0)
    per_world = mean_a - mean_b
    both = np.isfinite(per_world)
    n = int(both.sum())
    if not n:
        return Difference(math.nan, math.nan, math.nan, math.nan, False, per_world.tolist()), 0
    point = float(per_world[both].mean())
    ca, cb = draw_counts(rng, a.shape[0], samples), draw_counts(rng, b.shape[0], samples)
    cw = draw_counts(rng, a.shape[1], samples)
    with np.errstate(invalid="ignore", divide="ignore"):
        ma = (ca @ va) / (ca @ ok_a)
        mb = (cb @ vb) / (cb @ ok_b)
    d = ma - mb
    valid = np.isfinite(d)
    weight = cw * valid
    with np.errstate(invalid="ignore", divide="ignore"):
        stats = (np.where(valid, d, 0.0) * weight).sum(1) / weight.sum(1)
    stats = stats[np.isfinite(stats)]
    low, high = percentile_interval(stats, confidence)
    return Difference(point, low, high, bootstrap_p_value(stats), False, per_world.tolist()), n


def episode_differences(
    a_runs: Sequence[Sequence[Mapping[str, Any]]],
    b_runs: Sequence[Sequence[Mapping[str, Any]]],
    rng: np.random.Generator,
    samples: int = SAMPLES,
) -> dict[str, tuple[Difference, int, NDArray[np.float64], NDArray[np.float64]]]:
    """Every metric's difference of two methods on one suite, A minus B.

    Args:
        a_runs: Per seed of A, its episode dicts on the suite.
        b_runs: The same for B, on the same worlds.
        rng: Source of the resampling.
        samples: Bootstrap resamples.

    Returns:
        Metric -> (difference, worlds compared, A's matrix, B's matrix); metrics of
        :data:`ALL_EPISODES` over every world, those of :data:`ON_SOLVED` over the worlds both
        solve.
    """
    worlds = [ep["world_id"] for ep in a_runs[0]]
    out = {}
    for key in (*ALL_EPISODES, *ON_SOLVED):
        xa = runs_matrix(a_runs, key, worlds)
        xb = runs_matrix(b_runs, key, worlds)
        if key in ALL_EPISODES:
            d, n = difference(xa, xb, rng, samples=samples), len(worlds)
        else:
            d, n = paired_on_solved(xa, xb, rng, samples=samples)
        out[key] = (d, n, xa, xb)
    return out


def compare_episodes(
    a_runs: Sequence[Sequence[Mapping[str, Any]]],
    b_runs: Sequence[Sequence[Mapping[str, Any]]],
    rng: np.random.Generator,
    samples: int = SAMPLES,
) -> dict[str, Any]:
    """:func:`episode_differences` (same arguments) in JSON-ready form.

    Returns:
        Per metric: A's and B's means, the difference with its interval and p-value, and how
        many worlds it covers (for the metrics on solved worlds, those both solved).
    """
    out: dict[str, Any] = {"worlds": len(a_runs[0])}
    for key, (d, n, xa, xb) in episode_differences(a_runs, b_runs, rng, samples).items():
        out[key] = {
            "a": float(np.nanmean(xa)) if np.isfinite(xa).any() else math.nan,
            "b": float(np.nanmean(xb)) if np.isfinite(xb).any() else math.nan,
            "difference": [d.point, d.low, d.high],
            "p_value": d.p_value,
            "worlds": n,
        }
    return out
