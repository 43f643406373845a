"""The benchmark report: our numbers beside the paper's Figures 5-7 and Table 2.

:func:`write_report` reads the job directories that :mod:`p3at_mj_train.bench.stages` wrote under
``OUT/runs/`` (or their committed copy, :mod:`p3at_mj_train.bench.data`) and writes
``OUT/report.md``, ``OUT/report.json`` (every number of the report) and six figures:

* ``fig5_loss.png``: TD loss per training episode, mean over seeds with a 95% bootstrap band;
* ``fig6_reward.png``: episode reward (eq. 5, unshaped) per training episode, likewise;
* ``fig7_paths.png``: the greedy paths of every method in the ``paper`` world (every seed faint,
  the best seed bold) over the map, the A* reference path, start and goal;
* ``suites.png``: success rate per test suite, IQM over seeds with 95% bootstrap intervals;
* ``learning_speed.png`` and ``profiles.png``: validation curves and SPL performance profiles of
  the statistics section (:mod:`p3at_mj_train.bench.statistics.section`);
* ``robustness.png``, only for a benchmark run with ``--perturb``: success and SPL against each
  perturbation, every method on each panel (:mod:`~p3at_mj_train.bench.report.robustness`, whose
  Robustness section the report then has).

Each preset's scores over seeds (interquartile means with percentile-bootstrap intervals) are
:mod:`~p3at_mj_train.bench.report.scores`'s, ``best.pt`` against ``last.pt``
:mod:`~p3at_mj_train.bench.report.checkpoints`'s, the presets against the planners
:mod:`~p3at_mj_train.bench.report.planners`'s, the markdown one function per section
:mod:`~p3at_mj_train.bench.report.sections`'s, the figures :mod:`p3at_mj_train.bench.figures`'s.
The paper's claims are judged against the *baseline*, the first preset without APF shaping (the
first preset if all shape), in the statistics section, for the presets that differ from it in
shaping alone; the shaping and ingredient ablations
(:mod:`p3at_mj_train.bench.statistics.ablation`) follow them.

A benchmark that ran other methods besides the presets (``meta["methods"]``,
:mod:`p3at_mj_train.methods`) has them scored, drawn in Figure 7 and the suites figure, listed in
Table 2, the learning speed and the suite table, and ranked with the presets and the planners on
every suite (:mod:`~p3at_mj_train.bench.report.ranking`); the paper's claims, Figures 5 and 6,
the checkpoints and the planner tests stay the presets'.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj.files import write_text
from p3at_mj.worlds.io import load_worlds
from p3at_mj_train.baselines import BASELINES
from p3at_mj_train.bench.figures import (
    SMOOTH_WINDOW,
    curve_figure,
    path_panels,
    paths_figure,
    suites_figure,
)
from p3at_mj_train.bench.report.checkpoints import checkpoint_numbers
from p3at_mj_train.bench.report.planners import planner_comparisons
from p3at_mj_train.bench.report.ranking import ranking, ranking_lines
from p3at_mj_train.bench.report.robustness import (
    FIGURE as ROBUSTNESS_FIGURE,
)
from p3at_mj_train.bench.report.robustness import (
    load_sweeps,
    robustness_figure,
    robustness_lines,
    robustness_numbers,
)
from p3at_mj_train.bench.report.scores import (
    PAPER,
    apf_numbers,
    finished_jobs,
    load_job,
    pick_ablation,
    pick_baseline,
    pick_ingredients,
    preset_numbers,
    reference,
    shaping_contrasts,
)
from p3at_mj_train.bench.report.sections import ReportInputs, markdown
from p3at_mj_train.bench.statistics.curves import STABLE_BAND, STABLE_WINDOW
from p3at_mj_train.bench.statistics.section import PROFILE_FIGURE, SPEED_FIGURE, statistics_section
from p3at_mj_train.methods import describe, method_of

log = logging.getLogger(__name__)

FIGURES: tuple[str, ...] = (
    "fig5_loss.png",
    "fig6_reward.png",
    "fig7_paths.png",
    "suites.png",
    SPEED_FIGURE,
    PROFILE_FIGURE,
)
"""The figure files of every report, whatever the data."""

BOOTSTRAP_SEED = 0
"""Seed of every bootstrap in the report (the report is a pure function of the runs)."""


def write_report(out: Path, meta: dict[str, Any], runs: Path | None = None) -> Path:
    """Write ``report.md``, ``report.json`` and the figures of a benchmark.

    Args:
        out: The benchmark directory.
        meta: What :func:`p3at_mj_train.bench.benchmark.bench` ran: ``presets``, ``seeds``,
            ``suites``, ``paper_world``, ``jobs`` (results), ``command``, ``total_steps``,
            ``backend``.
        runs: The job directories (default ``out/runs``; ``out/results`` holds their committed
            copy, :mod:`p3at_mj_train.bench.data`).

    Returns:
        The path of ``report.md``.
    """
    runs = runs or out / "runs"
    labels: list[str] = list(meta["presets"])
    methods: list[str] = list(meta.get("methods", []))
    everyone = labels + methods
    suites: list[str] = list(meta["suites"])
    failed = [r for r in meta["jobs"] if not r["ok"]]
    # every file read before anything is written: a damaged one stops the report whole
    jobs, configs, apf_job = finished_jobs(runs, meta, everyone)
    planners = {
        name: load_job(runs / name) for name in BASELINES if (runs / name / "done.json").is_file()
    }
    sweeps = load_sweeps(runs, jobs, planners)
    presets = {label: jobs[label] for label in labels}

    rng = np.random.default_rng(BOOTSTRAP_SEED)
    numbers = {label: preset_numbers(jobs[label], suites, rng) for label in everyone}
    apf = apf_numbers(apf_job, suites)
    baseline = pick_baseline(configs, labels)

    out.mkdir(parents=True, exist_ok=True)
    world = _draw_figures(out, meta, labels, methods, jobs, numbers, apf, apf_job)
    data = {
        "meta": meta,
        "baseline": baseline,
        "paper": PAPER,
        "presets": numbers,
        "apf": apf,
        "reference": reference(world),
        "failed": failed,
        "figures": list(FIGURES),
        "stability_rule": {"window": STABLE_WINDOW, "band": STABLE_BAND},
        "checkpoints": checkpoint_numbers(presets, suites),
    }
    data["planners"] = planner_comparisons(presets, planners, suites)
    paper = {"avg_loss": PAPER["avg_loss"]["change"], "avg_reward": PAPER["avg_reward_change"]}
    ablation = pick_ablation(configs, labels)
    statistics, statistics_md = statistics_section(
        out,
        runs,
        jobs,
        planners,
        numbers,
        baseline,
        suites,
        paper,
        BOOTSTRAP_SEED,
        ablation,
        shaping_contrasts(configs, labels, baseline),
        pick_ingredients(configs, labels),
    )
    data["statistics"] = statistics
    kinds = {lb: "preset" for lb in labels} | {lb: "method" for lb in methods}
    kinds |= {name: "planner" for name in planners}
    if methods:
        ranked = ranking(statistics["per_suite"], kinds, jobs, suites)
        about = {lb: _about(lb, jobs[lb]) for lb in methods}
        data["ranking"], data["methods"] = ranked, about
        statistics_md["ranking"] = ranking_lines(ranked, list(about.values()))
    if sweeps:  # a benchmark without sweeps has neither the section nor its figure
        robust = robustness_numbers(sweeps, kinds, BOOTSTRAP_SEED)
        data["robustness"], data["figures"] = robust, [*FIGURES, ROBUSTNESS_FIGURE]
        robustness_figure(out / ROBUSTNESS_FIGURE, robust)
        statistics_md["robustness"] = robustness_lines(robust)
    text = json.dumps(data, indent=2, default=_json_default) + "\n"
    write_text(out / "report.json", text, "the report's data")
    inputs = ReportInputs(
        meta, labels, suites, numbers, apf, baseline, failed, configs, data, statistics_md, methods
    )
    path = out / "report.md"
    write_text(path, "\n".join(markdown(inputs)) + "\n", "the report")
    return path


def _about(label: str, jobs: list[dict[str, Any]]) -> str:
    """The report's line on a method, from what its jobs recorded."""
    method = method_of(jobs[0]["job"].get("method")) if jobs else None
    return describe(label, method) if method else f"{label}: no finished job"


def _draw_figures(
    out: Path,
    meta: dict[str, Any],
    labels: list[str],
    methods: list[str],
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, Any],
    apf: dict[str, Any] | None,
    apf_job: dict[str, Any] | None,
) -> Any:
    """Draw the four figures; returns the paper world (None when it cannot be loaded).

    Figures 5 and 6 are the presets' (the DQN's TD loss, the paper's figures); Figure 7 and the
    suites figure show the methods too.
    """
    fig_rng = np.random.default_rng(BOOTSTRAP_SEED)
    loss_curves = {lb: [j["curves"].get("loss", np.zeros(0)) for j in jobs[lb]] for lb in labels}
    reward_curves = {
        lb: [j["curves"].get("reward", np.zeros(0)) for j in jobs[lb]] for lb in labels
    }
    curve_figure(
        out / FIGURES[0],
        loss_curves,
        {lb: numbers[lb]["loss_stable"]["iqm"] for lb in labels},
        "TD loss (moving average)",
        f"Figure 5: TD loss ({SMOOTH_WINDOW}-episode average), mean and 95% band over seeds\n"
        "dashed: stable episode (IQM over seeds)",
        fig_rng,
    )
    curve_figure(
        out / FIGURES[1],
        reward_curves,
        {lb: numbers[lb]["reward_stable"]["iqm"] for lb in labels},
        "episode reward, eq. 5 (moving average)",
        f"Figure 6: reward ({SMOOTH_WINDOW}-episode average), mean and 95% band over seeds\n"
        "dashed: stable episode (IQM over seeds)",
        fig_rng,
    )
    try:
        world = load_worlds(meta["paper_world"])[0]
    except Exception as exc:  # the figure is drawn without a map rather than not at all
        log.warning("cannot load the paper world %s: %s", meta["paper_world"], exc)
        world = None
    paths_figure(out / FIGURES[2], world, path_panels(labels + methods, jobs, numbers, apf_job))
    suites_figure(out / FIGURES[3], numbers, apf, list(meta["suites"]))
    return world


def _json_default(value: Any) -> Any:
    if isinstance(value, np.integer | np.floating):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


__all__ = ["BOOTSTRAP_SEED", "FIGURES", "write_report"]
