"""Training methods besides our DQN presets: the benchmark's registry of them, and their training.

A *method* is one entry of :data:`METHODS` (a Stable-Baselines3 or sb3-contrib algorithm with its
settings and its track: the discrete env of the presets or its continuous twin) or a user's
``package.module:train`` callable (:func:`resolve_method`). ``p3at bench --methods
sb3-ppo,my_pkg.mod:train`` plans one job per method and seed beside the presets' jobs
(:func:`p3at_mj_train.bench.jobs.plan_jobs`); :func:`train_method` trains one of them on the
job's training worlds and step budget, and the job evaluates the returned policy through the same
evaluation as a preset's (:func:`method_loader`, :mod:`p3at_mj_train.policy`). Adding a method is
adding an entry to :data:`METHODS`; the runner and the report read any method the same way.

A user's training function is called ``train(make_env, total_steps, seed)``: ``make_env()`` gives
a training env of the discrete track, ``make_env(continuous=True)`` of the continuous one (every
env of one training on one track); it returns a policy (:class:`p3at_mj_train.policy.Policy`).
Every env ``make_env`` gives drives the job's training worlds in the order a preset's training
does (episode ``i`` of all of them together: the world and reset seed of the preset's episode
``i``), so the worlds and their order are the presets' whatever the method does with the seed it
is passed; the steps it takes are counted and reported.

A run directory of a method (``OUT/runs/<method>-s<seed>/run/``) holds ``summary.json`` (the
seed, commit and package versions as a preset's summary has them, steps, steps per second, the
configuration, the method), ``curves.csv`` (one row per training episode,
the columns of the presets' file, no loss or exploration) and, for an SB3 method, ``model.zip``,
the final model: SB3 has no validation, so the final model stands in for a preset's ``best.pt``.
"""

from __future__ import annotations

import dataclasses
import importlib
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from p3at_mj import CONTINUOUS_TUNED_ENV_ID, TUNED_ENV_ID
from p3at_mj.errors import InputError
from p3at_mj.files import read_json_object, same_as_written, write_json
from p3at_mj.scene import ModelCache
from p3at_mj.worlds.world import World
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import (
    WorldPool,
    make_env,
    nav_of,
    reset_episode,
    training_env,
    training_pool,
)
from p3at_mj_train.evaluate import Target, outcome_of
from p3at_mj_train.policy import (
    CALLABLE_SPEC,
    Sb3Policy,
    import_target,
    policy_target,
    sb3_algorithm,
)
from p3at_mj_train.provenance import git_commit, versions
from p3at_mj_train.run_files import EPISODE_FIELDS, CsvLog

log = logging.getLogger(__name__)

TRACKS: dict[str, str] = {"discrete": TUNED_ENV_ID, "continuous": CONTINUOUS_TUNED_ENV_ID}
"""A method's track -> the registered env it is the same as (under the job's configuration)."""

MODEL_FILE = "model.zip"
"""An SB3 method's final model in its run directory."""

SUMMARY_FILE = "summary.json"
"""A method's training summary in its run directory (the file a preset's run writes too)."""

SB3_SETTINGS: dict[str, Any] = {"device": "cpu", "verbose": 0}
"""Given to every SB3 algorithm besides its entry's settings and the job's seed: the CPU (the
benchmark runs one job per core) and no console output."""


@dataclass(frozen=True)
class Method:
    """One benchmark method.

    Attributes:
        name: Its label in the report (and in its jobs' names, ``<name>-s<seed>``).
        algorithm: ``package:Class`` of an SB3 algorithm, or the user's ``module:train``.
        track: ``discrete`` or ``continuous`` (:data:`TRACKS`); empty for a user's callable,
            whose envs say it.
        settings: The algorithm's keyword arguments (empty: its defaults).
        about: One line on where the settings come from.
    """

    name: str
    algorithm: str
    track: str = ""
    settings: dict[str, Any] = field(default_factory=dict)
    about: str = ""

    @property
    def user_function(self) -> bool:
        """Whether this is a user's training function (not a registered algorithm)."""
        return self.name not in METHODS

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Method:
        """The method :meth:`to_dict` wrote."""
        return cls(**data)


def _sb3(name: str, algorithm: str, track: str, **settings: Any) -> Method:
    about = "the library's defaults" + (
        f" but {', '.join(f'{k} {v}' for k, v in settings.items())} (RL Zoo's)" if settings else ""
    )
    return Method(name, algorithm, track, settings, about + " (docs/benchmark.md)")


METHODS: dict[str, Method] = {
    "sb3-ppo": _sb3("sb3-ppo", "stable_baselines3:PPO", "discrete"),
    "sb3-dqn": _sb3("sb3-dqn", "stable_baselines3:DQN", "discrete"),
    "sb3-qrdqn": _sb3("sb3-qrdqn", "sb3_contrib:QRDQN", "discrete"),
    "sb3-sac": _sb3("sb3-sac", "stable_baselines3:SAC", "continuous"),
    "sb3-td3": _sb3("sb3-td3", "stable_baselines3:TD3", "continuous", action_noise_std=0.1),
}
"""The registered methods: Stable-Baselines3's PPO and DQN and sb3-contrib's QR-DQN on the
presets' discrete env, SAC and TD3 on its continuous twin, each with the library's defaults; TD3,
whose default explores with no noise at all, with RL Zoo's Gaussian action noise of 0.1."""

ACTION_NOISE = "action_noise_std"
"""A setting that is no keyword of the algorithm: Gaussian action noise of this standard deviation
on every command (SB3's ``NormalActionNoise``), as RL Zoo's ``noise_type: normal``."""

TRAINING_FUNCTION = "training function"
"""What errors call a user's ``module:train``."""


def method_label(spec: str) -> str:
    """The label of a method spec: a registered name as it is, ``a.b:train`` as ``a.b.train``.

    The label names the method's job folders, which a colon would not suit.
    """
    return spec if spec in METHODS else spec.replace(":", ".")


def resolve_method(spec: str) -> Method:
    """A registered method's name, or a user's ``module:train``, as a :class:`Method`.

    A user's callable is imported here, so that a bad one fails before any job starts.

    Raises:
        InputError: An unknown name, or a ``module:callable`` that does not import or is not
            callable (one line naming it).
    """
    if spec in METHODS:
        return METHODS[spec]
    if not CALLABLE_SPEC.match(spec):
        raise InputError(
            f"--methods: unknown method {spec!r}; choose from {', '.join(METHODS)} or give a "
            "training function as package.module:train"
        )
    try:
        import_target(spec, TRAINING_FUNCTION)
    except InputError as exc:
        raise InputError(f"--methods: {exc}") from None
    return Method(method_label(spec), spec, about="a user's training function")


def algorithm_class(method: Method) -> Any:
    """The SB3 algorithm class of a registered method.

    Raises:
        InputError: Its package is not installed (``pip install p3at-mj[sb3]``).
    """
    package, _, name = method.algorithm.partition(":")
    try:
        return getattr(importlib.import_module(package), name)
    except ImportError:
        raise InputError(
            f"method {method.name} needs {package}, which is not installed: "
            "pip install p3at-mj[sb3]"
        ) from None


# --- the training envs ----------------------------------------------------------------------------


class _Episodes:
    """What every env of one training shares: the episode count, the pool, the curves log."""

    def __init__(self, cfg: TrainConfig, pool: WorldPool | None, curves: CsvLog) -> None:
        self.cfg = cfg
        self.pool = pool
        self.curves = curves
        self.episodes = 0
        self.steps = 0
        self.start = time.perf_counter()


class TrainingWorlds(gym.Wrapper[Any, Any, Any, Any]):
    """A method's training env: episode ``i`` (over every env of the training) is the presets'.

    Each reset takes the world and reset seed of the next training episode
    (:func:`p3at_mj_train.envs.reset_episode`, the seed passed in is not used); each step is
    counted; each finished episode writes its ``curves.csv`` row.
    """

    def __init__(self, env: gym.Env, shared: _Episodes) -> None:
        super().__init__(env)
        self.shared = shared
        self.episode = -1
        self.reward = 0.0
        self.length = 0

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[Any, dict[str, Any]]:
        """Start the next training episode on its world."""
        shared = self.shared
        self.episode, shared.episodes = shared.episodes, shared.episodes + 1
        self.reward, self.length = 0.0, 0
        return reset_episode(self.env, shared.cfg, shared.pool, self.episode, analyse=False)

    def step(self, action: Any) -> tuple[Any, Any, bool, bool, dict[str, Any]]:
        """Step the env; count the step, log the episode when it ends."""
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.shared.steps += 1
        self.reward += float(reward)
        self.length += 1
        if terminated or truncated:
            self.shared.curves.write(
                {
                    "episode": self.episode,
                    "step": self.shared.steps,
                    "outcome": outcome_of(info),
                    "length": self.length,
                    "reward": self.reward,
                    "world_id": str(nav_of(self.env).world.id),
                    "wall_s": round(time.perf_counter() - self.shared.start, 3),
                }
            )
        return obs, reward, terminated, truncated, info


class EnvFactory:
    """``make_env(continuous=False)``: the training envs a method gets (one track per training).

    Raises:
        InputError: (from a call) an env of the other track than one made before.
    """

    def __init__(self, cfg: TrainConfig, shared: _Episodes) -> None:
        self.cfg = cfg
        self.shared = shared
        self.track: str | None = None
        self.envs: list[gym.Env] = []

    def __call__(self, continuous: bool = False) -> gym.Env:
        """A new training env of the discrete track, or of the continuous one."""
        track = "continuous" if continuous else "discrete"
        if self.track not in (None, track):
            raise InputError(
                f"make_env: this training made {self.track} envs already; one method trains on "
                "one track"
            )
        self.track = track
        env = TrainingWorlds(training_env(self.cfg, continuous=continuous), self.shared)
        self.envs.append(env)
        return env

    def close(self) -> None:
        """Close every env made."""
        for env in self.envs:
            env.close()


# --- training -------------------------------------------------------------------------------------


@dataclass
class Trained:
    """A method's trained policy and its track."""

    policy: Any
    track: str
    source: str


def train_method(method: Method, cfg: TrainConfig, run: Path) -> tuple[Trained, dict[str, Any]]:
    """Train ``method`` with ``cfg``'s seed, step budget and training worlds into ``run``.

    Args:
        method: The method.
        cfg: The job's configuration (its env, world pool, ``seed`` and ``total_steps``).
        run: The run directory (made; ``summary.json``, ``curves.csv``, ``model.zip``).

    Returns:
        The trained policy and the summary written.

    Raises:
        InputError: A user's function returned no callable policy, or made no env.
    """
    import torch

    run.mkdir(parents=True, exist_ok=True)
    torch.set_num_threads(cfg.torch_threads)
    pool = training_pool(cfg)
    curves = CsvLog(run / "curves.csv", EPISODE_FIELDS, fresh=True)
    shared = _Episodes(cfg, pool, curves)
    factory = EnvFactory(cfg, shared)
    try:
        if method.user_function:
            trained = _train_callable(method, factory, cfg)
        else:
            trained = _train_sb3(method, factory, cfg, run)
    finally:
        factory.close()
        curves.close()
        if pool is not None:
            pool.close()
    train_s = time.perf_counter() - shared.start
    summary = {
        "seed": cfg.seed,
        "git_commit": git_commit(),
        "versions": versions(),
        "steps": shared.steps,
        "episodes": shared.episodes,
        "wall_s": round(train_s, 2),
        "steps_per_s": round(shared.steps / train_s, 1) if train_s > 0 else None,
        "interrupted": False,
        "track": trained.track,
        "model": MODEL_FILE if not method.user_function else None,
        "method": method.to_dict(),
        "config": cfg.to_dict(),
    }
    write_json(run / SUMMARY_FILE, summary, "the method's training summary")
    log.info(
        "%s seed %d: %d steps in %.0f s (%.0f steps/s)",
        method.name,
        cfg.seed,
        shared.steps,
        train_s,
        summary["steps_per_s"] or 0.0,
    )
    return trained, summary


def _train_sb3(method: Method, factory: EnvFactory, cfg: TrainConfig, run: Path) -> Trained:
    algorithm = algorithm_class(method)
    env = factory(continuous=method.track == "continuous")
    settings = {**SB3_SETTINGS, **method.settings}
    if ACTION_NOISE in settings:
        from stable_baselines3.common.noise import NormalActionNoise

        size = env.action_space.shape or (1,)
        std = float(settings.pop(ACTION_NOISE))
        settings["action_noise"] = NormalActionNoise(np.zeros(size), std * np.ones(size))
    model = algorithm("MlpPolicy", env, seed=cfg.seed, **settings)
    model.learn(total_timesteps=cfg.total_steps)
    model.save(str(run / MODEL_FILE))
    return Trained(Sb3Policy(model), method.track, str(run / MODEL_FILE))


def _train_callable(method: Method, factory: EnvFactory, cfg: TrainConfig) -> Trained:
    train = import_target(method.algorithm, TRAINING_FUNCTION)
    policy = train(factory, cfg.total_steps, cfg.seed)
    if not callable(policy):
        raise InputError(
            f"training function {method.algorithm} returned {policy!r}, not a callable policy "
            "(see p3at_mj_train.policy.Policy)"
        )
    if factory.track is None:
        raise InputError(
            f"training function {method.algorithm} made no env with the make_env it was given: "
            "it trains on the benchmark's training worlds, which only those envs drive"
        )
    return Trained(policy, factory.track, method.algorithm)


def finished_training(method: Method, cfg: TrainConfig, run: Path) -> Trained | None:
    """The trained SB3 model an earlier attempt left (its summary and ``model.zip``), if any.

    A user's function has no saved model: its job trains again.
    """
    if method.user_function or not (run / MODEL_FILE).is_file():
        return None
    summary = read_json_object(run / SUMMARY_FILE)
    if summary is None or not same_as_written(summary.get("config"), cfg.to_dict()):
        return None
    if not same_as_written(summary.get("method"), method.to_dict()):
        return None
    path = run / MODEL_FILE
    model = sb3_algorithm(path).load(str(path), device="cpu")
    return Trained(Sb3Policy(model), method.track, str(path))


# --- evaluation -----------------------------------------------------------------------------------


def method_env(
    cfg: TrainConfig, track: str, world: Any = None, models: ModelCache | None = None
) -> gym.Env:
    """The env of a method's evaluation: the job's configuration on ``track`` over ``world``.

    ``models`` is where it keeps its compiled worlds (the process's shared cache when None).
    """
    return make_env(cfg, world, models=models, continuous=track == "continuous")


def method_loader(
    trained: Trained, cfg: TrainConfig, models: ModelCache | None = None
) -> Callable[[list[World]], Target]:
    """What ``run_eval`` evaluates for a method job: its policy in the job's env over a suite.

    ``models``: the envs' compiled worlds (a robustness sweep's own, since it perturbs them).
    """

    def load(worlds: list[World]) -> Target:
        config = {**cfg.to_dict(), "track": trained.track, "env_id": TRACKS[trained.track]}
        return policy_target(
            trained.policy,
            trained.source,
            lambda: method_env(cfg, trained.track, list(worlds), models),
            config,
        )

    return load


def method_of(job_method: dict[str, Any] | None) -> Method | None:
    """The :class:`Method` a job records (None for a preset's or a planner's job)."""
    return Method.from_dict(job_method) if job_method else None


def describe(label: str, method: Method) -> str:
    """One line on a method for the report."""
    if method.user_function:
        return f"{label}: the training function {method.algorithm}"
    track = f"{method.track} track ({TRACKS[method.track]})"
    return f"{label}: {method.algorithm.replace(':', '.')} on the {track}, {method.about}"


__all__ = [
    "ACTION_NOISE",
    "METHODS",
    "MODEL_FILE",
    "SB3_SETTINGS",
    "SUMMARY_FILE",
    "TRACKS",
    "EnvFactory",
    "Method",
    "Trained",
    "TrainingWorlds",
    "algorithm_class",
    "describe",
    "finished_training",
    "method_env",
    "method_label",
    "method_loader",
    "method_of",
    "resolve_method",
    "train_method",
]
