"""Finished jobs carried out of a benchmark still running: ``p3at bench carry DIR --to DEST``.

A benchmark can take longer than the machine that runs it lives (a session, a preemptible node):
its finished jobs would be lost with ``DIR/runs``, and ``DIR/results`` is only written when every
job is done. ``carry`` copies each finished job of ``DIR/runs`` into ``DEST``, the files a report
reads and nothing else (:func:`~p3at_mj_train.bench.data.copy_job_results`: no checkpoints, no
replay buffers, no logs, so ``DEST`` can be committed), with ``DEST/meta.json`` recording where
they came from, which jobs were still unfinished, the digests of the suites they were evaluated on
and the checkout that carried them (``carried_by``; each job records its own run's provenance).
A later ``p3at bench ... --reuse DEST`` takes them in (:mod:`p3at_mj_train.bench.reuse` checks
each one against the job it plans, and the digests against its own suites) and runs the rest.

Carrying again into the same ``DEST`` adds the jobs finished since and keeps those ``DIR`` does not
hold (carried from an earlier machine); a job in both is taken from ``DIR``. The new folder is
built beside ``DEST`` and put in its place whole.
"""

from __future__ import annotations

import logging
import shutil
from pathlib import Path
from typing import Any

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import read_json_object, replace_folder, write_json
from p3at_mj_train.bench.data import check_folder, copy_job_results
from p3at_mj_train.bench.reuse import RUNS_DIR
from p3at_mj_train.bench.verify import SUITE_HASHES, suite_hashes
from p3at_mj_train.provenance import provenance

log = logging.getLogger(__name__)

CARRIED_FILE = "meta.json"
"""What a carried folder holds and where it came from, inside ``DEST``."""

CARRIED_KEY = "carried_from"
"""The key of :data:`CARRIED_FILE` that marks a folder as written by ``carry``."""


def _finished(runs: Path) -> list[Path]:
    """The job folders of ``runs`` that hold ``done.json``, by name."""
    return sorted(d for d in runs.iterdir() if (d / "done.json").is_file())


def _suites(job: Path) -> list[str]:
    """The suites a finished job was evaluated on (its ``job.json``).

    Raises:
        FileFormatError: ``job.json`` cannot be read or has no list of suites.
    """
    spec = read_json_object(job / "job.json")
    suites = None if spec is None else spec.get("suites")
    if not isinstance(suites, list) or not all(isinstance(s, str) for s in suites):
        raise FileFormatError(
            job / "job.json", "suites", suites, "a finished job's list of suite names"
        )
    return suites


def _earlier(dest: Path) -> dict[str, Any] | None:
    """The ``meta.json`` of an earlier carry into ``dest``; None when ``dest`` is new or empty.

    Raises:
        InputError: ``dest`` holds something that ``carry`` did not write.
    """
    if not dest.exists() or not any(dest.iterdir()):
        return None
    meta = read_json_object(dest / CARRIED_FILE)
    if meta is None or CARRIED_KEY not in meta:
        raise InputError(
            f"--to {dest}: holds files that p3at bench carry did not write (no "
            f"{CARRIED_FILE} with {CARRIED_KEY}); give a new or empty folder, or an earlier "
            "carry's"
        )
    return meta


def carry_finished(directory: Path, dest: Path) -> list[str]:
    """Copy the finished jobs of the benchmark folder ``directory`` into ``dest``.

    Args:
        directory: A benchmark folder (``p3at bench --out``), running or stopped.
        dest: The carried folder: new, empty, or written by an earlier carry.

    Returns:
        The names of the jobs ``dest`` holds now.

    Raises:
        InputError: ``directory`` has no ``runs/`` or no finished job there; ``dest`` is a file
            or a folder ``carry`` did not write; an earlier carry's suites had other contents.
        FileFormatError: A finished job's ``job.json`` names no suites.
        WriteError: ``dest`` could not be written (nothing changes there).
    """
    runs = directory / RUNS_DIR
    if not runs.is_dir():
        raise InputError(
            f"{directory}: no {RUNS_DIR}/ folder (a benchmark folder that p3at bench --out wrote)"
        )
    jobs = _finished(runs)
    if not jobs:
        raise InputError(f"{directory}: no finished job in {runs} (a finished job holds done.json)")
    check_folder(dest, "--to")
    earlier = _earlier(dest)
    suites = list(dict.fromkeys(s for job in jobs for s in _suites(job)))
    hashes = suite_hashes(suites)
    kept = _check_earlier(dest, earlier, hashes, {j.name for j in jobs})
    staging = dest.with_name(f".{dest.name}.carrying")
    if staging.exists():  # left by an interrupted carry
        shutil.rmtree(staging)
    dest.parent.mkdir(parents=True, exist_ok=True)
    try:
        for job in jobs:
            copy_job_results(job, staging / job.name)
        for name in kept:
            shutil.copytree(dest / name, staging / name)
        names = sorted([j.name for j in jobs] + kept)
        unfinished = sorted(
            d.name
            for d in runs.iterdir()
            if d.is_dir() and not d.name.startswith(".") and d not in jobs
        )
        meta = {
            CARRIED_KEY: list(  # each source once, in the order first carried
                dict.fromkeys([*(earlier or {}).get(CARRIED_KEY, []), str(directory)])
            ),
            "jobs": names,
            "unfinished": unfinished,
            SUITE_HASHES: (earlier or {}).get(SUITE_HASHES, {}) | hashes,
            "carried_by": provenance(),
        }
        write_json(staging / CARRIED_FILE, meta)
        replace_folder(staging, dest)
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    log.info(
        "carried %d finished jobs into %s (%d still unfinished in %s)",
        len(names),
        dest,
        len(unfinished),
        directory,
    )
    return names


def _check_earlier(
    dest: Path, earlier: dict[str, Any] | None, hashes: dict[str, str | None], ours: set[str]
) -> list[str]:
    """The jobs of an earlier carry to keep: those this benchmark folder does not hold.

    Raises:
        InputError: The earlier carry's jobs were evaluated on other contents of a suite.
    """
    if earlier is None:
        return []
    theirs = earlier.get(SUITE_HASHES) or {}
    changed = [s for s, h in hashes.items() if s in theirs and theirs[s] != h]
    if changed:
        raise InputError(
            f"--to {dest}: its jobs were evaluated on other contents of {', '.join(changed)} "
            "(their digests differ); carry into another folder"
        )
    return sorted(
        d.name
        for d in dest.iterdir()
        if d.is_dir() and (d / "done.json").is_file() and d.name not in ours
    )


__all__ = ["CARRIED_FILE", "carry_finished"]
