"""What a recording holds: topics, frames, message schemas and the ``/episode`` line format.

The protobuf topics use Foxglove's well-known schemas (``foxglove_schemas_protobuf``); the
free-form topics are JSON with a JSON schema. Both viewers (Foxglove and Lichtblick) turn a JSON
schema into message definitions and refuse a channel whose schema they cannot read: every
property needs a ``type`` among ``boolean``, ``string``, ``number``, ``integer``, ``object``
(with ``properties``) and ``array`` (with typed ``items``). The schemas here keep to that, and
declare every field the project writes, so that the viewers' message-path completion offers
them all. ``tests/test_foxglove_conformance.py`` checks both on written logs.

Topics:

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
"""

from __future__ import annotations

import json
import shlex
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap_protobuf.schema import build_file_descriptor_set

from p3at_mj.reward import TERM_NAMES

RECORDING_FORMAT_VERSION = "2"
"""Version of the topic layout (the ``format`` of the ``p3at.recorder`` metadata record): 2
added ``/validation``. Not the world files' :data:`p3at_mj.worlds.world.FORMAT_VERSION`."""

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
TOPIC_VALIDATION = "/validation"

PROTO_TOPICS: dict[str, Any] = {
    TOPIC_TF: FrameTransform,
    TOPIC_LIDAR: LaserScan,
    TOPIC_WORLD: SceneUpdate,
    TOPIC_PATH: SceneUpdate,
    TOPIC_RAYS: SceneUpdate,
    TOPIC_EPISODE: Log,
}
"""Protobuf topics and their message classes."""


def _numbers(*names: str) -> dict[str, dict[str, str]]:
    return {name: {"type": "number"} for name in names}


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
        "action": {"type": "integer", "description": "the steering action applied"},
        "reward": {"type": "number", "description": "the reward the learner received"},
        "reward_terms": {
            "type": "object",
            "description": "each term of the env reward; they sum to the env reward",
            "properties": _numbers(*TERM_NAMES),
        },
        "is_success": {"type": "boolean"},
        "collision": {"type": "boolean"},
        "distance": {"type": "number", "description": "distance to the goal (m)"},
        "world_id": {"type": "string"},
        "path_length": {"type": "number", "description": "driven so far (m)"},
        "epsilon": {"type": "number", "description": "exploration rate (training)"},
        "apf": {
            "type": "object",
            "description": "APF reward shaping (improved DQN): the shaped reward's parts",
            "properties": _numbers("shaping", "r_ate", "deviation", "env_reward"),
        },
    },
}
"""JSON schema of ``/step`` messages."""

TRAIN_SCHEMA: dict[str, Any] = {
    "title": "p3at.Train",
    "description": "One training episode's scalars.",
    "type": "object",
    "properties": {
        "t": {"type": "number", "description": "simulated time (s) on the recorder clock"},
        "episode": {"type": "integer"},
        "step": {"type": "integer", "description": "env steps so far"},
        "length": {"type": "integer", "description": "steps of the episode"},
        "reward": {"type": "number", "description": "episode return of the env reward"},
        "shaped_reward": {"type": "number", "description": "episode return the learner saw"},
        "epsilon": {"type": "number"},
        "r_ate": {"type": "number"},
        "loss": {"type": "number", "description": "mean TD loss of the episode's updates"},
        "success_rate_100": {"type": "number", "description": "success over 100 episodes"},
        "success": {"type": "integer", "description": "1 when the episode reached the goal"},
        "recorded": {"type": "integer", "description": "1 when the log holds the episode in full"},
        "wall_s": {"type": "number"},
    },
}
"""JSON schema of ``/train`` messages."""

VALIDATION_SCHEMA: dict[str, Any] = {
    "title": "p3at.Validation",
    "description": "Greedy evaluation on the validation worlds during training.",
    "type": "object",
    "properties": {
        "t": {"type": "number", "description": "simulated time (s) on the recorder clock"},
        "step": {"type": "integer"},
        "episode": {"type": "integer"},
        **_numbers("success_rate", "collision_rate", "timeout_rate", "spl", "reward"),
        "best": {"type": "integer", "description": "1 when this is the best so far"},
        "wall_s": {"type": "number"},
    },
}
"""JSON schema of ``/validation`` messages."""

JSON_TOPICS: dict[str, dict[str, Any]] = {
    TOPIC_STEP: STEP_SCHEMA,
    TOPIC_TRAIN: TRAIN_SCHEMA,
    TOPIC_VALIDATION: VALIDATION_SCHEMA,
}
"""JSON topics and their schemas."""

_DESCRIPTORS: dict[Any, bytes] = {}


def schema_record(topic: str) -> tuple[str, str, bytes, str]:
    """The schema of a topic as MCAP and Foxglove's WebSocket protocol carry it.

    Args:
        topic: One of the recorder's topics.

    Returns:
        ``(schema name, schema encoding, schema data, message encoding)``.
    """
    if topic in JSON_TOPICS:
        schema = JSON_TOPICS[topic]
        return schema["title"], "jsonschema", json.dumps(schema).encode(), "json"
    cls = PROTO_TOPICS[topic]
    if cls not in _DESCRIPTORS:
        _DESCRIPTORS[cls] = build_file_descriptor_set(cls).SerializeToString()
    return cls.DESCRIPTOR.full_name, "protobuf", _DESCRIPTORS[cls], "protobuf"


def format_tokens(kind: str, fields: Mapping[str, object]) -> str:
    """An ``/episode`` line: ``kind key=value ...`` (``shlex`` quoting, ``None`` left out)."""
    parts = [kind]
    for key, value in fields.items():
        if value is None:
            continue
        shown = f"{value:.6g}" if isinstance(value, float) else str(value)
        parts.append(shlex.quote(f"{key}={shown}"))
    return " ".join(parts)


def parse_tokens(text: str) -> tuple[str, dict[str, str]]:
    """Split an ``/episode`` line into its kind and fields (``("", {})`` for garbage)."""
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


@dataclass
class EpisodeSummary:
    """What one episode did, as written to (and read back from) its ``/episode`` end line.

    Attributes:
        episode: Episode number given to ``Recorder.begin_episode``.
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
