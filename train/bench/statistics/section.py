"""The benchmark report's statistics of the difference: verdicts, learning speed, profiles.

:func:`statistics_section` is called by :func:`p3at_mj_train.bench.report.write_report` with the
jobs it loaded. Every preset is compared with the baseline on the family of claims named in
advance (:mod:`p3at_mj_train.bench.statistics.family`: learning speed, the primary, then loss,
reward, path length and turning points), Holm-corrected across every preset compared; success,
SPL and the BARN score per suite are described with calibrated two-level intervals. Each claim's
numbers come from its own generator (:func:`~p3at_mj_train.bench.statistics.permutation.
claim_rng`), so adding a preset changes no other preset's intervals. It also writes the
learning-speed figure (:data:`SPEED_FIGURE`: validation success and SPL against environment steps
and against wall-clock seconds, mean and 95% band over seeds) and the performance profiles of SPL
per suite (:data:`PROFILE_FIGURE`), baselines included.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj_train.bench.figures import COLOURS, figure, save_figure
from p3at_mj_train.bench.statistics.ablation import (
    Ablation,
    ingredient_ablation,
    shaping_ablation,
)
from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.curves import curve_band
from p3at_mj_train.bench.statistics.family import (
    DESCRIBED,
    PAPER_EARLY_EFFECT,
    SMALLEST_EFFECTS,
    claim_tests,
    descriptive,
    early_per_seed,
    family_claims,
    family_sizes,
    judge_family,
    suite_runs,
)
from p3at_mj_train.bench.statistics.inference import (
    PRIMARY_METRIC,
    mean_ci,
    performance_profile,
    probability_of_improvement,
    verdict_table,
)
from p3at_mj_train.bench.statistics.learning_speed import (
    EARLY_FILE,
    EARLY_UNTIL,
    ValidationCurve,
    on_grid,
    read_validation,
    summarize_speed,
)
from p3at_mj_train.bench.statistics.permutation import (
    BOOTSTRAP,
    EXACT_LIMIT,
    RANDOM_SPLITS,
    TwoSample,
    claim_rng,
)

SPEED_FIGURE = "learning_speed.png"
"""Validation success and SPL against steps and seconds."""

PROFILE_FIGURE = "profiles.png"
"""Performance profiles of SPL per suite."""

TAUS = np.linspace(0.0, 1.0, 51)
"""Thresholds of the SPL performance profiles."""


def _curves(runs: Path, label: str, jobs: Sequence[dict[str, Any]]) -> list[ValidationCurve]:
    out = []
    for job in jobs:
        path = runs / f"{label}-s{job['job']['seed']}" / "run" / "validation.csv"
        if path.is_file():
            out.append(read_validation(path))
    return out


def _speed_rows(labels: Sequence[str], speed: dict[str, Any]) -> list[str]:
    def cell(entry: dict[str, Any], scale: float, unit: str) -> str:
        med, (lo, hi) = entry["median"], entry["ci95"]
        if not math.isfinite(med):
            return "not reached"
        hi_s = "not reached" if not math.isfinite(hi) else f"{hi / scale:.0f}"
        return f"{med / scale:.0f} [{lo / scale:.0f}, {hi_s}] {unit}"

    rows = [
        f"| preset | {PRIMARY_METRIC} (mean) | AUC of success [95%] | steps to 80% "
        "| seconds to 80% | steps to 90% | seeds at 90% |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for label in labels:
        s = speed.get(label)
        if not s or not math.isfinite(s["auc"]["mean"]):
            rows.append(f"| {label} | no validation data | - | - | - | - | - |")
            continue
        auc, early = s["auc"], [e for e in s["early"]["per_seed"] if math.isfinite(e)]
        early_cell = f"{np.mean(early):.3f} ({len(early)} seeds)" if early else "-"
        rows.append(
            f"| {label} | {early_cell} | "
            f"{auc['mean']:.3f} [{auc['ci95'][0]:.3f}, {auc['ci95'][1]:.3f}] | "
            f"{cell(s['to_80']['steps'], 1000, 'k')} | {cell(s['to_80']['seconds'], 1, 's')} | "
            f"{cell(s['to_90']['steps'], 1000, 'k')} | {s['to_90']['reached']:.0%} |"
        )
    return rows


def _speed_figure(
    path: Path, curves: dict[str, list[ValidationCurve]], rng: np.random.Generator
) -> None:
    fig = figure(10.0, 7.0)
    panels = [("success", "steps"), ("success", "wall_s"), ("spl", "steps"), ("spl", "wall_s")]
    for k, (attr, x) in enumerate(panels):
        ax = fig.add_subplot(2, 2, k + 1)
        for i, (label, runs) in enumerate(curves.items()):
            if not runs:
                continue
            end = min(float(getattr(c, x)[-1]) for c in runs)
            grid = np.linspace(0.0, end, 100)
            mean, lo, hi = curve_band(on_grid(runs, attr, x, grid), rng)
            colour = COLOURS[i % len(COLOURS)]
            ax.plot(grid, mean, color=colour, lw=1.5, label=f"{label} ({len(runs)} seeds)")
            ax.fill_between(grid, lo, hi, color=colour, alpha=0.2, lw=0)
        ax.set_xlabel("environment steps" if x == "steps" else "wall-clock seconds")
        ax.set_ylabel(f"validation {'success' if attr == 'success' else 'SPL'}")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
        if k == 0 and any(curves.values()):
            ax.legend(fontsize=8)
    fig.suptitle(
        "Learning speed: validation success and SPL, mean and 95% band over seeds", fontsize=10
    )
    fig.tight_layout()
    save_figure(fig, path)


def _profile_figure(path: Path, profiles: dict[str, dict[str, Any]]) -> None:
    suites = list(profiles)
    fig = figure(4.0 * max(1, len(suites)), 3.6)
    for k, suite in enumerate(suites):
        ax = fig.add_subplot(1, max(1, len(suites)), k + 1)
        for i, (label, prof) in enumerate(profiles[suite].items()):
            colour = COLOURS[i % len(COLOURS)]
            ax.plot(TAUS, prof["fraction"], color=colour, lw=1.5, label=label)
            ax.fill_between(TAUS, prof["low"], prof["high"], color=colour, alpha=0.2, lw=0)
        ax.set_xlabel("SPL threshold tau")
        ax.set_ylabel("fraction of episodes with SPL > tau")
        ax.set_title(suite, fontsize=10)
        ax.grid(alpha=0.3)
        if profiles[suite]:
            ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, path)


def _suite_table(
    methods: dict[str, list[dict[str, Any]]], suites: Sequence[str], seed: int
) -> tuple[dict[str, Any], list[str]]:
    """Success, collision, SPL and BARN score of every method on every suite (two-level CIs)."""
    metrics = ("success", "collision", "spl", "barn_score")
    rows = [
        "| method | suite | seeds | success | collision | SPL | BARN score |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    data: dict[str, Any] = {}
    for label, js in methods.items():
        for suite in suites:
            episodes = suite_runs(js, suite)
            if not episodes:
                continue
            worlds = [e["world_id"] for e in episodes[0]]
            cells = {
                m: mean_ci(
                    runs_matrix(episodes, m, worlds), claim_rng(seed, "suite", label, suite, m)
                )
                for m in metrics
            }
            data.setdefault(label, {})[suite] = {
                m: {"mean": c.point, "ci95": [c.low, c.high]} for m, c in cells.items()
            }
            shown = [f"{c.point:.3f} [{c.low:.3f}, {c.high:.3f}]" for c in cells.values()]
            rows.append(f"| {label} | {suite} | {len(episodes)} | " + " | ".join(shown) + " |")
    return data, rows


def _profiles(
    methods: dict[str, list[dict[str, Any]]], suites: Sequence[str], seed: int
) -> dict[str, dict[str, Any]]:
    """SPL profiles per suite for every method."""
    out: dict[str, dict[str, Any]] = {}
    for suite in suites:
        out[suite] = {}
        for label, js in methods.items():
            episodes = suite_runs(js, suite)
            if not episodes:
                continue
            worlds = [e["world_id"] for e in episodes[0]]
            rng = claim_rng(seed, "profile", label, suite)
            frac, lo, hi = performance_profile(runs_matrix(episodes, "spl", worlds), TAUS, rng)
            out[suite][label] = {"fraction": frac.tolist(), "low": lo.tolist(), "high": hi.tolist()}
    return out


def statistics_section(
    out: Path,
    runs: Path,
    jobs: dict[str, list[dict[str, Any]]],
    planners: dict[str, dict[str, Any]],
    numbers: dict[str, dict[str, Any]],
    baseline: str | None,
    suites: Sequence[str],
    paper: Mapping[str, float],
    seed: int,
    ablation: Ablation | None = None,
    judged: Sequence[str] | None = None,
    ingredients: Sequence[tuple[Ablation, str]] = (),
) -> tuple[dict[str, Any], dict[str, list[str]]]:
    """Verdicts, learning speed and profiles; writes the two figures beside the report.

    Args:
        out: The report's folder.
        runs: The job directories.
        jobs: Label -> :func:`p3at_mj_train.bench.report.load_job` of each finished seed.
        planners: Planner name -> its finished job, loaded likewise.
        numbers: Label -> :func:`p3at_mj_train.bench.report.preset_numbers`.
        baseline: The baseline preset (None: no comparisons).
        suites: Suite keys.
        paper: The paper's relative effects (:func:`family_claims`).
        seed: The report's seed: every claim, table and figure derives its own stream from it.
        ablation: The shaping variants compared with the shaped preset they vary
            (:func:`~p3at_mj_train.bench.statistics.ablation.shaping_ablation`), or None.
        judged: The labels whose claims are judged against the baseline (the presets that
            differ from it in shaping alone; other presets and methods are described in the
            tables alone); None: every label.
        ingredients: Each preset's ingredient ablation and the preset's training difficulty
            (:func:`~p3at_mj_train.bench.statistics.ablation.ingredient_ablation`).

    Returns:
        The section's numbers (for ``report.json``) and its markdown in three parts the report
        places: ``claims`` (the verdicts, then the ablations), ``speed`` (learning speed),
        ``suites`` (every method on every suite, and the performance profiles).
    """
    labels = list(jobs)
    curves = {label: _curves(runs, label, jobs[label]) for label in labels}
    early = {label: early_per_seed(runs, label, jobs[label]) for label in labels}
    speed = {
        label: summarize_speed(c, claim_rng(seed, "speed", label))
        | {"early": {"per_seed": early[label]}}
        if c
        else None
        for label, c in curves.items()
    }
    _speed_figure(out / SPEED_FIGURE, curves, claim_rng(seed, "speed figure"))
    methods = {label: js for label, js in jobs.items() if js}
    methods |= {name: [job] for name, job in planners.items()}
    profiles = _profiles(methods, suites, seed)
    _profile_figure(out / PROFILE_FIGURE, profiles)
    per_suite, suite_rows = _suite_table(methods, suites, seed)
    md = {
        "claims": _claims_intro(),
        "speed": _speed_lines(labels, speed),
        "suites": _suite_lines(suite_rows),
    }
    data: dict[str, Any] = {
        "primary": PRIMARY_METRIC,
        "speed": speed,
        "per_suite": per_suite,
        "profiles": profiles,
        "verdicts": {},
    }
    if baseline is None or not jobs.get(baseline):
        md["claims"] += [
            "No comparison: a baseline and another preset with finished runs are needed."
        ]
        return data, md
    arms = {
        label: {
            "label": label,
            "jobs": jobs[label],
            "early": early[label],
            "numbers": numbers[label],
        }
        for label in labels
        if jobs[label]
    }
    in_family = [lb for lb in arms if judged is None or lb in judged]
    if any(lb != baseline for lb in in_family):
        family = {lb: arms[lb] for lb in in_family}
        _judge(family, baseline, suites, paper, seed, data, md["claims"])
    else:
        md["claims"] = [md["claims"][0], "", _nothing_judged(baseline, labels)]
    if ablation is not None and jobs.get(ablation.reference):
        shaping_ablation(ablation, arms, suites, seed, data, md["claims"])
    for variants, difficulty in ingredients:
        ingredient_ablation(variants, difficulty, arms, suites, seed, data, md["claims"])
    return data, md


def _nothing_judged(baseline: str, labels: Sequence[str]) -> str:
    """The claims section's one line where no preset is compared with the baseline."""
    if len(labels) == 1:
        return (
            f"No comparison: {baseline} is this benchmark's only preset, so the paper's claims "
            "have nothing to be judged against; its numbers are described below."
        )
    return (
        f"No comparison: no preset differs from {baseline} in its reward shaping alone, so none "
        "is judged on the paper's claims; every preset is described below."
    )


def _claims_intro() -> list[str]:
    """The verdicts' heading, the family and how its tests are drawn.

    The committed reports in docs/bench* hold this text: a new wording goes in with them rebuilt.
    """
    m = SMALLEST_EFFECTS
    return [
        "## Do the paper's claims hold here?",
        "",
        f"The family, named before the runs, for every preset against the baseline: the primary "
        f"claim, learning speed (`{PRIMARY_METRIC}`: the mean validation success over steps "
        f"0 to `val_early_until`, from `{EARLY_FILE}` where a run wrote one, else from "
        f"`validation.csv` over 0 to {EARLY_UNTIL}, on the validation worlds, the same for "
        "every run), and the secondary claims: average TD loss "
        "and average episode reward (relative to the baseline, as the paper states them), path "
        "length and turning points (on the worlds every run of both presets solved, all suites "
        "together). Holm's correction runs over the primary claims of every preset compared "
        "with the baseline, and separately over all their secondary claims; both at 5%. "
        "p-values: permutation tests of Welch's t over the seed labels (a path metric: each "
        "run's mean over those worlds, the worlds paired: a p-value on these worlds), every "
        "split enumerated where there "
        f"are at most {EXACT_LIMIT:,} (10 seeds against 10: 184,756), otherwise "
        f"{RANDOM_SPLITS:,} random splits with the p-value's Monte Carlo standard error after "
        "it; splits tied with the observed one count half. Intervals: 95% bootstrap-t "
        f"(symmetric, {BOOTSTRAP:,} resamples of each preset's seeds; a suite metric's standard "
        "error adds the method x world term, so the interval holds for worlds drawn like these). "
        "Welch's p is printed beside as a check. TOST: two one-sided tests at 5%, each on its "
        "own (equivalence is not Holm-corrected), against the smallest effect of interest, "
        f"±{m[PRIMARY_METRIC]} for learning speed, "
        f"±{100 * m['avg_loss']:.0f}% for the loss, ±{100 * m['avg_reward']:.0f}% for the reward, "
        f"±{m['path_length']} m of path and ±{m['turning_points']} turning points. A verdict "
        "reads *faster* / *better* (significant after Holm in the paper's direction), *slower* "
        "/ *worse* (significant against it), *equivalent within ±X* (not significant, and TOST "
        "puts the difference within the margin) or *inconclusive* (neither: the data cannot "
        "tell). Each test draws from its own random stream, derived from the report's seed and "
        "the names of the two presets and the claim "
        "(`train/bench/statistics/permutation.py`, `twolevel.py`, `family.py`). Success, SPL and "
        "the BARN score (success x OT / clip(AT, 2 OT, 8 OT)) per suite are described below each "
        "table with their intervals, outside the family. The last column says whether the "
        "paper's own effect lies inside our interval; for learning speed that effect is "
        f"{PAPER_EARLY_EFFECT:+.3f}, the paper's 1.35x speed-up applied to the committed "
        "`classic` curves of docs/bench-ours, not to this report's baseline, whose curves can "
        "give another figure (`benchmarks/power.py --other`).",
    ]


def _speed_lines(labels: Sequence[str], speed: dict[str, Any]) -> list[str]:
    """The learning-speed table and figure."""
    return [
        "",
        "## Learning speed",
        "",
        *_speed_rows(labels, speed),
        "",
        "Steps and seconds to a level: where the isotonic fit of the validation success first "
        "reaches it; medians over seeds with 95% bootstrap intervals "
        "(`train/bench/statistics/learning_speed.py`). "
        "These replace the paper's episodes to a stable curve (Figures 5 and 6 below).",
        "",
        f"![learning speed]({SPEED_FIGURE})",
        "",
    ]


def _suite_lines(suite_rows: list[str]) -> list[str]:
    """The per-suite table, planners included, and the performance profiles."""
    return [
        "Means over seeds and worlds with 95% two-level bootstrap intervals (a planner is one "
        "deterministic run: its interval is over worlds). Success, collision, SPL and the BARN "
        "score count every episode. `apf` and `dwa` drive at the first preset's control period, "
        "`apf-best` and `dwa-best` at the period each did best at on the development suites "
        "(`train/baselines.py`).",
        "",
        *suite_rows,
        "",
        f"![performance profiles]({PROFILE_FIGURE})",
    ]


def _judge(
    arms: dict[str, dict[str, Any]],
    baseline: str,
    suites: Sequence[str],
    paper: Mapping[str, float],
    seed: int,
    data: dict[str, Any],
    md: list[str],
) -> None:
    """Every preset's verdicts against the baseline, added to ``data["verdicts"]`` and ``md``."""
    b = arms[baseline]
    claims = family_claims(paper)
    tests, worlds, described, poi = {}, {}, {}, {}
    for label, a in arms.items():
        if label == baseline:
            continue
        tests[label], worlds[label] = claim_tests(a, b, suites, seed)
        described[label] = descriptive(a, b, suites, seed)
        poi[label] = _improvement(a, b, suites, seed)
    judged = judge_family(tests, claims)
    data["family"] = {
        "claims": [c.name for c in claims],
        "primary": PRIMARY_METRIC,
        "sizes": family_sizes(judged),
        "alpha": 0.05,
        "smallest_effects": dict(SMALLEST_EFFECTS),
        "exact_limit": EXACT_LIMIT,
        "random_splits": RANDOM_SPLITS,
        "bootstrap": BOOTSTRAP,
        "seed": seed,
    }
    sizes = data["family"]["sizes"]
    md.extend(
        [
            "",
            f"Family: {sizes['primary']} primary and {sizes['secondary']} secondary tests "
            f"over {len(judged)} preset(s) against {baseline}.",
        ]
    )
    for label, rows in judged.items():
        data["verdicts"][label] = {
            "baseline": baseline,
            "claims": [v.to_dict() for v in rows],
            "path_worlds": worlds[label],
            "described": {k: t.to_dict() for k, t in described[label].items()},
            "probability_of_improvement_spl": poi[label],
        }
        md.extend(["", f"### {label} against {baseline}", "", verdict_table(rows), ""])
        counts = sorted(set(worlds[label].values()))
        where = (
            f"{counts[0]} worlds"
            if len(counts) == 1
            else ", ".join(f"{n} worlds ({k})" for k, n in worlds[label].items())
        )
        md.extend(
            [
                f"Path length and turning points: {where} that every run of both solved.",
                "",
                f"Described, not judged ({label} minus {baseline}, two-level interval):",
                "",
                *_described_table(described[label], suites),
                "",
            ]
        )
        for suite, p in poi[label].items():
            md.append(
                f"- P({label} > {baseline}) in SPL on {suite}: {p['point']:.2f} "
                f"[{p['ci95'][0]:.2f}, {p['ci95'][1]:.2f}]"
            )


def _described_table(described: Mapping[str, TwoSample], suites: Sequence[str]) -> list[str]:
    """Success, SPL and BARN score per suite, A minus B with the two-level interval."""
    rows = [
        "| suite | " + " | ".join(f"{m} A - B [95%]" for m in DESCRIBED) + " |",
        "| --- | " + " | ".join("---" for _ in DESCRIBED) + " |",
    ]
    for suite in suites:
        cells = [described.get(f"{suite}:{m}") for m in DESCRIBED]
        if all(c is None for c in cells):
            continue
        shown = [
            "-" if c is None else f"{c.point:+.3f} [{c.low:+.3f}, {c.high:+.3f}]" for c in cells
        ]
        rows.append(f"| {suite} | " + " | ".join(shown) + " |")
    return rows if len(rows) > 2 else []


def _improvement(
    a: Mapping[str, Any], b: Mapping[str, Any], suites: Sequence[str], seed: int
) -> dict[str, Any]:
    """P(A > B) in SPL per suite (descriptive), each suite its own stream."""
    out: dict[str, Any] = {}
    for suite in suites:
        ra, rb = suite_runs(a["jobs"], suite), suite_runs(b["jobs"], suite)
        if not ra or not rb:
            continue
        worlds = [e["world_id"] for e in ra[0]]
        rng = claim_rng(seed, a["label"], b["label"], f"{suite}:poi")
        p = probability_of_improvement(
            runs_matrix(ra, "spl", worlds), runs_matrix(rb, "spl", worlds), rng
        )
        out[suite] = {"point": p.point, "ci95": [p.low, p.high]}
    return out
