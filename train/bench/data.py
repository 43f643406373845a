"""The committed data of a benchmark: what a report is rebuilt from, without training.

A benchmark's ``OUT/runs/`` holds checkpoints, replay buffers and MCAP logs (hundreds of MB). After
the jobs, :func:`export_results` copies into ``OUT/results/`` only what the report reads, in the
same layout (``<job>/job.json``, ``done.json``, ``error.json``, ``paper.json``, ``eval/*.json``
and ``eval-last/*.json`` with every episode, ``run/summary.json``, ``run/config.json``,
``run/curves.csv``, ``run/validation.csv``, ``run/validation-early.csv``, and a run's robustness
sweep ``robustness.json`` where it has one, which the leaderboard reads), plus ``meta.json`` (the
command, the jobs' results, provenance) and ``episodes.csv`` (one row per evaluated episode of
every job and checkpoint: the per-episode results in one flat table). ``p3at bench report DIR``
(:func:`rebuild`) writes the report again from ``DIR/results`` alone; committing ``report.md``,
``report.json``, the figures and ``results/`` lets anyone recompute a report.
"""

from __future__ import annotations

import csv
import json
import shutil
from collections.abc import Callable
from pathlib import Path
from typing import Any

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import replace_folder, write_error
from p3at_mj_train.bench.jobs import LAST_EVAL_DIR
from p3at_mj_train.bench.report import write_report
from p3at_mj_train.run_files import EARLY_VALIDATION_FILE

RESULTS_DIR = "results"
"""The folder of the committed data inside a benchmark directory."""

META_FILE = "meta.json"
"""What the benchmark ran (:func:`p3at_mj_train.bench.benchmark.bench`'s ``meta``), inside
:data:`RESULTS_DIR`."""

EPISODES_FILE = "episodes.csv"
"""Every evaluated episode of every job, inside :data:`RESULTS_DIR`."""

JOB_FILES = (
    "job.json",
    "done.json",
    "error.json",
    "paper.json",
    "run/summary.json",
    "run/config.json",
    "run/curves.csv",
    "run/validation.csv",
    f"run/{EARLY_VALIDATION_FILE}",
    "robustness.json",
)
"""The files of a job directory that a report reads (plus ``eval/*.json``, ``eval-last/*.json``)."""

EPISODE_FIELDS = (
    "job",
    "suite",
    "world_id",
    "outcome",
    "steps",
    "reward",
    "path_length",
    "reference_length",
    "turning_points",
    "spl",
    "time_to_goal",
    "barn_score",
    "checkpoint",
)
"""Columns of :data:`EPISODES_FILE`; ``checkpoint`` is ``best.pt`` or ``last.pt`` for a trained
run, empty for a planner."""


def _strings(value: Any) -> bool:
    return isinstance(value, list) and all(isinstance(v, str) for v in value)


def _job_results(value: Any) -> bool:
    return isinstance(value, list) and all(
        isinstance(v, dict) and isinstance(v.get("name"), str) and isinstance(v.get("ok"), bool)
        for v in value
    )


META_FIELDS: tuple[tuple[str, Callable[[Any], bool], str], ...] = (
    ("presets", _strings, "a list of preset names"),
    (
        "seeds",
        lambda v: isinstance(v, int) and not isinstance(v, bool) and v >= 1,
        "a count of at least 1 (p3at bench --seeds)",
    ),
    ("suites", lambda v: _strings(v) and bool(v), "a list of suite names, at least one"),
    ("paper_world", lambda v: isinstance(v, str), "a suite or world"),
    ("jobs", _job_results, "a list of job results, each with a name and ok"),
)
"""The fields of ``meta.json`` a report needs: name, the check of its value, what it must be."""


RESULTS_WHAT = "the benchmark's results"
"""What a failed write of :func:`export_results` names."""


def export_results(out: Path, meta: dict[str, Any]) -> Path:
    """Copy what the report reads from ``out/runs`` to ``out/results`` and write the tables.

    The folder is built beside ``results`` and put in its place whole, so that a failed write
    (a full disk) leaves the results as they were.

    Args:
        out: The benchmark directory.
        meta: What the benchmark ran (written to ``results/meta.json``).

    Returns:
        The results folder (replaced when it existed).

    Raises:
        WriteError: A file could not be written (named, in ``results``); no staging folder is
            left.
    """
    dest = out / RESULTS_DIR
    staging = out / f".{RESULTS_DIR}.exporting"
    if staging.exists():  # left by an interrupted export
        shutil.rmtree(staging)
    try:
        _export(out / "runs", staging, meta)
        replace_folder(staging, dest)
    except OSError as exc:
        failed = Path(exc.filename2 or exc.filename or staging)
        if failed != staging and staging not in failed.parents:
            raise  # a job's file could not be read
        raise write_error(dest / failed.relative_to(staging), RESULTS_WHAT, exc) from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return dest


def copy_job_results(job: Path, dest: Path) -> None:
    """Copy the files of the job folder ``job`` that a report reads into ``dest``.

    Those are :data:`JOB_FILES` and the evaluations, ``eval/*.json`` and ``eval-last/*.json``,
    in the same layout; checkpoints, replay buffers and logs stay behind.

    Raises:
        OSError: A file could not be read or written.
    """
    for name in JOB_FILES:
        if (job / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(job / name, dest / name)
    for folder in ("eval", LAST_EVAL_DIR):
        for f in sorted((job / folder).glob("*.json")):
            (dest / folder).mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, dest / folder / f.name)


def _export(runs: Path, dest: Path, meta: dict[str, Any]) -> None:
    """Write the results of the jobs in ``runs`` into the new folder ``dest``."""
    dest.mkdir(parents=True)
    rows: list[dict[str, Any]] = []
    for job in sorted(p for p in runs.iterdir() if p.is_dir()) if runs.is_dir() else []:
        copy_job_results(job, dest / job.name)
        trained = (job / "run").is_dir()
        folders = (("eval", "best.pt" if trained else ""), (LAST_EVAL_DIR, "last.pt"))
        for folder, checkpoint in folders:
            for f in sorted((job / folder).glob("*.json")):
                episodes = json.loads(f.read_text(encoding="utf-8")).get("episode_results", [])
                rows += [
                    {"job": job.name, "suite": f.stem}
                    | {k: e.get(k) for k in EPISODE_FIELDS[2:-1]}
                    | {"checkpoint": checkpoint}
                    for e in episodes
                ]
    with (dest / EPISODES_FILE).open("w", newline="", encoding="utf-8") as fh:
        writer = csv.DictWriter(fh, fieldnames=EPISODE_FIELDS)
        writer.writeheader()
        writer.writerows(rows)
    (dest / META_FILE).write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")


def read_meta(directory: Path) -> dict[str, Any]:
    """The ``meta.json`` of a benchmark's results.

    Raises:
        InputError: No results folder in ``directory``.
        FileFormatError: ``meta.json`` is broken or lacks a field the report needs.
    """
    path = directory / RESULTS_DIR / META_FILE
    if not path.is_file():
        raise InputError(
            f"{directory}: no {RESULTS_DIR}/{META_FILE} (a benchmark directory written by "
            "p3at bench, or its committed copy)"
        )
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as exc:
        raise FileFormatError(path, "<json>", None, f"invalid JSON: {exc.msg}") from None
    if not isinstance(meta, dict):
        raise FileFormatError(path, "<json>", type(meta).__name__, "expected a JSON object")
    for key, check, expected in META_FIELDS:
        if key not in meta:
            raise FileFormatError(path, key, None, "missing")
        if not check(meta[key]):
            raise FileFormatError(path, key, meta[key], f"expected {expected}")
    return meta


def check_folder(path: Path, flag: str) -> None:
    """Refuse an output folder that is an existing file, naming the option that gave it.

    Args:
        path: The folder (made later if missing).
        flag: The option, as the message names it (``--to``, ``--out``).

    Raises:
        InputError: ``path`` exists and is not a folder.
    """
    if path.exists() and not path.is_dir():
        raise InputError(f"{flag} {path}: is a file, not a folder")


def rebuild(directory: Path, out: Path | None = None) -> Path:
    """Write a benchmark's report again from its committed results, without training.

    Args:
        directory: A benchmark directory holding ``results/``.
        out: Where to write the report (default: ``directory``).

    Returns:
        The report file.

    Raises:
        InputError: No results in ``directory``, or ``out`` is a file.
        FileFormatError: ``meta.json`` or a finished job's file is broken (the message names it).
    """
    if out is not None:
        check_folder(out, "--to")
    meta = read_meta(directory)
    target = out or directory
    return write_report(target, meta, runs=directory / RESULTS_DIR)
