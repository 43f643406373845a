"""The report's ingredient ablation: which variants it compares, and what its tests conclude."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path
from typing import Any

import numpy as np
from test_bench import TINY

from p3at_mj.cli import main
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.report.scores import pick_ingredients, shaping_contrasts
from p3at_mj_train.bench.statistics.ablation import (
    Ablation,
    ingredient_ablation,
    judged_suite,
)
from p3at_mj_train.config import get_preset

SUITES = ["bench-easy", "bench-medium", "bench-hard"]


def configs_of(*names: str) -> dict[str, dict[str, Any]]:
    return {name: get_preset(name).to_dict() for name in names}


def test_the_ingredients_are_the_named_variants_with_their_declared_changes() -> None:
    names = ["improved", "strong", "strong-narrow", "strong-medium", "memory-narrow"]
    configs = configs_of(*names)
    ((ablation, difficulty),) = pick_ingredients(configs, names)
    assert ablation.reference == "strong" and difficulty == "hard"
    # memory-narrow varies memory, which this benchmark did not run
    assert list(ablation.variants) == ["strong-narrow", "strong-medium"]
    assert ablation.variants["strong-medium"] == "difficulty hard -> medium"
    # a preset file that takes a variant's name but changes more is not that variant
    configs["strong-narrow"]["learning_rate"] = 1e-4
    ((ablation, _),) = pick_ingredients(configs, names)
    assert list(ablation.variants) == ["strong-medium"]
    assert pick_ingredients(configs_of("improved", "strong"), ["improved", "strong"]) == []


def test_the_paper_claims_judge_only_presets_that_differ_from_the_baseline_in_shaping() -> None:
    names = ["strong", "strong-no-dueling", "strong-no-apf", "classic", "improved-literal"]
    configs = configs_of(*names)
    # strong-no-apf is the baseline (the first without shaping): strong differs from it in
    # apf_rate_start alone, strong-no-dueling in its head too, classic in the network and worlds
    assert shaping_contrasts(configs, names, "strong-no-apf") == ["strong", "strong-no-apf"]
    assert shaping_contrasts(configs, names, "classic") == ["classic", "improved-literal"]
    assert shaping_contrasts(configs, names, None) == names


def test_the_judged_suite_is_the_training_difficulty() -> None:
    assert judged_suite("hard", SUITES) == "bench-hard"
    assert judged_suite("medium", ["test-medium", "bench-medium"]) == "test-medium"
    assert judged_suite("hard", ["paper-set"]) == "paper-set"
    assert judged_suite("hard", []) is None


def arm(label: str, success: np.ndarray) -> dict[str, Any]:
    """A preset's finished runs as the report loads them: one row of successes per seed."""
    jobs = []
    for row in success:
        episodes = [
            {
                "world_id": f"w{i}",
                "outcome": "success" if ok else "collision",
                "spl": float(ok),
                "barn_score": 0.5 * ok,
            }
            for i, ok in enumerate(row)
        ]
        jobs.append({"eval": {s: {"episode_results": episodes} for s in SUITES}})
    return {"label": label, "jobs": jobs}


def test_an_ingredient_that_helps_is_seen_and_one_that_does_nothing_is_not() -> None:
    rng = np.random.default_rng(0)
    worlds = 60
    arms = {
        "strong": arm("strong", rng.random((5, worlds)) < 0.8),
        "strong-narrow": arm("strong-narrow", rng.random((5, worlds)) < 0.3),
        "strong-medium": arm("strong-medium", rng.random((5, worlds)) < 0.8),
        "strong-no-apf": arm("strong-no-apf", rng.random((1, worlds)) < 0.8),
    }
    variants = {"strong-narrow": "a", "strong-medium": "b", "strong-no-apf": "c", "absent": "d"}
    data: dict[str, Any] = {}
    md: list[str] = []
    ingredient_ablation(Ablation("strong", variants), "hard", arms, SUITES, 0, data, md)
    rows = data["ingredients"]["strong"]["variants"]
    assert data["ingredients"]["strong"]["suite"] == "bench-hard"
    assert set(rows) == {"strong-narrow", "strong-medium", "strong-no-apf"}
    narrow = rows["strong-narrow"]["test"]
    assert narrow["verdict"] == "worse"  # 5 seeds at 0.3 against 5 at 0.8, separated wholly
    assert narrow["point"] < -0.4 and narrow["p_adjusted"] < 0.05
    assert rows["strong-medium"]["test"]["verdict"] in ("inconclusive", "equivalent")
    assert rows["strong-no-apf"]["test"]["verdict"] == "not tested"  # one run: no test
    assert rows["strong-narrow"]["success"]["bench-easy"]["point"] < -0.4
    text = "\n".join(md)
    assert "## Ablation: each ingredient of strong removed in turn" in text
    assert "| strong-narrow | a | " in text and "| worse |" in text
    # two variants tested (strong-no-apf has one run): Holm over two
    assert "the smallest p the test gives is 0.0040 (252 splits), 0.0079 after Holm over 2" in text
    # the judged cell is one number in both tables
    assert rows["strong-narrow"]["success"]["bench-hard"]["low"] == narrow["low"]


def test_a_benchmark_of_strong_and_a_variant_reports_the_ablation_and_the_verifier_agrees(
    tmp_path: Path,
) -> None:
    suite = save_suite(
        "mini", [generate("easy", 1_000_900 + i) for i in range(3)], tmp_path / "mini", False
    )
    out = tmp_path / "bench"
    argv = ["bench", "--presets", "strong,strong-no-dueling,strong-no-apf", "--seeds", "2"]
    argv += ["--suite", str(suite), *TINY, "--no-apf", "--jobs", "2", "--out", str(out)]
    assert main(argv) == 0
    data = json.loads((out / "report.json").read_text())
    stats = data["statistics"]
    # strong-no-apf is the baseline; strong differs from it in shaping alone, the other in more
    assert data["baseline"] == "strong-no-apf" and list(stats["verdicts"]) == ["strong"]
    table = stats["ingredients"]["strong"]
    assert table["suite"] == "mini"  # the difficulty the tiny runs train on names no suite here
    assert set(table["variants"]) == {"strong-no-dueling", "strong-no-apf"}
    text = (out / "report.md").read_text()
    assert text.startswith("# Benchmark report: strong, strong-no-dueling, strong-no-apf\n")
    assert "Not judged on the paper's claims, since they differ from strong-no-apf" in text
    assert "## Ablation: each ingredient of strong removed in turn" in text
    script = Path(__file__).resolve().parents[1] / "benchmarks" / "verify_report.py"
    run = subprocess.run([sys.executable, str(script), str(out)], capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    assert "strong-no-dueling vs strong on mini (ingredient)" in run.stdout
    # a verdict changed by hand fails the check
    table["variants"]["strong-no-dueling"]["test"]["verdict"] = "worse"
    (out / "report.json").write_text(json.dumps(data))
    run = subprocess.run([sys.executable, str(script), str(out)], capture_output=True, text=True)
    assert run.returncode == 1 and "DISAGREES strong-no-dueling vs strong" in run.stdout
