"""Recorder: the MCAP content of a recording read back with mcap's reader."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from mcap.reader import make_reader
from recordings import (
    EPISODES,
    PROTO_TOPICS,
    make_world,
    messages,
    pose_at,
    ranges_at,
    raw_messages,
    record,
)

from p3at_mj.errors import InputError
from p3at_mj.recording import Recorder, read_summary
from p3at_mj.worlds.world import World


def test_rays_are_off_by_default(tmp_path: Path):
    path = tmp_path / "plain.mcap"
    record(path)
    topics = {c.topic for c in read_summary(path).channels}
    assert "/rays" not in topics and {"/tf", "/lidar", "/step", "/path"} <= topics


def test_schemas_and_channels(recording):
    path, _, _ = recording
    with path.open("rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None
    channels = {c.topic: c for c in summary.channels.values()}
    assert set(channels) == {*PROTO_TOPICS, "/step", "/train"}  # no empty /validation
    schema_ids = {c.schema_id for c in channels.values()}
    assert len(schema_ids) == len({s.name for s in summary.schemas.values()}) == 6
    for topic, schema in PROTO_TOPICS.items():
        assert channels[topic].message_encoding == "protobuf"
        assert summary.schemas[channels[topic].schema_id].name == schema
        assert summary.schemas[channels[topic].schema_id].encoding == "protobuf"
    for topic in ("/step", "/train"):
        assert channels[topic].message_encoding == "json"
        schema = summary.schemas[channels[topic].schema_id]
        assert schema.encoding == "jsonschema"
        assert json.loads(schema.data)["type"] == "object"
    assert all(c.compression == "zstd" for c in summary.chunk_indexes)


def test_message_counts(recording):
    path, _, _ = recording
    with path.open("rb") as f:
        summary = make_reader(f).get_summary()
    counts = {
        summary.channels[cid].topic: n
        for cid, n in summary.statistics.channel_message_counts.items()
    }
    steps = [s for _, s, _ in EPISODES]
    assert counts["/lidar"] == counts["/rays"] == counts["/step"] == sum(steps)
    assert counts["/tf"] == sum(steps) + 2 * len(EPISODES)  # + start pose and lidar per episode
    assert counts["/world"] == 2  # the second episode reuses the first world
    assert counts["/episode"] == 2 * len(EPISODES)
    assert counts["/train"] == len(EPISODES)
    # the start point (clearing the last episode's), the whole path so far each step, at the end
    assert counts["/path"] == sum(1 + s + 1 for s in steps)


def test_decoded_fields_and_clock(recording):
    path, _, _ = recording
    msgs = messages(path)
    times = [m.log_time for _, m, _ in msgs]
    assert times == sorted(times)
    assert all(m.publish_time == m.log_time for _, m, _ in msgs)
    scans = [d for t, _, d in msgs if t == "/lidar"]
    assert len(scans[0].ranges) == 9
    np.testing.assert_allclose(scans[0].ranges, ranges_at(0))
    assert scans[0].frame_id == "lidar"
    assert scans[0].start_angle == pytest.approx(-math.pi / 2)
    assert scans[0].end_angle == pytest.approx(math.pi / 2)
    for topic, message, decoded in msgs:
        stamp = getattr(decoded, "timestamp", None)
        if stamp is not None and topic in ("/tf", "/lidar", "/episode"):
            assert stamp.seconds * 10**9 + stamp.nanos == message.log_time
        if topic == "/tf":
            q = decoded.rotation
            assert math.isclose(q.x**2 + q.y**2 + q.z**2 + q.w**2, 1.0, rel_tol=1e-9)
    tfs = [d for t, _, d in msgs if t == "/tf" and d.child_frame_id == "base_link"]
    assert {d.parent_frame_id for d in tfs} == {"world"}
    assert tfs[1].translation.x == pytest.approx(pose_at(0)[0])
    assert 2 * math.atan2(tfs[1].rotation.z, tfs[1].rotation.w) == pytest.approx(pose_at(0)[2])
    lidar_tf = [d for t, _, d in msgs if t == "/tf" and d.child_frame_id == "lidar"]
    assert len(lidar_tf) == len(EPISODES) and lidar_tf[0].parent_frame_id == "base_link"
    # Episode k starts one control period (0.1 s) after k-1 ended.
    logs = [(m.log_time, d.message) for t, m, d in msgs if t == "/episode"]
    assert logs[0][0] == 0
    for k in range(1, len(EPISODES)):
        assert logs[2 * k][0] == logs[2 * k - 1][0] + round(0.1 * 1e9)
    steps = sum(s for _, s, _ in EPISODES) + len(EPISODES) - 1
    assert logs[-1][0] == round(steps * 0.1 * 1e9)


def test_one_pose_per_frame_and_log_time(recording):
    """The viewer keys transforms by time: a frame's poses need strictly increasing times."""
    path, _, _ = recording
    times: dict[str, list[int]] = {}
    for _, message, tf in messages(path, ["/tf"]):
        times.setdefault(tf.child_frame_id, []).append(message.log_time)
    base = np.array(times["base_link"])
    assert len(base) == sum(s for _, s, _ in EPISODES) + len(EPISODES)
    assert np.all(np.diff(base) > 0)
    assert np.all(np.diff(times["lidar"]) > 0)


def test_rays_coloured_in_lidar_frame(recording):
    path, _, _ = recording
    rays = [d for t, _, d in messages(path, ["/rays"])]
    entity = rays[0].entities[0]
    assert entity.frame_id == "lidar" and entity.frame_locked
    line = entity.lines[0]
    assert len(line.points) == 18 and len(line.colors) == 18
    ends = np.array([[p.x, p.y] for p in line.points[1::2]])
    np.testing.assert_allclose(np.linalg.norm(ends, axis=1), ranges_at(0), atol=1e-12)
    assert all(c.a == 1.0 for c in line.colors)
    # nearer rays are redder
    assert line.colors[1].r >= line.colors[-1].r and line.colors[1].g <= line.colors[-1].g


def test_every_ray_matches_its_scan(tmp_path: Path):
    """Each /rays update: the scan's end points, red (0 m) to yellow (half range) to green."""
    path = tmp_path / "rays.mcap"
    scans = [np.array([0.0, 0.5, 1.0, 2.0, 3.0, 3.9, 4.0, 7.5, 0.25]), ranges_at(3)]
    with Recorder(path, max_range=4.0, log_rays=True) as rec:
        rec.begin_episode(make_world(), 0)
        for i, scan in enumerate(scans):
            rec.log_step(pose_at(i), scan, {})
    angles = np.linspace(-math.pi / 2, math.pi / 2, 9)
    decoded = messages(path, ["/rays"])
    assert len(decoded) == len(scans)
    for (_, message, update), scan in zip(decoded, scans, strict=True):
        (entity,) = update.entities
        assert entity.timestamp.seconds * 10**9 + entity.timestamp.nanos == message.log_time
        (line,) = entity.lines
        starts = np.array([[p.x, p.y, p.z] for p in line.points[0::2]])
        ends = np.array([[p.x, p.y] for p in line.points[1::2]])
        np.testing.assert_array_equal(starts, 0.0)
        np.testing.assert_allclose(
            ends, np.column_stack([scan * np.cos(angles), scan * np.sin(angles)])
        )
        red = np.clip(2.0 - scan / 2.0, 0.0, 1.0)
        green = np.clip(scan / 2.0, 0.0, 1.0)
        for k in (0, 1):
            colours = line.colors[k::2]
            np.testing.assert_allclose([c.r for c in colours], red)
            np.testing.assert_allclose([c.g for c in colours], green)
            assert all(c.b == pytest.approx(0.1) and c.a == 1.0 for c in colours)


def test_step_json(recording):
    path, _, _ = recording
    steps = [json.loads(m.data) for m in raw_messages(path, "/step")]
    assert len(steps) == sum(s for _, s, _ in EPISODES)
    first = steps[0]
    assert first["episode"] == 0 and first["step"] == 1
    assert first["t"] == pytest.approx(0.1)
    assert first["reward_terms"] == {"goal": 0.0, "approach": 0.5}
    assert first["q_values"] == [0.0, 1.0, 2.0, 3.0, 4.0]
    assert first["epsilon"] == 0.1 and first["weird"] is None  # NaN is not JSON
    assert (first["x"], first["yaw"]) == pytest.approx((pose_at(0)[0], pose_at(0)[2]))
    train = [json.loads(m.data) for m in raw_messages(path, "/train")]
    assert [t["loss"] for t in train] == pytest.approx([0.0, 0.1, 0.2])


def test_metadata_and_attachments(recording):
    path, _, _ = recording
    with path.open("rb") as f:
        reader = make_reader(f)
        meta = {m.name: m.metadata for m in reader.iter_metadata()}
        atts = {a.name: a for a in reader.iter_attachments()}
    assert meta["run"] == {"seed": "3", "git_commit": "abc123"}
    assert meta["config"] == {"lr": "0.001", "layers": "[64,64]"}
    assert meta["p3at.recorder"]["dt"] == "0.1"
    assert set(atts) == {"test-0001/world.json", "test-0002/world.json"}
    assert atts["test-0001/world.json"].media_type == "application/json"
    back = World.from_dict(json.loads(atts["test-0002/world.json"].data))
    assert back.to_dict() == make_world("test-0002", 0.5).to_dict()


def test_close_idempotent_and_interrupted(tmp_path: Path, caplog):
    path = tmp_path / "c.mcap"
    rec = Recorder(path)
    rec.begin_episode(make_world(), 4)
    for i in range(7):
        rec.log_step(pose_at(i), ranges_at(i), {"reward": 1.0})
    rec.close()
    rec.close()
    rec.log_step(pose_at(8), ranges_at(8), {})  # dropped, with one warning
    rec.log_train({"loss": 1.0})
    assert rec.closed and "closed" in caplog.text
    (ep,) = read_summary(path).episodes
    assert (ep.episode, ep.outcome, ep.steps, ep.reward) == (4, "interrupted", 7, 7.0)
    assert len(raw_messages(path, "/step")) == 7


def test_bad_arguments(tmp_path: Path):
    with pytest.raises(InputError):
        Recorder(tmp_path / "x.mcap", dt=0.0)
    rec = Recorder(tmp_path / "y.mcap")
    with pytest.raises(RuntimeError):
        rec.log_step((0, 0, 0), np.zeros(9), {})
    rec.close()
    assert FrameTransform  # the protobuf module imports cleanly
    assert os.path.exists(tmp_path / "y.mcap")


def test_for_env_takes_the_robot_frames_from_the_model(tmp_path: Path):
    from p3at_mj.env import NavEnv

    env = NavEnv(world=make_world())
    env.reset(seed=0)
    rec = Recorder.for_env(tmp_path / "env.mcap", env, {"run": "x"})
    assert rec.max_range == env.max_range == 10.0
    assert rec.robot is env.robot
    rec.begin_episode(env.world, 0)
    for _ in range(3):
        env.step(0)
        rec.log_step(env.pose, env.ranges, {"reward": 0.0})
    rec.end_episode("timeout", 3, 0.0)
    rec.close()
    assert read_summary(tmp_path / "env.mcap").complete
