"""Where a recording's messages go: an MCAP file or the live view, both through foxglove-sdk.

A sink takes the serialised messages of one log time (:meth:`Sink.write`) until it is closed
(:meth:`Sink.close`). :class:`McapSink` is one MCAP file; :class:`LiveServer` is the Foxglove
WebSocket server of ``--live``. Each sink has an SDK context of its own, so a file and the live
view can carry different episodes.

Both hand the SDK bytes through its channels' undocumented base object (the public
``Channel.log`` checks each message's type first); :func:`sdk_channel` is the one place that
does so, behind the one check of the installed ``foxglove-sdk`` version
(:data:`SUPPORTED_SDK`).

The live view
-------------
:class:`LiveServer` (``ws://localhost:8765`` by default; Foxglove and Lichtblick connect to it
with *Open connection -> Foxglove WebSocket*) advertises every recorder topic with the same
schemas as the MCAP files. The server costs nothing while no client is subscribed:
:attr:`LiveServer.active` is then false and the recorder builds no message for it. A client
that subscribes late gets the current scene (``/world`` and the ``base_link -> lidar``
transform) with the next message, because those are otherwise only sent when they change.

A viewer draws a few dozen frames a second, while an evaluation runs thousands of steps a
second: the per-step messages (``/tf``, ``/lidar``, ``/rays``, ``/step``) go to the live view at
most ``max_rate_hz`` times a (wall-clock) second, the latest step each time, with the whole
path driven so far. Everything else (the scene, episode lines, training scalars) is sent in
full; the MCAP file always gets every step.

So that a person can follow it, the server can pace the episodes it shows (``speed``: 1 is real
time, simulated seconds per wall-clock second; only while a client is subscribed, so a run with
no viewer is not slowed), :meth:`LiveServer.wait_for_viewer` holds a run back until a viewer
subscribes, and with ``hold`` the server stays up after the run until the viewer disconnects.
"""

from __future__ import annotations

import functools
import importlib.metadata
import logging
import os
import re
import threading
import time
from pathlib import Path
from types import ModuleType
from typing import Any, Protocol

from p3at_mj.errors import InputError, P3atError
from p3at_mj.recording.encoding import Batch
from p3at_mj.recording.schemas import JSON_TOPICS, PROTO_TOPICS, schema_record

log = logging.getLogger(__name__)

SUPPORTED_SDK = "0.30"
"""The ``foxglove-sdk`` release series (major.minor) whose channel internals the sinks use."""

ZSTD_LEVEL = 1
"""Chunk compression level: a little larger files than at zstd's default level 3, for less CPU
time per step (``benchmarks/recorder_overhead.py`` measures the recorder)."""

DEFAULT_PORT = 8765
"""The port Foxglove and Lichtblick try first for a WebSocket connection."""

DEFAULT_RATE_HZ = 60.0
"""Steps a second sent to a viewer by default: about the rate a viewer draws at."""


class UnsupportedSdkError(P3atError):
    """The installed ``foxglove-sdk`` is not the release series the sinks are written for."""


@functools.cache
def sdk() -> ModuleType:
    """The ``foxglove`` module, once its version is checked against :data:`SUPPORTED_SDK`.

    Returns:
        The imported ``foxglove`` package.

    Raises:
        UnsupportedSdkError: Another release series is installed.
    """
    installed = importlib.metadata.version("foxglove-sdk")
    if installed != SUPPORTED_SDK and not installed.startswith(SUPPORTED_SDK + "."):
        raise UnsupportedSdkError(
            f"foxglove-sdk {installed} is installed; p3at-mj's recorder supports "
            f"foxglove-sdk {SUPPORTED_SDK}.* (pip install 'foxglove-sdk=={SUPPORTED_SDK}.*')"
        )
    import foxglove

    return foxglove


SDK_WRITE_LOGGER = "foxglove.log_sink_set"
"""The logger by which foxglove-sdk reports a message its MCAP writer failed to write: the
writer logs the failure (``error logging message: McapError(...)``) rather than raise it."""


class SdkWriteFailures(logging.Filter):
    """Counts the MCAP write failures foxglove-sdk logs, and keeps them off the console.

    A write that fails (a full disk) is reported once, by the caller that sees :attr:`count`
    grow across its call (:class:`~p3at_mj.recording.checked.CheckedRecorder`); the SDK would
    otherwise log one warning for every later message as well. Only failures during such a
    call (:attr:`watching`) are counted and dropped; others reach the log as the SDK wrote them.

    Attributes:
        count: The failures seen so far, in this process.
        last: The last failure as an ``OSError`` (its errno from the SDK's message, when given).
        watching: How many callers are watching now.
    """

    def __init__(self) -> None:
        super().__init__()
        self.count = 0
        self.last = OSError("the MCAP writer failed")
        self.watching = 0

    def filter(self, record: logging.LogRecord) -> bool:
        """Count and drop the SDK's MCAP write errors while watched; let the rest through."""
        message = record.getMessage()
        if not self.watching or "McapError" not in message:
            return True
        self.count += 1
        code = re.search(r"code: (\d+)", message)
        if code is not None:
            self.last = OSError(int(code.group(1)), os.strerror(int(code.group(1))))
        return False


@functools.cache
def sdk_write_failures() -> SdkWriteFailures:
    """The process's one :class:`SdkWriteFailures`, installed on :data:`SDK_WRITE_LOGGER`."""
    failures = SdkWriteFailures()
    logging.getLogger(SDK_WRITE_LOGGER).addFilter(failures)
    return failures


def sdk_channel(topic: str, context: Any) -> Any:
    """The SDK's channel of a recorder topic in ``context``, for bytes and a log time.

    Args:
        topic: One of the recorder's topics (its schema from :func:`schema_record`).
        context: The ``foxglove.Context`` of the sink.

    Returns:
        The channel's base object: ``log(data, log_time_ns)`` without the wrapper's checks.
    """
    foxglove = sdk()
    name, encoding, data, message_encoding = schema_record(topic)
    schema = foxglove.Schema(name=name, encoding=encoding, data=data)
    channel = foxglove.Channel(
        topic, schema=schema, message_encoding=message_encoding, context=context
    )
    return channel.base


class Sink(Protocol):
    """What the recorder writes to."""

    def write(self, batch: Batch, t_ns: int) -> None:
        """Take messages of one log time (ns)."""

    def close(self) -> None:
        """Finish; nothing is written afterwards."""


class McapSink:
    """One MCAP file, written by ``foxglove-sdk``'s writer in an SDK context of its own.

    A channel and its schema are written when its first message is (the SDK writes one schema
    record per distinct schema). The sink remembers which world's scene it holds and which
    worlds it has as attachments, so that each part of a rotated recording stands alone.

    Args:
        path: The file (its folder is created).
        chunk_size: Uncompressed chunk size (bytes); chunks are zstd-compressed at
            :data:`ZSTD_LEVEL`.
        flush_every_s: Write the chunk in progress out when a write finds the last flush this
            many wall-clock seconds old (``None``: only when full).
    """

    def __init__(self, path: Path, chunk_size: int, flush_every_s: float | None) -> None:
        foxglove = sdk()
        from foxglove.mcap import MCAPCompression, MCAPWriteOptions

        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self.context = foxglove.Context()
        options = MCAPWriteOptions(
            compression=MCAPCompression.Zstd,
            compression_level=ZSTD_LEVEL,
            chunk_size=chunk_size,
            compression_threads=0,
        )
        self.writer = foxglove.open_mcap(
            path, allow_overwrite=True, context=self.context, writer_options=options
        )
        self.channels: dict[str, Any] = {}
        self.attached: set[str] = set()
        self.scene_world: str | None = None
        self.messages = 0
        self.opened = self.flushed = time.monotonic()
        self.flush_every_s = flush_every_s

    def channel(self, topic: str) -> Any:
        """The SDK channel of ``topic`` in this file's context, created the first time."""
        channel = self.channels[topic] = sdk_channel(topic, self.context)
        return channel

    def write(self, batch: Batch, t_ns: int) -> None:
        """Add messages; write the chunk out if the last flush is ``flush_every_s`` old."""
        channels = self.channels
        for topic, data in batch:
            channel = channels.get(topic)
            if channel is None:
                channel = self.channel(topic)
            channel.log(data, t_ns)
        self.messages += len(batch)
        if self.flush_every_s is not None:
            now = time.monotonic()
            if now - self.flushed >= self.flush_every_s:
                self.flush(now)

    def write_metadata(self, name: str, data: dict[str, str]) -> None:
        """Add a metadata record."""
        self.writer.write_metadata(name, data)

    def attach(self, name: str, media_type: str, data: bytes, t_ns: int) -> None:
        """Add an attachment (a world's JSON)."""
        self.writer.attach(
            log_time=t_ns, create_time=t_ns, name=name, media_type=media_type, data=data
        )

    def size(self) -> int:
        """Bytes written out so far (up to the last chunk)."""
        return self.path.stat().st_size

    def flush(self, now: float | None = None) -> None:
        """End the chunk in progress and push everything to the operating system."""
        self.writer.flush()
        self.flushed = time.monotonic() if now is None else now

    def close(self) -> None:
        """Write the summary and close the file."""
        self.writer.close()


class LiveServer:
    """A Foxglove WebSocket server carrying the recorder's topics (module docstring).

    Args:
        port: TCP port (0: any free port; :attr:`port` tells which).
        host: Interface to listen on (loopback by default: nothing is exposed to the network).
        every: A training run sends every ``every``-th episode while a client is subscribed.
        max_rate_hz: Most steps sent per wall-clock second (``None``: every step).
        speed: Simulated seconds shown per wall-clock second while a client is subscribed (1:
            real time; ``None``: as fast as the run goes).
        hold: At :meth:`close`, wait until the subscribed viewer disconnects.

    Raises:
        InputError: ``every`` is below 1, ``max_rate_hz`` or ``speed`` is not positive, or the
            server cannot listen on the port.
    """

    def __init__(
        self,
        port: int = DEFAULT_PORT,
        host: str = "127.0.0.1",
        every: int = 1,
        max_rate_hz: float | None = DEFAULT_RATE_HZ,
        speed: float | None = None,
        hold: bool = False,
    ) -> None:
        if every < 1:
            raise InputError(f"--live-every must be at least 1, got {every}")
        if max_rate_hz is not None and not max_rate_hz > 0:
            raise InputError(f"--live-rate must be positive, got {max_rate_hz}")
        if speed is not None and not speed > 0:
            raise InputError(f"--live-speed must be positive, got {speed}")
        self.speed = speed
        self.hold = hold
        self._anchor: tuple[float, int] | None = None
        foxglove = sdk()
        from foxglove.websocket import ServerListener, WebSocketServer

        self.every = int(every)
        self._period = 0.0 if max_rate_hz is None else 1.0 / max_rate_hz
        self._next_step = 0.0
        self._context = foxglove.Context()
        self._channels = {
            topic: sdk_channel(topic, self._context) for topic in (*PROTO_TOPICS, *JSON_TOPICS)
        }
        self._subscriptions = 0
        self._lock = threading.Lock()
        self.rejoined = False
        """Set when a client subscribes: the recorder then resends the scene."""
        server = self

        class _Listener(ServerListener):
            def on_subscribe(self, client: Any, channel: Any) -> None:
                with server._lock:
                    server._subscriptions += 1
                    server.rejoined = True

            def on_unsubscribe(self, client: Any, channel: Any) -> None:
                with server._lock:
                    server._subscriptions = max(server._subscriptions - 1, 0)

        try:
            self._server: WebSocketServer | None = foxglove.start_server(
                name="p3at-mj",
                host=host,
                port=port,
                context=self._context,
                server_listener=_Listener(),
            )
        except Exception as exc:  # the SDK raises its own error type for a busy port
            raise InputError(f"live view: cannot listen on {host}:{port}: {exc}") from exc
        self.host = host
        self.port = int(self._server.port)
        log.info("live view on ws://%s:%d (Foxglove: Open connection)", host, self.port)

    @property
    def url(self) -> str:
        """The address a viewer connects to."""
        return f"ws://{self.host}:{self.port}"

    @property
    def active(self) -> bool:
        """Whether any client is subscribed to any topic."""
        return self._subscriptions > 0

    def wants_episode(self, episode: int) -> bool:
        """Whether a training run should send episode ``episode`` now."""
        return self.active and episode % self.every == 0

    def step_due(self) -> bool:
        """Whether a step's messages go out now (``max_rate_hz``); if so, the next waits."""
        if not self._period:
            return True
        now = time.monotonic()
        if now < self._next_step:
            return False
        self._next_step = now + self._period
        return True

    def pace(self, t_ns: int) -> None:
        """Sleep until log time ``t_ns`` is due at ``speed`` (while a client is subscribed).

        The pace is anchored at the first step shown, and anchored anew after a pause (no client)
        or when the run falls more than a second behind it, so that it never races to catch up.
        """
        if self.speed is None or not self.active:
            self._anchor = None
            return
        now = time.monotonic()
        if self._anchor is None or t_ns < self._anchor[1]:
            self._anchor = (now, t_ns)
            return
        wall, sim = self._anchor
        delay = wall + (t_ns - sim) * 1e-9 / self.speed - now
        if delay > 0:
            time.sleep(delay)
        elif delay < -1.0:
            self._anchor = (now, t_ns)

    def wait_for_viewer(self, poll_s: float = 0.1) -> None:
        """Block until a client subscribes (Ctrl-C stops the wait)."""
        if not self.active:
            log.info("waiting for a viewer on %s (Foxglove: Open connection)", self.url)
        while not self.active:
            time.sleep(poll_s)

    def write(self, batch: Batch, t_ns: int) -> None:
        """Send messages of one log time to the subscribed clients."""
        channels = self._channels
        for topic, data in batch:
            channels[topic].log(data, t_ns)

    def close(self, poll_s: float = 0.2) -> None:
        """Stop the server (idempotent); with ``hold``, once the subscribed viewer has left."""
        if self._server is None:
            return
        try:
            if self.hold and self.active:
                log.info("the run is over; %s stays up until the viewer disconnects", self.url)
                while self.active:
                    time.sleep(poll_s)
        finally:
            server, self._server = self._server, None
            if server is not None:
                server.stop()
