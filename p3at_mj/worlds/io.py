"""World and suite files.

A world lives in a folder ``<suite>/<id>/`` with ``world.json`` (the :class:`World`), ``world.xml``
(its MJCF, meshes in ``meshes/``) and ``preview.png``. A suite folder holds the worlds and
``suite.json``: the suite's name, format version and, per world, its id, seed, difficulty,
reference length and metrics.

``world.json`` is written with sorted keys, two-space indentation and a final newline, so the
same world always gives the same bytes.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from p3at_mj import WORLDS_DIR
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.worlds.mjcf import write_world_xml
from p3at_mj.worlds.preview import save_preview
from p3at_mj.worlds.world import FORMAT_VERSION, World

WORLD_FILE = "world.json"
SUITE_FILE = "suite.json"
XML_FILE = "world.xml"
PREVIEW_FILE = "preview.png"


def world_json(world: World) -> str:
    """The canonical text of ``world.json``."""
    return json.dumps(world.to_dict(), indent=2, sort_keys=True) + "\n"


def read_json(path: str | Path) -> Any:
    """Read a JSON file, naming the file (and line) of any problem.

    Raises:
        FileFormatError: The file is missing, unreadable or not valid JSON.
    """
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileFormatError(p, "<file>", None, "no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise FileFormatError(p, "<file>", None, f"cannot read: {exc}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        problem = f"invalid JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        if exc.pos >= len(text.rstrip()):
            problem += " (the file looks truncated)"
        raise FileFormatError(p, "<json>", None, problem) from None


def save_world(world: World, directory: str | Path, xml: bool = True, preview: bool = True) -> Path:
    """Write a world's folder: ``world.json`` and optionally ``world.xml`` and ``preview.png``.

    Args:
        world: The world.
        directory: The world's folder (created if needed).
        xml: Also write ``world.xml`` and ``meshes/``.
        preview: Also draw ``preview.png``.

    Returns:
        The folder.
    """
    out = Path(directory)
    out.mkdir(parents=True, exist_ok=True)
    (out / WORLD_FILE).write_text(world_json(world), encoding="utf-8")
    if xml:
        write_world_xml(world, out)
    if preview:
        save_preview(world, out / PREVIEW_FILE)
    return out


def load_world(path: str | Path) -> World:
    """Load and validate a world.

    Args:
        path: A world folder or its ``world.json``.

    Returns:
        The world.

    Raises:
        FileFormatError: The file is missing, not JSON, or a field has a bad value; the message
            names the file, the field and the value.
    """
    p = Path(path)
    if p.is_dir():
        p = p / WORLD_FILE
    return World.from_dict(read_json(p), source=p)


def suite_index(name: str, worlds: Iterable[World]) -> dict[str, Any]:
    """The content of ``suite.json`` for a list of worlds."""
    return {
        "name": name,
        "version": FORMAT_VERSION,
        "worlds": [
            {
                "id": w.id,
                "seed": w.seed,
                "difficulty": w.config.difficulty,
                "reference_length": w.reference_length,
                "metrics": dict(w.metrics),
            }
            for w in worlds
        ],
    }


def save_suite(
    name: str, worlds: list[World], directory: str | Path, xml: bool = True, preview: bool = True
) -> Path:
    """Write a suite: every world in ``<directory>/<id>/`` and ``<directory>/suite.json``.

    Args:
        name: The suite's name.
        worlds: The worlds; their ids must be unique.
        directory: The suite's folder.
        xml: Write each world's MJCF.
        preview: Draw each world's preview.

    Returns:
        The suite folder.
    """
    out = Path(directory)
    ids = [w.id for w in worlds]
    if len(set(ids)) != len(ids):
        raise ValueError("world ids in a suite must be unique")
    for world in worlds:
        save_world(world, out / world.id, xml=xml, preview=preview)
    write_suite_index(name, worlds, out)
    return out


def write_suite_index(name: str, worlds: Iterable[World], directory: str | Path) -> Path:
    """Write ``suite.json`` for worlds already saved in ``directory``."""
    path = Path(directory) / SUITE_FILE
    path.parent.mkdir(parents=True, exist_ok=True)
    text = json.dumps(suite_index(name, worlds), indent=2, sort_keys=True) + "\n"
    path.write_text(text, encoding="utf-8")
    return path


def read_suite_index(directory: str | Path) -> dict[str, Any]:
    """Read and validate ``suite.json``.

    Raises:
        FileFormatError: Missing file, bad JSON or a bad field.
    """
    path = Path(directory) / SUITE_FILE
    data = read_json(path)
    if not isinstance(data, dict):
        raise FileFormatError(path, "<root>", type(data).__name__, "expected a JSON object")
    if data.get("version") != FORMAT_VERSION:
        raise FileFormatError(
            path, "version", data.get("version"), f"this p3at-mj reads version {FORMAT_VERSION}"
        )
    if not isinstance(data.get("name"), str):
        raise FileFormatError(path, "name", data.get("name"), "expected a string")
    entries = data.get("worlds")
    if not isinstance(entries, list):
        raise FileFormatError(path, "worlds", entries, "expected a list")
    if not entries:
        raise FileFormatError(path, "worlds", entries, "a suite holds at least one world")
    seen: set[str] = set()
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict) or not isinstance(entry.get("id"), str):
            raise FileFormatError(path, f"worlds[{i}].id", entry, "expected an object with an id")
        wid = entry["id"]
        if wid in ("", ".", "..") or Path(wid).name != wid or "\\" in wid:
            raise FileFormatError(path, f"worlds[{i}].id", wid, "must name a folder of the suite")
        if wid in seen:
            raise FileFormatError(path, f"worlds[{i}].id", wid, "names a world given before")
        seen.add(wid)
        seed = entry.get("seed")
        if isinstance(seed, bool) or not isinstance(seed, int):
            raise FileFormatError(path, f"worlds[{i}].seed", seed, "expected an integer")
    return data


def resolve_suite(source: str | Path) -> Path:
    """The suite or world a path or the name of a shipped suite names.

    The one lookup of a suite name or path: ``NavEnv(world=...)``, ``p3at eval --suite``,
    ``p3at worlds show`` / ``check`` and the benchmark all come through it. An existing path wins
    over a shipped suite of the same name.

    Args:
        source: A suite folder, a world folder, a ``world.json``, or the name of a shipped suite
            (``test-medium``, ``paper``).

    Returns:
        The existing path: ``source`` itself, or the shipped suite's folder.

    Raises:
        InputError: Neither an existing path nor a shipped suite (the message lists those).
    """
    path = Path(source)
    if path.exists():
        return path
    shipped = WORLDS_DIR / str(source)
    if str(source) and (shipped / SUITE_FILE).is_file():
        return shipped
    names = sorted(p.name for p in WORLDS_DIR.iterdir() if (p / SUITE_FILE).is_file())
    raise InputError(
        f"no suite at {str(source)!r}: neither a path nor a shipped suite ({', '.join(names)})"
    )


def load_worlds(source: World | Sequence[World] | str | Path | None) -> list[World]:
    """The worlds a source names: a world, worlds, a world or suite path, a shipped suite name.

    The one reading of NavEnv's ``world`` argument and of every ``--suite`` option.

    Returns:
        The worlds (empty for None: procedural worlds).

    Raises:
        InputError: A path that does not exist and is no shipped suite, or an empty list.
        FileFormatError: A world or suite file is broken.
    """
    if source is None:
        return []
    if isinstance(source, World):
        return [source]
    if isinstance(source, str | Path):
        path = resolve_suite(source)
        if path.is_dir() and (path / SUITE_FILE).exists():
            return list(load_suite(path))
        return [load_world(path)]
    worlds = list(source)
    if not worlds or not all(isinstance(w, World) for w in worlds):
        raise InputError("world must be a World, a non-empty list of Worlds, a path or a suite")
    return worlds


def load_suite(name_or_path: str | Path) -> list[World]:
    """Load every world of a suite, in the order of ``suite.json``.

    Args:
        name_or_path: The suite's folder or the name of a shipped suite.

    Returns:
        The worlds.

    Raises:
        InputError: Neither a path nor a shipped suite.
        FileFormatError: A file is broken (``suite.json`` missing included), or a world's id or
            seed disagrees with ``suite.json``.
    """
    folder = resolve_suite(name_or_path)
    index = read_suite_index(folder)
    worlds = []
    for i, entry in enumerate(index["worlds"]):
        world = load_world(folder / entry["id"])
        expected = suite_index(index["name"], [world])["worlds"][0]
        for key, value in expected.items():
            if key in entry and entry[key] != value:
                field, given = f"worlds[{i}].{key}", entry[key]
                if isinstance(given, dict) and isinstance(value, dict):  # name the metric
                    name = min(
                        k for k in given.keys() | value.keys() if given.get(k) != value.get(k)
                    )
                    field, given, value = f"{field}.{name}", given.get(name), value.get(name)
                raise FileFormatError(
                    folder / SUITE_FILE,
                    field,
                    given,
                    f"disagrees with {entry['id']}/{WORLD_FILE} ({value!r})",
                )
        worlds.append(world)
    return worlds
