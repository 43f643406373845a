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
import io
import json
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import AppendLog, atomic_write, write_error
from p3at_mj.recording import Recorder
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.config import TrainConfig, preset_diff

RESUME_MAY_CHANGE = ("total_steps", "schedule_steps")
"""The configuration fields a resumed run may change (a longer run keeps its schedules)."""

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
    """Drop the rows written after the checkpoint being resumed (they will be written again).

    The file is replaced atomically: a failed write (a full disk) leaves it as it was.
    """
    rows: list[dict[str, str]] = []
    if path.exists():
        with path.open(newline="") as f:
            rows = [r for r in csv.DictReader(f) if keep(r)]
    text = _csv_text(fields, rows, header=True)
    atomic_write(path, lambda tmp: tmp.write_bytes(text), path.name)


def _csv_text(fields: tuple[str, ...], rows: Iterable[dict[str, Any]], header: bool) -> bytes:
    """Rows (and the header) as the bytes ``csv.DictWriter`` writes to a file."""
    buffer = io.StringIO(newline="")
    writer = csv.DictWriter(buffer, fieldnames=fields)
    if header:
        writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue().encode()


class CsvLog:
    """A CSV log of rows, each written to the file whole (``curves.csv``, ``validation.csv``).

    A row goes to the file as it is written; a write that fails (a full disk) leaves no part of
    the row and raises :class:`~p3at_mj.errors.WriteError` naming the file.

    Args:
        path: The file.
        fields: Its columns.
        fresh: Start the file anew with its header; else append to it.
    """

    def __init__(self, path: Path, fields: tuple[str, ...], fresh: bool) -> None:
        self.fields = fields
        if fresh:
            header = _csv_text(fields, [], header=True)
            atomic_write(path, lambda tmp: tmp.write_bytes(header), path.name)
        self._file = AppendLog(path, f"a row of {path.name}")

    def write(self, row: dict[str, Any]) -> None:
        """Append a row (floats in their shortest exact form)."""
        exact = {k: _exact(v) for k, v in row.items()}
        self._file.append(_csv_text(self.fields, [exact], header=False))

    def flush(self) -> None:
        """Nothing to do: every row is in the file once :meth:`write` returns."""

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
        InputError: When the run directory holds no checkpoint, or one of another run
            (:func:`resume_checkpoint`).
        FileFormatError: When the checkpoint cannot be read.
    """
    cfg = resume_checkpoint(out).config
    if total_steps is None or total_steps == cfg.total_steps:
        return cfg
    # The schedules keep the horizon the run started with, so the curve goes on unchanged.
    return cfg.replace(
        total_steps=total_steps, schedule_steps=cfg.schedule_steps or cfg.total_steps
    )


def resume_checkpoint(out: str | Path, cfg: TrainConfig | None = None) -> Checkpoint:
    """The ``last.pt`` a run in ``out`` continues from, checked to be that run's.

    The folder's ``config.json`` (written when each session starts) names the run it holds; a
    checkpoint whose configuration or seed differs from it (another run's ``last.pt`` copied in)
    is refused, and so is one whose configuration differs from ``cfg``, the one the run is
    continued with. Only :data:`RESUME_MAY_CHANGE` may differ.

    Raises:
        InputError: No checkpoint, a checkpoint of another run, or of another configuration.
        FileFormatError: The checkpoint or ``config.json`` cannot be read.
    """
    last = Path(out) / "last.pt"
    if not last.is_file():
        raise InputError(f"--resume: no checkpoint {last}")
    ckpt = Checkpoint.load_resumable(last)
    if cfg is not None:
        changed = sorted(_differing(ckpt.config, cfg))
        if changed:
            raise InputError(
                f"--resume: the configuration differs from the saved one in {', '.join(changed)}"
            )
    saved = Path(out) / "config.json"
    if not saved.is_file():
        return ckpt
    try:
        folder = TrainConfig.from_dict(json.loads(saved.read_text()))
    except (OSError, ValueError) as exc:
        reason = (str(exc).splitlines() or [type(exc).__name__])[0]
        raise FileFormatError(saved, "config", saved.name, f"cannot be read ({reason})") from None
    other = _differing(folder, ckpt.config)
    if other:
        shown = ", ".join(
            f"{k} {a!r} in config.json, {b!r} in last.pt" for k, (a, b) in other.items()
        )
        raise InputError(f"--resume: {last} is not the checkpoint of the run in {out} ({shown})")
    return ckpt


def _differing(a: TrainConfig, b: TrainConfig) -> dict[str, tuple[Any, Any]]:
    """The fields two configurations of one run must not differ in, where they do."""
    return {k: v for k, v in preset_diff(a, b).items() if k not in RESUME_MAY_CHANGE}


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
) -> TrainLog:
    """The session's training log: ``train.mcap``, then ``train.<k>.mcap`` for resumed sessions."""
    name = "train.mcap" if session == 1 else f"train.{session - 1}.mcap"
    meta = {"config": cfg.to_dict(), "seed": str(cfg.seed), "session": str(session)}
    return TrainLog(Recorder.for_env(out / name, nav, meta, live=live), out / name)


class TrainLog:
    """A session's :class:`~p3at_mj.recording.Recorder`, its write failures one clear error.

    Every method is the recorder's; an ``OSError`` or the MCAP writer's ``RuntimeError`` (a full
    disk) becomes a :class:`~p3at_mj.errors.WriteError` naming the file.

    Args:
        recorder: The recorder.
        path: Its file.
    """

    def __init__(self, recorder: Recorder, path: Path) -> None:
        self.recorder, self.path = recorder, path

    def __getattr__(self, name: str) -> Any:
        method = getattr(self.recorder, name)
        if not callable(method):
            return method

        def guarded(*args: Any, **kwargs: Any) -> Any:
            try:
                return method(*args, **kwargs)
            except (OSError, RuntimeError) as exc:
                raise write_error(self.path, "the training log", exc) from None

        return guarded
