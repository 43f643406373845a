"""The report's Robustness section: every method's sweeps pooled over its seeds, on one plot.

A benchmark run with ``--perturb`` ends each job with a robustness sweep
(:func:`p3at_mj_train.robustness.run_sweep`, ``robustness.json`` in the job's folder). For each
method (preset, other method, planner) that has sweeps, :func:`robustness_numbers` gives success
and SPL in each cell of the grid with a 95% interval, and the method's robustness score
(:func:`p3at_mj_train.robustness.robustness_score`, the leaderboard's too) with its interval over
seeds. A cell's interval is the two-level one of
:func:`p3at_mj_train.bench.statistics.inference.mean_ci` (seeds and worlds crossed) where every
seed's sweep recorded its episodes on the same worlds, and over the seeds' cell rates otherwise
(a sweep written before the episodes were kept); a planner, one deterministic run, has its
interval over the worlds alone. :func:`robustness_figure` draws success (top row) and SPL (bottom
row) against each knob, a panel per knob, every method in each; :func:`robustness_lines` is the
markdown. A benchmark without sweeps has no section, no figure and no ``robustness`` key in
``report.json``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj.worlds.io import read_json
from p3at_mj_train.bench.figures import COLOURS, figure, save_figure
from p3at_mj_train.bench.statistics.inference import Interval, mean_ci
from p3at_mj_train.bench.statistics.permutation import claim_rng
from p3at_mj_train.robustness import ROBUSTNESS_FILE, robustness_score

FIGURE = "robustness.png"
"""The section's figure, beside ``report.md``."""

METRICS: tuple[tuple[str, str, str], ...] = (
    ("success", "success_rate", "success rate"),
    ("spl", "spl", "SPL"),
)
"""The plotted metrics: the key of a sweep's per-episode lists, of its rows, and the axis label."""


def load_sweeps(
    runs: Path,
    jobs: Mapping[str, Sequence[Mapping[str, Any]]],
    planners: Mapping[str, Mapping[str, Any]],
) -> dict[str, list[dict[str, Any]]]:
    """The sweeps of each method's finished jobs, in the report's order (none: left out).

    Args:
        runs: The job directories (``OUT/runs`` or ``OUT/results``).
        jobs: Label -> its finished jobs (:func:`~p3at_mj_train.bench.report.scores.load_job`).
        planners: Planner name -> its finished job.
    """
    named = {lb: [j["job"]["name"] for j in js] for lb, js in jobs.items()}
    named |= {name: [name] for name in planners}
    found: dict[str, list[dict[str, Any]]] = {}
    for label, names in named.items():
        sweeps = [
            read_json(runs / n / ROBUSTNESS_FILE)  # one line naming a damaged file
            for n in names
            if (runs / n / ROBUSTNESS_FILE).is_file()
        ]
        if sweeps:
            found[label] = sweeps
    return found


def _interval(x: Interval) -> dict[str, float]:
    return {"mean": x.point, "low": x.low, "high": x.high}


def _cell(
    rows: Sequence[Mapping[str, Any]], metric: str, rng: np.random.Generator
) -> tuple[Interval, str]:
    """One cell of one method over its runs, and which interval it got."""
    key = metric
    row_key = next(row for m, row, _ in METRICS if m == metric)
    episodes = [r.get("episodes") for r in rows]
    worlds = [e["world_id"] for e in episodes if e] if all(episodes) else []
    if worlds and len(worlds[0]) > 1 and all(w == worlds[0] for w in worlds):
        matrix = np.array([e[key] for e in episodes if e], dtype=np.float64)
        level = "seeds x worlds" if len(rows) > 1 else "worlds"
        return mean_ci(matrix, rng), level
    rates = np.array([float(r[row_key]["mean"]) for r in rows])
    if len(rates) == 1:
        return Interval(float(rates[0]), float(rates[0]), float(rates[0])), "none"
    return mean_ci(rates, rng), "seeds"


def robustness_numbers(
    sweeps: Mapping[str, Sequence[dict[str, Any]]], kinds: Mapping[str, str], seed: int
) -> dict[str, Any]:
    """Every method's cells and robustness score.

    Args:
        sweeps: Method label -> its runs' sweeps (:func:`load_sweeps`), all of one grid.
        kinds: Label -> ``preset``, ``method`` or ``planner``.
        seed: The report's bootstrap seed (each interval draws from a stream of its own).

    Returns:
        ``{"suite", "episodes", "grid", "methods": {label: {"kind", "runs", "score": {"mean",
        "low", "high"}, "cells": [{"knob", "value", "success", "spl", "interval"}]}}}``; a
        cell's ``interval`` says what it is over (``seeds x worlds``, ``worlds``, ``seeds``).
    """
    first = next(iter(sweeps.values()))[0]
    methods: dict[str, Any] = {}
    for label, runs in sweeps.items():
        cells = []
        for row in runs[0]["rows"]:
            knob, value = row["knob"], row["value"]
            same = [r for s in runs for r in s["rows"] if (r["knob"], r["value"]) == (knob, value)]
            cell: dict[str, Any] = {"knob": knob, "value": value}
            for metric, _, _ in METRICS:
                rng = claim_rng(seed, "robustness", label, knob, f"{value:g}", metric)
                interval, cell["interval"] = _cell(same, metric, rng)
                cell[metric] = _interval(interval)
            cells.append(cell)
        scores = np.array([s for s in map(robustness_score, runs) if s is not None])
        if len(scores) > 1:
            score = mean_ci(scores, claim_rng(seed, "robustness", label, "score"))
        else:
            point = float(scores[0]) if len(scores) else float("nan")
            score = Interval(point, point, point)
        methods[label] = {
            "kind": kinds.get(label, "method"),
            "runs": len(runs),
            "score": _interval(score),
            "cells": cells,
        }
    return {
        "suite": first["suite"],
        "episodes": first["episodes"],
        "grid": first["grid"],
        "methods": methods,
    }


def _shown(x: Mapping[str, float], percent: bool, interval: bool = True) -> str:
    scale, fmt = (100.0, "{:.1f}") if percent else (1.0, "{:.3f}")
    point = fmt.format(scale * x["mean"])
    if not interval or x["low"] == x["high"]:
        return point
    return f"{point} [{fmt.format(scale * x['low'])}, {fmt.format(scale * x['high'])}]"


def _label(grid: Sequence[Mapping[str, Any]], knob: str) -> str:
    return next((str(k["label"]) for k in grid if k["name"] == knob), knob)


def robustness_lines(numbers: Mapping[str, Any]) -> list[str]:
    """The section's markdown: what was swept, the score, the figure and the table."""
    methods, grid = numbers["methods"], numbers["grid"]
    md = [
        "## Robustness",
        "",
        "Every job ended with a robustness sweep (`docs/robustness.md`) of the policy it "
        f"evaluated, on `{numbers['suite']}`: {numbers['episodes']} episodes per "
        "cell (world i with reset seed i, the same episodes in every cell), the nominal env "
        "and then one knob at a time. Intervals are 95% bootstrap intervals: over seeds and "
        "worlds crossed (the two-level `mean_ci`) where every seed's sweep drove the same "
        "worlds, over the seeds' cell rates otherwise; a planner, one deterministic run, over "
        "its worlds alone. Range noise, dropout and latency act on the observation: a planner "
        "that reads the env's rays itself (`apf`, `dwa`) does not meet them.",
        "",
        "**Robustness score**: a run's mean success rate over the perturbed cells of its sweep "
        "(every cell counts once, the nominal one left out), averaged over the method's seeds, "
        "with its 95% bootstrap interval over seeds; the leaderboard's robustness column is the "
        "same number.",
        "",
        "| method | kind | runs | robustness score (success %) | nominal success % | nominal SPL |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for label, m in methods.items():
        nominal = m["cells"][0]
        md.append(
            f"| {label} | {m['kind']} | {m['runs']} | {_shown(m['score'], True)} | "
            f"{_shown(nominal['success'], True)} | {_shown(nominal['spl'], False)} |"
        )
    md += ["", f"![Robustness: success and SPL against each perturbation]({FIGURE})", ""]
    md += [
        "Success % and SPL in each cell, with their intervals:",
        "",
        "| perturbation | value | " + " | ".join(methods) + " |",
        "| --- | --- |" + " --- |" * len(methods),
    ]
    for i, cell in enumerate(next(iter(methods.values()))["cells"]):
        knob = cell["knob"]
        value = "" if knob == "nominal" else f"{cell['value']:g}"
        shown = []
        for m in methods.values():
            c = m["cells"][i]
            shown.append(f"{_shown(c['success'], True)}; {_shown(c['spl'], False)}")
        name = "nominal" if knob == "nominal" else _label(grid, knob)
        md.append(f"| {name} | {value} | " + " | ".join(shown) + " |")
    return [*md, ""]


_PLANNER_STYLES = (("#7f7f7f", "--", "s"), ("#3f3f3f", ":", "^"), ("#a9a9a9", "-.", "D"))
"""Colour, line style and marker of the first, second and third planner in the figure."""


def robustness_figure(path: Path, numbers: Mapping[str, Any]) -> None:
    """Success (top row) and SPL (bottom row) against each knob, every method in each panel."""
    grid = numbers["grid"]
    fig = figure(2.6 * len(grid), 5.2)
    axes = fig.subplots(len(METRICS), len(grid), sharey=True, squeeze=False)
    planners = 0
    for i, (label, m) in enumerate(numbers["methods"].items()):
        colour, style, marker = COLOURS[i % len(COLOURS)], "-", "o"
        if m["kind"] == "planner":  # greys, each with its own dashes and marker
            colour, style, marker = _PLANNER_STYLES[planners % len(_PLANNER_STYLES)]
            planners += 1
        nominal = m["cells"][0]
        for column, knob in enumerate(grid):
            cells = [(knob["nominal"], nominal)]
            cells += [(c["value"], c) for c in m["cells"] if c["knob"] == knob["name"]]
            cells.sort(key=lambda vc: float(vc[0]))
            xs = [float(v) for v, _ in cells]
            for row, (metric, _, _) in enumerate(METRICS):
                ys = np.array([c[metric]["mean"] for _, c in cells])
                low = ys - np.array([c[metric]["low"] for _, c in cells])
                high = np.array([c[metric]["high"] for _, c in cells]) - ys
                axes[row, column].errorbar(
                    xs,
                    ys,
                    yerr=[low, high],
                    color=colour,
                    linestyle=style,
                    marker=marker,
                    markersize=3,
                    capsize=2,
                    label=label if row == 0 and column == 0 else None,
                )
    for column, knob in enumerate(grid):
        for row in range(len(METRICS)):
            axes[row, column].axvline(knob["nominal"], color="0.85", linewidth=0.8, zorder=0)
            axes[row, column].set_ylim(-0.02, 1.02)
            axes[row, column].grid(alpha=0.3)
        axes[-1, column].set_xlabel(knob["label"], fontsize=8)
    for row, (_, _, name) in enumerate(METRICS):
        axes[row, 0].set_ylabel(name)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 10), fontsize=7)
    fig.suptitle(
        f"Robustness on {numbers['suite']}: mean with 95% interval per method "
        "(planners in grey, dashed; a light vertical line at the nominal value)",
        fontsize=9,
    )
    fig.tight_layout(rect=(0.0, 0.06, 1.0, 1.0))
    save_figure(fig, path)


__all__ = ["FIGURE", "load_sweeps", "robustness_figure", "robustness_lines", "robustness_numbers"]
