"""The live view: a recording's channels served over Foxglove's WebSocket protocol.

:class:`LiveServer` starts the ``foxglove-sdk`` WebSocket server (``ws://localhost:8765`` by
default; Foxglove and Lichtblick connect to it with *Open connection -> Foxglove WebSocket*) in
its own SDK context and advertises every recorder topic with the same schemas as the MCAP files.
A :class:`~p3at_mj.recording.writer.Recorder` given a server sends it each message as it writes
it. The server costs nothing while no client is subscribed: :attr:`LiveServer.active` is then
false and the recorder builds no message for it. A client that subscribes late gets the current
scene (``/world`` and the ``base_link -> lidar`` transform) with the next message, because those
are otherwise only sent when they change.

A viewer draws a few dozen frames a second, while an evaluation runs thousands of steps a
second: the per-step messages (``/tf``, ``/lidar``, ``/rays``, ``/step``) go to the live view at
most ``max_rate_hz`` times a (wall-clock) second, the latest step each time, with the path
driven since the last one sent (so the drawn path has no gaps). Everything else (the scene,
episode lines, training scalars) is sent in full; the MCAP file always gets every step.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import Any

from p3at_mj.errors import InputError
from p3at_mj.recording.schemas import JSON_TOPICS, PROTO_TOPICS, schema_record

log = logging.getLogger(__name__)

DEFAULT_PORT = 8765
"""The port Foxglove and Lichtblick try first for a WebSocket connection."""

DEFAULT_RATE_HZ = 60.0
"""Steps a second sent to a viewer by default: about the rate a viewer draws at."""


class LiveServer:
    """A Foxglove WebSocket server carrying the recorder's topics.

    Args:
        port: TCP port (0: any free port; :attr:`port` tells which).
        host: Interface to listen on (loopback by default: nothing is exposed to the network).
        every: A training run sends every ``every``-th episode while a client is subscribed.
        max_rate_hz: Most steps sent per wall-clock second (``None``: every step).

    Raises:
        InputError: ``every`` is below 1, ``max_rate_hz`` is not positive, or the server cannot
            listen on the port.
    """

    def __init__(
        self,
        port: int = DEFAULT_PORT,
        host: str = "127.0.0.1",
        every: int = 1,
        max_rate_hz: float | None = DEFAULT_RATE_HZ,
    ) -> None:
        import foxglove
        from foxglove.websocket import ServerListener, WebSocketServer

        if every < 1:
            raise InputError(f"--live-every must be at least 1, got {every}")
        if max_rate_hz is not None and not max_rate_hz > 0:
            raise InputError(f"--live-rate must be positive, got {max_rate_hz}")
        self.every = int(every)
        self._period = 0.0 if max_rate_hz is None else 1.0 / max_rate_hz
        self._next_step = 0.0
        self._context = foxglove.Context()
        self._channels: dict[str, Any] = {}
        for topic in (*PROTO_TOPICS, *JSON_TOPICS):
            name, encoding, data, message_encoding = schema_record(topic)
            schema = foxglove.Schema(name=name, encoding=encoding, data=data)
            channel = foxglove.Channel(
                topic, schema=schema, message_encoding=message_encoding, context=self._context
            )
            self._channels[topic] = channel.base  # log() of bytes, without the wrapper's checks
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

    def send(self, batch: list[tuple[str, bytes]], t_ns: int) -> None:
        """Send messages of one log time to the subscribed clients."""
        channels = self._channels
        for topic, data in batch:
            channels[topic].log(data, t_ns)

    def close(self) -> None:
        """Stop the server (idempotent)."""
        server, self._server = self._server, None
        if server is not None:
            server.stop()


def add_live_arguments(parser: Any, what: str) -> None:
    """Add ``--live``, ``--live-port``, ``--live-every`` and ``--live-rate`` to a parser.

    Args:
        parser: An ``argparse`` parser.
        what: What is shown (``training``, ``the evaluation``), for the help text.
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
        help="with --live, send every N-th training episode while a viewer is connected",
    )
    parser.add_argument(
        "--live-rate",
        type=float,
        default=DEFAULT_RATE_HZ,
        metavar="HZ",
        help=f"with --live, send at most HZ steps a second (default {DEFAULT_RATE_HZ:g}; "
        "the log file gets every step)",
    )


def live_from_args(args: Any) -> LiveServer | None:
    """The server the ``--live`` arguments ask for (started), or None without ``--live``."""
    if not getattr(args, "live", False):
        return None
    if not 0 <= args.live_port <= 65535:
        raise InputError(f"--live-port must be 0..65535, got {args.live_port}")
    rate = getattr(args, "live_rate", DEFAULT_RATE_HZ)
    return LiveServer(port=args.live_port, every=args.live_every, max_rate_hz=rate)
