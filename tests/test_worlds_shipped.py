"""The shipped suites: held-out seeds, reproducible from their seeds, valid, and the paper world."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from p3at_mj import WORLDS_DIR
from p3at_mj.worlds import (
    TEST_SEED_BASE,
    TEST_SUITES,
    is_training_seed,
    load_suite,
    read_suite_index,
    world_json,
)
from p3at_mj.worlds.generator import generate
from p3at_mj.worlds.seeds import TEST_SUITE_SIZE
from p3at_mj.worlds.suites import PAPER_PATH_LENGTH, PAPER_TOLERANCE, rebuild_main


@pytest.mark.parametrize("name", sorted(TEST_SUITES))
def test_test_suites_are_held_out_and_reproducible(name: str) -> None:
    worlds = load_suite(name)
    assert len(worlds) == TEST_SUITE_SIZE
    difficulty, _ = TEST_SUITES[name]
    assert all(w.seed >= TEST_SEED_BASE and not is_training_seed(w.seed) for w in worlds)
    assert {w.config.difficulty for w in worlds} == {difficulty}
    first = worlds[0]
    again = generate(difficulty, first.seed, world_id=first.id)
    assert world_json(again) == (WORLDS_DIR / name / first.id / "world.json").read_text()


def test_suites_are_disjoint() -> None:
    seeds = [
        e["seed"]
        for n in [*TEST_SUITES, "paper"]
        for e in read_suite_index(WORLDS_DIR / n)["worlds"]
    ]
    assert len(seeds) == len(set(seeds))


def test_paper_world() -> None:
    (world,) = load_suite("paper")
    assert abs(world.reference_length - PAPER_PATH_LENGTH) <= PAPER_TOLERANCE
    assert world.arena[2] - world.arena[0] == 30.0
    assert world.metrics["start_goal_distance"] >= 24.0


@pytest.mark.parametrize("module", ["p3at_mj.worlds.suites", "p3at_mj.worlds.frozen"])
def test_the_rebuild_modules_answer_help_and_build_nothing(module: str, tmp_path) -> None:
    run = subprocess.run(
        [sys.executable, "-m", module, "--help"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert run.returncode == 0, run.stderr
    assert f"python -m {module}" in run.stdout and "out" in run.stdout
    assert list(tmp_path.iterdir()) == []  # no ./--help/ or anything else


def test_rebuild_main_builds_into_the_folder_given_or_the_shipped_one(tmp_path) -> None:
    calls: list[Path] = []

    def build(out: Path) -> list[Path]:
        calls.append(out)
        return [out / "s"]

    assert rebuild_main("m", "Build.", build, [str(tmp_path)]) == 0
    assert rebuild_main("m", "Build.", build, []) == 0
    assert calls == [tmp_path, WORLDS_DIR]
    with pytest.raises(SystemExit) as bad:
        rebuild_main("m", "Build.", build, ["a", "b"])
    assert bad.value.code == 2 and len(calls) == 2
