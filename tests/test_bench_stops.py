"""The fault matrix's benchmark cases: ``p3at bench`` stopped by every signal and target.

The runner's stop is checked on stand-in jobs (``tests/fault_jobs.py``: fast), a job stopped in
its evaluation stages in this process, and a real benchmark stopped by a group SIGTERM and run
again against an uninterrupted one (slow). ``docs/reliability.md`` tabulates them.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from processes import PROC, TESTS, alive, descendants, stop_when, wait_for
from test_stops import cli_flags, group_members
from test_train_loop import rows

from p3at_mj.cli import main
from p3at_mj_train.bench.jobs import plan_jobs
from p3at_mj_train.bench.stages import resumable, run_job
from p3at_mj_train.bench.workers import JobStoppedError

# --- the benchmark's own stop (stand-in jobs: tests/fault_jobs.py) ---------------------------


@contextlib.contextmanager
def running_jobs(out: Path, n: int, ignore_sigint: bool = False) -> Iterator[subprocess.Popen[str]]:
    """``tests/fault_jobs.py``: ``n`` stand-in jobs two at once, in a session of their own.

    Yields once the first two jobs run; whatever the test leaves running is killed after it.
    """
    cmd = [sys.executable, str(TESTS / "fault_jobs.py"), str(out), str(n), "2"]
    sigint = signal.SIG_IGN if ignore_sigint else signal.SIG_DFL  # `cmd &` in a script ignores it
    proc = subprocess.Popen(
        cmd,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        # what a script's `cmd &` does to its child
        preexec_fn=lambda: signal.signal(signal.SIGINT, sigint),
    )
    try:
        assert wait_for(lambda: started(out, 0) and started(out, 1), 60), "the jobs did not start"
        yield proc
    finally:
        with contextlib.suppress(ProcessLookupError):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)


def started(out: Path, k: int) -> bool:
    return (out / f"job{k}" / "started").is_file()


def endings(out: Path) -> list[str]:
    return [(out / f"job{k}" / "stopped").read_text() for k in (0, 1)]


@pytest.mark.skipif(not PROC, reason="reads /proc")
@pytest.mark.parametrize("to", ["process", "group", "sigint-in-background"])
def test_a_bench_stop_cancels_the_queue_and_waits_for_the_running_jobs(
    to: str, tmp_path: Path
) -> None:
    out = tmp_path / "bench"
    with running_jobs(out, 4, ignore_sigint=to == "sigint-in-background") as proc:
        workers = descendants(proc.pid)
        assert workers
        if to == "group":
            os.killpg(proc.pid, signal.SIGTERM)
        else:
            proc.send_signal(signal.SIGTERM if to == "process" else signal.SIGINT)
        _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "2 queued jobs will not start" in err
    assert "waiting for the running jobs job0, job1" in err and "writes last.pt" in err
    assert "result job0 ok=False error=interrupted" in err
    # each stop counted once (a group's SIGTERM reached the runner, never the jobs themselves)
    assert endings(out) == ["stop", "stop"]
    assert not (out / "job2").exists() and not (out / "job3").exists()
    # multiprocessing's resource tracker ends on its own once the runner has
    assert wait_for(lambda: not alive(workers), 10), alive(workers)
    assert wait_for(lambda: not group_members(proc.pid), 10)


@pytest.mark.skipif(not PROC, reason="reads /proc")
def test_a_second_stop_aborts_the_jobs_and_leaves_no_process(tmp_path: Path) -> None:
    out = tmp_path / "bench"
    with running_jobs(out, 3) as proc:
        os.killpg(proc.pid, signal.SIGINT)
        assert wait_for(lambda: (out / "job1" / "stopped").is_file(), 10)
        os.killpg(proc.pid, signal.SIGINT)  # while the jobs end their episodes
        _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "stop again: aborting the running jobs" in err
    assert "result job0 ok=False error=aborted (KeyboardInterrupt)" in err
    assert endings(out) == ["abort", "abort"]
    assert not (out / "job2").exists()
    assert wait_for(lambda: not group_members(proc.pid), 10)


@pytest.mark.skipif(not PROC, reason="reads /proc")
def test_a_killed_bench_leaves_no_job_running(tmp_path: Path) -> None:
    out = tmp_path / "bench"
    with running_jobs(out, 2) as proc:
        workers = descendants(proc.pid)
        proc.kill()
        proc.communicate(timeout=30)
        # the system passes the parent's death on as one stop: each job ends as a stop ends it
        assert wait_for(lambda: not alive(workers), 20), alive(workers)
    assert endings(out) == ["stop", "stop"]


# --- a bench job stopped in its evaluation stages ---------------------------------------------


def test_a_stop_in_a_jobs_evaluation_keeps_its_training_and_resumes(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from p3at_mj_train import evaluate

    suite = tmp_path / "suite"
    from p3at_mj.worlds import generate, save_suite

    save_suite("mini", [generate("easy", 1_000_900 + i) for i in range(2)], suite, preview=False)
    overrides = {"max_episode_steps": 60, "val_worlds": 2, "world_pool": 3, "difficulty": "easy"}
    overrides |= {"learning_starts": 100, "record_every": 0}
    _, jobs = plan_jobs(["paper-classic"], 1, 300, [str(suite)], tmp_path / "runs", overrides)
    job = jobs[0]
    real = evaluate.run_eval

    def stopped_eval(*args: Any, **kwargs: Any) -> Any:
        raise JobStoppedError("stopped by the benchmark's stop")

    monkeypatch.setattr(evaluate, "run_eval", stopped_eval)
    result = run_job(job)
    assert not result.ok and result.error and "JobStoppedError" in result.error
    directory = Path(job.directory)
    assert not (directory / "done.json").exists() and resumable(job)
    trained = rows(directory / "run" / "curves.csv")

    monkeypatch.setattr(evaluate, "run_eval", real)
    again = run_job(job)
    assert again.ok and (directory / "done.json").is_file()
    summary = json.loads((directory / "run" / "summary.json").read_text())
    assert summary["sessions"] == 1  # the finished training is kept, not run again
    assert rows(directory / "run" / "curves.csv") == trained
    assert json.loads((directory / "done.json").read_text())["steps_per_s"] > 0


# --- a real benchmark stopped by a group SIGTERM, then run again -----------------------------


def bench_args(suite: Path, out: Path) -> list[str]:
    flags = {"max_episode_steps": 60, "val_worlds": 2, "world_pool": 3, "difficulty": "easy"}
    flags |= {"learning_starts": 100, "record_every": 0, "val_every": 500}
    return [
        "bench",
        "--presets",
        "paper-classic",
        "--seeds",
        "3",
        "--total-steps",
        "3000",
        "--suite",
        str(suite),
        "--baselines",
        "apf",
        "--jobs",
        "2",
        "--no-progress",
        "--out",
        str(out),
        *cli_flags(flags),
    ]


def job_outputs(out: Path) -> dict[str, Any]:
    found: dict[str, Any] = {}
    for job in sorted((out / "runs").iterdir()):
        for metrics in sorted((job / "eval").glob("*.json")):
            data = json.loads(metrics.read_text())
            found[f"{job.name}/{metrics.name}"] = data["episode_results"]
        if (job / "run" / "curves.csv").is_file():
            found[f"{job.name}/curves"] = rows(job / "run" / "curves.csv")
            found[f"{job.name}/validation"] = rows(job / "run" / "validation.csv")
        found[f"{job.name}/paper"] = json.loads((job / "paper.json").read_text())["path"]
    return found


@pytest.mark.slow
@pytest.mark.skipif(not PROC, reason="reads /proc")
def test_a_group_sigterm_mid_bench_then_a_rerun_gives_the_uninterrupted_results(
    tmp_path: Path,
) -> None:
    from p3at_mj.worlds import generate, save_suite

    suite = tmp_path / "mini"
    save_suite("mini", [generate("easy", 1_000_900 + i) for i in range(2)], suite, preview=False)
    out = tmp_path / "stopped"
    cmd = [sys.executable, "-m", "p3at_mj", *bench_args(suite, out)]
    first = out / "runs" / "paper-classic-s0" / "run" / "curves.csv"
    proc, err = stop_when(
        cmd,
        lambda: first.is_file() and len(first.read_text().splitlines()) > 5,
        lambda proc: os.killpg(proc.pid, signal.SIGTERM),
    )
    assert proc.returncode == 130, err
    assert "queued jobs will not start" in err and "waiting for the running jobs" in err
    assert "Traceback" not in err
    assert wait_for(lambda: not group_members(proc.pid), 10)
    stopped = out / "runs" / "paper-classic-s0"
    assert not (stopped / "done.json").exists() and resumable_dir(stopped)
    assert not list((out / "runs").glob("*/run/*.tmp"))

    assert main(bench_args(suite, out)) == 0
    straight = tmp_path / "straight"
    assert main(bench_args(suite, straight)) == 0
    assert job_outputs(out) == job_outputs(straight)


def resumable_dir(job: Path) -> bool:
    return (job / "run" / "last.pt").is_file() and (job / "job.json").is_file()
