"""The frozen benchmark suites ``bench-easy``, ``bench-medium``, ``bench-hard``.

Results are reported on these suites and on nothing else; the ``test-*`` suites stay the
development suites that presets are tuned on. Each frozen suite holds
:data:`~p3at_mj.worlds.seeds.BENCH_SUITE_SIZE` worlds from the seeds in
:data:`~p3at_mj.worlds.seeds.BENCH_SUITES` (from :data:`~p3at_mj.worlds.seeds.BENCH_SEED_BASE` up,
a range no training run and no tuning ever drew) and a ``manifest.json``: the generator (format)
version, the package version that built it, the first seed, the count, and every world's id, seed
and the SHA-256 of its ``world.json``.

Only ``world.json``, ``suite.json`` and ``manifest.json`` are shipped: the MJCF of a world is
built from ``world.json`` in memory when it is loaded (:func:`~p3at_mj.worlds.mjcf.world_spec`),
and previews are drawn on demand by ``p3at worlds show``, so 600 worlds cost about 5 MB instead of
about 90 MB. :func:`verify_manifest` (run by ``p3at worlds check``) fails on a missing, changed or
extra world, naming the file; ``p3at worlds check --regenerate`` also regenerates every world from
its seed and compares the bytes.

Rebuild with ``python -m p3at_mj.worlds.frozen [OUT]`` (default ``assets/worlds``); the files are
byte-identical as long as the generator's :data:`~p3at_mj.worlds.world.FORMAT_VERSION` is.
"""

from __future__ import annotations

import hashlib
import json
import logging
import sys
from pathlib import Path
from typing import Any

from p3at_mj.errors import CheckFailedError, FileFormatError, InputError
from p3at_mj.worlds.generator import generate
from p3at_mj.worlds.io import SUITE_FILE, WORLD_FILE, read_json, save_suite, world_json
from p3at_mj.worlds.seeds import BENCH_SUITE_SIZE, BENCH_SUITES
from p3at_mj.worlds.world import FORMAT_VERSION, World

log = logging.getLogger(__name__)

MANIFEST_FILE = "manifest.json"
"""The manifest of a frozen suite, beside its ``suite.json``."""


def sha256_file(path: Path) -> str:
    """The hex SHA-256 of a file's bytes."""
    return hashlib.sha256(path.read_bytes()).hexdigest()


def bench_worlds(name: str, count: int = BENCH_SUITE_SIZE) -> list[World]:
    """Generate the worlds of a frozen suite from its seeds.

    Args:
        name: ``bench-easy``, ``bench-medium`` or ``bench-hard``.
        count: Worlds to generate (the shipped suites hold :data:`BENCH_SUITE_SIZE`).

    Raises:
        InputError: Unknown suite name or a count below 1.
    """
    if name not in BENCH_SUITES:
        raise InputError(
            f"unknown benchmark suite {name!r}; expected one of {sorted(BENCH_SUITES)}"
        )
    if count < 1:
        raise InputError(f"count {count}: expected at least 1")
    difficulty, first = BENCH_SUITES[name]
    return [
        generate(difficulty, first + k, world_id=f"{difficulty}-{first + k:07d}")
        for k in range(count)
    ]


def manifest(name: str, folder: Path, worlds: list[World]) -> dict[str, Any]:
    """The manifest of a suite whose files are already written in ``folder``."""
    from p3at_mj import __version__

    difficulty, first = BENCH_SUITES.get(name, (worlds[0].config.difficulty, worlds[0].seed))
    return {
        "name": name,
        "difficulty": difficulty,
        "generator_version": FORMAT_VERSION,
        "package_version": __version__,
        "first_seed": first,
        "count": len(worlds),
        "suite_sha256": sha256_file(folder / SUITE_FILE),
        "worlds": [
            {"id": w.id, "seed": w.seed, "sha256": sha256_file(folder / w.id / WORLD_FILE)}
            for w in worlds
        ],
    }


def build_frozen(name: str, out: str | Path, count: int = BENCH_SUITE_SIZE) -> Path:
    """Write a frozen suite: ``world.json`` per world, ``suite.json`` and ``manifest.json``.

    Returns:
        The suite folder ``out/name``.
    """
    folder = Path(out) / name
    worlds = bench_worlds(name, count)
    save_suite(name, worlds, folder, xml=False, preview=False)
    text = json.dumps(manifest(name, folder, worlds), indent=2, sort_keys=True) + "\n"
    (folder / MANIFEST_FILE).write_text(text, encoding="utf-8")
    return folder


def _manifest_entries(path: Path, data: Any) -> list[dict[str, Any]]:
    """The validated ``worlds`` list of a manifest."""
    if not isinstance(data, dict):
        raise FileFormatError(path, "<root>", type(data).__name__, "expected a JSON object")
    if data.get("generator_version") != FORMAT_VERSION:
        raise FileFormatError(
            path,
            "generator_version",
            data.get("generator_version"),
            f"this p3at-mj generates version {FORMAT_VERSION}",
        )
    entries = data.get("worlds")
    if not isinstance(entries, list) or len(entries) != data.get("count"):
        raise FileFormatError(path, "count", data.get("count"), "does not match the worlds listed")
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict) or not all(k in entry for k in ("id", "seed", "sha256")):
            raise FileFormatError(path, f"worlds[{i}]", entry, "expected id, seed and sha256")
    return entries


def verify_manifest(folder: str | Path, regenerate: bool = False) -> int:
    """Check a frozen suite's files against its manifest.

    Args:
        folder: The suite folder.
        regenerate: Also regenerate every world from its seed and compare the bytes.

    Returns:
        The number of worlds checked.

    Raises:
        CheckFailedError: A world is missing, changed, extra, out of order in ``suite.json``, or
            (with ``regenerate``) no longer what its seed generates; the message names the file.
        FileFormatError: The manifest itself is broken.
    """
    folder = Path(folder)
    path = folder / MANIFEST_FILE
    data = read_json(path)
    entries = _manifest_entries(path, data)
    suite_path = folder / SUITE_FILE
    if not suite_path.is_file():
        raise CheckFailedError(f"{suite_path}: missing (listed in {path})")
    if sha256_file(suite_path) != data.get("suite_sha256"):
        raise CheckFailedError(f"{suite_path}: changed since {path} was written (hash differs)")
    for entry in entries:
        wpath = folder / entry["id"] / WORLD_FILE
        if not wpath.is_file():
            raise CheckFailedError(f"{wpath}: missing (listed in {path})")
        if sha256_file(wpath) != entry["sha256"]:
            raise CheckFailedError(f"{wpath}: changed since {path} was written (hash differs)")
        if regenerate:
            again = generate(data["difficulty"], entry["seed"], world_id=entry["id"])
            if world_json(again) != wpath.read_text(encoding="utf-8"):
                raise CheckFailedError(
                    f"{wpath}: seed {entry['seed']} no longer generates this world (the generator "
                    f"changed without bumping FORMAT_VERSION {FORMAT_VERSION})"
                )
    listed = {e["id"] for e in entries}
    extra = sorted(p.name for p in folder.iterdir() if p.is_dir() and p.name not in listed)
    if extra:
        raise CheckFailedError(f"{folder}: world folders not in {path}: {', '.join(extra)}")
    return len(entries)


def suite_digest(folder: str | Path) -> str | None:
    """The SHA-256 that names a frozen suite's content, as a benchmark records it.

    It is the hash of the manifest's ``suite_sha256`` and its ``worlds`` (every world's id, seed
    and file hash) as canonical JSON, so it changes when any world or the suite's index changes
    and not when only the package version that wrote the manifest does.

    Args:
        folder: A suite folder.

    Returns:
        The hex digest, or None for a folder without a manifest (not a frozen suite).

    Raises:
        FileFormatError: The manifest is broken.
    """
    path = Path(folder) / MANIFEST_FILE
    if not path.is_file():
        return None
    data = read_json(path)
    entries = _manifest_entries(path, data)
    content = {"suite_sha256": data.get("suite_sha256"), "worlds": entries}
    return hashlib.sha256(json.dumps(content, sort_keys=True).encode("utf-8")).hexdigest()


def is_frozen(folder: str | Path) -> bool:
    """Whether a suite folder carries a manifest (a frozen suite)."""
    return (Path(folder) / MANIFEST_FILE).is_file()


def build_all(out: str | Path) -> list[Path]:
    """Write every frozen suite into ``out``."""
    folders = []
    for name in BENCH_SUITES:
        log.info("building %s", name)
        folders.append(build_frozen(name, out))
    return folders


if __name__ == "__main__":  # pragma: no cover
    from p3at_mj.worlds.suites import rebuild_main

    sys.exit(rebuild_main("p3at_mj.worlds.frozen", "Rebuild the frozen bench suites.", build_all))
