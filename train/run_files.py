"""The run directory's files besides checkpoints: the CSV logs and the saved configuration.

``curves.csv`` (one row per episode, :data:`EPISODE_FIELDS`), ``validation.csv`` (one row per
validation, :data:`VALIDATION_FIELDS`) and ``validation-early.csv`` (the same columns,
:data:`EARLY_VALIDATION_FILE`) are written by :class:`CsvLog`; a resumed run first cuts
them back to its checkpoint (:func:`rewrite_csv`). :func:`resume_config` reads the configuration a
run was started with. :class:`EpisodeSums` is an episode's row in the making, and
:func:`open_train_recorder` names each session's training log.
"""

from __future__ import annotations

import csv
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj.errors import InputError
from p3at_mj.recording import Recorder
from p3at_mj_train.checkpoint import load_checkpoint
from p3at_mj_train.config import TrainConfig

EPISODE_FIELDS: tuple[str, ...] = (
    "episode",
    "step",
    "outcome",
    "length",
    "reward",
    "shaped_reward",
    "epsilon",
    "r_ate",
    "loss",
    "success_rate_100",
    "world_id",
    "wall_s",
)
"""Columns of ``curves.csv``; all but ``wall_s`` are deterministic."""

VALIDATION_FIELDS: tuple[str, ...] = (
    "step",
    "episode",
    "success_rate",
    "collision_rate",
    "timeout_rate",
    "spl",
    "reward",
    "best",
    "wall_s",
)
"""Columns of ``validation.csv``; all but ``wall_s`` are deterministic."""

EARLY_VALIDATION_FILE = "validation-early.csv"
"""The early window's validation log (:mod:`p3at_mj_train.validation`), columns
:data:`VALIDATION_FIELDS`."""


def rewrite_csv(
    path: Path, fields: tuple[str, ...], keep: Callable[[dict[str, str]], bool]
) -> None:
    """Drop the rows written after the checkpoint being resumed (they will be written again)."""
    rows: list[dict[str, str]] = []
    if path.exists():
        with path.open(newline="") as f:
            rows = [r for r in csv.DictReader(f) if keep(r)]
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields)
        writer.writeheader()
        writer.writerows(rows)


class CsvLog:
    """A CSV log of rows, flushed when asked (``curves.csv``, ``validation.csv``).

    Args:
        path: The file.
        fields: Its columns.
        fresh: Start the file anew with its header; else append to it.
    """

    def __init__(self, path: Path, fields: tuple[str, ...], fresh: bool) -> None:
        if fresh:
            with path.open("w", newline="") as f:
                csv.DictWriter(f, fieldnames=fields).writeheader()
        self._file = path.open("a", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=fields)

    def write(self, row: dict[str, Any]) -> None:
        """Append a row (floats in their shortest exact form)."""
        self._writer.writerow({k: _exact(v) for k, v in row.items()})

    def flush(self) -> None:
        """Write the rows out to the file."""
        self._file.flush()

    def close(self) -> None:
        """Close the file."""
        self._file.close()


def _exact(value: Any) -> Any:
    if isinstance(value, float):
        return repr(value)  # shortest exact form: curves compare bit for bit
    return value


def resume_config(out: str | Path, total_steps: int | None = None) -> TrainConfig:
    """The saved configuration of a run, optionally with a new ``total_steps``.

    Raises:
        InputError: When the run directory holds no checkpoint.
    """
    last = Path(out) / "last.pt"
    if not last.is_file():
        raise InputError(f"--resume: no checkpoint {last}")
    cfg = TrainConfig.from_dict(load_checkpoint(last)["config"])
    if total_steps is None or total_steps == cfg.total_steps:
        return cfg
    # The schedules keep the horizon the run started with, so the curve goes on unchanged.
    return cfg.replace(
        total_steps=total_steps, schedule_steps=cfg.schedule_steps or cfg.total_steps
    )


def last_row(path: Path) -> dict[str, str] | None:
    """The last row of a CSV log (None when the file is missing or holds no row)."""
    if not path.exists():
        return None
    with path.open(newline="") as f:
        rows = list(csv.DictReader(f))
    return rows[-1] if rows else None


@dataclass
class EpisodeSums:
    """A ``curves.csv`` row in the making: the episode's totals, the schedules at its end."""

    length: int = 0
    reward: float = 0.0
    shaped: float = 0.0
    epsilon: float = 0.0
    r_ate: float = 0.0
    loss: float = 0.0
    updates: int = 0

    def add_loss(self, loss: float) -> None:
        """Count one update's TD loss."""
        self.loss += float(loss)
        self.updates += 1

    def mean_loss(self) -> float:
        """The mean TD loss over the episode's updates (NaN for an episode without one)."""
        return self.loss / self.updates if self.updates else float("nan")


def open_train_recorder(
    out: Path, cfg: TrainConfig, nav: Any, session: int, live: Any = None
) -> Recorder:
    """The session's training log: ``train.mcap``, then ``train.<k>.mcap`` for resumed sessions."""
    name = "train.mcap" if session == 1 else f"train.{session - 1}.mcap"
    meta = {"config": cfg.to_dict(), "seed": str(cfg.seed), "session": str(session)}
    return Recorder.for_env(out / name, nav, meta, live=live)
