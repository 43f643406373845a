"""The agent's memory: the observations of earlier decisions shown beside the current one.

The env's observation (the rays, the goal's bearing and distance, the previous action) stays
what the benchmark defines; :class:`ObservationHistory` is a wrapper on the agent's side that
hands the learner and the greedy policy the current observation followed by ``frames - 1``
earlier ones, ``stride`` decisions apart (``TrainConfig.history`` and ``history_stride``). At a
reset the earlier slots hold the first observation, so an episode's first decision sees no
other episode. With ``frames == 1`` no wrapper is made and a run is the same as before bit for
bit (:func:`with_history`).
"""

from __future__ import annotations

from collections import deque
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.errors import InputError


class ObservationHistory(gym.Wrapper):
    """Show the agent its last ``frames`` observations, ``stride`` decisions apart, newest first.

    Args:
        env: The env (a ``Box`` observation space of one dimension).
        frames: Observations shown, the current one included (>= 1).
        stride: Decisions between two shown observations (>= 1).

    Raises:
        InputError: ``frames`` or ``stride`` below 1, or a space that is not a flat ``Box``.
    """

    def __init__(self, env: gym.Env, frames: int, stride: int = 1) -> None:
        super().__init__(env)
        if frames < 1 or stride < 1:
            raise InputError(
                f"observation history needs frames >= 1 and stride >= 1, got {frames}, {stride}"
            )
        space = env.observation_space
        if not isinstance(space, gym.spaces.Box) or len(space.shape) != 1:
            raise InputError(f"observation history needs a flat Box observation, got {space}")
        self.frames = int(frames)
        self.stride = int(stride)
        self.observation_space = gym.spaces.Box(
            np.tile(space.low, self.frames), np.tile(space.high, self.frames), dtype=space.dtype
        )
        self._past: deque[NDArray[Any]] = deque(maxlen=(self.frames - 1) * self.stride + 1)

    def _shown(self) -> NDArray[Any]:
        newest = len(self._past) - 1
        return np.concatenate([self._past[newest - i * self.stride] for i in range(self.frames)])

    def reset(self, **kwargs: Any) -> tuple[NDArray[Any], dict[str, Any]]:
        """Reset the env; every earlier slot holds the first observation."""
        obs, info = self.env.reset(**kwargs)
        first = np.asarray(obs)
        self._past.clear()
        self._past.extend(first.copy() for _ in range(self._past.maxlen or 1))
        return self._shown(), info

    def step(self, action: Any) -> tuple[NDArray[Any], Any, bool, bool, dict[str, Any]]:
        """Step the env and shift the history by one decision."""
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._past.append(np.asarray(obs).copy())
        return self._shown(), reward, terminated, truncated, info


def with_history(env: gym.Env, frames: int, stride: int = 1) -> gym.Env:
    """``env`` with :class:`ObservationHistory` when ``frames > 1``, else ``env`` itself."""
    return ObservationHistory(env, frames, stride) if frames > 1 else env


def agent_obs_dim(env_obs_dim: int, frames: int, map_rays: int = 0) -> int:
    """The size of what the agent sees: ``frames`` env observations of ``env_obs_dim``.

    Each carries ``map_rays`` virtual ranges of the map memory (:mod:`p3at_mj_train.map_memory`).
    """
    return (env_obs_dim + max(int(map_rays), 0)) * max(int(frames), 1)


__all__ = ["ObservationHistory", "agent_obs_dim", "with_history"]
