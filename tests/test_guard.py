"""A recording stays valid when SIGINT or a close lands in the middle of a write."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
from mcap.reader import make_reader
from recordings import make_world, pose_at, ranges_at

from p3at_mj.recording import Recorder, read_summary
from p3at_mj.recording.episode import STEP_BATCH

CHILD = textwrap.dedent(
    """
    import math, signal, sys, time
    import numpy as np
    sys.path.insert(0, {tests!r})
    from recordings import make_world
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


class SpyChannel:
    """Stands in for a file's channel; runs ``hook`` before each message it passes on."""

    def __init__(self, channel, hook) -> None:
        self.channel, self.hook = channel, hook

    def log(self, data: bytes, log_time: int) -> None:
        self.hook()
        self.channel.log(data, log_time)


def spy_on_step_writes(rec: Recorder, hook) -> dict:
    f = rec._out.file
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
    rec._out.file.channels.update(original)
    rec.close()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    s = read_summary(path)
    lidar = next(c.count for c in s.channels if c.topic == "/lidar")
    assert s.complete and lidar == STEP_BATCH
