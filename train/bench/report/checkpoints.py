"""``best.pt`` against ``last.pt``: each preset's suite results on both checkpoints, and the gap.

Suites are evaluated on ``best.pt``, the network of the best validation on ``val_worlds`` fixed
worlds: the best of some forty checkpoints on a few worlds, a selection whose score on those
worlds is optimistic and whose choice may be luck. ``last.pt`` is the network training ended with,
chosen by nothing. :func:`checkpoint_numbers` gives, per preset, suite and metric, the mean over
seeds on each checkpoint and the gap ``last - best`` paired by seed, with a 95% Student-t interval
over the seeds that have both; a job written before ``last.pt`` was evaluated has no
``eval-last/`` and reads "not evaluated". :func:`checkpoint_table` is the report's table.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from scipy import stats

CHECKPOINT_METRICS: tuple[tuple[str, str, str], ...] = (
    ("success_rate", "success", "pct"),
    ("spl", "SPL", "f3"),
)
"""Metrics compared between the checkpoints: key of ``metrics.json``'s aggregate, label, format."""

NOT_EVALUATED = "not evaluated"
"""What a cell reads when no seed of a preset evaluated ``last.pt``."""


def _mean_over_worlds(metrics: dict[str, Any] | None, key: str) -> float | None:
    if not metrics:
        return None
    value = metrics.get("aggregate", {}).get(key, {}).get("mean")
    return None if value is None else float(value)


def _mean_ci(values: Sequence[float]) -> dict[str, Any]:
    """Mean and 95% Student-t interval over seeds (no interval for fewer than two)."""
    x = np.asarray(values, dtype=np.float64)
    if not len(x):
        return {"n": 0, "mean": None, "ci95": None}
    mean = float(x.mean())
    if len(x) < 2:
        return {"n": 1, "mean": mean, "ci95": None}
    half = float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))
    return {"n": len(x), "mean": mean, "ci95": [mean - half, mean + half]}


def checkpoint_numbers(
    jobs: dict[str, list[dict[str, Any]]], suites: Sequence[str]
) -> dict[str, dict[str, dict[str, Any]]]:
    """Per preset, suite and metric: both checkpoints over seeds and the paired gap.

    Args:
        jobs: Preset -> its finished jobs (:func:`~p3at_mj_train.bench.report.scores.load_job`,
            with ``eval`` and ``eval_last``).
        suites: Suite keys.

    Returns:
        ``{preset: {suite: {metric: {"best", "last", "gap"}}}}``: ``best`` and ``last`` are
        ``{"per_seed", "n", "mean", "ci95"}``, ``gap`` is ``last - best`` over the seeds with
        both (``n`` 0 when none evaluated ``last.pt``).
    """
    out: dict[str, dict[str, dict[str, Any]]] = {}
    for label, runs in jobs.items():
        out[label] = {}
        for suite in suites:
            out[label][suite] = {}
            for key, _, _ in CHECKPOINT_METRICS:
                best = [_mean_over_worlds(j["eval"].get(suite), key) for j in runs]
                last = [_mean_over_worlds(j.get("eval_last", {}).get(suite), key) for j in runs]
                pairs = [(b, a) for b, a in zip(best, last, strict=True) if None not in (a, b)]
                out[label][suite][key] = {
                    "best": {"per_seed": best, **_mean_ci([b for b in best if b is not None])},
                    "last": {"per_seed": last, **_mean_ci([a for a in last if a is not None])},
                    "gap": _mean_ci([a - b for b, a in pairs]),  # type: ignore[operator]
                }
    return out


def _cell(entry: dict[str, Any], kind: str, signed: bool = False) -> str:
    if not entry["n"]:
        return NOT_EVALUATED
    scale, unit = (100.0, "%") if kind == "pct" else (1.0, "")
    digits = 1 if kind == "pct" else 3
    sign = "+" if signed else ""
    text = f"{scale * entry['mean']:{sign}.{digits}f}{unit}"
    if entry["ci95"]:
        lo, hi = (scale * v for v in entry["ci95"])
        text += f" [{lo:{sign}.{digits}f}, {hi:{sign}.{digits}f}]"
    return text


def checkpoint_table(
    numbers: dict[str, dict[str, dict[str, Any]]], labels: Sequence[str], suites: Sequence[str]
) -> tuple[list[str], list[list[str]]]:
    """The section's table: its header, and one row per preset and suite."""
    header = ["method", "suite"]
    for _, name, _ in CHECKPOINT_METRICS:
        header += [f"{name} best.pt", f"{name} last.pt", f"{name} last - best"]
    rows = []
    for label in labels:
        for suite in suites:
            row = [label, suite]
            for key, _, kind in CHECKPOINT_METRICS:
                entry = numbers[label][suite][key]
                row += [
                    _cell(entry["best"], kind),
                    _cell(entry["last"], kind),
                    _cell(entry["gap"], kind, signed=True),
                ]
            rows.append(row)
    return header, rows


CHECKPOINT_TEXT = (
    "Every number above is `best.pt`'s: the network of the best validation success (then "
    "reward) on the run's fixed validation worlds, the best of every validation of the run, so "
    "its score on those worlds is optimistic and its choice may be luck. `last.pt` is the network "
    "training ended with, chosen by nothing. Means over seeds of each seed's mean over the "
    "suite's worlds; the gap is last - best paired by seed; brackets: 95% Student-t intervals "
    "over seeds. Descriptive, not judged."
)
"""The paragraph above the table."""

NOT_EVALUATED_TEXT = (
    f'"{NOT_EVALUATED}": these runs were made before the benchmark evaluated `last.pt`; running '
    "them again under today's protocol fills the cells."
)
"""The note under a table with a cell that no seed evaluated."""


__all__ = [
    "CHECKPOINT_METRICS",
    "CHECKPOINT_TEXT",
    "NOT_EVALUATED",
    "NOT_EVALUATED_TEXT",
    "checkpoint_numbers",
    "checkpoint_table",
]
