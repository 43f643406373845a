"""The DQN presets against the planners, tested with the machinery of the presets' comparisons.

A planner is one deterministic run: driven again, it gives the same episodes, so it has no seed
level to sample. In the test it is a method with a single "seed": a ``(1, worlds)`` matrix of
scores, paired by world with the preset's ``(seeds, worlds)`` one; the preset's seeds and the
worlds are resampled, the planner's one row is what it is. Each preset is compared with each
planner on each suite in success and SPL, every comparison one test; their p-values are
Holm-corrected together, as one family of their own, apart from the paper's claims. Each test
draws from a generator of its own, seeded from the report's seed and its name, so adding a preset
or a planner leaves every other interval as it was.

:func:`compare` is the one call into the statistics (today the two-level bootstrap difference,
:func:`p3at_mj_train.bench.statistics.inference.difference`); a better-calibrated difference
replaces it there and nowhere else.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.inference import ALPHA, Difference, difference, holm

PLANNER_METRICS: tuple[tuple[str, str, str], ...] = (
    ("success", "success", "pct"),
    ("spl", "SPL", "f3"),
)
"""Metrics the presets are compared with the planners in: episode metric, label, format."""


def compare(
    preset: NDArray[np.float64], planner: NDArray[np.float64], rng: np.random.Generator
) -> Difference:
    """Preset minus planner, paired by world; the planner's matrix has one row.

    Args:
        preset: ``(seeds, worlds)`` scores of the preset.
        planner: ``(1, worlds)`` scores of the planner, the same worlds in the same order.
        rng: The test's own generator.
    """
    return difference(preset, planner, rng)


def _rng(seed: int, name: str) -> np.random.Generator:
    return np.random.default_rng([seed, zlib.crc32(name.encode())])


def planner_comparisons(
    jobs: Mapping[str, Sequence[dict[str, Any]]],
    planners: Mapping[str, dict[str, Any]],
    suites: Sequence[str],
    seed: int,
) -> dict[str, Any]:
    """Every preset against every planner on every suite, Holm-corrected together.

    Args:
        jobs: Preset -> its finished jobs (:func:`~p3at_mj_train.bench.report.scores.load_job`).
        planners: Planner name -> its finished job, loaded likewise.
        suites: Suite keys.
        seed: The report's seed.

    Returns:
        ``{"tests": {name: {"preset", "planner", "suite", "metric", "difference", "low", "high",
        "p", "p_holm", "verdict"}}, "family": the number of tests}``; a name is
        ``preset-planner-suite-metric``; the verdict is ``better``, ``worse`` (the preset against
        the planner, Holm-adjusted at 5%) or ``no difference shown``.
    """
    tests: dict[str, dict[str, Any]] = {}
    for label, runs in jobs.items():
        for name, planner in planners.items():
            for suite in suites:
                base = planner["eval"].get(suite)
                evals = [j["eval"].get(suite) for j in runs]
                if not runs or base is None or any(e is None for e in evals):
                    continue
                episodes = base["episode_results"]
                worlds = [e["world_id"] for e in episodes]
                seeds = [e["episode_results"] for e in evals if e is not None]
                for metric, _, _ in PLANNER_METRICS:
                    key = f"{label}-{name}-{suite}-{metric}"
                    a = runs_matrix(seeds, metric, worlds)
                    b = runs_matrix([episodes], metric, worlds)
                    d = compare(a, b, _rng(seed, key))
                    tests[key] = {
                        "preset": label,
                        "planner": name,
                        "suite": suite,
                        "metric": metric,
                        "difference": d.point,
                        "low": d.low,
                        "high": d.high,
                        "p": d.p_value,
                    }
    adjusted = holm({k: t["p"] for k, t in tests.items()})
    for key, test in tests.items():
        test["p_holm"] = adjusted[key]
        significant = not math.isnan(adjusted[key]) and adjusted[key] < ALPHA
        if not significant:
            test["verdict"] = "no difference shown"
        else:
            test["verdict"] = "better" if test["difference"] > 0 else "worse"
    return {"tests": tests, "family": len(tests)}


def _fmt(value: float, kind: str) -> str:
    if kind == "pct":
        return f"{100 * value:+.1f}%"
    return f"{value:+.3f}"


def planner_table(numbers: dict[str, Any]) -> tuple[list[str], list[list[str]]]:
    """The section's table: one row per preset, planner, suite and metric."""
    kinds = {metric: kind for metric, _, kind in PLANNER_METRICS}
    labels = {metric: label for metric, label, _ in PLANNER_METRICS}
    header = ["preset", "planner", "suite", "metric", "preset - planner", "p", "Holm p", "verdict"]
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
                f"{test['p']:.3f}",
                f"{test['p_holm']:.3f}",
                test["verdict"],
            ]
        )
    return header, rows


PLANNER_TEXT = (
    "Each preset against each planner, on every suite, in success and SPL: the difference of the "
    "means (preset - planner) with its 95% interval, paired by world. A planner is one "
    "deterministic run, so it enters the test as a method with one seed: the preset's seeds and "
    "the worlds are resampled, the planner's episodes are what they are. The tests of this table "
    "are one family, Holm-corrected together (apart from the paper's claims); a verdict is "
    "*better* or *worse* at a Holm-adjusted 5%, else *no difference shown*, which is not "
    "equivalence."
)
"""The paragraph above the table."""


__all__ = ["PLANNER_METRICS", "PLANNER_TEXT", "compare", "planner_comparisons", "planner_table"]
