"""The live view: a real WebSocket client on loopback subscribes and decodes what it receives."""

from __future__ import annotations

import asyncio
import base64
import json
import struct
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import websockets
from google.protobuf import descriptor_pb2, descriptor_pool, message_factory
from recordings import make_world, pose_at, ranges_at

from p3at_mj.errors import InputError
from p3at_mj.recording import LiveServer, Recorder, read_summary

# foxglove-sdk 0.30 speaks the protocol under its new name only; it is the same protocol as
# foxglove.websocket.v1 (Lichtblick accepts both since its pull request #819). Offer both, as the
# Foxglove app does.
SUBPROTOCOLS = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
TIMEOUT_S = 20.0


def decoder(channel: dict[str, Any]) -> Any:
    """The decoder of an advertised channel: JSON, or protobuf built from the advertised schema."""
    if channel["encoding"] == "json":
        assert channel["schemaEncoding"] == "jsonschema"
        return json.loads
    assert channel["encoding"] == "protobuf" and channel["schemaEncoding"] == "protobuf"
    files = descriptor_pb2.FileDescriptorSet.FromString(base64.b64decode(channel["schema"]))
    pool = descriptor_pool.DescriptorPool()
    for f in files.file:
        pool.Add(f)
    cls = message_factory.GetMessageClass(pool.FindMessageTypeByName(channel["schemaName"]))
    return cls.FromString


async def watch(url: str, wanted: dict[str, int]) -> dict[str, list[Any]]:
    """Connect, subscribe to the topics of ``wanted`` and decode that many messages of each."""
    async with asyncio.timeout(TIMEOUT_S):
        return await _watch(url, wanted)


async def _watch(url: str, wanted: dict[str, int]) -> dict[str, list[Any]]:
    topics = list(wanted)
    async with websockets.connect(
        url, subprotocols=SUBPROTOCOLS, open_timeout=TIMEOUT_S, close_timeout=1, proxy=None
    ) as ws:
        assert ws.subprotocol == "foxglove.sdk.v1"
        channels: dict[str, dict[str, Any]] = {}
        while not set(topics) <= set(channels):
            frame = await asyncio.wait_for(ws.recv(), TIMEOUT_S)
            if isinstance(frame, str) and json.loads(frame)["op"] == "advertise":
                channels.update({c["topic"]: c for c in json.loads(frame)["channels"]})
        subscriptions = [{"id": i, "channelId": channels[t]["id"]} for i, t in enumerate(topics)]
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subscriptions}))
        decoders = [decoder(channels[t]) for t in topics]
        got: dict[str, list[Any]] = {t: [] for t in topics}
        while any(len(got[t]) < n for t, n in wanted.items()):
            frame = await asyncio.wait_for(ws.recv(), TIMEOUT_S)
            if isinstance(frame, str):
                continue
            opcode, sub, log_time = struct.unpack_from("<BIQ", frame)
            assert opcode == 1  # message data
            got[topics[sub]].append((log_time, decoders[sub](frame[13:])))
        return got


def drive(rec: Recorder, stop: threading.Event) -> None:
    """Log steps until ``stop``, as a running evaluation would."""
    i = 0
    while not stop.is_set():
        rec.log_step(pose_at(i), ranges_at(i), {"action": i % 5, "reward": 0.1})
        i += 1
        time.sleep(0.005)


def test_client_receives_and_decodes_tf_lidar_and_the_scene(tmp_path: Path):
    server = LiveServer(port=0)  # a free port on loopback
    assert server.url.startswith("ws://127.0.0.1:") and not server.active
    rec = Recorder(tmp_path / "live.mcap", live=server, time_origin_ns=0)
    rec.begin_episode(make_world(), 0)  # before any client: the scene is resent on subscribe
    stop = threading.Event()
    worker = threading.Thread(target=drive, args=(rec, stop))
    worker.start()
    try:
        got = asyncio.run(watch(server.url, {"/tf": 3, "/lidar": 3, "/world": 1}))
    finally:
        stop.set()
        worker.join()
    rec.close()
    tfs = [tf for _, tf in got["/tf"] if tf.child_frame_id == "base_link"]
    assert tfs and all(tf.parent_frame_id == "world" for tf in tfs)
    times = [t for t, tf in got["/tf"] if tf.child_frame_id == "base_link"]
    assert np.all(np.diff(times) > 0)
    scans = [scan for _, scan in got["/lidar"]]
    assert all(scan.frame_id == "lidar" and len(scan.ranges) == 9 for scan in scans)
    step = round((scans[0].timestamp.seconds * 10**9 + scans[0].timestamp.nanos) / 1e8) - 1
    np.testing.assert_allclose(scans[0].ranges, ranges_at(step), rtol=1e-6)
    ids = {e.id for _, update in got["/world"] for e in update.entities}
    assert {"floor", "goal", "robot"} <= ids
    # the file got the same run, complete
    summary = read_summary(tmp_path / "live.mcap")
    assert summary.complete and summary.episodes[0].outcome == "interrupted"
    assert not server.active  # closing the recorder stopped the server


def test_no_client_no_message_built(monkeypatch):
    server = LiveServer(port=0, every=3)
    rec = Recorder(None, live=server)

    def refuse(*args: object) -> None:
        raise AssertionError("a message was built with nobody to receive it")

    monkeypatch.setattr(rec._encoder, "step", refuse)
    monkeypatch.setattr("p3at_mj.recording.encoding.DrivenPath.message", refuse)
    rec.begin_episode(make_world(), 0)
    for i in range(20):
        rec.log_step(pose_at(i), ranges_at(i), {"reward": 1.0})
    summary = rec.end_episode("timeout", 20, 20.0)
    assert summary is not None and summary.steps == 20 and summary.path_length > 0
    assert not rec.wants_episode(0, to_file=False)  # no client: a training run records nothing
    assert not rec.wants_episode(3, to_file=False)
    rec.close()


def test_bad_live_arguments(tmp_path: Path):
    with pytest.raises(InputError, match="live-every"):
        LiveServer(port=0, every=0)
    with pytest.raises(InputError, match="a file, a live server or both"):
        Recorder(None)
    first = LiveServer(port=0)
    try:
        with pytest.raises(InputError, match=f"cannot listen on 127.0.0.1:{first.port}"):
            LiveServer(port=first.port)
    finally:
        first.close()


def test_training_shows_on_the_live_view_and_records_only_its_own_episodes(tmp_path: Path):
    from test_train_loop import tiny

    from p3at_mj_train.loop import train

    server = LiveServer(port=0, every=2)
    got: dict[str, Any] = {}

    def client() -> None:
        try:
            wanted = {"/tf": 5, "/lidar": 5, "/episode": 4, "/train": 2}
            got.update(asyncio.run(watch(server.url, wanted)))
        except Exception as exc:  # reported below, in the test's thread
            got["error"] = exc

    viewer = threading.Thread(target=client)
    viewer.start()
    # the file holds scalars only
    cfg = tiny(total_steps=3000, val_every=0, learning_starts=200, record_every=0)
    train(cfg, tmp_path / "run", progress=False, actor=False, live=server)
    viewer.join(timeout=TIMEOUT_S)
    assert "error" not in got, got.get("error")
    starts = [line.message.split() for _, line in got["/episode"]]
    shown = [int(w[1].split("=")[1]) for w in starts if w[0] == "start"]
    assert shown and all(k % 2 == 0 for k in shown)  # every 2nd episode, as asked
    assert all(isinstance(m["loss"], (float, type(None))) for _, m in got["/train"])
    assert all(len(scan.ranges) == 9 for _, scan in got["/lidar"])
    assert {tf.child_frame_id for _, tf in got["/tf"]} >= {"base_link"}
    summary = read_summary(tmp_path / "run" / "train.mcap")
    topics = {c.topic for c in summary.channels}
    assert summary.complete and "/train" in topics and "/tf" not in topics
    assert not server.active


def test_live_view_gets_steps_at_its_rate_with_the_whole_path(monkeypatch, tmp_path: Path):
    """Per-step topics at most ``max_rate_hz`` (wall clock) to the viewer, each with the whole
    path driven so far, so the drawn path reaches the chassis; the file gets every step."""
    from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate

    clock = [100.0]
    monkeypatch.setattr("p3at_mj.recording.sinks.time.monotonic", lambda: clock[0])
    server = LiveServer(port=0, max_rate_hz=10.0)
    sent: list[tuple[str, bytes]] = []
    monkeypatch.setattr(server, "write", lambda batch, t_ns: sent.extend(batch))
    server._subscriptions = 1  # as a subscribed client makes it
    rec = Recorder(tmp_path / "rate.mcap", live=server, path_every=10)
    rec.begin_episode(make_world(), 0)
    sent.clear()

    def count(topic: str) -> int:
        return sum(t == topic for t, _ in sent)

    for i in range(40):  # frozen clock: only the first step is due
        rec.log_step(pose_at(i), ranges_at(i), {"reward": 1.0})
    assert count("/lidar") == 1 and count("/step") == 1 and count("/path") == 1
    clock[0] += 0.05  # half a period: not yet
    rec.log_step(pose_at(40), ranges_at(40), {})
    assert count("/lidar") == 1
    clock[0] += 0.05
    rec.log_step(pose_at(41), ranges_at(41), {})
    assert count("/lidar") == 2 and count("/tf") == 2 and count("/path") == 2
    assert count("/rays") == 0  # off by default
    # each path the viewer got runs from the start to the step sent with it: no gap
    pieces = [SceneUpdate.FromString(d).entities[0] for t, d in sent if t == "/path"]
    points = [[(p.x, p.y) for p in e.lines[0].points] for e in pieces]
    assert {e.id for e in pieces} == {"path/0"}
    assert points[0] == [tuple(make_world().start[:2]), tuple(pose_at(0)[:2])]
    assert points[1][1:] == [tuple(pose_at(i)[:2]) for i in range(42)]
    rec.close()
    summary = read_summary(tmp_path / "rate.mcap")
    lidar = next(c for c in summary.channels if c.topic == "/lidar")
    assert lidar.count == 42  # the file has every step
    with pytest.raises(InputError, match="live-rate"):
        LiveServer(port=0, max_rate_hz=0.0)


def test_live_every_holds_for_episodes_the_file_records_too(monkeypatch, tmp_path: Path):
    """``--live-every 2`` with every episode recorded to the file: the viewer sees episodes 0, 2."""
    server = LiveServer(port=0, every=2)
    sent: list[str] = []
    monkeypatch.setattr(server, "write", lambda batch, t_ns: sent.extend(t for t, _ in batch))
    server._subscriptions = 1  # as a subscribed client makes it
    rec = Recorder(tmp_path / "every.mcap", live=server)
    shown = []
    for episode in range(4):
        sent.clear()
        rec.begin_episode(make_world(), episode)
        for i in range(5):
            rec.log_step(pose_at(i), ranges_at(i), {"reward": 1.0})
        rec.end_episode("timeout", 5, 5.0)
        if sent:
            shown.append(episode)
    rec.close()
    assert shown == [0, 2]
    episodes = read_summary(tmp_path / "every.mcap").episodes
    assert [e.episode for e in episodes] == [0, 1, 2, 3]  # the file keeps every episode


class FakeClock:
    """``time.monotonic`` and ``time.sleep`` of the sinks module: sleeping moves the clock."""

    def __init__(self, monkeypatch, on_sleep=None) -> None:
        self.now = 50.0
        self.sleeps: list[float] = []
        self.on_sleep = on_sleep
        monkeypatch.setattr("p3at_mj.recording.sinks.time.monotonic", lambda: self.now)
        monkeypatch.setattr("p3at_mj.recording.sinks.time.sleep", self.sleep)

    def sleep(self, seconds: float) -> None:
        self.sleeps.append(seconds)
        self.now += seconds
        if self.on_sleep is not None:
            self.on_sleep()


def test_live_speed_paces_the_shown_steps_to_simulated_time(monkeypatch):
    clock = FakeClock(monkeypatch)
    server = LiveServer(port=0, speed=2.0)
    server.pace(0)  # no viewer: never paced
    assert clock.sleeps == []
    server._subscriptions = 1
    for k in range(5):  # 0.2 s steps at twice real time: 0.1 s apart
        server.pace(k * 200_000_000)
    assert clock.sleeps == pytest.approx([0.1] * 4)
    clock.now += 0.05  # the run took 0.05 s of its own: the sleep makes up the rest
    server.pace(5 * 200_000_000)
    assert clock.sleeps[-1] == pytest.approx(0.05)
    clock.now += 10.0  # far behind (a slow step): anchored anew, no racing to catch up
    server.pace(6 * 200_000_000)
    server.pace(7 * 200_000_000)
    assert len(clock.sleeps) == 6 and clock.sleeps[-1] == pytest.approx(0.1)
    server.close()


def test_a_recorder_paces_the_episodes_a_viewer_is_shown(monkeypatch, tmp_path: Path):
    clock = FakeClock(monkeypatch)
    server = LiveServer(port=0, speed=1.0)
    monkeypatch.setattr(server, "write", lambda batch, t_ns: None)
    server._subscriptions = 1
    rec = Recorder(tmp_path / "paced.mcap", live=server, dt=0.25)
    rec.begin_episode(make_world(), 0)
    for i in range(9):
        rec.log_step(pose_at(i), ranges_at(i), {})
    rec.end_episode("timeout", 9, 0.0)
    rec.close()
    assert sum(clock.sleeps) == pytest.approx(8 * 0.25)  # real time from the first step on


def test_wait_for_a_viewer_and_hold_until_it_leaves(monkeypatch):
    server = LiveServer(port=0, hold=True)

    def viewer_comes() -> None:
        server._subscriptions = 3  # after the first poll: one client, three channels

    clock = FakeClock(monkeypatch, on_sleep=viewer_comes)
    server.wait_for_viewer()
    assert server.active and len(clock.sleeps) == 1

    def viewer_leaves() -> None:
        server._subscriptions -= 1  # a channel a poll, as the unsubscriptions come in

    clock.on_sleep = viewer_leaves
    server.close()
    assert len(clock.sleeps) == 1 + 3 and not server.active
    assert server._server is None
    server.close()  # idempotent, and no wait without a viewer
    assert len(clock.sleeps) == 4


def test_live_arguments_of_eval_and_train(monkeypatch):
    import argparse

    from p3at_mj.recording.cli import add_live_arguments, live_from_args

    for what, speed in (("the evaluation", 1.0), ("training", None)):
        parser = argparse.ArgumentParser()
        add_live_arguments(parser, what, speed=speed)
        assert parser.parse_args([]).live_speed == speed
    args = parser.parse_args(["--live", "--live-port", "0", "--live-speed", "-1"])
    with pytest.raises(InputError, match="live-speed"):
        live_from_args(args)
    waited = []
    monkeypatch.setattr(LiveServer, "wait_for_viewer", lambda self: waited.append(self))
    args = parser.parse_args(["--live", "--live-port", "0", "--live-speed", "0", "--live-wait"])
    server = live_from_args(args)
    assert server is not None and waited == [server] and server.speed is None  # 0: unpaced
    server.close()
    with pytest.raises(InputError, match="live-speed"):
        LiveServer(port=0, speed=0.0)
