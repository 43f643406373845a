"""``p3at worlds generate | show | check``: make, inspect and validate obstacle worlds."""

from __future__ import annotations

import argparse
import itertools
import json
import logging
import math
import shutil
import sys
from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

import mujoco
import shapely
from tqdm import tqdm

from p3at_mj.cli import Subparsers
from p3at_mj.errors import CheckFailedError, FileFormatError, InputError, P3atError
from p3at_mj.files import replace_folder
from p3at_mj.trajectory import path_length
from p3at_mj.worlds.frozen import is_frozen, verify_manifest
from p3at_mj.worlds.generator import generate
from p3at_mj.worlds.geometry import shapely_footprint
from p3at_mj.worlds.grid import occupancy, reference_path
from p3at_mj.worlds.io import (
    PREVIEW_FILE,
    SUITE_FILE,
    WORLD_FILE,
    XML_FILE,
    load_suite,
    load_world,
    read_suite_index,
    resolve_suite,
    save_world,
    world_json,
    write_suite_index,
)
from p3at_mj.worlds.metrics import METRIC_NAMES
from p3at_mj.worlds.mjcf import obstacle_index, world_spec
from p3at_mj.worlds.preview import save_preview
from p3at_mj.worlds.world import DIFFICULTIES, World

log = logging.getLogger(__name__)

DEFAULT_OUT = Path("logs/worlds")

_PATH_HELP = "a world folder, a world.json, a suite folder or a shipped suite's name (test-easy)"

_SHORT = {
    "closest_obstacle_distance": "closest",
    "min_clearance": "min_clr",
    "average_visibility": "visib",
    "dispersion": "disp",
    "characteristic_dimension": "char_dim",
    "tortuosity": "tortu",
    "obstacle_density": "density",
    "start_goal_distance": "dist",
}


def register(subparsers: Subparsers, name: str, help_text: str) -> None:
    """Add ``p3at worlds`` and its subcommands to the ``p3at`` parser.

    Args:
        subparsers: The ``p3at`` subparsers.
        name: The subcommand's name (``worlds``).
        help_text: Its one-line help.
    """
    parser = subparsers.add_parser(name, help=help_text, description=help_text)
    sub = parser.add_subparsers(dest="worlds_command", metavar="ACTION")
    parser.set_defaults(func=lambda args: _usage(parser))

    gen = sub.add_parser("generate", help="generate a suite of worlds from a seed")
    gen.add_argument("--suite", required=True, help="suite name (the folder under --out)")
    gen.add_argument("--count", type=int, default=20, help="number of worlds (default 20)")
    gen.add_argument("--seed", type=int, default=0, help="seed of the first world (default 0)")
    gen.add_argument("--difficulty", default="medium", help="easy, medium or hard")
    gen.add_argument(
        "--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})"
    )
    gen.add_argument("--no-preview", action="store_true", help="skip preview.png")
    gen.add_argument(
        "--force",
        action="store_true",
        help="replace an existing suite folder whole (without it, an existing suite is refused)",
    )
    gen.set_defaults(func=cmd_generate)

    show = sub.add_parser("show", help="print a table of metrics; draws missing previews")
    show.add_argument("path", help=_PATH_HELP)
    show.add_argument("--sort", default=None, help="sort by this metric")
    show.set_defaults(func=cmd_show)

    check = sub.add_parser("check", help="validate files, solvability and the MJCF")
    check.add_argument("path", help=_PATH_HELP)
    check.add_argument(
        "--regenerate",
        action="store_true",
        help="frozen suites: also regenerate every world from its seed and compare the bytes",
    )
    check.set_defaults(func=cmd_check)


def _usage(parser: argparse.ArgumentParser) -> int:
    parser.print_help()
    return 2


def cmd_generate(args: argparse.Namespace) -> int:
    """Generate ``--count`` worlds with seeds ``--seed, --seed + 1, ...`` into a suite."""
    if args.difficulty not in DIFFICULTIES:
        raise InputError(
            f"--difficulty {args.difficulty!r}: expected one of {', '.join(DIFFICULTIES)}"
        )
    if args.count < 1:
        raise InputError(f"--count {args.count}: expected at least 1")
    if args.seed < 0:
        raise InputError(f"--seed {args.seed}: expected a non-negative integer")
    if not args.suite or "/" in args.suite or args.suite in (".", ".."):
        raise InputError(f"--suite {args.suite!r}: expected a plain folder name")
    folder = Path(args.out) / args.suite
    _check_replaceable(folder, args.force)
    staging = folder.with_name(f".{args.suite}.generating")
    if staging.exists():  # left by an interrupted run
        shutil.rmtree(staging)
    try:
        worlds: list[World] = []
        for k in tqdm(range(args.count), desc=f"worlds {args.suite}", unit="world"):
            seed = args.seed + k
            world = generate(args.difficulty, seed, world_id=f"{args.difficulty}-{seed:07d}")
            save_world(world, staging / world.id, preview=not args.no_preview)
            worlds.append(world)
        write_suite_index(args.suite, worlds, staging)
        replace_folder(staging, folder)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    log.info("wrote %d worlds to %s", len(worlds), folder)
    return 0


def _check_replaceable(folder: Path, force: bool) -> None:
    """Refuse to generate into ``folder`` unless it is new, empty, or a suite and ``force``."""
    if not folder.exists() or (folder.is_dir() and not any(folder.iterdir())):
        return
    if not (folder / SUITE_FILE).is_file():
        raise InputError(
            f"--suite {folder.name!r}: {folder} exists and is not a suite; not replaced"
        )
    if not force:
        raise InputError(
            f"--suite {folder.name!r}: {folder} already holds a suite; --force replaces it whole"
        )


def _targets(path: Path) -> tuple[list[Path], bool]:
    """World folders a resolved path names, and whether it is a suite."""
    if path.is_file() and path.name == WORLD_FILE:
        return [path.parent], False
    if (path / WORLD_FILE).is_file():
        return [path], False
    if (path / SUITE_FILE).is_file():
        index = read_suite_index(path)
        return [path / entry["id"] for entry in index["worlds"]], True
    raise InputError(f"{path}: neither a world (no {WORLD_FILE}) nor a suite (no {SUITE_FILE})")


def cmd_show(args: argparse.Namespace) -> int:
    """Print a world's or a suite's metrics; draw ``preview.png`` where it is missing."""
    folders, _ = _targets(resolve_suite(args.path))
    if args.sort is not None and args.sort not in (*METRIC_NAMES, "reference_length"):
        raise InputError(f"--sort {args.sort!r}: expected one of {', '.join(METRIC_NAMES)}")
    worlds = []
    for folder in folders:
        world = load_world(folder)
        if not (folder / PREVIEW_FILE).is_file():
            save_preview(world, folder / PREVIEW_FILE)
            log.info("drew %s", folder / PREVIEW_FILE)
        worlds.append(world)
    if args.sort is not None:
        key = args.sort

        def value(w: World) -> float:
            return w.reference_length if key == "reference_length" else w.metrics.get(key, math.nan)

        worlds.sort(key=value)
    print(format_table(worlds))
    return 0


def format_table(worlds: list[World]) -> str:
    """A plain-text table: one world per row, its seed, obstacle count, path length, metrics."""
    head = ["id", "seed", "diff", "n_obs", "ref_len", *(_SHORT[m] for m in METRIC_NAMES)]
    rows = [
        [
            w.id,
            str(w.seed),
            w.config.difficulty,
            str(len(w.obstacles)),
            f"{w.reference_length:.2f}",
            *(f"{w.metrics[m]:.3f}" if m in w.metrics else "-" for m in METRIC_NAMES),
        ]
        for w in worlds
    ]
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    lines = [
        "  ".join(c.ljust(wd) for c, wd in zip(r, widths, strict=True)).rstrip()
        for r in [head, *rows]
    ]
    return "\n".join(lines)


def check_world(folder: Path, xml_required: bool = True) -> World:
    """Validate one world folder.

    Checks that ``world.json`` loads, is in canonical form, that every obstacle lies inside the
    arena, that start and goal are clear, that the stored reference path is collision-free and
    reaches the goal, that its length matches, and that ``world.xml`` compiles with one geom per
    obstacle piece.

    Args:
        folder: The world's folder.
        xml_required: Without ``world.xml`` (a frozen suite ships none), compile the MJCF built
            in memory from ``world.json`` instead of failing.

    Raises:
        CheckFailedError: What failed, naming the file.
        FileFormatError: ``world.json`` is broken.
    """
    world = load_world(folder)
    jpath = folder / WORLD_FILE
    text = jpath.read_text(encoding="utf-8")
    if text != world_json(world):
        where = _first_difference(json.loads(text), json.loads(world_json(world)))
        where = where or ": in its layout or the spelling of a number"
        raise CheckFailedError(
            f"{jpath}: not in canonical form (rewritten by hand?){where}; `p3at worlds show` "
            "reads it as it loads"
        )
    cfg = world.config
    arena = shapely.box(*world.arena).buffer(1e-6)
    for i, obstacle in enumerate(world.obstacles):
        shape = shapely_footprint(obstacle)
        if not shape.is_valid:
            raise CheckFailedError(f"{jpath}: obstacles[{i}] has a self-intersecting outline")
        if not arena.contains(shape):
            raise CheckFailedError(f"{jpath}: obstacles[{i}] reaches outside the arena")
        for name, point in (("start", world.start[:2]), ("goal", world.goal)):
            d = shape.distance(shapely.Point(*point))
            if d < cfg.clearance - 1e-6:
                raise CheckFailedError(
                    f"{jpath}: {name} is {d:.3f} m from obstacles[{i}], under the clearance "
                    f"{cfg.clearance} m"
                )
    grid = occupancy(world)
    path = world.reference_path
    if len(path) < 2:
        raise CheckFailedError(f"{jpath}: no reference_path")
    if math.dist(path[0], world.start[:2]) > 1e-3 or math.dist(path[-1], world.goal) > 1e-3:
        raise CheckFailedError(f"{jpath}: reference_path does not join start to goal")
    for a, b in itertools.pairwise(path):
        if not grid.line_of_sight(a, b):
            raise CheckFailedError(f"{jpath}: reference_path segment {a} -> {b} hits an obstacle")
    if abs(path_length(path) - world.reference_length) > 1e-3:
        raise CheckFailedError(
            f"{jpath}: reference_length {world.reference_length} != path length "
            f"{path_length(path):.4f}"
        )
    if reference_path(world, grid) is None:
        raise CheckFailedError(f"{jpath}: A* finds no path from start to goal")
    xml = folder / XML_FILE
    if not xml.is_file() and xml_required:
        raise CheckFailedError(f"{xml}: missing")
    try:
        if xml.is_file():
            model = mujoco.MjModel.from_xml_path(str(xml))
        else:
            model = world_spec(world).compile()
    except ValueError as exc:
        raise CheckFailedError(f"{xml}: does not compile: {exc}") from None
    seen = set()
    for g in range(model.ngeom):
        idx = obstacle_index(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "")
        if idx is not None:
            seen.add(idx)
    if seen != set(range(len(world.obstacles))):
        raise CheckFailedError(
            f"{xml}: obstacle geoms {sorted(seen)} do not match {len(world.obstacles)} obstacles"
        )
    return world


def _first_difference(given: Any, canonical: Any, where: str = "") -> str:
    """Where a world file departs from its canonical form, as ``": field F = V, canonical W"``.

    Empty where only the layout (indentation, key order, number spelling) differs.
    """
    if isinstance(given, dict) and isinstance(canonical, dict):
        for key in sorted(given.keys() | canonical.keys()):
            name = f"{where}.{key}" if where else key
            if key not in canonical:
                return f": field {name!r} is not a world's"
            if key not in given:
                return f": field {name!r} is missing"
            found = _first_difference(given[key], canonical[key], name)
            if found:
                return found
        return ""
    if isinstance(given, list) and isinstance(canonical, list) and len(given) == len(canonical):
        for i, (a, b) in enumerate(zip(given, canonical, strict=True)):
            found = _first_difference(a, b, f"{where}[{i}]")
            if found:
                return found
        return ""
    if given != canonical:
        return f": field {where!r} = {given!r}, which loads as {canonical!r}"
    return ""


def cmd_check(args: argparse.Namespace) -> int:
    """Validate a world or every world of a suite; name every broken one, then exit 1.

    Each problem is one line on stderr (a frozen suite's manifest first, then each world, then
    the suite's index), and the command fails with their count. A frozen suite (one with
    ``manifest.json``) is checked against its manifest: every world's hash, none missing, none
    extra (:func:`p3at_mj.worlds.frozen.verify_manifest`).
    """
    path = resolve_suite(args.path)
    frozen = path.is_dir() and is_frozen(path)
    if args.regenerate and not frozen:
        raise InputError(f"--regenerate: {path} is not a frozen suite (no manifest.json)")
    problems: list[str] = []
    if frozen:
        _collect(problems, path, partial(verify_manifest, path, regenerate=args.regenerate))
    try:
        folders, is_suite = _targets(path)
    except FileFormatError as exc:
        raise CheckFailedError(_summary([*problems, str(exc)], path)) from None
    for folder in folders:
        if _collect(problems, folder, partial(check_world, folder, xml_required=not frozen)):
            log.debug("ok %s", folder)
    if is_suite and not problems:  # the index against the worlds it names (ids, seeds, metrics)
        _collect(problems, path, partial(load_suite, path))
    if problems:
        raise CheckFailedError(_summary(problems, path))
    what = " (manifest verified)" if frozen else ""
    print(f"ok: {len(folders)} world{'s' if len(folders) != 1 else ''} in {path}{what}")
    return 0


def _collect(problems: list[str], where: Path, check: Callable[[], object]) -> bool:
    """Run ``check``; add what it finds wrong to ``problems``. Whether it passed."""
    try:
        check()
    except (CheckFailedError, FileFormatError) as exc:
        problems.append(str(exc))
    except P3atError as exc:  # pragma: no cover - other input errors while checking
        problems.append(f"{where}: {exc}")
    else:
        return True
    return False


def _summary(problems: list[str], path: Path) -> str:
    """Print each problem on a line of its own; the one line the command then fails with."""
    for problem in problems:
        print(f"broken: {problem}", file=sys.stderr)
    return f"{len(problems)} problem{'s' if len(problems) != 1 else ''} in {path}"
