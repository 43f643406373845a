"""The Q-network and its forward pass and optimizer in numpy.

* :class:`QNetwork`: an MLP from observation to one Q-value per action, optionally with a
  dueling head (Wang et al. 2016), its parameters in one flat tensor.
* :class:`NumpyPolicy`: the same forward pass in numpy over *views* of the network's weights.
  Torch's per-call overhead is larger than the whole matrix work of one 64x64 forward pass, so
  acting uses numpy; the views share memory with the parameters, which the optimizer updates in
  place, so no copy is ever needed (``docs/performance.md`` has the figures).
* :class:`NumpyAdam`: ``torch.optim.Adam``'s arithmetic on the flat parameter array, the numpy
  backend's optimizer (:class:`~p3at_mj_train.dqn.DQN`).
"""

from __future__ import annotations

from typing import TypedDict

import numpy as np
import torch
from numpy.typing import NDArray
from torch import nn


class QNetwork(nn.Module):
    """MLP Q-network with ReLU hidden layers, its parameters in one flat tensor.

    All parameters are views into :attr:`flat` (registration order: trunk layers, head, value
    head), so the numpy update and the target copy each touch one contiguous array.

    Args:
        obs_dim: Size of the observation vector.
        n_actions: Number of discrete actions.
        hidden: Widths of the hidden layers.
        dueling: Use a dueling head, ``Q = V + A - mean(A)``.
    """

    def __init__(
        self, obs_dim: int, n_actions: int, hidden: tuple[int, ...], dueling: bool = False
    ) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        width = obs_dim
        for h in hidden:
            layers += [nn.Linear(width, h), nn.ReLU()]
            width = h
        self.trunk = nn.Sequential(*layers)
        self.dueling = dueling
        self.head = nn.Linear(width, n_actions)
        self.value = nn.Linear(width, 1) if dueling else None
        params = list(self.parameters())
        self.flat = torch.zeros(sum(p.numel() for p in params))
        offset = 0
        for p in params:
            n = p.numel()
            self.flat[offset : offset + n] = p.detach().reshape(-1)
            p.data = self.flat[offset : offset + n].view_as(p)
            offset += n

    def linears(self) -> list[nn.Linear]:
        """The linear layers in parameter order: trunk, head, then the value head if dueling."""
        found = [m for m in self.trunk if isinstance(m, nn.Linear)] + [self.head]
        return found + ([self.value] if self.value is not None else [])

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q-values, shape ``(batch, n_actions)``."""
        x = self.trunk(obs)
        q: torch.Tensor = self.head(x)
        if self.value is not None:
            q = self.value(x) + q - q.mean(dim=1, keepdim=True)
        return q


def layer_views(
    flat: NDArray[np.float32], net: QNetwork
) -> list[tuple[NDArray[np.float32], NDArray[np.float32]]]:
    """``(weight (out, in), bias)`` numpy views into ``flat`` for each linear layer of ``net``."""
    views = []
    offset = 0
    for m in net.linears():
        out_f, in_f = m.weight.shape
        w = flat[offset : offset + out_f * in_f].reshape(out_f, in_f)
        offset += out_f * in_f
        b = flat[offset : offset + out_f]
        offset += out_f
        views.append((w, b))
    return views


class NumpyPolicy:
    """The forward pass of a :class:`QNetwork` in numpy, sharing the network's memory.

    Args:
        net: The network; its parameters are updated in place (optimizers, ``load_state_dict``),
            so these views always see the current weights.
    """

    def __init__(self, net: QNetwork) -> None:
        self.layers = layer_views(net.flat.numpy(), net)
        self.n_trunk = len(self.layers) - (2 if net.dueling else 1)
        self.dueling = net.dueling

    def forward(
        self, obs: NDArray[np.float32]
    ) -> tuple[NDArray[np.float32], list[NDArray[np.float32]]]:
        """Q-values of a batch ``(n, obs_dim)`` and the hidden activations (for backprop)."""
        hs = [obs]
        x = obs
        for w, b in self.layers[: self.n_trunk]:
            x = x @ w.T
            x += b
            np.maximum(x, 0.0, out=x)
            hs.append(x)
        w, b = self.layers[self.n_trunk]
        q = x @ w.T + b
        if self.dueling:
            wv, bv = self.layers[-1]
            q = (x @ wv.T + bv) + q - q.mean(axis=-1, keepdims=True)
        return q, hs

    def q_values(self, obs: NDArray[np.float32]) -> NDArray[np.float32]:
        """Q-values of one observation ``(obs_dim,)`` or a batch ``(n, obs_dim)``."""
        return self.forward(obs)[0]


class AdamState(TypedDict):
    """What :meth:`NumpyAdam.state_dict` returns."""

    m: NDArray[np.float32]
    """First moment."""
    v: NDArray[np.float32]
    """Second moment."""
    t: int
    """Steps taken."""


class NumpyAdam:
    """Adam on one flat array, the arithmetic of ``torch.optim.Adam`` (no weight decay).

    Args:
        params: The flat parameter array, updated in place.
        lr: Step size.
        betas: Decay rates of the first and second moment.
        eps: Term added to the denominator.
    """

    def __init__(
        self,
        params: NDArray[np.float32],
        lr: float,
        betas: tuple[float, float] = (0.9, 0.999),
        eps: float = 1e-8,
    ) -> None:
        self.params = params
        self.lr = lr
        self.betas = betas
        self.eps = eps
        self.m = np.zeros_like(params)
        self.v = np.zeros_like(params)
        self.t = 0
        self._tmp = np.zeros_like(params)

    def step(self, grad: NDArray[np.float32]) -> None:
        """Apply one update with gradient ``grad`` (same shape as the parameters)."""
        b1, b2 = self.betas
        self.t += 1
        self.m *= b1
        self.m += (1.0 - b1) * grad
        self.v *= b2
        np.multiply(grad, grad, out=self._tmp)
        self._tmp *= 1.0 - b2
        self.v += self._tmp
        bias1 = 1.0 - b1**self.t
        bias2_sqrt = (1.0 - b2**self.t) ** 0.5
        np.sqrt(self.v, out=self._tmp)
        self._tmp /= bias2_sqrt
        self._tmp += self.eps
        np.divide(self.m, self._tmp, out=self._tmp)
        self._tmp *= self.lr / bias1
        self.params -= self._tmp

    def state_dict(self) -> AdamState:
        """Moments and step count."""
        return {"m": self.m.copy(), "v": self.v.copy(), "t": self.t}

    def load_state_dict(self, state: AdamState) -> None:
        """Restore from :meth:`state_dict`."""
        self.m[:] = state["m"]
        self.v[:] = state["v"]
        self.t = int(state["t"])
