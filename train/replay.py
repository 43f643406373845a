"""The replay buffer of transitions, with n-step returns folded in as a transition is added.

The stored ``discount`` is ``gamma**k``, or 0 at a terminal state; the buffer's batches are
:class:`ReplaySamples`.
"""

from __future__ import annotations

from collections import deque
from typing import NamedTuple, TypedDict

import numpy as np
from numpy.typing import NDArray


class ReplaySamples(NamedTuple):
    """A batch of transitions drawn from a :class:`ReplayBuffer`, one row per transition."""

    obs: NDArray[np.float32]
    """Observations the actions were taken in."""
    actions: NDArray[np.int64]
    """The actions."""
    rewards: NDArray[np.float32]
    """The (n-step, scaled) returns."""
    next_obs: NDArray[np.float32]
    """Observations to bootstrap from."""
    discounts: NDArray[np.float32]
    """Factors of the bootstrap value (0 after a terminal state)."""
    indices: NDArray[np.int64]
    """The buffer rows drawn."""


class ReplayState(TypedDict):
    """What :meth:`ReplayBuffer.state_dict` returns.

    The filled rows, the ring's place and the steps of an n-step return not yet written.
    """

    capacity: int
    pos: int
    size: int
    obs: NDArray[np.float32]
    next_obs: NDArray[np.float32]
    actions: NDArray[np.int64]
    rewards: NDArray[np.float32]
    discounts: NDArray[np.float32]
    pending: list[tuple[NDArray[np.float32], int, float]]


class ReplayBuffer:
    """Ring buffer of transitions with n-step returns.

    Each stored row is ``(obs, action, reward, next_obs, discount)`` where ``reward`` is the n-step
    discounted sum and ``discount`` the factor of the bootstrap value: ``gamma**k`` after ``k``
    steps, 0 when the episode terminated within them. A truncated (timed-out) episode still
    bootstraps from its last observation.

    Args:
        capacity: Maximum number of stored transitions.
        obs_dim: Size of the observation vector.
        gamma: Discount factor.
        n_step: Steps of the return.
    """

    def __init__(self, capacity: int, obs_dim: int, gamma: float, n_step: int = 1) -> None:
        self.capacity = capacity
        self.gamma = gamma
        self.n_step = n_step
        self.obs = np.zeros((capacity, obs_dim), dtype=np.float32)
        self.next_obs = np.zeros((capacity, obs_dim), dtype=np.float32)
        self.actions = np.zeros(capacity, dtype=np.int64)
        self.rewards = np.zeros(capacity, dtype=np.float32)
        self.discounts = np.zeros(capacity, dtype=np.float32)
        self.pos = 0
        self.size = 0
        self._pending: deque[tuple[NDArray[np.float32], int, float]] = deque()

    def __len__(self) -> int:
        return self.size

    def _write(
        self,
        obs: NDArray[np.float32],
        action: int,
        ret: float,
        nxt: NDArray[np.float32],
        disc: float,
    ) -> None:
        i = self.pos
        self.obs[i] = obs
        self.actions[i] = action
        self.rewards[i] = ret
        self.next_obs[i] = nxt
        self.discounts[i] = disc
        self.pos = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def add(
        self,
        obs: NDArray[np.float32],
        action: int,
        reward: float,
        next_obs: NDArray[np.float32],
        terminated: bool,
        truncated: bool,
    ) -> None:
        """Add one environment step.

        Args:
            obs: Observation the action was taken in.
            action: The action.
            reward: The (scaled) reward received.
            next_obs: Observation after the step (the final one at an episode end).
            terminated: The episode ended in a terminal state (no bootstrap).
            truncated: The episode was cut off (bootstrap from ``next_obs``).
        """
        if self.n_step == 1:
            self._write(obs, action, reward, next_obs, 0.0 if terminated else self.gamma)
            return
        self._pending.append((obs, action, reward))
        if terminated or truncated:
            while self._pending:
                self._emit(next_obs, terminated)
        elif len(self._pending) == self.n_step:
            self._emit(next_obs, False)

    def _emit(self, next_obs: NDArray[np.float32], terminated: bool) -> None:
        ret = 0.0
        for k, (_, _, r) in enumerate(self._pending):
            ret += self.gamma**k * r
        k = len(self._pending)
        obs, action, _ = self._pending.popleft()
        self._write(obs, action, ret, next_obs, 0.0 if terminated else self.gamma**k)

    def next_write(self) -> tuple[int, list[int]]:
        """What the next :meth:`add` of a step that does not end the episode will do.

        Returns:
            The size after it, and the rows it will write.
        """
        writes = self.n_step == 1 or len(self._pending) == self.n_step - 1
        rows = [self.pos] if writes else []
        return min(self.size + len(rows), self.capacity), rows

    def sample(
        self, batch_size: int, rng: np.random.Generator, size: int | None = None
    ) -> ReplaySamples:
        """Draw a batch uniformly with replacement.

        Args:
            batch_size: Number of transitions.
            rng: Source of the indices.
            size: Draw from the first ``size`` rows instead of the filled ones (a size the buffer
                is about to have, see :meth:`next_write`).

        Returns:
            The transitions and the rows they were drawn from.
        """
        idx = rng.integers(0, self.size if size is None else size, size=batch_size)
        return ReplaySamples(
            self.obs[idx],
            self.actions[idx],
            self.rewards[idx],
            self.next_obs[idx],
            self.discounts[idx],
            idx,
        )

    def state_dict(self) -> ReplayState:
        """Everything needed to restore the buffer exactly (only the filled part of the arrays)."""
        n = self.size
        return {
            "capacity": self.capacity,
            "pos": self.pos,
            "size": n,
            "obs": self.obs[:n].copy(),
            "next_obs": self.next_obs[:n].copy(),
            "actions": self.actions[:n].copy(),
            "rewards": self.rewards[:n].copy(),
            "discounts": self.discounts[:n].copy(),
            "pending": list(self._pending),
        }

    def load_state_dict(self, state: ReplayState) -> None:
        """Restore from :meth:`state_dict`."""
        if state["capacity"] != self.capacity:
            raise ValueError(f"replay capacity {state['capacity']} != {self.capacity}")
        n = state["size"]
        self.pos, self.size = state["pos"], n
        self.obs[:n] = state["obs"]
        self.next_obs[:n] = state["next_obs"]
        self.actions[:n] = state["actions"]
        self.rewards[:n] = state["rewards"]
        self.discounts[:n] = state["discounts"]
        self._pending = deque(state["pending"])
