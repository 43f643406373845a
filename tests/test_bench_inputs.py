"""Bad input to ``p3at bench`` and its report: one line naming the file or option, exit 2.

The report cases damage a copy of the committed docs/bench-strong results; the option cases never
reach a job (the bench itself is replaced by one that fails the test if it is reached).
"""

from __future__ import annotations

import dataclasses
import json
import logging
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest

import p3at_mj_train.bench.benchmark as benchmark
from p3at_mj.cli import main
from p3at_mj.files import LOCK_FILE
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.jobs import DEFAULT_BASELINES, DEFAULT_PERTURB_SUITE, Job
from p3at_mj_train.bench.jobs import DEFAULT_PERTURB_EPISODES as EPISODES
from p3at_mj_train.bench.reuse import reuse_finished

ROOT = Path(__file__).resolve().parents[1]
STRONG = ROOT / "docs" / "bench-strong"


@pytest.fixture
def strong(tmp_path: Path) -> Path:
    """A copy of the committed docs/bench-strong results, no report."""
    folder = tmp_path / "strong"
    shutil.copytree(STRONG / "results", folder / "results")
    return folder


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in lines[0], lines
    return lines[0]


def _cut(path: Path, keep: float = 0.5) -> None:
    text = path.read_text()
    path.write_text(text[: int(len(text) * keep)])


def _bad_number(path: Path) -> None:
    lines = path.read_text().splitlines(keepends=True)
    lines[3] = lines[3].replace(",", ",x", 1)  # the step of the third episode
    path.write_text("".join(lines))


DAMAGES: dict[str, tuple[str, Callable[[Path], None], str]] = {
    "job-json": ("strong-s0/job.json", lambda p: p.write_text("{"), "invalid JSON"),
    "job-json-list": ("strong-s0/job.json", lambda p: p.write_text("[]"), "a JSON object"),
    "eval-truncated": ("strong-s0/eval/bench-medium.json", _cut, "invalid JSON"),
    "eval-missing": ("strong-s1/eval/bench-hard.json", Path.unlink, "missing"),
    "last-eval-truncated": ("strong-s2/eval-last/bench-easy.json", _cut, "invalid JSON"),
    "curves-garbage": ("strong-s0/run/curves.csv", lambda p: p.write_text("garbage\n"), "column"),
    "curves-truncated": ("strong-s0/run/curves.csv", _cut, "looks truncated"),
    "curves-cut-in-a-cell": (
        "strong-s1/run/curves.csv",
        lambda p: p.write_text(p.read_text()[:-2]),
        "cut short",
    ),
    "curves-number": ("strong-s3/run/curves.csv", _bad_number, "expected a number"),
    "planner-eval": ("map/eval/bench-medium.json", _cut, "invalid JSON"),
    "summary": ("strong-s4/run/summary.json", _cut, "invalid JSON"),
}


@pytest.mark.parametrize("damage", sorted(DAMAGES))
def test_a_damaged_file_of_a_finished_job_stops_the_report(
    damage: str, strong: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    name, spoil, message = DAMAGES[damage]
    path = strong / "results" / name
    spoil(path)
    out = tmp_path / "report"
    assert main(["bench", "report", str(strong), "--to", str(out)]) == 2
    line = _error_line(capsys)
    assert str(path) in line and message in line, line
    assert not (out / "report.md").exists()


@pytest.mark.parametrize(
    ("meta", "message"),
    [
        ({"seeds": 0}, "field 'seeds' = 0: expected a count of at least 1"),
        ({"suites": []}, "field 'suites' = []: expected a list of suite names, at least one"),
    ],
)
def test_meta_without_seeds_or_suites_is_refused(
    meta: dict[str, object],
    message: str,
    strong: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    path = strong / "results" / "meta.json"
    path.write_text(json.dumps(json.loads(path.read_text()) | meta))
    assert main(["bench", "report", str(strong), "--to", str(tmp_path / "report")]) == 2
    line = _error_line(capsys)
    assert str(path) in line and message in line, line


def test_report_and_checkpoints_refuse_a_file_as_their_folder(
    strong: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    afile = tmp_path / "afile"
    afile.write_text("")
    for action in ("report", "checkpoints"):
        assert main(["bench", action, str(strong), "--to", str(afile)]) == 2
        assert f"--to {afile}: is a file, not a folder" in _error_line(capsys)
    assert afile.read_text() == ""


@pytest.fixture
def no_bench(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """Replace the benchmark behind the checks with one that records its ``--out``."""
    reached: list[str] = []

    def fake(opts: benchmark.BenchOptions, runner: object) -> tuple[Path, list[object]]:
        reached.append(opts.out)
        return Path(opts.out) / "report.md", []

    monkeypatch.setattr(benchmark, "_bench", fake)
    return reached


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--no-apf", "--baselines", "apf"], "--no-apf leaves out the planners, but --baselines"),
        (
            ["--no-apf", "--baselines", ",".join(DEFAULT_BASELINES)],
            f"--no-apf leaves out the planners, but --baselines {','.join(DEFAULT_BASELINES)}",
        ),
        (["--ray-checkpoints"], "--ray-checkpoints needs --backend ray"),
        (["--ray-timeout", "5"], "--ray-timeout 5 needs --backend ray"),
        (["--perturb-episodes", "-3"], "--perturb-episodes -3 needs --perturb"),
        (["--perturb-suite", "bench-easy"], "--perturb-suite bench-easy needs --perturb"),
        (  # the defaults given are refused too: they ask for what --perturb would do
            ["--perturb-suite", DEFAULT_PERTURB_SUITE, "--perturb-episodes", f"{EPISODES}"],
            f"--perturb-suite {DEFAULT_PERTURB_SUITE} --perturb-episodes {EPISODES} needs",
        ),
    ],
)
def test_options_that_would_be_ignored_are_refused(
    extra: list[str],
    message: str,
    tmp_path: Path,
    no_bench: list[str],
    capsys: pytest.CaptureFixture[str],
) -> None:
    argv = ["bench", "--total-steps", "10", "--no-progress", "--out", str(tmp_path / "b"), *extra]
    assert main(argv) == 2
    assert message in _error_line(capsys)
    assert not no_bench and not (tmp_path / "b").exists()


def test_out_must_be_a_benchmark_folder(
    tmp_path: Path, no_bench: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    def bench(out: Path) -> int:
        return main(["bench", "--total-steps", "10", "--no-progress", "--out", str(out)])

    afile = tmp_path / "afile"
    afile.write_text("")
    assert bench(afile) == 2
    assert f"--out {afile}: is a file, not a folder" in _error_line(capsys)
    suite = tmp_path / "suite"  # a world suite folder
    suite.mkdir()
    (suite / "suite.json").write_text("{}")
    assert bench(suite) == 2
    assert f"--out {suite}: not a benchmark folder (it holds suite.json" in _error_line(capsys)
    assert sorted(p.name for p in suite.iterdir()) == ["suite.json"]
    assert not no_bench
    # a new folder, an empty one, one a bench stopped before its first job, an earlier bench
    # (its runs/) and a committed one (its results/) all start or continue a benchmark
    fine = [tmp_path / n for n in ("new", "empty", "locked", "earlier", "committed")]
    for out in fine[1:]:
        out.mkdir()
    (fine[2] / LOCK_FILE).write_text("")
    (fine[3] / "runs").mkdir()
    (fine[3] / "report.md").write_text("")
    (fine[4] / "results").mkdir()
    for out in fine:
        assert bench(out) == 0, capsys.readouterr().err
    assert no_bench == [str(out) for out in fine]


def test_a_reuse_source_with_no_planned_job_is_named_in_a_warning(
    strong: Path, tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    runs = tmp_path / "runs"
    jobs = [
        Job(f"classic-s{k}", "classic", k, {}, ("bench-medium",), "paper", str(runs / f"c{k}"))
        for k in range(2)
    ]
    with caplog.at_level(logging.INFO, logger="p3at_mj_train.bench"):
        assert reuse_finished(jobs, [str(strong)], ["bench-medium"]) == {}
    warnings = [r.getMessage() for r in caplog.records if r.levelno == logging.WARNING]
    assert len(warnings) == 1, warnings
    assert f"--reuse {strong}: reused 0 jobs" in warnings[0]
    assert "none of its 7 finished jobs (map, map-continuous, strong-s0" in warnings[0]
    assert not runs.exists()


def test_a_preset_without_validation_is_refused_before_it_trains(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "b"
    argv = ["bench", "--presets", "classic", "--seeds", "1", "--val-every", "0", "--no-apf"]
    assert main([*argv, "--total-steps", "10", "--no-progress", "--out", str(out)]) == 2
    line = _error_line(capsys)
    assert "--val-every 0: a benchmark validates every run" in line
    assert "classic-s0's best.pt" in line
    assert not (out / "runs" / "classic-s0").exists()


def test_a_broken_suite_or_paper_world_is_refused_before_any_job(
    tmp_path: Path, no_bench: list[str], capsys: pytest.CaptureFixture[str]
) -> None:
    suite = tmp_path / "suite"
    shutil.copytree(ROOT / "assets" / "worlds" / "test-easy", suite)
    world = sorted(suite.glob("*/world.json"))[0]
    world.write_text(world.read_text(encoding="utf-8")[:100], encoding="utf-8")
    out = str(tmp_path / "b")
    assert main(["bench", "--suite", str(suite), "--out", out]) == 2
    assert f"{world}: field '<json>'" in _error_line(capsys)
    assert main(["bench", "--paper-world", str(tmp_path / "nowhere"), "--out", out]) == 2
    assert "no suite at" in _error_line(capsys)
    assert not no_bench


def test_a_suite_that_starts_the_robot_in_a_collision_is_refused_under_its_flag(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    world = generate("easy", 1_000_123)
    inside = (world.obstacles[0].x, world.obstacles[0].y, world.start[2])
    suite = save_suite("blocked", [dataclasses.replace(world, start=inside)], tmp_path / "s")
    out = tmp_path / "b"
    base = ["bench", "--presets", "classic", "--seeds", "1", "--no-apf", "--total-steps", "10"]
    assert main([*base, "--no-progress", "--suite", str(suite), "--out", str(out)]) == 2
    said = f"suite {suite}: world {world.id}: the robot starts inside obstacles[0]"
    assert f"--suite: {said}" in _error_line(capsys)
    sweep = ["--perturb", "--perturb-suite", str(suite), "--perturb-episodes", "1"]
    assert main([*base, "--no-progress", *sweep, "--out", str(out)]) == 2
    assert f"--perturb-suite: {said}" in _error_line(capsys)
    assert not (out / "runs").exists()
