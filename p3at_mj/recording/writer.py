"""Writing a recording: :class:`Recorder`, to an MCAP file, to a live viewer, or both.

One simulation clock gives every message its log time, publish time and header timestamp, in
nanoseconds of simulated time. Log time never decreases, within a file or across rotated files,
and each frame's pose is strictly later than the one before: an episode starts one control
period after the previous one ended, so that the viewer, which keys transforms by time, keeps
both the last pose of an episode and the first of the next.

Topics (schemas in :mod:`p3at_mj.recording.schemas`):

=================  ===========================  ==================================================
topic              schema                       content
=================  ===========================  ==================================================
``/tf``            ``foxglove.FrameTransform``  ``world -> base_link`` every step; ``base_link ->
                                                lidar`` at every episode start
``/lidar``         ``foxglove.LaserScan``       the rays' ranges (m), right (-90 deg) to left, in
                                                the ``lidar`` frame
``/world``         ``foxglove.SceneUpdate``     floor, arena walls, every obstacle in its true
                                                shape, start and goal markers, the A* reference
                                                path, the robot body; sent when the world changes
``/path``          ``foxglove.SceneUpdate``     the driven path: a new line entity per chunk of
                                                ``path_every`` steps, replaced by one whole-path
                                                entity at episode end (O(N) bytes per episode)
``/rays``          ``foxglove.SceneUpdate``     the rays as lines in the ``lidar`` frame, coloured
                                                red (near) to green (far)
``/step``          ``p3at.Step`` (JSON)         episode, step, t, pose and every ``step_info`` key
``/episode``       ``foxglove.Log``             one line at start and one at end of each episode
``/train``         ``p3at.Train`` (JSON)        training scalars, one message per episode
``/validation``    ``p3at.Validation`` (JSON)   validation results during training
=================  ===========================  ==================================================

A channel and its schema are written when the first message on it is (so an evaluation log has
no empty ``/train``), and topics of one schema share one schema record. Every file also holds
metadata records (the ``metadata`` dict given to the recorder plus a ``p3at.recorder`` record)
and one attachment ``<world id>/world.json`` per distinct world.

The ``/episode`` lines are ``key=value`` tokens (``shlex`` quoting), readable in Foxglove's Log
panel and parsed back by :func:`p3at_mj.recording.reader.read_summary`::

    start episode=3 world=medium-00017
    end episode=3 world=medium-00017 outcome=success steps=120 reward=12.5 path_length=8.213
        turning_points=3 t0=31.2 duration=12

Robustness
----------
A Ctrl-C never lands in the middle of an MCAP record: while a recorder is open and SIGINT has
Python's default handler, a ``KeyboardInterrupt`` that arrives during a write is raised right
after it (see :class:`_SigintGuard`), and a signal handler of the application that calls
:meth:`Recorder.close` during a write has the close carried out right after it. :meth:`close` is
idempotent and ends an open episode with outcome ``interrupted``. Writes after ``close`` are
ignored (with one warning), so a trainer may close the recorder from its SIGINT handler and let
the current step finish.

A process killed without a chance to close (SIGKILL, power loss) leaves its current file without
a summary, but not empty: steps reach the MCAP writer in batches (:data:`STEP_BATCH` steps,
or ``flush_every_s / 2`` seconds) and the chunk in progress is written out every
``flush_every_s`` wall-clock seconds, so the file holds everything up to then, and
``p3at log info`` reads it. To
get files that are each complete, ``rotate_every_s`` (wall-clock seconds) and ``max_bytes``
start a new file, ``run.mcap`` then ``run-0001.mcap``, ``run-0002.mcap``, ... Each finished file
stands alone: it repeats the metadata, the scene and the attachment of the world in use.
:attr:`Recorder.paths` lists the files written.
"""

from __future__ import annotations

import functools
import json
import logging
import math
import signal
import struct
import threading
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

from p3at_mj import __version__
from p3at_mj.errors import InputError
from p3at_mj.recording.scene import (
    DRIVEN_COLOR,
    build_scene,
    set_color,
    set_time,
    timestamp_field,
    varint,
)
from p3at_mj.recording.schemas import (
    BASE_FRAME,
    FORMAT_VERSION,
    LIDAR_FRAME,
    TOPIC_EPISODE,
    TOPIC_LIDAR,
    TOPIC_PATH,
    TOPIC_RAYS,
    TOPIC_STEP,
    TOPIC_TF,
    TOPIC_TRAIN,
    TOPIC_VALIDATION,
    TOPIC_WORLD,
    WORLD_FRAME,
    EpisodeSummary,
    dumps,
    format_tokens,
    json_text,
    schema_record,
)
from p3at_mj.robot import RobotSpec, load_robot_model
from p3at_mj.trajectory import path_length as _path_length
from p3at_mj.trajectory import turning_points as _turning_points
from p3at_mj.worlds.spec import World

if TYPE_CHECKING:
    from p3at_mj.recording.live import LiveServer

log = logging.getLogger(__name__)

ZSTD_LEVEL = 1
"""Chunk compression level: files about 1.5 % larger than at zstd's default level 3, for about
3 % of an env step less CPU time (one-world runs of ``benchmarks/recorder_overhead.py``)."""

Batch = list[tuple[str, bytes]]
"""Messages of one log time: ``(topic, serialized message)``."""

STEP_BATCH = 32
"""Steps a file's per-step messages wait before they are serialised and written together.

Building and writing a step's ``/tf``, ``/lidar`` and ``/step`` between two physics steps costs
about twice what the same work costs in a run of steps (the physics has pushed the recorder's
code and data out of the caches in between; ``benchmarks/recorder_overhead.py``). So
:meth:`Recorder.log_step` keeps the step (its ``/step`` JSON encoded at once, the rest as
numbers) and writes a batch when it is full, when anything else is written to the file, and at
least every ``flush_every_s / 2`` seconds: the file's messages and their order are the same.
"""


class _SigintGuard:
    """Defers Ctrl-C while a recorder is inside the MCAP writer.

    A ``KeyboardInterrupt`` raised in the middle of a record would leave the writer's chunk
    half-written, and a signal handler that closes the recorder there would finish a file around
    a partial record. Masking the signal does not help: a process-directed SIGINT may be taken by
    any thread (BLAS workers, for one), and Python then runs the handler in the main thread at the
    next bytecode. So while any recorder is open and SIGINT has Python's default handler, this
    handler replaces it; inside a write it only notes the interrupt, which is raised as soon as
    the write is complete. A handler the application installs (the trainer's) may call
    :meth:`Recorder.close` at any time: a close requested during a write is carried out right
    after it.
    """

    def __init__(self) -> None:
        self.busy = 0
        self.pending = False
        self.users = 0
        self.installed = False

    def handler(self, signum: int, frame: Any) -> None:
        if self.busy:
            self.pending = True
            return
        raise KeyboardInterrupt

    def acquire(self) -> None:
        self.users += 1
        if self.installed or threading.current_thread() is not threading.main_thread():
            return
        if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
            signal.signal(signal.SIGINT, self.handler)
            self.installed = True

    def release(self) -> None:
        self.users = max(self.users - 1, 0)
        if self.users or not self.installed:
            return
        if threading.current_thread() is threading.main_thread():
            if signal.getsignal(signal.SIGINT) == self.handler:
                signal.signal(signal.SIGINT, signal.default_int_handler)
            self.installed = False

    def raise_pending(self) -> None:
        if self.pending and not self.busy:
            self.pending = False
            raise KeyboardInterrupt


_GUARD = _SigintGuard()


def part_path(path: str | Path, index: int) -> Path:
    """The file name of rotation part ``index`` of a recording (part 0 is ``path`` itself).

    Args:
        path: The path given to :class:`Recorder`.
        index: Part number, 0 for the first file.

    Returns:
        ``path`` for part 0, else ``<stem>-<index:04d><suffix>`` next to it.
    """
    p = Path(path)
    if index == 0:
        return p
    return p.with_name(f"{p.stem}-{index:04d}{p.suffix or '.mcap'}")


@functools.cache
def default_robot() -> RobotSpec:
    """The robot of ``assets/p3at.xml``, for a recorder not made from an env."""
    return RobotSpec.from_model(load_robot_model())


_TF_POSE = struct.Struct("<BBBdBdBdBBBdBd")
"""A ``FrameTransform``'s translation (x, y, z) and rotation (z, w) fields, tags and lengths."""


class _McapFile:
    """One MCAP file, written by ``foxglove-sdk``'s writer in an SDK context of its own.

    A channel and its schema are written when its first message is (the SDK writes one schema
    record per distinct schema). The context is the file's alone, so the file and a live view
    can carry different episodes.
    """

    def __init__(self, path: Path, chunk_size: int, flush_every_s: float | None) -> None:
        import foxglove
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
        import foxglove

        name, encoding, data, message_encoding = schema_record(topic)
        schema = foxglove.Schema(name=name, encoding=encoding, data=data)
        channel = foxglove.Channel(
            topic, schema=schema, message_encoding=message_encoding, context=self.context
        )
        self.channels[topic] = channel.base  # its log() takes bytes, without the wrapper's checks
        return channel.base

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
        self.writer.close()


@dataclass
class _Episode:
    index: int
    world: World
    start_ns: int
    xs: list[float]
    ys: list[float]
    to_file: bool = True
    steps: int = 0
    reward_sum: float = 0.0
    chunk_start: int = 0
    chunks: int = 0
    live_start: int = 0
    live_chunks: int = 0
    yaw: float = 0.0


_Chunk = tuple[_Episode, int, int, int]
"""A ``/path`` piece to build: the episode, its points ``lo:hi`` and the piece's number."""


class Recorder:
    """Writes an evaluation or training run to MCAP and/or a live viewer (module docstring).

    Typical use::

        with Recorder.for_env("logs/run/eval.mcap", env, metadata={"seed": "3"}) as rec:
            rec.begin_episode(world, episode=0)
            for ...:
                rec.log_step((x, y, yaw), ranges, {"action": a, "reward": r, ...})
            rec.end_episode("success", steps=n, reward=ret)

    Args:
        path: The file to write (``.mcap``); rotated parts go next to it (:func:`part_path`).
            ``None``: no file (a live view alone).
        metadata: Run metadata: each dict value becomes a metadata record of that name (values
            that are not strings are written as JSON), the plain values together form a ``run``
            record (e.g. ``seed``, ``git_commit``).
        ray_angles: Bearings of the rays in the lidar frame (rad), right to left, evenly spaced
            (LaserScan assumes so); defaults to the robot's.
        dt: Control period (s): the clock advance of each :meth:`log_step` without ``t``.
        max_range: Range (m) drawn green in ``/rays``; shorter rays shade to red.
        rotate_every_s: Start a new file after this many wall-clock seconds (``None``: never).
        max_bytes: Start a new file once the current one holds about this many bytes.
        flush_every_s: Write the chunk in progress out after this many wall-clock seconds, so
            that a killed process leaves its log up to then (``None``: only when full).
        path_every: Steps per ``/path`` chunk.
        log_rays: Whether to write ``/rays`` each step: the rays as lines from the lidar to
            their hits. Off by default: it costs about a third of the recorder's time per step,
            and the shipped layouts colour the ``/lidar`` scan by range instead.
        chunk_size: Uncompressed MCAP chunk size (bytes); zstd-compressed (:data:`ZSTD_LEVEL`).
        robot: The robot: its frames (``base_link`` at axle height, the lidar above it) and the
            box drawn for it; the model in ``assets/p3at.xml`` when omitted.
        live: A :class:`~p3at_mj.recording.live.LiveServer` that gets every message as well
            while a client is subscribed; the recorder stops it at :meth:`close`.

    Raises:
        InputError: A bad argument, or neither a file nor a live server.
    """

    def __init__(
        self,
        path: str | Path | None,
        metadata: Mapping[str, str | Mapping[str, Any]] | None = None,
        ray_angles: np.ndarray | Sequence[float] | None = None,
        *,
        dt: float = 0.1,
        max_range: float = 4.0,
        rotate_every_s: float | None = None,
        max_bytes: int | None = None,
        flush_every_s: float | None = 2.0,
        path_every: int = 10,
        log_rays: bool = False,
        chunk_size: int = 1 << 20,
        robot: RobotSpec | None = None,
        live: LiveServer | None = None,
    ) -> None:
        for name, value in (
            ("dt", dt),
            ("rotate_every_s", rotate_every_s),
            ("max_bytes", max_bytes),
            ("flush_every_s", flush_every_s),
        ):
            if value is not None and value <= 0:
                raise InputError(f"recorder {name} must be positive, got {value}")
        if path_every < 1:
            raise InputError(f"path_every must be at least 1, got {path_every}")
        if path is None and live is None:
            raise InputError("a recorder needs a file, a live server or both")
        self.robot = robot if robot is not None else default_robot()
        self.ray_angles = _check_angles(self.robot.ray_angles if ray_angles is None else ray_angles)
        self.base_path = None if path is None else Path(path)
        self.paths: list[Path] = []
        self.dt = float(dt)
        self.max_range = float(max_range)
        self.rotate_every_s = rotate_every_s
        self.max_bytes = max_bytes
        self.flush_every_s = flush_every_s
        self.path_every = int(path_every)
        self.log_rays = log_rays
        self.live = live
        self._chunk_size = int(chunk_size)
        self._dt_ns = round(self.dt * 1e9)
        self._metadata = self._metadata_records(metadata or {})
        self._t_ns = 0
        self._pose_ns: int | None = None
        self._live_world: str | None = None
        self._episode: _Episode | None = None
        self._closed = False
        self._busy = False
        self._close_pending = False
        self._warned_closed = False
        self._calls = 0
        self._steps: list[tuple[int, float, float, float, np.ndarray, bytes, _Chunk | None]] = []
        self._steps_since = 0.0
        self._cos = np.cos(self.ray_angles).tolist()
        self._sin = np.sin(self.ray_angles).tolist()
        self._build_templates()
        self._file = self._open(0) if self.base_path is not None else None
        if self._file is not None:
            _GUARD.acquire()

    # ---------------------------------------------------------------- public API

    @classmethod
    def for_env(
        cls,
        path: str | Path | None,
        env: Any,
        metadata: dict[str, Any] | None = None,
        **kwargs: Any,
    ) -> Recorder:
        """A recorder set up for a :class:`~p3at_mj.env.NavEnv` (or a wrapper of it).

        The ray angles, control period, lidar range and the robot come from the env's compiled
        model, so the log cannot disagree with the simulation.

        Args:
            path: The MCAP file (``None``: none, with ``live=`` in ``kwargs``).
            env: The env whose episodes will be logged.
            metadata: Metadata records (config, seed, commit, ...).
            **kwargs: Further :class:`Recorder` arguments (rotation, ``live``, ...).

        Returns:
            The recorder.
        """
        nav = env.unwrapped
        return cls(
            path,
            metadata=metadata,
            ray_angles=list(nav.ray_angles),
            dt=float(nav.dt),
            max_range=float(nav.max_range),
            robot=nav.robot,
            **kwargs,
        )

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` has run."""
        return self._closed

    @property
    def time_ns(self) -> int:
        """The current clock (ns of simulated time)."""
        return self._t_ns

    def wants_episode(self, episode: int, to_file: bool) -> bool:
        """Whether to record episode ``episode``: for the file, or for a live client now.

        Args:
            episode: The episode number.
            to_file: Whether the file should hold it (a training run's ``record_every``).

        Returns:
            True when the episode should be given to :meth:`begin_episode` and :meth:`log_step`.
        """
        if self._closed:
            return False
        live = self.live is not None and self.live.wants_episode(episode)
        return live or (to_file and self._file is not None)

    def begin_episode(
        self,
        world: World,
        episode: int,
        pose: tuple[float, float, float] | None = None,
        *,
        to_file: bool = True,
    ) -> None:
        """Start an episode: scene (if the world changed), attachment, start line, start pose.

        An episode still open is first ended with outcome ``aborted``. The episode starts one
        control period after the last pose logged, so that no frame has two poses at one time.

        Args:
            world: The world the episode runs in.
            episode: The episode number (free; written to the logs).
            pose: The robot's initial ``(x, y, yaw)``; ``world.start`` when omitted. It is the
                first point of the driven path.
            to_file: Whether the file records it (else only a live client sees it).
        """
        if self._check_closed():
            return
        if self._episode is not None:
            ep = self._episode
            self.end_episode("aborted", steps=ep.steps, reward=ep.reward_sum)
        to_file = to_file and self._file is not None
        if to_file:
            self._maybe_rotate()
        x, y, yaw = (float(v) for v in (pose if pose is not None else world.start))
        if self._pose_ns is not None and self._t_ns <= self._pose_ns:
            self._t_ns = self._pose_ns + self._dt_ns
        t_ns = self._pose_ns = self._t_ns
        ep = _Episode(int(episode), world, t_ns, xs=[x], ys=[y], to_file=to_file, yaw=yaw)
        self._episode = ep
        live = self._live_for(ep)
        self._send_world(world, t_ns, to_file=to_file, live=live)
        line = format_tokens("start", {"episode": ep.index, "world": world.id})
        batch = [(TOPIC_EPISODE, self._log_line(line, t_ns, Log.INFO))]
        clear = SceneUpdate()
        set_time(clear.deletions.add(type=SceneEntityDeletion.ALL).timestamp, t_ns)
        batch.append((TOPIC_PATH, clear.SerializeToString()))
        batch += self._pose_messages(x, y, yaw, t_ns)
        self._write(batch, t_ns, to_file, live=live)

    def log_step(
        self,
        pose: tuple[float, float, float] | Sequence[float] | np.ndarray,
        ranges: np.ndarray | Sequence[float],
        step_info: Mapping[str, Any] | None = None,
        t: float | None = None,
    ) -> None:
        """Record one control step: ``/tf``, ``/lidar``, ``/rays``, ``/step`` (and ``/path``).

        With no file recording the episode and no live client subscribed, only the clock and the
        episode's path advance: no message is built. A live client gets the step's messages at
        most the server's ``max_rate_hz`` times a second, each with the path driven since the last.

        Args:
            pose: ``(x, y, yaw)`` of ``base_link`` after the step (m, m, rad).
            ranges: The ray ranges (m), in the order of ``ray_angles``.
            step_info: Values to write on ``/step`` (action, reward, reward_terms, epsilon, the
                env's info; numpy values are converted).
            t: Time since the episode start (s), e.g. the simulator's ``data.time``; when
                omitted the clock advances by ``dt``. The clock never goes backwards.

        Raises:
            RuntimeError: No episode was begun.
        """
        ep = self._episode
        if self._closed:
            self._check_closed()
            return
        if ep is None:
            raise RuntimeError("Recorder.log_step called outside an episode (begin_episode first)")
        if t is None:
            t_ns = self._t_ns + self._dt_ns
        else:
            t_ns = max(self._t_ns, ep.start_ns + round(t * 1e9))
        self._t_ns = self._pose_ns = t_ns
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        ep.xs.append(x)
        ep.ys.append(y)
        ep.yaw = yaw
        ep.steps += 1
        info = step_info or {}
        reward = info.get("reward")
        if isinstance(reward, (int, float, np.number)) and not isinstance(reward, bool):
            ep.reward_sum += float(reward)
        live_step = self._live_for(ep) and self.live.step_due()  # type: ignore[union-attr]
        if not (ep.to_file or live_step):
            return
        t_s, n = t_ns * 1e-9, ep.steps
        payload = {"episode": ep.index, "step": n, "t": t_s, "x": x, "y": y, "yaw": yaw, **info}
        step = dumps(payload)  # now: the caller may change what ``info`` holds afterwards
        if ep.to_file:
            path = self._take_chunk(ep) if n % self.path_every == 0 else None
            ranges_copy = np.array(ranges, dtype="<f8")
            self._steps.append((t_ns, x, y, yaw, ranges_copy, step, path))
            if len(self._steps) == 1:
                self._steps_since = time.monotonic()
            elif len(self._steps) >= STEP_BATCH or (
                self.flush_every_s is not None
                and time.monotonic() - self._steps_since >= 0.5 * self.flush_every_s
            ):
                self._write_steps()
                if self.rotate_every_s or self.max_bytes:  # a new part from the latest pose
                    self._maybe_rotate()
        if live_step:  # with the path driven since the last step the viewer got: no gaps
            batch = self._step_messages(x, y, yaw, ranges, t_ns)
            batch.append((TOPIC_STEP, step))
            batch.append((TOPIC_PATH, self._live_path_chunk(ep, t_ns)))
            self._write(batch, t_ns, to_file=False)

    def end_episode(
        self,
        outcome: str,
        steps: int,
        reward: float,
        *,
        path_length: float | None = None,
        turning_points: int | None = None,
    ) -> EpisodeSummary | None:
        """End the episode: final ``/path`` (the whole path, one entity) and the end line.

        Path length and turning points come from the logged poses (the start pose and every
        :meth:`log_step` pose) unless given. When no step was logged (a training run recording
        scalars only), the clock advances by ``steps * dt`` so that later messages stay in step
        with the simulated time.

        Args:
            outcome: How the episode ended (``success``, ``collision``, ``timeout``, ...).
            steps: Steps taken.
            reward: Episode return.
            path_length: Driven path length (m), overriding the logged poses.
            turning_points: Turning points, overriding the logged poses.

        Returns:
            The episode summary written, or ``None`` after :meth:`close`.

        Raises:
            RuntimeError: No episode was begun.
        """
        ep = self._episode
        if self._closed:
            self._check_closed()
            return None
        if ep is None:
            raise RuntimeError("Recorder.end_episode called outside an episode")
        if ep.steps == 0:
            self._t_ns = max(self._t_ns, ep.start_ns + int(steps) * self._dt_ns)
        t_ns = self._t_ns
        batch: Batch = []
        if ep.steps > 0:
            xy = np.column_stack([ep.xs, ep.ys])
            if path_length is None:
                path_length = _path_length(xy)
            if turning_points is None:
                turning_points = _turning_points(xy)
            if ep.to_file or self._live_for(ep):
                batch.append((TOPIC_PATH, self._full_path(ep, t_ns)))
        summary = EpisodeSummary(
            episode=ep.index,
            world=ep.world.id,
            outcome=str(outcome),
            steps=int(steps),
            reward=float(reward),
            path_length=None if path_length is None else float(path_length),
            turning_points=None if turning_points is None else int(turning_points),
            start_s=ep.start_ns * 1e-9,
            end_s=t_ns * 1e-9,
        )
        self._episode = None
        batch.append((TOPIC_EPISODE, self._end_line(summary, t_ns)))
        # the end goes with the episode's steps: the next begin_episode checks for a new part
        self._write(batch, t_ns, ep.to_file, rotate=False, live=self._live_for(ep))
        return summary

    def log_train(self, scalars: Mapping[str, Any], t: float | None = None) -> None:
        """Record one training episode's scalars on ``/train`` (see ``TRAIN_SCHEMA``).

        Args:
            scalars: Name -> value (episode, step, reward, loss, success_rate_100, epsilon,
                r_ate, ...); any JSON-able value.
            t: Absolute clock time (s), e.g. ``env_steps * dt``; the current clock when omitted.
                The clock never goes backwards.
        """
        self._log_json(TOPIC_TRAIN, scalars, t)

    def log_validation(self, results: Mapping[str, Any], t: float | None = None) -> None:
        """Record a validation's results on ``/validation`` (see ``VALIDATION_SCHEMA``).

        Args:
            results: Name -> value (step, success_rate, collision_rate, spl, ...).
            t: Absolute clock time (s), as for :meth:`log_train`.
        """
        self._log_json(TOPIC_VALIDATION, results, t)

    def close(self) -> None:
        """End any open episode (outcome ``interrupted``), finish the file, stop the live server.

        Idempotent. Safe to call from a signal handler: a close that arrives while a message is
        being written happens right after that write.
        """
        if self._closed:
            return
        if self._busy:
            self._close_pending = True
            return
        try:
            ep = self._episode
            if ep is not None:
                self.end_episode("interrupted", steps=ep.steps, reward=ep.reward_sum)
        finally:
            if not self._closed:
                self._closed = True
                self._close_sinks()

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ---------------------------------------------------------------- internals

    def _close_sinks(self) -> None:
        try:
            if self._file is not None:
                self._busy = True
                _GUARD.busy += 1
                try:
                    try:
                        if self._steps:  # none wait after end_episode; this is for its errors
                            self._emit_steps()
                    finally:
                        self._file.close()
                finally:
                    self._busy = False
                    _GUARD.busy -= 1
                    _GUARD.release()
        finally:
            if self.live is not None:
                self.live.close()
        _GUARD.raise_pending()

    @staticmethod
    def _metadata_records(metadata: Mapping[str, Any]) -> list[tuple[str, dict[str, str]]]:
        records: list[tuple[str, dict[str, str]]] = []
        run: dict[str, str] = {}
        for key, value in metadata.items():
            if isinstance(value, Mapping):
                items = {
                    str(k): v if isinstance(v, str) else json_text(v) for k, v in value.items()
                }
                records.append((str(key), items))
            else:
                run[str(key)] = value if isinstance(value, str) else str(value)
        if run:
            records.insert(0, ("run", run))
        return records

    def _build_templates(self) -> None:
        robot = self.robot
        frames = FrameTransform(parent_frame_id=WORLD_FRAME, child_frame_id=BASE_FRAME)
        self._tf_fields = frames.SerializeToString()
        self._base_z = float(robot.wheel_radius)  # base_link sits at axle height
        self._tf_lidar = FrameTransform(parent_frame_id=BASE_FRAME, child_frame_id=LIDAR_FRAME)
        offset = self._tf_lidar.translation
        offset.x, offset.y = robot.lidar_offset
        offset.z = robot.lidar_height - robot.wheel_radius
        self._tf_lidar.rotation.w = 1.0
        scan = LaserScan(frame_id=LIDAR_FRAME)
        scan.pose.orientation.w = 1.0
        scan.start_angle = float(self.ray_angles[0])
        scan.end_angle = float(self.ray_angles[-1])
        self._scan_fields = scan.SerializeToString() + b"\x32" + varint(8 * len(self.ray_angles))
        rays = SceneUpdate()
        entity = rays.entities.add(id="rays", frame_id=LIDAR_FRAME, frame_locked=True)
        line = entity.lines.add(type=LinePrimitive.LINE_LIST, thickness=0.02)
        line.pose.orientation.w = 1.0
        set_color(line.color, (1.0, 1.0, 1.0, 1.0))
        ends = []
        for _ in self.ray_angles:
            line.points.add()  # origin (0, 0, 0)
            ends.append(line.points.add())
            for _end in range(2):
                line.colors.add(b=0.1, a=1.0)
        self._rays = rays
        self._rays_entity = entity
        self._ray_points = ends
        colors = list(line.colors)
        self._ray_starts, self._ray_ends = colors[0::2], colors[1::2]

    def _open(self, index: int) -> _McapFile:
        assert self.base_path is not None
        path = part_path(self.base_path, index)
        f = _McapFile(path, self._chunk_size, self.flush_every_s)
        self.paths.append(path)
        recorder_meta = {
            "format": FORMAT_VERSION,
            "p3at_mj": __version__,
            "dt": repr(self.dt),
            "ray_angles": json.dumps(self.ray_angles.tolist()),
            "part": str(index),
            "first_part": str(self.base_path.name),
        }
        for name, data in [*self._metadata, ("p3at.recorder", recorder_meta)]:
            f.writer.write_metadata(name, data)
        f.flush()  # a killed run leaves at least the header and the metadata
        return f

    def _maybe_rotate(self) -> None:
        f = self._file
        if f is None or self._closed:  # closed by a signal handler during the last write
            return
        due = self.rotate_every_s is not None and (
            time.monotonic() - f.opened >= self.rotate_every_s
        )
        if not due and self.max_bytes is not None:
            due = f.size() >= self.max_bytes
        if not due or f.messages == 0:
            return
        self._enter()
        try:
            f.close()
            self._file = self._open(len(self.paths))
        finally:
            self._leave()
        ep = self._episode
        if self._closed or ep is None or not ep.to_file:
            return
        t_ns = self._t_ns
        line = format_tokens(
            "continue", {"episode": ep.index, "world": ep.world.id, "t0": ep.start_ns * 1e-9}
        )
        self._send_world(ep.world, t_ns, to_file=True, live=False)
        batch = [(TOPIC_EPISODE, self._log_line(line, t_ns, Log.INFO))]
        batch += self._pose_messages(ep.xs[-1], ep.ys[-1], ep.yaw, t_ns)
        ep.chunk_start = len(ep.xs) - 1
        self._write(batch, t_ns, to_file=True, rotate=False, live=False)

    def _send_world(self, world: World, t_ns: int, *, to_file: bool, live: bool) -> None:
        """``/world`` (and the world's attachment) to each sink that does not hold it yet."""
        f = self._file if to_file else None
        server = self.live if live else None
        need_file = f is not None and f.scene_world != world.id
        need_live = server is not None and (self._live_world != world.id or server.rejoined)
        if not (need_file or need_live or (f is not None and world.id not in f.attached)):
            return
        scene = build_scene(world, t_ns, robot=self.robot)
        batch = [(TOPIC_WORLD, scene.SerializeToString())]
        if need_live and server is not None:
            server.rejoined = False
            self._live_world = world.id
            set_time(self._tf_lidar.timestamp, t_ns)
            server.send([*batch, (TOPIC_TF, self._tf_lidar.SerializeToString())], t_ns)
        if f is None:
            return
        self._enter()
        try:
            if need_file:
                f.write(batch, t_ns)
                f.scene_world = world.id
            if world.id not in f.attached:
                f.attached.add(world.id)
                data = json.dumps(world.to_dict(), separators=(",", ":")).encode()
                f.attach(f"{world.id}/world.json", "application/json", data, t_ns)
        finally:
            self._leave()

    def _pose_messages(self, x: float, y: float, yaw: float, t_ns: int) -> Batch:
        """``world -> base_link`` and ``base_link -> lidar`` (an episode's start or a new file)."""
        set_time(self._tf_lidar.timestamp, t_ns)
        return [
            (TOPIC_TF, self._base_tf(timestamp_field(t_ns), x, y, yaw)),
            (TOPIC_TF, self._tf_lidar.SerializeToString()),
        ]

    def _base_tf(self, stamp: bytes, x: float, y: float, yaw: float) -> bytes:
        """The serialised ``world -> base_link`` transform, built without protobuf objects.

        The timestamp, the frame names serialised once, then the translation (field 4: x, y, z)
        and rotation (field 5: z, w) as fixed doubles. Tested against the protobuf API.
        """
        pose = _TF_POSE.pack(
            0x22, 27, 0x09, x, 0x11, y, 0x19, self._base_z,
            0x2A, 18, 0x19, math.sin(0.5 * yaw), 0x21, math.cos(0.5 * yaw),
        )  # fmt: skip
        return stamp + self._tf_fields + pose

    def _step_messages(
        self,
        x: float,
        y: float,
        yaw: float,
        ranges: np.ndarray | Sequence[float],
        t_ns: int,
    ) -> Batch:
        """``/tf``, ``/lidar`` and ``/rays`` of one step, filled into the prebuilt messages."""
        # Serialised by hand around fields serialised once (one timestamp for both); /lidar's
        # ranges a packed double field (6). Tested against the protobuf API.
        stamp = timestamp_field(t_ns)
        batch = [(TOPIC_TF, self._base_tf(stamp, x, y, yaw))]
        packed = np.asarray(ranges, dtype="<f8").tobytes()
        batch.append((TOPIC_LIDAR, stamp + self._scan_fields + packed))

        if self.log_rays:
            secs, nanos = divmod(t_ns, 1_000_000_000)
            rl = np.asarray(ranges, dtype=np.float64).tolist()
            self._rays_entity.timestamp.seconds = secs
            self._rays_entity.timestamp.nanos = nanos
            half = 0.5 * self.max_range
            for p, c0, c1, cos, sin, r in zip(
                self._ray_points,
                self._ray_starts,
                self._ray_ends,
                self._cos,
                self._sin,
                rl,
                strict=True,
            ):
                p.x, p.y = r * cos, r * sin
                # red (near) to yellow at half the range, to green (far)
                if r <= half:
                    c0.r = c1.r = 1.0
                    c0.g = c1.g = r / half if r > 0.0 else 0.0
                else:
                    c0.r = c1.r = 2.0 - r / half if r < 2.0 * half else 0.0
                    c0.g = c1.g = 1.0
            batch.append((TOPIC_RAYS, self._rays.SerializeToString()))
        return batch

    def _log_line(self, text: str, t_ns: int, level: int) -> bytes:
        msg = Log(level=level, message=text, name="p3at.episode")  # type: ignore[arg-type]
        set_time(msg.timestamp, t_ns)
        return msg.SerializeToString()

    def _end_line(self, summary: EpisodeSummary, t_ns: int) -> bytes:
        fields = {
            "episode": summary.episode,
            "world": summary.world,
            "outcome": summary.outcome,
            "steps": summary.steps,
            "reward": summary.reward,
            "path_length": summary.path_length,
            "turning_points": summary.turning_points,
            "t0": summary.start_s,
            "duration": summary.end_s - summary.start_s,
        }
        level = Log.INFO if summary.outcome == "success" else Log.WARNING
        return self._log_line(format_tokens("end", fields), t_ns, level)

    def _line_update(self, eid: str, xs: Iterable[float], ys: Iterable[float], t_ns: int) -> Any:
        update = SceneUpdate()
        entity = update.entities.add(id=eid, frame_id=WORLD_FRAME)
        set_time(entity.timestamp, t_ns)
        line = entity.lines.add(type=LinePrimitive.LINE_STRIP, thickness=0.04)
        line.pose.orientation.w = 1.0
        set_color(line.color, DRIVEN_COLOR)
        for px, py in zip(xs, ys, strict=True):
            p = line.points.add()
            p.x, p.y, p.z = px, py, 0.02
        return update

    @staticmethod
    def _take_chunk(ep: _Episode) -> _Chunk:
        """The file's next ``/path`` piece: the points since the last piece, to the latest."""
        chunk = (ep, ep.chunk_start, len(ep.xs), ep.chunks)
        ep.chunk_start = len(ep.xs) - 1
        ep.chunks += 1
        return chunk

    def _chunk_bytes(self, chunk: _Chunk, t_ns: int) -> bytes:
        ep, lo, hi, k = chunk
        eid = f"path/{ep.index}/{k:05d}"
        return self._line_update(eid, ep.xs[lo:hi], ep.ys[lo:hi], t_ns).SerializeToString()

    def _live_path_chunk(self, ep: _Episode, t_ns: int) -> bytes:
        """The path since the last one a live viewer got, as an entity of the live view's own."""
        lo = ep.live_start
        eid = f"path/{ep.index}/live{ep.live_chunks:05d}"
        update = self._line_update(eid, ep.xs[lo:], ep.ys[lo:], t_ns)
        ep.live_start = len(ep.xs) - 1
        ep.live_chunks += 1
        return update.SerializeToString()

    def _full_path(self, ep: _Episode, t_ns: int) -> bytes:
        update = self._line_update(f"path/{ep.index}", ep.xs, ep.ys, t_ns)
        deletion = update.deletions.add(type=SceneEntityDeletion.ALL)
        set_time(deletion.timestamp, t_ns)
        return update.SerializeToString()

    def _log_json(self, topic: str, values: Mapping[str, Any], t: float | None) -> None:
        if self._check_closed():
            return
        if t is not None:
            self._t_ns = max(self._t_ns, round(t * 1e9))
        t_ns = self._t_ns
        if self._file is None and not self._live_on():
            return
        payload = {"t": t_ns * 1e-9}
        payload.update(values)
        self._write([(topic, dumps(payload))], t_ns, to_file=True)

    def _live_on(self) -> bool:
        return self.live is not None and self.live.active

    def _live_for(self, ep: _Episode) -> bool:
        """Whether a subscribed live client is shown episode ``ep`` (every ``--live-every``-th)."""
        return self.live is not None and self.live.wants_episode(ep.index)

    def _write(
        self, batch: Batch, t_ns: int, to_file: bool, rotate: bool = True, live: bool = True
    ) -> None:
        """Write a batch to the file (when ``to_file``) and to subscribed live clients.

        The file first gets the steps waiting in :data:`STEP_BATCH`, so that it keeps log order.
        """
        f = self._file
        if to_file and f is not None:
            self._calls += 1
            self._write_steps()
            if rotate and (self._calls & 31) == 0 and (self.rotate_every_s or self.max_bytes):
                self._maybe_rotate()
            if self._closed:  # closed by a signal handler while the batch was being built
                return
            self._enter()
            try:
                self._file.write(batch, t_ns)  # type: ignore[union-attr]
            finally:
                self._leave()
        server = self.live
        if live and server is not None and server.active and not self._closed:
            if server.rejoined and self._episode is not None:
                self._send_world(self._episode.world, t_ns, to_file=False, live=True)
            server.send(batch, t_ns)

    def _write_steps(self) -> None:
        """Serialise and write the steps :meth:`log_step` kept (see :data:`STEP_BATCH`)."""
        if self._file is None or not self._steps:
            return
        self._enter()
        try:
            self._emit_steps()
        finally:
            self._leave()

    def _emit_steps(self) -> None:
        """The kept steps' messages into the file (the caller holds the write guard)."""
        steps, self._steps = self._steps, []
        f = self._file
        assert f is not None
        for t_ns, x, y, yaw, ranges, step, path in steps:
            batch = self._step_messages(x, y, yaw, ranges, t_ns)
            batch.append((TOPIC_STEP, step))
            if path is not None:
                batch.append((TOPIC_PATH, self._chunk_bytes(path, t_ns)))
            f.write(batch, t_ns)

    def _enter(self) -> None:
        self._busy = True
        _GUARD.busy += 1

    def _leave(self) -> None:
        """End a write: carry out a close and raise a Ctrl-C that arrived during it."""
        self._busy = False
        _GUARD.busy -= 1
        if self._close_pending:
            self._close_pending = False
            self.close()
        _GUARD.raise_pending()

    def _check_closed(self) -> bool:
        if self._closed and not self._warned_closed:
            self._warned_closed = True
            log.warning("recorder %s is closed; further messages are dropped", self.base_path)
        return self._closed


def _check_angles(ray_angles: np.ndarray | Sequence[float]) -> np.ndarray:
    angles = np.asarray(ray_angles, dtype=np.float64).reshape(-1)
    if len(angles) < 2:
        raise InputError(f"need at least two ray angles, got {angles.tolist()}")
    spacing = np.diff(angles)
    if np.any(spacing <= 0) or np.ptp(spacing) > 1e-6:
        log.warning("ray angles %s are not evenly spaced; /lidar assumes so", angles.tolist())
    return angles
