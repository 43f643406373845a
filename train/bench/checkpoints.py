"""The checkpoints a benchmark publishes: each trained method's best seed, ready to evaluate.

::

    p3at bench checkpoints logs/bench-methods --to docs/bench-methods/checkpoints
    p3at eval docs/bench-methods/checkpoints/sb3-sac.zip --suite bench-medium

A benchmark directory (``p3at bench --out``) keeps every job's checkpoints under ``runs/``; its
``results/`` keep none. :func:`export_checkpoints` verifies the directory
(:func:`p3at_mj_train.bench.verify.verify_results`: suite hashes, seeds, provenance), then, for
every trained method, takes the seed whose evaluated checkpoint has the highest mean success on
the chosen frozen suite (the lower seed on a tie): a preset's ``best.pt`` (the checkpoint its
suites were evaluated on) or an SB3 method's ``model.zip``. It copies that file to
``TO/<method>.pt`` or ``TO/<method>.zip`` and writes ``TO/checkpoints.json``: per method its
source job and seed, its success on each suite, and the command that evaluates it (with ``TO``
as given); for the whole set the benchmark's command, commit and dynamics. A user's training
function saves no model; its method is named and left out.
"""

from __future__ import annotations

import logging
import shutil
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj.errors import InputError
from p3at_mj.files import write_json
from p3at_mj_train.bench.data import RESULTS_DIR, check_folder
from p3at_mj_train.bench.statistics.comparable import episode_value
from p3at_mj_train.bench.statistics.family import suite_runs
from p3at_mj_train.bench.verify import PRIMARY_SUITE, Method, VerifiedResults, verify_results
from p3at_mj_train.methods import MODEL_FILE

log = logging.getLogger(__name__)

INDEX_FILE = "checkpoints.json"
"""The index :func:`export_checkpoints` writes beside the copied checkpoints."""

RUNS_DIR = "runs"
"""Where a benchmark directory keeps its jobs, each with its ``run/`` and checkpoints."""


@dataclass(frozen=True)
class Published:
    """One method's published checkpoint.

    Attributes:
        method: The method's label.
        job: The job it came from (``<method>-s<seed>``).
        seed: Its seed.
        file: The copied file's name in the output folder.
        success: Its mean success on each suite the benchmark evaluated.
        evaluate: The command that evaluates it on the ranking suite.
    """

    method: str
    job: str
    seed: int
    file: str
    success: dict[str, float]
    evaluate: str


def _success(job: dict[str, Any], suite: str) -> float:
    episodes = suite_runs([job], suite)[0]
    return float(np.mean([episode_value(e, "success") for e in episodes]))


def _checkpoint(directory: Path, job: dict[str, Any]) -> Path | None:
    """The job's evaluated checkpoint under ``runs/``: a preset's best.pt, an SB3 model.zip."""
    run = directory / RUNS_DIR / str(job["job"]["name"]) / "run"
    method = job["job"].get("method")
    if method is None:
        return run / "best.pt"
    return run / MODEL_FILE if isinstance(method, dict) and method.get("track") else None


def best_seed(method: Method, suite: str) -> dict[str, Any]:
    """The method's job with the highest mean success on ``suite`` (the lower seed on a tie)."""
    scored = [(-_success(j, suite), int(j["job"]["seed"]), j) for j in method.jobs]
    return min(scored, key=lambda s: (s[0], s[1]))[2]


def _publish(results: VerifiedResults, method: Method, suite: str, to: Path) -> Published | None:
    job = best_seed(method, suite)
    source = _checkpoint(results.directory, job)
    if source is None:
        log.info(
            "checkpoints: %s is a user's training function, which saves no model", method.label
        )
        return None
    if not source.is_file():
        raise InputError(
            f"{source}: no such checkpoint (job {job['job']['name']} of {results.directory}; "
            f"a benchmark directory keeps its checkpoints in {RUNS_DIR}/, its committed copy "
            "does not)"
        )
    name = f"{method.label}{source.suffix}"
    shutil.copyfile(source, to / name)
    return Published(
        method=method.label,
        job=job["job"]["name"],
        seed=int(job["job"]["seed"]),
        file=name,
        success={s: round(_success(job, s), 4) for s in results.suites},
        evaluate=f"p3at eval {(to / name).as_posix()} --suite {suite}",
    )


def export_checkpoints(directory: Path, to: Path, suite: str = PRIMARY_SUITE) -> list[Published]:
    """Copy each trained method's best seed's checkpoint from a benchmark directory to ``to``.

    Args:
        directory: A benchmark directory with ``results/`` and ``runs/``.
        to: The output folder (made if missing; files of the same names are replaced).
        suite: The frozen suite that picks the seed.

    Returns:
        What was published, in the order of ``meta.json``'s methods.

    Raises:
        InputError: ``suite`` was not evaluated, a job's checkpoint is missing, or ``to`` is a
            file or lies inside the benchmark's ``results/``.
        FileFormatError: The directory fails :func:`verify_results`.
    """
    check_folder(to, "--to")
    results = verify_results(directory)
    if suite not in results.suites:
        raise InputError(
            f"--suite {suite}: not a frozen suite of {directory} ({', '.join(results.suites)})"
        )
    if to.resolve().is_relative_to((directory / RESULTS_DIR).resolve()):
        raise InputError(f"--to {to}: inside {directory / RESULTS_DIR}, which holds no checkpoints")
    to.mkdir(parents=True, exist_ok=True)
    published = []
    for method in results.methods.values():
        if method.seeded:
            entry = _publish(results, method, suite, to)
            if entry is not None:
                published.append(entry)
    prov = results.meta["provenance"]
    index = {
        "command": results.meta.get("command", ""),
        "git_commit": prov["git_commit"],
        "dynamics": results.dynamics,
        "chosen_by": f"the highest mean success on {suite} over the method's seeds",
        "checkpoints": [asdict(p) for p in published],
    }
    write_json(to / INDEX_FILE, index, "the checkpoints' index")
    log.info("checkpoints: %d methods -> %s", len(published), to)
    return published


__all__ = ["INDEX_FILE", "Published", "best_seed", "export_checkpoints"]
