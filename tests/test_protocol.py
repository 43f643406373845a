"""The benchmark's protocol: its plan line, best.pt against last.pt, the words beside the tables."""

from __future__ import annotations

from pathlib import Path

import pytest
from scipy import stats

from p3at_mj.reward import RewardConfig
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.jobs import DEFAULT_SEEDS, describe_protocol, plan_jobs
from p3at_mj_train.bench.report.checkpoints import (
    NOT_EVALUATED,
    checkpoint_numbers,
    checkpoint_table,
)
from p3at_mj_train.bench.report.planners import planner_comparisons, planner_table
from p3at_mj_train.bench.report.sections import scoring_rules


def metrics(success: float, spl: float) -> dict[str, object]:
    return {"aggregate": {"success_rate": {"mean": success}, "spl": {"mean": spl}}}


def job(best: tuple[float, float], last: tuple[float, float] | None) -> dict[str, object]:
    return {"eval": {"s": metrics(*best)}, "eval_last": {"s": metrics(*last)} if last else {}}


def test_the_gap_is_paired_by_seed_with_a_student_interval() -> None:
    jobs = {
        "a": [
            job((0.9, 0.7), (0.8, 0.6)),
            job((0.8, 0.6), (0.8, 0.6)),
            job((0.7, 0.5), (0.4, 0.3)),
        ],
        "old": [job((0.5, 0.4), None), job((0.6, 0.5), None)],
    }
    numbers = checkpoint_numbers(jobs, ["s"])
    success = numbers["a"]["s"]["success_rate"]
    gaps = [-0.1, 0.0, -0.3]
    assert success["best"]["mean"] == pytest.approx(0.8)
    assert success["last"]["mean"] == pytest.approx(2.0 / 3.0)
    assert success["gap"]["mean"] == pytest.approx(sum(gaps) / 3)
    half = stats.t.ppf(0.975, 2) * stats.tstd(gaps) / 3**0.5
    assert success["gap"]["ci95"] == pytest.approx([sum(gaps) / 3 - half, sum(gaps) / 3 + half])
    old = numbers["old"]["s"]["spl"]
    assert old["best"]["n"] == 2 and old["last"]["n"] == 0 and old["gap"]["n"] == 0
    header, rows = checkpoint_table(numbers, ["a", "old"], ["s"])
    assert header[:5] == [
        "method",
        "suite",
        "success best.pt",
        "success last.pt",
        "success last - best",
    ]
    assert rows[0][:2] == ["a", "s"] and rows[0][2].startswith("80.0% [")
    assert rows[0][4].startswith("-13.3% [")
    assert rows[1][3] == rows[1][4] == NOT_EVALUATED and rows[1][2].startswith("55.0% [")


def test_the_scoring_rules_name_the_thresholds_the_env_uses() -> None:
    text = scoring_rules()
    rules = RewardConfig()
    assert f"d_o = {rules.d_o:g} m" in text and "d_o = 0.35 m" in text
    assert f"d_g = {rules.d_g:g} m" in text
    assert "success x l / max(p, l)" in text and "optimistic" in text


def test_the_plan_states_the_protocol(tmp_path: Path) -> None:
    suite = save_suite("one", [generate("easy", 1_000_950)], tmp_path / "one", preview=False)
    _, jobs = plan_jobs(["classic"], DEFAULT_SEEDS, 1_000, [str(suite)], tmp_path / "runs")
    line = describe_protocol(jobs, DEFAULT_SEEDS)
    assert line.startswith(f"protocol: {DEFAULT_SEEDS} seeds per preset (the default, from the")
    assert "validation every 1000 steps from 0 to 30000 on 50 worlds" in line
    assert line.endswith("suites evaluated on best.pt and last.pt")
    _, off = plan_jobs(["classic"], 2, 1_000, [str(suite)], tmp_path / "r", {"val_early_every": 0})
    line = describe_protocol(off, 2)
    assert line.startswith("protocol: 2 seeds per preset;") and "no early validation" in line


def planner_job(outcomes: list[str], spl: float = 0.8) -> dict[str, object]:
    episodes = [
        {"world_id": f"w{i}", "outcome": o, "spl": spl if o == "success" else 0.0}
        for i, o in enumerate(outcomes)
    ]
    return {"eval": {"s": {"episode_results": episodes}}}


def test_presets_are_tested_against_planners_as_methods_of_one_seed() -> None:
    good = ["success"] * 18 + ["collision"] * 2
    half = ["success", "collision"] * 10
    presets = {"dqn": [planner_job(good), planner_job(good[::-1]), planner_job(good)]}
    planners = {"weak": planner_job(half), "same": planner_job(good)}
    out = planner_comparisons(presets, planners, ["s"])
    tests = out["tests"]
    assert out["family"] == len(tests) == 4  # 1 preset x 2 planners x 1 suite x 2 metrics
    assert out["margins"] == {"success": 0.05, "spl": 0.05}
    weak = tests["dqn-weak-s-success"]
    assert weak["difference"] == pytest.approx(0.9 - 0.5)
    assert weak["low"] > 0 and weak["verdict"] == "better" and weak["p_holm"] >= weak["p"]
    # the seeds agree exactly, but the two fail on other worlds: the world term widens it
    steady = {"steady": [planner_job(good)] * 3}
    other = planner_job(good[-2:] + good[:-2])
    moved = planner_comparisons(steady, {"other": other}, ["s"])["tests"]["steady-other-s-success"]
    assert moved["difference"] == 0.0 and moved["low"] < -0.05 and moved["high"] > 0.05
    assert moved["verdict"] == "inconclusive"
    # a preset with one seed has no seed spread to test by
    assert planner_comparisons({"one": presets["dqn"][:1]}, planners, ["s"])["family"] == 0
    header, rows = planner_table(out)
    assert header[4] == "preset - planner [95% interval]" and header[-1] == "verdict"
    assert rows[0][:4] == ["dqn", "weak", "s", "success"] and rows[0][4].startswith("+40.0% [")


def test_a_planner_within_the_margin_is_equivalent() -> None:
    many = ["success"] * 190 + ["collision"] * 10
    seeds = [["collision"] * k + many[k:] for k in range(4)]  # a few more failures each
    presets = {"dqn": [planner_job(s) for s in seeds]}
    out = planner_comparisons(presets, {"same": planner_job(many)}, ["s"])
    test = out["tests"]["dqn-same-s-success"]
    assert test["tost_p"] < 0.05 and test["verdict"] == "equivalent"
    assert planner_table(out)[1][0][-1] == "equivalent within ±5.0%"
