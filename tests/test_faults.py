"""The fault matrix: stops of a training, full disks, bad files, a diverging training.

Each case asserts what survives, that nothing half-written is left, that no process or shared
memory segment outlives the run and, where a run continues, that it continues bit for bit.
``docs/reliability.md`` tabulates the cases of this module and of ``test_bench_stops.py``,
``test_stops.py``, ``test_locks.py``, ``test_crash.py`` and ``test_train_cli.py``.
"""

from __future__ import annotations

import contextlib
import csv
import json
import os
import signal
import subprocess
import sys
import time
import warnings
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import torch
from processes import PROC, one_error_line, segments, stop_when, wait_for
from test_stops import assert_same_run, cli_flags, group_members
from test_train_loop import TINY, rows, tiny, weights

from p3at_mj.cli import main
from p3at_mj.errors import FileFormatError, InputError, WriteError
from p3at_mj.files import AppendLog, write_json
from p3at_mj_train.bench.jobs import resolve_preset
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.divergence import DivergedError
from p3at_mj_train.loop import train
from p3at_mj_train.run_files import EPISODE_FIELDS, CsvLog

# --- a training stopped in its setup or in an update -----------------------------------------


def test_a_stop_during_setup_ends_the_run_at_step_0_resumable(
    full_run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from p3at_mj_train import loop

    real = loop.validation_worlds

    def ctrl_c_while_building(*args: Any, **kwargs: Any) -> Any:
        os.kill(os.getpid(), signal.SIGINT)
        return real(*args, **kwargs)

    monkeypatch.setattr(loop, "validation_worlds", ctrl_c_while_building)
    out = tmp_path / "run"
    summary = train(tiny(), out, progress=False, actor=False)
    assert summary["interrupted"] and summary["interrupted_in"] == "setup"
    assert summary["steps"] == 0 and summary["resume_command"]
    monkeypatch.setattr(loop, "validation_worlds", real)
    assert not train(tiny(), out, resume=True, progress=False, actor=False)["interrupted"]
    assert_same_run(out, full_run)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_stop_during_an_update_ends_the_episode_resumable(
    signum: int, full_run: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from p3at_mj_train.dqn import DQN

    real = DQN.update
    calls: list[int] = []

    def signalled(self: DQN) -> float:
        calls.append(1)
        if len(calls) == 40:
            os.kill(os.getpid(), signum)  # lands in the middle of the update
        return real(self)

    monkeypatch.setattr(DQN, "update", signalled)
    out = tmp_path / "run"
    summary = train(tiny(), out, progress=False, actor=False)
    assert summary["interrupted"] and summary["interrupted_in"] == "training"
    assert 0 < summary["steps"] < TINY["total_steps"]
    assert Checkpoint.load_resumable(out / "last.pt").counters.step == summary["steps"]
    monkeypatch.setattr(DQN, "update", real)
    train(tiny(), out, resume=True, progress=False, actor=False)
    assert_same_run(out, full_run)


# --- full disks ------------------------------------------------------------------------------


@contextlib.contextmanager
def small_disk(path: Path, size: str) -> Iterator[Path]:
    """A tmpfs of ``size`` at ``path`` (root only; the test is skipped where it cannot mount)."""
    path.mkdir(parents=True)
    done = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
        capture_output=True,
        check=False,
    )
    if done.returncode:
        pytest.skip(f"cannot mount a tmpfs here: {done.stderr.decode().strip()}")
    try:
        yield path
    finally:
        subprocess.run(["umount", "-l", str(path)], check=False)


def fill(disk: Path, leave: int = 0) -> None:
    """Fill the disk, leaving about ``leave`` bytes."""
    stat = os.statvfs(disk)
    free = stat.f_bavail * stat.f_frsize
    with contextlib.suppress(OSError), (disk / "filler").open("wb") as f:
        f.write(b"\0" * max(0, free - leave))


def test_a_full_disk_keeps_the_previous_checkpoint_and_leaves_no_temp_file(tmp_path: Path) -> None:
    cfg = tiny(total_steps=300)
    run = tmp_path / "run"
    train(cfg, run, progress=False, actor=False)
    ckpt = Checkpoint.load_resumable(run / "last.pt")
    with small_disk(tmp_path / "disk", "2m") as disk:
        ckpt.save(disk / "last.pt")
        before = (disk / "last.pt").read_bytes()
        fill(disk, leave=4096)
        with pytest.raises(WriteError, match=r"cannot write the checkpoint to .*last\.pt"):
            ckpt.save(disk / "last.pt")
        assert (disk / "last.pt").read_bytes() == before
        assert not list(disk.glob("*.tmp"))
        with pytest.raises(WriteError, match=r"the run's summary to .*summary\.json: No space"):
            write_json(disk / "summary.json", {"x": "y" * 100_000}, "the run's summary")
        assert not (disk / "summary.json").exists() and not list(disk.glob("*.tmp"))


def test_a_full_disk_never_leaves_half_a_csv_row(tmp_path: Path) -> None:
    with small_disk(tmp_path / "disk", "1m") as disk:
        log = CsvLog(disk / "curves.csv", EPISODE_FIELDS, fresh=True)
        row = {k: 0.123456789 for k in EPISODE_FIELDS} | {"world_id": "w" * 200}
        fill(disk, leave=0)
        with pytest.raises(WriteError, match=r"a row of curves\.csv to .*curves\.csv"):
            for _ in range(100_000):
                log.write(row)
        log.close()
        text = (disk / "curves.csv").read_bytes().decode()
        assert text.endswith("\r\n")
        assert all(len(r) == len(EPISODE_FIELDS) for r in csv.reader(text.splitlines()))


def test_append_log_cuts_a_record_back_when_a_write_fails(tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    log = AppendLog(path, "a row of log.csv")
    log.append(b"a,b\r\n")
    os.close(log._fd)
    log._fd = os.open(path, os.O_RDONLY)  # the next write fails as a full disk's would
    with pytest.raises(WriteError, match=r"a row of log\.csv"):
        log.append(b"c,d\r\n")
    log.close()
    assert path.read_bytes() == b"a,b\r\n"


@pytest.mark.slow
def test_p3at_train_on_a_full_disk_is_one_line_and_keeps_whole_files(tmp_path: Path) -> None:
    with small_disk(tmp_path / "disk", "3m") as disk:
        out = disk / "run"
        config = {**TINY, "total_steps": 100_000, "checkpoint_every": 300, "record_every": 1}
        cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
        done = subprocess.run(
            [*cmd, "--one-process", *cli_flags(config)],
            capture_output=True,
            text=True,
            timeout=600,
            check=False,
        )
        assert done.returncode == 1, done.stderr
        line = one_error_line(done.stderr)
        assert "cannot write" in line and str(out) in line and "No space left" in line
        assert not list(out.glob("*.tmp"))
        text = (out / "curves.csv").read_bytes().decode()
        assert text.endswith("\r\n")
        if (out / "last.pt").exists():
            Checkpoint.load_resumable(out / "last.pt")


# --- bad files -------------------------------------------------------------------------------


def test_a_preset_file_of_a_wrong_type_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    preset = tmp_path / "mine.json"
    preset.write_text(json.dumps({"gamma": "high"}))
    with pytest.raises(InputError, match=r"mine\.json.*gamma must be a number, got 'high'"):
        resolve_preset(str(preset))
    for field, value in [("hidden", [64, "x"]), ("dueling", 1), ("total_steps", 2.5)]:
        preset.write_text(json.dumps({field: value}))
        with pytest.raises(InputError, match=f"{field} must be"):
            resolve_preset(str(preset))
    preset.write_text(json.dumps({"total_steps": 2e5, "learning_rate": 1}))
    cfg = resolve_preset(str(preset))[1]
    assert cfg.total_steps == 200_000 and isinstance(cfg.total_steps, int)
    preset.write_text(json.dumps({"gamma": "high"}))
    assert main(["bench", "--presets", str(preset), "--out", str(tmp_path / "b")]) == 2
    assert "gamma must be a number" in one_error_line(capsys.readouterr().err)


@pytest.fixture(scope="module")
def small_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("faults") / "run"
    train(tiny(total_steps=300), out, progress=False, actor=False)
    return out


def test_a_checkpoint_whose_weights_do_not_match_its_config_is_one_line(
    small_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    data = torch.load(small_run / "best.pt", weights_only=False)
    data["config"]["hidden"] = [32, 32]
    bad = tmp_path / "bad.pt"
    torch.save(data, bad)
    with pytest.raises(FileFormatError, match=r"bad\.pt: field 'q'.*do not match"):
        Checkpoint.load(bad)
    assert main(["eval", str(bad), "--suite", "test-easy", "--episodes", "1"]) == 2
    assert "do not match its configuration" in one_error_line(capsys.readouterr().err)


def test_resume_refuses_another_runs_checkpoint(
    small_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    other = tmp_path / "other"
    train(tiny(total_steps=300, seed=1), other, stop_after_steps=100, progress=False, actor=False)
    curves = (other / "curves.csv").read_bytes()
    (other / "last.pt").write_bytes((small_run / "last.pt").read_bytes())  # copied in
    assert main(["train", "--resume", "--out", str(other), "--no-progress", "--one-process"]) == 2
    line = one_error_line(capsys.readouterr().err)
    assert (
        "is not the checkpoint of the run" in line and "seed 1 in config.json, 0 in last.pt" in line
    )
    assert (other / "curves.csv").read_bytes() == curves  # nothing cut
    with pytest.raises(InputError, match="is not the checkpoint"):
        train(tiny(total_steps=300), other, resume=True, progress=False, actor=False)


@pytest.mark.parametrize("kind", ["truncated", "garbage", "empty"])
@pytest.mark.parametrize("name", ["last.pt", "best.pt", "config.json"])
def test_a_corrupted_run_file_is_one_line_on_resume_and_eval(
    kind: str, name: str, small_run: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    run = tmp_path / "run"
    run.mkdir()
    for f in ("last.pt", "best.pt", "config.json", "curves.csv", "validation.csv"):
        (run / f).write_bytes((small_run / f).read_bytes())
    data = (run / name).read_bytes()
    damaged = {"truncated": data[: len(data) // 2], "garbage": b"\x00junk" * 50, "empty": b""}
    (run / name).write_bytes(damaged[kind])
    status = main(["train", "--resume", "--out", str(run), "--no-progress", "--one-process"])
    err = capsys.readouterr().err
    if name == "best.pt":  # resuming reads last.pt alone
        assert status == 0, err
        return
    assert status == 2
    assert str(run / name) in one_error_line(err)
    if name == "last.pt":
        assert main(["eval", str(run / name), "--suite", "test-easy"]) == 2
        assert name in one_error_line(capsys.readouterr().err)


# --- the divergence guard --------------------------------------------------------------------


DIVERGING = {"learning_rate": 1e6, "learning_starts": 250, "checkpoint_every": 100}


def test_a_diverging_training_stops_with_its_checkpoint_from_before(tmp_path: Path) -> None:
    out = tmp_path / "run"
    cfg = tiny(total_steps=3000, val_every=0, **DIVERGING)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # the guard speaks, not numpy
        with pytest.raises(DivergedError, match=r"diverged at step \d+: the TD loss is inf") as e:
            train(cfg, out, progress=False, actor=False)
    assert "is the checkpoint from before it" in str(e.value)
    ckpt = Checkpoint.load_resumable(out / "last.pt")
    assert ckpt.counters is not None and 0 < ckpt.counters.step < e.value.step
    assert all(torch.isfinite(v).all() for v in ckpt.q_state().values())
    assert not list(out.glob("*.tmp"))


def test_p3at_train_diverging_is_one_line_exit_1(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "run"
    config = {**TINY, "total_steps": 3000, **DIVERGING}
    args = ["train", "--out", str(out), "--no-progress", "--one-process", *cli_flags(config)]
    assert main(args) == 1
    line = one_error_line(capsys.readouterr().err)
    assert "training diverged at step" in line and f"{out / 'last.pt'} is the checkpoint" in line


def test_the_guard_leaves_a_normal_run_bit_for_bit(small_run: Path, tmp_path: Path) -> None:
    again = tmp_path / "again"
    train(tiny(total_steps=300), again, progress=False, actor=False)
    assert rows(again / "curves.csv") == rows(small_run / "curves.csv")
    assert (weights(again / "last.pt") == weights(small_run / "last.pt")).all()


# --- shared memory after a double Ctrl-C -----------------------------------------------------


@pytest.mark.slow
@pytest.mark.skipif(not PROC, reason="reads /proc")
@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="the actor runs with two cores or more")
@pytest.mark.parametrize("gap_s", [0.0, 0.3])
def test_a_double_ctrl_c_leaves_no_shared_memory_or_process(gap_s: float, tmp_path: Path) -> None:
    before = segments()
    out = tmp_path / "run"
    config = {**TINY, "total_steps": 100_000, "checkpoint_every": 50_000}
    cmd = [sys.executable, "-m", "p3at_mj", "train", "--out", str(out), "--no-progress"]
    curves = out / "curves.csv"

    def ctrl_c_twice(proc: subprocess.Popen[str]) -> None:
        os.killpg(proc.pid, signal.SIGINT)
        time.sleep(gap_s)
        os.killpg(proc.pid, signal.SIGINT)

    proc, err = stop_when(
        cmd + cli_flags(config),
        lambda: curves.exists() and len(curves.read_text().splitlines()) > 3,
        ctrl_c_twice,
    )
    assert proc.returncode == 130, err
    assert wait_for(lambda: not group_members(proc.pid), 10)
    assert segments() <= before
    assert not list(out.glob("*.tmp"))
