"""Files that travel between the driver and the node a job runs on (no shared disk needed).

A Ray task writes its job directory on the node it runs on. :func:`pack` reads the files of it
that the report and a later rerun need into a :data:`Parcel` (relative path -> bytes), the task's
return value: :data:`p3at_mj_train.bench.data.JOB_FILES`, every ``eval/*.json`` and
``eval-last/*.json`` (the metrics of ``best.pt`` and of ``last.pt``) and ``job.log``;
with ``checkpoints`` also ``run/best.pt`` and ``run/last.pt`` (an SB3 method's ``run/model.zip``);
of a job that did not finish, every file, so that the next invocation continues its training
(:func:`p3at_mj_train.bench.stages.resumable`). :func:`unpack` files a parcel in the driver's job
directory, replacing what an earlier attempt left there, and :func:`missing_results` names what a
finished job's directory lacks, so that a job that reported success without its results reaching
the driver is a failure.

The other way, :func:`pack` of a folder sends the driver's own suites and worlds (given as paths,
not shipped names) and an unfinished job's directory to the node; :func:`unpack` places them there.
Every ``job.json`` a parcel carries is rewritten to the job as the receiving side names it
(:func:`relabel`), so the directory a job record names is always the one it lies in.
"""

from __future__ import annotations

import json
import os
import shutil
from collections.abc import Iterable
from pathlib import Path, PurePosixPath
from typing import Any

from p3at_mj_train.bench.data import JOB_FILES
from p3at_mj_train.bench.jobs import LAST_EVAL_DIR

Parcel = dict[str, bytes]
"""Files by their path relative to the folder they came from (``/``-separated)."""

CHECKPOINT_FILES = ("run/best.pt", "run/last.pt", "run/model.zip")
"""The checkpoints a finished job sends back only when asked (``model.zip``: an SB3 method's
final model, :mod:`p3at_mj_train.methods`)."""

EVAL_DIRS = ("eval", LAST_EVAL_DIR)
"""The folders of a job's evaluation metrics (``best.pt``'s, ``last.pt``'s), all of which travel."""

LOG_FILE = "job.log"
"""The job's own log, sent back with its results: a failed job's report points at it."""

FINISHED_NEEDS = ("job.json", "done.json", "paper.json")
"""Files without which a finished job's results are not on the driver (besides ``eval/*.json``)."""


def result_names(directory: Path, checkpoints: bool = False) -> list[str]:
    """The files of a job directory that travel back to the driver, relative and sorted.

    Args:
        directory: The job directory on the node it ran on.
        checkpoints: Also the checkpoints (:data:`CHECKPOINT_FILES`) of a finished job.

    Returns:
        Every file of an unfinished job (no ``done.json``); of a finished one the files the report
        and a rerun read, ``job.log``, and with ``checkpoints`` the checkpoints.
    """
    if not (directory / "done.json").is_file():
        return sorted(p.relative_to(directory).as_posix() for p in _files(directory))
    wanted = [*JOB_FILES, LOG_FILE, *(CHECKPOINT_FILES if checkpoints else ())]
    names = [n for n in wanted if (directory / n).is_file()]
    for folder in EVAL_DIRS:
        names += [f"{folder}/{p.name}" for p in (directory / folder).glob("*.json") if p.is_file()]
    return sorted(names)


def pack(directory: Path, names: Iterable[str] | None = None) -> Parcel:
    """Read files of a folder (all of them when ``names`` is None, or the one file ``directory``).

    Args:
        directory: A folder, or a single file (the parcel then holds it under its own name).
        names: Paths relative to ``directory``.

    Returns:
        The parcel.
    """
    if directory.is_file():
        return {directory.name: directory.read_bytes()}
    if names is None:
        names = [p.relative_to(directory).as_posix() for p in _files(directory)]
    return {name: (directory / name).read_bytes() for name in sorted(names)}


def unpack(parcel: Parcel, directory: Path) -> None:
    """Make ``directory`` hold exactly the parcel's files, replacing what was there.

    The files are written beside it first and swapped in at the end, so an interruption leaves
    the old directory or the new one.

    Raises:
        ValueError: A path in the parcel that leaves the folder (absolute, or with ``..``).
    """
    for name in parcel:
        path = PurePosixPath(name)
        if path.is_absolute() or ".." in path.parts or not path.parts:
            raise ValueError(f"a parcel's file {name!r} would land outside {directory}")
    incoming = directory.with_name(directory.name + ".incoming")
    if incoming.exists():
        shutil.rmtree(incoming)
    for name, data in parcel.items():
        target = incoming / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
    if directory.exists():
        old = directory.with_name(directory.name + ".replaced")
        if old.exists():
            shutil.rmtree(old)
        os.replace(directory, old)
        os.replace(incoming, directory)
        shutil.rmtree(old)
    else:
        directory.parent.mkdir(parents=True, exist_ok=True)
        os.replace(incoming, directory)


def relabel(parcel: Parcel, job: dict[str, Any]) -> Parcel:
    """The parcel with its ``job.json`` (if any) replaced by ``job``, the receiver's record."""
    if "job.json" not in parcel:
        return parcel
    return {**parcel, "job.json": (json.dumps(job, indent=2) + "\n").encode()}


def missing_results(directory: Path) -> list[str]:
    """What a finished job's directory on the driver lacks of its results (empty: all there)."""
    missing = [name for name in FINISHED_NEEDS if not (directory / name).is_file()]
    if not any((directory / "eval").glob("*.json")):
        missing.append("eval/*.json")
    return missing


def _files(directory: Path) -> list[Path]:
    if not directory.is_dir():
        return []
    return sorted(p for p in directory.rglob("*") if p.is_file() and not p.name.endswith(".tmp"))


__all__ = [
    "CHECKPOINT_FILES",
    "FINISHED_NEEDS",
    "LOG_FILE",
    "Parcel",
    "missing_results",
    "pack",
    "relabel",
    "result_names",
    "unpack",
]
