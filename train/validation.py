"""Greedy validation during training: the rows it writes, and the early window's dense curve.

Two validations run at episode ends, both greedy, both on fixed worlds of the validation seed
range, and both write rows of the same columns (:data:`~p3at_mj_train.run_files.VALIDATION_FIELDS`,
made by :func:`validation_row`):

* the regular one (:meth:`p3at_mj_train.loop.Trainer.validate`) every ``val_every`` steps on
  ``val_worlds`` worlds, to ``validation.csv``; it picks ``best.pt``;
* the early one (:class:`EarlyValidation`) at the first episode end at or after each multiple of
  ``val_early_every`` steps from step 0 to ``val_early_until``, on ``val_early_worlds`` other worlds
  (:func:`~p3at_mj_train.envs.early_validation_worlds`), to ``validation-early.csv``
  (:data:`~p3at_mj_train.run_files.EARLY_VALIDATION_FILE`). It is the benchmark's learning-speed
  curve: dense where learning happens, and it never picks ``best.pt``.

The early validation drives all its worlds at once
(:func:`~p3at_mj_train.evaluate.evaluate_batched`): one env per world,
stepped in lockstep, with one forward pass of the Q-network per step for every episode still
running. It reads the network and nothing else of the learner: no generator, no replay buffer, no
counter but its own ``next_early_val``, so a run with it trains exactly as one without it (tested,
curves bit for bit). Its cost is measured by ``benchmarks/validation_speed.py``.

Resume: the file is cut back to the checkpoint's step (rows after it are written again) and the
next validation due is saved in the checkpoint's counters; a stop during an early validation
abandons it, leaving no row, and the next session makes it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.checkpoint import Counters
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import early_validation_worlds, make_env
from p3at_mj_train.evaluate import OUTCOMES, BatchPolicy, Episode, evaluate_batched
from p3at_mj_train.run_files import EARLY_VALIDATION_FILE, VALIDATION_FIELDS, CsvLog, rewrite_csv
from p3at_mj_train.signals import StopFlag


def validation_score(results: Sequence[Episode]) -> tuple[float, float]:
    """The score a validation ranks checkpoints by: success rate, then mean reward."""
    success = float(np.mean([e.outcome == "success" for e in results]))
    return success, float(np.mean([e.reward for e in results]))


def validation_row(
    results: Sequence[Episode], step: int, episode: int, best: bool, wall_s: float
) -> dict[str, Any]:
    """One row of ``validation.csv`` or ``validation-early.csv``.

    Args:
        results: The validation's episodes, one per world.
        step: Environment steps trained.
        episode: Training episodes finished.
        best: Whether the validation made ``best.pt``.
        wall_s: Wall-clock seconds of training so far.

    Returns:
        The row: :data:`~p3at_mj_train.run_files.VALIDATION_FIELDS`.
    """
    rates = {o: float(np.mean([e.outcome == o for e in results])) for o in OUTCOMES}
    return {
        "step": step,
        "episode": episode,
        "success_rate": rates["success"],
        "collision_rate": rates["collision"],
        "timeout_rate": rates["timeout"],
        "spl": float(np.mean([e.spl for e in results])),
        "reward": validation_score(results)[1],
        "best": int(best),
        "wall_s": round(wall_s, 3),
    }


def greedy_batch(q_values: Callable[[NDArray[np.float32]], NDArray[np.float32]]) -> BatchPolicy:
    """The batched greedy policy of a Q-function: the action of highest value (lowest on ties)."""
    return lambda batch: np.argmax(q_values(batch), axis=1)


class EarlyValidation:
    """The early window's validations of one run: its worlds, envs and ``validation-early.csv``.

    Args:
        cfg: The run's configuration (``val_early_every > 0``).
        out: The run directory.
        resumed_at: The step of the checkpoint a resumed run continues from (rows after it are
            dropped, to be written again), or None for a fresh run (the file is started anew).
    """

    def __init__(self, cfg: TrainConfig, out: Path, resumed_at: int | None) -> None:
        self.cfg = cfg
        self.worlds = early_validation_worlds(cfg)
        self.envs = [make_env(cfg, self.worlds) for _ in self.worlds]
        path = out / EARLY_VALIDATION_FILE
        if resumed_at is not None:
            rewrite_csv(path, VALIDATION_FIELDS, lambda r: int(r["step"]) <= resumed_at)
        self.log = CsvLog(path, VALIDATION_FIELDS, fresh=resumed_at is None)

    def due(self, c: Counters) -> bool:
        """Whether an early validation is due at this episode end."""
        return c.next_early_val <= self.cfg.val_early_until and c.step >= c.next_early_val

    def run(
        self,
        q_values: Callable[[NDArray[np.float32]], NDArray[np.float32]],
        c: Counters,
        wall_clock: Callable[[], float],
        stop: StopFlag,
    ) -> None:
        """Validate greedily on every early world when due; write the row, schedule the next.

        Args:
            q_values: The Q-function of the current network over a batch of observations.
            c: The loop's counters (``next_early_val`` is advanced).
            wall_clock: Wall-clock seconds of training so far.
            stop: The run's stop flag; a stop abandons the validation (no row written).
        """
        if not self.due(c) or stop():
            return
        with stop.during("validation"):
            results = evaluate_batched(self.envs, greedy_batch(q_values), self.worlds, stop=stop)
        if results is None:
            return
        self.log.write(validation_row(results, c.step, c.episode, False, wall_clock()))
        every = self.cfg.val_early_every
        c.next_early_val = (c.step // every + 1) * every  # on the grid of multiples, no drift

    def close(self) -> None:
        """Close the log and the envs."""
        self.log.close()
        for env in self.envs:
            env.close()


def early_validation(cfg: TrainConfig, out: Path, resumed_at: int | None) -> EarlyValidation | None:
    """The run's :class:`EarlyValidation`, or None when ``val_early_every`` is 0."""
    return EarlyValidation(cfg, out, resumed_at) if cfg.val_early_every else None


__all__ = [
    "EarlyValidation",
    "early_validation",
    "greedy_batch",
    "validation_row",
    "validation_score",
]
