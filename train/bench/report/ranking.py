"""Every method of a benchmark ranked on each suite: DQN presets, other methods and the planners.

A report whose benchmark ran methods besides the presets (``p3at bench --methods``,
:mod:`p3at_mj_train.methods`) ranks them all side by side on each suite, by success rate, with
the two-level 95% intervals of the suite table (:mod:`p3at_mj_train.bench.statistics.section`):
a method's rank is one plus the number of methods whose interval lies wholly above its own, so
methods whose intervals overlap share a rank. Each row also gives the training steps, the job's
wall time and the training steps per second, measured on the machine the job ran on (means over
the seeds). The ranking describes; it judges nothing (the paper's claims are the presets' alone).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

RANK_METRIC = "success"
"""What the ranking orders by (SPL breaks ties of the point estimate)."""

KINDS = {"preset": "DQN preset", "method": "method", "planner": "planner"}
"""What each kind of row is called in the table."""


def _mean(values: Sequence[float | None]) -> float | None:
    finite = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    return float(np.mean(finite)) if finite else None


def _costs(jobs: Sequence[dict[str, Any]]) -> dict[str, float | None]:
    """Mean training steps, job wall time and training steps per second over a method's seeds."""
    summaries = [j.get("summary") or {} for j in jobs]
    return {
        "steps": _mean([s.get("steps") for s in summaries]),
        "wall_s": _mean([(j.get("done") or {}).get("wall_s") for j in jobs]),
        "steps_per_s": _mean([s.get("steps_per_s") for s in summaries]),
    }


def ranking(
    per_suite: Mapping[str, Mapping[str, Any]],
    kinds: Mapping[str, str],
    jobs: Mapping[str, Sequence[dict[str, Any]]],
    suites: Sequence[str],
) -> dict[str, list[dict[str, Any]]]:
    """Each suite's ranking of every method it has numbers for.

    Args:
        per_suite: Label -> suite -> metric -> ``{"mean", "ci95"}`` (the statistics section's
            suite table).
        kinds: Label -> ``preset``, ``method`` or ``planner`` (:data:`KINDS`).
        jobs: Label -> its finished jobs (:func:`p3at_mj_train.bench.report.scores.load_job`).
        suites: Suite keys.

    Returns:
        Suite -> rows, best first: ``label``, ``kind``, ``rank``, ``seeds``, ``success``,
        ``spl`` (each ``{"mean", "ci95"}``) and the costs of :func:`_costs`.
    """
    out: dict[str, list[dict[str, Any]]] = {}
    for suite in suites:
        rows = []
        for label, kind in kinds.items():
            cell = per_suite.get(label, {}).get(suite)
            if cell is None:
                continue
            costs = _costs(jobs.get(label, [])) if kind != "planner" else {}
            rows.append(
                {
                    "label": label,
                    "kind": kind,
                    "seeds": len(jobs.get(label, [])),
                    "success": cell[RANK_METRIC],
                    "spl": cell["spl"],
                    **costs,
                }
            )
        rows.sort(key=lambda r: (-r["success"]["mean"], -r["spl"]["mean"], r["label"]))
        ranked = interval_ranks([tuple(r["success"]["ci95"]) for r in rows])
        for row, rank in zip(rows, ranked, strict=True):
            row["rank"] = rank
        out[suite] = rows
    return out


def interval_ranks(intervals: Sequence[tuple[float, float]]) -> list[int]:
    """Each interval's rank: one plus the number of intervals that lie wholly above it.

    Overlapping intervals share a rank; the report's *Methods ranked* and the leaderboard both
    rank so.

    Args:
        intervals: ``(low, high)`` of each row.
    """
    return [1 + sum(low > high for low, _ in intervals) for _, high in intervals]


def _cell(entry: Mapping[str, Any]) -> str:
    lo, hi = entry["ci95"]
    return f"{entry['mean']:.3f} [{lo:.3f}, {hi:.3f}]"


def _number(value: float | None, digits: int = 0) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def ranking_lines(
    ranked: Mapping[str, Sequence[Mapping[str, Any]]], about: Sequence[str]
) -> list[str]:
    """The report's section: what each method is, then one ranked table per suite."""
    md = [
        "## Methods ranked",
        "",
        "Every method on every suite, ranked by success (the two-level 95% intervals of *Suites*); "
        "a method's rank is one plus the number of methods whose interval lies wholly above its "
        "own, so overlapping intervals share a rank. Training steps, the job's wall time and the "
        "training steps per second are means over the seeds, on the machine each job ran on. "
        "Described, not judged: the paper's claims above compare the DQN presets alone.",
        "",
        *(f"- {line}" for line in about),
        "",
    ]
    for suite, rows in ranked.items():
        md += [
            f"### {suite}",
            "",
            "| rank | method | kind | seeds | success [95%] | SPL [95%] | training steps "
            "| wall (s) | steps/s |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for r in rows:
            md.append(
                f"| {r['rank']} | {r['label']} | {KINDS[r['kind']]} | {r['seeds'] or '-'} | "
                f"{_cell(r['success'])} | {_cell(r['spl'])} | {_number(r.get('steps'))} | "
                f"{_number(r.get('wall_s'))} | {_number(r.get('steps_per_s'))} |"
            )
        md.append("")
    return md


__all__ = ["KINDS", "RANK_METRIC", "interval_ranks", "ranking", "ranking_lines"]
