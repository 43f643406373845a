"""The bench's robustness stage: the score, the report's section, a job's sweep and its stop."""

from __future__ import annotations

import json
import textwrap
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from test_methods import USER_MODULE
from test_train_loop import rows

from p3at_mj.cli import main
from p3at_mj.errors import InputError
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.estimate import SIM_SECONDS_PER_S, estimate_seconds
from p3at_mj_train.bench.jobs import plan_jobs
from p3at_mj_train.bench.leaderboard import _robustness
from p3at_mj_train.bench.report.robustness import (
    FIGURE,
    robustness_figure,
    robustness_lines,
    robustness_numbers,
)
from p3at_mj_train.bench.stages import resumable, run_job
from p3at_mj_train.bench.transfer import result_names
from p3at_mj_train.bench.workers import JobStoppedError
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.robustness import ROBUSTNESS_FILE, cells, robustness_score

GRID = [
    {"name": "friction_scale", "label": "friction (x)", "nominal": 1.0, "values": [0.6, 1.4]},
    {"name": "latency_steps", "label": "latency (control periods)", "nominal": 0, "values": [2]},
]
WORLDS = ["w0", "w1", "w2", "w3"]


def sweep(success: dict[tuple[str, float], list[int]]) -> dict[str, Any]:
    """A constructed sweep: per cell each world's success (SPL half of it)."""
    out = []
    for (knob, value), wins in success.items():
        rate = float(np.mean(wins))
        stat = {"mean": rate, "ci95": [rate, rate]}
        episodes = {"world_id": WORLDS, "success": wins, "spl": [0.5 * w for w in wins]}
        out.append(
            {"knob": knob, "value": value, "success_rate": stat, "spl": stat}
            | {"episodes": episodes}
        )
    return {"suite": "bench-medium", "episodes": len(WORLDS), "grid": GRID, "rows": out}


def outcomes(nominal: list[int], friction_low: list[int], rest: list[int]) -> dict[Any, list[int]]:
    return {
        ("nominal", 0.0): nominal,
        ("friction_scale", 0.6): friction_low,
        ("friction_scale", 1.4): rest,
        ("latency_steps", 2): rest,
    }


SEEDS = [
    sweep(outcomes([1, 1, 1, 1], [0, 0, 1, 1], [1, 1, 1, 0])),
    sweep(outcomes([1, 1, 1, 0], [0, 0, 0, 1], [1, 1, 0, 0])),
    sweep(outcomes([1, 1, 0, 1], [1, 0, 0, 1], [1, 1, 1, 1])),
]
PLANNER = sweep(outcomes([1, 1, 1, 1], [1, 1, 1, 1], [1, 0, 1, 1]))


def test_the_score_is_the_mean_success_of_the_perturbed_cells() -> None:
    # cells: friction 0.6 (0.5), friction 1.4 (0.75), latency 2 (0.75); the nominal 1.0 left out
    assert robustness_score(SEEDS[0]) == pytest.approx((0.5 + 0.75 + 0.75) / 3)
    assert robustness_score({"rows": SEEDS[0]["rows"][:1]}) is None


def test_the_report_and_the_leaderboard_show_one_score(tmp_path: Path) -> None:
    for i, s in enumerate(SEEDS):
        (tmp_path / f"r{i}").mkdir()
        (tmp_path / f"r{i}" / ROBUSTNESS_FILE).write_text(json.dumps(s))
    numbers = robustness_numbers({"classic": SEEDS}, {"classic": "preset"}, 0)
    score = numbers["methods"]["classic"]["score"]
    board = _robustness([tmp_path / f"r{i}" for i in range(3)])
    assert board is not None and board == (pytest.approx(score["mean"]), 3)
    assert score["low"] < score["mean"] < score["high"]  # an interval over the three seeds


def test_cells_pool_the_seeds_over_their_worlds_and_a_planner_over_its_worlds() -> None:
    numbers = robustness_numbers(
        {"classic": SEEDS, "apf": [PLANNER]}, {"classic": "preset", "apf": "planner"}, 0
    )
    classic, apf = numbers["methods"]["classic"], numbers["methods"]["apf"]
    low_friction = classic["cells"][1]
    assert (low_friction["knob"], low_friction["value"]) == ("friction_scale", 0.6)
    assert low_friction["success"]["mean"] == pytest.approx(5 / 12)  # 12 episodes, 5 successes
    assert low_friction["spl"]["mean"] == pytest.approx(5 / 24)
    assert low_friction["interval"] == "seeds x worlds"
    assert low_friction["success"]["low"] < 5 / 12 < low_friction["success"]["high"]
    assert apf["runs"] == 1 and apf["cells"][3]["interval"] == "worlds"
    assert apf["cells"][1]["success"] == {"mean": 1.0, "low": 1.0, "high": 1.0}
    again = robustness_numbers(
        {"classic": SEEDS, "apf": [PLANNER]}, {"classic": "preset", "apf": "planner"}, 0
    )
    assert again == numbers  # seeded: the report is a function of its runs


def test_a_sweep_without_episodes_gets_an_interval_over_seeds() -> None:
    bare = [
        {**s, "rows": [{k: v for k, v in r.items() if k != "episodes"} for r in s["rows"]]}
        for s in SEEDS
    ]
    cell = robustness_numbers({"classic": bare}, {}, 0)["methods"]["classic"]["cells"][1]
    assert cell["interval"] == "seeds"
    assert cell["success"]["mean"] == pytest.approx(np.mean([0.5, 0.25, 0.5]))


def test_the_section_has_the_score_the_figure_and_every_cell(tmp_path: Path) -> None:
    numbers = robustness_numbers(
        {"classic": SEEDS, "apf": [PLANNER]}, {"classic": "preset", "apf": "planner"}, 0
    )
    lines = robustness_lines(numbers)
    text = "\n".join(lines)
    assert lines[0] == "## Robustness" and f"]({FIGURE})" in text
    score = 100 * numbers["methods"]["classic"]["score"]["mean"]
    assert f"| classic | preset | 3 | {score:.1f} [" in text
    assert "| apf | planner | 1 | 83.3 | 100.0 | 0.500 |" in text  # one run: no interval
    assert "| friction (x) | 0.6 | 41.7 [" in text and "| latency (control periods) | 2 |" in text
    robustness_figure(tmp_path / FIGURE, numbers)
    assert (tmp_path / FIGURE).read_bytes()[:4] == b"\x89PNG"


@pytest.fixture(scope="module")
def mini_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    worlds = [generate("easy", 1_000_900 + i) for i in range(2)]
    return save_suite("mini", worlds, tmp_path_factory.mktemp("suite") / "mini", preview=False)


def test_a_bad_sweep_suite_or_episode_count_is_refused_before_any_job(
    mini_suite: Path, tmp_path: Path
) -> None:
    plan = {"suite": str(mini_suite), "episodes": 3}
    with pytest.raises(InputError, match="--perturb-episodes must be between 1 and the 2 worlds"):
        plan_jobs(["paper-classic"], 1, 300, [str(mini_suite)], tmp_path, perturb=plan)
    with pytest.raises(InputError, match="--perturb-suite"):
        plan = {"suite": str(tmp_path / "none"), "episodes": 1}
        plan_jobs(["paper-classic"], 1, 300, [str(mini_suite)], tmp_path, perturb=plan)


def test_the_sweep_travels_back_from_a_node_and_counts_in_the_estimate(
    mini_suite: Path, tmp_path: Path
) -> None:
    job = tmp_path / "job"
    job.mkdir()
    for name in ("job.json", "done.json", "paper.json", ROBUSTNESS_FILE, "robustness.png"):
        (job / name).write_text("{}")
    assert ROBUSTNESS_FILE in result_names(job) and "robustness.png" not in result_names(job)

    plan = {"suite": str(mini_suite), "episodes": 2}
    common = (["paper-classic"], 1, 300, [str(mini_suite)], tmp_path / "runs")
    _, plain = plan_jobs(*common, apf=False)
    _, swept = plan_jobs(*common, apf=False, perturb=plan)
    cfg = TrainConfig.from_dict(swept[0].config or {})
    extra = len(cells()) * 2 * cfg.max_episode_steps / 2 * cfg.control_period
    difference = estimate_seconds(swept, [], 1) - estimate_seconds(plain, [], 1)
    assert difference == pytest.approx(extra / SIM_SECONDS_PER_S)


def test_a_stop_in_the_sweep_keeps_the_training_and_the_rerun_sweeps(
    mini_suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from p3at_mj_train import robustness

    overrides = {"max_episode_steps": 30, "val_worlds": 2, "world_pool": 3, "difficulty": "easy"}
    overrides |= {"learning_starts": 100, "record_every": 0}
    plan = {"suite": str(mini_suite), "episodes": 1}
    _, jobs = plan_jobs(
        ["paper-classic"],
        1,
        300,
        [str(mini_suite)],
        tmp_path / "runs",
        overrides,
        paper_world=str(mini_suite),
        baselines=("apf",),
        perturb=plan,
    )
    job, planner = jobs
    assert job.to_dict()["perturb"] == plan == planner.perturb
    real = robustness.run_sweep

    def stopped(*args: Any, **kwargs: Any) -> Any:
        raise JobStoppedError("stopped by the benchmark's stop")

    monkeypatch.setattr(robustness, "run_sweep", stopped)
    result = run_job(job)
    directory = Path(job.directory)
    assert not result.ok and result.error and "JobStoppedError" in result.error
    assert not (directory / "done.json").exists() and resumable(job)
    trained = rows(directory / "run" / "curves.csv")

    monkeypatch.setattr(robustness, "run_sweep", real)
    assert run_job(job).ok
    summary = json.loads((directory / "run" / "summary.json").read_text())
    assert summary["sessions"] == 1 and rows(directory / "run" / "curves.csv") == trained
    saved = json.loads((directory / ROBUSTNESS_FILE).read_text())
    assert saved["policy"].endswith("best.pt") and saved["episodes"] == 1
    assert len(saved["rows"]) == 19 and saved["rows"][0]["episodes"]["world_id"]
    assert json.loads((directory / "done.json").read_text())["perturb_wall_s"] > 0

    assert run_job(planner).ok
    swept = json.loads((Path(planner.directory) / ROBUSTNESS_FILE).read_text())
    assert swept["policy"] == "apf" and robustness_score(swept) is not None


COUNTING_MODULE = (
    USER_MODULE.replace(
        "    return lambda obs: 2",
        """    def policy(obs):
        CALLS.append(1)
        return 2

    return policy""",
    )
    + "\nCALLS = []\n"
)


def test_a_method_job_sweeps_the_policy_its_training_returned(
    mini_suite: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    (tmp_path / "sweep_methods.py").write_text(textwrap.dedent(COUNTING_MODULE))
    monkeypatch.syspath_prepend(str(tmp_path))
    overrides = {"difficulty": "easy", "world_pool": 3, "max_episode_steps": 40}
    plan = {"suite": str(mini_suite), "episodes": 2}
    _, jobs = plan_jobs(
        [],
        1,
        100,
        [str(mini_suite)],
        tmp_path / "runs",
        overrides,
        paper_world=str(mini_suite),
        apf=False,
        methods=["sweep_methods:train"],
        perturb=plan,
    )
    result = run_job(jobs[0])
    assert result.ok, result.error
    directory = Path(jobs[0].directory)
    saved = json.loads((directory / ROBUSTNESS_FILE).read_text())
    metrics = json.loads((directory / "eval" / "mini.json").read_text())
    assert saved["policy"] == metrics["policy"] == "sweep_methods:train"
    assert saved["config"]["track"] == "discrete" and len(saved["rows"]) == 19
    nominal = saved["rows"][0]  # the same episodes as the job's evaluation
    assert nominal["success_rate"] == metrics["aggregate"]["success_rate"]
    assert nominal["spl"] == metrics["aggregate"]["spl"]
    import sweep_methods  # the module the job imported: its policy counted every call

    paper = json.loads((directory / "paper.json").read_text())["episode"]["steps"]
    before = sum(ep["steps"] for ep in metrics["episode_results"]) + paper
    cells = len(saved["rows"]) - 1  # the perturbed cells, each 2 episodes of at least one step
    assert len(sweep_methods.CALLS) >= before + 2 * cells  # the sweep drove the trained policy


@pytest.mark.slow
def test_a_bench_with_sweeps_reports_them_and_the_leaderboard_scores_them(tmp_path: Path) -> None:
    out = tmp_path / "bench"
    flags = {"max-episode-steps": 30, "val-worlds": 2, "world-pool": 3, "difficulty": "easy"}
    flags |= {"learning-starts": 100, "record-every": 0, "val-early-every": 100}
    flags |= {"val-early-worlds": 2}
    argv = ["bench", "--presets", "paper-classic", "--seeds", "2", "--total-steps", "200"]
    argv += ["--suite", "bench-medium", "--baselines", "apf", "--paper-world", "test-easy"]
    argv += ["--perturb", "--perturb-suite", "test-easy", "--perturb-episodes", "2"]
    argv += [*(x for k, v in flags.items() for x in (f"--{k}", str(v))), "--no-progress"]
    argv += ["--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    report = (out / "report.md").read_text()
    assert "\n## Robustness\n" in report and f"]({FIGURE})" in report
    assert (out / FIGURE).read_bytes()[:4] == b"\x89PNG"
    data = json.loads((out / "report.json").read_text())
    assert set(data["robustness"]["methods"]) == {"paper-classic", "apf"}
    for job in ("paper-classic-s0", "paper-classic-s1", "apf"):
        assert json.loads((out / "results" / job / ROBUSTNESS_FILE).read_text())["rows"]
    page = tmp_path / "leaderboard.md"
    assert main(["leaderboard", str(out), "--out", str(page)]) == 0
    score = 100 * data["robustness"]["methods"]["paper-classic"]["score"]["mean"]
    line = next(x for x in page.read_text().splitlines() if "`paper-classic`" in x)
    assert line.endswith(f"| {score:.1f} (2 of 2 runs) |")

    swept = out / "runs" / "apf" / ROBUSTNESS_FILE
    stamp = swept.stat().st_mtime_ns
    assert main(argv) == 0  # the rerun skips every finished job and its sweep
    assert swept.stat().st_mtime_ns == stamp
    meta = json.loads((out / "results" / "meta.json").read_text())
    assert all(job["skipped"] for job in meta["jobs"])


@pytest.mark.slow
def test_the_sweeps_come_back_from_ray_as_the_local_backend_writes_them(
    mini_suite: Path, tmp_path: Path
) -> None:
    pytest.importorskip("ray")
    flags = {"max-episode-steps": 30, "val-worlds": 2, "world-pool": 3, "difficulty": "easy"}
    flags |= {"learning-starts": 100, "record-every": 0, "val-early-every": 0}
    argv = ["bench", "--presets", "paper-classic", "--seeds", "1", "--total-steps", "200"]
    argv += ["--suite", str(mini_suite), "--baselines", "apf", "--paper-world", str(mini_suite)]
    argv += ["--perturb", "--perturb-suite", str(mini_suite), "--perturb-episodes", "2"]
    argv += [*(x for k, v in flags.items() for x in (f"--{k}", str(v))), "--no-progress"]
    swept = {}
    for backend in ("local", "ray"):
        out = tmp_path / backend
        assert main([*argv, "--backend", backend, "--jobs", "2", "--out", str(out)]) == 0
        swept[backend] = {
            job: json.loads((out / "results" / job / ROBUSTNESS_FILE).read_text())["rows"]
            for job in ("paper-classic-s0", "apf")
        }
        assert "\n## Robustness\n" in (out / "report.md").read_text()
    assert swept["ray"] == swept["local"]
