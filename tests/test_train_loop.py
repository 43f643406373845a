"""The training loop: determinism, resume, Ctrl-C, outputs."""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch

from p3at_mj.errors import InputError
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.loop import WorldPool, train

TINY = dict(
    total_steps=900,
    world_pool=3,
    difficulty="easy",
    max_episode_steps=60,
    val_every=300,
    val_worlds=2,
    checkpoint_every=300,
    learning_starts=150,
    buffer_size=2_000,
    batch_size=16,
    hidden=(16, 16),
    target_update_every=100,
)


def tiny(**changes: object) -> TrainConfig:
    return TrainConfig(**{**TINY, **changes})


def rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(f)]


def weights(path: Path) -> np.ndarray:
    ckpt = torch.load(path, weights_only=False)
    q = ckpt["agent"]["q"] if "agent" in ckpt else ckpt["q"]
    return np.concatenate([v.numpy().ravel() for v in q.values()])


def test_same_seed_same_curves(tmp_path: Path) -> None:
    cfg = tiny(apf_rate_start=0.3, n_step=2)
    a = train(cfg, tmp_path / "a", progress=False)
    train(cfg, tmp_path / "b", progress=False)
    assert not a["interrupted"] and a["steps"] == cfg.total_steps
    ra = rows(tmp_path / "a" / "curves.csv")
    assert len(ra) > 5 and ra == rows(tmp_path / "b" / "curves.csv")
    val = rows(tmp_path / "a" / "validation.csv")
    assert val == rows(tmp_path / "b" / "validation.csv")
    # the curve runs from the untrained policy at step 0 to the end of training
    assert int(val[0]["step"]) == 0 and int(val[0]["episode"]) == 0
    assert int(val[-1]["step"]) == cfg.total_steps
    np.testing.assert_array_equal(
        weights(tmp_path / "a" / "last.pt"), weights(tmp_path / "b" / "last.pt")
    )
    other = train(cfg.replace(seed=1), tmp_path / "c", progress=False)
    assert other["steps"] == cfg.total_steps
    assert rows(tmp_path / "c" / "curves.csv") != ra


def test_resume_equals_uninterrupted(tmp_path: Path) -> None:
    cfg = tiny()
    train(cfg, tmp_path / "full", progress=False)
    part = train(cfg, tmp_path / "part", stop_after_steps=400, progress=False)
    assert part["interrupted"] and part["steps"] < cfg.total_steps
    resumed = train(cfg, tmp_path / "part", resume=True, progress=False)
    assert not resumed["interrupted"] and resumed["sessions"] == 2
    for name in ("curves.csv", "validation.csv"):
        assert rows(tmp_path / "part" / name) == rows(tmp_path / "full" / name)
    for name in ("last.pt", "best.pt"):
        np.testing.assert_array_equal(
            weights(tmp_path / "part" / name), weights(tmp_path / "full" / name)
        )
    assert (tmp_path / "part" / "train.1.mcap").exists()


def test_outputs_and_errors(tmp_path: Path) -> None:
    out = tmp_path / "run"
    summary = train(tiny(total_steps=300, val_every=0), out, progress=False)
    for name in ("config.json", "last.pt", "curves.csv", "summary.json", "train.mcap"):
        assert (out / name).is_file(), name
    saved = json.loads((out / "summary.json").read_text())
    assert saved["steps"] == 300 and saved["versions"]["torch"] and "git_commit" in saved
    assert summary["steps_per_s"] > 0
    with pytest.raises(InputError, match="already holds a run"):
        train(tiny(), out, progress=False)
    with pytest.raises(InputError, match="no checkpoint"):
        train(tiny(), tmp_path / "missing", resume=True, progress=False)


def test_sigint_leaves_checkpoint_and_log(tmp_path: Path) -> None:
    from p3at_mj.recording import read_summary

    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
    flags = {**TINY, "total_steps": 200_000, "checkpoint_every": 100_000}
    for k, v in flags.items():
        cmd += [
            f"--{k.replace('_', '-')}",
            ",".join(map(str, v)) if isinstance(v, tuple) else str(v),
        ]
    proc = subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    curves = out / "curves.csv"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if curves.exists() and len(curves.read_text().splitlines()) > 3:
            break
        time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    ckpt = torch.load(out / "last.pt", weights_only=False)
    assert 0 < ckpt["loop"]["step"] < 200_000
    assert ckpt["loop"]["episode"] == len(rows(curves))
    summary = json.loads((out / "summary.json").read_text())
    assert summary["interrupted"] is True
    log = read_summary(out / "train.mcap")
    assert log.complete and log.message_count > 0


def test_cli_resume_keeps_saved_config(tmp_path: Path) -> None:
    from p3at_mj.cli import main

    out = tmp_path / "run"
    train(tiny(total_steps=300, val_every=0), out, stop_after_steps=100, progress=False)
    assert main(["train", "--resume", "--out", str(out), "--no-progress"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["steps"] == 300 and summary["config"]["hidden"] == [16, 16]
    with pytest.raises(InputError, match="differs"):
        train(tiny(total_steps=300, gamma=0.5), out, resume=True, progress=False)


def test_pool_worlds_are_analysed_only_when_asked():
    pool = WorldPool(4, "easy", seed=2)
    plain = pool.world(1)
    assert not plain.reference_path and not plain.metrics
    assert pool.world(1) is plain  # generated once
    analysed = pool.world(1, analyse=True)
    assert analysed.reference_path and analysed.metrics and analysed.reference_length > 0
    assert analysed.obstacles == plain.obstacles and analysed.goal == plain.goal
    assert pool.world(1) is analysed  # the analysed one serves both from now on


def mcap_messages(path: Path, topics: tuple[str, ...]) -> list[tuple[str, int, bytes]]:
    from mcap.reader import make_reader

    with path.open("rb") as f:
        return [
            (channel.topic, message.log_time, message.data)
            for _, channel, message in make_reader(f).iter_messages(topics=list(topics))
        ]


def test_the_actor_process_gives_the_same_run(tmp_path: Path, monkeypatch) -> None:
    # shaping on, n-step returns, recorded episodes: everything that crosses the process line
    cfg = tiny(apf_rate_start=0.3, n_step=3, record_every=2)
    # the logs count simulated time from one start, so that they compare byte for byte
    monkeypatch.setattr("p3at_mj_train.run_files.run_start_ns", lambda: 1_800_000_000 * 10**9)
    one = train(cfg, tmp_path / "one", progress=False, actor=False)
    two = train(cfg, tmp_path / "two", progress=False, actor=True)
    # and without the actor's idle work (world helper, sleeping learner, prepared shaping)
    plain = train(cfg, tmp_path / "plain", progress=False, actor=True, idle_work=False)
    assert one["steps"] == two["steps"] == plain["steps"] == cfg.total_steps
    topics = ("/step", "/lidar", "/tf", "/world")
    logged = mcap_messages(tmp_path / "one" / "train.mcap", topics)
    assert len(logged) > 100
    for other in ("two", "plain"):
        for name in ("curves.csv", "validation.csv"):
            assert rows(tmp_path / "one" / name) == rows(tmp_path / other / name)
        for name in ("last.pt", "best.pt"):
            np.testing.assert_array_equal(
                weights(tmp_path / "one" / name), weights(tmp_path / other / name)
            )
        assert logged == mcap_messages(tmp_path / other / "train.mcap", topics)


def test_episode_loss_is_the_mean_over_its_updates(tmp_path: Path, monkeypatch) -> None:
    """Each update returns its own index, so an episode's mean is known from its steps."""
    from p3at_mj_train.dqn import DQN

    original = DQN.update
    calls = []

    def counted(self: DQN) -> float:
        original(self)
        calls.append(len(calls) + 1)
        return float(calls[-1])

    monkeypatch.setattr(DQN, "update", counted)
    cfg = tiny(total_steps=600, val_every=0, train_frequency=2)
    train(cfg, tmp_path / "run", progress=False, actor=False)
    episodes = rows(tmp_path / "run" / "curves.csv")
    assert calls, "no update ran"
    for row in episodes:
        end, start = int(row["step"]), int(row["step"]) - int(row["length"])
        due = [t for t in range(start + 1, end + 1) if t > cfg.learning_starts and t % 2 == 0]
        # update k (1-based) follows step learning_starts + 2k (the buffer holds a batch by then)
        indices = [(t - cfg.learning_starts) // 2 for t in due]
        if indices:
            assert float(row["loss"]) == pytest.approx(np.mean(indices)), row
        else:
            assert row["loss"] == "nan", row
