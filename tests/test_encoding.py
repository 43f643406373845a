"""The recorder's message bytes against the official encoders, message type by message type.

Every protobuf message the recorder writes is parsed with the ``foxglove_schemas_protobuf``
class of its schema and compared with the message the protobuf API builds from the same values;
the hand-serialised ones (``/tf``'s ``world -> base_link``, ``/lidar``) at timestamps whose
fields are zero, small and large. Every JSON message is read back as the standard encoder writes
it and validated against its topic's JSON schema.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap.reader import make_reader
from recordings import make_world, pose_at, ranges_at

from p3at_mj.recording import JSON_TOPICS, PROTO_TOPICS, EpisodeSummary, Recorder
from p3at_mj.recording.encoding import (
    DRIVEN_COLOR,
    DrivenPath,
    StepEncoder,
    clear_paths,
    dumps,
    end_line,
    episode_line,
    timestamp_field,
    varint,
)
from p3at_mj.recording.recorder import default_robot

TIMES = [0, 999, 10**9, 3 * 10**9 + 7, 2**40 + 12345]
"""Log times (ns): zero seconds and nanoseconds, each alone, both, and a large value."""

SCAN = np.array([0.0, 0.5, 1.0, 2.0, 3.0, 3.9, 4.0, 7.5, 0.25])


@pytest.fixture(scope="module")
def encoder() -> StepEncoder:
    robot = default_robot()
    return StepEncoder(robot, np.asarray(robot.ray_angles), max_range=4.0)


def stamped(message, t_ns: int):
    message.timestamp.seconds, message.timestamp.nanos = divmod(t_ns, 10**9)
    return message


@pytest.mark.parametrize("value", [0, 1, 127, 128, 300, 10**9 - 1, 2**40 + 12345])
def test_varint_is_the_protobuf_encoding(value: int):
    seconds = FrameTransform()
    seconds.timestamp.seconds = value
    # field 1 (timestamp) of length, then field 1 (seconds) as a varint
    assert seconds.SerializeToString()[2:] == (b"\x08" + varint(value) if value else b"")


@pytest.mark.parametrize("t_ns", TIMES)
def test_timestamp_field_parses_to_the_time(t_ns: int):
    decoded = FrameTransform.FromString(timestamp_field(t_ns))
    assert decoded == stamped(FrameTransform(), t_ns)


@pytest.mark.parametrize("t_ns", TIMES)
@pytest.mark.parametrize("yaw", [0.0, 0.7, -2.5, math.pi])
def test_base_tf_parses_to_the_message_the_protobuf_api_builds(
    encoder: StepEncoder, t_ns: int, yaw: float
):
    got = encoder.base_tf(timestamp_field(t_ns), 1.25, -3.5, yaw)
    expected = stamped(FrameTransform(parent_frame_id="world", child_frame_id="base_link"), t_ns)
    expected.translation.x, expected.translation.y = 1.25, -3.5
    expected.translation.z = default_robot().wheel_radius
    expected.rotation.z, expected.rotation.w = math.sin(0.5 * yaw), math.cos(0.5 * yaw)
    assert FrameTransform.FromString(got) == expected


@pytest.mark.parametrize("t_ns", TIMES)
def test_lidar_tf_is_the_robot_s_lidar_offset(encoder: StepEncoder, t_ns: int):
    robot = default_robot()
    expected = stamped(FrameTransform(parent_frame_id="base_link", child_frame_id="lidar"), t_ns)
    expected.translation.x, expected.translation.y = robot.lidar_offset
    expected.translation.z = robot.lidar_height - robot.wheel_radius
    expected.rotation.w = 1.0
    assert FrameTransform.FromString(encoder.lidar_tf(t_ns)) == expected


@pytest.mark.parametrize("t_ns", TIMES)
def test_scan_parses_to_the_message_the_protobuf_api_builds(encoder: StepEncoder, t_ns: int):
    got = encoder.scan(timestamp_field(t_ns), SCAN)
    # in the lidar's own frame (its offset from base_link is on /tf)
    expected = LaserScan(frame_id="lidar", start_angle=-math.pi / 2, end_angle=math.pi / 2)
    expected.pose.orientation.w = 1.0
    expected.ranges.extend(SCAN.tolist())
    assert LaserScan.FromString(got) == stamped(expected, t_ns)


@pytest.mark.parametrize("t_ns", TIMES)
def test_rays_parse_to_the_message_the_protobuf_api_builds(encoder: StepEncoder, t_ns: int):
    angles = np.asarray(default_robot().ray_angles)
    expected = SceneUpdate()
    entity = stamped(expected.entities.add(id="rays", frame_id="lidar", frame_locked=True), t_ns)
    line = entity.lines.add(type=LinePrimitive.LINE_LIST, thickness=0.02)
    line.pose.orientation.w = 1.0
    line.color.r = line.color.g = line.color.b = line.color.a = 1.0
    red = np.clip(2.0 - SCAN / 2.0, 0.0, 1.0)  # red (0 m) to yellow (2 m) to green (4 m)
    green = np.clip(SCAN / 2.0, 0.0, 1.0)
    for r, c, s, red_k, green_k in zip(
        SCAN, np.cos(angles), np.sin(angles), red, green, strict=True
    ):
        line.points.add()
        line.points.add(x=r * c, y=r * s)
        for _ in range(2):
            line.colors.add(r=red_k, g=green_k, b=0.1, a=1.0)
    decoded = SceneUpdate.FromString(encoder.rays(t_ns, SCAN))
    for got, want in zip(decoded.entities[0].lines[0].points, line.points, strict=True):
        assert (got.x, got.y, got.z) == pytest.approx((want.x, want.y, want.z), abs=1e-12)
        got.x, got.y = want.x, want.y  # the rest must be equal to the bit
    for got, want in zip(decoded.entities[0].lines[0].colors, line.colors, strict=True):
        assert (got.r, got.g) == pytest.approx((want.r, want.g), abs=1e-12)
        got.r, got.g = want.r, want.g
    assert decoded == expected


def test_step_batch_shares_one_timestamp(encoder: StepEncoder):
    t_ns = 3 * 10**9 + 7
    batch = encoder.step(1.0, 2.0, 0.3, SCAN, t_ns, rays=True)
    assert [topic for topic, _ in batch] == ["/tf", "/lidar", "/rays"]
    assert FrameTransform.FromString(batch[0][1]).timestamp == stamped(LaserScan(), t_ns).timestamp
    assert LaserScan.FromString(batch[1][1]).timestamp == stamped(LaserScan(), t_ns).timestamp
    assert [topic for topic, _ in encoder.step(1.0, 2.0, 0.3, SCAN, t_ns, rays=False)] == [
        "/tf",
        "/lidar",
    ]


def driven_line(update: SceneUpdate, eid: str, xs, ys, t_ns: int) -> None:
    entity = stamped(update.entities.add(id=eid, frame_id="world"), t_ns)
    line = entity.lines.add(type=LinePrimitive.LINE_STRIP, thickness=0.04)
    line.pose.orientation.w = 1.0
    line.color.r, line.color.g, line.color.b, line.color.a = DRIVEN_COLOR
    for x, y in zip(xs, ys, strict=True):
        line.points.add(x=x, y=y, z=0.02)


@pytest.mark.parametrize("t_ns", TIMES)
def test_path_messages_parse_to_the_messages_the_protobuf_api_builds(t_ns: int):
    xs, ys = [1.0, 1.5, 0.0, 2.25], [0.0, -0.5, 3.0, 0.75]
    path = DrivenPath(3, xs[0], ys[0])
    for x, y in zip(xs[1:], ys[1:], strict=True):
        path.add(x, y)
    whole = SceneUpdate()
    driven_line(whole, "path/3", xs, ys, t_ns)
    assert SceneUpdate.FromString(path.message(t_ns)) == whole
    part = SceneUpdate()
    driven_line(part, "path/3", xs[:2], ys[:2], t_ns)
    assert SceneUpdate.FromString(path.message(t_ns, 2)) == part
    clear = SceneUpdate()
    stamped(clear.deletions.add(type=SceneEntityDeletion.ALL), t_ns)
    assert SceneUpdate.FromString(clear_paths(t_ns)) == clear
    start = SceneUpdate()
    stamped(start.deletions.add(type=SceneEntityDeletion.ALL), t_ns)
    driven_line(start, "path/3", xs[:1], ys[:1], t_ns)
    assert SceneUpdate.FromString(path.message(t_ns, 1, clear=True)) == start


@pytest.mark.parametrize("t_ns", TIMES)
def test_episode_lines_parse_to_the_messages_the_protobuf_api_builds(t_ns: int):
    start = stamped(Log(level=Log.INFO, message="start episode=2", name="p3at.episode"), t_ns)
    assert Log.FromString(episode_line("start episode=2", t_ns)) == start
    summary = EpisodeSummary(2, "w 1", "collision", 40, -97.5, 3.25, 1, 4.0, 8.0)
    text = (
        "end episode=2 'world=w 1' outcome=collision steps=40 reward=-97.5 path_length=3.25"
        " turning_points=1 t0=4 duration=4"
    )
    end = stamped(Log(level=Log.WARNING, message=text, name="p3at.episode"), t_ns)
    assert Log.FromString(end_line(summary, t_ns)) == end
    summary.outcome = "success"
    assert Log.FromString(end_line(summary, t_ns)).level == Log.INFO


def test_every_protobuf_message_of_a_log_is_what_the_official_encoder_writes(tmp_path: Path):
    """Messages built with the protobuf API come back byte for byte from their parsed form;
    the hand-serialised ones parse to messages whose every field the recorder set."""
    path = tmp_path / "all.mcap"
    with Recorder(path, log_rays=True) as rec:
        for k in range(2):
            rec.begin_episode(make_world(f"w-{k}"), k)
            for i in range(23):
                rec.log_step(pose_at(i), ranges_at(i), {"reward": 1.0})
            rec.end_episode("timeout", 23, 23.0)
    classes = {cls.DESCRIPTOR.full_name: cls for cls in PROTO_TOPICS.values()}
    seen = set()
    with path.open("rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            if schema.encoding != "protobuf":
                continue
            decoded = classes[schema.name].FromString(message.data)
            stamp = decoded.timestamp if channel.topic in ("/tf", "/lidar", "/episode") else None
            if stamp is not None:
                assert stamp.seconds * 10**9 + stamp.nanos == message.log_time
            by_hand = channel.topic in ("/lidar", "/path") or (
                channel.topic == "/tf" and decoded.child_frame_id == "base_link"
            )
            if not by_hand:
                assert decoded.SerializeToString() == message.data, channel.topic
            seen.add(channel.topic)
    assert seen == set(PROTO_TOPICS)


def test_json_messages_follow_their_schemas(tmp_path: Path):
    """/step of a real env, /train and /validation as the trainer writes them."""
    from p3at_mj.env import NavEnv

    env = NavEnv(world=make_world())
    env.reset(seed=0)
    path = tmp_path / "json.mcap"
    payloads = []
    with Recorder.for_env(path, env) as rec:
        rec.begin_episode(env.world, 0)
        for i in range(5):
            _, reward, _, _, info = env.step(i % 5)
            step_info = {**info, "action": i % 5, "reward": reward, "epsilon": np.float64(0.5)}
            payloads.append(step_info)
            rec.log_step(env.pose, env.ranges, step_info)
        rec.end_episode("timeout", 5, 0.0)
        rec.log_train({"episode": 0, "step": 5, "length": 5, "loss": np.float32(0.25)})
        rec.log_validation({"step": 5, "success_rate": 0.5, "spl": 0.25, "best": 1}, t=0.5)
    env.close()
    counts = dict.fromkeys(JSON_TOPICS, 0)
    with path.open("rb") as f:
        for schema, channel, message in make_reader(f).iter_messages():
            if schema.encoding != "jsonschema":
                continue
            assert json.loads(schema.data) == JSON_TOPICS[channel.topic]
            decoded = json.loads(message.data)
            jsonschema.validate(decoded, JSON_TOPICS[channel.topic])
            sim = (message.log_time - rec.time_origin_ns) * 1e-9
            assert decoded["t"] == pytest.approx(sim)
            counts[channel.topic] += 1
    assert counts == {"/step": 5, "/train": 1, "/validation": 1}
    steps = []
    with path.open("rb") as f:
        for _, _, message in make_reader(f).iter_messages(topics=["/step"]):
            steps.append(json.loads(message.data))
    for step, info in zip(steps, payloads, strict=True):
        standard = json.loads(json.dumps(info, default=lambda v: v.tolist()))
        assert {k: step[k] for k in info} == standard


def test_json_messages_read_back_as_the_standard_encoder_writes_them():
    """``dumps``: NaN and infinities as null, numpy values and huge integers converted."""
    payload = {
        "reward_terms": {"closer": 1.0, "near": -0.25},
        "is_success": False,
        "world_id": "medium-00001",
        "nan": float("nan"),
        "inf": -math.inf,
        "np": np.float64(0.5),
        "count": np.int64(7),
        "array": np.array([1.5, np.inf]),
        "big": 2**70,
        3: "int key",
        "tags": {"b", "a"},
    }
    expected = {
        "reward_terms": {"closer": 1.0, "near": -0.25},
        "is_success": False,
        "world_id": "medium-00001",
        "nan": None,
        "inf": None,
        "np": 0.5,
        "count": 7,
        "array": [1.5, None],
        "big": 2**70,
        "3": "int key",
        "tags": ["a", "b"],
    }
    assert json.loads(dumps(payload)) == expected
    plain = {k: v for k, v in expected.items() if k != "big"}
    assert dumps(plain) == json.dumps(plain, separators=(",", ":")).encode()
    with pytest.raises(TypeError, match="object"):
        dumps({"x": object()})
