"""Digests of generated worlds, their grids and their compiled models, pinned in a fixture.

``tests/data/world_digests.json`` holds the digests this module computes, as revision 1636cb6
computed them, before the placer's geometry, the grid's stamping and the model build were
rewritten; ``tests/test_worlds_digests.py`` checks that every seed still gives them.
``python tests/world_digests.py`` prints the digests of this tree (what the fixture was made
with at 1636cb6).
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

import mujoco
import numpy as np

from p3at_mj.prefetch import build_world
from p3at_mj.worlds import DIFFICULTIES, config_for, generate, occupancy, world_json

FIXTURE = Path(__file__).parent / "data" / "world_digests.json"
WORLD_SEEDS = [997 * k for k in range(500)]
"""The seeds pinned per difficulty (all in the training range)."""
MODEL_SEEDS = WORLD_SEEDS[:40]
"""The seeds whose compiled models are pinned too."""


def _short(data: bytes) -> str:
    return hashlib.blake2b(data, digest_size=8).hexdigest()


def world_digest(difficulty: str, seed: int) -> str:
    """A digest of the analysed world of a seed (its file's bytes) and of its occupancy grid."""
    world = generate(difficulty, seed)
    blocked = occupancy(world).blocked
    return _short(world_json(world).encode() + np.packbits(blocked).tobytes())


def model_digest(difficulty: str, seed: int) -> str:
    """A digest of a procedural reset's world and of its compiled model's bytes."""
    world, model = build_world(config_for(difficulty), seed)
    size = mujoco.mj_sizeModel(model)
    buffer = np.zeros(size, dtype=np.uint8)
    mujoco.mj_saveModel(model, None, buffer)
    return _short(world_json(world).encode() + buffer.tobytes())


def digests() -> dict[str, dict[str, list[str]]]:
    """Every pinned digest of this tree, per difficulty."""
    return {
        difficulty: {
            "worlds": [world_digest(difficulty, s) for s in WORLD_SEEDS],
            "models": [model_digest(difficulty, s) for s in MODEL_SEEDS],
        }
        for difficulty in DIFFICULTIES
    }


if __name__ == "__main__":
    sys.stdout.write(json.dumps(digests(), indent=1) + "\n")
