"""Stops of the fault matrix beyond a training's phases: an evaluation stopped part-way, and a
training in the actor mode killed (SIGKILL), then resumed.

``docs/reliability.md`` tabulates them with the rest of the matrix.
"""

from __future__ import annotations

import json
import logging
import os
import signal
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from processes import PROC, alive, descendants, segments, stop_when, wait_for
from test_stops import assert_same_run, cli_flags
from test_train_loop import TINY, rows, tiny

from p3at_mj.cli import main
from p3at_mj.recording import read_summary
from p3at_mj_train import evaluate
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.loop import train


def test_a_ctrl_c_during_p3at_eval_exits_130_and_writes_no_metrics(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
    caplog: pytest.LogCaptureFixture,
) -> None:
    metrics, mcap = tmp_path / "metrics.json", tmp_path / "eval.mcap"
    argv = ["eval", "apf", "--suite", "test-easy", "--episodes", "3", "--out", str(metrics)]
    assert main(argv) == 0
    earlier = metrics.read_bytes()
    real = evaluate.run_episode
    episodes: list[int] = []

    def ctrl_c_in_the_second_episode(env: Any, policy: Any, *args: Any, **kwargs: Any) -> Any:
        episodes.append(1)
        steps: list[int] = []

        def policy_then_ctrl_c(obs: Any, episode: Any) -> Any:
            steps.append(1)
            if len(episodes) == 2 and len(steps) == 5:
                os.kill(os.getpid(), signal.SIGINT)
            return policy(obs, episode)

        return real(env, policy_then_ctrl_c, *args, **kwargs)

    monkeypatch.setattr(evaluate, "run_episode", ctrl_c_in_the_second_episode)
    with caplog.at_level(logging.WARNING):
        assert main([*argv, "--force", "--mcap", str(mcap)]) == 130
    assert len(episodes) == 2
    assert "p3at eval: interrupted" in capsys.readouterr().err
    assert f"evaluation stopped part-way: {metrics} not written" in caplog.text
    assert metrics.read_bytes() == earlier  # the earlier, complete evaluation is kept
    assert not list(tmp_path.glob("*.tmp"))
    log = read_summary(mcap)  # closed whole, its last episode marked as interrupted
    assert log.complete and [e.outcome for e in log.episodes][-1] == "interrupted"
    assert len(log.episodes) == 2


@pytest.mark.slow
@pytest.mark.skipif(not PROC, reason="reads /proc")
@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="the actor runs with two cores or more")
def test_sigkill_of_a_training_in_the_actor_mode_then_resume_is_bit_exact(tmp_path: Path) -> None:
    config = {**TINY, "total_steps": 3000, "checkpoint_every": 300}
    out = tmp_path / "run"
    before = segments()
    cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
    children: list[int] = []

    def kill_the_learner(proc: subprocess.Popen[str]) -> None:
        children.extend(descendants(proc.pid))
        proc.send_signal(signal.SIGKILL)  # the learner alone, as the kernel's OOM killer would

    def going() -> bool:
        return (out / "last.pt").exists() and len(rows(out / "curves.csv")) > 8

    stop_when(cmd + cli_flags(config), going, kill_the_learner)
    assert children, "the learner runs its env in an actor process"
    assert wait_for(lambda: not alive(children), 30), "the actor outlived its learner"
    kept = Checkpoint.load_resumable(out / "last.pt").counters.step
    assert 0 < kept < config["total_steps"]
    assert not list(out.glob("*.tmp"))

    resume = [sys.executable, "-m", "p3at_mj", "train", "--resume", "--out", str(out)]
    done = subprocess.run([*resume, "--no-progress"], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert summary["interrupted"] is False and summary["sessions"] == 2
    train(tiny(**config), tmp_path / "full", progress=False, actor=False)
    assert_same_run(out, tmp_path / "full")
    assert segments() <= before
