"""Writing a recording: :class:`Recorder`, to an MCAP file, to a live viewer, or both.

One clock (:class:`~p3at_mj.recording.episode.Clock`) gives every message its log time, publish
time and header timestamp: the run's start on the wall clock plus simulated time, so that a
viewer shows the date a run was made (``time_origin_ns=0``: simulated time from 0). Log time
never decreases, within a file or across rotated files, and each frame's pose is strictly later
than the one before: an episode starts one control period after the previous one ended, so that
the viewer, which keys transforms by time, keeps both the last pose of an episode and the first
of the next. Each episode's transforms come before its scene, so that every frame the scene and
the scan use exists when a viewer reads them.

The topics, their schemas and the ``/episode`` lines are :mod:`p3at_mj.recording.schemas`'s; the
bytes come from :mod:`p3at_mj.recording.encoding` and go through
:mod:`p3at_mj.recording.outputs` to :mod:`p3at_mj.recording.sinks`.

Robustness
----------
A Ctrl-C never lands in the middle of an MCAP record, and a close from a signal handler during
a write is carried out right after it (:mod:`p3at_mj.recording.guard`). :meth:`Recorder.close`
is idempotent and ends an open episode with outcome ``interrupted``. Writes after ``close`` are
ignored (with one warning), so a trainer may close the recorder from its SIGINT handler and let
the current step finish.

A process killed without a chance to close (SIGKILL, power loss) leaves its current file without
a summary, but not empty: steps reach the MCAP writer in batches
(:data:`~p3at_mj.recording.episode.STEP_BATCH` steps, or ``flush_every_s / 2`` seconds) and the
chunk in progress is written out every ``flush_every_s`` wall-clock seconds, so the file holds
everything up to then, and ``p3at log info`` reads it. To get files that are each complete,
``rotate_every_s`` (wall-clock seconds) and ``max_bytes`` start a new file, ``run.mcap`` then
``run-0001.mcap``, ``run-0002.mcap``, ... (:mod:`p3at_mj.recording.rotation`). Each finished
file stands alone: it repeats the metadata, the scene and the attachment of the world in use.
:attr:`Recorder.paths` lists the files written.
"""

from __future__ import annotations

import functools
import json
import logging
import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Self

import numpy as np
from numpy.typing import NDArray

from p3at_mj import __version__
from p3at_mj.errors import InputError
from p3at_mj.recording.encoding import Batch, StepEncoder, dumps, end_line, episode_line
from p3at_mj.recording.episode import Clock, Episode, KeptStep
from p3at_mj.recording.guard import SIGINT_GUARD, WriteGuard
from p3at_mj.recording.outputs import Outputs
from p3at_mj.recording.rotation import FileParts, metadata_records
from p3at_mj.recording.schemas import (
    RECORDING_FORMAT_VERSION,
    TOPIC_EPISODE,
    TOPIC_PATH,
    TOPIC_STEP,
    TOPIC_TRAIN,
    TOPIC_VALIDATION,
    EpisodeSummary,
    format_tokens,
)
from p3at_mj.recording.sinks import LiveServer
from p3at_mj.robot import RobotParams, load_robot_model
from p3at_mj.trajectory import path_length as _path_length
from p3at_mj.trajectory import turning_points as _turning_points
from p3at_mj.worlds.world import World

log = logging.getLogger(__name__)


@functools.cache
def default_robot() -> RobotParams:
    """The robot of ``assets/p3at.xml``, for a recorder not made from an env."""
    return RobotParams.from_model(load_robot_model())


class Recorder:
    """Writes an evaluation or training run to MCAP and/or a live viewer (module docstring).

    Typical use::

        with Recorder.for_env("logs/run/eval.mcap", env, metadata={"seed": "3"}) as rec:
            rec.begin_episode(world, episode=0)
            for ...:
                rec.log_step((x, y, yaw), ranges, {"action": a, "reward": r, ...})
            rec.end_episode("success", steps=n, reward=ret)

    Args:
        path: The file to write (``.mcap``); rotated parts go next to it
            (:func:`~p3at_mj.recording.rotation.part_path`).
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
        path_every: Steps between ``/path`` messages, each the whole path driven so far (1:
            every step, so that the path reaches the chassis at every moment).
        log_rays: Whether to write ``/rays`` each step: the rays as lines from the lidar to
            their hits. Off by default: it is a large part of the recorder's time per step, and
            the shipped layouts colour the ``/lidar`` scan by range instead.
        chunk_size: Uncompressed MCAP chunk size (bytes); zstd-compressed
            (:data:`~p3at_mj.recording.sinks.ZSTD_LEVEL`).
        robot: The robot: its frames (``base_link`` at axle height, the lidar above it) and the
            box drawn for it; the model in ``assets/p3at.xml`` when omitted.
        live: A :class:`~p3at_mj.recording.sinks.LiveServer` that gets every message as well
            while a client is subscribed; the recorder stops it at :meth:`close`.
        time_origin_ns: Log time of simulated time 0 (ns since the epoch; written to the
            ``p3at.recorder`` record): the wall clock now when omitted, 0 for simulated time.

    Raises:
        InputError: A bad argument, or neither a file nor a live server.
    """

    def __init__(
        self,
        path: str | Path | None,
        metadata: Mapping[str, str | Mapping[str, Any]] | None = None,
        ray_angles: NDArray[np.float64] | Sequence[float] | None = None,
        *,
        dt: float = 0.1,
        max_range: float = 4.0,
        rotate_every_s: float | None = None,
        max_bytes: int | None = None,
        flush_every_s: float | None = 2.0,
        path_every: int = 1,
        log_rays: bool = False,
        chunk_size: int = 1 << 20,
        robot: RobotParams | None = None,
        live: LiveServer | None = None,
        time_origin_ns: int | None = None,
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
        self.dt = float(dt)
        self.max_range = float(max_range)
        self.path_every = int(path_every)
        self.log_rays = log_rays
        self.live = live
        origin = time.time_ns() if time_origin_ns is None else int(time_origin_ns)
        self._clock = Clock(self.dt, origin)
        self._encoder = StepEncoder(self.robot, self.ray_angles, self.max_range)
        self._guard = WriteGuard(self.close)
        self._episode: Episode | None = None
        self._warned_closed = False
        self._calls = 0
        parts = None
        if path is not None:
            recorder = {
                "format": RECORDING_FORMAT_VERSION,
                "p3at_mj": __version__,
                "dt": repr(self.dt),
                "ray_angles": json.dumps(self.ray_angles.tolist()),
                "time_origin_ns": str(origin),
            }
            parts = FileParts(
                Path(path),
                metadata_records(metadata or {}),
                recorder,
                chunk_size=int(chunk_size),
                flush_every_s=flush_every_s,
                rotate_every_s=rotate_every_s,
                max_bytes=max_bytes,
            )
        wait = None if flush_every_s is None else 0.5 * flush_every_s
        self._out = Outputs(parts, live, self._encoder, self._guard, self.robot, wait, log_rays)
        if parts is not None:
            SIGINT_GUARD.acquire()

    # ---------------------------------------------------------------- public API

    @classmethod
    def for_env(
        cls,
        path: str | Path | None,
        env: Any,
        metadata: dict[str, Any] | None = None,
        **kwargs: Any,
    ) -> Self:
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
    def paths(self) -> list[Path]:
        """The files written so far, in order (none without a file)."""
        parts = self._out.parts
        return [] if parts is None else parts.paths

    @property
    def closed(self) -> bool:
        """Whether :meth:`close` has run."""
        return self._out.closed

    @property
    def time_ns(self) -> int:
        """The current clock (ns of log time: the time origin plus simulated time)."""
        return self._clock.t_ns

    @property
    def time_origin_ns(self) -> int:
        """The log time of simulated time 0 (ns since the epoch)."""
        return self._clock.origin_ns

    def wants_episode(self, episode: int, to_file: bool) -> bool:
        """Whether to record episode ``episode``: for the file, or for a live client now.

        Args:
            episode: The episode number.
            to_file: Whether the file should hold it (a training run's ``record_every``).

        Returns:
            True when the episode should be given to :meth:`begin_episode` and :meth:`log_step`.
        """
        if self.closed:
            return False
        live = self.live is not None and self.live.wants_episode(episode)
        return live or (to_file and self._out.file is not None)

    def begin_episode(
        self,
        world: World,
        episode: int,
        pose: tuple[float, float, float] | None = None,
        *,
        to_file: bool = True,
        label: Mapping[str, object] | None = None,
    ) -> None:
        """Start an episode: start line, start pose, scene (if the world changed), attachment.

        An episode still open is first ended with outcome ``aborted``. The episode starts one
        control period after the last pose logged, so that no frame has two poses at one time.

        Args:
            world: The world the episode runs in.
            episode: The episode number (free; written to the logs).
            pose: The robot's initial ``(x, y, yaw)``; ``world.start`` when omitted. It is the
                first point of the driven path.
            to_file: Whether the file records it (else only a live client sees it).
            label: Fields added to the episode's start and end lines (e.g. ``kind=validation``,
                ``step=50000``), so that a viewer's log search finds it.
        """
        if self._check_closed():
            return
        if self._episode is not None:
            ep = self._episode
            self.end_episode("aborted", steps=ep.steps, reward=ep.reward_sum)
        to_file = to_file and self._out.file is not None
        if to_file:
            self._maybe_rotate()
        x, y, yaw = (float(v) for v in (pose if pose is not None else world.start))
        t_ns = self._clock.episode_start()
        ep = Episode(int(episode), world, t_ns, [x], [y], to_file, yaw=yaw, label=dict(label or {}))
        self._episode = ep
        live = self._live_for(ep)
        if not (to_file or live):  # nobody to receive it: no message is built
            return
        line = format_tokens("start", {"episode": ep.index, "world": world.id, **ep.label})
        batch = [(TOPIC_EPISODE, episode_line(line, t_ns)), *self._encoder.pose(x, y, yaw, t_ns)]
        self._write(batch, t_ns, to_file, live=live)
        self._out.send_world(world, t_ns, to_file=to_file, live=live)
        self._write([(TOPIC_PATH, ep.path.message(t_ns, clear=True))], t_ns, to_file, live=live)

    def log_step(
        self,
        pose: tuple[float, float, float] | Sequence[float] | NDArray[np.float64],
        ranges: NDArray[np.float64] | Sequence[float],
        step_info: Mapping[str, Any] | None = None,
        t: float | None = None,
    ) -> None:
        """Record one control step: ``/tf``, ``/lidar``, ``/rays``, ``/step`` and ``/path``.

        With no file recording the episode and no live client subscribed, only the clock and the
        episode's path advance: no message is built. A live client gets the step's messages at
        most the server's ``max_rate_hz`` times a second, each with the whole path so far, and
        the server's ``speed`` paces the episodes it is shown.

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
        if self.closed:
            self._check_closed()
            return
        if ep is None:
            raise RuntimeError("Recorder.log_step called outside an episode (begin_episode first)")
        t_ns = self._clock.step(ep.start_ns, t)
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        info = step_info or {}
        ep.add(x, y, yaw, info.get("reward"))
        live = self._live_for(ep)
        if live:
            self.live.pace(t_ns)  # type: ignore[union-attr]
        live_step = live and self.live.step_due()  # type: ignore[union-attr]
        if not (ep.to_file or live_step):
            return
        n = ep.steps
        sim = self._clock.sim_s(t_ns)
        # encoded now: the caller may change what ``info`` holds afterwards
        step = dumps({"episode": ep.index, "step": n, "t": sim, "x": x, "y": y, "yaw": yaw, **info})
        if ep.to_file:
            points = ep.path.count if n % self.path_every == 0 else None
            kept = KeptStep(t_ns, x, y, yaw, np.array(ranges, dtype="<f8"), step, ep.path, points)
            if self._out.keep(kept) and self._out.rotates:  # a part from the latest pose
                self._maybe_rotate()
        if live_step:  # with the whole path so far: no gap to the chassis
            batch = self._encoder.step(x, y, yaw, ranges, t_ns, self.log_rays)
            batch += [(TOPIC_STEP, step), (TOPIC_PATH, ep.path.message(t_ns))]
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
        """End the episode: final ``/path`` (the whole path) and the end line.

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
        if self.closed:
            self._check_closed()
            return None
        if ep is None:
            raise RuntimeError("Recorder.end_episode called outside an episode")
        clock = self._clock
        t_ns = clock.reach(ep.start_ns + int(steps) * clock.dt_ns) if ep.steps == 0 else clock.t_ns
        live = self._live_for(ep)
        batch: Batch = []
        if ep.steps > 0:
            xy = np.column_stack([ep.xs, ep.ys])
            if path_length is None:
                path_length = _path_length(xy)
            if turning_points is None:
                turning_points = _turning_points(xy)
            if ep.to_file or live:
                batch.append((TOPIC_PATH, ep.path.message(t_ns)))
        summary = EpisodeSummary(
            episode=ep.index,
            world=ep.world.id,
            outcome=str(outcome),
            steps=int(steps),
            reward=float(reward),
            path_length=None if path_length is None else float(path_length),
            turning_points=None if turning_points is None else int(turning_points),
            start_s=clock.sim_s(ep.start_ns),
            end_s=clock.sim_s(t_ns),
        )
        self._episode = None
        batch.append((TOPIC_EPISODE, end_line(summary, t_ns, ep.label)))
        # the end goes with the episode's steps: the next begin_episode checks for a new part
        self._write(batch, t_ns, ep.to_file, rotate=False, live=live)
        return summary

    def log_train(self, scalars: Mapping[str, Any], t: float | None = None) -> None:
        """Record one training episode's scalars on ``/train`` (see ``TRAIN_SCHEMA``).

        Args:
            scalars: Name -> value (episode, step, reward, loss, success_rate_100, epsilon,
                r_ate, ...); any JSON-able value.
            t: Simulated time (s), e.g. ``env_steps * dt``; the current clock when omitted.
                The clock never goes backwards.
        """
        self._log_json(TOPIC_TRAIN, scalars, t)

    def log_validation(self, results: Mapping[str, Any], t: float | None = None) -> None:
        """Record a validation's results on ``/validation`` (see ``VALIDATION_SCHEMA``).

        Args:
            results: Name -> value (step, success_rate, collision_rate, spl, ...).
            t: Simulated time (s), as for :meth:`log_train`.
        """
        self._log_json(TOPIC_VALIDATION, results, t)

    def close(self) -> None:
        """End any open episode (outcome ``interrupted``), finish the file, stop the live server.

        Idempotent. Safe to call from a signal handler: a close that arrives while a message is
        being written happens right after that write.
        """
        if self.closed:
            return
        if self._guard.busy:
            self._guard.close_pending = True
            return
        try:
            ep = self._episode
            if ep is not None:
                self.end_episode("interrupted", steps=ep.steps, reward=ep.reward_sum)
        finally:
            if not self.closed:
                self._out.closed = True
                try:
                    self._out.close()
                finally:
                    SIGINT_GUARD.raise_pending()

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ---------------------------------------------------------------- internals

    def _maybe_rotate(self) -> None:
        """Start the next file when it is due; an open episode continues in it."""
        out = self._out
        if not out.next_part_due():
            return
        out.next_part()
        ep = self._episode
        if self.closed or ep is None or not ep.to_file:
            return
        t_ns = self._clock.t_ns
        t0 = self._clock.sim_s(ep.start_ns)
        fields = {"episode": ep.index, "world": ep.world.id, "t0": t0, **ep.label}
        batch = [(TOPIC_EPISODE, episode_line(format_tokens("continue", fields), t_ns))]
        batch += self._encoder.pose(ep.xs[-1], ep.ys[-1], ep.yaw, t_ns)
        self._write(batch, t_ns, to_file=True, rotate=False, live=False)
        out.send_world(ep.world, t_ns, to_file=True, live=False)
        path = [(TOPIC_PATH, ep.path.message(t_ns, clear=True))]
        self._write(path, t_ns, to_file=True, rotate=False, live=False)

    def _log_json(self, topic: str, values: Mapping[str, Any], t: float | None) -> None:
        if self._check_closed():
            return
        clock = self._clock
        t_ns = clock.t_ns if t is None else clock.reach(clock.at(t))
        if self._out.file is None and not self._out.live_on():
            return
        payload = {"t": clock.sim_s(t_ns)}
        payload.update(values)
        self._write([(topic, dumps(payload))], t_ns, to_file=True)

    def _live_for(self, ep: Episode) -> bool:
        """Whether a subscribed live client is shown episode ``ep`` (every ``--live-every``-th)."""
        return self.live is not None and self.live.wants_episode(ep.index)

    def _write(
        self, batch: Batch, t_ns: int, to_file: bool, rotate: bool = True, live: bool = True
    ) -> None:
        """Write a batch to the file (when ``to_file``) and to subscribed live clients.

        The file first gets the kept steps, so that it keeps log order.
        """
        out = self._out
        if to_file and out.file is not None:
            self._calls += 1
            out.write_steps()
            if rotate and (self._calls & 31) == 0 and out.rotates:
                self._maybe_rotate()
            out.to_file(batch, t_ns)
        if live:
            ep = self._episode
            out.to_live(batch, t_ns, None if ep is None else ep.world)

    def _check_closed(self) -> bool:
        closed = self.closed
        if closed and not self._warned_closed:
            self._warned_closed = True
            parts = self._out.parts
            name = None if parts is None else parts.base_path
            log.warning("recorder %s is closed; further messages are dropped", name)
        return closed


def _check_angles(ray_angles: NDArray[np.float64] | Sequence[float]) -> NDArray[np.float64]:
    angles = np.asarray(ray_angles, dtype=np.float64).reshape(-1)
    if len(angles) < 2:
        raise InputError(f"need at least two ray angles, got {angles.tolist()}")
    spacing = np.diff(angles)
    if np.any(spacing <= 0) or np.ptp(spacing) > 1e-6:
        log.warning("ray angles %s are not evenly spaced; /lidar assumes so", angles.tolist())
    return angles
