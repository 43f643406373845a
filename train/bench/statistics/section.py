"""The benchmark report's statistics of the difference: verdicts, learning speed, profiles.

:func:`statistics_section` is called by :func:`p3at_mj_train.bench.report.write_report` with the
jobs it loaded. For every preset against the baseline it judges a fixed list of claims
(:func:`claims_for`) with :mod:`p3at_mj_train.bench.statistics.inference`: the primary metric
(:data:`~p3at_mj_train.bench.statistics.inference.PRIMARY_METRIC`, the area under the
validation-success curve) at 5%, the others Holm-corrected; each claim's difference has a
two-level bootstrap interval and says whether the paper's effect size lies inside it. It also
writes the learning-speed figure (:data:`SPEED_FIGURE`: validation success and SPL against
environment steps and against wall-clock seconds, mean and 95% band over seeds) and the
performance profiles of SPL per suite (:data:`PROFILE_FIGURE`), baselines included.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj_train.bench.figures import COLOURS, figure
from p3at_mj_train.bench.statistics.comparable import episode_differences, runs_matrix
from p3at_mj_train.bench.statistics.curves import curve_band
from p3at_mj_train.bench.statistics.inference import (
    ALPHA,
    NOT_TESTED,
    PRIMARY_METRIC,
    Claim,
    Difference,
    difference,
    holm,
    mean_ci,
    performance_profile,
    probability_of_improvement,
    verdict_table,
    verdicts,
)
from p3at_mj_train.bench.statistics.learning_speed import (
    ValidationCurve,
    on_grid,
    read_validation,
    summarize_speed,
)

SPEED_FIGURE = "learning_speed.png"
"""Validation success and SPL against steps and seconds."""

PROFILE_FIGURE = "profiles.png"
"""Performance profiles of SPL per suite."""

SUITE_CLAIMS: tuple[tuple[str, str, int], ...] = (
    ("success", "reaches the goal more often", +1),
    ("spl", "has a higher SPL", +1),
    ("barn_score", "has a higher BARN score", +1),
    ("path_length", "drives shorter paths on the worlds both solve", -1),
    ("turning_points", "turns fewer times on the worlds both solve", -1),
)
"""Per-suite claims: metric, text, the direction the paper implies."""

TAUS = np.linspace(0.0, 1.0, 51)
"""Thresholds of the SPL performance profiles."""


def claims_for(suites: Sequence[str], paper: Mapping[str, float]) -> list[Claim]:
    """The claims checked, primary first: learning speed, loss, reward, then per suite.

    Args:
        suites: Suite keys.
        paper: The paper's relative effects: ``avg_loss`` (-0.3687) and ``avg_reward`` (+0.1296).
    """
    out = [
        Claim(PRIMARY_METRIC, "learns faster (area under the validation-success curve)", None, +1),
        Claim("avg_loss", "has a lower average TD loss", paper["avg_loss"], -1, True),
        Claim("avg_reward", "has a higher average episode reward", paper["avg_reward"], +1, True),
    ]
    for suite in suites:
        out += [Claim(f"{suite}:{m}", f"{text} on {suite}", None, d) for m, text, d in SUITE_CLAIMS]
    return out


def _curves(runs: Path, label: str, jobs: Sequence[dict[str, Any]]) -> list[ValidationCurve]:
    out = []
    for job in jobs:
        path = runs / f"{label}-s{job['job']['seed']}" / "run" / "validation.csv"
        if path.is_file():
            out.append(read_validation(path))
    return out


def _per_seed(values: Sequence[float | None]) -> list[float]:
    return [float(v) for v in values if v is not None and math.isfinite(float(v))]


def _differences(
    a: dict[str, Any], b: dict[str, Any], suites: Sequence[str], rng: np.random.Generator
) -> tuple[dict[str, Difference], dict[str, Any]]:
    """Every claim's difference of preset ``a`` against ``b``.

    The primary claim is always there (NaN without data, judged "not tested"); secondary claims
    without data are left out.
    """
    diffs: dict[str, Difference] = {}
    auc_a = (
        [area for area in a["speed"]["auc"]["per_seed"] if math.isfinite(area)]
        if a["speed"]
        else []
    )
    auc_b = (
        [area for area in b["speed"]["auc"]["per_seed"] if math.isfinite(area)]
        if b["speed"]
        else []
    )
    if auc_a and auc_b:
        diffs[PRIMARY_METRIC] = difference(auc_a, auc_b, rng)
    else:  # no validation curves: the primary claim is reported as not tested, not dropped
        diffs[PRIMARY_METRIC] = NOT_TESTED
    for key in ("avg_loss", "avg_reward"):
        xa, xb = _per_seed(a["numbers"][key]["per_seed"]), _per_seed(b["numbers"][key]["per_seed"])
        if xa and xb:
            diffs[key] = difference(xa, xb, rng, relative=True)
    poi: dict[str, Any] = {}
    for suite in suites:
        ra = [j["eval"][suite]["episode_results"] for j in a["jobs"] if suite in j["eval"]]
        rb = [j["eval"][suite]["episode_results"] for j in b["jobs"] if suite in j["eval"]]
        if not ra or not rb:
            continue
        for metric, (d, n, ma, mb) in episode_differences(ra, rb, rng).items():
            if n:
                diffs[f"{suite}:{metric}"] = d
            if metric == "spl":
                p = probability_of_improvement(ma, mb, rng)
                poi[suite] = {"point": p.point, "ci95": [p.low, p.high]}
    return diffs, poi


def _speed_rows(labels: Sequence[str], speed: dict[str, Any]) -> list[str]:
    def cell(entry: dict[str, Any], scale: float, unit: str) -> str:
        med, (lo, hi) = entry["median"], entry["ci95"]
        if not math.isfinite(med):
            return "not reached"
        hi_s = "not reached" if not math.isfinite(hi) else f"{hi / scale:.0f}"
        return f"{med / scale:.0f} [{lo / scale:.0f}, {hi_s}] {unit}"

    rows = [
        "| preset | AUC of success [95%] | steps to 80% | seconds to 80% | steps to 90% "
        "| seeds at 90% |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for label in labels:
        s = speed.get(label)
        if not s or not math.isfinite(s["auc"]["mean"]):
            rows.append(f"| {label} | no validation data | - | - | - | - |")
            continue
        auc = s["auc"]
        rows.append(
            f"| {label} | {auc['mean']:.3f} [{auc['ci95'][0]:.3f}, {auc['ci95'][1]:.3f}] | "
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
    fig.savefig(path)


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
    fig.savefig(path)


def _suite_table(
    methods: dict[str, list[dict[str, Any]]], suites: Sequence[str], rng: np.random.Generator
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
            episodes = [j["eval"][suite]["episode_results"] for j in js if suite in j["eval"]]
            if not episodes:
                continue
            worlds = [e["world_id"] for e in episodes[0]]
            cells = {m: mean_ci(runs_matrix(episodes, m, worlds), rng) for m in metrics}
            data.setdefault(label, {})[suite] = {
                m: {"mean": c.point, "ci95": [c.low, c.high]} for m, c in cells.items()
            }
            shown = [f"{c.point:.3f} [{c.low:.3f}, {c.high:.3f}]" for c in cells.values()]
            rows.append(f"| {label} | {suite} | {len(episodes)} | " + " | ".join(shown) + " |")
    return data, rows


def _profiles(
    methods: dict[str, list[dict[str, Any]]], suites: Sequence[str], rng: np.random.Generator
) -> dict[str, dict[str, Any]]:
    """SPL profiles per suite for every method."""
    out: dict[str, dict[str, Any]] = {}
    for suite in suites:
        out[suite] = {}
        for label, js in methods.items():
            episodes = [j["eval"][suite]["episode_results"] for j in js if suite in j["eval"]]
            if not episodes:
                continue
            worlds = [e["world_id"] for e in episodes[0]]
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
    ablation: tuple[str, dict[str, str]] | None = None,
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
        paper: The paper's relative effects (:func:`claims_for`).
        seed: Seed of every bootstrap of the section.
        ablation: ``(reference, {variant: what it changes})``: shaping variants compared with
            the shaped preset they vary (:func:`_ablation`), or None.

    Returns:
        The section's numbers (for ``report.json``) and its markdown in three parts the report
        places: ``claims`` (the verdicts, then the ablations), ``speed`` (learning speed),
        ``suites`` (every method on every suite, and the performance profiles).
    """
    rng = np.random.default_rng(seed)
    labels = list(jobs)
    curves = {label: _curves(runs, label, jobs[label]) for label in labels}
    speed = {label: summarize_speed(c, rng) if c else None for label, c in curves.items()}
    _speed_figure(out / SPEED_FIGURE, curves, rng)
    methods = {label: js for label, js in jobs.items() if js}
    methods |= {name: [job] for name, job in planners.items()}
    profiles = _profiles(methods, suites, rng)
    _profile_figure(out / PROFILE_FIGURE, profiles)
    per_suite, suite_rows = _suite_table(methods, suites, rng)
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
    _judge(labels, baseline, jobs, numbers, speed, suites, paper, rng, data, md["claims"])
    if ablation is not None and jobs.get(ablation[0]):
        _ablation(ablation, jobs, numbers, speed, suites, rng, data, md["claims"])
    return data, md


def _ablation(
    ablation: tuple[str, dict[str, str]],
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, dict[str, Any]],
    speed: dict[str, Any],
    suites: Sequence[str],
    rng: np.random.Generator,
    data: dict[str, Any],
    md: list[str],
) -> None:
    """Each shaping variant against the preset it varies: what the changed field does.

    One family: the variants' primary-metric differences, Holm-corrected together; SPL on each
    suite is shown with its interval, not judged.
    """
    reference, variants = ablation
    ref = {"speed": speed[reference], "numbers": numbers[reference], "jobs": jobs[reference]}
    diffs: dict[str, dict[str, Difference]] = {}
    for label in variants:
        if jobs.get(label):
            own = {"speed": speed[label], "numbers": numbers[label], "jobs": jobs[label]}
            diffs[label] = _differences(own, ref, suites, rng)[0]
    primary = {k: d[PRIMARY_METRIC] for k, d in diffs.items()}
    tested = {k: d.p_value for k, d in primary.items() if d is not NOT_TESTED}
    adjusted = holm(tested)
    rows, table = {}, []
    for label, d in diffs.items():
        auc = d[PRIMARY_METRIC]
        p_adj = adjusted.get(label, math.nan)
        if math.isnan(p_adj):
            verdict = "not tested"
        elif p_adj >= ALPHA:
            verdict = "no difference"
        else:
            verdict = "learns faster" if auc.point > 0 else "learns slower"
        spl = {k.split(":")[0]: d[k].interval for k in d if k.endswith(":spl")}
        rows[label] = {
            "changes": variants[label],
            "auc": asdict(auc.interval) | {"p": auc.p_value, "p_holm": p_adj},
            "verdict": verdict,
            "spl": {k: asdict(v) for k, v in spl.items()},
        }
        cells = [f"{v.point:+.3f} [{v.low:+.3f}, {v.high:+.3f}]" for v in spl.values()]
        table.append(
            f"| {label} | {variants[label]} | {auc.point:+.3f} [{auc.low:+.3f}, {auc.high:+.3f}] "
            f"| {auc.p_value:.3f} | {p_adj:.3f} | {verdict} | " + " | ".join(cells) + " |"
        )
    data["ablation"] = {"reference": reference, "variants": rows}
    shown = [s for s in suites if any(f"{s}:spl" in d for d in diffs.values())]
    md.extend(
        [
            "",
            f"## Ablations: each shaping variant against {reference}",
            "",
            f"What one shaping field does: each variant minus {reference}, in the primary metric "
            f"(`{PRIMARY_METRIC}`; the variants' tests Holm-corrected together, at 5%) and in SPL "
            "on each suite (two-level interval, paired by world; not judged).",
            "",
            "| variant | changes | AUC difference [95%] | p | p (Holm) | verdict | "
            + " | ".join(f"SPL on {s} [95%]" for s in shown)
            + " |",
            "| --- | --- | --- | --- | --- | --- | " + " | ".join("---" for _ in shown) + " |",
            *table,
        ]
    )


def _claims_intro() -> list[str]:
    """The verdicts' heading and how they are drawn.

    The committed reports in docs/bench* hold this text: a new wording goes in with them rebuilt.
    """
    return [
        "## Do the paper's claims hold here?",
        "",
        f"Primary metric, named before the runs: `{PRIMARY_METRIC}`, the area under the validation-"
        "success curve over environment steps (from the untrained policy at step 0 to the end of "
        "training), tested at 5%; every other claim is secondary, with Holm's correction over the "
        "family. Intervals: 95% two-level bootstrap (seeds and worlds resampled; worlds shared by "
        "the two presets, paired), 2000 resamples; a per-seed metric (loss, reward, AUC) resamples "
        "seeds. Path length and turning points are compared on the worlds both presets solve; "
        "success, SPL and the BARN score (success x OT / clip(AT, 2 OT, 8 OT)) over every episode "
        "(`train/bench/statistics/inference.py`, `comparable.py`). *holds*: significant in the "
        "paper's direction; *does not hold*: significant against it; *no difference*: not "
        "significant (the interval contains 0). The last column says whether the paper's own "
        "effect lies inside our interval.",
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
    labels: Sequence[str],
    baseline: str,
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, dict[str, Any]],
    speed: dict[str, Any],
    suites: Sequence[str],
    paper: Mapping[str, float],
    rng: np.random.Generator,
    data: dict[str, Any],
    md: list[str],
) -> None:
    """Each preset's verdicts against the baseline, added to ``data["verdicts"]`` and ``md``."""
    b = {"speed": speed[baseline], "numbers": numbers[baseline], "jobs": jobs[baseline]}
    for label in labels:
        if label == baseline or not jobs[label]:
            continue
        a = {"speed": speed[label], "numbers": numbers[label], "jobs": jobs[label]}
        diffs, poi = _differences(a, b, suites, rng)
        claims = [c for c in claims_for(suites, paper) if c.name in diffs]
        judged = verdicts(claims, diffs)
        data["verdicts"][label] = {
            "baseline": baseline,
            "claims": [v.to_dict() for v in judged],
            "per_world": {k: d.per_world for k, d in diffs.items() if ":" in k},
            "probability_of_improvement_spl": poi,
        }
        md.extend(["", f"### {label} against {baseline}", "", verdict_table(judged), ""])
        for suite, p in poi.items():
            md.append(
                f"- P({label} > {baseline}) in SPL on {suite}: {p['point']:.2f} "
                f"[{p['ci95'][0]:.2f}, {p['ci95'][1]:.2f}]"
            )
