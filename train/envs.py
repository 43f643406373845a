"""The envs and worlds of a configuration: training and evaluation envs, the world pools.

The one place that turns a :class:`~p3at_mj_train.config.TrainConfig` into envs. The training loop
(``train/loop.py``), the actor process (``train/actor.py``), evaluation (``train/evaluate.py``)
and the benchmark (``train/bench/``) all build their envs here, so that the env a policy is
evaluated in is the one it trained in, and the actor process resets exactly as the one-process
loop would.

Seeds follow :mod:`p3at_mj.worlds.seeds`: pool worlds are training seeds
(:func:`~p3at_mj.worlds.seeds.pool_seed`), validation worlds start at ``cfg.val_seed`` in the
validation range, and evaluation uses the test suites.
"""

from __future__ import annotations

import functools
from typing import Any, Literal, Protocol, cast

import gymnasium as gym
import numpy as np
from gymnasium.wrappers import TimeLimit

from p3at_mj.apf import ApfMode, ApfShaping
from p3at_mj.continuous import DISCRETE_ONLY, ContinuousNavEnv
from p3at_mj.env import NavEnv
from p3at_mj.scene import ModelCache
from p3at_mj.worlds import World, generate
from p3at_mj.worlds.seeds import EARLY_VALIDATION_SEED_BASE, pool_seed
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.map_memory import with_map_memory
from p3at_mj_train.memory import with_history


def env_kwargs(cfg: TrainConfig) -> dict[str, Any]:
    """The :class:`~p3at_mj.env.NavEnv` arguments a configuration implies (world aside)."""
    return {
        "difficulty": cfg.difficulty,
        "control_period": cfg.control_period,
        "speed": cfg.speed,
        "observe_distance": cfg.observe_distance,
        "observe_previous_action": cfg.observe_previous_action,
        "range_scale": cfg.range_scale,
    }


def make_env(
    cfg: TrainConfig,
    world: Any = None,
    shaping: bool = False,
    models: ModelCache | None = None,
    continuous: bool = False,
) -> gym.Env:
    """Build the env of a configuration: ``NavEnv`` in a ``TimeLimit``, optionally APF-shaped.

    With ``cfg.map_rays > 0`` the agent's map memory (:class:`~p3at_mj_train.map_memory.MapMemory`)
    sits on the time limit, and with ``cfg.history > 1`` its history
    (:class:`~p3at_mj_train.memory.ObservationHistory`) on that, under the shaping.

    The env checker and order-enforcing wrappers of ``gymnasium.make`` are left out (they cost time
    at every step, and the loop calls the env correctly).

    Args:
        cfg: The configuration (control period, speed, observation, episode length).
        world: ``NavEnv``'s ``world`` argument (None for procedural worlds).
        shaping: Wrap in :class:`p3at_mj.apf.ApfShaping` with ``r_ate = cfg.apf_rate_start``.
        models: Where the env keeps compiled worlds (``NavEnv``'s ``model_cache``); the
            process's shared cache when None.
        continuous: Drive by velocity commands (:class:`p3at_mj.continuous.ContinuousNavEnv`,
            its own top speed) instead of the five steering actions at ``cfg.speed``.

    Returns:
        The env.
    """
    kwargs = env_kwargs(cfg)
    if world is not None and not isinstance(world, list):
        kwargs["suite_order"] = "sample"  # the world then follows from the reset seed alone
    cache: ModelCache | Literal["shared"] = models if models is not None else "shared"
    nav: NavEnv
    if continuous:
        kwargs = {k: v for k, v in kwargs.items() if k not in DISCRETE_ONLY}
        nav = ContinuousNavEnv(world=world, model_cache=cache, **kwargs)
    else:
        nav = NavEnv(world=world, model_cache=cache, **kwargs)
    env: gym.Env = TimeLimit(nav, max_episode_steps=cfg.max_episode_steps)
    env = with_map_memory(env, cfg.map_rays)
    env = with_history(env, cfg.history, cfg.history_stride)
    if shaping:
        mode = cast(ApfMode, cfg.apf_mode)  # TrainConfig checks it is one of the three
        env = ApfShaping(env, r_ate=cfg.apf_rate_start, mode=mode, gamma=cfg.gamma)
    return env


def nav_of(env: gym.Env) -> NavEnv:
    """The :class:`~p3at_mj.env.NavEnv` under an env's wrappers."""
    return cast(NavEnv, env.unwrapped)


def set_r_ate(env: gym.Env, r_ate: float) -> None:
    """Set the APF shaping weight of an env from :func:`make_env` with ``shaping``."""
    cast(ApfShaping, env).r_ate = r_ate


POOL_MODELS = 1000
"""Most compiled pool worlds a training env keeps (``docs/performance.md`` has their memory)."""


def training_env(cfg: TrainConfig, continuous: bool = False) -> gym.Env:
    """The env a run trains in: its world (or procedural ones), shaped when the preset shapes.

    With a world pool the env keeps the compiled model of every pool world it has met (up to
    :data:`POOL_MODELS`; the models alone, not their data), so that a world met again costs a new
    data and a reset, not a compilation: a 300k-step run meets its 1000 worlds nearly four times
    each. With ``continuous`` the env drives by velocity commands (:func:`make_env`).
    """
    models = ModelCache(min(cfg.world_pool, POOL_MODELS), spares=False) if pooled(cfg) else None
    return make_env(cfg, cfg.world, cfg.apf_shaping, models, continuous)


@functools.lru_cache(maxsize=256)
def episode_seed(seed: int, episode: int) -> int:
    """The reset seed of a training episode, a pure function of the run seed and its index.

    Memoised: a pool with a :class:`Prebuilder` names the next episodes' worlds at every reset.
    """
    return int(np.random.SeedSequence([seed, episode]).generate_state(1)[0])


class Prebuilder(Protocol):
    """Builds a pool's worlds ahead of the episodes that meet them (:attr:`WorldPool.prebuilder`).

    What it hands out must be the pool's own world (the same generator and seed) and its model
    compiled by :func:`p3at_mj.scene.build_model`, so that the runs are the same with or without
    it.
    """

    def coming(self, episode: int) -> None:
        """Episode ``episode`` and the ones after it are the next to reset."""

    def take(self, index: int) -> tuple[World, Any] | None:
        """Pool world ``index`` and its compiled model, if built; else None (the pool builds it)."""

    def close(self) -> None:
        """Stop building."""


class WorldPool:
    """A fixed set of training worlds, generated lazily.

    Worlds are generated without their reference path and metrics (much cheaper, and the
    obstacles are the same), unless an episode asks for them: a recorded one shows the reference
    path.

    World ``i`` has seed :func:`~p3at_mj.worlds.seeds.pool_seed` ``(seed, i)``: always a training
    seed, never a validation or test one.

    Args:
        size: Number of distinct worlds.
        difficulty: Generator preset.
        seed: The run seed.
    """

    def __init__(self, size: int, difficulty: str, seed: int) -> None:
        self.size = size
        self.difficulty = difficulty
        self.seed = seed
        self.prebuilder: Prebuilder | None = None
        """Builds worlds ahead, told which episodes come next (:meth:`coming`); None: none."""
        self._worlds: dict[int, World] = {}

    def world(self, index: int, analyse: bool = False) -> World:
        """World ``index`` of the pool (generated on first use; analysed when ``analyse``)."""
        world = self._worlds.get(index)
        if world is None or (analyse and not world.reference_path):
            world = self._worlds[index] = generate(
                self.difficulty, self.world_seed(index), analyse=analyse
            )
        return world

    def world_seed(self, index: int) -> int:
        """The generator seed of world ``index``."""
        return pool_seed(self.seed, index)

    def generated(self, index: int) -> bool:
        """Whether world ``index`` has been generated here already."""
        return index in self._worlds

    def episode_index(self, episode: int) -> int:
        """The pool world training episode ``episode`` drives (from its reset seed)."""
        return episode_seed(self.seed, episode) % self.size

    def take(self, index: int, analyse: bool = False) -> tuple[World, Any]:
        """World ``index`` and, where the :attr:`prebuilder` compiled it, its model (else None)."""
        if self.prebuilder is not None and index not in self._worlds and not analyse:
            got = self.prebuilder.take(index)
            if got is not None:
                self._worlds[index] = got[0]
                return got
        return self.world(index, analyse), None

    def coming(self, episode: int) -> None:
        """Tell the :attr:`prebuilder` that episode ``episode`` and those after it are next."""
        if self.prebuilder is not None:
            self.prebuilder.coming(episode)

    def close(self) -> None:
        """Stop the :attr:`prebuilder`, if any."""
        if self.prebuilder is not None:
            self.prebuilder.close()
            self.prebuilder = None


def pooled(cfg: TrainConfig) -> bool:
    """Whether a run trains on a world pool (not on a given world or suite)."""
    return cfg.world_pool > 0 and cfg.world is None


def training_pool(cfg: TrainConfig) -> WorldPool | None:
    """The run's training world pool; None when a given world or suite replaces it."""
    if not pooled(cfg):
        return None
    return WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed)


def recorded(cfg: TrainConfig, episode: int) -> bool:
    """Whether training episode ``episode`` goes into the MCAP log."""
    return cfg.record_every > 0 and episode % cfg.record_every == 0


def reset_episode(
    env: gym.Env,
    cfg: TrainConfig,
    pool: WorldPool | None,
    episode: int,
    analyse: bool | None = None,
) -> tuple[Any, dict[str, Any]]:
    """Reset ``env`` for training episode ``episode``: its seed, and its pool world if any.

    The pool world is analysed (reference path) when ``analyse``; by default when recorded. The
    pool then hears that the episodes after it come next (:meth:`WorldPool.coming`).
    """
    seed = episode_seed(cfg.seed, episode)
    if pool is None:
        return env.reset(seed=seed)
    analysed = recorded(cfg, episode) if analyse is None else analyse
    world, model = pool.take(pool.episode_index(episode), analyse=analysed)
    if model is not None:
        nav_of(env).add_model(world, model)
    pool.coming(episode + 1)
    return env.reset(seed=seed, options={"world": world})


def validation_worlds(cfg: TrainConfig) -> list[World]:
    """The fixed validation worlds: seeds ``val_seed .. val_seed + val_worlds - 1``."""
    return [generate(cfg.difficulty, cfg.val_seed + i) for i in range(cfg.val_worlds)]


def early_validation_worlds(cfg: TrainConfig) -> list[World]:
    """The early window's fixed validation worlds: ``val_early_worlds`` seeds from 900,000.

    They start at :data:`~p3at_mj.worlds.seeds.EARLY_VALIDATION_SEED_BASE`, apart from the
    worlds of :func:`validation_worlds` (``TrainConfig`` refuses an overlap).
    """
    base = EARLY_VALIDATION_SEED_BASE
    return [generate(cfg.difficulty, base + i) for i in range(cfg.val_early_worlds)]
