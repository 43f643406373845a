"""``p3at bench --reuse DIR``: finished jobs of another benchmark taken in instead of run again."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from test_bench import TINY

from p3at_mj.cli import main
from p3at_mj.worlds import generate, save_suite


def bench_args(suite: Path, presets: str) -> list[str]:
    return ["bench", "--presets", presets, "--seeds", "2", "--suite", str(suite), *TINY]


@pytest.fixture(scope="module")
def first(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path]:
    """A finished benchmark of ``classic`` and its suite."""
    root = tmp_path_factory.mktemp("reuse")
    suite = save_suite("mini", [generate("easy", 1_000_900 + i) for i in range(2)], root / "mini")
    out = root / "first"
    argv = [*bench_args(suite, "classic"), "--no-apf", "--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    return suite, out


def run(suite: Path, out: Path, *extra: str, presets: str = "classic,improved") -> int:
    return main([*bench_args(suite, presets), "--no-apf", "--jobs", "2", *extra, "--out", str(out)])


def test_finished_jobs_are_taken_in_and_the_rest_run(
    first: tuple[Path, Path], tmp_path: Path
) -> None:
    suite, done = first
    # the committed form: results/ alone, no checkpoints
    committed = tmp_path / "committed"
    shutil.copytree(done / "results", committed / "results")
    out = tmp_path / "second"
    assert run(suite, out, "--reuse", str(committed)) == 0
    meta = json.loads((out / "results" / "meta.json").read_text())
    assert meta["reused"] == {
        f"classic-s{k}": str(committed / "results" / f"classic-s{k}") for k in (0, 1)
    }
    assert f"--reuse {committed}" in meta["command"]
    for k in (0, 1):
        name = f"classic-s{k}"
        # the same finished job, not a new one: its done.json and evaluation as they were
        for part in ("done.json", "eval/mini.json", "run/curves.csv"):
            assert (out / "runs" / name / part).read_bytes() == (
                done / "runs" / name / part
            ).read_bytes()
        spec = json.loads((out / "runs" / name / "job.json").read_text())
        assert spec["directory"] == str(out / "runs" / name)
        assert not (out / "runs" / name / "run" / "best.pt").exists()  # results keep none
        assert (out / "runs" / f"improved-s{k}" / "run" / "best.pt").is_file()  # trained here
    report = json.loads((out / "report.json").read_text())
    assert set(report["presets"]) == {"classic", "improved"}
    assert "classic" in report["statistics"]["per_suite"]
    # run again: everything is this benchmark's own now, nothing is copied twice
    assert run(suite, out, "--reuse", str(committed)) == 0
    assert "reused" not in json.loads((out / "results" / "meta.json").read_text())


def test_a_job_run_otherwise_is_refused_before_anything_runs(
    first: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    suite, done = first
    out = tmp_path / "other"
    assert run(suite, out, "--reuse", str(done), "--gamma", "0.9", presets="classic") == 2
    err = capsys.readouterr().err
    assert f"{done / 'runs' / 'classic-s0'} finished with another config (gamma)" in err
    assert "drop that --reuse" in err and "Traceback" not in err
    assert not (out / "runs" / "classic-s0").exists()


def test_other_suite_contents_and_bad_folders_are_refused(
    first: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    suite, done = first
    changed = tmp_path / "changed"
    shutil.copytree(done / "results", changed / "results")
    meta_file = changed / "results" / "meta.json"
    meta = json.loads(meta_file.read_text())
    meta["suite_hashes"] = {key: "0" * 64 for key in meta["suite_hashes"]}
    meta_file.write_text(json.dumps(meta))
    assert run(suite, tmp_path / "a", "--reuse", str(changed), presets="classic") == 2
    assert "was evaluated on other contents of mini" in capsys.readouterr().err
    assert run(suite, tmp_path / "b", "--reuse", str(tmp_path / "nowhere"), presets="classic") == 2
    assert "no such folder" in capsys.readouterr().err
    assert run(suite, tmp_path / "c", "--reuse", str(suite), presets="classic") == 2
    assert "no finished job in" in capsys.readouterr().err
    # an unfinished job of this benchmark is not overwritten
    unfinished = tmp_path / "d" / "runs" / "classic-s0"
    unfinished.mkdir(parents=True)
    (unfinished / "job.json").write_text("{}")
    assert run(suite, tmp_path / "d", "--reuse", str(done), presets="classic") == 2
    assert "holds an unfinished classic-s0" in capsys.readouterr().err
    assert (unfinished / "job.json").read_text() == "{}"


def test_carried_jobs_of_an_unfinished_benchmark_are_reused(
    first: tuple[Path, Path], tmp_path: Path
) -> None:
    suite, done = first
    running = tmp_path / "running"  # a benchmark stopped with classic-s1 unfinished
    shutil.copytree(done / "runs", running / "runs")
    (running / "runs" / "classic-s1" / "done.json").unlink()
    carried = tmp_path / "carried"
    assert main(["bench", "carry", str(running), "--to", str(carried)]) == 0
    meta = json.loads((carried / "meta.json").read_text())
    assert meta["jobs"] == ["classic-s0"] and meta["unfinished"] == ["classic-s1"]
    assert meta["carried_from"] == [str(running)]
    assert set(meta["suite_hashes"]) == {"mini"}
    assert (carried / "classic-s0" / "eval" / "mini.json").read_bytes() == (
        done / "runs" / "classic-s0" / "eval" / "mini.json"
    ).read_bytes()
    assert not list(carried.rglob("*.pt"))  # what a report reads, no checkpoints
    out = tmp_path / "resumed"
    assert run(suite, out, "--reuse", str(carried), presets="classic") == 0
    taken = json.loads((out / "results" / "meta.json").read_text())["reused"]
    assert taken == {"classic-s0": str(carried / "classic-s0")}
    assert (out / "runs" / "classic-s1" / "run" / "best.pt").is_file()  # run here
    # carrying again adds what finished since and keeps what the source no longer holds
    shutil.rmtree(out / "runs" / "classic-s0")
    assert main(["bench", "carry", str(out), "--to", str(carried)]) == 0
    meta = json.loads((carried / "meta.json").read_text())
    assert meta["jobs"] == ["classic-s0", "classic-s1"] and meta["unfinished"] == []
    assert meta["carried_from"] == [str(running), str(out)]
    assert main(["bench", "carry", str(out), "--to", str(carried)]) == 0  # again: one source once
    assert json.loads((carried / "meta.json").read_text())["carried_from"] == [
        str(running),
        str(out),
    ]


def test_carry_refuses_what_it_cannot_carry(
    first: tuple[Path, Path], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    suite, done = first
    assert main(["bench", "carry", str(suite), "--to", str(tmp_path / "a")]) == 2
    assert "no runs/ folder" in capsys.readouterr().err
    empty = tmp_path / "empty"
    (empty / "runs" / "classic-s0").mkdir(parents=True)
    assert main(["bench", "carry", str(empty), "--to", str(tmp_path / "b")]) == 2
    assert "no finished job in" in capsys.readouterr().err
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    assert main(["bench", "carry", str(done), "--to", str(foreign)]) == 2
    assert "that p3at bench carry did not write" in capsys.readouterr().err
    assert (foreign / "notes.txt").read_text() == "mine"
    carried = tmp_path / "carried"
    assert main(["bench", "carry", str(done), "--to", str(carried)]) == 0
    meta = json.loads((carried / "meta.json").read_text())
    meta["suite_hashes"] = {"mini": "0" * 64}
    (carried / "meta.json").write_text(json.dumps(meta))
    assert main(["bench", "carry", str(done), "--to", str(carried)]) == 2
    err = capsys.readouterr().err
    assert "evaluated on other contents of mini" in err and "Traceback" not in err
    assert run(suite, tmp_path / "c", "--reuse", str(carried), presets="classic") == 2
    assert "was evaluated on other contents of mini" in capsys.readouterr().err
