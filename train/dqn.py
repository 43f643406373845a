"""One DQN for both the classic and the improved method.

:class:`DQN`: epsilon-greedy acting, the TD update (plain or double DQN target, Huber or squared
error), the hard target-network copy and the full state for checkpoints. Its pieces live beside
it: the network and the numpy backend's forward pass and optimizer in
:mod:`p3at_mj_train.network`, the replay buffer in :mod:`p3at_mj_train.replay`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F  # noqa: N812
from numpy.typing import NDArray
from torch import nn

from p3at_mj_train.config import TrainConfig
from p3at_mj_train.network import NumpyAdam, NumpyPolicy, QNetwork, layer_views
from p3at_mj_train.replay import ReplayBuffer, ReplaySamples


@dataclass
class Speculation:
    """An update made ahead of the ``buffer.add`` it follows (:meth:`DQN.update_ahead`).

    Attributes:
        size: The buffer size the batch was drawn for.
        params, moments, rng, updates: What the update changed, as it was before.
        loss: The update's TD loss.
    """

    size: int
    params: NDArray[np.float32]
    moments: tuple[NDArray[np.float32], NDArray[np.float32], int]
    rng: Mapping[str, Any]
    updates: int
    loss: float = 0.0

    def holds(self, buffer: ReplayBuffer, episode_ended: bool) -> bool:
        """Whether the add that came is the one the update assumed."""
        return not episode_ended and len(buffer) == self.size


class DQN:
    """Deep Q-learning: online and target networks, replay, epsilon-greedy, Adam.

    Two backends compute the same update. ``numpy`` (the default) does the forward pass, the
    backward pass and Adam by hand on the flat parameter array: faster than torch for these
    small networks, where torch's per-operation overhead dominates (``benchmarks/train_speed.py``,
    ``docs/performance.md``). ``torch`` uses autograd and ``torch.optim.Adam`` (fused);
    it is the reference the tests compare the numpy backend with, and the faster choice for wide
    networks.

    Args:
        obs_dim: Size of the observation vector.
        n_actions: Number of discrete actions.
        seed: Seed of the weights, exploration and replay sampling.
        hidden: Hidden layer widths.
        dueling: Dueling head.
        double_dqn: Double DQN target (van Hasselt et al. 2016).
        n_step: Steps of the return.
        gamma: Discount factor.
        learning_rate: Adam step size.
        loss: ``huber`` (smooth L1 with delta 1) or ``mse``.
        max_grad_norm: Clip of the gradient norm; 0 for none.
        buffer_size: Replay capacity.
        batch_size: Transitions per update.
        backend: ``numpy`` or ``torch``.
    """

    def __init__(
        self,
        obs_dim: int,
        n_actions: int,
        seed: int = 0,
        hidden: tuple[int, ...] = (64, 64),
        dueling: bool = False,
        double_dqn: bool = True,
        n_step: int = 1,
        gamma: float = 0.99,
        learning_rate: float = 3e-4,
        loss: str = "huber",
        max_grad_norm: float = 10.0,
        buffer_size: int = 100_000,
        batch_size: int = 64,
        backend: str = "numpy",
    ) -> None:
        if loss not in ("huber", "mse"):
            raise ValueError(f"loss must be 'huber' or 'mse', got {loss!r}")
        if backend not in ("numpy", "torch"):
            raise ValueError(f"backend must be 'numpy' or 'torch', got {backend!r}")
        self.n_actions = n_actions
        self.double_dqn = double_dqn
        self.batch_size = batch_size
        self.max_grad_norm = max_grad_norm
        self.loss = loss
        self.backend = backend
        self.rng = np.random.default_rng(seed)
        with torch.random.fork_rng():
            torch.manual_seed(seed)
            self.q = QNetwork(obs_dim, n_actions, hidden, dueling)
            self.target = QNetwork(obs_dim, n_actions, hidden, dueling)
        self.target.requires_grad_(False)
        self.sync_target()
        self.buffer = ReplayBuffer(buffer_size, obs_dim, gamma, n_step)
        self.policy = NumpyPolicy(self.q)
        self.target_policy = NumpyPolicy(self.target)
        self._params = self.q.flat.numpy()
        if backend == "torch":
            self.optimizer: torch.optim.Adam | NumpyAdam = torch.optim.Adam(
                self.q.parameters(), lr=learning_rate, fused=True
            )
        else:
            self.optimizer = NumpyAdam(self._params, learning_rate)
            self._grad = np.zeros_like(self._params)
            self._grad_layers = layer_views(self._grad, self.q)
        self.updates = 0

    @classmethod
    def from_config(cls, cfg: TrainConfig, obs_dim: int, n_actions: int) -> DQN:
        """The learner a training configuration describes (seeded with ``cfg.seed``).

        Args:
            cfg: The configuration: network, target, n-step, optimizer and replay settings.
            obs_dim: Size of the observation vector.
            n_actions: Number of discrete actions.
        """
        return cls(
            obs_dim,
            n_actions,
            seed=cfg.seed,
            hidden=cfg.hidden,
            dueling=cfg.dueling,
            double_dqn=cfg.double_dqn,
            n_step=cfg.n_step,
            gamma=cfg.gamma,
            learning_rate=cfg.learning_rate,
            loss=cfg.loss,
            max_grad_norm=cfg.max_grad_norm,
            buffer_size=cfg.buffer_size,
            batch_size=cfg.batch_size,
        )

    def set_learning_rate(self, lr: float) -> None:
        """Change Adam's step size (the loop's learning-rate schedule calls this)."""
        if isinstance(self.optimizer, NumpyAdam):
            self.optimizer.lr = lr
        else:
            for group in self.optimizer.param_groups:
                group["lr"] = lr

    def act(self, obs: NDArray[np.float32], epsilon: float) -> int:
        """Epsilon-greedy action.

        Args:
            obs: One observation.
            epsilon: Probability of a uniform random action.

        Returns:
            The action index.
        """
        if self.rng.random() < epsilon:
            return int(self.rng.integers(self.n_actions))
        return self.greedy(obs)

    def greedy(self, obs: NDArray[np.float32]) -> int:
        """The action of highest Q-value (lowest index on ties)."""
        return int(np.argmax(self.policy.q_values(obs)))

    def _targets(self, batch: ReplaySamples) -> NDArray[np.float32]:
        """TD targets ``r + discount * Q_target(s', a*)`` of a batch (numpy, no gradient)."""
        rewards, next_obs, discounts = batch.rewards, batch.next_obs, batch.discounts
        next_target = self.target_policy.q_values(next_obs)
        if self.double_dqn:
            best = np.argmax(self.policy.q_values(next_obs), axis=1)
            next_value = next_target[np.arange(len(best)), best]
        else:
            next_value = next_target.max(axis=1)
        targets: NDArray[np.float32] = (rewards + discounts * next_value).astype(np.float32)
        return targets

    def update(self) -> float:
        """One gradient step on a batch from the replay buffer.

        Returns:
            The TD loss of the batch (before the step).
        """
        batch = self.buffer.sample(self.batch_size, self.rng)
        return self._update(batch)

    def update_ahead(self) -> Speculation | None:
        """The update that will follow the next ``buffer.add``, made before that add.

        It is the same update when the step being added does not end the episode and the batch
        misses the rows the add writes. This checks the second; the caller checks the first
        with :meth:`Speculation.holds` after the add, and calls :meth:`undo` when it fails. A
        trainer calls this while the env computes the step, so that learning and stepping
        overlap while the result stays the one of the plain order (add, then update).

        Returns:
            The speculation, or None when the batch hit a row the add writes or the backend is
            torch (nothing was changed then).
        """
        if self.backend != "numpy":
            return None
        size, rows = self.buffer.next_write()
        if size < self.batch_size:
            return None
        assert isinstance(self.optimizer, NumpyAdam)
        saved = Speculation(
            size=size,
            params=self._params.copy(),
            moments=(self.optimizer.m.copy(), self.optimizer.v.copy(), self.optimizer.t),
            rng=self.rng.bit_generator.state,
            updates=self.updates,
        )
        batch = self.buffer.sample(self.batch_size, self.rng, size=size)
        if rows and np.isin(batch.indices, rows).any():
            self.rng.bit_generator.state = saved.rng
            return None
        saved.loss = self._update(batch)
        return saved

    def undo(self, saved: Speculation) -> None:
        """Return the network, optimizer and generator to their state before ``saved``."""
        assert isinstance(self.optimizer, NumpyAdam)
        self._params[:] = saved.params
        self.optimizer.m[:], self.optimizer.v[:] = saved.moments[0], saved.moments[1]
        self.optimizer.t = saved.moments[2]
        self.rng.bit_generator.state = saved.rng
        self.updates = saved.updates

    def _update(self, batch: ReplaySamples) -> float:
        """One gradient step; an infinite loss when a value leaves float32's range.

        A diverging network's Q values grow until the TD error's square overflows; the update
        then stops there with the loss ``inf`` (numpy raises instead of warning), for the
        training loop's guard (:mod:`p3at_mj_train.divergence`). A finite update is unchanged.
        """
        try:
            with np.errstate(over="raise", invalid="raise"):
                y = self._targets(batch)
                if self.backend == "torch":
                    loss = self._step_torch(batch, y)
                else:
                    loss = self._step_numpy(batch, y)
        except FloatingPointError:
            loss = math.inf
        self.updates += 1
        return loss

    def _step_torch(self, batch: ReplaySamples, y: NDArray[np.float32]) -> float:
        obs, actions = batch.obs, batch.actions
        q = self.q(torch.from_numpy(obs))
        q = q.gather(1, torch.from_numpy(actions).unsqueeze(1)).squeeze(1)
        target = torch.from_numpy(y)
        loss = F.smooth_l1_loss(q, target) if self.loss == "huber" else F.mse_loss(q, target)
        assert isinstance(self.optimizer, torch.optim.Adam)
        self.optimizer.zero_grad(set_to_none=False)
        loss.backward()
        if self.max_grad_norm > 0:
            nn.utils.clip_grad_norm_(self.q.parameters(), self.max_grad_norm, foreach=True)
        self.optimizer.step()
        return float(loss.detach())

    def _step_numpy(self, batch: ReplaySamples, y: NDArray[np.float32]) -> float:
        obs, actions = batch.obs, batch.actions
        q, hs = self.policy.forward(obs)
        rows = np.arange(len(actions))
        diff = q[rows, actions] - y
        n = np.float32(len(actions))
        if self.loss == "huber":
            absd = np.abs(diff)
            loss = float(np.where(absd < 1.0, 0.5 * diff * diff, absd - 0.5).mean())
            g = np.clip(diff, -1.0, 1.0) / n
        else:
            loss = float((diff * diff).mean())
            g = 2.0 * diff / n
        dq = np.zeros_like(q)
        dq[rows, actions] = g
        layers, grads = self.policy.layers, self._grad_layers
        trunk = self.policy.n_trunk
        x = hs[-1]
        if self.policy.dueling:
            (wv, _), (gwv, gbv) = layers[-1], grads[-1]
            dq -= (g / q.shape[1])[:, None]
            np.matmul(g[None, :], x, out=gwv)
            gbv[0] = g.sum()
            dx = np.outer(g, wv[0])
        else:
            dx = None
        (wh, _), (gwh, gbh) = layers[trunk], grads[trunk]
        np.matmul(dq.T, x, out=gwh)
        np.sum(dq, axis=0, out=gbh)
        dx = dq @ wh if dx is None else dx + dq @ wh
        for i in range(trunk - 1, -1, -1):
            dz = dx * (hs[i + 1] > 0)
            gw, gb = grads[i]
            np.matmul(dz.T, hs[i], out=gw)
            np.sum(dz, axis=0, out=gb)
            if i:
                dx = dz @ layers[i][0]
        if self.max_grad_norm > 0:
            norm = float(np.sqrt(np.dot(self._grad, self._grad)))
            coef = self.max_grad_norm / (norm + 1e-6)
            if coef < 1.0:
                self._grad *= coef
        assert isinstance(self.optimizer, NumpyAdam)
        self.optimizer.step(self._grad)
        return loss

    def sync_target(self) -> None:
        """Copy the online network into the target network."""
        self.target.flat.copy_(self.q.flat)

    def state_dict(self) -> dict[str, Any]:
        """Networks, optimizer, replay buffer, RNG state and counters."""
        return {
            "q": self.q.state_dict(),
            "target": self.target.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "buffer": self.buffer.state_dict(),
            "rng": self.rng.bit_generator.state,
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict[str, Any]) -> None:
        """Restore from :meth:`state_dict` (in place: :attr:`policy` stays valid)."""
        self.q.load_state_dict(state["q"])
        self.target.load_state_dict(state["target"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.buffer.load_state_dict(state["buffer"])
        self.rng.bit_generator.state = state["rng"]
        self.updates = int(state["updates"])
