"""How the trainer drives its env: one interface, whether the env runs here or in the actor.

:class:`EnvRunner` is all that :class:`p3at_mj_train.loop.Trainer` knows of its training env:
reset an episode, start a step and collect it, close, and the :class:`~p3at_mj.env.NavEnv` to
read the spaces, the robot and the control period from. :class:`InProcessRunner` steps the env in
this process; :class:`p3at_mj_train.actor.EnvActor` steps it in a second one, where the step runs
while the learner makes the update that follows it (:attr:`EnvRunner.concurrent`). Both reset
with the same seeds and worlds (:func:`p3at_mj_train.envs.reset_episode`), so a run is the same
bit for bit with either.
"""

from __future__ import annotations

from typing import Any, NamedTuple, Protocol, SupportsFloat

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.env import NavEnv
from p3at_mj.worlds import World
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import (
    WorldPool,
    nav_of,
    reset_episode,
    set_r_ate,
    training_env,
    training_pool,
)


class Reset(NamedTuple):
    """The start of a training episode."""

    obs: NDArray[np.float32]
    """The first observation."""
    info: dict[str, Any]
    """The env's reset info."""
    world: World | None
    """The episode's world when the episode is recorded, else None."""


class Step(NamedTuple):
    """One env step as the trainer reads it."""

    obs: NDArray[np.float32]
    """The observation after the step."""
    reward: SupportsFloat
    """The (shaped) reward."""
    terminated: bool
    """The episode ended in a terminal state."""
    truncated: bool
    """The episode was cut off."""
    info: dict[str, Any]
    """The step's info (what the loop reads of it, at least; see ``EnvActor.step_wait``)."""
    pose: tuple[float, float, float] | None = None
    """The robot's planar pose after a recorded step, else None."""
    ranges: NDArray[np.float64] | None = None
    """The lidar ranges after a recorded step, else None."""

    @property
    def done(self) -> bool:
        """Whether the step ended its episode."""
        return self.terminated or self.truncated


class EnvRunner(Protocol):
    """The trainer's training env, wherever it steps."""

    concurrent: bool
    """Whether a step runs while the caller works (between :meth:`step_async` and
    :meth:`step_wait`); the trainer then makes the next update meanwhile."""

    @property
    def nav(self) -> NavEnv:
        """A ``NavEnv`` of the run's settings, to read the spaces, robot and control period of."""
        ...

    def reset(self, episode: int, recorded: bool) -> Reset:
        """Start training episode ``episode`` (its seed and world from the configuration).

        Args:
            episode: The episode number.
            recorded: The episode is recorded: also return its world, and analyse a pool world
                (its reference path).
        """
        ...

    def step_async(self, action: int, r_ate: float | None, recorded: bool) -> None:
        """Start a step; ``r_ate`` sets the APF shaping weight first (None: shaping off).

        Args:
            action: The action.
            r_ate: The APF shaping weight for this step, or None.
            recorded: Also return the robot's pose and ranges after the step.
        """
        ...

    def step_wait(self) -> Step:
        """The result of the step started by :meth:`step_async`."""
        ...

    def close(self) -> None:
        """Release the env (and its process, if any)."""
        ...


class InProcessRunner:
    """The training env of a configuration, stepped in this process.

    Args:
        cfg: The training configuration.
    """

    concurrent = False

    def __init__(self, cfg: TrainConfig) -> None:
        self.cfg = cfg
        self.env: gym.Env = training_env(cfg)
        self._nav = nav_of(self.env)
        self.pool: WorldPool | None = training_pool(cfg)
        self._next: tuple[int, float | None, bool] | None = None

    @property
    def nav(self) -> NavEnv:
        """The training env's ``NavEnv``."""
        return self._nav

    def reset(self, episode: int, recorded: bool) -> Reset:
        """Start training episode ``episode`` (see :meth:`EnvRunner.reset`)."""
        obs, info = reset_episode(self.env, self.cfg, self.pool, episode, recorded)
        return Reset(obs, info, self._nav.world if recorded else None)

    def step_async(self, action: int, r_ate: float | None, recorded: bool) -> None:
        """Take the step's arguments; :meth:`step_wait` steps (see :meth:`EnvRunner.step_async`).

        Raises:
            RuntimeError: A step is already pending.
        """
        if self._next is not None:
            raise RuntimeError("step_async called twice without step_wait")
        self._next = (action, r_ate, recorded)

    def step_wait(self) -> Step:
        """Step the env with the arguments of :meth:`step_async`.

        Raises:
            RuntimeError: No step is pending.
        """
        if self._next is None:
            raise RuntimeError("step_wait called without step_async")
        (action, r_ate, recorded), self._next = self._next, None
        if r_ate is not None:
            set_r_ate(self.env, r_ate)
        obs, reward, terminated, truncated, info = self.env.step(action)
        if not recorded:
            return Step(obs, reward, terminated, truncated, info)
        return Step(obs, reward, terminated, truncated, info, self._nav.pose, self._nav.ranges)

    def close(self) -> None:
        """Close the env and the world pool."""
        self.env.close()
        if self.pool is not None:
            self.pool.close()
