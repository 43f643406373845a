"""One writer per folder (``p3at train --out``, ``p3at bench --out``) and evaluations that keep
each other's outputs."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import pytest

from p3at_mj.cli import main
from p3at_mj.errors import InputError
from p3at_mj.files import LOCK_FILE, folder_lock
from p3at_mj.worlds import generate, save_suite

HOLD = """
import sys, time
from p3at_mj.files import folder_lock
with folder_lock(sys.argv[1], "the holder"):
    print("held", flush=True)
    if sys.argv[2] == "sleep":
        time.sleep(600)
"""

TINY = [
    "--max-episode-steps",
    "60",
    "--val-worlds",
    "2",
    "--world-pool",
    "3",
    "--difficulty",
    "easy",
    "--learning-starts",
    "100",
    "--record-every",
    "0",
    "--no-progress",
]


def _hold(folder: Path, mode: str) -> subprocess.Popen[str]:
    """A process that takes ``folder``'s lock, says so, then sleeps (``sleep``) or ends."""
    proc = subprocess.Popen(
        [sys.executable, "-c", HOLD, str(folder), mode], stdout=subprocess.PIPE, text=True
    )
    assert proc.stdout is not None and proc.stdout.readline().strip() == "held"
    return proc


def _wait_for_holder(folder: Path, proc: subprocess.Popen[str], timeout_s: float = 300) -> None:
    """Wait until ``proc`` holds ``folder``'s lock (its pid in the lock file)."""
    lock = folder / LOCK_FILE
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        assert proc.poll() is None, "the first writer ended before the test could meet it"
        try:
            if json.loads(lock.read_text()).get("pid") == proc.pid:
                return
        except (OSError, ValueError):
            pass
        time.sleep(0.2)
    raise AssertionError(f"{proc.pid} never took {lock}")


def _refusal(capsys: pytest.CaptureFixture[str], command: str) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"p3at {command}: error:"), err
    return err[0]


def _can_lock(folder: Path) -> bool:
    try:
        with folder_lock(folder, "the test"):
            return True
    except InputError:
        return False


def test_a_held_folder_is_refused_naming_its_holder(tmp_path: Path) -> None:
    proc = _hold(tmp_path / "run", "sleep")
    try:
        with pytest.raises(InputError) as refused, folder_lock(tmp_path / "run", "the second"):
            pytest.fail("a second writer got the lock")
        message = str(refused.value)
        assert f"the holder (pid {proc.pid} on {socket.gethostname()})" in message
        assert str(tmp_path / "run") in message
    finally:
        proc.kill()
        proc.wait()
    # the system dropped the killed holder's lock: no stale lock is left
    assert (tmp_path / "run" / LOCK_FILE).exists() and _can_lock(tmp_path / "run")


def test_the_lock_is_released_after_a_normal_end(tmp_path: Path) -> None:
    proc = _hold(tmp_path, "end")
    assert proc.wait() == 0
    assert _can_lock(tmp_path)


def test_a_second_lock_in_the_same_process_is_refused(tmp_path: Path) -> None:
    with folder_lock(tmp_path / "a", "the first"):
        with (
            pytest.raises(InputError, match="in this process"),
            folder_lock(tmp_path / "a", "the second"),
        ):
            pytest.fail("a second writer in this process got the lock")
        with folder_lock(tmp_path / "b", "another folder"):
            pass
    assert _can_lock(tmp_path / "a")


def test_two_trainings_into_one_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    argv = ["train", "--out", str(out), "--seed", "3", "--one-process", "--total-steps", "1000000"]
    first = subprocess.Popen(
        [sys.executable, "-m", "p3at_mj", *argv, *TINY], stderr=subprocess.DEVNULL
    )
    try:
        _wait_for_holder(out, first)
        assert main(["train", "--out", str(out), "--seed", "5", "--total-steps", "300", *TINY]) == 2
        line = _refusal(capsys, "train")
        assert f"p3at train (pid {first.pid} on {socket.gethostname()})" in line
        # --resume is refused the same way, before it reads anything
        assert main(["train", "--out", str(out), "--resume"]) == 2
        assert "is in use by p3at train" in capsys.readouterr().err
        assert json.loads((out / "config.json").read_text())["seed"] == 3
    finally:
        first.send_signal(signal.SIGKILL)
        first.wait()
    assert json.loads((out / "config.json").read_text())["seed"] == 3
    assert _can_lock(out)


def test_two_benchmarks_into_one_folder(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    suite = save_suite("mini", [generate("easy", 1_000_900)], tmp_path / "mini", preview=False)
    out = tmp_path / "bench"
    argv = ["bench", "--seeds", "1", "--suite", str(suite), "--total-steps", "300", *TINY]
    argv += ["--backend", "local", "--jobs", "1", "--no-apf", "--out", str(out)]
    first = subprocess.Popen(
        [sys.executable, "-m", "p3at_mj", *argv], stderr=subprocess.DEVNULL, cwd=tmp_path
    )
    try:
        _wait_for_holder(out, first)
        assert main(argv) == 2
        line = _refusal(capsys, "bench")
        assert f"p3at bench (pid {first.pid} on {socket.gethostname()})" in line
    finally:
        returncode = first.wait(timeout=600)
    assert returncode == 0 and (out / "report.md").is_file()
    assert _can_lock(out)


def _metrics(path: Path) -> dict[str, Any]:
    metrics: dict[str, Any] = json.loads(path.read_text())
    return metrics


def test_planner_evaluations_keep_each_others_outputs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.chdir(tmp_path)
    argv = ["eval", "apf", "--suite", "test-easy", "--episodes", "1"]
    assert main(argv) == 0
    assert main([*argv, "--preset", "paper-classic"]) == 0
    assert main([*argv, "--speed", "0.5"]) == 0
    default = tmp_path / "logs" / "apf-test-easy" / "metrics.json"
    classic = tmp_path / "logs" / "apf-paper-classic-test-easy" / "metrics.json"
    slow = tmp_path / "logs" / "apf-speed-0.5-test-easy" / "metrics.json"
    assert _metrics(classic)["config"] != _metrics(default)["config"]
    assert _metrics(slow)["config"]["speed"] == 0.5
    # the same evaluation again is refused, in one line naming the file, and leaves it as it was
    before = default.read_bytes()
    assert main([*argv, "--seed", "1"]) == 2
    assert str(Path("logs") / "apf-test-easy" / "metrics.json") in _refusal(capsys, "eval")
    assert default.read_bytes() == before
    # an explicit --out that exists is refused too; --force replaces
    assert main([*argv, "--seed", "1", "--out", str(classic)]) == 2
    assert main([*argv, "--seed", "1", "--force"]) == 0
    assert _metrics(default)["seed"] == 1


def test_run_evaluations_on_two_suites_keep_both(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    assert main(["train", "--out", str(run), "--total-steps", "300", "--one-process", *TINY]) == 0
    assert _can_lock(run)
    for suite in ("test-easy", "test-medium"):
        assert main(["eval", str(run), "--suite", suite, "--episodes", "1"]) == 0
    easy, medium = (run / f"eval-{s}" / "metrics.json" for s in ("test-easy", "test-medium"))
    assert _metrics(easy)["suite"] == "test-easy" and _metrics(medium)["suite"] == "test-medium"
    assert main(["eval", str(run / "last.pt"), "--suite", "test-easy", "--episodes", "1"]) == 0
    last = _metrics(run / "eval-last-test-easy" / "metrics.json")
    assert str(last["policy"]).endswith("last.pt")
    assert main(["eval", str(run), "--suite", "test-easy", "--episodes", "1"]) == 2
    assert "--force" in _refusal(capsys, "eval")
    mcap = run / "eval.mcap"
    for _ in range(2):  # what `make demo` runs, on a finished run too
        argv = ["eval", str(run), "--suite", "test-easy", "--episodes", "1", "--mcap", str(mcap)]
        assert main([*argv, "--force"]) == 0
    # a recording is not replaced without --force either, and is left as it was
    before = mcap.read_bytes()
    argv = ["eval", str(run), "--suite", "test-hard", "--episodes", "1", "--mcap", str(mcap)]
    assert main(argv) == 2
    assert "--mcap" in _refusal(capsys, "eval") and mcap.read_bytes() == before
    assert not (run / "eval-test-hard").exists()
    assert mcap.is_file() and _metrics(easy)["episodes"] == 1
    assert not os.path.exists(run / "metrics.json")
