"""The report's markdown, one function per section, from the numbers the report computed.

:func:`markdown` joins the sections in order: the introduction, the verdicts on the paper's claims
and the learning speed (both written by :mod:`p3at_mj_train.bench.statistics.section`), Figures 5
and 6, Figure 7 and Table 2, the suites, and the runs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

from p3at_mj.reward import RewardConfig
from p3at_mj.robot import NUM_RAYS
from p3at_mj_train.bench.report.checkpoints import (
    CHECKPOINT_TEXT,
    NOT_EVALUATED,
    NOT_EVALUATED_TEXT,
    checkpoint_table,
)
from p3at_mj_train.bench.report.planners import PLANNER_TEXT, planner_table
from p3at_mj_train.bench.report.scores import PAPER, changes, shaping_contrasts
from p3at_mj_train.bench.statistics.curves import STABLE_BAND, STABLE_WINDOW
from p3at_mj_train.config import TrainConfig, preset_diff

# --- markdown -------------------------------------------------------------------------------------


def _fmt(value: Any, kind: str = "f3") -> str:
    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "-"
    if kind == "pct":
        return f"{100 * value:.1f}%"
    if kind == "int":
        return f"{value:.0f}"
    return f"{value:.{kind[1:]}f}"


def _score_cell(score: dict[str, Any] | None, kind: str = "f3") -> str:
    if not score or score.get("iqm") is None:
        return "-"
    text = _fmt(score["iqm"], kind)
    if score.get("ci95") and score["n"] > 1:
        lo, hi = score["ci95"]
        text += f" [{_fmt(lo, kind)}, {_fmt(hi, kind)}]"
    return text


def _stable_cell(numbers: dict[str, Any], curve: str) -> str:
    cell = _score_cell(numbers[f"{curve}_stable"], "f0")
    return f"{cell} ({numbers[f'{curve}_stable_seeds']}/{len(numbers['seeds'])} seeds stable)"


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join(" --- " for _ in header) + "|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return lines


def _paper_label(label: str, baseline: str | None) -> str:
    return "classic" if label == baseline else "improved"


@dataclass
class ReportInputs:
    """What the report's sections are written from."""

    meta: dict[str, Any]
    labels: list[str]
    suites: list[str]
    numbers: dict[str, Any]
    apf: dict[str, Any] | None
    baseline: str | None
    failed: list[dict[str, Any]]
    configs: dict[str, dict[str, Any]]
    data: dict[str, Any]
    statistics: dict[str, list[str]]
    """The markdown parts of :func:`p3at_mj_train.bench.statistics.section.statistics_section`
    (and ``ranking``, :func:`p3at_mj_train.bench.report.ranking.ranking_lines`, with methods;
    ``robustness``, :func:`p3at_mj_train.bench.report.robustness.robustness_lines`, with
    sweeps)."""
    methods: list[str] = field(default_factory=list)
    """Labels of the methods besides the presets (:mod:`p3at_mj_train.methods`)."""


def _out_of_distribution(r: ReportInputs) -> str | None:
    """A caveat naming the presets whose training worlds never put start and goal this far apart.

    A preset training on procedural worlds of a difficulty draws start-goal distances up to that
    difficulty's ``max_start_goal``; one training on a fixed world or suite is not judged.
    """
    from p3at_mj.worlds.generator import config_for

    distance = r.data["reference"].get("start_goal_distance")
    if distance is None:
        return None
    outside = [
        f"{lb} (at most {config_for(cfg['difficulty']).max_start_goal:g} m)"
        for lb, cfg in r.configs.items()
        if not cfg.get("world") and config_for(cfg["difficulty"]).max_start_goal < distance
    ]
    if not outside:
        return None
    return (
        f"**Out of distribution:** start and goal are {distance:.1f} m apart here, farther than "
        f"any training world of {', '.join(outside)}; the paper world tests generalisation, not "
        "the training task."
    )


def markdown(r: ReportInputs) -> list[str]:
    """The lines of ``report.md``, section by section."""
    sections = (
        _intro,
        _claims_section,
        _speed_section,
        _figure5_section,
        _figure6_section,
        _paths_section,
        _ranking_section,
        _suites_section,
        _checkpoints_section,
        _planners_section,
        _robustness_section,
        _runs_section,
    )
    return [line for section in sections for line in section(r)]


def _title(labels: Sequence[str], methods: Sequence[str]) -> str:
    """The paper's comparison where both its presets ran, else the presets' and methods' names."""
    names = {label.removeprefix("paper-") for label in labels}
    if {"classic", "improved"} <= names:
        return "classic vs improved DQN"
    return ", ".join([*labels, *methods]) or "no preset"


def _intro(r: ReportInputs) -> list[str]:
    """The title, what ran, and how the presets differ."""
    meta, labels, suites, numbers = r.meta, r.labels, r.suites, r.numbers
    baseline, configs = r.baseline, r.configs
    n_done = {lb: len(numbers[lb]["seeds"]) for lb in labels + r.methods}
    md = [
        f"# Benchmark report: {_title(labels, r.methods)}",
        "",
        f"Command: `{meta['command']}`",
        "",
        f"Presets {', '.join(labels) or 'none'}"
        f"{'; methods ' + ', '.join(r.methods) if r.methods else ''}; {meta['seeds']} seeds each "
        f"({', '.join(f'{lb}: {n} finished' for lb, n in n_done.items())}); "
        f"{meta['total_steps']} training steps per run; evaluated on {', '.join(suites)} and in "
        f"the `{meta['paper_world']}` world. Scores over seeds are interquartile means (IQM) with "
        "95% percentile-bootstrap intervals in brackets (Agarwal et al. 2021). Baseline for the "
        f"paper's claims: **{baseline or 'none (no preset)'}**.",
        "",
    ]
    if baseline and configs.get(baseline):
        base_cfg = TrainConfig.from_dict(configs[baseline])
        for label in labels:
            if label != baseline and configs.get(label):
                diff = preset_diff(base_cfg, TrainConfig.from_dict(configs[label]))
                shown = changes(diff) or "nothing"
                md.append(f"{label} differs from {baseline} in: {shown}.")
        judged = shaping_contrasts(configs, labels, baseline)
        others = [lb for lb in labels if lb not in judged and configs.get(lb)]
        if others:
            md.append(
                f"Not judged on the paper's claims, since they differ from {baseline} in more "
                f"than shaping: {', '.join(others)} (described in the tables, and tested in an "
                "ablation below where the benchmark holds one)."
            )
        md.append("")
    if r.methods:
        md += [
            f"Other methods, on the same seeds, training worlds, step budget and suites: "
            f"{', '.join(r.methods)} (*Methods ranked* below); the paper's claims compare the "
            "presets alone.",
            "",
        ]
    return md


def _ranking_section(r: ReportInputs) -> list[str]:
    """Every method ranked on each suite (only when the benchmark ran methods)."""
    return r.statistics.get("ranking", [])


def _claims_section(r: ReportInputs) -> list[str]:
    """The verdict on each claim: differences with two-level intervals, Holm-corrected."""
    return r.statistics["claims"]


def _speed_section(r: ReportInputs) -> list[str]:
    """Learning speed: area under the validation curve, steps and seconds to 80% and 90%."""
    return r.statistics["speed"]


def _figure_section(
    r: ReportInputs,
    figure: int,
    title: str,
    image: str,
    columns: Sequence[str],
    row: Callable[[str, str], list[str]],
) -> list[str]:
    """A figure's heading, image and table: one row per preset (``row(label, paper_label)``)."""
    return [
        f"## Figure {figure}: {title}",
        "",
        f"![Figure {figure}: {image}](fig{figure}_{image}.png)",
        "",
        *_table(["method", *columns], [row(lb, _paper_label(lb, r.baseline)) for lb in r.labels]),
        "",
    ]


def _figure5_section(r: ReportInputs) -> list[str]:
    """Figure 5: the training loss, ours beside the paper's."""
    numbers = r.numbers
    return _figure_section(
        r,
        5,
        "training loss",
        "loss",
        ["average loss", "stable from episode", "paper average loss", "paper stable from"],
        lambda lb, paper: [
            lb,
            _score_cell(numbers[lb]["avg_loss"], "f4"),
            _stable_cell(numbers[lb], "loss"),
            str(PAPER["avg_loss"][paper]),
            str(PAPER["loss_stable"][paper]),
        ],
    )


def _figure6_section(r: ReportInputs) -> list[str]:
    """Figure 6: the episode reward, and the stability rule."""
    numbers = r.numbers
    md = _figure_section(
        r,
        6,
        "average reward",
        "reward",
        ["average episode reward", "stable from episode", "episodes trained", "paper stable from"],
        lambda lb, paper: [
            lb,
            _score_cell(numbers[lb]["avg_reward"], "f2"),
            _stable_cell(numbers[lb], "reward"),
            _score_cell(numbers[lb]["episodes"], "f0"),
            str(PAPER["reward_stable"][paper]),
        ],
    )
    md += [
        "Figures 5 and 6 as the paper draws them, described, not judged: the verdicts on the "
        "average loss and reward are in *Do the paper's claims hold here?* (intervals over seeds "
        "with Holm's correction), and the paper's episodes to convergence are measured there as "
        "learning speed on validation worlds (the stability rule below is kept for comparison "
        "with the paper's figures; on noisy curves it reads a late dip as instability).",
        "",
        f"Stability rule: each seed's curve is smoothed with a trailing moving average of "
        f"{STABLE_WINDOW} episodes; it is stable from the first episode after which the "
        f"smoothed curve stays within {STABLE_BAND:.0%} of its range (max - min) of its "
        f"final value, and has stayed there for at least {STABLE_WINDOW} episodes; a seed "
        "whose curve is never stable counts as its number of episodes (a lower bound). The "
        "average loss is the mean TD loss over the episodes after learning starts (the improved "
        "method's is on shaped rewards, as in the paper); the reward is eq. 5 unshaped.",
        "",
    ]
    return md


def _paths_section(r: ReportInputs) -> list[str]:
    """Figure 7 and Table 2: paths, lengths and turning points in the paper world."""
    meta, labels, numbers, apf = r.meta, r.labels, r.numbers, r.apf
    baseline = r.baseline
    md: list[str] = []
    ref = r.data["reference"]
    md += [
        f"## Figure 7: paths in the `{meta['paper_world']}` world",
        "",
        *([note, ""] if (note := _out_of_distribution(r)) else []),
        "![Figure 7: paths](fig7_paths.png)",
        "",
        "Greedy rollouts of each seed's `best.pt` (faint; the best seed, by mean SPL over the "
        "test suites, bold; x: collision), the APF planner, and the A* reference (dotted).",
        "",
        "## Table 2: path length and turning points",
        "",
        *([note, ""] if (note := _out_of_distribution(r)) else []),
        f"In the `{meta['paper_world']}` world (A* reference: {_fmt(ref['length'], 'f3')} m, "
        f"{_fmt(ref['turning_points'], 'int')} turning points; paper: {PAPER['path_length']} m "
        "for every method). Path length and turning points over the seeds that reach the goal; "
        "a collision is the rule under *Suites*.",
        "",
    ]
    rows = []
    for lb in labels + r.methods:
        pw = numbers[lb]["paper_world"]
        paper_tp = (
            "-"
            if lb in r.methods
            else PAPER["turning_points"]["proposed"]
            if _paper_label(lb, baseline) == ("improved")
            else "5 (Ref. [25]), 7 (Ref. [26])"
        )
        rows.append(
            [
                lb,
                f"{pw['successes']}/{len(numbers[lb]['seeds'])}",
                _score_cell(pw["path_length"], "f3"),
                _score_cell(pw["turning_points"], "f1"),
                _score_cell(pw["time_to_goal"], "f1"),
                "-" if lb in r.methods else str(PAPER["path_length"]),
                str(paper_tp),
            ]
        )
    if apf and apf["paper_world"]:
        ep = apf["paper_world"]
        ok = ep["outcome"] == "success"
        rows.append(
            [
                "APF",
                f"{int(ok)}/1",
                _fmt(ep["path_length"] if ok else None, "f3"),
                _fmt(ep["turning_points"] if ok else None, "int"),
                _fmt(ep["time_to_goal"], "f1"),
                "-",
                "-",
            ]
        )
    md += _table(
        [
            "method",
            "reach goal",
            "path length (m)",
            "turning points",
            "time to goal (s)",
            "paper length",
            "paper turning points",
        ],
        rows,
    )
    md.append("")
    return md


def scoring_rules() -> str:
    """How an episode is scored: the collision rule, success, SPL and how far to trust it."""
    rules = RewardConfig()
    return " ".join(
        [
            "How an episode is scored. *Collision*: the chassis touches an obstacle, or any of",
            f"the {NUM_RAYS} rays reads less than d_o = {rules.d_o:g} m from the lidar at the",
            "robot's centre, so a pass that comes that close counts as a collision though",
            "nothing touched. *Success*: the goal comes within",
            f"d_g = {rules.d_g:g} m first. *SPL* (Anderson et al. 2018):",
            "success x l / max(p, l), with p the driven path and l the world's A* reference",
            "length (on the grid inflated by the robot's radius, string-pulled, to the goal",
            "itself); a failure scores 0. It leans optimistic: a success ends within d_g of the",
            "goal while the reference runs to it, so a path up to d_g shorter than its",
            "reference scores 1, and it weighs length alone, not time (the BARN score counts",
            "time). It also leans the other way: the reference's corners are sharp, and a robot",
            "that turns on arcs cannot follow them, so even a faultless run scores below 1.",
        ]
    )


def _suites_section(r: ReportInputs) -> list[str]:
    """Every method on every suite, planners included, and the SPL performance profiles."""
    return [
        "## Suites",
        "",
        "![success per suite](suites.png)",
        "",
        scoring_rules(),
        "",
        *r.statistics["suites"],
        "",
    ]


def _checkpoints_section(r: ReportInputs) -> list[str]:
    """Each preset's suites on ``best.pt`` and on ``last.pt``, and the gap."""
    header, rows = checkpoint_table(r.data["checkpoints"], r.labels, r.suites)
    missing = any(NOT_EVALUATED in row for row in rows)
    return [
        "## Checkpoints: best.pt against last.pt",
        "",
        CHECKPOINT_TEXT,
        "",
        *_table(header, rows),
        "",
        *([NOT_EVALUATED_TEXT, ""] if missing else []),
    ]


def _planners_section(r: ReportInputs) -> list[str]:
    """The DQN presets against the planners, one family of tests."""
    numbers = r.data["planners"]
    if not numbers["tests"]:
        return []
    header, rows = planner_table(numbers)
    return [
        "## The DQN presets against the planners",
        "",
        PLANNER_TEXT + f" The family holds {numbers['family']} tests.",
        "",
        *_table(header, rows),
        "",
    ]


def _robustness_section(r: ReportInputs) -> list[str]:
    """Success and SPL under each perturbation (only when the jobs ran robustness sweeps)."""
    return r.statistics.get("robustness", [])


def _runs_section(r: ReportInputs) -> list[str]:
    """The jobs: status, wall time, errors, logs; training speed."""
    meta, labels, numbers, failed = r.meta, r.labels, r.numbers, r.failed
    md: list[str] = []
    md += ["## Runs", ""]
    job_rows = []
    for job in meta["jobs"]:
        status = (
            "skipped (done before)" if job.get("skipped") else ("ok" if job["ok"] else "FAILED")
        )
        job_rows.append(
            [
                job["name"],
                status,
                _fmt(job.get("wall_s") or None, "f0"),
                job.get("error") or "",
                f"`{job['log']}`" if job.get("log") else "",
            ]
        )
    md += _table(["job", "status", "wall (s)", "error", "log"], job_rows)
    md.append("")
    if failed:
        md += [
            f"**{len(failed)} job(s) failed**; their seeds are left out of every number above.",
            "",
        ]
    md += [
        "Per job: training steps per second (IQM over seeds): "
        + ", ".join(
            f"{lb} {_score_cell(numbers[lb]['steps_per_s'], 'f0')}" for lb in labels + r.methods
        )
        + f". Bench wall time this invocation: {meta['wall_s']:.0f} s.",
        "",
    ]
    return md


__all__ = ["ReportInputs", "markdown"]
