"""The messages of a recording as bytes: protobuf for Foxglove's schemas, JSON for the rest.

The per-step messages are serialised by hand around fields serialised once: ``/tf``'s
``world -> base_link`` transform (:meth:`StepEncoder.base_tf`) and ``/lidar``'s scan
(:meth:`StepEncoder.scan`) are a timestamp, prepared bytes and the step's numbers packed with
:mod:`struct` or numpy. Everything else is built with the protobuf API of
``foxglove_schemas_protobuf``. ``tests/test_encoding.py`` parses every kind of message the
recorder writes with the official classes and compares it with what the official encoder builds
from the same values; JSON messages are checked against their schemas likewise.
"""

from __future__ import annotations

import functools
import json
import math
import struct
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, Protocol

import numpy as np
import orjson
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from numpy.typing import NDArray

from p3at_mj.recording.schemas import (
    BASE_FRAME,
    LIDAR_FRAME,
    TOPIC_LIDAR,
    TOPIC_RAYS,
    TOPIC_TF,
    WORLD_FRAME,
    EpisodeSummary,
    format_tokens,
)
from p3at_mj.robot import RobotParams

Batch = list[tuple[str, bytes]]
"""Messages of one log time: ``(topic, serialized message)``."""

DRIVEN_COLOR = (0.85, 0.10, 0.75, 1.0)
"""Colour of the driven path (``/path``)."""

# ---------------------------------------------------------------- protobuf fields


def set_time(stamp: Any, t_ns: int) -> None:
    """Set a protobuf ``Timestamp`` to ``t_ns`` nanoseconds."""
    stamp.seconds, stamp.nanos = divmod(t_ns, 1_000_000_000)


@functools.lru_cache(maxsize=4096)
def varint(value: int) -> bytes:
    """A non-negative integer as a protobuf base-128 varint.

    Memoised: the per-step timestamps repeat a few values (the nanoseconds of a fixed control
    period, the current second), and the encoding loop is most of a timestamp's cost.
    """
    out = bytearray()
    while value > 0x7F:
        out.append((value & 0x7F) | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


def timestamp_field(t_ns: int) -> bytes:
    """Field 1, a ``google.protobuf.Timestamp`` of ``t_ns``, as serialised bytes.

    The first field of every Foxglove message with a timestamp; prefixed to a message's other
    fields serialised once, it makes the per-step messages without setting protobuf attributes
    (both fields are written even when zero, which parsers accept).
    """
    secs, nanos = divmod(t_ns, 1_000_000_000)
    stamp = b"\x08" + varint(secs) + b"\x10" + varint(nanos)
    return b"\x0a" + varint(len(stamp)) + stamp


class Serializable(Protocol):
    """A protobuf message (``google.protobuf`` ships no types, so its base class is untyped)."""

    def SerializeToString(self) -> bytes:  # noqa: N802 (protobuf's name)
        """The message's wire bytes."""
        ...


def serialized(message: Serializable) -> bytes:
    """A protobuf message's bytes."""
    return message.SerializeToString()


def set_color(color: Color, rgba: Sequence[float]) -> None:
    """Set a protobuf ``Color``."""
    color.r, color.g, color.b, color.a = rgba


def set_pose(pose: Pose, x: float, y: float, z: float, yaw: float) -> None:
    """Set a protobuf ``Pose`` to a position and a rotation about z."""
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    pose.orientation.x = 0.0
    pose.orientation.y = 0.0
    pose.orientation.z = math.sin(0.5 * yaw)
    pose.orientation.w = math.cos(0.5 * yaw)


# ---------------------------------------------------------------- JSON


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


_ORJSON_OPTIONS = orjson.OPT_SERIALIZE_NUMPY | orjson.OPT_NON_STR_KEYS


def dumps(payload: Mapping[str, Any]) -> bytes:
    """A JSON message: compact, numpy values converted, NaN and infinities as ``null``.

    Encoded by ``orjson`` (the same bytes as the standard encoder for Python numbers, strings
    and containers, in less time); what ``orjson`` refuses (an integer beyond 64 bits, for one)
    goes through the standard encoder.
    """
    try:
        return orjson.dumps(payload, default=_json_default, option=_ORJSON_OPTIONS)
    except orjson.JSONEncodeError:
        pass
    try:
        text = json.dumps(payload, default=_json_default, separators=(",", ":"), allow_nan=False)
    except ValueError:
        text = json.dumps(_finite(dict(payload)), default=_json_default, separators=(",", ":"))
    return text.encode()


def json_text(value: Any) -> str:
    """``value`` as compact JSON text (metadata values)."""
    return json.dumps(_finite(value), default=_json_default, separators=(",", ":"))


# ---------------------------------------------------------------- /episode and /path


def episode_line(text: str, t_ns: int, level: int = Log.INFO) -> bytes:
    """An ``/episode`` line as a serialised ``foxglove.Log`` (name ``p3at.episode``)."""
    msg = Log(level=level, message=text, name="p3at.episode")  # type: ignore[arg-type]
    set_time(msg.timestamp, t_ns)
    return serialized(msg)


def end_line(
    summary: EpisodeSummary, t_ns: int, label: Mapping[str, object] | None = None
) -> bytes:
    """The ``/episode`` end line of an episode: INFO for a success, else WARNING.

    Args:
        summary: What the episode did.
        t_ns: Log time (ns).
        label: Fields that follow the summary's (those of the episode's start line).

    Returns:
        The serialised ``foxglove.Log``.
    """
    fields: dict[str, object] = {
        "episode": summary.episode,
        "world": summary.world,
        "outcome": summary.outcome,
        "steps": summary.steps,
        "reward": summary.reward,
        "path_length": summary.path_length,
        "turning_points": summary.turning_points,
        "t0": summary.start_s,
        "duration": summary.end_s - summary.start_s,
        **(label or {}),
    }
    level = Log.INFO if summary.outcome == "success" else Log.WARNING
    return episode_line(format_tokens("end", fields), t_ns, level)


PATH_Z = 0.02
"""Height (m) the driven path is drawn at, just above the floor."""

_POINT = struct.Struct("<BBBdBdBd")
"""A ``LinePrimitive`` point (field 5): tag, length, then x, y, z as fixed doubles."""


class DrivenPath:
    """An episode's driven path as one ``/path`` line entity, serialised as it grows.

    Every message carries the whole path so far as the entity ``path/<episode>``, which replaces
    the one before. A viewer that seeks shows the last message of each topic before that moment,
    so the path it draws then runs from the episode's start to the chassis. Each point is
    serialised once, when it is added; a message is a timestamp and prepared fields around the
    points serialised so far (O(N) bytes copied, no protobuf object built).

    Args:
        episode: The episode number (the entity's id).
        x: The start position (m), the path's first point.
        y: The start position (m).
    """

    def __init__(self, episode: int, x: float, y: float) -> None:
        self.eid = f"path/{episode}"
        entity = SceneEntity(frame_id=WORLD_FRAME, id=self.eid)
        line = LinePrimitive(type=LinePrimitive.LINE_STRIP, thickness=0.04)
        line.pose.orientation.w = 1.0
        set_color(line.color, DRIVEN_COLOR)
        self._entity_fields = serialized(entity)
        self._line_fields = serialized(line)
        self._points = bytearray()
        self.count = 0
        self.add(x, y)

    def add(self, x: float, y: float) -> None:
        """Append a point (m)."""
        self._points += _POINT.pack(0x2A, 27, 0x09, x, 0x11, y, 0x19, PATH_Z)
        self.count += 1

    def message(self, t_ns: int, points: int | None = None, *, clear: bool = False) -> bytes:
        """The ``/path`` update of the path's first ``points`` points (all when ``None``).

        Args:
            t_ns: The entity's timestamp (ns).
            points: How many of the points added so far it holds.
            clear: Delete every entity on the topic first (an episode's start).

        Returns:
            The serialised ``foxglove.SceneUpdate``.
        """
        n = self.count if points is None else points
        stamp = timestamp_field(t_ns)
        line_size = len(self._line_fields) + _POINT.size * n
        line_head = b"\x5a" + varint(line_size)  # SceneEntity field 11: lines
        entity_size = len(stamp) + len(self._entity_fields) + len(line_head) + line_size
        return b"".join(  # one copy of the points
            (
                clear_paths(t_ns) if clear else b"",
                b"\x12" + varint(entity_size),  # SceneUpdate field 2: entities
                stamp,
                self._entity_fields,
                line_head,
                self._line_fields,
                memoryview(self._points)[: _POINT.size * n],
            )
        )


def clear_paths(t_ns: int) -> bytes:
    """The ``/path`` update that deletes every entity on the topic (an episode's start)."""
    clear = SceneUpdate()
    set_time(clear.deletions.add(type=SceneEntityDeletion.ALL).timestamp, t_ns)
    return serialized(clear)


# ---------------------------------------------------------------- /tf, /lidar, /rays

_TF_POSE = struct.Struct("<BBBdBdBdBBBdBd")
"""A ``FrameTransform``'s translation (x, y, z) and rotation (z, w) fields, tags and lengths."""


class StepEncoder:
    """The robot's per-step messages, filled into templates prepared once for its frames.

    Args:
        robot: The robot (``base_link`` at axle height, the lidar's offset and height).
        ray_angles: Bearings of the rays in the lidar frame (rad), right to left.
        max_range: Range (m) drawn green in ``/rays``; shorter rays shade to red.
    """

    def __init__(
        self, robot: RobotParams, ray_angles: NDArray[np.float64], max_range: float
    ) -> None:
        self.max_range = float(max_range)
        self._base_z = float(robot.wheel_radius)  # base_link sits at axle height
        frames = FrameTransform(parent_frame_id=WORLD_FRAME, child_frame_id=BASE_FRAME)
        self._tf_fields = serialized(frames)
        self._tf_lidar = FrameTransform(parent_frame_id=BASE_FRAME, child_frame_id=LIDAR_FRAME)
        offset = self._tf_lidar.translation
        offset.x, offset.y = robot.lidar_offset
        offset.z = robot.lidar_height - robot.wheel_radius
        self._tf_lidar.rotation.w = 1.0
        scan = LaserScan(frame_id=LIDAR_FRAME)
        scan.pose.orientation.w = 1.0
        scan.start_angle = float(ray_angles[0])
        scan.end_angle = float(ray_angles[-1])
        self._scan_fields = serialized(scan) + b"\x32" + varint(8 * len(ray_angles))
        self._build_rays(ray_angles)

    def _build_rays(self, ray_angles: NDArray[np.float64]) -> None:
        """The ``/rays`` template: a line per ray from the lidar, both ends coloured."""
        rays = SceneUpdate()
        entity = rays.entities.add(id="rays", frame_id=LIDAR_FRAME, frame_locked=True)
        line = entity.lines.add(type=LinePrimitive.LINE_LIST, thickness=0.02)
        line.pose.orientation.w = 1.0
        set_color(line.color, (1.0, 1.0, 1.0, 1.0))
        ends = []
        for _ in ray_angles:
            line.points.add()  # origin (0, 0, 0)
            ends.append(line.points.add())
            for _end in range(2):
                line.colors.add(b=0.1, a=1.0)
        self._rays = rays
        self._rays_entity = entity
        self._ray_points = ends
        colors = list(line.colors)
        self._ray_starts, self._ray_ends = colors[0::2], colors[1::2]
        self._cos = np.cos(ray_angles).tolist()
        self._sin = np.sin(ray_angles).tolist()

    def lidar_tf(self, t_ns: int) -> bytes:
        """The ``base_link -> lidar`` transform at ``t_ns``."""
        set_time(self._tf_lidar.timestamp, t_ns)
        return serialized(self._tf_lidar)

    def base_tf(self, stamp: bytes, x: float, y: float, yaw: float) -> bytes:
        """The serialised ``world -> base_link`` transform, built without protobuf objects.

        Args:
            stamp: The timestamp field (:func:`timestamp_field`).
            x: Position (m).
            y: Position (m).
            yaw: Heading (rad).

        Returns:
            The timestamp, the frame names serialised once, then the translation (field 4: x,
            y, z) and rotation (field 5: z, w) as fixed doubles.
        """
        pose = _TF_POSE.pack(
            0x22, 27, 0x09, x, 0x11, y, 0x19, self._base_z,
            0x2A, 18, 0x19, math.sin(0.5 * yaw), 0x21, math.cos(0.5 * yaw),
        )  # fmt: skip
        return stamp + self._tf_fields + pose

    def scan(self, stamp: bytes, ranges: NDArray[np.float64] | Sequence[float]) -> bytes:
        """The serialised ``/lidar`` scan: the prepared fields, then the ranges packed (field 6).

        Args:
            stamp: The timestamp field (:func:`timestamp_field`).
            ranges: The ray ranges (m), one per ray angle.

        Returns:
            The ``foxglove.LaserScan`` bytes.
        """
        return stamp + self._scan_fields + np.asarray(ranges, dtype="<f8").tobytes()

    def rays(self, t_ns: int, ranges: NDArray[np.float64] | Sequence[float]) -> bytes:
        """The ``/rays`` update: each ray a line to its hit, red (near) to green (far)."""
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
        return serialized(self._rays)

    def pose(self, x: float, y: float, yaw: float, t_ns: int) -> Batch:
        """``world -> base_link`` and ``base_link -> lidar``: an episode's start or a new file."""
        lidar = self.lidar_tf(t_ns)
        return [(TOPIC_TF, self.base_tf(timestamp_field(t_ns), x, y, yaw)), (TOPIC_TF, lidar)]

    def step(
        self,
        x: float,
        y: float,
        yaw: float,
        ranges: NDArray[np.float64] | Sequence[float],
        t_ns: int,
        rays: bool,
    ) -> Batch:
        """``/tf``, ``/lidar`` and (when ``rays``) ``/rays`` of one step, one timestamp for all."""
        stamp = timestamp_field(t_ns)
        batch = [
            (TOPIC_TF, self.base_tf(stamp, x, y, yaw)),
            (TOPIC_LIDAR, self.scan(stamp, ranges)),
        ]
        if rays:
            batch.append((TOPIC_RAYS, self.rays(t_ns, ranges)))
        return batch
