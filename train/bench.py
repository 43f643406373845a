"""``p3at bench``: train presets over seeds, evaluate them, and write a report beside the paper's.

::

    p3at bench --presets paper-classic,paper-improved --seeds 5 --backend local --out logs/bench

One *job* trains one preset with one seed (:func:`p3at_mj_train.loop.train`), evaluates its
``best.pt`` on every test suite (:func:`p3at_mj_train.evaluate.run_eval`) and drives it greedily
through the ``paper`` world, keeping the path (Figure 7, Table 2). One more job runs the APF
planner, the classical baseline, through the same evaluation code. Jobs run in parallel processes on
this machine (``--backend local``, ``--jobs`` at a time) or as tasks on a Ray cluster (``--backend
ray``, ``ray.init(address=...)``; without ``--address`` a local Ray instance is started). Either way
the job directories are written under ``OUT/runs/``, so a Ray cluster needs ``OUT`` on a filesystem
its nodes share, and ``p3at-mj`` installed on them.

Re-running the command skips finished jobs: a job is finished when its directory holds
``done.json``, written after its last stage. An unfinished job continues its training from its
last checkpoint (Ctrl-C writes one), or starts again from scratch when it has none. A failing
job is logged with its error and log file, listed in the report, and makes the command exit 1 once
the other jobs are done. Once all jobs have ended, :func:`p3at_mj_train.report.write_report` writes
``OUT/report.md``, ``OUT/report.json`` and the figures.

Job directory ``OUT/runs/<preset>-s<seed>/`` (``OUT/runs/apf/`` for the planner)::

    job.json      the job: preset, seed, configuration, suites (written first)
    job.log       everything the job logged
    run/          the training run (p3at_mj_train.loop: summary.json, curves.csv, best.pt, ...)
    eval/<suite>.json   metrics of best.pt on each suite (p3at_mj_train.evaluate.run_eval)
    paper.json    the greedy episode in the paper world: metrics and the driven path
    done.json     the finish marker: wall time and steps per second
    error.json    only for a failed job: the error and its traceback
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import logging
import math
import multiprocessing
import os
import shutil
import sys
import time
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm
from tqdm.contrib.logging import logging_redirect_tqdm

from p3at_mj.errors import InputError, P3atError
from p3at_mj.files import atomic_write, file_log
from p3at_mj.worlds.io import load_worlds, locate, read_suite_index, resolve_suite
from p3at_mj_train.baselines import BASELINES, baseline_config, baseline_policy, is_baseline
from p3at_mj_train.bench_data import export_results, rebuild
from p3at_mj_train.cli import add_config_flags, config_texts
from p3at_mj_train.config import (
    PRESETS,
    TrainConfig,
    current_names,
    field_names,
    get_preset,
    parse_value,
)
from p3at_mj_train.envs import make_env, nav_of
from p3at_mj_train.provenance import provenance
from p3at_mj_train.report import write_report

log = logging.getLogger(__name__)

DEFAULT_PRESETS = ("paper-classic", "paper-improved")
"""The presets compared by default: Table 1 without and with APF shaping."""

DEFAULT_SEEDS = 10
"""Seeds per preset by default: with 3 per arm the seed level of the two-level bootstrap is thin
(docs/benchmark.md, the A/A check), 10 is the least a verdict is drawn from."""

DEFAULT_TOTAL_STEPS = 200_000
"""Training steps per job by default: the default 20 jobs (two presets x ten seeds) and the four
planner jobs took 44 minutes on the 2-core development machine (docs/benchmark.md, Budget)."""

DEFAULT_SUITES = ("bench-easy", "bench-medium", "bench-hard")
"""The frozen suites every job is evaluated on by default (200 worlds each, never tuned on)."""

BENCH_VALIDATION: dict[str, int] = {"val_every": 5_000, "val_worlds": 25}
"""The learning-speed protocol of a benchmark job (a preset file's or ``--FIELD`` value wins): a
validation every 5000 steps (40 points over the default budget, plus step 0 and the end) on 25 fixed
validation worlds."""

DEFAULT_PAPER_WORLD = "paper"
"""The world of Figure 7 and Table 2."""

PAPER_EPISODE_SLACK = 3.0
"""The paper-world episode may last this many times the decisions its A* path needs (the
presets' 400 decisions cover only 32 m at 0.8 m/s, against a 28.6 m reference)."""

APF_JOB = "apf"
"""Name of the APF planner's job and its label in the report."""

DEFAULT_BASELINES = ("apf", "apf-best", "dwa", "dwa-best")
"""The planner jobs of a benchmark by default (:data:`p3at_mj_train.baselines.BASELINES`): APF
and DWA at the first preset's control period and at their best one."""

BACKENDS = ("local", "ray")
"""Where the jobs run."""


@dataclass(frozen=True)
class Job:
    """One unit of work: train one preset with one seed and evaluate it (or evaluate the APF).

    Attributes:
        name: Directory name, ``<preset>-s<seed>`` or ``apf``.
        preset: The preset's label (``apf`` for the planner).
        seed: The training seed (None for the APF).
        config: The full :class:`~p3at_mj_train.config.TrainConfig` as a dict (None for the APF).
        suites: Suites to evaluate on (directories or shipped names).
        paper_world: The suite or world of Figure 7.
        directory: The job directory.
    """

    name: str
    preset: str
    seed: int | None
    config: dict[str, Any] | None
    suites: tuple[str, ...]
    paper_world: str
    directory: str

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return {**dataclasses.asdict(self), "suites": list(self.suites)}


@dataclass
class JobResult:
    """What a job reported back.

    Attributes:
        name: The job's name.
        ok: Whether it finished.
        wall_s: Seconds it ran.
        error: One line naming the error (failed jobs).
        log: The job's log file.
        skipped: Whether it had finished in an earlier invocation.
    """

    name: str
    ok: bool
    wall_s: float = 0.0
    error: str | None = None
    log: str | None = None
    skipped: bool = False

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return dataclasses.asdict(self)


def suite_key(suite: str) -> str:
    """The name under which a suite's metrics are filed: its folder name."""
    return Path(suite.rstrip("/")).name


# --- planning -------------------------------------------------------------------------------------


def resolve_preset(spec: str) -> tuple[str, TrainConfig]:
    """A preset name, or a JSON file of configuration fields, as ``(label, config)``.

    A JSON file holds :class:`~p3at_mj_train.config.TrainConfig` fields and optionally ``"preset"``,
    the preset they override (default: the ``improved`` defaults); its label is the file's stem.
    The benchmark's validation protocol (:data:`BENCH_VALIDATION`) replaces the preset's own; a
    file's fields replace both.

    Raises:
        InputError: For an unknown preset or an unreadable or invalid file.
    """
    if spec in PRESETS:
        return spec, get_preset(spec).replace(**BENCH_VALIDATION)
    path = Path(spec)
    if path.suffix == ".json":
        if not path.is_file():
            raise InputError(f"no preset file {spec!r}")
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(f"preset file {spec!r} cannot be read: {exc}") from None
        if not isinstance(data, dict):
            raise InputError(f"preset file {spec!r} must hold a JSON object")
        base = get_preset(str(data.pop("preset"))) if "preset" in data else TrainConfig()
        base = base.replace(**BENCH_VALIDATION)
        return path.stem, TrainConfig.from_dict({**base.to_dict(), **data})
    raise InputError(
        f"unknown preset {spec!r}; choose from {', '.join(PRESETS)} or give a .json config file"
    )


def parse_overrides(items: Sequence[str]) -> dict[str, Any]:
    """``FIELD=VALUE`` strings as typed configuration overrides.

    Raises:
        InputError: For a malformed item, an unknown field or a value that does not parse.
    """
    names = set(field_names())
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip().replace("-", "_")
        key = next(iter(current_names({key: None})))
        if not sep or not key:
            raise InputError(f"--set expects FIELD=VALUE, got {item!r}")
        if key not in names:
            raise InputError(f"--set: unknown configuration field {key!r}")
        if key in ("seed", "total_steps"):
            raise InputError(f"--set {key}: use --seeds / --total-steps")
        out[key] = parse_value(key, value)
    return out


def check_suite(suite: str) -> None:
    """Fail early with one line when a suite does not exist.

    Raises:
        InputError: When ``suite`` is neither a path nor a shipped suite.
    """
    locate(suite)


def plan_jobs(
    presets: Sequence[str],
    seeds: int,
    total_steps: int,
    suites: Sequence[str],
    out: Path,
    overrides: dict[str, Any] | None = None,
    paper_world: str = DEFAULT_PAPER_WORLD,
    apf: bool = True,
    baselines: Sequence[str] = DEFAULT_BASELINES,
) -> tuple[list[str], list[Job]]:
    """Every job of a benchmark, in a fixed order (presets, then seeds, then the planners).

    Args:
        presets: Preset names or JSON config files.
        seeds: Seeds per preset (seeds ``0 .. seeds - 1``).
        total_steps: Training steps per job.
        suites: Suites to evaluate on.
        out: The benchmark directory.
        overrides: Configuration fields set in every preset.
        paper_world: The world of Figure 7.
        apf: Add the planners' jobs.
        baselines: The planners (:data:`p3at_mj_train.baselines.BASELINES`), one job each.

    Returns:
        The preset labels, in order, and the jobs.

    Raises:
        InputError: On a bad preset, seed count, budget, override or suite.
    """
    if not presets:
        raise InputError("--presets needs at least one preset")
    if seeds < 1:
        raise InputError(f"--seeds must be at least 1, got {seeds}")
    if total_steps < 1:
        raise InputError(f"--total-steps must be at least 1, got {total_steps}")
    if not suites:
        raise InputError("--suite needs at least one suite")
    for suite in (*suites, paper_world):
        check_suite(suite)
    keys = [suite_key(s) for s in suites]
    if len(set(keys)) != len(keys):
        raise InputError(f"suites must have distinct folder names, got {', '.join(keys)}")
    unknown = [b for b in baselines if b not in BASELINES]
    if unknown:
        raise InputError(f"--baselines: unknown {unknown[0]!r}; expected {', '.join(BASELINES)}")
    labels: list[str] = []
    jobs: list[Job] = []
    for spec in presets:
        label, base = resolve_preset(spec)
        if label in labels or label in BASELINES:
            raise InputError(f"preset {label!r} is given twice (or is named like a planner)")
        labels.append(label)
        for seed in range(seeds):
            cfg = base.replace(**(overrides or {}), total_steps=total_steps, seed=seed)
            name = f"{label}-s{seed}"
            jobs.append(
                Job(name, label, seed, cfg.to_dict(), tuple(suites), paper_world, str(out / name))
            )
    if apf:
        # The planners drive in the env of the first preset (control period, speed, episode
        # length), so their numbers compare with the learners' (a -best one changes the period).
        env_cfg = jobs[0].config
        for name in dict.fromkeys(baselines):
            jobs.append(Job(name, name, None, env_cfg, tuple(suites), paper_world, str(out / name)))
    return labels, jobs


def job_done(job: Job) -> bool:
    """Whether a job finished in an earlier invocation (its ``done.json`` exists)."""
    return (Path(job.directory) / "done.json").is_file()


def check_finished_match(job: Job) -> None:
    """Refuse to reuse a finished job that was run with another configuration or suites.

    Raises:
        InputError: When ``job.json`` of a finished job differs from ``job``.
    """
    spec_file = Path(job.directory) / "job.json"
    if not spec_file.is_file():
        return
    try:
        old = json.loads(spec_file.read_text())
    except (OSError, ValueError):
        return
    new = job.to_dict()
    if isinstance(old.get("config"), dict):
        # Fields added to TrainConfig since (with defaults that keep the old behaviour) do not
        # make a finished job different.
        with contextlib.suppress(P3atError):
            old["config"] = TrainConfig.from_dict(old["config"]).to_dict()
    differ = sorted(
        k
        for k in ("config", "suites", "paper_world")
        if json.dumps(old.get(k), sort_keys=True) != json.dumps(new[k], sort_keys=True)
    )
    if not differ:
        return
    fields: list[str] = []
    if "config" in differ and old.get("config") and new["config"]:
        fields = sorted(k for k in new["config"] if old["config"].get(k) != new["config"][k])
    what = ", ".join(differ) + (f" ({', '.join(fields)})" if fields else "")
    raise InputError(
        f"{job.directory} finished with another {what}; use another --out or delete that folder"
    )


# --- one job, in a worker -------------------------------------------------------------------------


def paper_episode_limit(cfg: TrainConfig, reference_length: float) -> int:
    """Decisions allowed in the paper world: :data:`PAPER_EPISODE_SLACK` times the A* path."""
    per_step = cfg.speed * cfg.control_period
    return max(cfg.max_episode_steps, math.ceil(PAPER_EPISODE_SLACK * reference_length / per_step))


def rollout(
    target: str, world_source: str, seed: int = 0, apf_config: TrainConfig | None = None
) -> dict[str, Any]:
    """Drive a policy greedily through the first world of a suite and keep its path.

    Args:
        target: A run directory, a checkpoint, or a planner (``apf``, ``apf-best``, ``dwa``, ...).
        world_source: A suite directory, shipped suite name or world directory.
        seed: Reset seed.
        apf_config: The env settings the APF planner drives with (the default preset's if
            None).

    Returns:
        ``{"world_id", "episode": Episode.to_dict(), "path": [[x, y], ...], "max_steps"}``.
    """
    from p3at_mj_train.evaluate import (
        Policy,
        load_checkpoint,
        q_policy,
        resolve_checkpoint,
        run_episode,
    )

    world = load_worlds(world_source)[0]
    planner = is_baseline(target)
    policy: Policy
    if planner:
        cfg = baseline_config(target, apf_config or TrainConfig())
    else:
        cfg, policy = q_policy(load_checkpoint(resolve_checkpoint(target)))
    limit = paper_episode_limit(cfg, float(world.reference_length))
    env = make_env(cfg.replace(max_episode_steps=limit), world)
    if planner:
        policy = baseline_policy(target, env)
    try:
        episode = run_episode(env, policy, seed, world)
        assert episode is not None
        path = np.asarray(nav_of(env).path, dtype=np.float64)
    finally:
        env.close()
    return {
        "world_id": str(world.id),
        "max_steps": limit,
        "episode": episode.to_dict(),
        "path": [[round(float(x), 4), round(float(y), 4)] for x, y in path],
    }


def _write_json(path: Path, data: Any) -> None:
    atomic_write(path, lambda tmp: tmp.write_text(json.dumps(data, indent=2) + "\n"))


def run_job(job: Job) -> JobResult:
    """Run one job to its end; never raises (a failure comes back as a :class:`JobResult`).

    A job whose training an earlier attempt left unfinished (Ctrl-C, or a failure after a
    checkpoint) continues from its ``run/last.pt``, exactly as ``p3at train --resume`` would, when
    it is the same job (its ``job.json`` is unchanged); any other unfinished directory is removed
    and the job starts from scratch.

    Args:
        job: The job.

    Returns:
        Its result.
    """
    directory = Path(job.directory)
    if job_done(job):
        return JobResult(job.name, True, log=str(directory / "job.log"), skipped=True)
    resume = resumable(job)
    if directory.exists() and not resume:
        shutil.rmtree(directory)
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "error.json").unlink(missing_ok=True)
    log_path = directory / "job.log"
    handler = file_log(log_path)
    root = logging.getLogger()
    old_level = root.level
    root.addHandler(handler)
    if root.level == logging.NOTSET or root.level > logging.INFO:
        root.setLevel(logging.INFO)
    t0 = time.perf_counter()
    try:
        _write_json(directory / "job.json", job.to_dict())
        if resume:
            log.info("job %s: continuing the unfinished training in %s", job.name, directory)
        done = _run_stages(job, directory, resume)
        wall = time.perf_counter() - t0
        _write_json(directory / "done.json", {"name": job.name, "wall_s": round(wall, 2), **done})
        log.info("job %s finished in %.0f s", job.name, wall)
        return JobResult(job.name, True, wall_s=wall, log=str(log_path))
    except Exception as exc:  # a job's failure must not take the others down
        wall = time.perf_counter() - t0
        message = f"{type(exc).__name__}: {exc}".splitlines()[0]
        log.error("job %s failed: %s\n%s", job.name, message, traceback.format_exc())
        _write_json(
            directory / "error.json",
            {"name": job.name, "error": message, "traceback": traceback.format_exc()},
        )
        return JobResult(job.name, False, wall_s=wall, error=message, log=str(log_path))
    finally:
        root.removeHandler(handler)
        root.setLevel(old_level)
        handler.close()


def resumable(job: Job) -> bool:
    """Whether an earlier attempt at ``job`` left a training checkpoint to continue from."""
    directory = Path(job.directory)
    if job.config is None or not (directory / "run" / "last.pt").is_file():
        return False
    try:
        earlier = json.loads((directory / "job.json").read_text())
    except (OSError, ValueError):
        return False
    return earlier == json.loads(json.dumps(job.to_dict()))


def _run_stages(job: Job, directory: Path, resume: bool = False) -> dict[str, Any]:
    """Train (unless APF), evaluate on every suite, roll out in the paper world.

    With ``resume``, the training continues from ``run/last.pt``.
    """
    from p3at_mj_train.evaluate import run_eval

    target = job.name
    done: dict[str, Any] = {}
    apf_config = None
    if job.seed is None:  # a planner
        apf_config = TrainConfig.from_dict(job.config) if job.config else None
    else:
        from p3at_mj_train.loop import train

        assert job.config is not None  # only the APF job has none
        cfg = TrainConfig.from_dict(job.config)
        # one process per job: the benchmark fills the cores with jobs already
        summary = train(cfg, directory / "run", resume=resume, progress=False, actor=False)
        if summary.get("interrupted"):
            raise RuntimeError("training was interrupted")
        done = {"steps": summary["steps"], "steps_per_s": summary["steps_per_s"]}
        target = str(directory / "run")
    (directory / "eval").mkdir(exist_ok=True)
    for suite in job.suites:
        out = str(directory / "eval" / f"{suite_key(suite)}.json")
        run_eval(target, suite, out=out, apf_config=apf_config)
    _write_json(directory / "paper.json", rollout(target, job.paper_world, apf_config=apf_config))
    return done


# --- backends -------------------------------------------------------------------------------------


def run_local(jobs: Sequence[Job], workers: int) -> Iterator[JobResult]:
    """Run jobs in parallel processes on this machine (``spawn``: no state shared with us).

    Args:
        jobs: The jobs.
        workers: Processes at once.

    Yields:
        Each job's result as it ends.
    """
    if not jobs:
        return
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=workers, mp_context=context) as pool:
        futures = {pool.submit(run_job, job): job for job in jobs}
        pending = set(futures)
        try:
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for future in finished:
                    job = futures[future]
                    try:
                        yield future.result()
                    except Exception as exc:  # the worker process died (e.g. killed for memory)
                        yield _crashed(job, exc)
        except BaseException:  # Ctrl-C: do not start the queued jobs
            pool.shutdown(wait=True, cancel_futures=True)
            raise


def run_ray(jobs: Sequence[Job], workers: int, address: str | None = None) -> Iterator[JobResult]:
    """Run jobs as Ray tasks, one CPU each.

    Args:
        jobs: The jobs.
        workers: CPUs of the local Ray instance started when no ``address`` is given.
        address: The cluster to connect to (``ray.init(address=...)``), e.g. ``auto`` or
            ``ray://host:10001``.

    Yields:
        Each job's result as it ends.

    Raises:
        InputError: When ray is not installed or the cluster cannot be reached.
    """
    ray = import_ray()
    if not jobs:
        return
    started = not ray.is_initialized()
    if started:
        try:
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise InputError(f"cannot start or reach Ray at {address or 'local'}: {exc}") from None
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(run_job)
        refs = {task.remote(job): job for job in jobs}
        while refs:
            ready, _ = ray.wait(list(refs), num_returns=1)
            for ref in ready:
                job = refs.pop(ref)
                try:
                    yield ray.get(ref)
                except Exception as exc:  # the task's worker died
                    yield _crashed(job, exc)
    finally:
        if started:
            ray.shutdown()


def import_ray() -> Any:
    """Import ray, or fail with one line saying how to install it.

    Raises:
        InputError: When ray is not installed.
    """
    try:
        import ray
    except ImportError:
        raise InputError(
            "--backend ray needs ray: pip install 'p3at-mj[ray]' (or use --backend local)"
        ) from None
    return ray


def _crashed(job: Job, exc: BaseException) -> JobResult:
    message = f"worker died: {type(exc).__name__}: {exc}".splitlines()[0]
    return JobResult(job.name, False, error=message, log=str(Path(job.directory) / "job.log"))


# --- the command ----------------------------------------------------------------------------------


@dataclass
class BenchOptions:
    """Everything ``p3at bench`` was asked for.

    Attributes:
        presets: Preset names or JSON config files.
        seeds: Seeds per preset.
        total_steps: Training steps per job.
        suites: Suites to evaluate on.
        out: The benchmark directory.
        backend: ``local`` or ``ray``.
        address: Ray cluster address.
        jobs: Jobs at once (local processes, or CPUs of a local Ray instance).
        overrides: ``FIELD=VALUE`` configuration overrides for every preset.
        paper_world: The world of Figure 7.
        apf: Include the planners.
        baselines: The planners, one job each.
        progress: Show the progress bar.
    """

    presets: list[str] = field(default_factory=lambda: list(DEFAULT_PRESETS))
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
    baselines: list[str] = field(default_factory=lambda: list(DEFAULT_BASELINES))
    progress: bool = True


SIM_SECONDS_PER_S = 260.0
"""Simulated seconds (training steps and validation and evaluation episodes at half their step
limit, times the control period) per wall-clock second of one job with two jobs on the 2-core
development machine, for the estimate printed before a benchmark starts. Fitted to the committed
runs: a `paper-*` job (52,000 simulated s by this count) took about 200 s, a `classic` /
`improved` job (81,000 s) about 310 s."""


def job_wall_s(job: Job) -> float | None:
    """The wall time a finished job recorded in its ``done.json`` (None without one)."""
    with contextlib.suppress(OSError, ValueError, KeyError, TypeError):
        return float(json.loads((Path(job.directory) / "done.json").read_text())["wall_s"])
    return None


def estimate_seconds(pending: Sequence[Job], finished: Sequence[Job], workers: int) -> float:
    """How long the pending jobs will take, roughly, before they start.

    A job's time is the median ``wall_s`` of the finished jobs of the same preset in this
    benchmark when there are any; otherwise its simulated time (training steps, plus every
    validation and evaluation episode at half its step limit) over :data:`SIM_SECONDS_PER_S`.
    Jobs run ``workers`` at a time: the total is the larger of the summed time over ``workers``
    and the longest job.

    Returns:
        Seconds (0 without pending jobs).
    """
    measured: dict[str, list[float]] = {}
    for job in finished:
        wall = job_wall_s(job)
        if wall is not None:
            measured.setdefault(job.preset, []).append(wall)
    times = []
    for job in pending:
        if measured.get(job.preset):
            times.append(float(np.median(measured[job.preset])))
            continue
        cfg = TrainConfig.from_dict(job.config) if job.config else TrainConfig()
        worlds = 1
        for suite in job.suites:
            with contextlib.suppress(P3atError):
                worlds += len(read_suite_index(resolve_suite(suite))["worlds"])
        episodes = worlds
        if job.seed is not None and cfg.val_every > 0:
            episodes += cfg.total_steps // cfg.val_every * cfg.val_worlds
        train_steps = 0 if job.seed is None else cfg.total_steps
        steps = train_steps + episodes * cfg.max_episode_steps / 2
        times.append(steps * cfg.control_period / SIM_SECONDS_PER_S)
    if not times:
        return 0.0
    return max(sum(times) / max(1, workers), max(times))


def bench(
    opts: BenchOptions,
    runner: Callable[[Sequence[Job]], Iterator[JobResult]] | None = None,
) -> tuple[Path, list[JobResult]]:
    """Run a benchmark and write its report.

    Args:
        opts: The options.
        runner: Runs the pending jobs (default: the backend of ``opts``); tests pass their own.

    Returns:
        The report file and every job's result (finished earlier ones marked ``skipped``).

    Raises:
        InputError: On bad options (before any job starts).
    """
    _check_options(opts)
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
        opts.baselines,
    )
    finished = [j for j in jobs if job_done(j)]
    for job in finished:
        check_finished_match(job)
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
        "seeds": opts.seeds,
        "total_steps": opts.total_steps,
        "suites": [suite_key(s) for s in opts.suites],
        "suite_sources": list(opts.suites),
        "paper_world": opts.paper_world,
        "overrides": list(opts.overrides),
        "wall_s": round(time.perf_counter() - t0, 1),
        "jobs": [r.to_dict() for r in ordered],
        "provenance": prov,
    }
    results_dir = export_results(out, meta)
    report = write_report(out, meta, runs=results_dir)
    if failures:
        log.error("%d of %d jobs failed; see %s", len(failures), len(jobs), report)
    log.info("report: %s", report)
    return report, ordered


def _check_options(opts: BenchOptions) -> None:
    """Refuse bad options before any job starts.

    Raises:
        InputError: An unknown backend, no jobs at once, an address without Ray, Ray missing.
    """
    if opts.backend not in BACKENDS:
        raise InputError(f"--backend must be one of {', '.join(BACKENDS)}, got {opts.backend!r}")
    if opts.jobs < 1:
        raise InputError(f"--jobs must be at least 1, got {opts.jobs}")
    if opts.address and opts.backend != "ray":
        raise InputError("--address needs --backend ray")
    if opts.backend == "ray":
        import_ray()


def _backend(opts: BenchOptions) -> Callable[[Sequence[Job]], Iterator[JobResult]]:
    """The runner of the chosen backend: local processes or Ray tasks, ``opts.jobs`` at once."""
    if opts.backend == "ray":
        return lambda jobs: run_ray(jobs, opts.jobs, opts.address)
    return lambda jobs: run_local(jobs, opts.jobs)


def _run_pending(
    pending: Sequence[Job],
    runner: Callable[[Sequence[Job]], Iterator[JobResult]],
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
        f"--seeds {opts.seeds}",
        f"--total-steps {opts.total_steps}",
        f"--suite {','.join(opts.suites)}",
        f"--backend {opts.backend}",
    ]
    if opts.address:
        args.append(f"--address {opts.address}")
    for item in opts.overrides:
        key, _, value = item.partition("=")
        args.append(f"--{key.strip().replace('_', '-')} {value}")
    if opts.paper_world != DEFAULT_PAPER_WORLD:
        args.append(f"--paper-world {opts.paper_world}")
    if not opts.apf:
        args.append("--no-apf")
    elif list(opts.baselines) != list(DEFAULT_BASELINES):
        args.append(f"--baselines {','.join(opts.baselines)}")
    args.append(f"--out {opts.out}")
    return args


def default_jobs() -> int:
    """Processes at once by default: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def register(subparsers: Any, name: str, help_text: str) -> None:
    """Add the ``bench`` parser.

    Args:
        subparsers: The ``p3at`` subparsers action.
        name: ``bench``.
        help_text: One-line help.
    """
    p = subparsers.add_parser(
        name,
        help=help_text,
        description=(
            "Train every preset on every seed, evaluate each on the suites and in the paper "
            "world, add the APF planner, and write OUT/report.md with figures (the paper's "
            "Figures 5-7 and Table 2 beside ours). Finished jobs are not run again; a failed "
            "job is reported and the command exits 1 after the others."
        ),
        # no abbreviations: the report subcommand's --to would be taken for --total-steps or
        # --torch-threads before the subcommand sees it
        allow_abbrev=False,
    )
    p.add_argument(
        "--presets",
        default=",".join(DEFAULT_PRESETS),
        help="comma-separated preset names or .json config files "
        f"(default {','.join(DEFAULT_PRESETS)}; presets: {', '.join(PRESETS)})",
    )
    p.add_argument("--seeds", type=int, default=DEFAULT_SEEDS, help="seeds 0..K-1 per preset")
    p.add_argument(
        "--total-steps",
        type=int,
        default=DEFAULT_TOTAL_STEPS,
        help=f"training steps per job (default {DEFAULT_TOTAL_STEPS}: about 40 min for the "
        "default 20 jobs and 4 planners on 2 cores)",
    )
    p.add_argument(
        "--suite",
        action="append",
        default=None,
        help=f"suite(s) to evaluate on, comma-separated or repeated (default "
        f"{','.join(DEFAULT_SUITES)})",
    )
    p.add_argument(
        "--paper-world",
        default=DEFAULT_PAPER_WORLD,
        help=f"suite or world of Figure 7 and Table 2 (default {DEFAULT_PAPER_WORLD})",
    )
    p.add_argument("--backend", default="local", help="local (processes here) or ray")
    p.add_argument("--address", default=None, help="Ray cluster address (default: start one)")
    p.add_argument(
        "--jobs",
        type=int,
        default=default_jobs(),
        help="jobs at once: local processes or CPUs of a local Ray (default: the cores)",
    )
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="FIELD=VALUE",
        help="deprecated: the configuration flags below say the same (--gamma 0.9)",
    )
    p.add_argument(
        "--baselines",
        default=",".join(DEFAULT_BASELINES),
        help=f"planner jobs, comma-separated (default {','.join(DEFAULT_BASELINES)}; "
        "also dwa-best)",
    )
    p.add_argument("--no-apf", action="store_true", help="leave out the planners")
    p.add_argument("--out", default="logs/bench", help="benchmark directory (default logs/bench)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_config_flags(p, "configuration of every preset", skip=frozenset({"seed", "total_steps"}))
    p.set_defaults(func=_handler)
    actions = p.add_subparsers(dest="bench_action", metavar="[report]")
    rebuild = actions.add_parser(
        "report",
        help="rebuild the report of a benchmark from its committed results, without training",
        description="Write DIR/report.md, report.json and the figures again from DIR/results/ "
        "(the per-episode results, curves and meta.json that p3at bench wrote).",
    )
    rebuild.add_argument("dir", type=Path, help="the benchmark directory (holds results/)")
    rebuild.add_argument("--to", type=Path, default=None, help="write the report here instead")
    rebuild.set_defaults(func=_report_handler)


def _report_handler(args: argparse.Namespace) -> int:
    report = rebuild(args.dir, args.to)
    log.info("report: %s", report)
    return 0


def _split(values: Sequence[str]) -> list[str]:
    return [part.strip() for v in values for part in v.split(",") if part.strip()]


def _handler(args: argparse.Namespace) -> int:
    opts = BenchOptions(
        presets=_split([args.presets]),
        seeds=args.seeds,
        total_steps=args.total_steps,
        suites=_split(args.suite) if args.suite else list(DEFAULT_SUITES),
        out=args.out,
        backend=args.backend,
        address=args.address,
        jobs=args.jobs,
        overrides=list(args.overrides) + [f"{k}={v}" for k, v in config_texts(args).items()],
        paper_world=args.paper_world,
        apf=not args.no_apf,
        baselines=_split([args.baselines]),
        progress=not args.no_progress and sys.stderr.isatty(),
    )
    _, results = bench(opts)
    return 1 if any(not r.ok for r in results) else 0


__all__ = [
    "APF_JOB",
    "BACKENDS",
    "DEFAULT_PRESETS",
    "DEFAULT_SEEDS",
    "DEFAULT_SUITES",
    "DEFAULT_TOTAL_STEPS",
    "BenchOptions",
    "Job",
    "JobResult",
    "bench",
    "plan_jobs",
    "register",
    "rollout",
    "run_job",
    "run_local",
    "run_ray",
]
