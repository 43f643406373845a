"""The benchmark report: our numbers beside the paper's Figures 5-7 and Table 2.

:func:`write_report` reads the job directories that :mod:`p3at_mj_train.bench` wrote under
``OUT/runs/`` and writes ``OUT/report.md``, ``OUT/report.json`` (every number of the report) and
four figures:

* ``fig5_loss.png``: TD loss per training episode, mean over seeds with a 95% bootstrap band;
* ``fig6_reward.png``: episode reward (eq. 5, unshaped) per training episode, likewise;
* ``fig7_paths.png``: the greedy paths of every method in the ``paper`` world (every seed faint,
  the best seed bold) over the map, the A* reference path, start and goal;
* ``suites.png``: success rate per test suite, IQM over seeds with 95% bootstrap intervals;
* ``learning_speed.png`` and ``profiles.png``: validation curves and SPL performance profiles of
  the statistics section (:mod:`p3at_mj_train.bench_stats`).

Scores over seeds are interquartile means with percentile-bootstrap intervals
(:mod:`p3at_mj_train.stats`). The paper's claims are checked against the *baseline*, the first
preset without APF shaping (the first preset if all shape), and each other preset: a claim holds
when the 95% bootstrap interval of the relative change lies wholly on the paper's side of zero, does
not hold when it lies wholly on the other side, and is unsettled otherwise.
"""

from __future__ import annotations

import csv
import json
import logging
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj import trajectory
from p3at_mj.worlds.geometry import world_outline
from p3at_mj.worlds.io import load_worlds
from p3at_mj_train import stats
from p3at_mj_train.baselines import BASELINES
from p3at_mj_train.bench_stats import PROFILE_FIGURE, SPEED_FIGURE, statistics_section
from p3at_mj_train.config import SHAPING_FIELDS, TrainConfig, preset_diff
from p3at_mj_train.figures import COLOURS, figure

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

SMOOTH_WINDOW = stats.STABLE_WINDOW
"""Episodes in the moving average of the plotted curves."""

PAPER: dict[str, Any] = {
    "avg_loss": {"classic": 0.178, "improved": 0.112, "change": -0.3687},
    "avg_reward_change": 0.1296,
    "loss_stable": {"classic": 270, "improved": 200},
    "reward_stable": {"classic": 300, "improved": 200},
    "path_length": 28.627,
    "turning_points": {"Ref. [25]": 5, "Ref. [26]": 7, "proposed": 4},
}
"""The paper's numbers (section 4.2-4.3, Table 2)."""

SUITE_METRICS: tuple[tuple[str, str, str], ...] = (
    ("success_rate", "success", "pct"),
    ("collision_rate", "collision", "pct"),
    ("spl", "SPL", "f3"),
    ("time_to_goal", "time to goal (s)", "f1"),
    ("path_length", "path length (m)", "f2"),
    ("turning_points", "turning points", "f1"),
)
"""Metrics of :func:`p3at_mj_train.evaluate.summarize` shown per suite: key, label, format."""


# --- reading the jobs -----------------------------------------------------------------------------


def _read_json(path: Path) -> Any:
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def _read_curves(path: Path) -> dict[str, np.ndarray]:
    if not path.is_file():
        return {}
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    out: dict[str, np.ndarray] = {}
    for key in ("episode", "step", "reward", "loss"):
        out[key] = np.array(
            [float(r[key]) if r.get(key) not in (None, "") else np.nan for r in rows]
        )
    return out


def load_job(directory: Path) -> dict[str, Any]:
    """Everything a finished job wrote that the report uses.

    Returns:
        ``{"job", "done", "summary", "curves", "eval": {suite: metrics}, "paper"}`` (missing
        parts empty or None).
    """
    evals = {}
    if (directory / "eval").is_dir():
        for f in sorted((directory / "eval").glob("*.json")):
            data = _read_json(f)
            if data is not None:
                evals[f.stem] = data
    return {
        "job": _read_json(directory / "job.json"),
        "done": _read_json(directory / "done.json"),
        "summary": _read_json(directory / "run" / "summary.json"),
        "curves": _read_curves(directory / "run" / "curves.csv"),
        "eval": evals,
        "paper": _read_json(directory / "paper.json"),
    }


# --- numbers --------------------------------------------------------------------------------------


def _score(values: Sequence[float | None], rng: np.random.Generator) -> dict[str, Any]:
    """IQM, mean and 95% bootstrap interval of the IQM over the finite values."""
    finite = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not finite:
        return {"per_seed": list(values), "n": 0, "iqm": None, "mean": None, "ci95": None}
    lo, hi = stats.bootstrap_ci(finite, rng)
    return {
        "per_seed": list(values),
        "n": len(finite),
        "iqm": stats.iqm(finite),
        "mean": float(np.mean(finite)),
        "ci95": [lo, hi],
    }


def _nanmean(x: np.ndarray) -> float | None:
    x = x[np.isfinite(x)]
    return float(x.mean()) if len(x) else None


def _agg(metrics: dict[str, Any] | None, key: str) -> float | None:
    if not metrics:
        return None
    value = metrics.get("aggregate", {}).get(key, {}).get("mean")
    return None if value is None else float(value)


def _stable(curve: np.ndarray) -> float | None:
    """The stable episode of a curve; a curve never stable counts as its length (censored)."""
    if not len(curve):
        return None
    at = stats.stable_episode(curve)
    return float(len(curve) if at is None else at)


def preset_numbers(
    jobs: list[dict[str, Any]], suites: Sequence[str], rng: np.random.Generator
) -> dict[str, Any]:
    """The scores of one preset over its finished seeds.

    Args:
        jobs: :func:`load_job` of each finished seed, in seed order.
        suites: Suite keys.
        rng: Bootstrap source.

    Returns:
        Average loss and reward, stable episodes, per-suite metrics, paper-world results.
    """
    seeds = [j["job"]["seed"] for j in jobs]
    losses = [j["curves"].get("loss", np.zeros(0)) for j in jobs]
    rewards = [j["curves"].get("reward", np.zeros(0)) for j in jobs]
    out: dict[str, Any] = {
        "seeds": seeds,
        "avg_loss": _score([_nanmean(c) for c in losses], rng),
        "avg_reward": _score([_nanmean(c) for c in rewards], rng),
        "loss_stable": _score([_stable(c) for c in losses], rng),
        "reward_stable": _score([_stable(c) for c in rewards], rng),
        "loss_stable_seeds": sum(stats.stable_episode(c) is not None for c in losses),
        "reward_stable_seeds": sum(stats.stable_episode(c) is not None for c in rewards),
        "episodes": _score([len(c) for c in rewards], rng),
        "steps_per_s": _score([(j["summary"] or {}).get("steps_per_s") for j in jobs], rng),
        "suites": {},
    }
    for key in suites:
        out["suites"][key] = {
            m: _score([_agg(j["eval"].get(key), m) for j in jobs], rng) for m, _, _ in SUITE_METRICS
        }
    papers = [j["paper"]["episode"] if j["paper"] else None for j in jobs]
    ok = [p is not None and p["outcome"] == "success" for p in papers]
    reached = [p if o else None for p, o in zip(papers, ok, strict=True)]

    def of(key: str) -> list[float | None]:
        return [None if p is None or p[key] is None else float(p[key]) for p in reached]

    out["paper_world"] = {
        "outcomes": [p["outcome"] if p else None for p in papers],
        "successes": int(sum(ok)),
        "path_length": _score(of("path_length"), rng),
        "turning_points": _score(of("turning_points"), rng),
        "time_to_goal": _score(of("time_to_goal"), rng),
    }

    # Best seed: highest mean SPL over the suites, then paper-world success, then lowest seed.
    def merit(i: int) -> tuple[float, int, int]:
        spl = [_agg(jobs[i]["eval"].get(k), "spl") for k in suites]
        finite = [s for s in spl if s is not None]
        return (float(np.mean(finite)) if finite else -1.0, int(ok[i]), -seeds[i])

    out["best_seed"] = seeds[max(range(len(jobs)), key=merit)] if jobs else None
    return out


def apf_numbers(job: dict[str, Any] | None, suites: Sequence[str]) -> dict[str, Any] | None:
    """The APF planner's numbers (one deterministic run: no seeds)."""
    if job is None:
        return None
    episode = job["paper"]["episode"] if job["paper"] else None
    return {
        "suites": {
            k: {m: _agg(job["eval"].get(k), m) for m, _, _ in SUITE_METRICS} for k in suites
        },
        "paper_world": episode,
    }


def pick_baseline(configs: dict[str, dict[str, Any]], labels: Sequence[str]) -> str | None:
    """The first preset without APF shaping, else the first preset."""
    for label in labels:
        cfg = configs.get(label)
        if cfg is not None and float(cfg.get("apf_rate_start", 0.0)) == 0.0:
            return label
    return labels[0] if labels else None


def _changes(diff: dict[str, tuple[Any, Any]]) -> str:
    """``"field a -> b, ..."`` of a :func:`~p3at_mj_train.config.preset_diff`."""
    return ", ".join(f"{k} {a} -> {b}" for k, (a, b) in diff.items())


def pick_ablation(
    configs: dict[str, dict[str, Any]], labels: Sequence[str]
) -> tuple[str, dict[str, str]] | None:
    """The shaping ablation a benchmark holds, if any.

    The reference is the first preset with APF shaping; its variants are the later shaped
    presets that differ from it in shaping fields alone
    (:data:`p3at_mj_train.config.SHAPING_FIELDS`).

    Returns:
        ``(reference, {variant: "field a -> b, ..."})``, or None when there is no variant.
    """
    shaped = [
        lb for lb in labels if configs.get(lb) and float(configs[lb].get("apf_rate_start", 0.0))
    ]
    if len(shaped) < 2:
        return None
    ref = TrainConfig.from_dict(configs[shaped[0]])
    variants = {}
    for label in shaped[1:]:
        diff = preset_diff(ref, TrainConfig.from_dict(configs[label]))
        ignored = ("seed", "total_steps", "schedule_steps")
        changed = {k: v for k, v in diff.items() if k not in ignored}
        if changed and set(changed) <= SHAPING_FIELDS:
            variants[label] = _changes(changed)
    return (shaped[0], variants) if variants else None


# --- figures --------------------------------------------------------------------------------------


def _curve_figure(
    path: Path,
    curves: dict[str, list[np.ndarray]],
    stable: dict[str, float | None],
    ylabel: str,
    title: str,
    rng: np.random.Generator,
) -> None:
    fig = figure()
    ax = fig.add_subplot(1, 1, 1)
    drawn = False
    for i, (label, runs) in enumerate(curves.items()):
        smooth = [stats.moving_average(c, SMOOTH_WINDOW) for c in runs if len(c)]
        if not smooth:
            continue
        mean, lo, hi = stats.curve_band(smooth, rng)
        x = np.arange(len(mean))
        colour = COLOURS[i % len(COLOURS)]
        ax.plot(x, mean, color=colour, lw=1.5, label=f"{label} ({len(smooth)} seeds)")
        ax.fill_between(x, lo, hi, color=colour, alpha=0.2, lw=0)
        at = stable.get(label)
        if at is not None and math.isfinite(at):
            ax.axvline(at, color=colour, ls="--", lw=1)
        drawn = True
    if not drawn:
        ax.text(0.5, 0.5, "no finished runs", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("training episode")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    if drawn:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)


def _paths_figure(path: Path, world: Any, panels: list[dict[str, Any]]) -> None:
    from matplotlib.patches import Polygon, Rectangle

    n = max(len(panels), 1)
    fig = figure(4.2 * n, 5.0)
    for i in range(n):
        ax = fig.add_subplot(1, n, i + 1)
        if world is not None:
            xmin, ymin, xmax, ymax = world.arena
            ax.add_patch(
                Rectangle((xmin, ymin), xmax - xmin, ymax - ymin, fill=False, lw=2, ec="#555555")
            )
            for obstacle in world.obstacles:
                colour = "#666677" if obstacle.role == "wall" else "#a0826d"
                ax.add_patch(Polygon(world_outline(obstacle), closed=True, fc=colour, lw=0))
            if world.reference_path:
                xs, ys = zip(*world.reference_path, strict=True)
                ax.plot(xs, ys, ":", color="black", lw=1.2, label="A*")
            ax.plot([world.start[0]], [world.start[1]], "o", color="#2ca02c", ms=7)
            ax.plot([world.goal[0]], [world.goal[1]], "*", color="#d62728", ms=12)
            ax.set_xlim(xmin - 0.5, xmax + 0.5)
            ax.set_ylim(ymin - 0.5, ymax + 0.5)
        if i >= len(panels):
            ax.set_title("no finished runs", fontsize=9)
            continue
        panel = panels[i]
        colour = COLOURS[i % len(COLOURS)]
        for run in panel["runs"]:
            xy = np.asarray(run["path"], dtype=np.float64).reshape(-1, 2)
            if not len(xy):
                continue
            best = run["best"]
            ax.plot(
                xy[:, 0],
                xy[:, 1],
                "-",
                color=colour,
                lw=2.0 if best else 0.8,
                alpha=1.0 if best else 0.35,
            )
            if run["outcome"] == "collision":
                ax.plot([xy[-1, 0]], [xy[-1, 1]], "x", color=colour, ms=7 if best else 4)
        ax.set_title(panel["title"], fontsize=8)
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
    fig.tight_layout()
    fig.savefig(path)


def _suites_figure(
    path: Path, numbers: dict[str, Any], apf: dict[str, Any] | None, suites: Sequence[str]
) -> None:
    fig = figure(max(5.0, 1.8 * len(suites) + 2), 3.6)
    ax = fig.add_subplot(1, 1, 1)
    methods = list(numbers) + (["apf"] if apf else [])
    width = 0.8 / max(len(methods), 1)
    x = np.arange(len(suites))
    for i, label in enumerate(methods):
        values: list[float] = []
        errs: list[list[float]] = [[], []]
        for key in suites:
            if label == "apf":
                v = (apf or {})["suites"][key]["success_rate"]
                lo = hi = v
            else:
                s = numbers[label]["suites"][key]["success_rate"]
                v = s["iqm"]
                lo, hi = s["ci95"] if s["ci95"] else (v, v)
            v = float("nan") if v is None else v
            values.append(v)
            errs[0].append(0.0 if lo is None or not math.isfinite(v) else v - lo)
            errs[1].append(0.0 if hi is None or not math.isfinite(v) else hi - v)
        colour = "#7f7f7f" if label == "apf" else COLOURS[i % len(COLOURS)]
        ax.bar(
            x + (i - (len(methods) - 1) / 2) * width,
            values,
            width,
            yerr=errs,
            capsize=3,
            color=colour,
            label=label,
        )
    ax.set_xticks(x, list(suites))
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate (IQM over seeds)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(path)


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


def write_report(out: Path, meta: dict[str, Any], runs: Path | None = None) -> Path:
    """Write ``report.md``, ``report.json`` and the figures of a benchmark.

    Args:
        out: The benchmark directory.
        meta: What :func:`p3at_mj_train.bench.bench` ran: ``presets``, ``seeds``, ``suites``,
            ``paper_world``, ``jobs`` (results), ``command``, ``total_steps``, ``backend``.
        runs: The job directories (default ``out/runs``; ``out/results`` holds their committed
            copy, :mod:`p3at_mj_train.bench_data`).

    Returns:
        The path of ``report.md``.
    """
    out.mkdir(parents=True, exist_ok=True)
    runs = runs or out / "runs"
    labels: list[str] = list(meta["presets"])
    suites: list[str] = list(meta["suites"])
    failed = [r for r in meta["jobs"] if not r["ok"]]
    jobs, configs, apf_job = _finished_jobs(runs, meta, labels)

    rng = np.random.default_rng(BOOTSTRAP_SEED)
    numbers = {label: preset_numbers(jobs[label], suites, rng) for label in labels}
    apf = apf_numbers(apf_job, suites)
    baseline = pick_baseline(configs, labels)

    world = _draw_figures(out, meta, labels, jobs, numbers, apf, apf_job)
    data = {
        "meta": meta,
        "baseline": baseline,
        "paper": PAPER,
        "presets": numbers,
        "apf": apf,
        "reference": _reference(world),
        "failed": failed,
        "figures": list(FIGURES),
        "stability_rule": {"window": stats.STABLE_WINDOW, "band": stats.STABLE_BAND},
    }
    planners = {
        name: load_job(runs / name) for name in BASELINES if (runs / name / "done.json").is_file()
    }
    paper = {"avg_loss": PAPER["avg_loss"]["change"], "avg_reward": PAPER["avg_reward_change"]}
    ablation = pick_ablation(configs, labels)
    data["statistics"], statistics_md = statistics_section(
        out, runs, jobs, planners, numbers, baseline, suites, paper, BOOTSTRAP_SEED, ablation
    )
    (out / "report.json").write_text(json.dumps(data, indent=2, default=_json_default) + "\n")
    inputs = _Inputs(
        meta, labels, suites, numbers, apf, baseline, failed, configs, data, statistics_md
    )
    path = out / "report.md"
    path.write_text("\n".join(_markdown(inputs)) + "\n")
    return path


def _finished_jobs(
    runs: Path, meta: dict[str, Any], labels: list[str]
) -> tuple[dict[str, list[dict[str, Any]]], dict[str, dict[str, Any]], dict[str, Any] | None]:
    """The finished jobs per preset, each preset's configuration, and the APF job (or None)."""
    results = {r["name"]: r for r in meta["jobs"]}
    jobs: dict[str, list[dict[str, Any]]] = {label: [] for label in labels}
    configs: dict[str, dict[str, Any]] = {}
    for label in labels:
        for seed in range(int(meta["seeds"])):
            name = f"{label}-s{seed}"
            d = runs / name
            if name in results and results[name]["ok"] and (d / "done.json").is_file():
                job = load_job(d)
                jobs[label].append(job)
                configs.setdefault(label, job["job"]["config"])
    apf_job = None
    if "apf" in results and results["apf"]["ok"] and (runs / "apf" / "done.json").is_file():
        apf_job = load_job(runs / "apf")
    return jobs, configs, apf_job


def _draw_figures(
    out: Path,
    meta: dict[str, Any],
    labels: list[str],
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, Any],
    apf: dict[str, Any] | None,
    apf_job: dict[str, Any] | None,
) -> Any:
    """Draw the four figures; returns the paper world (None when it cannot be loaded)."""
    fig_rng = np.random.default_rng(BOOTSTRAP_SEED)
    loss_curves = {lb: [j["curves"].get("loss", np.zeros(0)) for j in jobs[lb]] for lb in labels}
    reward_curves = {
        lb: [j["curves"].get("reward", np.zeros(0)) for j in jobs[lb]] for lb in labels
    }
    _curve_figure(
        out / FIGURES[0],
        loss_curves,
        {lb: numbers[lb]["loss_stable"]["iqm"] for lb in labels},
        "TD loss (moving average)",
        f"Figure 5: TD loss ({SMOOTH_WINDOW}-episode average), mean and 95% band over seeds\n"
        "dashed: stable episode (IQM over seeds)",
        fig_rng,
    )
    _curve_figure(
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
    _paths_figure(out / FIGURES[2], world, _path_panels(labels, jobs, numbers, apf_job))
    _suites_figure(out / FIGURES[3], numbers, apf, list(meta["suites"]))
    return world


def _path_panels(
    labels: list[str],
    jobs: dict[str, list[dict[str, Any]]],
    numbers: dict[str, Any],
    apf_job: dict[str, Any] | None,
) -> list[dict[str, Any]]:
    """Figure 7's panels: each preset's paths (its best seed bold), then the APF planner's."""
    panels = []
    for label in labels:
        best = numbers[label]["best_seed"]
        runs_ = [
            {
                "path": j["paper"]["path"],
                "outcome": j["paper"]["episode"]["outcome"],
                "best": j["job"]["seed"] == best,
            }
            for j in jobs[label]
            if j["paper"]
        ]
        if not runs_:
            continue
        ep = next(j["paper"]["episode"] for j in jobs[label] if j["job"]["seed"] == best)
        panels.append(
            {
                "runs": runs_,
                "title": f"{label}: seed {best} {ep['outcome']}, {ep['path_length']:.2f} m, "
                f"{ep['turning_points']} turns\n({numbers[label]['paper_world']['successes']}/"
                f"{len(runs_)} seeds reach the goal)",
            }
        )
    if apf_job and apf_job["paper"]:
        ep = apf_job["paper"]["episode"]
        panels.append(
            {
                "runs": [
                    {"path": apf_job["paper"]["path"], "outcome": ep["outcome"], "best": True}
                ],
                "title": f"APF: {ep['outcome']}, {ep['path_length']:.2f} m, "
                f"{ep['turning_points']} turns",
            }
        )
    return panels


def _reference(world: Any) -> dict[str, Any]:
    """The paper world's id, A* reference length and turning points (None without a world)."""
    reference_turns = None
    if world is not None and world.reference_path:
        reference_turns = int(trajectory.turning_points(np.asarray(world.reference_path)))
    return {
        "world": world.id if world is not None else None,
        "length": float(world.reference_length) if world is not None else None,
        "turning_points": reference_turns,
        "start_goal_distance": (
            world.metrics.get("start_goal_distance") if world is not None else None
        ),
    }


def _out_of_distribution(r: _Inputs) -> str | None:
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


def _json_default(value: Any) -> Any:
    if isinstance(value, np.integer | np.floating):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    raise TypeError(f"not JSON serialisable: {type(value).__name__}")


@dataclass
class _Inputs:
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
    """The markdown parts of :func:`p3at_mj_train.bench_stats.statistics_section`."""


def _markdown(r: _Inputs) -> list[str]:
    """The lines of ``report.md``, section by section."""
    sections = (
        _intro,
        _claims_section,
        _speed_section,
        _figure5_section,
        _figure6_section,
        _paths_section,
        _suites_section,
        _runs_section,
    )
    return [line for section in sections for line in section(r)]


def _intro(r: _Inputs) -> list[str]:
    """The title, what ran, and how the presets differ."""
    meta, labels, suites, numbers = r.meta, r.labels, r.suites, r.numbers
    baseline, configs = r.baseline, r.configs
    n_done = {lb: len(numbers[lb]["seeds"]) for lb in labels}
    md = [
        "# Benchmark report: classic vs improved DQN",
        "",
        f"Command: `{meta['command']}`",
        "",
        f"Presets {', '.join(labels)}; {meta['seeds']} seeds each "
        f"({', '.join(f'{lb}: {n} finished' for lb, n in n_done.items())}); "
        f"{meta['total_steps']} training steps per run; evaluated on {', '.join(suites)} and in "
        f"the `{meta['paper_world']}` world. Scores over seeds are interquartile means (IQM) with "
        "95% percentile-bootstrap intervals in brackets (Agarwal et al. 2021). Baseline for the "
        f"paper's claims: **{baseline}**.",
        "",
    ]
    if baseline and configs.get(baseline):
        base_cfg = TrainConfig.from_dict(configs[baseline])
        for label in labels:
            if label != baseline and configs.get(label):
                diff = preset_diff(base_cfg, TrainConfig.from_dict(configs[label]))
                shown = _changes(diff) or "nothing"
                md.append(f"{label} differs from {baseline} in: {shown}.")
        md.append("")
    return md


def _claims_section(r: _Inputs) -> list[str]:
    """The verdict on each claim: differences with two-level intervals, Holm-corrected."""
    return r.statistics["claims"]


def _speed_section(r: _Inputs) -> list[str]:
    """Learning speed: area under the validation curve, steps and seconds to 80% and 90%."""
    return r.statistics["speed"]


def _figure5_section(r: _Inputs) -> list[str]:
    """Figure 5: the training loss, ours beside the paper's."""
    labels, numbers, baseline = r.labels, r.numbers, r.baseline
    md: list[str] = []
    pl = PAPER["avg_loss"]
    md += [
        "## Figure 5: training loss",
        "",
        "![Figure 5: loss](fig5_loss.png)",
        "",
        *_table(
            [
                "method",
                "average loss",
                "stable from episode",
                "paper average loss",
                "paper stable from",
            ],
            [
                [
                    lb,
                    _score_cell(numbers[lb]["avg_loss"], "f4"),
                    _stable_cell(numbers[lb], "loss"),
                    str(pl[_paper_label(lb, baseline)]),
                    str(PAPER["loss_stable"][_paper_label(lb, baseline)]),
                ]
                for lb in labels
            ],
        ),
        "",
    ]
    return md


def _figure6_section(r: _Inputs) -> list[str]:
    """Figure 6: the episode reward, and the stability rule."""
    labels, numbers, baseline = r.labels, r.numbers, r.baseline
    md: list[str] = []
    md += [
        "## Figure 6: average reward",
        "",
        "![Figure 6: reward](fig6_reward.png)",
        "",
        *_table(
            [
                "method",
                "average episode reward",
                "stable from episode",
                "episodes trained",
                "paper stable from",
            ],
            [
                [
                    lb,
                    _score_cell(numbers[lb]["avg_reward"], "f2"),
                    _stable_cell(numbers[lb], "reward"),
                    _score_cell(numbers[lb]["episodes"], "f0"),
                    str(PAPER["reward_stable"][_paper_label(lb, baseline)]),
                ]
                for lb in labels
            ],
        ),
        "",
    ]
    md += [
        "Figures 5 and 6 as the paper draws them, described, not judged: the verdicts on the "
        "average loss and reward are in *Do the paper's claims hold here?* (intervals over seeds "
        "with Holm's correction), and the paper's episodes to convergence are measured there as "
        "learning speed on validation worlds (the stability rule below is kept for comparison "
        "with the paper's figures; on noisy curves it reads a late dip as instability).",
        "",
        f"Stability rule: each seed's curve is smoothed with a trailing moving average of "
        f"{stats.STABLE_WINDOW} episodes; it is stable from the first episode after which the "
        f"smoothed curve stays within {stats.STABLE_BAND:.0%} of its range (max - min) of its "
        f"final value, and has stayed there for at least {stats.STABLE_WINDOW} episodes; a seed "
        "whose curve is never stable counts as its number of episodes (a lower bound). The "
        "average loss is the mean TD loss over the episodes after learning starts (the improved "
        "method's is on shaped rewards, as in the paper); the reward is eq. 5 unshaped.",
        "",
    ]
    return md


def _paths_section(r: _Inputs) -> list[str]:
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
        "for every method). Path length and turning points over the seeds that reach the goal.",
        "",
    ]
    rows = []
    for lb in labels:
        pw = numbers[lb]["paper_world"]
        paper_tp = (
            PAPER["turning_points"]["proposed"]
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
                str(PAPER["path_length"]),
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


def _suites_section(r: _Inputs) -> list[str]:
    """Every method on every suite, planners included, and the SPL performance profiles."""
    return [
        "## Suites",
        "",
        "![success per suite](suites.png)",
        "",
        *r.statistics["suites"],
        "",
    ]


def _runs_section(r: _Inputs) -> list[str]:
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
        + ", ".join(f"{lb} {_score_cell(numbers[lb]['steps_per_s'], 'f0')}" for lb in labels)
        + f". Bench wall time this invocation: {meta['wall_s']:.0f} s.",
        "",
    ]
    return md


__all__ = ["BOOTSTRAP_SEED", "FIGURES", "PAPER", "load_job", "write_report"]
