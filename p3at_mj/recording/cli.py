"""The recording package's command-line parts: ``p3at log`` and the ``--live`` options.

``p3at log info FILE...`` prints each file's channels (schema, encoding, message count), time span,
metadata, attachments and episode outcomes; ``p3at log episodes FILE...`` prints one row per
episode (world, steps, outcome, reward, path length, turning points) from the ``/episode`` end
lines, recomputed from ``/tf`` for an episode without one. Give the parts of a rotated recording
in order to list them together. A file whose writer was killed is read up to its last complete
record; both actions say that it was truncated and what they recovered.

:func:`add_live_arguments` and :func:`live_from_args` give ``p3at train`` and ``p3at eval``
their ``--live`` view (:class:`~p3at_mj.recording.sinks.LiveServer`): its port, which episodes,
at what rate and pace, waiting for a viewer and holding until it leaves.
:func:`add_log_time_argument` gives ``p3at eval`` and ``p3at train`` their ``--sim-time``.
"""

from __future__ import annotations

import argparse
import json
import logging
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

from p3at_mj.cli import Subparsers
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording.reader import LogSummary, read_summary, refuse_repeated_files
from p3at_mj.recording.schemas import EpisodeSummary
from p3at_mj.recording.sinks import DEFAULT_PORT, DEFAULT_RATE_HZ, LiveServer

log = logging.getLogger(__name__)

DESCRIPTION = (
    "Summarise MCAP logs written by p3at (p3at eval --mcap, p3at train): their channels, "
    "metadata and episodes. Give the parts of a rotated recording together, in order; a file "
    "whose writer was killed is read up to its last complete record."
)
"""The help text of ``p3at log`` (plain text: argparse prints it as it is)."""


def register(subparsers: Subparsers, name: str, help_text: str) -> None:
    """Add the ``log`` subcommand and its actions to the ``p3at`` parser.

    Args:
        subparsers: The ``p3at`` subparsers.
        name: The subcommand name (``log``).
        help_text: One-line help.
    """
    parser = subparsers.add_parser(name, help=help_text, description=DESCRIPTION)
    actions = parser.add_subparsers(dest="log_action", metavar="ACTION", required=True)
    for action, text, func in (
        ("info", "channels, counts, time span and episodes of each file", _info),
        ("episodes", "one row per episode: world, steps, outcome, reward, path", _episodes),
    ):
        sub = actions.add_parser(action, help=text, description=text)
        sub.add_argument("files", nargs="+", type=Path, metavar="FILE", help="MCAP log(s)")
        sub.add_argument("--json", action="store_true", help="print JSON instead of a table")
        sub.set_defaults(func=func)


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    widths = [
        max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(header)
    ]
    right = [all(_numeric(r[i]) for r in rows) and bool(rows) for i in range(len(header))]

    def fmt(cells: Sequence[str]) -> str:
        parts = [
            c.rjust(w) if r else c.ljust(w) for c, w, r in zip(cells, widths, right, strict=True)
        ]
        return "  ".join(parts).rstrip()

    return [fmt(header), fmt(["-" * w for w in widths]), *(fmt(r) for r in rows)]


def _numeric(text: str) -> bool:
    if text == "-":
        return True
    try:
        float(text)
    except ValueError:
        return False
    return True


def _num(value: float | int | None, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def _size(n: int) -> str:
    for unit in ("B", "KiB", "MiB", "GiB"):
        if n < 1024 or unit == "GiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024  # type: ignore[assignment]
    return f"{n} B"  # pragma: no cover


def _outcomes(episodes: Sequence[EpisodeSummary]) -> str:
    counts = Counter(e.outcome for e in episodes)
    return ", ".join(f"{k} {v}" for k, v in sorted(counts.items(), key=lambda kv: (-kv[1], kv[0])))


def _read_all(args: argparse.Namespace) -> list[LogSummary]:
    """Read every file given; refuse one given twice and a damaged one with nothing readable.

    Raises:
        InputError: A file is missing, a folder, or given twice.
        FileFormatError: A file is not MCAP, or is corrupt (closed, then damaged) before its
            first message.
    """
    refuse_repeated_files(args.files)
    summaries = [read_summary(f) for f in args.files]
    for s in summaries:
        if s.corrupt and s.message_count == 0:
            raise FileFormatError(
                s.path,
                "record after message 0",
                s.error,
                "corrupt MCAP file (closed, but damaged before its first message): "
                "no message could be read",
            )
    for s in summaries:
        if not s.complete:
            log.warning("%s", truncation_note(s))
    return summaries


def truncation_note(summary: LogSummary) -> str:
    """What a file read short of its footer lost and what was recovered from it, in one line.

    Args:
        summary: What :func:`~p3at_mj.recording.read_summary` found in a truncated file (its
            writer did not close it) or a corrupt one (closed, then damaged).

    Returns:
        The line.
    """
    s = summary
    done = sum(e.outcome != "incomplete" for e in s.episodes)
    what = (
        "corrupt (its writer closed it, but a record cannot be read: the file was damaged "
        "after it was written)"
        if s.corrupt
        else "truncated (the writer did not close it)"
    )
    if s.message_count == 0:
        return (
            f"{s.path}: {what}: no message could be read (the first {s.read_bytes} of"
            f" {s.size_bytes} bytes hold none; the rest: {s.error})"
        )
    end = (s.end_ns - s.time_origin_ns) * 1e-9
    return (
        f"{s.path}: {what}: recovered {s.message_count} messages and {done} complete episodes"
        f" up to {end:.3f} s of sim time, from the first {s.read_bytes} of {s.size_bytes} bytes"
        f" (the rest: {s.error})"
    )


def info_lines(summary: LogSummary) -> list[str]:
    """The ``p3at log info`` text of one file.

    Args:
        summary: What :func:`~p3at_mj.recording.read_summary` found.

    Returns:
        The lines to print.
    """
    s = summary
    start = (s.start_ns - s.time_origin_ns) * 1e-9
    end = (s.end_ns - s.time_origin_ns) * 1e-9
    state = "complete" if s.complete else "CORRUPT" if s.corrupt else "TRUNCATED"
    origin = ""
    if s.time_origin_ns:
        when = datetime.fromtimestamp(s.time_origin_ns * 1e-9, tz=UTC)
        origin = f", log time from {when.isoformat(timespec='seconds')}"
    span = (
        f"{start:.3f} s .. {end:.3f} s ({end - start:.3f} s of sim time"
        + origin
        + ("" if s.time_ordered else ", log time DECREASES somewhere")
        + ")"
        if s.message_count
        else f"- (no message{origin})"
    )
    lines = [
        f"file:        {s.path} ({_size(s.size_bytes)}, {state})",
        *([f"recovered:   {truncation_note(s)}"] if not s.complete else []),
        f"time:        {span}",
        f"messages:    {s.message_count}",
        "",
    ]
    rows = [[c.topic, c.schema, c.encoding, str(c.count)] for c in s.channels]
    lines += _table(["channel", "schema", "encoding", "messages"], rows)
    lines.append("")
    for name, data in s.metadata.items():
        keys = ", ".join(sorted(data))
        lines.append(f"metadata:    {name}: {keys if len(keys) <= 70 else keys[:67] + '...'}")
    if s.attachments:
        lines.append(f"attachments: {', '.join(s.attachments)}")
    detail = f" ({_outcomes(s.episodes)})" if s.episodes else ""
    lines.append(f"episodes:    {len(s.episodes)}{detail}")
    return lines


def episode_rows(episodes: Sequence[EpisodeSummary]) -> list[list[str]]:
    """Table rows of ``p3at log episodes``."""
    return [
        [
            str(e.episode),
            e.world,
            str(e.steps),
            e.outcome,
            _num(e.reward, ".3f"),
            _num(e.path_length, ".3f"),
            _num(e.turning_points, "d"),
            f"{e.start_s:.1f}",
        ]
        for e in episodes
    ]


EPISODE_HEADER = ("episode", "world", "steps", "outcome", "reward", "path_m", "turns", "t0_s")


def _info(args: argparse.Namespace) -> int:
    summaries = _read_all(args)
    if args.json:
        print(json.dumps([asdict(s) for s in summaries], default=str, indent=1))
        return 0
    for i, s in enumerate(summaries):
        if i:
            print()
        print("\n".join(info_lines(s)))
    return 0


def _episodes(args: argparse.Namespace) -> int:
    summaries = _read_all(args)
    episodes = _merge([e for s in summaries for e in s.episodes])
    if args.json:
        print(json.dumps([asdict(e) for e in episodes], indent=1))
        return 0
    print("\n".join(_table(EPISODE_HEADER, episode_rows(episodes))))
    return 0


def _merge(episodes: Sequence[EpisodeSummary]) -> list[EpisodeSummary]:
    """Drop the ``incomplete`` part of an episode that a later file (rotation) completes."""
    done = {
        (e.episode, e.world, round(e.start_s, 6)) for e in episodes if e.outcome != "incomplete"
    }
    return [
        e
        for e in episodes
        if e.outcome != "incomplete" or (e.episode, e.world, round(e.start_s, 6)) not in done
    ]


def add_live_arguments(parser: Any, what: str, speed: float | None = None) -> None:
    """Add the ``--live`` options (port, episodes, rate, pace, waiting, holding) to a parser.

    Args:
        parser: An ``argparse`` parser.
        what: What is shown (``training``, ``the evaluation``), for the help text.
        speed: The default ``--live-speed`` (``None``: unpaced).
    """
    parser.add_argument(
        "--live",
        action="store_true",
        help=f"show {what} live in Foxglove or Lichtblick (Open connection -> Foxglove "
        f"WebSocket, ws://localhost:{DEFAULT_PORT})",
    )
    parser.add_argument(
        "--live-port",
        type=int,
        default=DEFAULT_PORT,
        help=f"port of --live (default {DEFAULT_PORT})",
    )
    parser.add_argument(
        "--live-every",
        type=int,
        default=1,
        metavar="N",
        help="with --live, send every N-th episode while a viewer is connected",
    )
    parser.add_argument(
        "--live-rate",
        type=float,
        default=DEFAULT_RATE_HZ,
        metavar="HZ",
        help=f"with --live, send at most HZ steps a second (default {DEFAULT_RATE_HZ:g}; "
        "the log file gets every step)",
    )
    shown = "as fast as it runs" if speed is None else f"{speed:g}"
    parser.add_argument(
        "--live-speed",
        type=float,
        default=speed,
        metavar="X",
        help="with --live, show X seconds of simulated time per second while a viewer is "
        f"connected (1: real time; 0: as fast as it runs; default {shown})",
    )
    parser.add_argument(
        "--live-wait",
        action="store_true",
        help="with --live, wait for a viewer to connect before starting",
    )
    parser.add_argument(
        "--live-hold",
        action="store_true",
        help="with --live, keep the server up at the end until the viewer disconnects",
    )
    names = ("live_port", "live_every", "live_rate", "live_speed", "live_wait", "live_hold")
    parser.set_defaults(live_defaults={n: parser.get_default(n) for n in names})


def live_from_args(args: Any) -> LiveServer | None:
    """The server the ``--live`` arguments ask for (started), or None without ``--live``.

    With ``--live-wait`` it returns once a viewer has subscribed.

    Raises:
        InputError: A ``--live-*`` option without ``--live``, a port outside 0..65535, an
            ``--live-every`` below 1, a ``--live-rate`` that is not positive, or a negative
            ``--live-speed``.
    """
    if not getattr(args, "live", False):
        given = [
            "--" + name.replace("_", "-")
            for name, default in getattr(args, "live_defaults", {}).items()
            if getattr(args, name, default) != default
        ]
        if given:
            verb = "applies" if len(given) == 1 else "apply"
            raise InputError(f"{', '.join(given)} {verb} only with --live")
        return None
    if not 0 <= args.live_port <= 65535:
        raise InputError(f"--live-port must be 0..65535, got {args.live_port}")
    if args.live_every < 1:
        raise InputError(f"--live-every must be 1 or more, got {args.live_every}")
    rate = getattr(args, "live_rate", DEFAULT_RATE_HZ)
    if not rate > 0:
        raise InputError(f"--live-rate must be positive, got {rate}")
    speed = getattr(args, "live_speed", None)
    if speed is not None and speed < 0:
        raise InputError(f"--live-speed must be 0 or more, got {speed}")
    server = LiveServer(
        port=args.live_port,
        every=args.live_every,
        max_rate_hz=rate,
        speed=speed or None,
        hold=getattr(args, "live_hold", False),
    )
    if getattr(args, "live_wait", False):
        try:
            server.wait_for_viewer()
        except BaseException:
            server.hold = False
            server.close()
            raise
    return server


def add_log_time_argument(parser: Any, resumed: str | None = None) -> None:
    """Add ``--sim-time``: log times from 0 instead of the wall clock at the run's start.

    Args:
        parser: The command's parser.
        resumed: What a resumed run does with the option, added to its help (None: nothing).
    """
    parser.add_argument(
        "--sim-time",
        action="store_true",
        help="stamp the log with simulated time from 0 (default: the wall clock at the start "
        "plus simulated time, so that a viewer shows the date of the run)"
        + (f"; {resumed}" if resumed else ""),
    )


def time_origin_from_args(args: Any) -> int | None:
    """The recorder's ``time_origin_ns`` the arguments ask for (``None``: the wall clock)."""
    return 0 if getattr(args, "sim_time", False) else None
