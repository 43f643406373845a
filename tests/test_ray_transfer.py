"""The Ray backend's parts without a cluster: files sent back, arrival, revisions, the address."""

from __future__ import annotations

import json
import socket
import subprocess
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path

import pytest

from p3at_mj.cli import main
from p3at_mj.worlds import generate, load_worlds, save_suite
from p3at_mj_train.bench import benchmark
from p3at_mj_train.bench.jobs import Job, JobResult, plan_jobs
from p3at_mj_train.bench.ray_tasks import (
    RayOptions,
    TaskOutcome,
    inputs,
    place_inputs,
    receive,
    run_task,
)
from p3at_mj_train.bench.transfer import pack, relabel, result_names, unpack


@pytest.fixture(scope="module")
def mini_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    worlds = [generate("easy", 1_000_900 + i) for i in range(3)]
    return save_suite("mini", worlds, tmp_path_factory.mktemp("suite") / "mini", preview=False)


def finished_job(directory: Path) -> None:
    """The files a finished job leaves, and some that do not travel back."""
    for name, text in {
        "job.json": "{}",
        "done.json": '{"wall_s": 1}',
        "paper.json": "{}",
        "job.log": "log\n",
        "eval/mini.json": '{"episode_results": []}',
        "eval-last/mini.json": '{"episode_results": []}',
        "run/summary.json": "{}",
        "run/curves.csv": "step\n",
        "run/best.pt": "best",
        "run/last.pt": "last",
        "run/train.mcap": "mcap",
    }.items():
        (directory / name).parent.mkdir(parents=True, exist_ok=True)
        (directory / name).write_text(text)


def test_a_finished_job_sends_back_what_the_report_reads_and_checkpoints_when_asked(
    tmp_path: Path,
) -> None:
    job = tmp_path / "node" / "improved-s0"
    finished_job(job)
    plain = result_names(job)
    assert plain == [
        "done.json",
        "eval-last/mini.json",
        "eval/mini.json",
        "job.json",
        "job.log",
        "paper.json",
        "run/curves.csv",
        "run/summary.json",
    ]
    assert result_names(job, checkpoints=True) == sorted([*plain, "run/best.pt", "run/last.pt"])
    (job / "done.json").unlink()  # unfinished: everything travels, for the next attempt
    assert "run/train.mcap" in result_names(job) and "run/last.pt" in result_names(job)


def test_unpack_replaces_the_earlier_attempt_and_refuses_paths_outside(tmp_path: Path) -> None:
    node = tmp_path / "node"
    finished_job(node)
    parcel = relabel(pack(node, result_names(node)), {"name": "driver's"})
    driver = tmp_path / "driver" / "improved-s0"
    driver.mkdir(parents=True)
    (driver / "error.json").write_text("{}")  # what a failed earlier attempt left
    unpack(parcel, driver)
    assert not (driver / "error.json").exists()
    assert (driver / "eval" / "mini.json").read_text() == '{"episode_results": []}'
    assert json.loads((driver / "job.json").read_text()) == {"name": "driver's"}
    assert not (driver / "run" / "best.pt").exists()
    assert sorted(p.name for p in driver.parent.iterdir()) == ["improved-s0"]
    for bad in ("../escape.json", "/etc/escape.json"):
        with pytest.raises(ValueError, match="outside"):
            unpack({bad: b"{}"}, driver)


def test_suites_named_by_path_travel_to_the_node(mini_suite: Path, tmp_path: Path) -> None:
    _, jobs = plan_jobs(["classic"], 1, 300, [str(mini_suite), "test-easy"], tmp_path, apf=False)
    sources = inputs(jobs)
    assert list(sources) == [str(mini_suite)]  # the shipped suites come with the code
    where = place_inputs(sources, tmp_path / "node")
    here = Path(where[str(mini_suite)])
    assert here.name == "mini" and here != mini_suite
    assert [w.id for w in load_worlds(here)] == [w.id for w in load_worlds(mini_suite)]


def test_a_worker_on_another_revision_refuses_the_job(mini_suite: Path, tmp_path: Path) -> None:
    _, jobs = plan_jobs(["classic"], 1, 300, [str(mini_suite)], tmp_path, apf=False)
    outcome = run_task(jobs[0], "0" * 64, False, {}, None)
    assert not outcome.result.ok and outcome.parcel == {}
    assert outcome.result.error and "runs code revision" in outcome.result.error
    assert "the driver 000000000000" in outcome.result.error
    assert not Path(jobs[0].directory).exists()


def test_a_job_whose_results_did_not_reach_the_driver_fails_the_bench(
    mini_suite: Path,
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    capsys: pytest.CaptureFixture[str],
) -> None:
    def lost(
        jobs: Sequence[Job], workers: int, address: str | None, options: RayOptions
    ) -> Iterator[JobResult]:
        for job in jobs:  # the node said done, but nothing came back
            yield receive(TaskOutcome(JobResult(job.name, True, wall_s=3.0), {}, "node-b"), job)

    monkeypatch.setattr(benchmark, "run_ray", lost)
    out = tmp_path / "bench"
    argv = ["bench", "--presets", "classic,improved", "--seeds", "1", "--no-apf"]
    argv += ["--suite", str(mini_suite), "--backend", "ray", "--no-progress", "--out", str(out)]
    assert main(argv) == 1
    text = (out / "report.md").read_text()
    for name in ("classic-s0", "improved-s0"):
        assert f"| {name} | FAILED |" in text
    assert text.count("finished on node-b, but its results did not reach the driver") == 2
    assert "done.json, paper.json, eval/*.json missing" in text
    meta = json.loads((out / "results" / "meta.json").read_text())
    assert [j["node"] for j in meta["jobs"]] == ["node-b", "node-b"]


def silent_listener() -> socket.socket:
    """A port that takes connections and never answers, as a firewall or another service does."""
    server = socket.socket()
    server.bind(("127.0.0.1", 0))
    server.listen(8)
    return server


@pytest.mark.parametrize("kind", ["closed", "silent"])
def test_an_unreachable_address_is_one_line_not_a_hang(kind: str, tmp_path: Path) -> None:
    server = silent_listener()
    port = server.getsockname()[1]
    if kind == "closed":
        server.close()
    argv = [sys.executable, "-m", "p3at_mj", "bench", "--backend", "ray", "--no-progress"]
    argv += ["--address", f"127.0.0.1:{port}", "--ray-timeout", "3", "--out", str(tmp_path / "b")]
    argv += ["--presets", "classic", "--seeds", "1", "--no-apf", "--suite", "test-easy"]
    try:
        done = subprocess.run(argv, capture_output=True, text=True, timeout=300, check=False)
    finally:
        server.close()
    assert done.returncode == 2, done.stderr
    lines = [line for line in done.stderr.splitlines() if line.startswith("p3at bench:")]
    assert len(lines) == 1 and "Traceback" not in done.stderr, done.stderr
    expected = "no Ray cluster there" if kind == "closed" else "no Ray cluster answered within 3 s"
    assert expected in lines[0] and f"127.0.0.1:{port}" in lines[0]
    assert not (tmp_path / "b" / "runs").exists()


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--ray-env", "conda"], "--ray-env must be one of code, pip, installed, got 'conda'"),
        (["--ray-timeout", "0"], "--ray-timeout must be above 0 seconds, got 0.0"),
    ],
)
def test_bad_ray_options_are_one_line(
    extra: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["bench", "--backend", "ray", "--out", str(tmp_path / "b"), "--no-progress", *extra]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0]
