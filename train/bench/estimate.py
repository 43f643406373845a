"""How long a benchmark's pending jobs will take, logged before they start.

A job of a preset that already finished jobs in this benchmark takes their median wall time; any
other job takes its simulated time (training steps, plus every validation episode, the early
window's included, every evaluation episode, of ``best.pt`` and ``last.pt``, and with
``--perturb`` every episode of its robustness sweep, at half its step limit, times the control
period) over :data:`SIM_SECONDS_PER_S`, a rate fitted to
the committed runs (docs/performance.md gives the measurements).
"""

from __future__ import annotations

import contextlib
import json
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from p3at_mj.errors import P3atError
from p3at_mj.worlds.io import read_suite_index, resolve_suite
from p3at_mj_train.bench.jobs import Job
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.robustness import cells

SIM_SECONDS_PER_S = 260.0
"""Simulated seconds (training steps and validation and evaluation episodes at half their step
limit, times the control period) per wall-clock second of one job, two jobs running at once on the
development machine: the rate fitted to the committed runs (docs/performance.md)."""


def job_wall_s(job: Job) -> float | None:
    """The wall time a finished job recorded in its ``done.json`` (None without one)."""
    with contextlib.suppress(OSError, ValueError, KeyError, TypeError):
        return float(json.loads((Path(job.directory) / "done.json").read_text())["wall_s"])
    return None


def validation_episodes(cfg: TrainConfig) -> int:
    """The validation episodes of a training run: the regular ones and the early window's."""
    episodes = cfg.total_steps // cfg.val_every * cfg.val_worlds if cfg.val_every > 0 else 0
    if cfg.val_early_every > 0:
        window = min(cfg.val_early_until, cfg.total_steps)
        episodes += (window // cfg.val_early_every + 1) * cfg.val_early_worlds
    return episodes


def estimate_seconds(pending: Sequence[Job], finished: Sequence[Job], workers: int) -> float:
    """How long the pending jobs will take, roughly, before they start.

    A job's time is the median ``wall_s`` of the finished jobs of the same preset in this
    benchmark when there are any; otherwise its simulated time (training steps, plus every
    validation, evaluation and robustness-sweep episode at half its step limit) over
    :data:`SIM_SECONDS_PER_S`. Jobs run ``workers`` at a time: the total is the larger of the
    summed time over ``workers`` and the longest job.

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
        if job.seed is not None:
            episodes += worlds - 1  # last.pt on the suites too (the paper world: best.pt only)
            episodes += validation_episodes(cfg)
        if job.perturb is not None:  # the robustness sweep: every cell of the grid
            episodes += len(cells()) * int(job.perturb["episodes"])
        train_steps = 0 if job.seed is None else cfg.total_steps
        steps = train_steps + episodes * cfg.max_episode_steps / 2
        times.append(steps * cfg.control_period / SIM_SECONDS_PER_S)
    if not times:
        return 0.0
    return max(sum(times) / max(1, workers), max(times))


__all__ = [
    "SIM_SECONDS_PER_S",
    "estimate_seconds",
    "job_wall_s",
    "validation_episodes",
]
