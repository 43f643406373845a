"""``p3at bench``: local and Ray backends, skipping finished jobs, failed jobs, input errors."""

from __future__ import annotations

import dataclasses
import json
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from p3at_mj import DYNAMICS, TUNED_ENV_ID
from p3at_mj.cli import main
from p3at_mj.errors import InputError
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.benchmark import BenchOptions, bench
from p3at_mj_train.bench.estimate import estimate_seconds
from p3at_mj_train.bench.jobs import DEFAULT_BASELINES, plan_jobs
from p3at_mj_train.bench.report import FIGURES
from p3at_mj_train.bench.report.scores import pick_ablation
from p3at_mj_train.bench.stages import resumable, run_job
from p3at_mj_train.bench.statistics.inference import PRIMARY_METRIC, VERDICTS
from p3at_mj_train.config import get_preset

TINY_OVERRIDES = {
    "max_episode_steps": "60",
    "val_worlds": "2",
    "world_pool": "3",
    "difficulty": "easy",
    "learning_starts": "100",
    "record_every": "0",
    "val_early_every": "100",
    "val_early_worlds": "3",
}
TINY = [
    "--total-steps",
    "300",
    *(arg for k, v in TINY_OVERRIDES.items() for arg in (f"--{k.replace('_', '-')}", v)),
    "--no-progress",
]


@pytest.fixture(scope="module")
def mini_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    worlds = [generate("easy", 1_000_900 + i) for i in range(3)]
    return save_suite("mini", worlds, tmp_path_factory.mktemp("suite") / "mini", preview=False)


def args(suite: Path, out: Path, *extra: str, seeds: int = 2) -> list[str]:
    return ["bench", "--seeds", str(seeds), "--suite", str(suite), *TINY, "--out", str(out), *extra]


def structure(out: Path) -> tuple[list[str], list[str]]:
    headings = [line for line in (out / "report.md").read_text().splitlines() if line[:1] == "#"]
    figures = sorted(p.name for p in out.glob("*.png"))
    return headings, figures


@pytest.fixture(scope="module")
def local_run(mini_suite: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("local") / "bench"
    assert main(args(mini_suite, out, "--backend", "local", "--jobs", "2")) == 0
    return out


def test_local_report(local_run: Path) -> None:
    headings, figures = structure(local_run)
    assert figures == sorted(FIGURES)
    for section in (
        "claims hold",
        "Learning speed",
        "Figure 5",
        "Figure 6",
        "Figure 7",
        "Table 2",
        "Suites",
        "Checkpoints: best.pt against last.pt",
        "The DQN presets against the planners",
        "Runs",
    ):
        assert any(section in h for h in headings), section
    # one judgement per claim: the verdicts come first, and no other section judges a claim
    assert "claims hold" in headings[1]
    data = json.loads((local_run / "report.json").read_text())
    assert data["baseline"] == "paper-classic"
    assert set(data["presets"]) == {"paper-classic", "paper-improved"}
    assert data["presets"]["paper-classic"]["seeds"] == [0, 1]
    claims = data["statistics"]["verdicts"]["paper-improved"]["claims"]
    assert {PRIMARY_METRIC, "avg_loss", "avg_reward"} <= {c["name"] for c in claims}
    assert data["apf"]["suites"]["mini"]["success_rate"] is not None
    assert data["reference"]["length"] == pytest.approx(28.6, abs=0.2)
    text = (local_run / "report.md").read_text()
    assert f"| **{PRIMARY_METRIC}** (primary) |" in text
    assert not re.search(r"claim (unsettled|holds|does not hold)", text)  # the old judgement
    for name in ("paper-classic-s0", "paper-classic-s1", "paper-improved-s1", "apf"):
        job = local_run / "runs" / name
        assert (job / "done.json").is_file() and (job / "paper.json").is_file()
        assert (job / "eval" / "mini.json").is_file()
        assert (job / "eval-last" / "mini.json").is_file() == (name != "apf")
    assert (local_run / "runs" / "paper-improved-s0" / "run" / "best.pt").is_file()
    gap = data["checkpoints"]["paper-improved"]["mini"]["success_rate"]
    assert gap["best"]["n"] == gap["last"]["n"] == gap["gap"]["n"] == 2
    assert gap["gap"]["mean"] == pytest.approx(gap["last"]["mean"] - gap["best"]["mean"])
    assert "not evaluated" not in text.split("## Checkpoints", 1)[1]


def test_repeat_skips_finished_jobs(local_run: Path, mini_suite: Path) -> None:
    marks = {
        p: p.stat().st_mtime_ns
        for p in (local_run / "runs").glob("*/*")
        if p.name in ("done.json", "job.json") or p.name == "run"
    }
    summaries = {p: p.stat().st_mtime_ns for p in (local_run / "runs").glob("*/run/summary.json")}
    assert len(summaries) == 4

    def no_runner(jobs: object) -> object:
        assert list(jobs) == [], "a finished job was run again"  # type: ignore[call-overload]
        return iter(())

    opts = BenchOptions(
        presets=["paper-classic", "paper-improved"],
        seeds=2,
        total_steps=300,
        suites=[str(mini_suite)],
        out=str(local_run),
        overrides=[f"{k}={v}" for k, v in TINY_OVERRIDES.items()],
        progress=False,
    )
    report, results = bench(opts, runner=no_runner)  # type: ignore[arg-type]
    assert report == local_run / "report.md"
    assert len(results) == 4 + len(DEFAULT_BASELINES)
    assert all(r.ok and r.skipped for r in results)
    assert "skipped (done before)" in report.read_text()
    # The command itself (real backend) runs nothing either.
    assert main(args(mini_suite, local_run, "--backend", "local")) == 0
    assert {p: p.stat().st_mtime_ns for p in summaries} == summaries
    assert {p: p.stat().st_mtime_ns for p in marks} == marks
    # A different budget in the same folder is refused, not silently mixed in.
    changed = args(mini_suite, local_run, "--backend", "local")
    changed[changed.index("300")] = "400"
    assert main(changed) == 2


def test_failed_job_is_reported_and_others_kept(
    mini_suite: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "broken.json"
    bad.write_text(json.dumps({"preset": "paper-improved", "world": str(tmp_path / "nowhere")}))
    out = tmp_path / "bench"
    argv = [*args(mini_suite, out, "--backend", "local", "--no-apf", seeds=1)]
    argv += ["--presets", f"paper-classic,{bad}"]
    assert main(argv) == 1
    assert (out / "runs" / "paper-classic-s0" / "done.json").is_file()
    failed = out / "runs" / "broken-s0"
    assert not (failed / "done.json").exists()
    error = json.loads((failed / "error.json").read_text())
    assert "nowhere" in error["error"]
    text = (out / "report.md").read_text()
    assert "FAILED" in text and "nowhere" in text and str(failed / "job.log") in text
    assert structure(out)[1] == sorted(FIGURES)
    # Repeating retries only the failed job.
    done = (out / "runs" / "paper-classic-s0" / "done.json").stat().st_mtime_ns
    assert main(argv) == 1
    assert (out / "runs" / "paper-classic-s0" / "done.json").stat().st_mtime_ns == done


def test_ray_backend_same_structure(local_run: Path, mini_suite: Path, tmp_path: Path) -> None:
    pytest.importorskip("ray")
    out = tmp_path / "bench"
    assert main(args(mini_suite, out, "--backend", "ray", "--jobs", "2")) == 0
    assert structure(out) == structure(local_run)
    ours = json.loads((out / "report.json").read_text())
    theirs = json.loads((local_run / "report.json").read_text())
    # Same seeds, same numbers: the backend does not change the results.
    assert (
        ours["presets"]["paper-classic"]["avg_reward"]
        == (theirs["presets"]["paper-classic"]["avg_reward"])
    )
    assert ours["statistics"]["verdicts"] == theirs["statistics"]["verdicts"]


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--presets", "paper-classic,nope"], "unknown preset 'nope'"),
        (["--seeds", "0"], "--seeds must be at least 1"),
        (["--suite", "/no/such/suite"], "--suite: no suite at '/no/such/suite'"),
        (["--paper-world", "/no/such/world"], "--paper-world: no suite at '/no/such/world'"),
        (["--baselines", "apf,astar"], "--baselines: unknown 'astar'"),
        (["--backend", "slurm"], "--backend must be one of local, ray"),
        (["--learning-rate", "-1"], "learning_rate must be > 0"),
        (["--address", "auto"], "--address needs --backend ray"),
        (["--jobs", "0"], "--jobs must be at least 1"),
    ],
)
def test_input_errors(
    extra: list[str], message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = ["bench", "--total-steps", "10", "--out", str(tmp_path / "b"), "--no-progress", *extra]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "Traceback" not in err[0]
    assert not (tmp_path / "b" / "runs").exists()


@pytest.mark.parametrize(
    ("meta", "message"),
    [
        ({"presets": ["a"], "seeds": 1, "suites": ["s"], "paper_world": "paper"}, "'jobs' = None"),
        (
            {"presets": ["a"], "seeds": "ten", "suites": ["s"], "paper_world": "p", "jobs": []},
            "field 'seeds' = 'ten': expected a count",
        ),
        (
            {"presets": "a", "seeds": 1, "suites": ["s"], "paper_world": "p", "jobs": []},
            "field 'presets' = 'a': expected a list of preset names",
        ),
        (
            {"presets": ["a"], "seeds": 1, "suites": ["s"], "paper_world": "p", "jobs": [{}]},
            "field 'jobs' = [{}]: expected a list of job results",
        ),
        ([1, 2], "expected a JSON object"),
    ],
)
def test_a_broken_meta_file_is_one_line_naming_its_field(
    meta: object, message: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "results").mkdir()
    (tmp_path / "results" / "meta.json").write_text(json.dumps(meta))
    assert main(["bench", "report", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "meta.json" in err[0], err
    assert not (tmp_path / "report.md").exists()


def test_help_texts_are_plain_and_the_report_help_is_its_own(
    capsys: pytest.CaptureFixture[str],
) -> None:
    with pytest.raises(SystemExit):
        main(["bench", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    baselines = text.split("--baselines BASELINES", 2)[2].split("--no-apf", 1)[0]
    for planner in DEFAULT_BASELINES:
        assert len(re.findall(rf"\b{planner}(?![\w-])", baselines)) == 2, baselines  # list, default
    own = text.split("options:", 1)[1].split("configuration of every preset", 1)[0]
    assert not re.search(r"``|:(class|func|mod|data):", own), own
    with pytest.raises(SystemExit):
        main(["bench", "report", "--help"])
    report = capsys.readouterr().out
    assert "--to" in report and "dir" in report
    assert "--presets" not in report and "--total-steps" not in report


def test_ray_not_installed(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    assert main(["bench", "--backend", "ray", "--out", str(tmp_path / "b")]) == 2
    assert "pip install 'p3at-mj[ray]'" in capsys.readouterr().err


def test_plan_jobs_order_and_seeds(mini_suite: Path, tmp_path: Path) -> None:
    labels, jobs = plan_jobs(["paper-classic", "improved"], 3, 500, [str(mini_suite)], tmp_path)
    assert labels == ["paper-classic", "improved"]
    assert [j.name for j in jobs] == [
        "paper-classic-s0",
        "paper-classic-s1",
        "paper-classic-s2",
        "improved-s0",
        "improved-s1",
        "improved-s2",
        "apf",
        "apf-best",
        "dwa",
        "dwa-best",
    ]
    assert all(j.config and j.config["total_steps"] == 500 for j in jobs[:-4])
    assert [j.config["seed"] for j in jobs[:3] if j.config] == [0, 1, 2]
    # every learner follows the benchmark's validation protocol, not its preset's
    assert all(j.config and j.config["val_every"] == 5000 for j in jobs[:-4])
    assert all(j.config and j.config["val_worlds"] == 25 for j in jobs[:-4])
    # the planners drive in the first preset's env
    assert all(j.config == jobs[0].config and j.seed is None for j in jobs[-4:])
    # a preset file's own validation protocol, and a --FIELD override, win over the benchmark's
    own = tmp_path / "own.json"
    own.write_text(json.dumps({"preset": "classic", "val_every": 2000}))
    _, jobs = plan_jobs([str(own)], 1, 500, [str(mini_suite)], tmp_path, apf=False)
    assert jobs[0].config and jobs[0].config["val_every"] == 2000
    _, jobs = plan_jobs(
        ["classic"], 1, 500, [str(mini_suite)], tmp_path, {"val_worlds": 7}, apf=False
    )
    assert jobs[0].config and jobs[0].config["val_worlds"] == 7
    with pytest.raises(InputError, match="--baselines: unknown 'astar'"):
        plan_jobs(["improved"], 1, 500, [str(mini_suite)], tmp_path, baselines=["astar"])


def test_an_interrupted_job_continues_from_its_checkpoint(mini_suite: Path, tmp_path: Path) -> None:
    from p3at_mj_train.config import TrainConfig
    from p3at_mj_train.loop import train

    overrides = {"max_episode_steps": 60, "val_worlds": 2, "world_pool": 3, "difficulty": "easy"}
    overrides |= {"learning_starts": 100, "record_every": 0}
    _, jobs = plan_jobs(["paper-classic"], 1, 300, [str(mini_suite)], tmp_path, overrides)
    job = jobs[0]
    directory = Path(job.directory)
    directory.mkdir(parents=True)
    (directory / "job.json").write_text(json.dumps(job.to_dict()))
    cfg = TrainConfig.from_dict(job.config)
    first = train(cfg, directory / "run", stop_after_steps=150, progress=False)
    assert first["interrupted"] and first["steps"] < 300
    assert resumable(job)

    result = run_job(job)
    assert result.ok and not result.skipped
    assert "continuing the unfinished training" in (directory / "job.log").read_text()
    summary = json.loads((directory / "run" / "summary.json").read_text())
    assert summary["steps"] == 300 and summary["sessions"] == 2
    straight = train(cfg, tmp_path / "straight", progress=False)
    assert straight["steps"] == 300

    def rows(run: Path) -> list[dict[str, str]]:
        lines = (run / "curves.csv").read_text().splitlines()
        head = lines[0].split(",")
        return [
            {k: v for k, v in zip(head, r.split(","), strict=True) if k != "wall_s"}
            for r in lines[1:]
        ]

    assert rows(directory / "run") == rows(tmp_path / "straight")
    # another job in the same folder (a changed budget) is not resumed but started afresh
    other = dataclasses.replace(job, config={**job.config, "total_steps": 400})
    assert not resumable(other)
    # a job written before a field joined TrainConfig (at its default) is the same job
    older = {**job.to_dict(), "config": {k: v for k, v in job.config.items() if k != "map_rays"}}
    (directory / "job.json").write_text(json.dumps(older))
    assert resumable(job)
    assert not resumable(dataclasses.replace(job, config={**job.config, "map_rays": 4}))


def test_a_job_stopped_in_its_final_validation_is_not_done(
    mini_suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import os
    import signal

    from p3at_mj_train import loop

    overrides = {"max_episode_steps": 60, "val_worlds": 2, "world_pool": 3, "difficulty": "easy"}
    overrides |= {"learning_starts": 100, "record_every": 0, "val_every": 300}
    _, jobs = plan_jobs(["paper-classic"], 1, 300, [str(mini_suite)], tmp_path, overrides)
    job = jobs[0]
    real = loop.evaluate

    def ctrl_c_at_the_end(*a: object, **kw: object) -> object:
        if (Path(job.directory) / "run" / "validation.csv").read_text().count("\n") >= 2:
            os.kill(os.getpid(), signal.SIGINT)  # the step-0 row is there: the final validation
        return real(*a, **kw)

    monkeypatch.setattr(loop, "evaluate", ctrl_c_at_the_end)
    result = run_job(job)
    assert not result.ok and result.error and "interrupted during validation" in result.error
    directory = Path(job.directory)
    assert not (directory / "done.json").exists() and resumable(job)

    monkeypatch.setattr(loop, "evaluate", real)
    again = run_job(job)
    assert again.ok and not again.skipped and (directory / "done.json").is_file()
    validation = (directory / "run" / "validation.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in validation[1:]] == ["0", "300"]


def test_results_are_written_beside_the_report_with_provenance(local_run: Path) -> None:
    import csv

    results = local_run / "results"
    meta = json.loads((results / "meta.json").read_text())
    prov = meta["provenance"]
    assert prov["git_commit"] and prov["versions"]["mujoco"] and prov["hardware"]["cores"] >= 1
    assert prov["dynamics"] == DYNAMICS and TUNED_ENV_ID.endswith(f"-{DYNAMICS}")
    assert prov["wall_s"] >= 0 and prov["jobs_wall_s"] > 0  # a repeat runs nothing new
    assert json.loads((local_run / "report.json").read_text())["meta"]["provenance"] == prov
    assert meta["suite_hashes"] == {"mini": None}  # not a frozen suite: no digest to record
    with (results / "episodes.csv").open(newline="") as f:
        episodes = list(csv.DictReader(f))
    # 4 runs on best.pt and on last.pt, the planners once, 3 worlds each
    assert len(episodes) == (4 * 2 + len(DEFAULT_BASELINES)) * 3
    assert {e["job"] for e in episodes} == {p.name for p in (local_run / "runs").iterdir()}
    assert all(e["suite"] == "mini" and e["outcome"] for e in episodes)
    kinds = {(e["job"], e["checkpoint"]) for e in episodes}
    assert ("paper-classic-s0", "best.pt") in kinds and ("paper-classic-s0", "last.pt") in kinds
    assert {c for j, c in kinds if j in DEFAULT_BASELINES} == {""}
    assert (results / "paper-classic-s0" / "eval-last" / "mini.json").is_file()
    assert (results / "paper-classic-s0" / "run" / "validation-early.csv").is_file()
    assert not list(results.rglob("*.pt")) and not list(results.rglob("*.mcap"))
    assert (results / "paper-classic-s0" / "run" / "validation.csv").is_file()


def test_report_rebuilds_from_the_results_alone(local_run: Path, tmp_path: Path) -> None:
    import shutil

    committed = tmp_path / "committed"
    shutil.copytree(local_run / "results", committed / "results")  # no runs/, no checkpoints
    assert main(["bench", "report", str(committed)]) == 0
    for name in ("report.md", "report.json"):
        assert (committed / name).read_text() == (local_run / name).read_text(), name
    elsewhere = tmp_path / "elsewhere"  # --to: not taken for an abbreviation of a bench flag
    assert main(["bench", "report", str(committed), "--to", str(elsewhere)]) == 0
    assert (elsewhere / "report.md").read_text() == (local_run / "report.md").read_text()
    assert structure(committed)[1] == sorted(FIGURES)
    data = json.loads((committed / "report.json").read_text())
    verdicts = data["statistics"]["verdicts"]["paper-improved"]["claims"]
    assert {v["verdict"] for v in verdicts} <= set(VERDICTS)
    assert PRIMARY_METRIC in {v["name"] for v in verdicts}  # the primary claim was judged
    assert sum(bool(v["primary"]) for v in verdicts) == 1
    text = (committed / "report.md").read_text()
    assert "Do the paper's claims hold here?" in text
    for planner in DEFAULT_BASELINES:
        assert f"| {planner} | mini |" in text
    assert set(data["statistics"]["per_suite"]) == {
        "paper-classic",
        "paper-improved",
        *DEFAULT_BASELINES,
    }
    assert main(["bench", "report", str(tmp_path / "nothing")]) == 2


def test_the_estimate_is_logged_before_jobs_run(
    local_run: Path, mini_suite: Path, tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    overrides = {"max_episode_steps": 60, "val_worlds": 2, "world_pool": 3}
    _, jobs = plan_jobs(["paper-classic"], 2, 300, [str(mini_suite)], tmp_path, overrides)
    fresh = estimate_seconds(jobs, [], 2)
    longer = plan_jobs(["paper-classic"], 2, 3000, [str(mini_suite)], tmp_path, overrides)[1]
    assert 0 < fresh < estimate_seconds(longer, [], 2)
    assert estimate_seconds(jobs, [], 1) > fresh  # one at a time takes longer
    # jobs of a preset already finished here are estimated from their measured time
    _, done = plan_jobs(["paper-classic"], 2, 300, [str(mini_suite)], local_run / "runs")
    walls = [json.loads((Path(j.directory) / "done.json").read_text())["wall_s"] for j in done[:2]]
    assert estimate_seconds(jobs[:1], done[:2], 1) == pytest.approx(float(np.median(walls)))

    seen: list[bool] = []

    def runner(pending: object) -> object:
        seen.append("estimated time: about" in caplog.text)
        return iter(())

    opts = BenchOptions(
        presets=["paper-classic"],
        seeds=1,
        total_steps=300,
        suites=[str(mini_suite)],
        out=str(tmp_path / "b"),
        overrides=[f"{k}={v}" for k, v in overrides.items()],
        apf=False,
        progress=False,
    )
    with caplog.at_level("INFO", logger="p3at_mj_train.bench"):
        bench(opts, runner=runner)  # type: ignore[arg-type]
    assert seen == [True]  # the runner ran, and the estimate was logged before it


def test_the_paper_world_is_labelled_out_of_distribution(local_run: Path) -> None:
    text = (local_run / "report.md").read_text()
    distance = json.loads((local_run / "report.json").read_text())["reference"][
        "start_goal_distance"
    ]
    assert distance > 24.0  # the paper world; the presets trained on easy worlds (at most 9 m)
    assert text.count("**Out of distribution:**") == 2  # under Figure 7 and Table 2
    assert "paper-classic (at most 9 m)" in text


@pytest.mark.parametrize(
    "name",
    [
        "bench",
        "bench-ours",
        "bench-ablation",
        "bench-methods",
        "bench-strong",
        "bench-strong-ablation",
    ],
)
def test_committed_reports_rebuild_from_their_committed_results(name: str, tmp_path: Path) -> None:
    """The reports in docs/ are what ``p3at bench report`` makes of the results beside them."""
    committed = Path(__file__).resolve().parents[1] / "docs" / name
    assert (committed / "results" / "meta.json").is_file()
    assert main(["bench", "report", str(committed), "--to", str(tmp_path)]) == 0
    for part in ("report.md", "report.json"):
        assert (tmp_path / part).read_text() == (committed / part).read_text(), part
    text = (committed / "report.md").read_text()
    section = text.split("## Checkpoints", 1)[1].split("\n## ", 1)[0]
    if name == "bench-methods":  # the current protocol: last.pt evaluated, sweeps, methods
        assert "| not evaluated |" not in section
        assert "## Robustness" in text and "## Methods ranked" in text
        assert (committed / "robustness.png").read_bytes()[:4] == b"\x89PNG"
    elif name == "bench-strong":  # the current protocol, one preset and the two ceilings
        assert "| not evaluated |" not in section
        assert "map-continuous" in text.split("## The DQN presets against the planners", 1)[1]
        # one preset: named in the title, and no empty family of verdicts
        assert text.startswith("# Benchmark report: strong\n")
        assert "No comparison: strong is this benchmark's only preset" in text
        assert "Family:" not in text
    elif name == "bench-strong-ablation":  # strong, each ingredient removed, four planners
        assert "| not evaluated |" not in section
        ablation = text.split("## Ablation: each ingredient of strong removed in turn", 1)[1]
        judged = ablation.split("Described, not judged", 1)[0].splitlines()
        rows = [r for r in judged if r.startswith("| strong-")]
        variants = ["strong-no-dueling", "strong-narrow", "strong-medium", "strong-no-apf"]
        assert [r.split(" | ")[0][2:] for r in rows] == variants
        assert "| strong-medium | difficulty hard -> medium |" in ablation
        planners = text.split("## The DQN presets against the planners", 1)[1]
        assert all(p in planners for p in ("map-continuous", "seen-map", "scan-map"))
    else:  # made before the benchmark evaluated last.pt: the table says so rather than a gap
        assert "| not evaluated |" in section


def test_the_ablation_is_the_shaped_presets_that_vary_only_shaping() -> None:
    names = ["classic", "improved", "improved-rate-0.6", "paper-improved", "improved-literal"]
    configs = {name: get_preset(name).to_dict() for name in names}
    reference, variants = pick_ablation(configs, names)
    assert reference == "improved"  # the first shaped preset; classic has no shaping
    # paper-improved also changes the network and the control period: not a shaping ablation
    assert variants == {
        "improved-rate-0.6": "apf_rate_start 0.3 -> 0.6",
        "improved-literal": "apf_mode follow -> literal",
    }
    assert pick_ablation({n: configs[n] for n in names[:2]}, names[:2]) is None


def test_the_committed_ablation_report_has_its_table() -> None:
    report = Path(__file__).resolve().parents[1] / "docs" / "bench-ablation" / "report.md"
    section = report.read_text().split("## Ablations: each shaping variant against improved", 1)[1]
    table = section.split("\n## ", 1)[0].splitlines()
    rows = [line for line in table if line.startswith("| improved-")]
    assert [r.split(" | ")[0][2:] for r in rows] == [
        "improved-rate-0.6",
        "improved-rate-0.1",
        "improved-decay-0.6",
        "improved-decay-0.1",
        "improved-literal",
        "improved-potential",
    ]


def test_an_alias_runs_the_same_preset_on_seeds_of_its_own(
    mini_suite: Path, tmp_path: Path
) -> None:
    suites = [str(mini_suite)]
    labels, jobs = plan_jobs(
        ["classic", "classic@1", "classic@2"], 3, 500, suites, tmp_path, apf=False
    )
    assert labels == ["classic", "classic@1", "classic@2"]
    seeds = {lb: [j.seed for j in jobs if j.preset == lb] for lb in labels}
    assert seeds == {
        "classic": [0, 1, 2],
        "classic@1": [1000, 1001, 1002],
        "classic@2": [2000, 2001, 2002],
    }
    assert next(j.name for j in jobs if j.preset == "classic@1") == "classic@1-s1000"
    configs = {
        lb: [{**j.config, "seed": 0} for j in jobs if j.preset == lb and j.config] for lb in labels
    }
    assert configs["classic"] == configs["classic@1"] == configs["classic@2"]
    with pytest.raises(InputError, match="PRESET@N"):
        plan_jobs(["classic@aa"], 1, 500, suites, tmp_path, apf=False)
    with pytest.raises(InputError, match="at most 1000 seeds"):
        plan_jobs(["classic", "classic@1"], 1001, 500, suites, tmp_path, apf=False)


@pytest.fixture(scope="module")
def aa_run(mini_suite: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("aa") / "bench"
    presets = "paper-classic,paper-classic@1"
    assert main(args(mini_suite, out, "--presets", presets, "--no-apf", "--jobs", "2")) == 0
    return out


def test_an_aa_pair_gets_the_whole_report_and_the_verifier_agrees(aa_run: Path) -> None:
    data = json.loads((aa_run / "report.json").read_text())
    assert data["baseline"] == "paper-classic"
    assert data["presets"]["paper-classic@1"]["seeds"] == [1000, 1001]
    claims = data["statistics"]["verdicts"]["paper-classic@1"]["claims"]
    assert claims[0]["name"] == PRIMARY_METRIC
    assert {c["verdict"] for c in claims} <= {"equivalent", "inconclusive", "not tested"}
    script = Path(__file__).resolve().parents[1] / "benchmarks" / "verify_report.py"
    source = script.read_text()
    assert "import p3at" not in source and "from p3at" not in source  # independent of the project
    run = subprocess.run([sys.executable, str(script), str(aa_run)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert f"paper-classic@1 vs paper-classic: {PRIMARY_METRIC}" in run.stdout
    # a report whose verdict or number was changed by hand fails the check
    tampered = json.loads((aa_run / "report.json").read_text())
    first = tampered["statistics"]["verdicts"]["paper-classic@1"]["claims"][0]
    first["verdict"], first["point"] = "faster", first["point"] + 0.01
    (aa_run / "report.json").write_text(json.dumps(tampered))
    run = subprocess.run([sys.executable, str(script), str(aa_run)], capture_output=True, text=True)
    assert run.returncode == 1 and "DISAGREES" in run.stdout
