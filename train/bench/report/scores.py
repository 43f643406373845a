"""The report's numbers: each preset's scores over its seeds, the planner's, the paper's.

:func:`load_job` reads what a finished job wrote; :func:`preset_numbers` scores a preset over its
finished seeds (interquartile means with percentile-bootstrap intervals,
:mod:`p3at_mj_train.stats`); :func:`pick_baseline`, :func:`shaping_contrasts`,
:func:`pick_ablation` and :func:`pick_ingredients` choose what the paper's claims and the
ablations compare.
"""

from __future__ import annotations

import csv
import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj import trajectory
from p3at_mj.errors import FileFormatError
from p3at_mj.worlds.io import read_json
from p3at_mj.worlds.world import World
from p3at_mj_train.bench.jobs import LAST_EVAL_DIR, preset_seeds
from p3at_mj_train.bench.statistics.ablation import Ablation
from p3at_mj_train.bench.statistics.curves import stable_episode
from p3at_mj_train.config import INGREDIENT_ABLATIONS, SHAPING_FIELDS, TrainConfig, preset_diff
from p3at_mj_train.stats import bootstrap_ci, iqm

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


def _read_json(path: Path, required: bool = False) -> dict[str, Any] | None:
    """The JSON object of a job's file; None when the file is missing (and not ``required``).

    Raises:
        FileFormatError: The file is there but cannot be read, is not JSON (truncated) or not an
            object; or it is ``required`` and missing.
    """
    if not required and not path.exists():
        return None
    data = read_json(path)
    if not isinstance(data, dict):
        raise FileFormatError(path, "<json>", type(data).__name__, "expected a JSON object")
    return data


CURVE_COLUMNS: tuple[str, ...] = ("episode", "step", "reward", "loss")
"""The columns of ``run/curves.csv`` the report reads (an empty value is no number: NaN)."""


def _read_curves(path: Path) -> dict[str, NDArray[np.float64]]:
    """The report's columns of a run's ``curves.csv`` (empty without the file).

    Raises:
        FileFormatError: The file cannot be read, lacks a column, has a row cut short (a
            truncated file) or too long, or a value that is not a number.
    """
    if not path.is_file():
        return {}
    try:
        text = path.read_text(encoding="utf-8")
        reader = csv.DictReader(io.StringIO(text))
        rows = list(reader)
    except (OSError, UnicodeDecodeError, csv.Error) as exc:
        raise FileFormatError(path, "<file>", None, f"cannot read: {exc}") from None
    header = list(reader.fieldnames or [])
    for key in CURVE_COLUMNS:
        if key not in header:
            raise FileFormatError(path, key, None, f"missing column (the header is {header})")
    out: dict[str, list[float]] = {key: [] for key in CURVE_COLUMNS}
    for i, row in enumerate(rows):
        # a short row has None for its missing cells, a long one a list of the extra ones
        cells = sum(len(v) if isinstance(v, list) else v is not None for v in row.values())
        if cells != len(header):
            problem = "the file looks truncated" if cells < len(header) else "too many"
            raise FileFormatError(
                path, f"row {i + 1}", f"{cells} cells", f"expected {len(header)}: {problem}"
            )
        for key in CURVE_COLUMNS:
            try:
                out[key].append(float(row[key]) if row[key] != "" else np.nan)
            except ValueError:
                raise FileFormatError(
                    path, f"row {i + 1}.{key}", row[key], "expected a number"
                ) from None
    if not text.endswith("\n"):  # every row is written whole, with its line end
        last = text.splitlines()[-1] if text else ""
        raise FileFormatError(path, f"row {len(rows)}", last, "cut short: the file looks truncated")
    return {key: np.array(values, dtype=np.float64) for key, values in out.items()}


def _read_evals(folder: Path) -> dict[str, Any]:
    """Suite -> the metrics of each ``<suite>.json`` in a folder (empty without one).

    Raises:
        FileFormatError: One of them cannot be read (a truncated file).
    """
    return {f.stem: _read_json(f) for f in sorted(folder.glob("*.json")) if folder.is_dir()}


def load_job(directory: Path) -> dict[str, Any]:
    """Everything a finished job wrote that the report uses.

    Returns:
        ``{"job", "done", "summary", "curves", "eval": {suite: metrics}, "eval_last": {suite:
        metrics of last.pt}, "paper"}`` (missing parts empty or None; ``job.json`` is required).

    Raises:
        FileFormatError: ``job.json`` is missing, or a file of the job is there but cannot be
            read (the message names it): a finished job's numbers are never dropped in silence.
    """
    return {
        "job": _read_json(directory / "job.json", required=True),
        "done": _read_json(directory / "done.json"),
        "summary": _read_json(directory / "run" / "summary.json"),
        "curves": _read_curves(directory / "run" / "curves.csv"),
        "eval": _read_evals(directory / "eval"),
        "eval_last": _read_evals(directory / LAST_EVAL_DIR),
        "paper": _read_json(directory / "paper.json"),
    }


# --- numbers --------------------------------------------------------------------------------------


def _score(values: Sequence[float | None], rng: np.random.Generator) -> dict[str, Any]:
    """IQM, mean and 95% bootstrap interval of the IQM over the finite values."""
    finite = [float(v) for v in values if v is not None and math.isfinite(float(v))]
    if not finite:
        return {"per_seed": list(values), "n": 0, "iqm": None, "mean": None, "ci95": None}
    lo, hi = bootstrap_ci(finite, rng)
    return {
        "per_seed": list(values),
        "n": len(finite),
        "iqm": iqm(finite),
        "mean": float(np.mean(finite)),
        "ci95": [lo, hi],
    }


def _nanmean(x: NDArray[np.float64]) -> float | None:
    x = x[np.isfinite(x)]
    return float(x.mean()) if len(x) else None


def _agg(metrics: dict[str, Any] | None, key: str) -> float | None:
    if not metrics:
        return None
    value = metrics.get("aggregate", {}).get(key, {}).get("mean")
    return None if value is None else float(value)


def _stable(curve: NDArray[np.float64]) -> float | None:
    """The stable episode of a curve; a curve never stable counts as its length (censored)."""
    if not len(curve):
        return None
    at = stable_episode(curve)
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
        "loss_stable_seeds": sum(stable_episode(c) is not None for c in losses),
        "reward_stable_seeds": sum(stable_episode(c) is not None for c in rewards),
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


def changes(diff: dict[str, tuple[Any, Any]]) -> str:
    """``"field a -> b, ..."`` of a :func:`~p3at_mj_train.config.preset_diff`."""
    return ", ".join(f"{k} {a} -> {b}" for k, (a, b) in diff.items())


IGNORED_FIELDS: tuple[str, ...] = ("seed", "total_steps", "schedule_steps")
"""Fields a benchmark sets for every preset alike: never what tells two presets apart."""


def _changed(a: dict[str, Any], b: dict[str, Any]) -> dict[str, tuple[Any, Any]]:
    """The fields two presets' configurations differ in, :data:`IGNORED_FIELDS` left out."""
    diff = preset_diff(TrainConfig.from_dict(a), TrainConfig.from_dict(b))
    return {k: v for k, v in diff.items() if k not in IGNORED_FIELDS}


def pick_ablation(configs: dict[str, dict[str, Any]], labels: Sequence[str]) -> Ablation | None:
    """The shaping ablation a benchmark holds, if any.

    The reference is the first preset with APF shaping; its variants are the later shaped
    presets that differ from it in shaping fields alone
    (:data:`p3at_mj_train.config.SHAPING_FIELDS`).

    Returns:
        The reference and ``{variant: "field a -> b, ..."}``, or None when there is no variant.
    """
    shaped = [
        lb for lb in labels if configs.get(lb) and float(configs[lb].get("apf_rate_start", 0.0))
    ]
    if len(shaped) < 2:
        return None
    variants = {}
    for label in shaped[1:]:
        changed = _changed(configs[shaped[0]], configs[label])
        if changed and set(changed) <= SHAPING_FIELDS:
            variants[label] = changes(changed)
    return Ablation(shaped[0], variants) if variants else None


def pick_ingredients(
    configs: dict[str, dict[str, Any]], labels: Sequence[str]
) -> list[tuple[Ablation, str]]:
    """The ingredient ablations a benchmark holds, each with its preset's training difficulty.

    A preset of :data:`p3at_mj_train.config.INGREDIENT_ABLATIONS` with finished runs, and those
    of its named variants that the benchmark ran and whose configurations are the preset's with
    just the variant's declared changes (a preset file of the same name with other contents is
    no such variant).
    """
    out = []
    for reference, declared in INGREDIENT_ABLATIONS.items():
        if reference not in labels or not configs.get(reference):
            continue
        ref = configs[reference]
        variants = {}
        for label, change in declared.items():
            if label not in labels or not configs.get(label):
                continue
            expected = TrainConfig.from_dict(ref).replace(**change).to_dict()
            if not _changed(expected, configs[label]):
                variants[label] = changes(_changed(ref, configs[label]))
        if variants:
            out.append((Ablation(reference, variants), str(ref.get("difficulty", ""))))
    return out


def shaping_contrasts(
    configs: dict[str, dict[str, Any]], labels: Sequence[str], baseline: str | None
) -> list[str]:
    """The presets judged on the paper's claims, in label order.

    The baseline and the presets differing from it in shaping alone
    (:data:`p3at_mj_train.config.SHAPING_FIELDS`). Another difference (a network, a
    difficulty) would be confounded with the shaping the claims are about; such presets are
    described in the report's tables and ablations, not judged.
    """
    if baseline is None or not configs.get(baseline):
        return list(labels)
    return [
        lb
        for lb in labels
        if lb == baseline
        or (configs.get(lb) and set(_changed(configs[baseline], configs[lb])) <= SHAPING_FIELDS)
    ]


def finished_jobs(
    runs: Path, meta: dict[str, Any], labels: list[str]
) -> tuple[dict[str, list[dict[str, Any]]], dict[str, dict[str, Any]], dict[str, Any] | None]:
    """The finished jobs per preset, each preset's configuration, and the APF job (or None).

    A job counts as finished when ``meta.json`` says it ended well and its ``done.json`` is
    there (the report tells how many of each preset's seeds did).

    Raises:
        FileFormatError: A finished job's file is damaged (:func:`_finished_job`).
    """
    results = {r["name"]: r for r in meta["jobs"]}
    jobs: dict[str, list[dict[str, Any]]] = {label: [] for label in labels}
    configs: dict[str, dict[str, Any]] = {}
    for label in labels:
        for seed in preset_seeds(label, int(meta["seeds"])):
            name = f"{label}-s{seed}"
            d = runs / name
            if name in results and results[name]["ok"] and (d / "done.json").is_file():
                job = _finished_job(d, meta, seed)
                jobs[label].append(job)
                configs.setdefault(label, job["job"]["config"])
    apf_job = None
    if "apf" in results and results["apf"]["ok"] and (runs / "apf" / "done.json").is_file():
        apf_job = _finished_job(runs / "apf", meta, None)
    return jobs, configs, apf_job


def _finished_job(directory: Path, meta: dict[str, Any], seed: int | None) -> dict[str, Any]:
    """:func:`load_job` of a finished job, with its seed, configuration and every evaluation.

    Raises:
        FileFormatError: A file of the job is missing or cannot be read, its ``job.json`` has
            another seed or no configuration, or it has no evaluation on one of the suites.
    """
    job = load_job(directory)
    spec, path = job["job"], directory / "job.json"
    if spec.get("seed") != seed:
        raise FileFormatError(path, "seed", spec.get("seed"), f"expected {seed}")
    if not isinstance(spec.get("config"), dict):
        raise FileFormatError(path, "config", spec.get("config"), "expected a JSON object")
    for suite in meta["suites"]:
        if suite not in job["eval"]:
            raise FileFormatError(
                directory / "eval" / f"{suite}.json", "<file>", None, "missing: the job finished"
            )
    return job


def reference(world: World | None) -> dict[str, Any]:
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


__all__ = [
    "PAPER",
    "SUITE_METRICS",
    "apf_numbers",
    "changes",
    "finished_jobs",
    "load_job",
    "pick_ablation",
    "pick_baseline",
    "pick_ingredients",
    "preset_numbers",
    "reference",
    "shaping_contrasts",
]
