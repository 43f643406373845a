"""Foxglove MCAP recorder: what the robot did, for viewing in Foxglove and for ``p3at log``.

Writing
-------
:class:`Recorder` writes MCAP files with Foxglove's well-known protobuf schemas
(``foxglove_schemas_protobuf``) and JSON (with a JSON schema) for free-form scalars. One
simulation clock gives every message its log time, publish time and header timestamp, in
nanoseconds of simulated time. Across episodes the clock only moves forward: episode ``k`` starts
where episode ``k - 1`` ended, so log time never decreases within a file or across rotated files.

Topics:

============  =========================  ==================================================
topic         schema                     content
============  =========================  ==================================================
``/tf``       ``foxglove.FrameTransform``  ``world -> base_link`` every step; ``base_link ->
                                           lidar`` at every episode start
``/lidar``    ``foxglove.LaserScan``       the rays' ranges (m), right (-90 deg) to left, in
                                           the ``lidar`` frame
``/world``    ``foxglove.SceneUpdate``     floor, arena walls, every obstacle in its true
                                           shape, start and goal markers, the A* reference
                                           path, the robot body; sent when the world changes
``/path``     ``foxglove.SceneUpdate``     the driven path: a new line entity per chunk of
                                           ``path_every`` steps, replaced by one whole-path
                                           entity at episode end (O(N) bytes per episode)
``/rays``     ``foxglove.SceneUpdate``     the rays as lines in the ``lidar`` frame, coloured
                                           red (near) to green (far)
``/step``     JSON                         episode, step, t, pose and every ``step_info`` key
``/episode``  ``foxglove.Log``             one line at start and one at end of each episode
``/train``    JSON                         training scalars (loss, success rate, ...)
============  =========================  ==================================================

Every file also holds metadata records (the ``metadata`` dict given to the recorder plus a
``p3at.recorder`` record) and one attachment ``<world id>/world.json`` per distinct world.

The ``/episode`` lines are ``key=value`` tokens (``shlex`` quoting), readable in Foxglove's Log
panel and parsed back by :func:`read_summary`::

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
a summary; to bound that loss, ``rotate_every_s`` (wall-clock seconds) and ``max_bytes`` start a
new file, ``run.mcap`` then ``run-0001.mcap``, ``run-0002.mcap``, ... Each finished file is a
complete, valid MCAP that stands alone: it repeats the metadata, the scene and the attachment of
the world in use. :attr:`Recorder.paths` lists the files written.

Reading
-------
:func:`read_summary` scans one file (channels, counts, time span, metadata, attachments and one
:class:`EpisodeSummary` per episode, taken from the ``/episode`` end lines or, for an episode with
no end line, recomputed from ``/tf``). ``p3at log`` (:mod:`p3at_mj.log_cli`) prints it.
"""

from __future__ import annotations

import json
import logging
import math
import shlex
import signal
import threading
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO, Any

import numpy as np
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap.exceptions import InvalidMagic
from mcap.records import Attachment, Channel, Footer, Header, Message, Metadata, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType
from mcap.writer import Writer as McapWriter
from mcap_protobuf.schema import build_file_descriptor_set

from p3at_mj import __version__
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.paths import path_length as _path_length
from p3at_mj.paths import turning_points as _turning_points
from p3at_mj.worlds.spec import Obstacle, World

log = logging.getLogger(__name__)

FORMAT_VERSION = "1"
"""Version of the topic layout written by :class:`Recorder` (``p3at.recorder`` metadata)."""

WORLD_FRAME = "world"
BASE_FRAME = "base_link"
LIDAR_FRAME = "lidar"

TOPIC_TF = "/tf"
TOPIC_LIDAR = "/lidar"
TOPIC_WORLD = "/world"
TOPIC_PATH = "/path"
TOPIC_RAYS = "/rays"
TOPIC_STEP = "/step"
TOPIC_EPISODE = "/episode"
TOPIC_TRAIN = "/train"

_PROTO_TOPICS: dict[str, type] = {
    TOPIC_TF: FrameTransform,
    TOPIC_LIDAR: LaserScan,
    TOPIC_WORLD: SceneUpdate,
    TOPIC_PATH: SceneUpdate,
    TOPIC_RAYS: SceneUpdate,
    TOPIC_EPISODE: Log,
}

STEP_SCHEMA: dict[str, Any] = {
    "title": "p3at.Step",
    "description": "One control step: the pose after it and every value the env reported.",
    "type": "object",
    "properties": {
        "episode": {"type": "integer"},
        "step": {"type": "integer", "description": "steps taken in this episode"},
        "t": {"type": "number", "description": "simulated time (s) on the recorder clock"},
        "x": {"type": "number"},
        "y": {"type": "number"},
        "yaw": {"type": "number"},
        "action": {"description": "the action index (or vector) applied"},
        "reward": {"type": "number"},
        "reward_terms": {
            "type": "object",
            "description": "each term of the reward, name -> value",
            "additionalProperties": {"type": "number"},
        },
        "r_ate": {"type": "number"},
        "q_values": {"type": "array", "items": {"type": "number"}},
        "epsilon": {"type": "number"},
    },
    "additionalProperties": True,
}
"""JSON schema of ``/step`` messages (any extra ``step_info`` key is kept as given)."""

TRAIN_SCHEMA: dict[str, Any] = {
    "title": "p3at.Train",
    "description": "Training scalars at one point of a run.",
    "type": "object",
    "properties": {
        "t": {"type": "number", "description": "simulated time (s) on the recorder clock"},
        "loss": {"type": "number"},
        "episode_reward": {"type": "number"},
        "success_rate": {"type": "number"},
        "epsilon": {"type": "number"},
        "r_ate": {"type": "number"},
        "steps_per_s": {"type": "number"},
        "env_steps": {"type": "integer"},
    },
    "additionalProperties": True,
}
"""JSON schema of ``/train`` messages."""

# Colours (r, g, b, a).
_FLOOR = (0.85, 0.85, 0.82, 1.0)
_ARENA_WALL = (0.35, 0.35, 0.38, 1.0)
_OBSTACLE = (0.80, 0.45, 0.20, 1.0)
_WALL_PIECE = (0.50, 0.50, 0.55, 1.0)
_START = (0.10, 0.75, 0.20, 1.0)
_GOAL = (0.90, 0.10, 0.10, 0.8)
_REFERENCE = (0.15, 0.35, 0.95, 1.0)
_DRIVEN = (0.85, 0.10, 0.75, 1.0)
_ROBOT = (0.95, 0.80, 0.10, 0.6)
_TEXT = (0.05, 0.05, 0.05, 1.0)


# --------------------------------------------------------------------------------------------
# Small helpers
# --------------------------------------------------------------------------------------------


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


def _set_time(stamp: Any, t_ns: int) -> None:
    stamp.seconds, stamp.nanos = divmod(t_ns, 1_000_000_000)


def _set_color(color: Any, rgba: Sequence[float]) -> None:
    color.r, color.g, color.b, color.a = rgba


def _set_pose(pose: Any, x: float, y: float, z: float, yaw: float) -> None:
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    pose.orientation.x = 0.0
    pose.orientation.y = 0.0
    pose.orientation.z = math.sin(0.5 * yaw)
    pose.orientation.w = math.cos(0.5 * yaw)


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, (set, frozenset)):
        return sorted(obj)
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"cannot write a {type(obj).__name__} to JSON")


def _finite(obj: Any) -> Any:
    """Replace NaN and infinities by ``None`` (JSON has no such numbers)."""
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {k: _finite(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_finite(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _finite(obj.tolist())
    if isinstance(obj, np.generic):
        return _finite(obj.item())
    return obj


def _dumps(payload: Mapping[str, Any]) -> bytes:
    try:
        text = json.dumps(payload, default=_json_default, separators=(",", ":"), allow_nan=False)
    except ValueError:
        text = json.dumps(_finite(dict(payload)), default=_json_default, separators=(",", ":"))
    return text.encode()


def _json_text(value: Any) -> str:
    return json.dumps(_finite(value), default=_json_default, separators=(",", ":"))


def _format_tokens(kind: str, fields: Mapping[str, object]) -> str:
    parts = [kind]
    for key, value in fields.items():
        if value is None:
            continue
        shown = f"{value:.6g}" if isinstance(value, float) else str(value)
        parts.append(shlex.quote(f"{key}={shown}"))
    return " ".join(parts)


def _parse_tokens(text: str) -> tuple[str, dict[str, str]]:
    try:
        tokens = shlex.split(text)
    except ValueError:
        return "", {}
    if not tokens:
        return "", {}
    fields = {}
    for token in tokens[1:]:
        key, sep, value = token.partition("=")
        if sep:
            fields[key] = value
    return tokens[0], fields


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


_SCHEMA_DATA: dict[type, bytes] = {}


def _schema_data(cls: type) -> bytes:
    if cls not in _SCHEMA_DATA:
        _SCHEMA_DATA[cls] = build_file_descriptor_set(cls).SerializeToString()
    return _SCHEMA_DATA[cls]


# --------------------------------------------------------------------------------------------
# Scene construction (world -> SceneUpdate)
# --------------------------------------------------------------------------------------------


def _triangulate(outline: Sequence[tuple[float, float]]) -> np.ndarray:
    """Triangle indices of a simple polygon (convex or concave), counter-clockwise output."""
    import mapbox_earcut

    xy = np.asarray(outline, dtype=np.float64).reshape(-1, 2)
    idx = mapbox_earcut.triangulate_float64(xy, np.array([len(xy)], dtype=np.uint32))
    tris = np.asarray(idx, dtype=np.int64).reshape(-1, 3)
    # Make every triangle counter-clockwise seen from above (+z normal).
    a, b, c = xy[tris[:, 0]], xy[tris[:, 1]], xy[tris[:, 2]]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    flip = cross < 0
    tris[flip] = tris[flip][:, [0, 2, 1]]
    return tris


def prism_triangles(outline: Sequence[tuple[float, float]], height: float) -> np.ndarray:
    """A closed vertical prism over a polygon outline, as a triangle list.

    Args:
        outline: The footprint ``[(x, y), ...]``, convex or concave, either orientation.
        height: Height of the prism (m); the base lies at z = 0.

    Returns:
        ``(3 * T, 3)`` vertices, three per triangle: the top cap, the bottom cap and two
        triangles per side.
    """
    xy = np.asarray(outline, dtype=np.float64).reshape(-1, 2)
    n = len(xy)
    tris = _triangulate(xy)
    top = np.column_stack([xy, np.full(n, height)])
    bottom = np.column_stack([xy, np.zeros(n)])
    pieces = [top[tris].reshape(-1, 3), bottom[tris[:, [0, 2, 1]]].reshape(-1, 3)]
    area = 0.5 * float(np.sum(xy[:, 0] * np.roll(xy[:, 1], -1) - np.roll(xy[:, 0], -1) * xy[:, 1]))
    order = range(n) if area >= 0 else range(n - 1, -1, -1)
    ring = list(order)
    sides = []
    for k in range(n):
        i, j = ring[k], ring[(k + 1) % n]
        sides += [bottom[i], bottom[j], top[j], bottom[i], top[j], top[i]]
    pieces.append(np.asarray(sides))
    return np.concatenate(pieces)


def _entity(update: Any, eid: str, t_ns: int, frame: str = WORLD_FRAME) -> Any:
    entity = update.entities.add(id=eid, frame_id=frame)
    _set_time(entity.timestamp, t_ns)
    return entity


def _add_kv(entity: Any, **items: object) -> None:
    for key, value in items.items():
        entity.metadata.add(key=key, value=str(value))


def _add_obstacle(entity: Any, ob: Obstacle) -> None:
    color = _WALL_PIECE if ob.role == "wall" else _OBSTACLE
    if ob.kind == "box":
        hx, hy = ob.size
        cube = entity.cubes.add()
        _set_pose(cube.pose, ob.x, ob.y, 0.5 * ob.height, ob.yaw)
        cube.size.x, cube.size.y, cube.size.z = 2 * hx, 2 * hy, ob.height
        _set_color(cube.color, color)
    elif ob.kind == "cylinder":
        (r,) = ob.size
        cyl = entity.cylinders.add(bottom_scale=1.0, top_scale=1.0)
        _set_pose(cyl.pose, ob.x, ob.y, 0.5 * ob.height, ob.yaw)
        cyl.size.x, cyl.size.y, cyl.size.z = 2 * r, 2 * r, ob.height
        _set_color(cyl.color, color)
    else:
        tri = entity.triangles.add()
        _set_pose(tri.pose, ob.x, ob.y, 0.0, ob.yaw)
        for px, py, pz in prism_triangles(ob.vertices, ob.height).tolist():
            p = tri.points.add()
            p.x, p.y, p.z = px, py, pz
        _set_color(tri.color, color)


def build_scene(
    world: World,
    t_ns: int,
    *,
    wall_thickness: float = 0.1,
    body_size: tuple[float, float, float] = (0.508, 0.497, 0.217),
    body_offset: tuple[float, float, float] = (0.0, 0.0, 0.0575),
) -> SceneUpdate:
    """The ``/world`` scene of a world: floor, walls, obstacles, start, goal, reference path.

    The update first deletes every entity previously sent on the topic, so that switching worlds
    leaves nothing of the old one. Entity ids: ``floor``, ``arena_wall/<i>``, ``obstacle/<i>``
    (``i`` = index in ``world.obstacles``, metadata ``kind`` and ``role``), ``start``, ``goal``,
    ``reference_path``, ``robot`` (a box in ``base_link``, frame-locked).

    Args:
        world: The world to draw.
        t_ns: Timestamp of the entities (ns).
        wall_thickness: Thickness of the implied arena walls (m).
        body_size: Size of the box drawn for the robot (m).
        body_offset: Centre of that box in ``base_link`` (m).

    Returns:
        The scene update.
    """
    update = SceneUpdate()
    deletion = update.deletions.add(type=SceneEntityDeletion.ALL)
    _set_time(deletion.timestamp, t_ns)
    xmin, ymin, xmax, ymax = world.arena
    wall_h = world.config.obstacle_height
    w = wall_thickness
    cx, cy = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax)
    sx, sy = xmax - xmin, ymax - ymin

    floor = _entity(update, "floor", t_ns)
    _add_kv(floor, world=world.id)
    cube = floor.cubes.add()
    _set_pose(cube.pose, cx, cy, -0.005, 0.0)
    cube.size.x, cube.size.y, cube.size.z = sx + 2 * w, sy + 2 * w, 0.01
    _set_color(cube.color, _FLOOR)

    walls = (
        (cx, ymin - 0.5 * w, sx + 2 * w, w),
        (cx, ymax + 0.5 * w, sx + 2 * w, w),
        (xmin - 0.5 * w, cy, w, sy),
        (xmax + 0.5 * w, cy, w, sy),
    )
    for i, (x, y, lx, ly) in enumerate(walls):
        entity = _entity(update, f"arena_wall/{i}", t_ns)
        cube = entity.cubes.add()
        _set_pose(cube.pose, x, y, 0.5 * wall_h, 0.0)
        cube.size.x, cube.size.y, cube.size.z = lx, ly, wall_h
        _set_color(cube.color, _ARENA_WALL)

    for i, ob in enumerate(world.obstacles):
        entity = _entity(update, f"obstacle/{i}", t_ns)
        _add_kv(entity, kind=ob.kind, role=ob.role)
        _add_obstacle(entity, ob)

    sx0, sy0, syaw = world.start
    start = _entity(update, "start", t_ns)
    arrow = start.arrows.add(shaft_length=0.4, shaft_diameter=0.06, head_length=0.15)
    arrow.head_diameter = 0.15
    _set_pose(arrow.pose, sx0, sy0, 0.02, syaw)
    _set_color(arrow.color, _START)
    text = start.texts.add(billboard=True, font_size=0.25, text="start")
    _set_pose(text.pose, sx0, sy0, 0.5, 0.0)
    _set_color(text.color, _TEXT)

    gx, gy = world.goal
    goal = _entity(update, "goal", t_ns)
    cyl = goal.cylinders.add(bottom_scale=1.0, top_scale=1.0)
    _set_pose(cyl.pose, gx, gy, 0.01, 0.0)
    cyl.size.x, cyl.size.y, cyl.size.z = 0.5, 0.5, 0.02
    _set_color(cyl.color, _GOAL)
    text = goal.texts.add(billboard=True, font_size=0.25, text="goal")
    _set_pose(text.pose, gx, gy, 0.5, 0.0)
    _set_color(text.color, _TEXT)

    if world.reference_path:
        ref = _entity(update, "reference_path", t_ns)
        _add_kv(ref, length=f"{world.reference_length:.3f}")
        line = ref.lines.add(type=LinePrimitive.LINE_STRIP, thickness=0.03)
        _set_pose(line.pose, 0.0, 0.0, 0.0, 0.0)
        for px, py in world.reference_path:
            p = line.points.add()
            p.x, p.y, p.z = float(px), float(py), 0.015
        _set_color(line.color, _REFERENCE)

    robot = _entity(update, "robot", t_ns, frame=BASE_FRAME)
    robot.frame_locked = True
    cube = robot.cubes.add()
    _set_pose(cube.pose, *body_offset, 0.0)
    cube.size.x, cube.size.y, cube.size.z = body_size
    _set_color(cube.color, _ROBOT)
    return update


# --------------------------------------------------------------------------------------------
# Writing
# --------------------------------------------------------------------------------------------


class _McapFile:
    """One MCAP file with every recorder channel registered up front."""

    def __init__(self, path: Path, chunk_size: int) -> None:
        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self.stream: IO[bytes] = path.open("wb")
        self.writer = McapWriter(
            self.stream, chunk_size=chunk_size, compression=CompressionType.ZSTD
        )
        self.writer.start(profile="", library=f"p3at_mj/{__version__} mcap-python")
        self.channels: dict[str, int] = {}
        for topic, cls in _PROTO_TOPICS.items():
            schema_id = self.writer.register_schema(
                name=cls.DESCRIPTOR.full_name, encoding="protobuf", data=_schema_data(cls)
            )
            self.channels[topic] = self.writer.register_channel(topic, "protobuf", schema_id)
        for topic, schema in ((TOPIC_STEP, STEP_SCHEMA), (TOPIC_TRAIN, TRAIN_SCHEMA)):
            schema_id = self.writer.register_schema(
                name=schema["title"], encoding="jsonschema", data=json.dumps(schema).encode()
            )
            self.channels[topic] = self.writer.register_channel(topic, "json", schema_id)
        self.attached: set[str] = set()
        self.scene_world: str | None = None
        self.messages = 0
        self.opened = time.monotonic()

    def close(self) -> None:
        try:
            self.writer.finish()
        finally:
            self.stream.close()


@dataclass
class EpisodeSummary:
    """What one episode did, as written to (and read back from) its ``/episode`` end line.

    Attributes:
        episode: Episode number given to :meth:`Recorder.begin_episode`.
        world: World id.
        outcome: How it ended (``success``, ``collision``, ``timeout``, ..., ``interrupted`` when
            the recorder was closed during it, ``incomplete`` when the file holds no end line).
        steps: Control steps taken.
        reward: Episode return.
        path_length: Length of the driven path (m); ``None`` when no pose was logged.
        turning_points: Turning points of the driven path; ``None`` when no pose was logged.
        start_s: Clock time of the episode start (s).
        end_s: Clock time of the episode end (s).
    """

    episode: int
    world: str
    outcome: str
    steps: int
    reward: float | None
    path_length: float | None
    turning_points: int | None
    start_s: float
    end_s: float


@dataclass
class _Episode:
    index: int
    world: World
    start_ns: int
    xs: list[float]
    ys: list[float]
    steps: int = 0
    reward_sum: float = 0.0
    chunk_start: int = 0
    chunks: int = 0


class Recorder:
    """Writes an evaluation or training run to MCAP for Foxglove (see the module docstring).

    Typical use::

        with Recorder("logs/run/eval.mcap", metadata={"config": cfg, "seed": "3"},
                      ray_angles=spec.ray_angles) as rec:
            rec.begin_episode(world, episode=0)
            for ...:
                rec.log_step((x, y, yaw), ranges, {"action": a, "reward": r, ...})
            rec.end_episode("success", steps=n, reward=ret)

    Args:
        path: The file to write (``.mcap``); rotated parts go next to it (:func:`part_path`).
        metadata: Run metadata: each dict value becomes a metadata record of that name (values
            that are not strings are written as JSON), the plain values together form a ``run``
            record (e.g. ``seed``, ``git_commit``).
        ray_angles: Bearings of the rays in the lidar frame (rad), right to left, evenly spaced
            (LaserScan assumes so); defaults to 9 rays from -90 to +90 degrees.
        dt: Control period (s): the clock advance of each :meth:`log_step` without ``t``.
        max_range: Range (m) drawn green in ``/rays``; shorter rays shade to red.
        rotate_every_s: Start a new file after this many wall-clock seconds (``None``: never).
        max_bytes: Start a new file once the current one holds about this many bytes.
        path_every: Steps per ``/path`` chunk.
        log_rays: Whether to write ``/rays`` each step.
        chunk_size: Uncompressed MCAP chunk size (bytes); zstd-compressed.
        base_height: Height of ``base_link`` above the floor (m) in ``/tf``.
        lidar_offset: Position of the lidar in ``base_link`` (m).
        body_size: Size of the box drawn for the robot (m).
        body_offset: Centre of that box in ``base_link`` (m).
        wall_thickness: Thickness of the drawn arena walls (m).
    """

    def __init__(
        self,
        path: str | Path,
        metadata: Mapping[str, str | Mapping[str, Any]] | None = None,
        ray_angles: np.ndarray | Sequence[float] | None = None,
        *,
        dt: float = 0.1,
        max_range: float = 4.0,
        rotate_every_s: float | None = None,
        max_bytes: int | None = None,
        path_every: int = 10,
        log_rays: bool = True,
        chunk_size: int = 1 << 20,
        base_height: float = 0.111,
        lidar_offset: tuple[float, float, float] = (0.0, 0.0, 0.219),
        body_size: tuple[float, float, float] = (0.508, 0.497, 0.217),
        body_offset: tuple[float, float, float] = (0.0, 0.0, 0.0575),
        wall_thickness: float = 0.1,
    ) -> None:
        if dt <= 0:
            raise InputError(f"recorder dt must be positive, got {dt}")
        if path_every < 1:
            raise InputError(f"path_every must be at least 1, got {path_every}")
        if rotate_every_s is not None and rotate_every_s <= 0:
            raise InputError(f"rotate_every_s must be positive, got {rotate_every_s}")
        if max_bytes is not None and max_bytes <= 0:
            raise InputError(f"max_bytes must be positive, got {max_bytes}")
        angles = (
            np.linspace(-math.pi / 2, math.pi / 2, 9)
            if ray_angles is None
            else np.asarray(ray_angles, dtype=np.float64).reshape(-1)
        )
        if len(angles) < 2:
            raise InputError(f"need at least two ray angles, got {angles.tolist()}")
        spacing = np.diff(angles)
        if np.any(spacing <= 0) or np.ptp(spacing) > 1e-6:
            log.warning("ray angles %s are not evenly spaced; /lidar assumes so", angles.tolist())
        self.base_path = Path(path)
        self.paths: list[Path] = []
        self.dt = float(dt)
        self.ray_angles = angles
        self.max_range = float(max_range)
        self.rotate_every_s = rotate_every_s
        self.max_bytes = max_bytes
        self.path_every = int(path_every)
        self.log_rays = log_rays
        self._chunk_size = int(chunk_size)
        self._dt_ns = round(self.dt * 1e9)
        self._base_height = float(base_height)
        self._lidar_offset = tuple(float(v) for v in lidar_offset)
        self._scene_kwargs = {
            "wall_thickness": wall_thickness,
            "body_size": tuple(body_size),
            "body_offset": tuple(body_offset),
        }
        self._metadata = self._metadata_records(metadata or {})
        self._t_ns = 0
        self._episode: _Episode | None = None
        self._closed = False
        self._busy = False
        self._close_pending = False
        self._warned_closed = False
        self._calls = 0
        self._cos = np.cos(angles).tolist()
        self._sin = np.sin(angles).tolist()
        self._build_templates()
        self._file = self._open(0)
        _GUARD.acquire()

    # ---------------------------------------------------------------- public API

    @classmethod
    def for_env(
        cls, path: str | Path, env: Any, metadata: dict[str, Any] | None = None, **kwargs: Any
    ) -> Recorder:
        """A recorder set up for a :class:`~p3at_mj.env.NavEnv` (or a wrapper of it).

        The ray angles, control period, lidar range and the robot's frames come from the env's
        compiled model, so the log cannot disagree with the simulation.

        Args:
            path: The MCAP file.
            env: The env whose episodes will be logged.
            metadata: Metadata records (config, seed, commit, ...).
            **kwargs: Further :class:`Recorder` arguments (rotation, ``path_every``, ...).

        Returns:
            The recorder.
        """
        nav = env.unwrapped
        robot = nav.robot
        lidar_z = robot.lidar_height - robot.wheel_radius  # base_link sits at axle height
        return cls(
            path,
            metadata=metadata,
            ray_angles=list(nav.ray_angles),
            dt=float(nav.dt),
            max_range=float(nav.max_range),
            base_height=float(robot.wheel_radius),
            lidar_offset=(robot.lidar_offset[0], robot.lidar_offset[1], lidar_z),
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

    def begin_episode(
        self, world: World, episode: int, pose: tuple[float, float, float] | None = None
    ) -> None:
        """Start an episode: scene (if the world changed), attachment, start line, start pose.

        An episode still open is first ended with outcome ``aborted``.

        Args:
            world: The world the episode runs in.
            episode: The episode number (free; written to the logs).
            pose: The robot's initial ``(x, y, yaw)``; ``world.start`` when omitted. It is the
                first point of the driven path.
        """
        if self._check_closed():
            return
        if self._episode is not None:
            ep = self._episode
            self.end_episode("aborted", steps=ep.steps, reward=ep.reward_sum)
        self._maybe_rotate()
        x, y, yaw = (float(v) for v in (pose if pose is not None else world.start))
        t_ns = self._t_ns
        ep = _Episode(index=int(episode), world=world, start_ns=t_ns, xs=[x], ys=[y])
        self._episode = ep
        line = _format_tokens("start", {"episode": ep.index, "world": world.id})
        batch = [(TOPIC_EPISODE, self._log_line(line, t_ns, Log.INFO))]
        batch += self._world_messages(world, t_ns)
        clear = SceneUpdate()
        _set_time(clear.deletions.add(type=SceneEntityDeletion.ALL).timestamp, t_ns)
        batch.append((TOPIC_PATH, clear.SerializeToString()))
        batch += self._pose_messages(x, y, yaw, t_ns)
        self._write(batch, t_ns)

    def log_step(
        self,
        pose: tuple[float, float, float] | Sequence[float] | np.ndarray,
        ranges: np.ndarray | Sequence[float],
        step_info: Mapping[str, Any] | None = None,
        t: float | None = None,
    ) -> None:
        """Record one control step: ``/tf``, ``/lidar``, ``/rays``, ``/step`` (and ``/path``).

        Args:
            pose: ``(x, y, yaw)`` of ``base_link`` after the step (m, m, rad).
            ranges: The ray ranges (m), in the order of ``ray_angles``.
            step_info: Values to write on ``/step`` (action, reward, reward_terms, r_ate,
                q_values, epsilon, any other JSON-able value; numpy values are converted).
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
        self._t_ns = t_ns
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        ep.xs.append(x)
        ep.ys.append(y)
        ep.steps += 1
        info = step_info or {}
        reward = info.get("reward")
        if isinstance(reward, (int, float, np.number)) and not isinstance(reward, bool):
            ep.reward_sum += float(reward)
        secs, nanos = divmod(t_ns, 1_000_000_000)

        tf = self._tf_base
        tf.timestamp.seconds, tf.timestamp.nanos = secs, nanos
        tf.translation.x, tf.translation.y = x, y
        tf.rotation.z, tf.rotation.w = math.sin(0.5 * yaw), math.cos(0.5 * yaw)
        batch = [(TOPIC_TF, tf.SerializeToString())]

        rl = ranges.tolist() if isinstance(ranges, np.ndarray) else [float(r) for r in ranges]
        scan = self._scan
        scan.timestamp.seconds, scan.timestamp.nanos = secs, nanos
        del scan.ranges[:]
        scan.ranges.extend(rl)
        batch.append((TOPIC_LIDAR, scan.SerializeToString()))

        if self.log_rays:
            self._rays_entity.timestamp.seconds = secs
            self._rays_entity.timestamp.nanos = nanos
            pts, cols, inv = self._ray_points, self._ray_colors, 1.0 / self.max_range
            for i, r in enumerate(rl):
                p = pts[i]
                p.x, p.y = r * self._cos[i], r * self._sin[i]
                f = r * inv
                f = 0.0 if f < 0.0 else (1.0 if f > 1.0 else f)
                red, green = min(1.0, 2.0 - 2.0 * f), min(1.0, 2.0 * f)
                c0, c1 = cols[2 * i], cols[2 * i + 1]
                c0.r = c1.r = red
                c0.g = c1.g = green
            batch.append((TOPIC_RAYS, self._rays.SerializeToString()))

        payload = {"episode": ep.index, "step": ep.steps, "t": t_ns * 1e-9, "x": x, "y": y}
        payload["yaw"] = yaw
        payload.update(info)
        batch.append((TOPIC_STEP, _dumps(payload)))

        if ep.steps % self.path_every == 0:
            batch.append((TOPIC_PATH, self._path_chunk(ep, t_ns)))
        self._write(batch, t_ns)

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
        batch: list[tuple[str, bytes]] = []
        if ep.steps > 0:
            xy = np.column_stack([ep.xs, ep.ys])
            if path_length is None:
                path_length = _path_length(xy)
            if turning_points is None:
                turning_points = _turning_points(xy)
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
        batch.append((TOPIC_EPISODE, self._log_line(_format_tokens("end", fields), t_ns, level)))
        self._episode = None
        self._write(batch, t_ns)
        return summary

    def log_train(self, scalars: Mapping[str, Any], t: float | None = None) -> None:
        """Record training scalars on ``/train``.

        Args:
            scalars: Name -> value (loss, episode_reward, success_rate, epsilon, r_ate,
                steps_per_s, env_steps, ...); any JSON-able value.
            t: Absolute clock time (s), e.g. ``env_steps * dt``; the current clock when omitted.
                The clock never goes backwards.
        """
        if self._check_closed():
            return
        if t is not None:
            self._t_ns = max(self._t_ns, round(t * 1e9))
        t_ns = self._t_ns
        payload = {"t": t_ns * 1e-9}
        payload.update(scalars)
        self._write([(TOPIC_TRAIN, _dumps(payload))], t_ns)

    def close(self) -> None:
        """End any open episode (outcome ``interrupted``) and finish the file. Idempotent.

        Safe to call from a signal handler: a close that arrives while a message is being
        written happens right after that write.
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
                self._busy = True
                _GUARD.busy += 1
                try:
                    self._file.close()
                finally:
                    self._busy = False
                    _GUARD.busy -= 1
                    _GUARD.release()
                _GUARD.raise_pending()

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ---------------------------------------------------------------- internals

    @staticmethod
    def _metadata_records(metadata: Mapping[str, Any]) -> list[tuple[str, dict[str, str]]]:
        records: list[tuple[str, dict[str, str]]] = []
        run: dict[str, str] = {}
        for key, value in metadata.items():
            if isinstance(value, Mapping):
                items = {
                    str(k): v if isinstance(v, str) else _json_text(v) for k, v in value.items()
                }
                records.append((str(key), items))
            else:
                run[str(key)] = value if isinstance(value, str) else str(value)
        if run:
            records.insert(0, ("run", run))
        return records

    def _build_templates(self) -> None:
        self._tf_base = FrameTransform(parent_frame_id=WORLD_FRAME, child_frame_id=BASE_FRAME)
        self._tf_base.translation.z = self._base_height
        self._tf_base.rotation.w = 1.0
        self._tf_lidar = FrameTransform(parent_frame_id=BASE_FRAME, child_frame_id=LIDAR_FRAME)
        (
            self._tf_lidar.translation.x,
            self._tf_lidar.translation.y,
            self._tf_lidar.translation.z,
        ) = self._lidar_offset
        self._tf_lidar.rotation.w = 1.0
        scan = LaserScan(frame_id=LIDAR_FRAME)
        scan.pose.orientation.w = 1.0
        scan.start_angle = float(self.ray_angles[0])
        scan.end_angle = float(self.ray_angles[-1])
        self._scan = scan
        rays = SceneUpdate()
        entity = rays.entities.add(id="rays", frame_id=LIDAR_FRAME, frame_locked=True)
        line = entity.lines.add(type=LinePrimitive.LINE_LIST, thickness=0.02)
        line.pose.orientation.w = 1.0
        _set_color(line.color, (1.0, 1.0, 1.0, 1.0))
        ends = []
        for _ in self.ray_angles:
            line.points.add()  # origin (0, 0, 0)
            ends.append(line.points.add())
            for _end in range(2):
                line.colors.add(b=0.1, a=1.0)
        self._rays = rays
        self._rays_entity = entity
        self._ray_points = ends
        self._ray_colors = list(line.colors)

    def _open(self, index: int) -> _McapFile:
        path = part_path(self.base_path, index)
        f = _McapFile(path, self._chunk_size)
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
            f.writer.add_metadata(name, data)
        return f

    def _maybe_rotate(self) -> None:
        f = self._file
        due = self.rotate_every_s is not None and (
            time.monotonic() - f.opened >= self.rotate_every_s
        )
        if not due and self.max_bytes is not None:
            due = f.stream.tell() >= self.max_bytes
        if not due or f.messages == 0:
            return
        self._enter()
        try:
            f.close()
            self._file = self._open(len(self.paths))
        finally:
            self._leave()
        if self._closed:
            return
        ep = self._episode
        if ep is not None:
            t_ns = self._t_ns
            line = _format_tokens(
                "continue",
                {"episode": ep.index, "world": ep.world.id, "t0": ep.start_ns * 1e-9},
            )
            batch = [(TOPIC_EPISODE, self._log_line(line, t_ns, Log.INFO))]
            batch += self._world_messages(ep.world, t_ns)
            batch += self._pose_messages(ep.xs[-1], ep.ys[-1], None, t_ns)
            ep.chunk_start = len(ep.xs) - 1
            self._write(batch, t_ns, rotate=False)

    def _world_messages(self, world: World, t_ns: int) -> list[tuple[str, bytes]]:
        f = self._file
        batch: list[tuple[str, bytes]] = []
        if f.scene_world != world.id:
            scene = build_scene(world, t_ns, **self._scene_kwargs)  # type: ignore[arg-type]
            batch.append((TOPIC_WORLD, scene.SerializeToString()))
            f.scene_world = world.id
        if world.id not in f.attached:
            f.attached.add(world.id)
            data = json.dumps(world.to_dict(), indent=1).encode()
            self._enter()
            try:
                f.writer.add_attachment(0, t_ns, f"{world.id}/world.json", "application/json", data)
            finally:
                self._leave()
        return batch

    def _pose_messages(
        self, x: float, y: float, yaw: float | None, t_ns: int
    ) -> list[tuple[str, bytes]]:
        tf = self._tf_base
        _set_time(tf.timestamp, t_ns)
        tf.translation.x, tf.translation.y = x, y
        if yaw is not None:
            tf.rotation.z, tf.rotation.w = math.sin(0.5 * yaw), math.cos(0.5 * yaw)
        _set_time(self._tf_lidar.timestamp, t_ns)
        return [
            (TOPIC_TF, tf.SerializeToString()),
            (TOPIC_TF, self._tf_lidar.SerializeToString()),
        ]

    def _log_line(self, text: str, t_ns: int, level: int) -> bytes:
        msg = Log(level=level, message=text, name="p3at.episode")  # type: ignore[arg-type]
        _set_time(msg.timestamp, t_ns)
        return msg.SerializeToString()

    def _line_update(self, eid: str, xs: Iterable[float], ys: Iterable[float], t_ns: int) -> Any:
        update = SceneUpdate()
        entity = _entity(update, eid, t_ns)
        line = entity.lines.add(type=LinePrimitive.LINE_STRIP, thickness=0.04)
        line.pose.orientation.w = 1.0
        _set_color(line.color, _DRIVEN)
        for px, py in zip(xs, ys, strict=True):
            p = line.points.add()
            p.x, p.y, p.z = px, py, 0.02
        return update

    def _path_chunk(self, ep: _Episode, t_ns: int) -> bytes:
        lo = ep.chunk_start
        update = self._line_update(f"path/{ep.index}/{ep.chunks:05d}", ep.xs[lo:], ep.ys[lo:], t_ns)
        ep.chunk_start = len(ep.xs) - 1
        ep.chunks += 1
        return update.SerializeToString()

    def _full_path(self, ep: _Episode, t_ns: int) -> bytes:
        update = self._line_update(f"path/{ep.index}", ep.xs, ep.ys, t_ns)
        deletion = update.deletions.add(type=SceneEntityDeletion.ALL)
        _set_time(deletion.timestamp, t_ns)
        return update.SerializeToString()

    def _write(self, batch: list[tuple[str, bytes]], t_ns: int, rotate: bool = True) -> None:
        self._calls += 1
        if rotate and (self._calls & 31) == 0 and (self.rotate_every_s or self.max_bytes):
            self._maybe_rotate()
        if self._closed:  # closed by a signal handler while the batch was being built
            return
        f = self._file
        self._enter()
        try:
            add, channels = f.writer.add_message, f.channels
            for topic, data in batch:
                add(channels[topic], t_ns, data, t_ns)
            f.messages += len(batch)
        finally:
            self._leave()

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


# --------------------------------------------------------------------------------------------
# Reading
# --------------------------------------------------------------------------------------------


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
        error: For a truncated file read with ``allow_truncated``, what stopped the scan.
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
        kind, fields = _parse_tokens(text)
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


def read_summary(path: str | Path, *, allow_truncated: bool = False) -> LogSummary:
    """Scan an MCAP file written by :class:`Recorder` (or any MCAP file).

    Args:
        path: The file.
        allow_truncated: Summarise the readable part of a file that was not closed (a killed
            writer) instead of raising.

    Returns:
        The summary.

    Raises:
        InputError: The file does not exist.
        FileFormatError: The file is not MCAP, is corrupt, or (unless ``allow_truncated``) ends
            before its footer.
    """
    p = Path(path)
    if not p.is_file():
        raise InputError(f"{p}: no such file")
    schemas: dict[int, tuple[str, str]] = {}
    channels: dict[int, ChannelSummary] = {}
    by_id: dict[int, str] = {}
    metadata: dict[str, dict[str, str]] = {}
    attachments: list[str] = []
    scan = _EpisodeScan()
    count, start_ns, end_ns, last_ns = 0, 0, 0, -1
    ordered, complete, header = True, False, False
    problem: str | None = None
    with p.open("rb") as stream:
        try:
            for record in StreamReader(stream, record_size_limit=1 << 32).records:
                if isinstance(record, Message):
                    t = record.log_time
                    if count == 0:
                        start_ns = end_ns = t
                    start_ns, end_ns = min(start_ns, t), max(end_ns, t)
                    ordered = ordered and t >= last_ns
                    last_ns = t
                    count += 1
                    channel = channels.get(record.channel_id)
                    if channel is None:
                        raise ValueError(f"message on unknown channel {record.channel_id}")
                    channel.count += 1
                    topic = by_id[record.channel_id]
                    if topic == TOPIC_TF:
                        scan.pose(record.data, t)
                    elif topic == TOPIC_EPISODE:
                        scan.line(Log.FromString(record.data).message, t)
                elif isinstance(record, Channel):
                    if record.id not in channels:
                        schema = schemas.get(record.schema_id, ("", ""))[0]
                        channels[record.id] = ChannelSummary(
                            record.topic, schema, record.message_encoding
                        )
                        by_id[record.id] = record.topic
                elif isinstance(record, Schema):
                    schemas[record.id] = (record.name, record.encoding)
                elif isinstance(record, Metadata):
                    metadata[record.name] = dict(record.metadata)
                elif isinstance(record, Attachment):
                    attachments.append(record.name)
                elif isinstance(record, Header):
                    header = True
                elif isinstance(record, Footer):
                    complete = True
        except InvalidMagic as exc:
            stream.seek(0)
            raise FileFormatError(p, "magic", stream.read(8), "not an MCAP file") from exc
        except Exception as exc:  # any decoding failure of the third-party format
            problem = f"{type(exc).__name__}: {exc}".strip(": ")
            if not header or not allow_truncated:
                what = "truncated (the writer did not close it)" if header else "corrupt"
                raise FileFormatError(
                    p, f"record after message {count}", problem, f"{what} MCAP file"
                ) from exc
    scan.flush()
    return LogSummary(
        path=p,
        size_bytes=p.stat().st_size,
        complete=complete,
        channels=list(channels.values()),
        message_count=count,
        start_ns=start_ns,
        end_ns=end_ns,
        time_ordered=ordered,
        metadata=metadata,
        attachments=attachments,
        episodes=scan.episodes,
        error=problem,
    )
