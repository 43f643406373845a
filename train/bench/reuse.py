"""Finished jobs of another benchmark taken into this one: ``p3at bench --reuse DIR``.

A benchmark that adds presets to one already run (an ablation beside its preset, a new method
beside committed ones) need not train the old jobs again: ``--reuse DIR`` takes each planned job
that this benchmark has not finished from ``DIR``, a benchmark folder (``DIR/runs/``, checkpoints
and all) or its committed copy (``DIR/results/``, as ``docs/bench-*`` hold it: the files a report
reads, no checkpoints), when ``DIR`` finished a job of the same name. The job must be the one
this benchmark plans: the same configuration (fields added since it ran at their defaults), suites,
paper world, method and sweep (:func:`p3at_mj_train.bench.jobs.check_finished_match`), and where
``DIR`` records its suites' digests (``results/meta.json``) the same suite contents; anything else
is refused with the job, the source and what differs, before any job runs. The copy lands whole
(built beside the job's folder, then renamed), with its ``job.json`` pointing at its new folder;
``meta.json`` records where each reused job came from (``reused``), and its own ``done.json``
keeps the wall time it took where it ran. A source none of whose finished jobs is planned here
gives nothing, with a warning naming it and some of its jobs.
"""

from __future__ import annotations

import json
import logging
import shutil
from collections.abc import Sequence
from pathlib import Path

from p3at_mj.errors import InputError
from p3at_mj.files import read_json_object, write_json
from p3at_mj_train.bench.data import RESULTS_DIR
from p3at_mj_train.bench.jobs import Job, check_finished_match, job_done
from p3at_mj_train.bench.verify import SUITE_HASHES, suite_hashes

log = logging.getLogger(__name__)

RUNS_DIR = "runs"
"""A benchmark folder's job directories."""


def job_folder(source: Path) -> Path:
    """Where a ``--reuse`` source keeps its job directories.

    ``DIR/runs`` (a benchmark folder: its jobs with their checkpoints) when it holds a finished
    job, else ``DIR/results`` (a committed benchmark) when it has a ``meta.json``, else ``DIR``
    itself when it holds finished jobs.

    Raises:
        InputError: ``DIR`` is not a folder, or holds no finished job in any of these places.
    """
    if not source.is_dir():
        raise InputError(f"--reuse {source}: no such folder")
    for root in (source / RUNS_DIR, source / RESULTS_DIR, source):
        if root.is_dir() and any((d / "done.json").is_file() for d in root.iterdir()):
            if root == source / RESULTS_DIR and not (root / "meta.json").is_file():
                continue
            return root
    raise InputError(
        f"--reuse {source}: no finished job in {source / RUNS_DIR}, {source / RESULTS_DIR} or "
        f"{source} (a finished job's folder holds done.json)"
    )


def _digests(root: Path) -> dict[str, str | None] | None:
    """The suite digests a source recorded (its ``results/meta.json``), or None without them."""
    for meta in (root / "meta.json", root.parent / RESULTS_DIR / "meta.json"):
        try:
            hashes = json.loads(meta.read_text(encoding="utf-8")).get(SUITE_HASHES)
        except (OSError, ValueError, AttributeError):
            continue
        if isinstance(hashes, dict):
            return hashes
    return None


def reuse_finished(
    jobs: Sequence[Job], sources: Sequence[str], suites: Sequence[str]
) -> dict[str, str]:
    """Copy into this benchmark every planned, unfinished job that a source finished.

    Args:
        jobs: This benchmark's planned jobs.
        sources: The ``--reuse`` folders, in order: the first that finished a job gives it.
        suites: This benchmark's suites (their digests are compared with a source's).

    Returns:
        Job name -> the folder it was copied from.

    Raises:
        InputError: A source is not a benchmark; a source's job of a planned name ran with
            another configuration, suites, paper world, method or sweep, or on suites whose
            contents differ; or this benchmark holds an unfinished folder of a job to reuse.
    """
    reused: dict[str, str] = {}
    ours = suite_hashes(suites) if sources else {}
    for source in sources:
        root = job_folder(Path(source))
        theirs = _digests(root)
        _warn_unplanned(source, root, jobs)
        for job in jobs:
            src = root / job.name
            if job.name in reused or job_done(job) or not (src / "done.json").is_file():
                continue
            if read_json_object(src / "job.json") is None:
                raise InputError(f"--reuse {source}: {src / 'job.json'} cannot be read")
            check_finished_match(job, src / "job.json")
            if theirs is not None:
                changed = [s for s, h in ours.items() if s in theirs and theirs[s] != h]
                if changed:
                    raise InputError(
                        f"--reuse {source}: {job.name} was evaluated on other contents of "
                        f"{', '.join(changed)} (their digests differ from this benchmark's)"
                    )
            dest = Path(job.directory)
            if dest.exists():
                raise InputError(
                    f"--reuse {source}: {dest} holds an unfinished {job.name}; delete it to take "
                    "the finished one, or drop --reuse to continue it"
                )
            _copy(src, dest, job)
            reused[job.name] = str(src)
    if reused:
        log.info("reused %d finished jobs: %s", len(reused), ", ".join(reused))
    return reused


SHOWN_JOBS = 5
"""The finished jobs of a source a warning lists at most."""


def _warn_unplanned(source: str, root: Path, jobs: Sequence[Job]) -> None:
    """Warn of a source none of whose finished jobs this benchmark plans: it gives nothing."""
    finished = sorted(d.name for d in root.iterdir() if (d / "done.json").is_file())
    if {j.name for j in jobs} & set(finished):
        return
    shown = ", ".join(finished[:SHOWN_JOBS]) + (", ..." if len(finished) > SHOWN_JOBS else "")
    log.warning(
        "--reuse %s: reused 0 jobs; none of its %d finished jobs (%s) is planned here "
        "(check --presets, --methods, --seeds and --baselines)",
        source,
        len(finished),
        shown,
    )


def _copy(src: Path, dest: Path, job: Job) -> None:
    """Copy a finished job's folder whole, its ``job.json`` naming its new folder."""
    staging = dest.with_name(f".{dest.name}.reusing")
    if staging.exists():  # left by an interrupted copy
        shutil.rmtree(staging)
    dest.parent.mkdir(parents=True, exist_ok=True)
    shutil.copytree(src, staging)
    spec = json.loads((staging / "job.json").read_text(encoding="utf-8"))
    spec["directory"] = job.directory
    write_json(staging / "job.json", spec)
    staging.rename(dest)


__all__ = ["job_folder", "reuse_finished"]
