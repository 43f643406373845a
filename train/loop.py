"""The training loop: one DQN, headless, as a :class:`Trainer` whose parts read one at a time.

``p3at train [--preset P] [--total-steps N] [--seed S] [--out logs/RUN] [--resume]`` runs
:func:`train`, which is ``Trainer(...).run()``. Per environment step (:meth:`Trainer.step`): pick an
epsilon-greedy action, step the env (eq. 5 reward, APF-shaped by eq. 6 for the improved DQN, its
weight ``r_ate`` set from a linear schedule), store the transition, take a gradient step every
``train_frequency`` steps and copy the target network every ``target_update_every`` steps. At
episode ends: log the episode, validate greedily on fixed validation worlds every ``val_every``
steps (keeping ``best.pt``), and checkpoint every ``checkpoint_every`` steps (``last.pt``). The
training env is driven through one interface, :class:`p3at_mj_train.runner.EnvRunner`: in this
process or in the actor's (:mod:`p3at_mj_train.actor`), the same run either way.

Determinism and resume. Every episode starts with ``env.reset(seed=...)`` from a seed derived from
``(seed, episode)``, so the env carries no state from one episode to the next; the loop's own
randomness lives in the agent's numpy generator. Checkpoints are written only at episode ends and
hold the networks, optimizer, replay buffer, generator states and counters, so ``--resume`` goes on
exactly as the uninterrupted run would have: same curves, bit for bit (tested).

Ctrl-C (SIGINT). The first one lets the current episode finish (at most ``max_episode_steps``
decisions), writes ``last.pt``, closes the logs and exits with status 130; a second one aborts at
once, leaving the previous checkpoint (written atomically, never half). SIGTERM is treated like
the first SIGINT, also when it is sent to the whole process group: the actor's processes ignore
both and are closed by the stop. A stop is never lost, whatever the run is doing: one while the
envs start ends the run at step 0, one during a validation (the final one included) abandons that
validation, one during a checkpoint write lets the write finish; either way the run ends there
with ``last.pt``, ``summary.json`` saying ``"interrupted": true`` and the phase
(``"interrupted_in"``: ``setup``, ``training``, ``validation`` or ``checkpoint``), the resume
command logged and in the summary, and status 130. ``--resume`` first makes the validation a stop
left undone, so the resumed run equals the uninterrupted one. A write that fails (a full disk)
ends the run with :class:`~p3at_mj.errors.WriteError`, a diverging update with
:class:`~p3at_mj_train.divergence.DivergedError`; ``last.pt`` stays the one written before.

Outputs in the run directory: ``config.json``, ``last.pt``, ``best.pt``, ``curves.csv`` (one row
per episode), ``validation.csv`` (one row per validation), ``validation-early.csv`` (the early
window's, :mod:`p3at_mj_train.validation`), ``train.mcap`` (``/train`` scalars of every episode;
every ``record_every``-th episode and each validation's first worlds in full; ``train.<k>.mcap``
for the ``k``-th resumed session), ``summary.json`` and ``train.log``.
"""

from __future__ import annotations

import logging
import os
import shlex
import time
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

import p3at_mj
from p3at_mj.errors import InputError
from p3at_mj.files import file_log, write_json
from p3at_mj_train.actor import EnvActor
from p3at_mj_train.checkpoint import Checkpoint, Counters
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.divergence import DivergedError, check_loss
from p3at_mj_train.dqn import DQN
from p3at_mj_train.envs import WorldPool, make_env, recorded, reset_episode, validation_worlds
from p3at_mj_train.evaluate import evaluate
from p3at_mj_train.memory import agent_obs_dim
from p3at_mj_train.provenance import git_commit, versions
from p3at_mj_train.run_files import (
    EPISODE_FIELDS,
    VALIDATION_FIELDS,
    CsvLog,
    EpisodeSums,
    last_row,
    open_train_recorder,
    resume_checkpoint,
    resume_config,
    rewrite_csv,
)
from p3at_mj_train.runner import EnvRunner, InProcessRunner
from p3at_mj_train.signals import TRAINING, StopFlag
from p3at_mj_train.validation import early_validation, validation_row, validation_score

log = logging.getLogger(__name__)


def linear(start: float, end: float, duration: float, step: int) -> float:
    """Linear schedule: ``start`` at step 0, ``end`` from step ``duration`` on."""
    if duration <= 0:
        return end
    return start + min(step / duration, 1.0) * (end - start)


class Trainer:
    """One DQN run, as parts a reader can take one at a time.

    :meth:`setup`; then per step :meth:`act`, :meth:`step` and :meth:`learn`; at episode ends
    :meth:`end_episode`, :meth:`validate` and :meth:`save`. :meth:`run` calls them in that order;
    :func:`train` is ``Trainer(...).run()``.

    Args:
        cfg: The configuration; with ``resume`` it must equal the one saved in ``last.pt`` except
            for ``total_steps`` (see :func:`resume_config`).
        out: The run directory.
        resume: Continue from ``out/last.pt``.
        stop_after_steps: Stop like a Ctrl-C at the first episode end after this many steps of
            this session (tests and time slicing).
        progress: Show the tqdm progress bar.
        actor: Step the env in a second process (:class:`p3at_mj_train.actor.EnvActor`) while the
            learner makes the update that follows the step, rather than here
            (:class:`p3at_mj_train.runner.InProcessRunner`); the run is the same bit for bit,
            faster with two free cores. None: when the machine has two cores or more.
        idle_work: With the actor, use the time either process waits
            (:mod:`p3at_mj_train.idle_work`); the run is the same bit for bit without it.
        live: A :class:`p3at_mj.recording.LiveServer` to show the run on while it trains
            (stopped at the end), or None.
        time_origin_ns: The training log's time of simulated time 0 for a new run (None: the
            wall clock at its start; 0: simulated time); a resumed run keeps its first log's.
    """

    def __init__(
        self,
        cfg: TrainConfig,
        out: str | Path,
        resume: bool = False,
        stop_after_steps: int | None = None,
        progress: bool = True,
        actor: bool | None = None,
        live: Any = None,
        idle_work: bool = True,
        time_origin_ns: int | None = None,
    ) -> None:
        self.cfg = cfg
        self.live = live
        self.time_origin_ns = time_origin_ns
        self.recording = False
        self.out = Path(out)
        self.resume = resume
        self.stop_after_steps = stop_after_steps
        self.progress = progress
        self.use_actor = (os.cpu_count() or 1) >= 2 if actor is None else actor
        self.idle_work = idle_work
        self.interrupted = False
        self.sums = EpisodeSums()

    # --- setup ---------------------------------------------------------------------------------
    def _resumed_checkpoint(self) -> Checkpoint | None:
        """The checkpoint to continue from (checked against the configuration), or None."""
        last = self.out / "last.pt"
        if not self.resume:
            if last.exists():
                raise InputError(f"{self.out} already holds a run; use --resume or another --out")
            return None
        return resume_checkpoint(self.out, self.cfg)  # the folder's own run, of this config

    def setup(self) -> None:
        """Check a resume, open the run directory and its logs, build the envs and the learner."""
        cfg, out = self.cfg, self.out
        ckpt = self._resumed_checkpoint()
        out.mkdir(parents=True, exist_ok=True)
        self.file_log = file_log(out / "train.log")
        logging.getLogger().addHandler(self.file_log)
        log.info("training %s: seed %d, %d steps (config.json)", out, cfg.seed, cfg.total_steps)
        if p3at_mj.NUMPY_FIRST:
            log.info(
                "numpy was imported before p3at_mj with OPENBLAS_NUM_THREADS unset: its BLAS may "
                "spread the learner's small products over every core, slower on a busy machine "
                "and with results that depend on the core count (docs/training.md, BLAS threads)"
            )
        try:  # until run's own try/finally takes over, release the log file on errors
            torch.set_num_threads(cfg.torch_threads)
            write_json(out / "config.json", cfg.to_dict(), "the configuration")
            self._build(ckpt)
        except BaseException:
            self._close_parts(setup_failed=True)
            self._release_log()
            raise

    def _close_parts(self, setup_failed: bool = False) -> None:
        """Restore the signal handlers; close the progress bar, logs, recorder, envs and runner.

        Every part is closed, whichever fails to (a full disk); the first failure is raised.

        Args:
            setup_failed: Close only what a failed :meth:`_build` had opened, logging a part that
                fails to close (the error that stopped the build is the one raised).
        """
        failed: list[Exception] = []
        for name in ("stop", "bar", "curves", "val_log", "early", "recorder", "runner", "val_env"):
            part = getattr(self, name, None)
            try:
                if part is not None:
                    part.restore() if name == "stop" else part.close()
            except Exception as exc:
                failed.append(exc)
                if setup_failed:
                    log.warning("closing %s after a failed setup failed", name, exc_info=True)
        if failed and not setup_failed:
            raise failed[0]

    def _build(self, ckpt: Checkpoint | None) -> None:
        cfg, out = self.cfg, self.out
        self.stop = StopFlag("setup")  # a stop while the envs start ends the run at step 0
        self.stop.install()
        first = ckpt.counters.episode if ckpt is not None and ckpt.counters is not None else 0
        self.runner: EnvRunner = (
            EnvActor(cfg, first, self.idle_work) if self.use_actor else InProcessRunner(cfg)
        )
        self.nav = self.runner.nav  # spaces, robot frames and control period are read here
        self.obs_dim = agent_obs_dim(
            int(np.prod(self.nav.observation_space.shape)), cfg.history, cfg.map_rays
        )
        self.n_actions = int(self.nav.action_space.n)
        self.agent = DQN.from_config(cfg, self.obs_dim, self.n_actions)
        self.c = Counters(
            next_val=cfg.val_every, next_checkpoint=cfg.checkpoint_every or cfg.total_steps
        )
        if ckpt is not None:
            self._restore(ckpt)
        self.curves = CsvLog(out / "curves.csv", EPISODE_FIELDS, fresh=ckpt is None)
        self.val_log = CsvLog(out / "validation.csv", VALIDATION_FIELDS, fresh=ckpt is None)
        self.horizon = cfg.schedule_steps or cfg.total_steps
        self.val_worlds = validation_worlds(cfg) if cfg.val_every and cfg.val_worlds else []
        self.val_env = make_env(cfg, self.val_worlds) if self.val_worlds else None
        self.early = early_validation(cfg, out, None if ckpt is None else self.c.step)
        self.recorder = open_train_recorder(
            out, cfg, self.nav, self.c.sessions, self.live, self.time_origin_ns
        )
        self.recent: deque[int] = deque(self.c.recent, maxlen=100)
        self.t_session = time.perf_counter()
        self.wall_before = self.c.wall_s
        self.session_start_step = self.c.step
        self.stop.phase = TRAINING
        self.bar = tqdm(
            total=cfg.total_steps,
            initial=self.c.step,
            disable=not self.progress,
            unit="step",
            dynamic_ncols=True,
            smoothing=0.05,
        )

    def _restore(self, ckpt: Checkpoint) -> None:
        """Take the learner, generator and counters of a checkpoint; cut the logs back to it."""
        assert ckpt.agent is not None and ckpt.counters is not None and ckpt.torch_rng is not None
        self.agent.load_state_dict(ckpt.agent)
        torch.set_rng_state(ckpt.torch_rng)
        c = self.c = ckpt.counters
        c.sessions += 1
        out = self.out
        rewrite_csv(out / "curves.csv", EPISODE_FIELDS, lambda r: int(r["episode"]) < c.episode)
        rewrite_csv(out / "validation.csv", VALIDATION_FIELDS, lambda r: int(r["step"]) <= c.step)
        log.info("resuming %s at step %d, episode %d", out, c.step, c.episode)

    def wall_clock(self) -> float:
        """Wall-clock seconds of training, all sessions so far."""
        return self.wall_before + time.perf_counter() - self.t_session

    # --- the loop ------------------------------------------------------------------------------
    def run(self) -> dict[str, Any]:
        """Set up, train until ``total_steps`` or a stop, and write the summary.

        Returns:
            The summary also written to ``summary.json``; ``interrupted`` says whether a stop
            ended the run before it had finished (its final validation and checkpoint included).
        """
        self.setup()
        c, cfg = self.c, self.cfg
        try:
            if self.val_env is not None and c.step == 0 and c.last_val_step != 0:
                self.validate()  # the untrained policy: learning curves start at step 0
            if self.val_env is not None and 0 < c.step < cfg.total_steps and c.step >= c.next_val:
                self.validate()  # due when the previous session stopped (a stop skips it)
            self.validate_early()
            if not self.stop():
                self.train_steps()
            self.bar.update(c.step - self.bar.n)
            if not self.interrupted:  # the end (or a stop before training): validate, save
                if not self.stop() and self.val_env is not None and c.last_val_step != c.step:
                    self.validate()
                self.save()
                if self.stop():
                    self.stopped()
        except KeyboardInterrupt:
            log.warning("aborted: %s/last.pt is the checkpoint written before", self.out)
            raise
        except DivergedError as exc:
            raise exc.in_run(self.out) from None
        finally:
            self.close()
        return self.write_summary()

    def train_steps(self) -> None:
        """Step, learn and end episodes until ``total_steps`` or a stop at an episode end."""
        c = self.c
        obs, world = self.start_episode()
        while c.step < self.cfg.total_steps:
            obs, done, info = self.step(obs, world)
            if not done:
                continue
            self.end_episode(info)
            if self.after_episode():
                return
            obs, world = self.start_episode()

    def start_episode(self) -> tuple[Any, Any]:
        """Reset for episode ``c.episode``: the first observation, and the world (when recorded).

        The episode is recorded (:attr:`recording`) when the file records it or a live viewer
        wants it.
        """
        episode = self.c.episode
        self.recording = self.recorder.wants_episode(episode, recorded(self.cfg, episode))
        start = self.runner.reset(episode, self.recording)
        return start.obs, start.world

    def act(self, obs: Any) -> int:
        """The action at step ``c.step``: set the schedules, then random or epsilon-greedy."""
        cfg, step, sums = self.cfg, self.c.step, self.sums
        sums.epsilon = linear(
            cfg.epsilon_start, cfg.epsilon_end, cfg.exploration_fraction * self.horizon, step
        )
        if cfg.apf_shaping:
            sums.r_ate = linear(
                cfg.apf_rate_start, cfg.apf_rate_end, cfg.apf_decay_fraction * self.horizon, step
            )
        if step < cfg.learning_starts:
            return int(self.agent.rng.integers(self.n_actions))
        return self.agent.act(obs, sums.epsilon)

    def step(self, obs: Any, world: Any) -> tuple[Any, bool, dict[str, Any]]:
        """One env step: act, step (the update ahead made meanwhile), store, record, learn.

        Returns:
            The next observation, whether the episode ended, and the step's info.
        """
        cfg, c, sums, runner = self.cfg, self.c, self.sums, self.runner
        action = self.act(obs)
        recording = self.recording
        ahead = None
        runner.step_async(action, sums.r_ate if cfg.apf_shaping else None, recording)
        if runner.concurrent and self._learn_due(c.step + 1):  # made while the step runs
            self._set_learning_rate(c.step + 1)
            ahead = self.agent.update_ahead()
        done = runner.step_wait()
        info, reward = done.info, done.reward
        c.step += 1
        sums.length += 1
        sums.shaped += float(reward)
        sums.reward += float(info["apf"]["env_reward"]) if "apf" in info else float(reward)
        self.agent.buffer.add(
            obs, action, float(reward) * cfg.reward_scale, done.obs, done.terminated, done.truncated
        )
        if recording:
            if sums.length == 1:
                self.recorder.begin_episode(world, c.episode, to_file=recorded(cfg, c.episode))
            step_info = {**info, "action": action, "reward": reward, "epsilon": sums.epsilon}
            assert done.pose is not None and done.ranges is not None  # a recorded step has them
            self.recorder.log_step(done.pose, done.ranges, step_info)
        self.learn(ahead, done.done)
        return done.obs, done.done, info

    def _learn_due(self, step: int) -> bool:
        """Whether env step ``step`` is followed by an update (given a batch's worth)."""
        return step > self.cfg.learning_starts and step % self.cfg.train_frequency == 0

    def _set_learning_rate(self, step: int) -> None:
        cfg = self.cfg
        if cfg.lr_final_fraction != 1.0:
            final = cfg.learning_rate * cfg.lr_final_fraction
            self.agent.set_learning_rate(linear(cfg.learning_rate, final, self.horizon, step))

    def learn(self, ahead: Any, done: bool) -> None:
        """The update due after this step (the one made ahead, if it still holds); target sync.

        Args:
            ahead: The update made while the actor stepped (``DQN.update_ahead``), or None.
            done: Whether the step ended its episode (an update ahead may then not hold).
        """
        c, cfg, agent = self.c, self.cfg, self.agent
        if self._learn_due(c.step) and len(agent.buffer) >= cfg.batch_size:
            if ahead is not None and ahead.holds(agent.buffer, done):
                c.last_loss = ahead.loss
            else:
                if ahead is not None:
                    agent.undo(ahead)
                self._set_learning_rate(c.step)
                c.last_loss = agent.update()
            self.sums.add_loss(c.last_loss)
            check_loss(c.last_loss, c.step)
        elif ahead is not None:
            agent.undo(ahead)
        if c.step % cfg.target_update_every == 0:
            agent.sync_target()

    # --- episode ends --------------------------------------------------------------------------
    def end_episode(self, info: dict[str, Any]) -> None:
        """Log the finished episode (curves.csv, MCAP, progress bar) and count it."""
        c, sums = self.c, self.sums
        if info["is_success"]:
            outcome = "success"
        else:
            outcome = "collision" if info["collision"] else "timeout"
        self.recent.append(int(outcome == "success"))
        row = {
            "episode": c.episode,
            "step": c.step,
            "outcome": outcome,
            "length": sums.length,
            "reward": sums.reward,
            "shaped_reward": sums.shaped,
            "epsilon": sums.epsilon,
            "r_ate": sums.r_ate,
            "loss": sums.mean_loss(),
            "success_rate_100": float(np.mean(self.recent)),
            "world_id": info["world_id"],
            "wall_s": round(self.wall_clock(), 3),
        }
        self.curves.write(row)
        if self.recording:
            self.recorder.end_episode(outcome, sums.length, sums.reward)
        self.recorder.log_episode(row, recorded(self.cfg, c.episode), t=c.step * self.nav.dt)
        self._show(row)
        c.episode += 1
        self.sums = EpisodeSums(epsilon=sums.epsilon, r_ate=sums.r_ate)

    def _show(self, row: dict[str, Any]) -> None:
        c = self.c
        sps = (c.step - self.session_start_step) / max(time.perf_counter() - self.t_session, 1e-9)
        self.bar.update(c.step - self.bar.n)
        self.bar.set_postfix(
            ep=c.episode,
            succ=f"{row['success_rate_100']:.0%}",
            R=f"{row['reward']:.0f}",
            sps=f"{sps:.0f}",
            refresh=False,
        )

    def after_episode(self) -> bool:
        """Validate and checkpoint when due; whether the run stops here (a stop request)."""
        c, cfg, stop = self.c, self.cfg, self.stop
        session_steps = c.step - self.session_start_step
        if self.stop_after_steps is not None and session_steps >= self.stop_after_steps:
            stop.request()
        if self.val_env is not None and c.step >= c.next_val and not stop():
            self.validate()
        self.validate_early()
        if stop() or c.step >= c.next_checkpoint:
            c.next_checkpoint = c.step + (cfg.checkpoint_every or cfg.total_steps)
            self.save()
        if stop():
            self.stopped()
        return self.interrupted

    def resume_command(self) -> str:
        """The command that continues this run from its ``last.pt``."""
        return f"p3at train --resume --out {shlex.quote(str(self.out))}"

    def stopped(self) -> None:
        """End the run at a stop, ``last.pt`` written: mark it interrupted, log how to resume."""
        self.interrupted = True
        log.warning(
            "stopped during %s at step %d; continue with: %s",
            self.stop.stopped_in or TRAINING,
            self.c.step,
            self.resume_command(),
        )

    def validate(self) -> None:
        """Greedy validation on the fixed worlds (``best.pt`` when better).

        A stop abandons it, leaving no row and no ``best.pt``: the run's next session makes it.
        """
        c, agent = self.c, self.agent
        assert self.val_env is not None
        with self.stop.during("validation"):
            results = evaluate(
                self.val_env,
                lambda o, e: agent.greedy(o),
                self.val_worlds,
                len(self.val_worlds),
                seed=0,
                recorder=self.recorder.validation(c.step),
                stop=self.stop,
            )
        if results is None:
            return
        score = validation_score(results)
        better = score > c.best_score
        row = validation_row(results, c.step, c.episode, better, self.wall_clock())
        if better:
            c.best_score, c.best_step = score, c.step
            q = agent.q.state_dict()
            best = Checkpoint(self.cfg, self.obs_dim, self.n_actions, q=q, step=c.step)
            best.validation = row
            with self.stop.during("checkpoint"):
                best.save(self.out / "best.pt")
        self.val_log.write(row)
        self.recorder.log_validation(row, t=c.step * self.nav.dt)
        message = (
            f"validation @ {c.step}: success {row['success_rate']:.0%}, "
            f"collision {row['collision_rate']:.0%} (best {c.best_score[0]:.0%} @ {c.best_step})"
        )
        if self.progress:
            tqdm.write(message)
        log.log(logging.DEBUG if self.progress else logging.INFO, message)
        c.last_val_step = c.step
        c.next_val = c.step + self.cfg.val_every

    def validate_early(self) -> None:
        """The early window's validation when due (``validation-early.csv``; never ``best.pt``)."""
        if self.early is not None:
            self.early.run(self.agent.policy.q_values, self.c, self.wall_clock, self.stop)

    def save(self) -> None:
        """Write ``last.pt``: everything :meth:`setup` needs to go on exactly from here."""
        self.c.recent = list(self.recent)
        self.c.wall_s = self.wall_clock()
        ckpt = Checkpoint(
            self.cfg,
            self.obs_dim,
            self.n_actions,
            agent=self.agent.state_dict(),
            torch_rng=torch.get_rng_state(),
            counters=self.c,
        )
        with self.stop.during("checkpoint"):  # a first signal lets the write finish
            ckpt.save(self.out / "last.pt")

    # --- the end -------------------------------------------------------------------------------
    def close(self) -> None:
        """Restore the signal handlers; close the logs, envs and env runner; release the log."""
        self._close_parts()
        self._release_log()

    def _release_log(self) -> None:
        logging.getLogger().removeHandler(self.file_log)
        self.file_log.close()

    def write_summary(self) -> dict[str, Any]:
        """Write ``summary.json`` (and log its gist).

        Returns:
            The summary.
        """
        c, cfg, out = self.c, self.cfg, self.out
        wall = self.wall_clock()
        session_steps = c.step - self.session_start_step
        found = c.best_step >= 0
        summary = {
            "config": cfg.to_dict(),
            "seed": cfg.seed,
            "git_commit": git_commit(),
            "versions": versions(),
            "interrupted": self.interrupted,
            "interrupted_in": self.stop.stopped_in if self.interrupted else None,
            "resume_command": self.resume_command() if self.interrupted else None,
            "steps": c.step,
            "episodes": c.episode,
            "sessions": c.sessions,
            "wall_s": round(wall, 2),
            "steps_per_s": round(
                session_steps / max(time.perf_counter() - self.t_session, 1e-9), 1
            ),
            "success_rate_last_100": float(np.mean(self.recent)) if self.recent else None,
            "best_validation": {
                "success_rate": c.best_score[0] if found else None,
                "reward": c.best_score[1] if found else None,
                "step": c.best_step if found else None,
            },
            "last_validation": last_row(out / "validation.csv"),
        }
        write_json(out / "summary.json", summary, "the run's summary")
        best = f"best validation success {100 * c.best_score[0]:.0f}% at step {c.best_step}"
        log.info(
            "%s: %d steps in %.0f s (%.0f steps/s), %s",
            out,
            c.step,
            wall,
            summary["steps_per_s"],
            best if found else "no validation",
        )
        return summary


def train(cfg: TrainConfig, out: str | Path, **options: Any) -> dict[str, Any]:
    """Train one DQN run: ``Trainer(cfg, out, **options).run()``.

    Args:
        cfg: The configuration.
        out: The run directory.
        **options: :class:`Trainer`'s ``resume``, ``stop_after_steps``, ``progress``, ``actor``,
            ``live``, ``idle_work``, ``time_origin_ns``.

    Returns:
        The summary also written to ``summary.json``; ``interrupted`` says whether a stop ended
        the run before it had finished (``interrupted_in``: the phase it came in).
    """
    return Trainer(cfg, out, **options).run()


__all__ = ["Counters", "StopFlag", "WorldPool", "linear", "reset_episode", "resume_config", "train"]
