"""Obstacle worlds: plain data, a pure seeded generator, files, MJCF and difficulty metrics.

See ``docs/worlds.md``. The usual entry points::

    from p3at_mj.worlds import generate, world_spec
    world = generate("medium", seed=7)
    model = world_spec(world).compile()
"""

from __future__ import annotations

from p3at_mj.worlds.generator import DIFFICULTY_PRESETS, config_for, generate, generate_world
from p3at_mj.worlds.grid import Grid, astar, occupancy, reference_path
from p3at_mj.worlds.io import (
    load_suite,
    load_world,
    load_worlds,
    read_suite_index,
    resolve_suite,
    save_suite,
    save_world,
    world_json,
)
from p3at_mj.worlds.metrics import METRIC_NAMES, compute_metrics
from p3at_mj.worlds.mjcf import OBSTACLE_GROUP, obstacle_index, world_spec, write_world_xml
from p3at_mj.worlds.seeds import (
    TEST_SEED_BASE,
    TEST_SUITES,
    VALIDATION_SEED_BASE,
    check_training_seed,
    is_training_seed,
    is_validation_seed,
    training_seed,
)
from p3at_mj.worlds.world import (
    DIFFICULTIES,
    FORMAT_VERSION,
    SHAPE_KINDS,
    Obstacle,
    World,
    WorldConfig,
)

__all__ = [
    "DIFFICULTIES",
    "DIFFICULTY_PRESETS",
    "FORMAT_VERSION",
    "METRIC_NAMES",
    "OBSTACLE_GROUP",
    "SHAPE_KINDS",
    "TEST_SEED_BASE",
    "TEST_SUITES",
    "VALIDATION_SEED_BASE",
    "Grid",
    "Obstacle",
    "World",
    "WorldConfig",
    "astar",
    "check_training_seed",
    "compute_metrics",
    "config_for",
    "generate",
    "generate_world",
    "is_training_seed",
    "is_validation_seed",
    "load_suite",
    "load_world",
    "load_worlds",
    "obstacle_index",
    "occupancy",
    "read_suite_index",
    "reference_path",
    "resolve_suite",
    "save_suite",
    "save_world",
    "training_seed",
    "world_json",
    "world_spec",
    "write_world_xml",
]
