"""One job of a benchmark, run to its end in a worker: train, evaluate, drive the paper world.

:func:`run_job` trains the job's preset with its seed (:func:`p3at_mj_train.loop.train`),
evaluates its ``best.pt`` and its ``last.pt`` on every test suite
(:func:`p3at_mj_train.evaluate.run_eval`; ``eval/`` and ``eval-last/``) and drives ``best.pt``
greedily through the ``paper`` world, keeping the path (:func:`rollout`: Figure 7, Table 2). A
planner job runs the same evaluation without training. A method's job
(:mod:`p3at_mj_train.methods`) trains its method on the same training worlds and budget and
evaluates the policy it returns the same way (:func:`method_rollout` in the paper world); its final
model stands in for ``best.pt`` (no ``eval-last/``: there is no other network to evaluate), and a
stop during its training fails the job, whose next attempt trains it again from scratch (an SB3
model already saved is evaluated again instead). With ``--perturb`` the job ends with a robustness
sweep of the policy it evaluated (:func:`sweep_stage`: ``best.pt``, the method's model, the
planner itself), written to ``robustness.json`` (``.md``, ``.png``) in its directory; a stop in
the sweep is a stop in the evaluation stages. A job is finished when its directory holds
``done.json``, written after its last stage; an unfinished one continues its training from its
last checkpoint (Ctrl-C writes one), or starts again from scratch when it has none. A training that
a stop interrupted, in whatever phase (its final validation included), is never done: the job
fails with the phase in its error, and the next attempt continues the training; one that a stop
reached in the evaluation stages keeps its finished training, which the next attempt evaluates
again (:mod:`p3at_mj_train.bench.workers` passes a benchmark's stops on to its jobs). A failure is
written to ``error.json`` and returned, never raised, so one job cannot take the others down.
"""

from __future__ import annotations

import json
import logging
import math
import shutil
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from p3at_mj.files import file_log, read_json_object, same_as_written, write_json
from p3at_mj.scene import ModelCache
from p3at_mj.worlds.io import load_worlds
from p3at_mj_train.baselines import baseline_config, baseline_env, baseline_policy, is_baseline
from p3at_mj_train.bench.jobs import (
    LAST_EVAL_DIR,
    Job,
    JobResult,
    current_fields,
    job_done,
    suite_key,
)
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import make_env, nav_of
from p3at_mj_train.methods import (
    MODEL_FILE,
    SUMMARY_FILE,
    Method,
    Trained,
    finished_training,
    method_env,
    method_loader,
    method_of,
    train_method,
)

if TYPE_CHECKING:
    from p3at_mj.worlds.world import World
    from p3at_mj_train.evaluate import Target

log = logging.getLogger(__name__)

PAPER_EPISODE_SLACK = 3.0
"""The paper-world episode may last this many times the decisions its A* path needs (the
presets' 400 decisions cover only 32 m at 0.8 m/s, against a 28.6 m reference)."""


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
    from p3at_mj_train.evaluate import Policy, load_checkpoint, q_policy, resolve_checkpoint

    world = load_worlds(world_source)[0]
    planner = is_baseline(target)
    policy: Policy
    if planner:
        cfg = baseline_config(target, apf_config or TrainConfig())
    else:
        cfg, policy = q_policy(load_checkpoint(resolve_checkpoint(target)))
    limit = paper_episode_limit(cfg, float(world.reference_length))
    cfg = cfg.replace(max_episode_steps=limit)
    if planner:
        env = baseline_env(target, cfg, world)
        policy = baseline_policy(target, env)
    else:
        env = make_env(cfg, world)
    return _drive(env, policy, seed, world, limit)


def method_rollout(
    trained: Trained, cfg: TrainConfig, world_source: str, seed: int = 0
) -> dict[str, Any]:
    """:func:`rollout` of a trained method: its policy in the job's env, the same episode limit."""
    from p3at_mj_train.policy import acting

    world = load_worlds(world_source)[0]
    limit = paper_episode_limit(cfg, float(world.reference_length))
    env = method_env(cfg.replace(max_episode_steps=limit), trained.track, world)
    return _drive(env, acting(trained.policy, env, trained.source), seed, world, limit)


def _drive(env: Any, policy: Any, seed: int, world: Any, limit: int) -> dict[str, Any]:
    """One greedy episode in the paper world, and its path (closes ``env``)."""
    from p3at_mj_train.evaluate import run_episode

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
        write_json(directory / "job.json", job.to_dict())
        if resume:
            log.info("job %s: continuing the unfinished training in %s", job.name, directory)
        done = _run_stages(job, directory, resume)
        wall = time.perf_counter() - t0
        write_json(directory / "done.json", {"name": job.name, "wall_s": round(wall, 2), **done})
        log.info("job %s finished in %.0f s", job.name, wall)
        return JobResult(job.name, True, wall_s=wall, log=str(log_path))
    except Exception as exc:  # a job's failure must not take the others down
        wall = time.perf_counter() - t0
        message = f"{type(exc).__name__}: {exc}".splitlines()[0]
        log.error("job %s failed: %s\n%s", job.name, message, traceback.format_exc())
        write_json(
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
    checkpoint = "last.pt" if job.method is None else MODEL_FILE
    if job.config is None or not (directory / "run" / checkpoint).is_file():
        return False
    earlier = read_json_object(directory / "job.json")
    if earlier is None:
        return False
    if "config" in earlier:
        earlier["config"] = current_fields(earlier["config"])
    return same_as_written(earlier, job.to_dict())


def _run_stages(job: Job, directory: Path, resume: bool = False) -> dict[str, Any]:
    """Train (unless APF), evaluate on every suite, roll out in the paper world.

    With ``resume``, the training continues from ``run/last.pt``.
    """
    from p3at_mj_train.evaluate import run_eval

    method = method_of(job.method)
    if method is not None:
        return _method_stages(job, method, directory, resume)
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
        summary = (resume and _finished_training(directory / "run", cfg)) or train(
            cfg, directory / "run", resume=resume, progress=False, actor=False
        )
        if summary["interrupted"]:  # a stop in any phase, the final validation's included
            raise RuntimeError(
                f"training was interrupted during {summary['interrupted_in']} at step "
                f"{summary['steps']}; running the benchmark again continues it"
            )
        done = {"steps": summary["steps"], "steps_per_s": summary["steps_per_s"]}
        target = str(directory / "run")
    (directory / "eval").mkdir(exist_ok=True)
    for suite in job.suites:
        out = str(directory / "eval" / f"{suite_key(suite)}.json")
        run_eval(target, suite, out=out, apf_config=apf_config)
    if job.seed is not None:  # the network training ended with, beside the one validation chose
        (directory / LAST_EVAL_DIR).mkdir(exist_ok=True)
        for suite in job.suites:
            out = str(directory / LAST_EVAL_DIR / f"{suite_key(suite)}.json")
            run_eval(str(directory / "run" / "last.pt"), suite, out=out)
    write_json(directory / "paper.json", rollout(target, job.paper_world, apf_config=apf_config))
    return done | sweep_stage(job, directory, target, apf_config)


def _method_stages(job: Job, method: Method, directory: Path, resume: bool) -> dict[str, Any]:
    """A method's job: train it (or take the model an earlier attempt trained), evaluate it."""
    from p3at_mj_train.evaluate import run_eval

    assert job.config is not None  # plan_jobs gives every method's job its configuration
    cfg = TrainConfig.from_dict(job.config)
    run = directory / "run"
    trained = finished_training(method, cfg, run) if resume else None
    if trained is None:
        trained, summary = train_method(method, cfg, run)
    else:
        log.info("job %s: its training finished before; evaluating %s", job.name, trained.source)
        summary = json.loads((run / SUMMARY_FILE).read_text())
    (directory / "eval").mkdir(exist_ok=True)
    for suite in job.suites:
        out = str(directory / "eval" / f"{suite_key(suite)}.json")
        run_eval(trained.source, suite, out=out, load=method_loader(trained, cfg))
    write_json(directory / "paper.json", method_rollout(trained, cfg, job.paper_world))
    load = method_loader(trained, cfg, ModelCache())  # the sweep perturbs its own models
    done = {key: summary[key] for key in ("steps", "steps_per_s")}
    return done | sweep_stage(job, directory, trained.source, load=load)


def sweep_stage(
    job: Job,
    directory: Path,
    target: str,
    apf_config: TrainConfig | None = None,
    load: Callable[[list[World]], Target] | None = None,
) -> dict[str, Any]:
    """The job's robustness sweep, when it has one, into ``directory / robustness.json``.

    Args:
        job: The job (its ``perturb``: the sweep's suite and episodes per cell).
        directory: The job directory.
        target: What the job evaluated: its run, a planner's name, a method's model.
        apf_config: For a planner: the env it drives in.
        load: For a method: its trained policy on the suite's worlds.

    Returns:
        ``{"perturb_wall_s": seconds}`` for ``done.json``, or nothing without a sweep.
    """
    from p3at_mj_train.robustness import ROBUSTNESS_FILE, run_sweep

    if job.perturb is None:
        return {}
    t0 = time.perf_counter()
    suite, episodes = job.perturb["suite"], int(job.perturb["episodes"])
    log.info("job %s: robustness sweep on %s, %d episodes per cell", job.name, suite, episodes)
    run_sweep(
        target, suite, directory / ROBUSTNESS_FILE, episodes, apf_config=apf_config, load=load
    )
    return {"perturb_wall_s": round(time.perf_counter() - t0, 2)}


def _finished_training(run: Path, cfg: TrainConfig) -> dict[str, Any] | None:
    """The summary of a training an earlier attempt finished (a stop came in its evaluation)."""
    summary = read_json_object(run / "summary.json")
    if summary is None:
        return None
    finished = not summary.get("interrupted") and summary.get("steps") == cfg.total_steps
    same = same_as_written(current_fields(summary.get("config")), cfg.to_dict())
    return summary if finished and same and (run / "last.pt").is_file() else None


__all__ = [
    "PAPER_EPISODE_SLACK",
    "method_rollout",
    "paper_episode_limit",
    "resumable",
    "rollout",
    "run_job",
    "sweep_stage",
]
