"""Reading a recording back: :func:`read_summary`, for ``p3at log`` (:mod:`p3at_mj.recording.cli`).

:func:`read_summary` scans one file (channels, counts, time span, metadata, attachments and one
:class:`~p3at_mj.recording.schemas.EpisodeSummary` per episode, taken from the ``/episode`` end
lines or, for an episode with no end line, recomputed from ``/tf``). A file whose writer was
killed ends inside a record, without the summary section: it is read up to its last complete
record, and the summary says so.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

import numpy as np
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Log_pb2 import Log
from mcap.exceptions import InvalidMagic
from mcap.records import Attachment, Channel, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import StreamReader

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording.schemas import (
    BASE_FRAME,
    TOPIC_EPISODE,
    TOPIC_TF,
    EpisodeSummary,
    parse_tokens,
)
from p3at_mj.trajectory import path_length as _path_length
from p3at_mj.trajectory import turning_points as _turning_points


@dataclass
class ChannelSummary:
    """One channel of a log.

    Attributes:
        topic: Topic name.
        schema: Schema name (``foxglove.LaserScan``, ``p3at.Step``, ...).
        encoding: Message encoding (``protobuf``, ``json``).
        count: Messages on it.
    """

    topic: str
    schema: str
    encoding: str
    count: int = 0


@dataclass
class LogSummary:
    """What :func:`read_summary` found in one MCAP file.

    Attributes:
        path: The file.
        size_bytes: Its size.
        complete: Whether it ends with a footer (was closed properly).
        channels: Channels in order of registration.
        message_count: Messages in all channels.
        start_ns: Earliest log time (ns); 0 for no message.
        end_ns: Latest log time (ns).
        time_ordered: Whether log time never decreased through the file.
        metadata: Metadata record name -> key/value pairs.
        attachments: Attachment names.
        episodes: Episodes in order of their end (or start, for incomplete ones).
        error: For a file that was not closed, what stopped the scan.
        read_bytes: Bytes up to the end of the last complete record read.
    """

    path: Path
    size_bytes: int
    complete: bool
    channels: list[ChannelSummary]
    message_count: int
    start_ns: int
    end_ns: int
    time_ordered: bool
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)
    attachments: list[str] = field(default_factory=list)
    episodes: list[EpisodeSummary] = field(default_factory=list)
    error: str | None = None
    read_bytes: int = 0

    @property
    def truncated(self) -> bool:
        """Whether the file ends before its footer (the writer was killed)."""
        return not self.complete


def _opt_float(fields: Mapping[str, str], key: str) -> float | None:
    try:
        return float(fields[key])
    except (KeyError, ValueError):
        return None


def _opt_int(fields: Mapping[str, str], key: str) -> int | None:
    value = _opt_float(fields, key)
    return None if value is None or not math.isfinite(value) else int(value)


class _EpisodeScan:
    """Turns the ``/episode`` lines and ``/tf`` poses of a file into episode summaries."""

    def __init__(self) -> None:
        self.episodes: list[EpisodeSummary] = []
        self.open: dict[str, str] | None = None
        self.open_ns = 0
        self.last_ns = 0
        self.xs: list[float] = []
        self.ys: list[float] = []

    def line(self, text: str, t_ns: int) -> None:
        kind, fields = parse_tokens(text)
        if kind in ("start", "continue"):
            self.flush()
            self.open, self.open_ns, self.last_ns = fields, t_ns, t_ns
            self.xs, self.ys = [], []
            if kind == "continue" and "t0" in fields:
                self.open_ns = round(float(fields["t0"]) * 1e9)
        elif kind == "end":
            t0 = _opt_float(fields, "t0")
            self.episodes.append(
                EpisodeSummary(
                    episode=_opt_int(fields, "episode") or 0,
                    world=fields.get("world", "?"),
                    outcome=fields.get("outcome", "?"),
                    steps=_opt_int(fields, "steps") or 0,
                    reward=_opt_float(fields, "reward"),
                    path_length=_opt_float(fields, "path_length"),
                    turning_points=_opt_int(fields, "turning_points"),
                    start_s=t0 if t0 is not None else self.open_ns * 1e-9,
                    end_s=t_ns * 1e-9,
                )
            )
            self.open = None

    def pose(self, data: bytes, t_ns: int) -> None:
        if self.open is None:
            return
        tf = FrameTransform.FromString(data)
        if tf.child_frame_id == BASE_FRAME:
            self.xs.append(tf.translation.x)
            self.ys.append(tf.translation.y)
            self.last_ns = t_ns

    def flush(self) -> None:
        """Close an episode that has a start line but no end line (recomputed from ``/tf``)."""
        if self.open is None:
            return
        fields = self.open
        self.open = None
        xy = np.column_stack([self.xs, self.ys]) if self.xs else np.zeros((0, 2))
        self.episodes.append(
            EpisodeSummary(
                episode=_opt_int(fields, "episode") or 0,
                world=fields.get("world", "?"),
                outcome="incomplete",
                steps=max(len(self.xs) - 1, 0),
                reward=None,
                path_length=_path_length(xy) if len(xy) >= 2 else None,
                turning_points=_turning_points(xy) if len(xy) >= 2 else None,
                start_s=self.open_ns * 1e-9,
                end_s=self.last_ns * 1e-9,
            )
        )


class _Scan:
    """What :func:`read_summary` collects while it walks the records of one file."""

    def __init__(self) -> None:
        self.schemas: dict[int, str] = {}
        self.channels: dict[int, ChannelSummary] = {}
        self.metadata: dict[str, dict[str, str]] = {}
        self.attachments: list[str] = []
        self.episodes = _EpisodeScan()
        self.count, self.start_ns, self.end_ns, self.last_ns = 0, 0, 0, -1
        self.ordered = True
        self.header = self.complete = False
        self.read_bytes = 0
        self.path = Path()

    def message(self, record: Message) -> None:
        t = record.log_time
        if self.count == 0:
            self.start_ns = self.end_ns = t
        self.start_ns, self.end_ns = min(self.start_ns, t), max(self.end_ns, t)
        self.ordered = self.ordered and t >= self.last_ns
        self.last_ns = t
        self.count += 1
        channel = self.channels.get(record.channel_id)
        if channel is None:
            raise FileFormatError(
                self.path, "channel_id", record.channel_id, "a message on a channel never defined"
            )
        channel.count += 1
        if channel.topic == TOPIC_TF:
            self.episodes.pose(record.data, t)
        elif channel.topic == TOPIC_EPISODE:
            self.episodes.line(Log.FromString(record.data).message, t)

    def record(self, record: object) -> None:
        if isinstance(record, Message):
            self.message(record)
        elif isinstance(record, Channel):
            if record.id not in self.channels:
                schema = self.schemas.get(record.schema_id, "")
                self.channels[record.id] = ChannelSummary(
                    record.topic, schema, record.message_encoding
                )
        elif isinstance(record, Schema):
            self.schemas[record.id] = record.name
        elif isinstance(record, Metadata):
            self.metadata[record.name] = dict(record.metadata)
        elif isinstance(record, Attachment):
            self.attachments.append(record.name)
        elif isinstance(record, Header):
            self.header = True
        elif isinstance(record, Footer):
            self.complete = True

    def walk(self, path: Path, stream: IO[bytes]) -> str | None:
        """Read every record; return what stopped the scan early (``None``: the footer)."""
        self.path = path
        records = iter(StreamReader(stream, record_size_limit=1 << 32).records)
        while True:
            # Only reading the next record may fail on a cut or damaged file; a failure in
            # handling one is this module's own error and propagates.
            try:
                record = next(records)
            except StopIteration:
                return None
            except InvalidMagic as exc:
                stream.seek(0)
                raise FileFormatError(path, "magic", stream.read(8), "not an MCAP file") from exc
            except Exception as exc:  # any decoding failure of the third-party format
                if not self.header:
                    raise FileFormatError(path, "header", str(exc), "corrupt MCAP file") from exc
                return f"{type(exc).__name__}: {exc}".strip(": ")
            self.record(record)
            self.read_bytes = stream.tell()


def read_summary(path: str | Path, *, allow_truncated: bool = True) -> LogSummary:
    """Scan an MCAP file written by a :class:`~p3at_mj.recording.Recorder` (or any).

    A file that ends before its footer (a killed writer) is read up to its last complete record:
    :attr:`LogSummary.complete` is then false, :attr:`LogSummary.error` says what stopped the
    scan and :attr:`LogSummary.read_bytes` how far it got.

    Args:
        path: The file.
        allow_truncated: Summarise the readable part of a file that was not closed instead of
            raising.

    Returns:
        The summary.

    Raises:
        InputError: The file does not exist.
        FileFormatError: The file is not MCAP, its header is unreadable, or (with
            ``allow_truncated=False``) it ends before its footer.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: no such file")
    scan = _Scan()
    with p.open("rb") as stream:
        problem = scan.walk(p, stream)
    if problem is not None and not allow_truncated:
        raise FileFormatError(
            p, f"record after message {scan.count}", problem, "truncated MCAP file (not closed)"
        )
    scan.episodes.flush()
    return LogSummary(
        path=p,
        size_bytes=p.stat().st_size,
        complete=scan.complete,
        channels=list(scan.channels.values()),
        message_count=scan.count,
        start_ns=scan.start_ns,
        end_ns=scan.end_ns,
        time_ordered=scan.ordered,
        metadata=scan.metadata,
        attachments=scan.attachments,
        episodes=scan.episodes.episodes,
        error=problem,
        read_bytes=scan.read_bytes,
    )
