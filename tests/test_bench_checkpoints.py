"""`p3at bench checkpoints`: each trained method's best seed copied out of a bench directory."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from p3at_mj.cli import main
from p3at_mj_train.bench.checkpoints import INDEX_FILE, export_checkpoints

ROOT = Path(__file__).resolve().parents[1]
OURS = ROOT / "docs" / "bench-ours"


def _success(results: Path, job: str, suite: str) -> float:
    metrics = json.loads((results / job / "eval" / f"{suite}.json").read_text())
    return float(np.mean([e["outcome"] == "success" for e in metrics["episode_results"]]))


@pytest.fixture
def bench_dir(tmp_path: Path) -> Path:
    """The committed docs/bench-ours results with a best.pt of distinct bytes for every job."""
    folder = tmp_path / "bench"
    shutil.copytree(OURS / "results", folder / "results")
    for job in (folder / "results").iterdir():
        if job.is_dir() and (job / "run").is_dir():
            run = folder / "runs" / job.name / "run"
            run.mkdir(parents=True)
            (run / "best.pt").write_bytes(job.name.encode())
    return folder


def test_the_best_seed_of_each_trained_method_is_copied_with_its_index(
    bench_dir: Path, tmp_path: Path
) -> None:
    out = tmp_path / "checkpoints"
    published = export_checkpoints(bench_dir, out)
    assert [p.method for p in published] == ["classic", "improved"]  # no planner: nothing trained
    results = bench_dir / "results"
    for entry in published:
        scores = {s: _success(results, f"{entry.method}-s{s}", "bench-medium") for s in range(10)}
        best = max(scores.values())
        assert entry.seed == min(s for s, v in scores.items() if v == best)  # lower seed on a tie
        assert entry.success["bench-medium"] == pytest.approx(best, abs=1e-4)
        assert (out / entry.file).read_bytes() == entry.job.encode()
        assert entry.file == f"{entry.method}.pt" and entry.job == f"{entry.method}-s{entry.seed}"
    index = json.loads((out / INDEX_FILE).read_text())
    assert index["dynamics"] == "v0" and index["git_commit"].startswith("f1e5569")
    assert [c["file"] for c in index["checkpoints"]] == ["classic.pt", "improved.pt"]
    assert index["checkpoints"][1]["evaluate"] == (
        f"p3at eval {out.as_posix()}/improved.pt --suite bench-medium"
    )
    hard = export_checkpoints(bench_dir, tmp_path / "by-hard", suite="bench-hard")
    for entry in hard:
        scores = [_success(results, f"{entry.method}-s{s}", "bench-hard") for s in range(10)]
        assert entry.seed == int(np.argmax(scores))


def test_bad_input_is_one_line_and_exit_2(
    bench_dir: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def error(argv: list[str]) -> str:
        assert main(["bench", "checkpoints", *argv]) == 2
        lines = capsys.readouterr().err.strip().splitlines()
        assert len(lines) == 1, lines
        return lines[0]

    out = str(tmp_path / "out")
    assert "--suite test-medium: not a frozen suite" in error(
        [str(bench_dir), "--to", out, "--suite", "test-medium"]
    )
    inside = str(bench_dir / "results" / "ckpt")
    assert "holds no checkpoints" in error([str(bench_dir), "--to", inside])
    for seed in range(10):  # whichever seed is the best, its checkpoint is gone
        (bench_dir / "runs" / f"improved-s{seed}" / "run" / "best.pt").unlink()
    line = error([str(bench_dir), "--to", out])
    assert "no such checkpoint" in line and "job improved-s" in line and "runs/" in line
    assert "no such folder" in error([str(tmp_path / "nowhere"), "--to", out])
