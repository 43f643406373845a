"""The frozen benchmark suites: their seeds, their manifests, and ``p3at worlds check`` on them."""

from __future__ import annotations

import json
import shutil

import pytest

from p3at_mj import WORLDS_DIR
from p3at_mj.cli import main
from p3at_mj.worlds import load_suite, read_suite_index, world_json
from p3at_mj.worlds.frozen import MANIFEST_FILE, build_frozen, sha256_file, verify_manifest
from p3at_mj.worlds.generator import generate
from p3at_mj.worlds.io import SUITE_FILE, suite_index
from p3at_mj.worlds.seeds import (
    BENCH_SEED_BASE,
    BENCH_SUITE_SIZE,
    BENCH_SUITES,
    PAPER_SEED_BASE,
    TEST_SUITES,
    VALIDATION_SEED_BASE,
    is_training_seed,
    training_seed,
)


@pytest.mark.parametrize("name", sorted(BENCH_SUITES))
def test_shipped_bench_suites_are_frozen_and_held_out(name: str) -> None:
    folder = WORLDS_DIR / name
    assert verify_manifest(folder) == BENCH_SUITE_SIZE >= 200
    manifest = json.loads((folder / MANIFEST_FILE).read_text())
    difficulty, first = BENCH_SUITES[name]
    assert manifest["first_seed"] == first and manifest["difficulty"] == difficulty
    seeds = [e["seed"] for e in read_suite_index(folder)["worlds"]]
    assert seeds == list(range(first, first + BENCH_SUITE_SIZE))
    # never a training or validation seed (training_seed wraps below the test base), never a
    # development-suite or paper seed
    assert all(s >= BENCH_SEED_BASE and not is_training_seed(s) for s in seeds)
    assert all(training_seed(s) != s for s in seeds)
    assert BENCH_SEED_BASE > PAPER_SEED_BASE + 1000 > VALIDATION_SEED_BASE
    for entry in (manifest["worlds"][0], manifest["worlds"][-1]):
        again = generate(difficulty, entry["seed"], world_id=entry["id"])
        assert world_json(again) == (folder / entry["id"] / "world.json").read_text()
    # no MJCF or previews are shipped: the model is built from world.json in memory
    assert not list(folder.glob("*/world.xml")) and not list(folder.glob("*/preview.png"))


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(BENCH_SUITES))
def test_every_world_of_a_bench_suite_is_what_its_seed_generates(name: str) -> None:
    assert main(["worlds", "check", "--regenerate", str(WORLDS_DIR / name)]) == 0


def test_bench_and_development_suites_are_disjoint() -> None:
    seen: set[int] = set()
    for name in [*TEST_SUITES, *BENCH_SUITES, "paper"]:
        seeds = {e["seed"] for e in read_suite_index(WORLDS_DIR / name)["worlds"]}
        assert not seeds & seen, name
        seen |= seeds


def test_a_bench_world_drives_without_world_xml() -> None:
    from p3at_mj.env import NavEnv

    worlds = load_suite("bench-easy")
    env = NavEnv(world=worlds[:2])
    obs, info = env.reset(seed=0)
    assert info["world_id"] in {w.id for w in worlds[:2]}
    obs, *_ = env.step(0)
    assert obs.shape == env.observation_space.shape
    env.close()


@pytest.fixture()
def frozen(tmp_path):
    return build_frozen("bench-easy", tmp_path, count=3)


def test_check_verifies_a_frozen_suite_and_names_a_changed_file(frozen, capsys) -> None:
    assert main(["worlds", "check", str(frozen)]) == 0
    assert "manifest verified" in capsys.readouterr().out
    target = frozen / "easy-3000001" / "world.json"
    data = json.loads(target.read_text())
    data["goal"][0] += 0.01
    target.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    assert main(["worlds", "check", str(frozen)]) == 1
    err = capsys.readouterr().err
    assert str(target) in err and "changed" in err


def test_check_names_a_missing_and_an_extra_world(frozen, capsys) -> None:
    shutil.rmtree(frozen / "easy-3000002")
    assert main(["worlds", "check", str(frozen)]) == 1
    err = capsys.readouterr().err
    assert "easy-3000002/world.json" in err and "missing" in err
    shutil.copytree(frozen / "easy-3000000", frozen / "easy-3000002")
    manifest = json.loads((frozen / MANIFEST_FILE).read_text())
    manifest["worlds"][2]["sha256"] = sha256_file(frozen / "easy-3000002" / "world.json")
    (frozen / MANIFEST_FILE).write_text(json.dumps(manifest))
    shutil.copytree(frozen / "easy-3000000", frozen / "stray")
    assert main(["worlds", "check", str(frozen)]) == 1
    assert "stray" in capsys.readouterr().err


def test_check_regenerate_catches_a_world_its_seed_no_longer_makes(frozen, capsys) -> None:
    assert main(["worlds", "check", "--regenerate", str(frozen)]) == 0
    capsys.readouterr()
    target = frozen / "easy-3000001" / "world.json"
    # a hash-consistent world that its seed does not generate (as after a generator change)
    other = generate("easy", 3_000_001, world_id="easy-3000001", obstacle_count=(2, 2))
    target.write_text(world_json(other))
    index = json.loads((frozen / SUITE_FILE).read_text())  # its index entry agrees with it too
    index["worlds"][1] = suite_index(index["name"], [other])["worlds"][0]
    (frozen / SUITE_FILE).write_text(json.dumps(index))
    manifest = json.loads((frozen / MANIFEST_FILE).read_text())
    manifest["worlds"][1]["sha256"] = sha256_file(target)
    manifest["suite_sha256"] = sha256_file(frozen / SUITE_FILE)
    (frozen / MANIFEST_FILE).write_text(json.dumps(manifest))
    assert main(["worlds", "check", str(frozen)]) == 0  # hashes agree, the world is valid
    capsys.readouterr()
    assert main(["worlds", "check", "--regenerate", str(frozen)]) == 1
    err = capsys.readouterr().err
    assert str(target) in err and "no longer generates" in err


def test_check_rejects_a_broken_manifest_and_regenerate_elsewhere(frozen, tmp_path, capsys) -> None:
    (frozen / MANIFEST_FILE).write_text('{"generator_version": 99}')
    assert main(["worlds", "check", str(frozen)]) == 1
    assert "generator_version" in capsys.readouterr().err
    assert main(["worlds", "check", "--regenerate", str(WORLDS_DIR / "test-easy")]) == 2
