"""Checkpoints: what ``last.pt`` (a resumable run) and ``best.pt`` (the best network) hold.

:class:`Checkpoint` is the one type both are written from and read into; :func:`load_checkpoint`
reads the file (safely: no code runs). The file format is a plain dictionary, version
:data:`CHECKPOINT_VERSION`:

* ``last.pt``: ``version, config, obs_dim, n_actions, agent`` (the learner's whole state: networks,
  optimizer, replay buffer, generator), ``torch_rng`` and ``loop`` (the :class:`Counters`);
* ``best.pt``: ``version, config, obs_dim, n_actions, q`` (the Q network), ``step`` and
  ``validation`` (the row of ``validation.csv`` that made it the best).
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import atomic_write
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.network import QNetwork

CHECKPOINT_VERSION = 1
"""Format version of ``last.pt`` / ``best.pt``."""


@dataclass
class Counters:
    """The loop's position, saved in every resumable checkpoint.

    Attributes:
        step: Environment steps taken.
        episode: Episodes finished.
        next_val: Step at or after which the next validation runs.
        next_checkpoint: Step at or after which the next checkpoint is written.
        best_score: Best validation score so far (success rate, then mean reward).
        best_step: Step of the best validation.
        last_val_step: Step of the most recent validation.
        last_loss: Most recent TD loss.
        wall_s: Wall-clock seconds of training in all sessions so far.
        sessions: Number of sessions (1 + number of resumes).
        recent: Outcomes of the last 100 episodes (1 = success).
        next_early_val: Step at or after which the next early validation runs
            (:mod:`p3at_mj_train.early_validation`).
    """

    step: int = 0
    episode: int = 0
    next_val: int = 0
    next_checkpoint: int = 0
    best_score: tuple[float, float] = (-1.0, -float("inf"))
    best_step: int = -1
    last_val_step: int = -1
    last_loss: float = float("nan")
    wall_s: float = 0.0
    sessions: int = 1
    recent: list[int] = field(default_factory=list)
    next_early_val: int = 0

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Counters:
        """Read the ``loop`` entry of a checkpoint."""
        return cls(**{**data, "best_score": tuple(data["best_score"])})


@dataclass
class Checkpoint:
    """A training checkpoint: resumable (``agent``, ``counters``) or a best network (``q``).

    Attributes:
        config: The run's configuration.
        obs_dim: Size of the observation.
        n_actions: Number of actions.
        agent: The learner's whole state (``DQN.state_dict``); resumable checkpoints only.
        torch_rng: torch's global generator state; resumable checkpoints only.
        counters: The loop's position; resumable checkpoints only.
        q: The Q network's weights; best-network checkpoints only.
        step: The step of a best network.
        validation: The validation row of a best network.
    """

    config: TrainConfig
    obs_dim: int
    n_actions: int
    agent: dict[str, Any] | None = None
    torch_rng: torch.Tensor | None = None
    counters: Counters | None = None
    q: dict[str, Any] | None = None
    step: int | None = None
    validation: dict[str, Any] | None = None

    @property
    def resumable(self) -> bool:
        """Whether a run can continue from this checkpoint."""
        return self.agent is not None and self.counters is not None

    def q_state(self) -> dict[str, Any]:
        """The Q network's weights, from either kind."""
        if self.agent is not None:
            weights: dict[str, Any] = self.agent["q"]
            return weights
        assert self.q is not None
        return self.q

    def to_dict(self) -> dict[str, Any]:
        """The file's dictionary (the keys of its kind, in the order of the format)."""
        head = {
            "version": CHECKPOINT_VERSION,
            "config": self.config.to_dict(),
            "obs_dim": self.obs_dim,
            "n_actions": self.n_actions,
        }
        if self.resumable:
            assert self.counters is not None
            return head | {
                "agent": self.agent,
                "torch_rng": self.torch_rng,
                "loop": dict(self.counters.__dict__),
            }
        return head | {"q": self.q, "step": self.step, "validation": self.validation}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Checkpoint:
        """The checkpoint of a file's dictionary (see :func:`load_checkpoint`)."""
        loop = data.get("loop")
        return cls(
            config=TrainConfig.from_dict(data["config"]),
            obs_dim=int(data["obs_dim"]),
            n_actions=int(data["n_actions"]),
            agent=data.get("agent"),
            torch_rng=data.get("torch_rng"),
            counters=Counters.from_dict(loop) if loop is not None else None,
            q=data.get("q"),
            step=data.get("step"),
            validation=data.get("validation"),
        )

    def save(self, path: Path) -> None:
        """Write the checkpoint to ``path`` atomically.

        Raises:
            WriteError: The file could not be written (a full disk: torch reports it as a
                ``RuntimeError``); the checkpoint there before is intact.
        """
        data = self.to_dict()
        what = "the checkpoint" if self.resumable else "the best network"
        atomic_write(path, lambda tmp: torch.save(data, tmp), what, errors=(RuntimeError,))

    @classmethod
    def load(cls, path: Path) -> Checkpoint:
        """Read a checkpoint file (see :func:`load_checkpoint` for what is refused)."""
        return cls.from_dict(load_checkpoint(path))

    @classmethod
    def load_resumable(cls, path: Path) -> Checkpoint:
        """Read a checkpoint a run can continue from.

        Raises:
            FileFormatError: The file is no checkpoint, of another version, or not resumable.
        """
        data = load_checkpoint(path)
        if data.get("version") != CHECKPOINT_VERSION or "loop" not in data:
            raise FileFormatError(path, "version", data.get("version"), "not a resumable run")
        return cls.from_dict(data)


def load_checkpoint(path: Path) -> dict[str, Any]:
    """Load a checkpoint written by the training loop.

    Args:
        path: A ``.pt`` file.

    Returns:
        The checkpoint dictionary.

    The file is unpickled with ``weights_only=True``: tensors, containers, numbers, strings and
    numpy arrays (the replay buffer of ``last.pt``) only, so a checkpoint from someone else
    cannot run code when it is loaded.

    Raises:
        FileFormatError: When the file is missing, unreadable, holds other objects, is not a
            checkpoint, its configuration is not one of today's (unknown fields, bad values), or
            its Q network's weights do not fit the network its configuration describes.
    """
    if not path.is_file():
        raise FileFormatError(path, "checkpoint", str(path), "no such checkpoint file")
    core = getattr(np, "_core", None) or np.core
    numpy_types = [core.multiarray._reconstruct, np.ndarray, np.dtype]
    numpy_types += [type(np.dtype(t)) for t in (np.float32, np.float64, np.int64, np.bool_)]
    numpy_types.append(bytes)  # an empty array (the buffer of a run stopped at step 0) pickles so
    try:
        with torch.serialization.safe_globals(numpy_types):
            ckpt = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # a truncated or foreign file: report it, never a traceback
        raise FileFormatError(path, "checkpoint", path.name, _unreadable(exc)) from None
    if not isinstance(ckpt, dict) or "config" not in ckpt or "obs_dim" not in ckpt:
        raise FileFormatError(path, "checkpoint", path.name, "not a p3at training checkpoint")
    if ckpt.get("version") != CHECKPOINT_VERSION:
        version = ckpt.get("version")
        raise FileFormatError(
            path, "version", version, f"this p3at reads checkpoint version {CHECKPOINT_VERSION}"
        )
    try:
        config = TrainConfig.from_dict(ckpt["config"])
    except InputError as exc:  # a field of another version, or a bad value
        raise FileFormatError(path, "config", path.name, str(exc)) from None
    _check_weights(path, ckpt, config)
    return ckpt


def _unreadable(exc: Exception) -> str:
    """Why torch could not read a file, in the checkpoint's terms rather than torch's advice."""
    text = str(exc).strip()
    if isinstance(exc, pickle.UnpicklingError):  # torch suggests weights_only=False: never here
        return (
            "cannot be read: not a checkpoint of p3at's training (the safe loader refused what "
            "it holds; it is never loaded otherwise, as that could run code)"
        )
    if isinstance(exc, (OSError, RuntimeError, EOFError)) or not text:
        detail = text.splitlines()[0].split(". ")[0] if text else type(exc).__name__
        return f"cannot be read: truncated, or not a torch file ({detail})"
    return f"cannot be read ({text.splitlines()[0]})"


def _check_weights(path: Path, ckpt: dict[str, Any], config: TrainConfig) -> None:
    """Refuse a checkpoint whose Q weights do not load into the network its config describes.

    Raises:
        FileFormatError: The weights are missing or of other shapes.
    """
    agent = ckpt.get("agent")
    weights = agent.get("q") if isinstance(agent, dict) else ckpt.get("q")
    shape = f"obs_dim {ckpt.get('obs_dim')}, hidden {config.hidden}, dueling {config.dueling}"
    try:
        if not isinstance(weights, dict):
            raise TypeError("no weights")
        net = QNetwork(int(ckpt["obs_dim"]), int(ckpt["n_actions"]), config.hidden, config.dueling)
        with torch.no_grad():
            net.load_state_dict(weights)
    except (RuntimeError, TypeError, ValueError, KeyError, AttributeError) as exc:
        reason = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        problem = f"the Q network's weights do not match its configuration ({shape}): {reason}"
        raise FileFormatError(path, "q", path.name, problem) from None
    if not all(torch.isfinite(t).all() for t in net.state_dict().values()):
        raise FileFormatError(
            path, "q", path.name, "the Q network holds non-finite weights (NaN or infinity)"
        )
