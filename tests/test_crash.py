"""Logs that survive a SIGKILL: a killed recorder leaves its log up to its last flush."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

from p3at_mj.cli import main
from p3at_mj.recording import read_summary

TESTS = Path(__file__).resolve().parent

RECORDING = textwrap.dedent(
    """
    import sys, time
    sys.path.insert(0, {tests!r})
    from recordings import make_world, pose_at, ranges_at
    from p3at_mj.recording import Recorder

    rec = Recorder(sys.argv[1], flush_every_s=0.3)
    world = make_world()
    for k in range(10_000):
        rec.begin_episode(world, k)
        for i in range(20):
            rec.log_step(pose_at(i), ranges_at(i), {{"action": i % 5, "reward": 0.5}})
            time.sleep(0.002)
        rec.end_episode("timeout", 20, 10.0)
        rec.log_train({{"episode": k, "reward": 10.0}})
    """
)


def wait_for(condition, timeout_s: float) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.1)
    return False


def complete_episodes(path: Path) -> int:
    if not path.exists() or path.stat().st_size == 0:
        return 0
    return sum(e.outcome != "incomplete" for e in read_summary(path).episodes)


def test_sigkill_during_recording_leaves_the_log_up_to_the_last_flush(tmp_path: Path, capsys):
    path = tmp_path / "killed.mcap"
    script = RECORDING.format(tests=str(TESTS))
    proc = subprocess.Popen([sys.executable, "-c", script, str(path)], stderr=subprocess.PIPE)
    try:
        # the header and metadata at once, then a chunk every 0.3 s: wait until the flushed part
        # holds three complete episodes (a loaded machine writes fewer episodes per second)
        assert wait_for(lambda: complete_episodes(path) >= 3, 60)
    finally:
        proc.send_signal(signal.SIGKILL)
        _, err = proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL, err.decode()
    summary = read_summary(path)
    assert summary.truncated and summary.error
    done = [e for e in summary.episodes if e.outcome != "incomplete"]
    assert len(done) >= 3 and all(e.steps == 20 and e.outcome == "timeout" for e in done)
    counts = {c.topic: c.count for c in summary.channels}
    assert counts["/lidar"] >= 20 * len(done) and counts["/train"] >= len(done) - 1
    assert 0 < summary.read_bytes <= summary.size_bytes
    assert summary.time_ordered

    assert main(["log", "info", str(path)]) == 0
    out = capsys.readouterr().out
    assert "TRUNCATED" in out.splitlines()[0]
    assert f"recovered {summary.message_count} messages and {len(done)} complete episodes" in out
    assert main(["log", "episodes", str(path)]) == 0
    rows = capsys.readouterr().out.splitlines()[2:]
    assert len(rows) == len(summary.episodes)


def test_sigkill_of_training_keeps_train_mcap_and_train_log(tmp_path: Path):
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
    flags = {
        "total-steps": 1_000_000,
        "world-pool": 3,
        "difficulty": "easy",
        "max-episode-steps": 60,
        "val-every": 0,
        "checkpoint-every": 500_000,
        "learning-starts": 200,
        "batch-size": 16,
        "hidden": "16,16",
        "one-process": None,
    }
    for key, value in flags.items():
        cmd += [f"--{key}"] + ([] if value is None else [str(value)])
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    mcap, curves = out / "train.mcap", out / "curves.csv"
    try:
        # the recorder writes a chunk out every 2 s of wall time: wait for more than that
        started = wait_for(lambda: curves.exists() and len(curves.read_text().splitlines()) > 2, 90)
        assert started, "training did not start"
        size = mcap.stat().st_size
        assert wait_for(lambda: mcap.stat().st_size > size, 30), "no chunk written out"
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=30)
    assert proc.returncode == -signal.SIGKILL
    assert "training" in (out / "train.log").read_text()
    summary = read_summary(mcap)
    assert summary.truncated
    train_messages = next(c.count for c in summary.channels if c.topic == "/train")
    assert train_messages >= 1
    assert os.path.getsize(mcap) == summary.size_bytes
