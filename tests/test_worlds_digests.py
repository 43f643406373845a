"""Every pinned seed gives the world, grid and model it gave (see tests/world_digests.py)."""

from __future__ import annotations

import json

import pytest
from world_digests import FIXTURE, MODEL_SEEDS, WORLD_SEEDS, model_digest, world_digest

from p3at_mj.worlds import DIFFICULTIES

PINNED = json.loads(FIXTURE.read_text())


def _changed(difficulty: str, count: int, models: int) -> list[str]:
    pinned = PINNED[difficulty]
    changed = [
        f"world {seed}"
        for seed, digest in zip(WORLD_SEEDS[:count], pinned["worlds"], strict=False)
        if world_digest(difficulty, seed) != digest
    ]
    changed += [
        f"model {seed}"
        for seed, digest in zip(MODEL_SEEDS[:models], pinned["models"], strict=False)
        if model_digest(difficulty, seed) != digest
    ]
    return changed


@pytest.mark.parametrize("difficulty", DIFFICULTIES)
def test_the_first_seeds_give_their_pinned_worlds_and_models(difficulty: str) -> None:
    assert _changed(difficulty, 50, 10) == []


@pytest.mark.slow
@pytest.mark.parametrize("difficulty", DIFFICULTIES)
def test_every_pinned_seed_gives_its_world_and_model(difficulty: str) -> None:
    assert _changed(difficulty, len(WORLD_SEEDS), len(MODEL_SEEDS)) == []
