"""Reading a recording back: :func:`read_summary`, for ``p3at log`` (:mod:`p3at_mj.recording.cli`).

:func:`read_summary` scans one file (channels, counts, time span, metadata, attachments and one
:class:`~p3at_mj.recording.schemas.EpisodeSummary` per episode, taken from the ``/episode`` end
lines or, for an episode with no end line, recomputed from ``/tf``). A file whose writer was
killed ends inside a record, without the summary section: it is read up to its last complete
record, and the summary says it is truncated. A file that ends as its writer closed it (the MCAP
magic at its end) but holds a record that cannot be read is damaged instead (``corrupt``): the
bytes were changed after it was written, and ``mcap recover`` or a copy of the file is the fix,
not waiting for a writer.

Times: a recorder's log time is a time origin (the wall clock at the run's start, written as
``time_origin_ns`` in the ``p3at.recorder`` record) plus simulated time; the episode times here
are simulated time.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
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

MCAP_MAGIC = b"\x89MCAP0\r\n"
"""The bytes an MCAP file begins and, once its writer has closed it, ends with."""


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
        complete: Whether every record was read, through the footer.
        channels: Channels in order of registration.
        message_count: Messages in all channels.
        start_ns: Earliest log time (ns); 0 for no message.
        end_ns: Latest log time (ns).
        time_ordered: Whether log time never decreased through the file.
        metadata: Metadata record name -> key/value pairs.
        attachments: Attachment names.
        episodes: Episodes in order of their end (or start, for incomplete ones).
        error: For a file that was not read to its footer, what stopped the scan.
        read_bytes: Bytes up to the end of the last complete record read.
        closed: Whether the file ends with the MCAP magic, as a writer leaves it at close.
        time_origin_ns: The log time of simulated time 0 (the ``p3at.recorder`` record's
            ``time_origin_ns``; 0 for logs without one).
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
    closed: bool = True
    time_origin_ns: int = 0

    @property
    def truncated(self) -> bool:
        """Whether the file ends before its footer (the writer was killed)."""
        return not self.complete and not self.closed

    @property
    def corrupt(self) -> bool:
        """Whether a closed file holds a record that cannot be read (damaged after writing)."""
        return not self.complete and self.closed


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
        self.origin_ns = 0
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
                self.open_ns = self.origin_ns + round(float(fields["t0"]) * 1e9)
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
                    start_s=t0 if t0 is not None else self.sim_s(self.open_ns),
                    end_s=self.sim_s(t_ns),
                )
            )
            self.open = None

    def sim_s(self, t_ns: int) -> float:
        """The simulated time (s) of log time ``t_ns``."""
        return (t_ns - self.origin_ns) * 1e-9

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
                start_s=self.sim_s(self.open_ns),
                end_s=self.sim_s(self.last_ns),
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
            origin = record.metadata.get("time_origin_ns")
            if record.name == "p3at.recorder" and origin is not None and origin.isdigit():
                self.episodes.origin_ns = int(origin)
        elif isinstance(record, Attachment):
            self.attachments.append(record.name)
        elif isinstance(record, Header):
            self.header = True
        elif isinstance(record, Footer):
            self.complete = True

    def walk(self, path: Path, stream: IO[bytes]) -> str | None:
        """Read every record; return what stopped the scan early (``None``: the footer)."""
        self.path = path
        return walk_records(path, stream, self._handle)

    def _handle(self, record: object, read_bytes: int) -> None:
        self.record(record)
        self.read_bytes = read_bytes


def walk_records(
    path: Path, stream: IO[bytes], handle: Callable[[object, int], None]
) -> str | None:
    """Hand every readable record of an MCAP stream to ``handle``, up to a cut or damage.

    Args:
        path: The file, for messages.
        stream: Its bytes, from the start.
        handle: Called with each record and the bytes read so far (after it).

    Returns:
        What stopped the walk before the footer (a cut or an unreadable record), or None.

    Raises:
        FileFormatError: Not an MCAP file, or its header is unreadable.
    """
    records = iter(StreamReader(stream, record_size_limit=1 << 32).records)
    header = False
    while True:
        # Only reading the next record may fail on a cut or damaged file; a failure in
        # handling one is the caller's own error and propagates.
        try:
            record = next(records)
        except StopIteration:
            return None
        except InvalidMagic as exc:
            stream.seek(0)
            raise FileFormatError(path, "magic", stream.read(8), "not an MCAP file") from exc
        except Exception as exc:  # any decoding failure of the third-party format
            if not header:
                raise FileFormatError(path, "header", str(exc), "corrupt MCAP file") from exc
            return f"{type(exc).__name__}: {exc}".strip(": ")
        header = header or isinstance(record, Header)
        handle(record, stream.tell())


def read_summary(path: str | Path, *, allow_truncated: bool = True) -> LogSummary:
    """Scan an MCAP file written by a :class:`~p3at_mj.recording.Recorder` (or any).

    A file that ends before its footer (a killed writer) is read up to its last complete record:
    :attr:`LogSummary.complete` is then false, :attr:`LogSummary.error` says what stopped the
    scan and :attr:`LogSummary.read_bytes` how far it got. A file that was closed but holds an
    unreadable record is read the same way and is :attr:`LogSummary.corrupt`, not truncated.

    Args:
        path: The file.
        allow_truncated: Summarise the readable part of a file that cannot be read to its
            footer (truncated or corrupt) instead of raising.

    Returns:
        The summary.

    Raises:
        InputError: The file does not exist, or is a folder.
        FileFormatError: The file is not MCAP, its header is unreadable, or (with
            ``allow_truncated=False``) it cannot be read to its footer.
    """
    p = Path(path)
    if p.is_dir():
        raise InputError(f"{p}: is a folder, not an MCAP file")
    if not p.is_file():
        raise InputError(f"{p}: no such file")
    scan = _Scan()
    with p.open("rb") as stream:
        problem = scan.walk(p, stream)
        closed = ends_with_magic(stream)
    if problem is not None and not allow_truncated:
        what = "corrupt MCAP file (closed, but damaged)" if closed else "truncated MCAP file"
        raise FileFormatError(p, f"record after message {scan.count}", problem, what)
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
        closed=closed,
        time_origin_ns=scan.episodes.origin_ns,
    )


def refuse_repeated_files(paths: Sequence[str | Path]) -> None:
    """Refuse a file given twice (by the same path or two paths to it), which would count twice.

    Args:
        paths: The files, as given.

    Raises:
        InputError: Two of them are the same file (the message names both as given).
    """
    seen: dict[Path, str | Path] = {}
    for path in paths:
        key = Path(path).resolve()
        if key in seen:
            first = seen[key]
            also = "" if str(first) == str(path) else f" (as {first} and {path})"
            raise InputError(f"{path}: the same file is given twice{also}; give each log once")
        seen[key] = path


def read_time_origin(path: str | Path) -> int | None:
    """The ``time_origin_ns`` of a recording's ``p3at.recorder`` record (``None``: none found).

    Reads the file's first records only (each file begins with its metadata), so it is quick on
    a large log, and works on a truncated one.
    """
    p = Path(path)
    if not p.is_file():
        return None
    with p.open("rb") as stream:
        try:
            for record in StreamReader(stream, record_size_limit=1 << 32).records:
                if isinstance(record, Metadata) and record.name == "p3at.recorder":
                    origin = record.metadata.get("time_origin_ns", "")
                    return int(origin) if origin.isdigit() else None
                if not isinstance(record, (Header, Metadata, Schema, Channel)):
                    return None
        except Exception:  # a damaged start: no origin to be had
            return None
    return None


def ends_with_magic(stream: IO[bytes]) -> bool:
    """Whether the file ends with the MCAP magic (its writer wrote the footer and closed it).

    A file that does and still holds an unreadable record was damaged; one that does not was cut.
    """
    stream.seek(0, 2)
    size = stream.tell()
    if size < 2 * len(MCAP_MAGIC):
        return False
    stream.seek(size - len(MCAP_MAGIC))
    return stream.read() == MCAP_MAGIC
