"""Episodes in a recording: their /path pieces, /episode lines, summaries and clock."""

from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np
import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from recordings import EPISODES, info_at, make_world, pose_at, ranges_at, raw_messages

from p3at_mj.recording import Recorder, read_summary
from p3at_mj.trajectory import path_length, turning_points


def test_every_path_message_holds_the_path_from_the_start_to_the_chassis(recording):
    """After a seek a viewer shows the last /path message: it must be the whole path so far."""
    path, _, _ = recording
    poses = {}
    for m in raw_messages(path, "/tf"):
        tf = FrameTransform.FromString(m.data)
        if tf.child_frame_id == "base_link":
            poses[m.log_time] = (tf.translation.x, tf.translation.y)
    updates = [(m.log_time, SceneUpdate.FromString(m.data)) for m in raw_messages(path, "/path")]
    first = EPISODES[0][1]
    ep0 = updates[: first + 2]
    assert ep0[0][1].deletions[0].type == 1  # the start clears the last episode's path
    assert {u.entities[0].id for _, u in ep0} == {"path/0"}  # one entity, replaced each time
    for k, (t_ns, update) in enumerate(ep0[:-1]):
        pts = [(p.x, p.y) for p in update.entities[0].lines[0].points]
        assert len(pts) == k + 1
        np.testing.assert_allclose(pts[0], make_world().start[:2])
        np.testing.assert_allclose(pts[-1], poses[t_ns])  # joined to the chassis
    final = ep0[-1][1]
    pts = np.array([[p.x, p.y] for p in final.entities[0].lines[0].points])
    assert len(pts) == first + 1
    np.testing.assert_allclose(pts[-1], pose_at(first - 1)[:2])
    second = updates[first + 2][1]
    assert second.deletions[0].type == 1 and second.entities[0].id == "path/1"


def test_log_time_is_the_wall_clock_at_the_start_plus_simulated_time(tmp_path: Path):
    path = tmp_path / "wall.mcap"
    before = time.time_ns()
    with Recorder(path, dt=0.1) as rec:
        rec.begin_episode(make_world(), 0)
        for i in range(5):
            rec.log_step(pose_at(i), ranges_at(i), {})
        rec.end_episode("timeout", 5, 0.0)
        rec.log_train({"episode": 0}, t=2.0)
    origin = rec.time_origin_ns
    assert before <= origin <= time.time_ns()
    times = [m.log_time - origin for m in raw_messages(path, "/lidar")]
    assert times == [k * 100_000_000 for k in range(1, 6)]
    train = raw_messages(path, "/train")
    assert train[0].log_time == origin + 2 * 10**9
    assert json.loads(train[0].data)["t"] == pytest.approx(2.0)
    back = read_summary(path)
    assert back.time_origin_ns == origin
    assert back.metadata["p3at.recorder"]["time_origin_ns"] == str(origin)
    assert back.episodes[0].start_s == 0.0 and back.episodes[0].end_s == pytest.approx(0.5)


def test_episode_logs_and_summaries(recording):
    path, _, summaries = recording
    logs = [Log.FromString(m.data) for m in raw_messages(path, "/episode")]
    assert logs[0].message == "start episode=0 world=test-0001"
    assert logs[1].message.startswith("end episode=0 world=test-0001 outcome=success steps=25")
    assert logs[1].level == Log.INFO and logs[3].level == Log.WARNING
    xy = np.array([make_world().start[:2]] + [pose_at(i)[:2] for i in range(25)])
    assert summaries[0].path_length == pytest.approx(path_length(xy))
    assert summaries[0].turning_points == turning_points(xy)
    back = read_summary(path)
    assert back.complete and back.time_ordered
    assert [(e.world, e.steps, e.outcome) for e in back.episodes] == EPISODES
    for got, want in zip(back.episodes, summaries, strict=True):
        assert got.path_length == pytest.approx(want.path_length, rel=1e-5)
        assert got.turning_points == want.turning_points
        assert got.reward == pytest.approx(want.reward)
        assert got.start_s == pytest.approx(want.start_s)


def test_scalar_only_episodes_advance_clock(tmp_path: Path):
    path = tmp_path / "train.mcap"
    with Recorder(path, dt=0.05, time_origin_ns=0) as rec:
        for k in range(3):
            rec.begin_episode(make_world(), k)
            summary = rec.end_episode("timeout", steps=100, reward=-1.0)
            assert summary.path_length is None and summary.turning_points is None
            rec.log_train({"loss": 1.0 / (k + 1), "env_steps": 100 * (k + 1)})
        rec.log_train({"loss": 0.0}, t=1.0)  # earlier than the clock: clamped
    train = raw_messages(path, "/train")
    assert [m.log_time for m in train] == [5 * 10**9, 10 * 10**9, 15 * 10**9, 15 * 10**9]
    assert len(raw_messages(path, "/step")) == 0
    assert [e.end_s for e in read_summary(path).episodes] == pytest.approx([5.0, 10.0, 15.0])


def test_explicit_time_never_goes_back(tmp_path: Path):
    path = tmp_path / "t.mcap"
    with Recorder(path, time_origin_ns=0) as rec:
        rec.begin_episode(make_world(), 0)
        for t in (0.02, 0.04, 0.03, 0.10):
            rec.log_step(pose_at(0), ranges_at(0), {}, t=t)
        rec.end_episode("timeout", 4, 0.0)
        rec.begin_episode(make_world(), 1)
        rec.log_step(pose_at(0), ranges_at(0), {}, t=0.02)
        rec.end_episode("timeout", 1, 0.0)
    times = [m.log_time for m in raw_messages(path, "/lidar")]
    # episode 1 starts one dt after the last pose of episode 0 (0.10 s), at 0.20 s
    assert times == [20_000_000, 40_000_000, 40_000_000, 100_000_000, 220_000_000]


def test_kept_steps_reach_the_file_within_half_the_flush_time(tmp_path: Path):
    """A slow loop (fewer than STEP_BATCH steps a flush) still gets its steps on disk in time."""
    path = tmp_path / "slow.mcap"
    rec = Recorder(path, flush_every_s=0.2)
    rec.begin_episode(make_world(), 0)
    for i in range(4):  # 0.12 s apart: each second step finds the first kept 0.1 s or more
        rec.log_step(pose_at(i), ranges_at(i), info_at(i))
        time.sleep(0.12)
    s = read_summary(path)  # not closed: read as a killed run's file
    assert s.truncated
    assert next(c.count for c in s.channels if c.topic == "/step") >= 2
    rec.close()
    assert next(c.count for c in read_summary(path).channels if c.topic == "/step") == 4
