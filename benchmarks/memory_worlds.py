"""Which worlds need a memory, a map, or neither, and how each learned agent does on each kind.

Usage::

    python benchmarks/memory_worlds.py BENCH_FOLDER [--suite bench-hard ...]

BENCH_FOLDER is a benchmark that ran ``seen-map`` and ``scan-map`` as baselines (as the strong
agent's ablation does, ``benchmarks/reruns.md`` section 5).

Reads a benchmark's ``results/episodes.csv`` (one row per evaluated episode) and sorts every world
of a suite by the three planners that share one path-following rule
(``docs/ceiling.md``): ``scan-map`` (the present scan alone: what a reactive agent with that
rule reaches), ``seen-map`` (the map of everything its rays have hit: a perfect memory and its
pose) and ``map`` (the world's own map). A world is

- *reactive* when ``scan-map`` solves it,
- *memory* when ``seen-map`` solves it and ``scan-map`` does not,
- *map* when only ``map`` solves it,
- *none* when ``map`` fails too,

and each learned method's success (``best.pt`` and ``last.pt``, the mean over its seeds) is
printed per kind, with the worlds' count: where a learner falls short of the planners, and
whether it solves worlds the reactive planner cannot. A benchmark without ``scan-map`` has the
kinds *seen* (``seen-map`` solves it: a memory suffices, whether or not the present scan would),
*map* and *none*; one without ``seen-map`` or ``map`` is an error naming it.
"""

from __future__ import annotations

import argparse
import collections
import csv
import re
import sys
from pathlib import Path

PLANNERS = ("scan-map", "seen-map", "map")
REQUIRED = ("seen-map", "map")
KINDS = ("reactive", "memory", "map", "none")
KINDS_WITHOUT_SCAN = ("seen", "map", "none")
SEED_JOB = re.compile(r"^(?P<label>.+)-s(?P<seed>\d+)$")


def kind(solved: dict[str, bool]) -> str:
    """The kind of a world from which of :data:`PLANNERS` solve it (``scan-map`` may be absent)."""
    if solved.get("scan-map"):
        return "reactive"
    if solved["seen-map"]:
        return "memory" if "scan-map" in solved else "seen"
    return "map" if solved["map"] else "none"


COLUMNS = ("job", "suite", "world_id", "outcome")
"""The columns of ``episodes.csv`` the tables read (``checkpoint`` too where it has one)."""


def read(path: Path) -> list[dict[str, str]]:
    """The rows of an ``episodes.csv``.

    Raises:
        ValueError: A column of :data:`COLUMNS` is missing, or a row is shorter than the header.
    """
    with path.open(newline="") as f:
        reader = csv.DictReader(f)
        missing = [c for c in COLUMNS if c not in (reader.fieldnames or [])]
        if missing:
            raise ValueError(f"no column {', '.join(missing)} (header {reader.fieldnames})")
        rows = []
        for row in reader:
            if None in row.values():
                raise ValueError(f"line {reader.line_num} has fewer fields than the header")
            rows.append(row)
    return rows


def table(rows: list[dict[str, str]], suite: str) -> list[str]:
    """The markdown lines of one suite's table.

    Raises:
        ValueError: A planner of :data:`REQUIRED` has no episode on the suite.
    """
    on = [r for r in rows if r["suite"] == suite]
    planner = {
        p: {r["world_id"]: r["outcome"] == "success" for r in on if r["job"] == p} for p in PLANNERS
    }
    missing = [p for p in REQUIRED if not planner[p]]
    if missing:
        raise ValueError(f"{suite}: no episodes of {', '.join(missing)} in the benchmark")
    present = [p for p in PLANNERS if planner[p]]
    kind_names = KINDS if "scan-map" in present else KINDS_WITHOUT_SCAN
    worlds = sorted(planner["map"])
    kinds = {w: kind({p: planner[p].get(w, False) for p in present}) for w in worlds}
    count = collections.Counter(kinds.values())
    # method -> checkpoint -> kind -> [successes per seed]
    learned: dict[str, dict[str, dict[str, list[float]]]] = {}
    per_seed: dict[tuple[str, str, str], list[bool]] = collections.defaultdict(list)
    for r in on:
        match = SEED_JOB.match(r["job"])
        if match is None or r["world_id"] not in kinds:
            continue
        checkpoint = r.get("checkpoint") or "model"  # older benchmarks have no such column
        per_seed[(r["job"], checkpoint, kinds[r["world_id"]])].append(r["outcome"] == "success")
    for (job, checkpoint, k), outcomes in sorted(per_seed.items()):
        label = SEED_JOB.match(job).group("label")  # type: ignore[union-attr]
        rate = sum(outcomes) / len(outcomes)
        learned.setdefault(label, {}).setdefault(checkpoint, {}).setdefault(k, []).append(rate)
    head = "| method | checkpoint | " + " | ".join(f"{k} ({count[k]})" for k in kind_names)
    head += " | all |"
    lines = [f"### {suite}", "", head, "| --- | --- |" + " ---: |" * (len(kind_names) + 1)]
    for p in present:
        cells = [
            f"{100 * sum(planner[p][w] for w in worlds if kinds[w] == k) / max(count[k], 1):.1f}"
            for k in kind_names
        ]
        total = 100 * sum(planner[p].values()) / len(worlds)
        lines.append(f"| `{p}` | planner | " + " | ".join(cells) + f" | {total:.1f} |")
    for label, checkpoints in learned.items():
        for checkpoint, by_kind in sorted(checkpoints.items()):
            cells = []
            for k in kind_names:
                rates = by_kind.get(k)
                cells.append(f"{100 * sum(rates) / len(rates):.1f}" if rates else "-")
            seeds = max(len(v) for v in by_kind.values())
            weighted = sum(
                count[k] * sum(by_kind[k]) / len(by_kind[k]) for k in kind_names if k in by_kind
            )
            lines.append(
                f"| `{label}` ({seeds} seeds) | {checkpoint} | "
                + " | ".join(cells)
                + f" | {100 * weighted / len(worlds):.1f} |"
            )
    return lines


def main(argv: list[str] | None = None) -> int:
    """Print the tables; 2 with a one-line message on a missing file or planner."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("bench", type=Path, help="a benchmark directory (its results/)")
    parser.add_argument(
        "--suite", action="append", help="suites (default: every bench-* suite in it)"
    )
    args = parser.parse_args(argv)
    path = args.bench / "results" / "episodes.csv"
    if not path.is_file():
        print(
            f"memory_worlds: {path}: no such file (a benchmark's results/episodes.csv)",
            file=sys.stderr,
        )
        return 2
    try:
        rows = read(path)
        suites = args.suite or sorted({r["suite"] for r in rows if r["suite"].startswith("bench-")})
        for suite in suites:
            print("\n".join(table(rows, suite)), end="\n\n")
    except ValueError as error:
        print(f"memory_worlds: {path}: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
