"""The shipped suites under ``assets/worlds/``: held-out test sets and the paper's layout.

- ``test-easy``, ``test-medium``, ``test-hard``: :data:`~p3at_mj.worlds.seeds.TEST_SUITE_SIZE`
  worlds each, from the seeds in :data:`~p3at_mj.worlds.seeds.TEST_SUITES` (all at or above
  :data:`~p3at_mj.worlds.seeds.TEST_SEED_BASE`, so never drawn in training).
- ``paper``: one world laid out like the paper's experiment: a 30 x 30 m arena, start and goal
  about 25 m apart, clutter and walls on the way, with a reference path near the paper's
  28.627 m. Its seed is the first from :data:`~p3at_mj.worlds.seeds.PAPER_SEED_BASE` whose
  reference length is within :data:`PAPER_TOLERANCE` of :data:`PAPER_PATH_LENGTH`.

Rebuild them with ``python -m p3at_mj.worlds.suites [OUT]`` (default ``assets/worlds``); the
result is byte-identical for ``world.json`` and ``suite.json``. ``--help`` says so and builds
nothing (:func:`rebuild_main`, the same command line as ``python -m p3at_mj.worlds.frozen``).
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from p3at_mj import WORLDS_DIR
from p3at_mj.cli import HelpParser
from p3at_mj.errors import InputError
from p3at_mj.files import LOG_FORMAT
from p3at_mj.worlds.generator import generate
from p3at_mj.worlds.io import save_suite
from p3at_mj.worlds.seeds import PAPER_SEED_BASE, TEST_SUITE_SIZE, TEST_SUITES
from p3at_mj.worlds.world import World

log = logging.getLogger(__name__)

PAPER_PATH_LENGTH = 28.627
"""The path length (m) of the paper's experiment route."""

PAPER_TOLERANCE = 0.1
"""How close (m) the ``paper`` world's reference length must be to :data:`PAPER_PATH_LENGTH`."""

PAPER_OVERRIDES: dict[str, Any] = dict(
    arena_size=(30.0, 30.0),
    obstacle_count=(45, 60),
    line_clutter=0.6,
    line_offset=1.5,
    min_start_goal=24.0,
    max_start_goal=25.5,
    corridor_count=(3, 4),
    corridor_length=(5.0, 10.0),
)
"""Overrides of the ``hard`` preset for the ``paper`` world."""


def held_out_suite(name: str) -> list[World]:
    """The worlds of a shipped test suite, generated from its seeds."""
    if name not in TEST_SUITES:
        raise InputError(f"unknown test suite {name!r}; expected one of {sorted(TEST_SUITES)}")
    difficulty, first = TEST_SUITES[name]
    return [
        generate(difficulty, first + k, world_id=f"{difficulty}-{first + k:07d}")
        for k in range(TEST_SUITE_SIZE)
    ]


def paper_world(max_tries: int = 200) -> World:
    """Search seeds from :data:`PAPER_SEED_BASE` for the paper-like world."""
    for seed in range(PAPER_SEED_BASE, PAPER_SEED_BASE + max_tries):
        world = generate("hard", seed, world_id="paper", **PAPER_OVERRIDES)
        if abs(world.reference_length - PAPER_PATH_LENGTH) <= PAPER_TOLERANCE:
            return world
    raise InputError(f"no paper-like world in {max_tries} seeds from {PAPER_SEED_BASE}")


def build_shipped(out: str | Path) -> list[Path]:
    """Write every shipped suite into ``out``.

    Returns:
        The suite folders.
    """
    folders = []
    for name in TEST_SUITES:
        log.info("building %s", name)
        folders.append(save_suite(name, held_out_suite(name), Path(out) / name))
    log.info("searching the paper world")
    folders.append(save_suite("paper", [paper_world()], Path(out) / "paper"))
    return folders


def rebuild_main(
    module: str,
    description: str,
    build: Callable[[Path], list[Path]],
    argv: Sequence[str] | None = None,
) -> int:
    """The command line of a module that rebuilds shipped suites: ``python -m MODULE [OUT]``.

    Args:
        module: The module's name, shown in its usage line.
        description: What it builds, for ``--help``.
        build: Writes the suites into the folder it is given and returns their folders.
        argv: The arguments; ``sys.argv[1:]`` when omitted.

    Returns:
        The exit status (``--help`` and bad arguments exit through argparse, building nothing).
    """
    parser = HelpParser(prog=f"python -m {module}", description=description)
    parser.add_argument(
        "out",
        nargs="?",
        type=Path,
        default=WORLDS_DIR,
        help=f"the folder the suites go into (default {WORLDS_DIR})",
    )
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format=LOG_FORMAT, datefmt="%H:%M:%S")
    for folder in build(args.out):
        log.info("wrote %s", folder)
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(
        rebuild_main(
            "p3at_mj.worlds.suites",
            "Rebuild the shipped suites (test-easy, test-medium, test-hard, paper).",
            build_shipped,
        )
    )
