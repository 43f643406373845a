"""A recording split over files by size or time, each part viewable on its own."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Log_pb2 import Log
from mcap.reader import make_reader
from recordings import EPISODES, info_at, make_world, pose_at, ranges_at, raw_messages, record

from p3at_mj.recording import Recorder, part_path, read_summary
from p3at_mj.recording.episode import STEP_BATCH


def test_rotation_by_size(tmp_path: Path):
    path = tmp_path / "rot.mcap"
    rec, _ = record(path, max_bytes=6000, chunk_size=4096)
    assert len(rec.paths) >= 3
    assert rec.paths[0] == path and rec.paths[1] == tmp_path / "rot-0001.mcap"
    assert part_path(path, 2) == tmp_path / "rot-0002.mcap"
    last, steps, episodes = -1, 0, []
    for p in rec.paths:
        s = read_summary(p)
        assert s.complete and s.time_ordered and s.message_count > 0
        with p.open("rb") as f:
            reader = make_reader(f, validate_crcs=True)
            assert reader.get_summary() is not None
            names = [a.name for a in reader.iter_attachments()]
            assert any(n.endswith("/world.json") for n in names)
            assert {m.name for m in reader.iter_metadata()} >= {"run", "config", "p3at.recorder"}
            topics = [c.topic for _, c, _ in reader.iter_messages(log_time_order=False)]
        assert "/world" in topics  # every part can be viewed on its own
        assert s.start_ns >= last
        last = s.end_ns
        steps += next(c.count for c in s.channels if c.topic == "/step")
        episodes += [e for e in s.episodes if e.outcome != "incomplete"]
    assert steps == sum(s for _, s, _ in EPISODES)
    assert [(e.world, e.steps, e.outcome) for e in episodes] == EPISODES


def test_rotation_by_time(tmp_path: Path, monkeypatch):
    clock = [1000.0]
    monkeypatch.setattr("p3at_mj.recording.rotation.time.monotonic", lambda: clock[0])
    path = tmp_path / "timed.mcap"
    with Recorder(path, rotate_every_s=60.0) as rec:
        for k in range(4):
            rec.begin_episode(make_world(), k)
            for i in range(5):
                rec.log_step(pose_at(i), ranges_at(i), {})
            rec.end_episode("timeout", 5, 0.0)
            clock[0] += 40.0  # a new file every second episode
    assert [p.name for p in rec.paths] == ["timed.mcap", "timed-0001.mcap"]
    assert [len(read_summary(p).episodes) for p in rec.paths] == [2, 2]


def test_a_new_file_mid_episode_starts_from_the_robot_s_latest_pose(tmp_path: Path):
    """After a rotation within an episode the new part starts from the robot's pose at the last
    step the previous part holds (at that step's time; the next steps follow), not the
    episode's start."""

    with Recorder(tmp_path / "rot.mcap", max_bytes=6000, chunk_size=4096) as rec:
        rec.begin_episode(make_world(), 0)
        for i in range(8 * STEP_BATCH):  # parts begin between batches of steps
            rec.log_step((1 + 0.01 * i, 1.0, 0.002 * i), ranges_at(i), info_at(i))
        rec.end_episode("timeout", 8 * STEP_BATCH, 0.0)
    continued = 0
    for before, part in itertools.pairwise(rec.paths):
        first_line = Log.FromString(raw_messages(part, "/episode")[0].data).message
        if not first_line.startswith("continue"):
            continue  # the part began with a new episode, at its own start pose
        last = raw_messages(before, "/step")[-1]
        step = json.loads(last.data)
        assert step["step"] > 1  # mid-episode
        steps = raw_messages(part, "/step")  # none in a part that holds only the episode's end
        assert not steps or json.loads(steps[0].data)["step"] == step["step"] + 1
        first_tf = next(m for m in raw_messages(part, "/tf") if b"base_link" in m.data[:40])
        assert first_tf.log_time == last.log_time
        tf = FrameTransform.FromString(first_tf.data)
        assert tf.child_frame_id == "base_link"
        assert (tf.translation.x, tf.translation.y) == (step["x"], step["y"])
        assert tf.rotation.z == pytest.approx(math.sin(0.5 * step["yaw"]), abs=1e-12)
        assert tf.rotation.w == pytest.approx(math.cos(0.5 * step["yaw"]), abs=1e-12)
        continued += 1
    assert continued >= 1
