"""A whole benchmark: plan its jobs, run the pending ones, export the results, write the report.

:func:`bench` is what ``p3at bench`` does (:mod:`p3at_mj_train.bench.cli` turns the command line
into :class:`BenchOptions`). Re-running it skips finished jobs
(:func:`~p3at_mj_train.bench.jobs.job_done`) and refuses a finished job that ran with another
configuration; a failing job is logged with its error and log file and listed in the report.
Once all jobs have ended, :func:`~p3at_mj_train.bench.data.export_results` copies what the report
reads to ``OUT/results/`` and :func:`~p3at_mj_train.bench.report.write_report` writes
``OUT/report.md``, ``OUT/report.json`` and the figures.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tqdm import tqdm
from tqdm.contrib.logging import logging_redirect_tqdm

from p3at_mj.errors import InputError
from p3at_mj.files import LOCK_FILE, folder_lock
from p3at_mj_train.bench.data import RESULTS_DIR, check_folder, export_results
from p3at_mj_train.bench.estimate import estimate_seconds, job_wall_s
from p3at_mj_train.bench.jobs import (
    DEFAULT_BASELINES,
    DEFAULT_PAPER_WORLD,
    DEFAULT_PERTURB_EPISODES,
    DEFAULT_PERTURB_SUITE,
    DEFAULT_PRESETS,
    DEFAULT_SEEDS,
    DEFAULT_SUITES,
    DEFAULT_TOTAL_STEPS,
    Job,
    JobResult,
    check_finished_match,
    check_paper_world,
    check_suite,
    describe_protocol,
    job_done,
    method_labels,
    parse_overrides,
    plan_jobs,
    suite_key,
)
from p3at_mj_train.bench.ray_tasks import RayOptions, check_options, command_args
from p3at_mj_train.bench.report import write_report
from p3at_mj_train.bench.reuse import RUNS_DIR, reuse_finished
from p3at_mj_train.bench.runners import import_ray, run_local, run_ray
from p3at_mj_train.bench.verify import SUITE_HASHES, suite_hashes
from p3at_mj_train.provenance import provenance

log = logging.getLogger(__name__)

Runner = Callable[[Sequence[Job]], Iterator[JobResult]]
"""Runs the pending jobs, yielding each result as it ends (:mod:`p3at_mj_train.bench.runners`)."""

BACKENDS = ("local", "ray")
"""Where the jobs run."""


@dataclass
class BenchOptions:
    """Everything ``p3at bench`` was asked for.

    Attributes:
        presets: Preset names or JSON config files.
        methods: Methods (:data:`p3at_mj_train.methods.METHODS` names or ``module:train``).
        seeds: Seeds per preset and method.
        total_steps: Training steps per job.
        suites: Suites to evaluate on.
        out: The benchmark directory.
        backend: ``local`` or ``ray``.
        address: Ray cluster address.
        jobs: Jobs at once (local processes, or CPUs of a local Ray instance).
        overrides: ``FIELD=VALUE`` configuration overrides for every preset.
        paper_world: The world of Figure 7.
        apf: Include the planners.
        baselines: The planners, one job each; None (not asked for) runs
            :data:`~p3at_mj_train.bench.jobs.DEFAULT_BASELINES` (:meth:`planners`).
        progress: Show the progress bar.
        ray: How the Ray backend uses its cluster (runtime environment, checkpoints, timeout).
        perturb: End every job with a robustness sweep of its policy.
        perturb_suite: The sweeps' suite; None (not asked for) is
            :data:`~p3at_mj_train.bench.jobs.DEFAULT_PERTURB_SUITE`.
        perturb_episodes: The sweeps' episodes per cell; None (not asked for) is
            :data:`~p3at_mj_train.bench.jobs.DEFAULT_PERTURB_EPISODES`.
        reuse: Benchmarks whose finished jobs this one takes instead of running them
            (:mod:`p3at_mj_train.bench.reuse`).
    """

    presets: list[str] = field(default_factory=lambda: list(DEFAULT_PRESETS))
    methods: list[str] = field(default_factory=list)
    seeds: int = DEFAULT_SEEDS
    total_steps: int = DEFAULT_TOTAL_STEPS
    suites: list[str] = field(default_factory=lambda: list(DEFAULT_SUITES))
    out: str = "logs/bench"
    backend: str = "local"
    address: str | None = None
    jobs: int = 2
    overrides: list[str] = field(default_factory=list)
    paper_world: str = DEFAULT_PAPER_WORLD
    apf: bool = True
    baselines: list[str] | None = None
    progress: bool = True
    ray: RayOptions = field(default_factory=RayOptions)
    perturb: bool = False
    perturb_suite: str | None = None
    perturb_episodes: int | None = None
    reuse: list[str] = field(default_factory=list)

    def planners(self) -> list[str]:
        """The planner jobs asked for, or the default ones (whether ``apf`` leaves them out)."""
        return list(DEFAULT_BASELINES if self.baselines is None else self.baselines)

    def sweep(self) -> dict[str, Any] | None:
        """Each job's robustness sweep, ``{"suite", "episodes"}``, or None without ``perturb``."""
        if not self.perturb:
            return None
        suite = DEFAULT_PERTURB_SUITE if self.perturb_suite is None else self.perturb_suite
        episodes = self.perturb_episodes
        return {
            "suite": suite,
            "episodes": DEFAULT_PERTURB_EPISODES if episodes is None else episodes,
        }


def bench(
    opts: BenchOptions,
    runner: Runner | None = None,
) -> tuple[Path, list[JobResult]]:
    """Run a benchmark and write its report.

    Args:
        opts: The options.
        runner: Runs the pending jobs (default: the backend of ``opts``); tests pass their own.

    Returns:
        The report file and every job's result (finished earlier ones marked ``skipped``).

    Raises:
        InputError: On bad options (before any job starts), or another writer holds ``--out``.
    """
    _check_options(opts)
    with folder_lock(opts.out, "p3at bench"):
        return _bench(opts, runner)


def _bench(opts: BenchOptions, runner: Runner | None) -> tuple[Path, list[JobResult]]:
    """:func:`bench` in its locked ``--out``."""
    out = Path(opts.out)
    labels, jobs = plan_jobs(
        opts.presets,
        opts.seeds,
        opts.total_steps,
        opts.suites,
        out / "runs",
        parse_overrides(opts.overrides),
        opts.paper_world,
        opts.apf,
        opts.planners(),
        opts.methods,
        opts.sweep(),
    )
    _check_validation(jobs)
    for job in jobs:  # this benchmark's own finished jobs first: a --reuse fills the rest
        if job_done(job):
            check_finished_match(job)
    reused = reuse_finished(jobs, opts.reuse, opts.suites)
    finished = [j for j in jobs if job_done(j)]
    pending = [j for j in jobs if not job_done(j)]
    log.info(
        "bench %s: %d jobs, %d finished before, %d to run on %s (%d at once); "
        "estimated time: about %.0f min",
        out,
        len(jobs),
        len(finished),
        len(pending),
        opts.backend,
        opts.jobs,
        estimate_seconds(pending, finished, opts.jobs) / 60.0,
    )
    log.info("%s", describe_protocol(jobs, opts.seeds))
    results = {
        j.name: JobResult(j.name, True, log=str(Path(j.directory) / "job.log"), skipped=True)
        for j in finished
    }
    t0 = time.perf_counter()
    results |= _run_pending(pending, runner or _backend(opts), opts.progress)
    failures = [r for r in results.values() if not r.ok]
    ordered = [results[j.name] for j in jobs if j.name in results]
    prov = provenance(time.perf_counter() - t0)
    # the work behind the numbers, also of jobs finished in earlier invocations
    prov["jobs_wall_s"] = round(sum(job_wall_s(j) or 0.0 for j in jobs), 1)
    meta = {
        "command": "p3at bench " + " ".join(_command_line(opts)),
        "backend": opts.backend,
        "presets": labels,
        "methods": method_labels(jobs),
        "seeds": opts.seeds,
        "total_steps": opts.total_steps,
        "suites": [suite_key(s) for s in opts.suites],
        "suite_sources": list(opts.suites),
        SUITE_HASHES: suite_hashes(opts.suites),
        "paper_world": opts.paper_world,
        "overrides": list(opts.overrides),
        "wall_s": round(time.perf_counter() - t0, 1),
        "jobs": [r.to_dict() for r in ordered],
        "provenance": prov,
    }
    if opts.perturb:  # a benchmark without sweeps keeps its meta.json as it was
        meta["perturb"] = opts.sweep()
    if reused:  # likewise one that reused nothing
        meta["reused"] = reused
    results_dir = export_results(out, meta)
    report = write_report(out, meta, runs=results_dir)
    if failures:
        log.error("%d of %d jobs failed; see %s", len(failures), len(jobs), report)
    log.info("report: %s", report)
    return report, ordered


def _check_validation(jobs: Sequence[Job]) -> None:
    """Refuse a trained preset's job without validation, before any job runs.

    A benchmark evaluates each run's ``best.pt``, the checkpoint of its best validation, and its
    report reads ``validation.csv``; a run with ``val_every`` 0 has neither.

    Raises:
        InputError: A preset's configuration has ``val_every`` below 1.
    """
    for job in jobs:
        every = (job.config or {}).get("val_every", 1) if job.method is None else 1
        if every < 1:
            raise InputError(
                f"--val-every {every}: a benchmark validates every run ({job.name}'s best.pt is "
                "the checkpoint of its best validation, and the report reads its validation.csv); "
                "give at least 1"
            )


def _check_options(opts: BenchOptions) -> None:
    """Refuse bad options before any job starts.

    Raises:
        InputError: An unknown backend, no jobs at once, an address or Ray flags without Ray,
            planners asked for and left out, sweep options without ``--perturb``, an ``--out``
            that is no benchmark folder, Ray missing, a suite or the paper world that cannot be
            evaluated (a world missing or broken, one without a reference length).
    """
    if opts.backend not in BACKENDS:
        raise InputError(f"--backend must be one of {', '.join(BACKENDS)}, got {opts.backend!r}")
    if opts.jobs < 1:
        raise InputError(f"--jobs must be at least 1, got {opts.jobs}")
    if opts.address and opts.backend != "ray":
        raise InputError("--address needs --backend ray")
    ray_flags = command_args(opts.ray)
    if ray_flags and opts.backend != "ray":
        raise InputError(f"{' '.join(ray_flags)} needs --backend ray")
    if not opts.apf and opts.baselines is not None:  # asked for, even as the default list
        raise InputError(
            f"--no-apf leaves out the planners, but --baselines {','.join(opts.baselines)} asks "
            "for them: give one of the two"
        )
    sweep = {"--perturb-suite": opts.perturb_suite, "--perturb-episodes": opts.perturb_episodes}
    given = [f"{flag} {value}" for flag, value in sweep.items() if value is not None]
    if given and not opts.perturb:
        raise InputError(f"{' '.join(given)} needs --perturb (the robustness sweeps)")
    _check_out(Path(opts.out))
    for suite in opts.suites:  # a broken world stops the bench now, not after training
        check_suite(suite)
    check_paper_world(opts.paper_world)
    if opts.backend == "ray":
        check_options(opts.ray)
        import_ray()


BENCH_FOLDERS = (RUNS_DIR, RESULTS_DIR)
"""What a benchmark folder holds once its first job has started: its jobs, or their results."""


def _check_out(out: Path) -> None:
    """Refuse an ``--out`` that is a file, or a folder with other things than a benchmark.

    A new or empty folder starts a benchmark; one with ``runs/`` or ``results/`` (an earlier
    run of it, or its committed copy) continues it; one holding only the lock file of a bench
    stopped before its first job starts it too.

    Raises:
        InputError: Naming the path and what it holds.
    """
    check_folder(out, "--out")
    if not out.is_dir() or any((out / name).is_dir() for name in BENCH_FOLDERS):
        return
    held = sorted(p.name for p in out.iterdir() if p.name != LOCK_FILE)
    if held:
        shown = ", ".join(held[:3]) + (", ..." if len(held) > 3 else "")
        raise InputError(
            f"--out {out}: not a benchmark folder (it holds {shown} but no "
            f"{RUNS_DIR}/ or {RESULTS_DIR}/); give a new or empty folder, or a benchmark's"
        )


def _backend(opts: BenchOptions) -> Runner:
    """The runner of the chosen backend: local processes or Ray tasks, ``opts.jobs`` at once."""
    if opts.backend == "ray":
        return lambda jobs: run_ray(jobs, opts.jobs, opts.address, opts.ray)
    return lambda jobs: run_local(jobs, opts.jobs)


def _run_pending(
    pending: Sequence[Job],
    runner: Runner,
    progress: bool,
) -> dict[str, JobResult]:
    """Run the pending jobs, logging each result as it comes; name -> result."""
    results: dict[str, JobResult] = {}
    with (
        logging_redirect_tqdm(),
        tqdm(total=len(pending), unit="job", disable=not progress or not pending) as bar,
    ):
        for result in runner(pending):
            results[result.name] = result
            if result.ok:
                log.info("job %s done in %.0f s", result.name, result.wall_s)
            else:
                log.error("job %s failed: %s (log: %s)", result.name, result.error, result.log)
            bar.update(1)
    return results


def _command_line(opts: BenchOptions) -> list[str]:
    args = [
        f"--presets {','.join(opts.presets)}",
        *([f"--methods {','.join(opts.methods)}"] if opts.methods else []),
        f"--seeds {opts.seeds}",
        f"--total-steps {opts.total_steps}",
        f"--suite {','.join(opts.suites)}",
        f"--backend {opts.backend}",
    ]
    if opts.address:
        args.append(f"--address {opts.address}")
    if opts.backend == "ray":
        args += command_args(opts.ray)
    for item in opts.overrides:
        key, _, value = item.partition("=")
        args.append(f"--{key.strip().replace('_', '-')} {value}")
    if opts.paper_world != DEFAULT_PAPER_WORLD:
        args.append(f"--paper-world {opts.paper_world}")
    if not opts.apf:
        args.append("--no-apf")
    elif opts.planners() != list(DEFAULT_BASELINES):
        args.append(f"--baselines {','.join(opts.planners())}")
    if (sweep := opts.sweep()) is not None:
        args.append(
            f"--perturb --perturb-suite {sweep['suite']} --perturb-episodes {sweep['episodes']}"
        )
    args += [f"--reuse {source}" for source in opts.reuse]
    args.append(f"--out {opts.out}")
    return args


__all__ = [
    "BACKENDS",
    "BenchOptions",
    "Runner",
    "bench",
]
