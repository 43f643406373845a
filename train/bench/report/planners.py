"""The DQN presets against the planners: Student's t over seeds with the world term, TOST, Holm.

A planner is one deterministic run: driven again, it gives the same episodes, so it has no seed
level to sample; its scores on a suite are one ``(1, worlds)`` row, paired by world with the
preset's ``(seeds, worlds)`` cell. Each preset is compared with each planner on each suite in
success and SPL by :func:`p3at_mj_train.bench.statistics.twolevel.fixed_difference`: each seed's
mean difference to the planner over the worlds, Student's t with the method x world term in its
standard error (what the difference is over worlds drawn like these), Welch-Satterthwaite degrees
of freedom, and TOST within :data:`PLANNER_MARGINS`. Nothing is resampled, so a test's numbers
never depend on which other tests the report holds. The p-values are Holm-corrected together, as
one family of their own, apart from the paper's claims; the verdict's words come from
:func:`p3at_mj_train.bench.statistics.inference.judge`: *better*, *worse*, *equivalent* within the
margin, or *inconclusive*.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.inference import Claim, holm, judge, p_text
from p3at_mj_train.bench.statistics.permutation import TwoSample
from p3at_mj_train.bench.statistics.twolevel import fixed_difference

PLANNER_METRICS: tuple[tuple[str, str, str], ...] = (
    ("success", "success", "pct"),
    ("spl", "SPL", "f3"),
)
"""Metrics the presets are compared with the planners in: episode metric, label, format."""

PLANNER_MARGINS: dict[str, float] = {"success": 0.05, "spl": 0.05}
"""The smallest effect of interest of a preset against a planner, per metric, fixed before the
runs: 5 points of success, 0.05 of SPL. Within it the two count as equivalent."""


def compare(preset: NDArray[np.float64], planner: NDArray[np.float64], metric: str) -> TwoSample:
    """Preset minus planner, paired by world; the planner's matrix has one row.

    Args:
        preset: ``(seeds, worlds)`` scores of the preset.
        planner: ``(1, worlds)`` scores of the planner, the same worlds in the same order.
        metric: The episode metric (its margin is :data:`PLANNER_MARGINS`'s).
    """
    return fixed_difference(preset, planner, margin=PLANNER_MARGINS[metric])


def planner_comparisons(
    jobs: Mapping[str, Sequence[dict[str, Any]]],
    planners: Mapping[str, dict[str, Any]],
    suites: Sequence[str],
) -> dict[str, Any]:
    """Every preset against every planner on every suite, Holm-corrected together.

    Args:
        jobs: Preset -> its finished jobs (:func:`~p3at_mj_train.bench.report.scores.load_job`).
        planners: Planner name -> its finished job, loaded likewise.
        suites: Suite keys.

    Returns:
        ``{"tests": {name: {"preset", "planner", "suite", "metric", "difference", "low", "high",
        "df", "p", "p_holm", "tost_p", "margin", "verdict"}}, "family": the number of tests,
        "margins": PLANNER_MARGINS}``; a name is ``preset-planner-suite-metric``; the verdict is
        ``better`` or ``worse`` (the preset against the planner, Holm-adjusted at 5%),
        ``equivalent`` (TOST within the margin at 5%) or ``inconclusive``. A preset with fewer
        than two seeds on a suite is not tested there.
    """
    tests: dict[str, dict[str, Any]] = {}
    claims = {
        m: Claim(m, label, None, +1, margin=PLANNER_MARGINS[m]) for m, label, _ in PLANNER_METRICS
    }
    found: dict[str, TwoSample] = {}
    for label, runs in jobs.items():
        for name, planner in planners.items():
            for suite in suites:
                base = planner["eval"].get(suite)
                evals = [j["eval"].get(suite) for j in runs]
                if len(runs) < 2 or base is None or any(e is None for e in evals):
                    continue
                episodes = base["episode_results"]
                worlds = [e["world_id"] for e in episodes]
                seeds = [e["episode_results"] for e in evals if e is not None]
                for metric, _, _ in PLANNER_METRICS:
                    key = f"{label}-{name}-{suite}-{metric}"
                    a = runs_matrix(seeds, metric, worlds)
                    b = runs_matrix([episodes], metric, worlds)
                    d = found[key] = compare(a, b, metric)
                    tests[key] = {
                        "preset": label,
                        "planner": name,
                        "suite": suite,
                        "metric": metric,
                        "difference": d.point,
                        "low": d.low,
                        "high": d.high,
                        "df": d.welch_df,
                        "p": d.p_value,
                        "tost_p": d.tost_p,
                        "margin": d.margin,
                    }
    adjusted = holm({k: t["p"] for k, t in tests.items()})
    for key, test in tests.items():
        test["p_holm"] = adjusted[key]
        test["verdict"] = judge(claims[test["metric"]], found[key], adjusted[key])
    return {"tests": tests, "family": len(tests), "margins": dict(PLANNER_MARGINS)}


def _fmt(value: float, kind: str) -> str:
    if kind == "pct":
        return f"{100 * value:+.1f}%"
    return f"{value:+.3f}"


def words(test: Mapping[str, Any], kind: str) -> str:
    """A test's verdict as the table reads it (``equivalent within ±5.0%``)."""
    if test["verdict"] == "equivalent":
        return f"equivalent within ±{_fmt(test['margin'], kind).lstrip('+')}"
    return str(test["verdict"])


def planner_table(numbers: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """The section's table: one row per preset, planner, suite and metric."""
    kinds = {metric: kind for metric, _, kind in PLANNER_METRICS}
    labels = {metric: label for metric, label, _ in PLANNER_METRICS}
    header = [
        "preset",
        "planner",
        "suite",
        "metric",
        "preset - planner [95% interval]",
        "p (t)",
        "Holm p",
        "TOST p",
        "verdict",
    ]
    rows = []
    for test in numbers["tests"].values():
        kind = kinds[test["metric"]]
        low, high = _fmt(test["low"], kind), _fmt(test["high"], kind)
        interval = f"{_fmt(test['difference'], kind)} [{low}, {high}]"
        rows.append(
            [
                test["preset"],
                test["planner"],
                test["suite"],
                labels[test["metric"]],
                interval,
                p_text(test["p"]),
                p_text(test["p_holm"]),
                p_text(test["tost_p"]),
                words(test, kind),
            ]
        )
    return header, rows


PLANNER_TEXT = (
    "Each preset against each planner, on every suite, in success and SPL: the difference of the "
    "means (preset - planner), paired by world. A planner is one deterministic run, so it has no "
    "seeds: each seed's mean difference to the planner over the suite's worlds is one value, and "
    "the test is Student's t over the seeds with the method x world term added to its standard "
    "error (Welch-Satterthwaite degrees of freedom) and one discordant world's variance "
    "(1/W², which keeps the level where a planner fails on only a few worlds), so that the 95% "
    "interval holds for worlds drawn like these, not only for these. The tests of this table "
    "are one family, Holm-corrected together (apart from the paper's claims). A verdict is "
    "*better* or *worse* at a Holm-adjusted 5%; else *equivalent* when TOST at 5%, each test on "
    "its own (equivalence is not Holm-corrected), puts the difference within the smallest "
    "effect of interest, ±5 points of success and ±0.05 of SPL, fixed before the runs; else "
    "*inconclusive*."
)
"""The paragraph above the table."""


__all__ = [
    "PLANNER_MARGINS",
    "PLANNER_METRICS",
    "PLANNER_TEXT",
    "compare",
    "planner_comparisons",
    "planner_table",
    "words",
]
