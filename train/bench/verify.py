"""What a benchmark's results must show before the leaderboard lists them.

``p3at bench`` records in ``results/meta.json`` the digest of every frozen suite it evaluated on
(``suite_hashes``, :func:`suite_hashes`, from :func:`p3at_mj.worlds.frozen.suite_digest`).
:func:`verify_results` reads a results folder the way the report does
(:func:`p3at_mj_train.bench.data.read_meta`, :func:`p3at_mj_train.bench.report.scores.load_job`)
and refuses it, with one line naming the file, the field and the value, unless:

- **suite hashes**: every frozen suite it lists (``bench-easy``, ``bench-medium``, ``bench-hard``)
  has the digest of the suite this package ships (itself checked against its manifest), the
  primary suite (:data:`PRIMARY_SUITE`) is among them, and every run's evaluation on a frozen
  suite holds one episode per shipped world, in the suite's order;
- **seeds**: every job listed finished, each trained method has exactly the seeds ``meta.json``
  says (:func:`p3at_mj_train.bench.jobs.preset_seeds`), and each run's ``job.json``, configuration
  and ``run/summary.json`` carry its seed; a planner is one run without a seed;
- **provenance**: ``meta.json`` names the git commit, the env dynamics its runs drove
  (``dynamics``, :data:`p3at_mj.DYNAMICS` when it ran), the package versions and the hardware,
  and every trained run's summary its own commit and versions.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj import DYNAMICS, WORLDS_DIR
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.worlds.frozen import MANIFEST_FILE, suite_digest, verify_manifest
from p3at_mj.worlds.io import read_json, resolve_suite
from p3at_mj.worlds.seeds import BENCH_SUITES
from p3at_mj_train.bench.data import META_FILE, RESULTS_DIR, read_meta
from p3at_mj_train.bench.jobs import preset_seeds, suite_key
from p3at_mj_train.bench.report.scores import load_job

PRIMARY_SUITE = "bench-medium"
"""The suite the leaderboard ranks on: the frozen suite of the difficulty the presets train on
(``difficulty = "medium"``)."""

SUITE_HASHES = "suite_hashes"
"""The field of ``meta.json`` with each suite's digest (None for a suite that is not frozen)."""


def suite_hashes(sources: Sequence[str]) -> dict[str, str | None]:
    """Suite key -> the digest of the suite a benchmark evaluates on (None: not a frozen suite).

    Args:
        sources: The ``--suite`` values: shipped names or folders.
    """
    return {suite_key(s): suite_digest(resolve_suite(s)) for s in sources}


@dataclass(frozen=True)
class Method:
    """One method of a results folder.

    Attributes:
        label: The label its jobs carry (``job.json``'s ``preset``).
        jobs: :func:`~p3at_mj_train.bench.report.scores.load_job` of each run, in seed order.
        seeded: Whether it trains over seeds (False: a planner, one deterministic run).
    """

    label: str
    jobs: list[dict[str, Any]]
    seeded: bool


@dataclass(frozen=True)
class VerifiedResults:
    """A results folder that passed :func:`verify_results`.

    Attributes:
        directory: The benchmark directory (holds ``results/``), as given.
        meta: Its ``meta.json``.
        suites: The frozen suites it evaluated on, in ``meta.json``'s order.
        methods: Label -> its runs, in the order of ``meta.json``'s jobs.
    """

    directory: Path
    meta: dict[str, Any]
    suites: list[str]
    methods: dict[str, Method]

    @property
    def dynamics(self) -> str:
        """The env dynamics' version its runs drove (``v1``: :data:`p3at_mj.DYNAMICS`)."""
        return str(self.meta["provenance"]["dynamics"])


@functools.cache
def shipped_suite(name: str) -> tuple[str, tuple[str, ...]]:
    """The digest and world ids of a shipped frozen suite, its files checked against its manifest.

    Raises:
        CheckFailedError: The installed suite's files do not match its manifest.
    """
    folder = WORLDS_DIR / name
    verify_manifest(folder)
    digest = suite_digest(folder)
    assert digest is not None  # verify_manifest read the manifest
    ids = tuple(e["id"] for e in read_json(folder / MANIFEST_FILE)["worlds"])
    return digest, ids


def _provenance(path: Path, prov: Any, where: str) -> None:
    """Refuse a provenance record without its commit and versions.

    ``meta.json``'s (``where == "provenance"``) must also name its hardware and dynamics.
    """
    if not isinstance(prov, dict):
        raise FileFormatError(path, where, prov, "expected the provenance (a JSON object)")
    fields: list[tuple[str, type, str]] = [("git_commit", str, "a commit")]
    fields += [("versions", dict, "the package versions")]
    if where == "provenance":
        fields += [("hardware", dict, "the hardware")]
        fields += [("dynamics", str, f"the env dynamics' version (now {DYNAMICS!r})")]
    for key, kind, what in fields:
        value = prov.get(key)
        if not isinstance(value, kind) or not value:
            raise FileFormatError(
                path, f"{where}.{key}" if where else key, value, f"expected {what}"
            )


def _suites(meta_path: Path, meta: dict[str, Any]) -> list[str]:
    """The frozen suites of a benchmark, their recorded digests checked against the shipped ones."""
    hashes = meta.get(SUITE_HASHES)
    if not isinstance(hashes, dict):
        raise FileFormatError(
            meta_path, SUITE_HASHES, hashes, "expected suite -> digest (written by p3at bench)"
        )
    frozen = [s for s in meta["suites"] if s in BENCH_SUITES]
    if PRIMARY_SUITE not in frozen:
        raise FileFormatError(
            meta_path, "suites", meta["suites"], f"the leaderboard ranks on {PRIMARY_SUITE}"
        )
    for suite in frozen:
        shipped = shipped_suite(suite)[0]
        if hashes.get(suite) != shipped:
            raise FileFormatError(
                meta_path,
                f"{SUITE_HASHES}.{suite}",
                hashes.get(suite),
                f"not the shipped frozen suite's digest {shipped}",
            )
    return frozen


def _episodes(path: Path, metrics: dict[str, Any] | None, suite: str) -> None:
    """Refuse an evaluation that is not one episode per shipped world, in the suite's order."""
    if metrics is None:
        raise FileFormatError(path, "<file>", None, "missing or not JSON")
    ids = [e.get("world_id") for e in metrics.get("episode_results") or []]
    expected = shipped_suite(suite)[1]
    for k, (got, want) in enumerate(zip(ids, expected, strict=False)):
        if got != want:
            field = f"episode_results[{k}].world_id"
            raise FileFormatError(path, field, got, f"expected {want} (the shipped {suite})")
    if len(ids) != len(expected):
        raise FileFormatError(
            path, "episode_results", f"{len(ids)} episodes", f"expected {len(expected)}"
        )


def _run(d: Path, job: dict[str, Any], name: str, suites: Sequence[str]) -> tuple[str, Any]:
    """Check one finished job; its label and seed."""
    spec = job["job"]
    if not isinstance(spec, dict):
        raise FileFormatError(d / "job.json", "<file>", None, "missing or not JSON")
    label, seed = spec.get("preset"), spec.get("seed")
    if spec.get("name") != name or not isinstance(label, str):
        raise FileFormatError(d / "job.json", "name", spec.get("name"), f"expected {name}")
    if seed is not None:
        summary = job["summary"]
        if not isinstance(summary, dict):
            raise FileFormatError(d / "run" / "summary.json", "<file>", None, "missing or not JSON")
        configured = (spec.get("config") or {}).get("seed")
        if configured != seed:
            raise FileFormatError(d / "job.json", "config.seed", configured, f"expected {seed}")
        if summary.get("seed") != seed:
            path = d / "run" / "summary.json"
            raise FileFormatError(path, "seed", summary.get("seed"), f"expected {seed}")
        _provenance(d / "run" / "summary.json", summary, "")
    for suite in suites:
        _episodes(d / "eval" / f"{suite}.json", job["eval"].get(suite), suite)
    return label, seed


def verify_results(directory: Path) -> VerifiedResults:
    """Read a benchmark's results and check its suite hashes, seeds and provenance.

    Args:
        directory: A benchmark directory holding ``results/`` (``p3at bench``'s ``--out``, or its
            committed copy).

    Returns:
        The folder's methods and runs.

    Raises:
        InputError: No such folder, or no ``results/meta.json`` in it.
        FileFormatError: A check failed; the message names the file, the field and the value.
        CheckFailedError: The installed frozen suites do not match their manifests.
    """
    if not directory.is_dir():
        raise InputError(f"{directory}: no such folder (a benchmark directory holding results/)")
    meta = read_meta(directory)
    results = directory / RESULTS_DIR
    meta_path = results / META_FILE
    _provenance(meta_path, meta.get("provenance"), "provenance")
    suites = _suites(meta_path, meta)
    runs: dict[str, list[tuple[Any, dict[str, Any]]]] = {}
    for i, record in enumerate(meta["jobs"]):
        name = record["name"]
        if not record["ok"]:
            raise FileFormatError(meta_path, f"jobs[{i}].ok", False, f"job {name} did not finish")
        d = results / name
        if not (d / "done.json").is_file():
            raise FileFormatError(d / "done.json", "<file>", None, f"missing: job {name}")
        job = load_job(d)
        label, seed = _run(d, job, name, suites)
        runs.setdefault(label, []).append((seed, job))
    methods = {}
    for label, seeded_jobs in runs.items():
        seeds = [s for s, _ in seeded_jobs]
        if seeds == [None]:  # a planner: one run
            methods[label] = Method(label, [seeded_jobs[0][1]], seeded=False)
            continue
        if not all(isinstance(s, int) for s in seeds) or sorted(seeds) != preset_seeds(
            label, int(meta["seeds"])
        ):
            shown = ", ".join(map(str, seeds))
            raise FileFormatError(meta_path, "seeds", meta["seeds"], f"{label} has seeds {shown}")
        ordered = sorted(seeded_jobs, key=lambda sj: int(sj[0]))
        methods[label] = Method(label, [j for _, j in ordered], seeded=True)
    return VerifiedResults(directory, meta, suites, methods)


__all__ = [
    "PRIMARY_SUITE",
    "SUITE_HASHES",
    "Method",
    "VerifiedResults",
    "shipped_suite",
    "suite_hashes",
    "verify_results",
]
