"""Stops that keep everything: a signal in any phase of a run ends it resumable, never lost.

A SIGINT or SIGTERM during a validation (the final one included) or a checkpoint write ends the
run with ``last.pt``, ``summary.json`` saying where it was interrupted, the resume command and
status 130; ``--resume`` then gives the uninterrupted run bit for bit. A SIGTERM to the whole
process group leaves the actor's processes to the learner, which stops cleanly and closes them.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_train_loop import TINY, rows, tiny, weights

from p3at_mj.cli import main
from p3at_mj_train import loop
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.loop import train


def cli_flags(config: dict[str, Any]) -> list[str]:
    flags = []
    for k, v in config.items():
        value = ",".join(map(str, v)) if isinstance(v, tuple) else str(v)
        flags += [f"--{k.replace('_', '-')}", value]
    return flags


def assert_same_run(run: Path, full: Path) -> None:
    for name in ("curves.csv", "validation.csv"):
        assert rows(run / name) == rows(full / name), name
    for name in ("last.pt", "best.pt"):
        np.testing.assert_array_equal(weights(run / name), weights(full / name))


def test_sigint_during_the_final_validation_ends_the_run_resumable(
    full_run: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    caplog: pytest.LogCaptureFixture,
) -> None:
    validations = len(rows(full_run / "validation.csv"))
    real = loop.evaluate
    calls = []

    def signalling(env: Any, policy: Any, *args: Any, **kwargs: Any) -> Any:
        calls.append(1)
        if len(calls) < validations:
            return real(env, policy, *args, **kwargs)
        steps = []

        def policy_then_ctrl_c(obs: Any, episode: Any) -> Any:
            steps.append(1)
            if len(steps) == 5:  # in the middle of the final validation's first episode
                os.kill(os.getpid(), signal.SIGINT)
            return policy(obs, episode)

        return real(env, policy_then_ctrl_c, *args, **kwargs)

    monkeypatch.setattr(loop, "evaluate", signalling)
    out = tmp_path / "run"
    args = ["train", "--out", str(out), "--no-progress", "--one-process", *cli_flags(TINY)]
    with caplog.at_level(logging.WARNING):
        assert main(args) == 130
    assert len(calls) == validations
    summary = json.loads((out / "summary.json").read_text())
    assert summary["interrupted"] is True and summary["interrupted_in"] == "validation"
    assert summary["steps"] == TINY["total_steps"]
    command = f"p3at train --resume --out {out}"
    assert summary["resume_command"] == command
    assert command in caplog.text
    # the abandoned validation left no row and no best.pt of its own
    assert len(rows(out / "validation.csv")) == validations - 1
    assert Checkpoint.load_resumable(out / "last.pt").counters.step == TINY["total_steps"]

    monkeypatch.setattr(loop, "evaluate", real)
    assert main(["train", "--resume", "--out", str(out), "--no-progress", "--one-process"]) == 0
    resumed = json.loads((out / "summary.json").read_text())
    assert resumed["interrupted"] is False and resumed["interrupted_in"] is None
    assert_same_run(out, full_run)


def test_sigterm_during_a_checkpoint_write_lets_it_finish(
    full_run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = Checkpoint.save
    saved: list[Path] = []

    def save_under_sigterm(self: Checkpoint, path: Path) -> None:
        saved.append(path)
        if path.name == "last.pt" and len([p for p in saved if p.name == "last.pt"]) == 1:
            os.kill(os.getpid(), signal.SIGTERM)  # lands before the write: it must finish
        real(self, path)

    monkeypatch.setattr(Checkpoint, "save", save_under_sigterm)
    out = tmp_path / "run"
    summary = train(tiny(), out, progress=False, actor=False)
    assert summary["interrupted"] is True and summary["interrupted_in"] == "checkpoint"
    assert 0 < summary["steps"] < TINY["total_steps"]
    ckpt = Checkpoint.load_resumable(out / "last.pt")
    assert ckpt.counters.step == summary["steps"]
    assert ckpt.counters.episode == len(rows(out / "curves.csv"))
    assert not list(out.glob("*.tmp"))

    monkeypatch.setattr(Checkpoint, "save", real)
    resumed = train(tiny(), out, resume=True, progress=False, actor=False)
    assert not resumed["interrupted"]
    assert_same_run(out, full_run)


def test_a_stop_during_the_first_validation_keeps_the_step_0_row(
    full_run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    real = loop.evaluate

    def stopped(*args: Any, stop: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGINT)
        return real(*args, stop=stop, **kwargs)

    monkeypatch.setattr(loop, "evaluate", stopped)
    out = tmp_path / "run"
    summary = train(tiny(), out, progress=False, actor=False)
    assert summary["interrupted"] is True and summary["interrupted_in"] == "validation"
    assert summary["steps"] == 0 and rows(out / "validation.csv") == []
    monkeypatch.setattr(loop, "evaluate", real)
    train(tiny(), out, resume=True, progress=False, actor=False)
    assert_same_run(out, full_run)


def group_members(pgid: int) -> list[int]:
    members = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            members.append(int(entry.name))
    return members


def ignored_signals(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("SigIgn:"):
            return int(line.split()[1], 16)
    raise AssertionError(f"no SigIgn for {pid}")


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="the actor runs with two cores or more")
def test_sigterm_to_the_process_group_stops_the_learner_cleanly(tmp_path: Path) -> None:
    config = {**TINY, "total_steps": 6000, "checkpoint_every": 3000}
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
    proc = subprocess.Popen(
        cmd + cli_flags(config),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    curves = out / "curves.csv"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None:
        if curves.exists() and len(curves.read_text().splitlines()) > 3:
            break
        time.sleep(0.1)
    children = [pid for pid in group_members(proc.pid) if pid != proc.pid]
    try:
        assert children, "the learner runs its env in an actor process"
        both = (1 << (signal.SIGINT - 1)) | (1 << (signal.SIGTERM - 1))
        for pid in children:
            assert ignored_signals(pid) & both == both, pid
    finally:
        os.killpg(proc.pid, signal.SIGTERM)
        _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "has died" not in err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["interrupted"] is True and summary["interrupted_in"] == "training"
    assert 0 < summary["steps"] < config["total_steps"]
    assert Checkpoint.load_resumable(out / "last.pt").counters.step == summary["steps"]
    left = group_members(proc.pid)
    deadline = time.monotonic() + 10  # multiprocessing's resource tracker ends on its own
    while left and time.monotonic() < deadline:
        time.sleep(0.1)
        left = group_members(proc.pid)
    assert not left, [Path(f"/proc/{pid}/cmdline").read_bytes() for pid in left]

    cfg = tiny(total_steps=6000, checkpoint_every=3000)
    resumed = train(cfg, out, resume=True, progress=False)
    assert not resumed["interrupted"] and resumed["sessions"] == 2
    train(cfg, tmp_path / "full", progress=False, actor=False)
    assert_same_run(out, tmp_path / "full")
