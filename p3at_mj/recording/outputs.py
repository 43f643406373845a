"""Where a recorder's messages go: the file (its parts, the steps kept for a batch), the live view.

:class:`Outputs` holds the sinks of one :class:`~p3at_mj.recording.Recorder`: the current MCAP
part (:class:`~p3at_mj.recording.rotation.FileParts`), the steps waiting for their batch
(:class:`~p3at_mj.recording.episode.KeptSteps`), the world each sink holds, and the
:class:`~p3at_mj.recording.sinks.LiveServer`. The recorder decides what to write and when a new
part begins; this module writes it, in log order, under the recorder's write guard.
"""

from __future__ import annotations

import json

from p3at_mj.recording.encoding import Batch, StepEncoder, serialized
from p3at_mj.recording.episode import KeptStep, KeptSteps
from p3at_mj.recording.foxglove_scene import build_scene
from p3at_mj.recording.guard import WriteGuard
from p3at_mj.recording.rotation import FileParts
from p3at_mj.recording.schemas import TOPIC_PATH, TOPIC_STEP, TOPIC_TF, TOPIC_WORLD
from p3at_mj.recording.sinks import LiveServer, McapSink
from p3at_mj.robot import RobotParams
from p3at_mj.worlds.world import World


class Outputs:
    """The file and the live view of a recording, written in log order.

    Args:
        parts: The recording's files (``None``: no file); the first is opened here.
        live: The live server, or ``None``.
        encoder: The encoder of the per-step messages.
        guard: The recorder's write guard (a close from a signal handler waits for a write).
        robot: The robot drawn in each scene.
        max_wait_s: Longest wall-clock wait (s) of a kept step before its batch is written.
        log_rays: Whether each step also gets ``/rays``.
    """

    def __init__(
        self,
        parts: FileParts | None,
        live: LiveServer | None,
        encoder: StepEncoder,
        guard: WriteGuard,
        robot: RobotParams,
        max_wait_s: float | None,
        log_rays: bool,
    ) -> None:
        self.parts = parts
        self.live = live
        self.encoder = encoder
        self.guard = guard
        self.robot = robot
        self.log_rays = log_rays
        self.kept = KeptSteps(max_wait_s)
        self.closed = False
        """Set by the recorder's close: nothing is written afterwards."""
        self.live_world: str | None = None
        self.file: McapSink | None = None if parts is None else parts.open_next()

    @property
    def rotates(self) -> bool:
        """Whether the file is split into parts."""
        return self.parts is not None and self.parts.rotates

    def live_on(self) -> bool:
        """Whether a live client is subscribed."""
        return self.live is not None and self.live.active

    def next_part_due(self) -> bool:
        """Whether the current file should end here and the next part begin."""
        f, parts = self.file, self.parts
        if f is None or parts is None or self.closed:  # closed by a handler during a write
            return False
        return parts.due(f)

    def next_part(self) -> None:
        """Close the current file and open the next part."""
        assert self.file is not None and self.parts is not None
        with self.guard:
            self.file.close()
            self.file = self.parts.open_next()

    def send_world(self, world: World, t_ns: int, *, to_file: bool, live: bool) -> None:
        """``/world`` (and the world's attachment) to each sink that does not hold it yet.

        Args:
            world: The world.
            t_ns: Log time (ns).
            to_file: Whether the file should hold it.
            live: Whether the live view should.
        """
        f = self.file if to_file else None
        server = self.live if live else None
        need_file = f is not None and f.scene_world != world.id
        need_live = server is not None and (self.live_world != world.id or server.rejoined)
        if not (need_file or need_live or (f is not None and world.id not in f.attached)):
            return
        scene = build_scene(world, t_ns, robot=self.robot)
        batch = [(TOPIC_WORLD, serialized(scene))]
        if need_live and server is not None:
            server.rejoined = False
            self.live_world = world.id
            server.write([*batch, (TOPIC_TF, self.encoder.lidar_tf(t_ns))], t_ns)
        if f is None:
            return
        with self.guard:
            if need_file:
                f.write(batch, t_ns)
                f.scene_world = world.id
            if world.id not in f.attached:
                f.attached.add(world.id)
                data = json.dumps(world.to_dict(), separators=(",", ":")).encode()
                f.attach(f"{world.id}/world.json", "application/json", data, t_ns)

    def to_file(self, batch: Batch, t_ns: int) -> None:
        """Write a batch to the file, after the kept steps (log order)."""
        if self.file is None:
            return
        self.write_steps()
        if self.closed:  # closed by a signal handler while the batch was being built
            return
        with self.guard:
            self.file.write(batch, t_ns)

    def to_live(self, batch: Batch, t_ns: int, world: World | None) -> None:
        """Send a batch to subscribed live clients (first the scene, to a client just joined)."""
        server = self.live
        if server is None or not server.active or self.closed:
            return
        if server.rejoined and world is not None:
            self.send_world(world, t_ns, to_file=False, live=True)
        server.write(batch, t_ns)

    def keep(self, step: KeptStep) -> bool:
        """Keep a step for the file's next batch; whether the batch was written."""
        if not self.kept.keep(step):
            return False
        self.write_steps()
        return True

    def write_steps(self) -> None:
        """Serialise and write the kept steps."""
        if self.file is None or not self.kept.steps:
            return
        with self.guard:
            self._emit_steps()

    def _emit_steps(self) -> None:
        """The kept steps' messages into the file (the caller holds the write guard)."""
        f = self.file
        assert f is not None
        encoder, rays = self.encoder, self.log_rays
        for kept in self.kept.take():
            t_ns = kept.t_ns
            batch = encoder.step(kept.x, kept.y, kept.yaw, kept.ranges, t_ns, rays)
            batch.append((TOPIC_STEP, kept.step))
            if kept.points is not None:
                batch.append((TOPIC_PATH, kept.path.message(t_ns, kept.points)))
            f.write(batch, t_ns)

    def close(self) -> None:
        """Write what is left, finish the file, stop the live server."""
        try:
            if self.file is not None:
                with self.guard.closing():
                    try:
                        if self.kept.steps:  # none wait after an episode's end; this is for errors
                            self._emit_steps()
                    finally:
                        self.file.close()
        finally:
            if self.live is not None:
                self.live.close()
