"""The run directory's files besides checkpoints: the CSV logs and the saved configuration.

``curves.csv`` (one row per episode, :data:`EPISODE_FIELDS`), ``validation.csv`` (one row per
validation, :data:`VALIDATION_FIELDS`) and ``validation-early.csv`` (the same columns,
:data:`EARLY_VALIDATION_FILE`) are written by :class:`CsvLog`; a resumed run first cuts
them back to its checkpoint (:func:`rewrite_csv`). :func:`resume_config` reads the configuration a
run was started with. :class:`EpisodeSums` is an episode's row in the making;
:func:`open_train_recorder` names each session's training log (:class:`TrainRecorder`) and
gives it the run's time origin; :class:`ValidationRecording` is the log's view of a validation,
which records the episodes on its first worlds in full.
"""

from __future__ import annotations

import csv
import io
import json
import time
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import AppendLog, atomic_write
from p3at_mj.recording import Recorder
from p3at_mj.recording.checked import CheckedRecorder
from p3at_mj.recording.reader import read_time_origin
from p3at_mj.worlds.world import World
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
    ckpt = resume_checkpoint(out)
    cfg = ckpt.config
    made = ckpt.counters.step if ckpt.counters is not None else 0
    if total_steps is not None and total_steps < made:
        raise InputError(
            f"--total-steps {total_steps} is below the {made} steps the run in {out} has made; "
            "a resumed run can only go on"
        )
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


def run_start_ns() -> int:
    """The wall clock (ns since the epoch) a new run's logs count simulated time from."""
    return time.time_ns()


def open_train_recorder(
    out: Path,
    cfg: TrainConfig,
    nav: Any,
    session: int,
    live: Any = None,
    time_origin_ns: int | None = None,
) -> TrainLog:
    """The session's training log: ``train.mcap``, then ``train.<k>.mcap`` for resumed sessions.

    Its log time is the run's start on the wall clock (or ``time_origin_ns``: 0 for simulated
    time) plus simulated time (``env steps x control period``): a resumed session takes the first
    session's start from ``train.mcap``, so that all of a run's logs share one timeline.
    """
    name = "train.mcap" if session == 1 else f"train.{session - 1}.mcap"
    meta = {"config": cfg.to_dict(), "seed": str(cfg.seed), "session": str(session)}
    origin = time_origin_ns if session == 1 else read_time_origin(out / "train.mcap")
    origin_ns = run_start_ns() if origin is None else origin
    rec = TrainRecorder.for_env(out / name, nav, meta, live=live, time_origin_ns=origin_ns)
    rec.validation_worlds = VALIDATION_RECORDED if cfg.record_every > 0 else 0
    return TrainLog(rec, out / name)


class TrainRecorder(Recorder):
    """A training run's log: a :class:`~p3at_mj.recording.Recorder` with the run's messages.

    :attr:`validation_worlds` is how many of the first validation worlds each validation
    records in full (none unless set).
    """

    validation_worlds = 0

    def log_episode(self, row: Mapping[str, Any], recorded: bool, t: float) -> None:
        """An episode's ``/train`` message: its ``curves.csv`` row's numbers and two flags.

        Args:
            row: The episode's ``curves.csv`` row.
            recorded: Whether the log holds the episode in full.
            t: Simulated time (s) of the episode's end.
        """
        scalars = {k: v for k, v in row.items() if k not in ("world_id", "outcome")}
        flags = {"success": int(row["outcome"] == "success"), "recorded": int(recorded)}
        self.log_train(scalars | flags, t=t)


VALIDATION_RECORDED = 2
"""Validation worlds (the first ones, the same at every validation) whose episodes the training
log records in full."""


class ValidationRecording:
    """The training log's view for one validation: the episodes on its first worlds, labelled.

    Their ``/episode`` lines read ``kind=validation step=<env steps>``, so that a viewer's log
    search finds the agent's greedy drive on the same world at every validation. The episodes
    take simulated time on the log's clock (the ``/train`` messages after them are stamped no
    earlier); they do not touch the run.

    Args:
        recorder: The training log.
        step: The env steps at the validation.
        worlds: How many of the first validation worlds are recorded.
    """

    def __init__(self, recorder: Recorder | TrainLog, step: int, worlds: int) -> None:
        self.recorder = recorder
        self.step = step
        self.worlds = worlds
        self._on = False

    def begin_episode(self, world: World, episode: int) -> None:
        """Start validation episode ``episode``: recorded when it is on one of the first worlds."""
        self._on = episode < self.worlds
        if self._on:
            label = {"kind": "validation", "step": self.step}
            self.recorder.begin_episode(world, episode, label=label)

    def log_step(self, pose: Any, ranges: Any, step_info: Mapping[str, Any]) -> None:
        """Log a step of a recorded episode."""
        if self._on:
            self.recorder.log_step(pose, ranges, step_info)

    def end_episode(self, outcome: str, steps: int, reward: float) -> None:
        """End a recorded episode."""
        if self._on:
            self.recorder.end_episode(outcome, steps, reward)
            self._on = False


class TrainLog(CheckedRecorder):
    """A session's :class:`TrainRecorder`, its write failures one clear error.

    A :class:`~p3at_mj.recording.checked.CheckedRecorder` naming "the training log": an
    ``OSError`` or the MCAP writer's ``RuntimeError`` (a full disk) becomes a
    :class:`~p3at_mj.errors.WriteError` naming the file, and the file is left truncated.

    Args:
        recorder: The recorder.
        path: Its file.
    """

    def __init__(self, recorder: TrainRecorder, path: Path) -> None:
        super().__init__(recorder, path, "the training log")
        self.train_recorder = recorder

    def validation(self, step: int) -> ValidationRecording:
        """The log's view for the validation at env step ``step``, its writes guarded as well."""
        return ValidationRecording(self, step, self.train_recorder.validation_worlds)
