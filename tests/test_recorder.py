"""Recorder: MCAP content read back with mcap's reader, robustness to SIGINT, rotation."""

from __future__ import annotations

import itertools
import json
import math
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Log_pb2 import Log
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap.decoder import DecoderFactory as McapDecoderFactory
from mcap.reader import make_reader
from mcap_protobuf.decoder import DecoderFactory

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording import Recorder, part_path, read_summary
from p3at_mj.recording.episode import STEP_BATCH
from p3at_mj.trajectory import path_length, turning_points
from p3at_mj.worlds.world import Obstacle, World, WorldConfig

CONCAVE = ((0.0, 0.0), (1.2, 0.0), (1.2, 1.0), (0.6, 0.4), (0.0, 1.0))  # a "U"-ish notch
PROTO_TOPICS = {
    "/tf": "foxglove.FrameTransform",
    "/lidar": "foxglove.LaserScan",
    "/world": "foxglove.SceneUpdate",
    "/path": "foxglove.SceneUpdate",
    "/rays": "foxglove.SceneUpdate",
    "/episode": "foxglove.Log",
}


def make_world(wid: str = "test-0001", shift: float = 0.0) -> World:
    obstacles = [
        Obstacle("box", 3.0 + shift, 3.0, 0.3, 0.6, (0.5, 0.3)),
        Obstacle("cylinder", 6.0, 6.0 + shift, 0.0, 0.6, (0.4,)),
        Obstacle("polygon", 5.0, 2.0, 0.2, 0.6, (), CONCAVE),
        Obstacle("box", 2.0, 8.0, 0.0, 0.6, (1.5, 0.05), role="wall"),
    ]
    return World(
        id=wid,
        seed=7,
        config=WorldConfig(),
        arena=(0.0, 0.0, 10.0, 10.0),
        obstacles=obstacles,
        start=(1.0, 1.0, 0.25),
        goal=(9.0, 9.0),
        reference_path=[(1.0, 1.0), (4.5, 5.0), (9.0, 9.0)],
        reference_length=11.3,
    )


def pose_at(i: int) -> tuple[float, float, float]:
    return (1.0 + 0.05 * i, 1.0 + 0.3 * math.sin(0.1 * i), 0.25 + 0.02 * i)


def ranges_at(i: int) -> np.ndarray:
    return 0.5 + 0.1 * np.arange(9) + 0.01 * i


def info_at(i: int) -> dict:
    return {
        "action": i % 5,
        "reward": 0.5,
        "reward_terms": {"goal": 0.0, "approach": np.float32(0.5)},
        "r_ate": 0.25,
        "q_values": np.arange(5, dtype=np.float32) + i,
        "epsilon": np.float64(0.1),
        "weird": float("nan"),
    }


EPISODES = [
    ("test-0001", 25, "success"),
    ("test-0001", 13, "collision"),
    ("test-0002", 30, "timeout"),
]


def record(path: Path, **kwargs) -> tuple[Recorder, list]:
    worlds = {"test-0001": make_world("test-0001"), "test-0002": make_world("test-0002", 0.5)}
    summaries = []
    with Recorder(
        path,
        metadata={"config": {"lr": 0.001, "layers": [64, 64]}, "seed": "3", "git_commit": "abc123"},
        **kwargs,
    ) as rec:
        for k, (wid, steps, outcome) in enumerate(EPISODES):
            rec.begin_episode(worlds[wid], k)
            for i in range(steps):
                rec.log_step(pose_at(i), ranges_at(i), info_at(i))
            summaries.append(rec.end_episode(outcome, steps, 0.5 * steps))
            rec.log_train({"loss": 0.1 * k, "success_rate": 0.5, "episode_reward": 0.5 * steps})
    return rec, summaries


@pytest.fixture
def run(tmp_path: Path):
    path = tmp_path / "run.mcap"
    rec, summaries = record(path, log_rays=True)
    return path, rec, summaries


def test_rays_are_off_by_default(tmp_path: Path):
    path = tmp_path / "plain.mcap"
    record(path)
    topics = {c.topic for c in read_summary(path).channels}
    assert "/rays" not in topics and {"/tf", "/lidar", "/step", "/path"} <= topics


class JsonDecoderFactory(McapDecoderFactory):
    def decoder_for(self, message_encoding, schema):
        return json.loads if message_encoding == "json" else None


def messages(path: Path, topics=None):
    """Every message in file order: (topic, mcap message, decoded protobuf or JSON)."""
    factories = [DecoderFactory(), JsonDecoderFactory()]
    with path.open("rb") as f:
        reader = make_reader(f, decoder_factories=factories, validate_crcs=True)
        return [
            (channel.topic, message, decoded)
            for _, channel, message, decoded in reader.iter_decoded_messages(
                topics=topics, log_time_order=False
            )
        ]


def raw_messages(path: Path, topic: str):
    with path.open("rb") as f:
        reader = make_reader(f)
        return [m for _, _, m in reader.iter_messages(topics=[topic], log_time_order=False)]


def test_schemas_and_channels(run):
    path, _, _ = run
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


def test_message_counts(run):
    path, _, _ = run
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
    # clear at begin + one chunk per 10 steps + the whole path at the end
    assert counts["/path"] == sum(1 + s // 10 + 1 for s in steps)


def test_decoded_fields_and_clock(run):
    path, _, _ = run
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


def test_one_pose_per_frame_and_log_time(run):
    """The viewer keys transforms by time: a frame's poses need strictly increasing times."""
    path, _, _ = run
    times: dict[str, list[int]] = {}
    for _, message, tf in messages(path, ["/tf"]):
        times.setdefault(tf.child_frame_id, []).append(message.log_time)
    base = np.array(times["base_link"])
    assert len(base) == sum(s for _, s, _ in EPISODES) + len(EPISODES)
    assert np.all(np.diff(base) > 0)
    assert np.all(np.diff(times["lidar"]) > 0)


def test_rays_coloured_in_lidar_frame(run):
    path, _, _ = run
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


def test_path_chunks_are_linear_in_size(run):
    path, _, _ = run
    updates = [SceneUpdate.FromString(m.data) for m in raw_messages(path, "/path")]
    first = EPISODES[0][1]
    ep0 = updates[: 1 + first // 10 + 1]
    chunk_points = [len(u.entities[0].lines[0].points) for u in ep0[1:-1]]
    assert chunk_points == [11, 11]  # start pose + 10 poses, then the last point + 10 new
    assert len({u.entities[0].id for u in ep0[1:]}) == len(ep0) - 1  # each chunk a new entity
    final = ep0[-1]
    assert final.deletions[0].type == 1
    pts = np.array([[p.x, p.y] for p in final.entities[0].lines[0].points])
    assert len(pts) == first + 1
    np.testing.assert_allclose(pts[0], make_world().start[:2])


def test_episode_logs_and_summaries(run):
    path, _, summaries = run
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


def test_step_json(run):
    path, _, _ = run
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


def test_metadata_and_attachments(run):
    path, _, _ = run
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


def test_scalar_only_episodes_advance_clock(tmp_path: Path):
    path = tmp_path / "train.mcap"
    with Recorder(path, dt=0.05) as rec:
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
    with Recorder(path) as rec:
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


CHILD = textwrap.dedent(
    """
    import math, signal, sys, time
    import numpy as np
    sys.path.insert(0, {tests!r})
    from test_recorder import make_world
    from p3at_mj.recording import Recorder

    mode = sys.argv[2]
    rec = Recorder(sys.argv[1], max_bytes=int(sys.argv[3]) or None, chunk_size=4096)
    stop = []
    if mode == "handler":  # the trainer's pattern: close from the handler, finish the step
        def on_sigint(signum, frame):
            rec.close()
            stop.append(signum)
        signal.signal(signal.SIGINT, on_sigint)
    world = make_world()
    with rec:
        k = 0
        while not stop:
            rec.begin_episode(world, k)
            for i in range(200):
                rec.log_step((1 + 0.01 * i, 1.0, 0.0), np.full(9, 2.0), {{"reward": 0.1}})
                if k == 1 and i == 50:
                    print("ready", flush=True)
                    while not stop:  # hold the episode open until the signal lands
                        time.sleep(0.005)
                if stop:
                    break
            rec.end_episode("timeout", 200, 20.0)
            k += 1
    print("exited", flush=True)
    """
)


@pytest.mark.parametrize(
    ("mode", "max_bytes"), [("default", 0), ("handler", 0), ("default", 20000)]
)
def test_sigint_leaves_valid_files(tmp_path: Path, mode: str, max_bytes: int):
    script = tmp_path / "child.py"
    script.write_text(CHILD.format(tests=str(Path(__file__).parent)))
    path = tmp_path / "sig.mcap"
    proc = subprocess.Popen(
        [sys.executable, str(script), str(path), mode, str(max_bytes)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    assert proc.stdout.readline().strip() == "ready"
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    if mode == "handler":
        assert proc.returncode == 0 and "exited" in out, err
    else:
        assert proc.returncode != 0 and "KeyboardInterrupt" in err
    files = sorted(tmp_path.glob("sig*.mcap"), key=lambda p: (p.name != "sig.mcap", p.name))
    assert files and (len(files) > 1) == bool(max_bytes)
    outcomes = []
    for p in files:
        s = read_summary(p)
        assert s.complete and s.time_ordered
        with p.open("rb") as f:
            list(make_reader(f, validate_crcs=True).iter_messages())
        outcomes += [e.outcome for e in s.episodes]
    finished = [o for o in outcomes if o != "incomplete"]  # rotation splits an episode
    assert finished[0] == "timeout" and finished[-1] == "interrupted"


def test_read_errors(tmp_path: Path):
    path = tmp_path / "small-chunks.mcap"
    record(path, chunk_size=2048)
    with pytest.raises(InputError, match="no such file"):
        read_summary(tmp_path / "missing.mcap")
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"definitely not mcap")
    with pytest.raises(FileFormatError, match="not an MCAP file"):
        read_summary(bad)
    cut = tmp_path / "cut.mcap"
    data = path.read_bytes()
    cut.write_bytes(data[: len(data) // 3])
    with pytest.raises(FileFormatError, match="truncated"):
        read_summary(cut, allow_truncated=False)
    partial = read_summary(cut)
    assert partial.truncated and partial.error
    assert 0 < partial.read_bytes <= len(data) // 3
    assert 0 < partial.message_count < read_summary(path).message_count


def test_incomplete_episode_recomputed_from_tf(tmp_path: Path):
    path = tmp_path / "inc.mcap"
    rec = Recorder(path, chunk_size=1024)
    world = make_world()
    rec.begin_episode(world, 0)
    for i in range(40):
        rec.log_step(pose_at(i), ranges_at(i), {})
    rec._file.flush()  # what a kill leaves after a timed flush: no end line, no footer
    data = path.read_bytes()
    rec.close()
    cut = tmp_path / "killed.mcap"
    cut.write_bytes(data)
    (ep,) = read_summary(cut, allow_truncated=True).episodes
    assert ep.outcome == "incomplete" and ep.world == world.id
    n = ep.steps + 1
    assert 0 < ep.steps <= 40
    xy = np.array([world.start[:2]] + [pose_at(i)[:2] for i in range(n - 1)])
    assert ep.path_length == pytest.approx(path_length(xy))


def test_bad_arguments(tmp_path: Path):
    with pytest.raises(InputError):
        Recorder(tmp_path / "x.mcap", dt=0.0)
    rec = Recorder(tmp_path / "y.mcap")
    with pytest.raises(RuntimeError):
        rec.log_step((0, 0, 0), np.zeros(9), {})
    rec.close()
    assert FrameTransform  # the protobuf module imports cleanly
    assert os.path.exists(tmp_path / "y.mcap")


class SpyChannel:
    """Stands in for a file's channel; runs ``hook`` before each message it passes on."""

    def __init__(self, channel, hook) -> None:
        self.channel, self.hook = channel, hook

    def log(self, data: bytes, log_time: int) -> None:
        self.hook()
        self.channel.log(data, log_time)


def spy_on_step_writes(rec: Recorder, hook) -> dict:
    f = rec._file
    original = {}
    for topic in ("/tf", "/lidar", "/rays", "/step"):
        original[topic] = f.channels.get(topic) or f.channel(topic)
        f.channels[topic] = SpyChannel(original[topic], hook)
    return original


def test_close_from_handler_during_write_is_deferred(tmp_path: Path):
    """A trainer's SIGINT handler may call close() while a record is half-written."""
    path = tmp_path / "defer.mcap"
    rec = Recorder(path)
    rec.begin_episode(make_world(), 0)
    calls = []

    def hook():
        calls.append(1)
        if len(calls) == 2:  # in the middle of a step's batch
            rec.close()
            assert not rec.closed  # deferred until the batch is written

    spy_on_step_writes(rec, hook)
    for i in range(STEP_BATCH):  # the last step writes the batch
        rec.log_step(pose_at(i), ranges_at(i), {})
    assert rec.closed
    rec.log_step(pose_at(1), ranges_at(1), {})  # dropped
    s = read_summary(path)
    assert s.complete
    assert next(c.count for c in s.channels if c.topic == "/step") == STEP_BATCH
    assert [e.outcome for e in s.episodes] == ["interrupted"]


def test_ctrl_c_during_write_is_raised_after_it(tmp_path: Path):
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    path = tmp_path / "kbd.mcap"
    rec = Recorder(path)
    handler = signal.getsignal(signal.SIGINT)
    assert handler is not signal.default_int_handler  # the guard is installed while open
    rec.begin_episode(make_world(), 0)
    calls = []

    def hook():
        calls.append(1)
        if len(calls) == 1:
            handler(signal.SIGINT, None)  # what Python runs when Ctrl-C lands here

    original = spy_on_step_writes(rec, hook)
    with pytest.raises(KeyboardInterrupt):
        for i in range(STEP_BATCH):  # the last step writes the batch
            rec.log_step(pose_at(i), ranges_at(i), {})
    assert len(calls) == 3 * STEP_BATCH  # the whole batch (/tf, /lidar, /step) was written first
    rec._file.channels.update(original)
    rec.close()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    s = read_summary(path)
    lidar = next(c.count for c in s.channels if c.topic == "/lidar")
    assert s.complete and lidar == STEP_BATCH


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


def test_a_new_file_mid_episode_starts_from_the_robot_s_latest_pose(tmp_path: Path):
    """After a rotation within an episode the new part starts from the robot's pose at the last
    step the previous part holds (at that step's time; the next steps follow), not the
    episode's start."""
    from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
    from foxglove_schemas_protobuf.Log_pb2 import Log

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
