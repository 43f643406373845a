"""The failure analysis as a report: its tables, a gallery of typical failures, ``p3at failures``.

:mod:`p3at_mj_train.failures` reads and classifies the episodes of evaluation logs; this module
turns the rows into the markdown tables of ``docs/failures.md`` (:func:`markdown_tables`), picks
typical failures (:func:`typical`) and draws each from above (:func:`draw_failure`: the world's
obstacles, the A* reference path, the driven path, start, goal and the end point), and
:func:`run` is the command ``p3at failures LOG... --out DIR [--gallery N]``.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np

from p3at_mj.errors import InputError
from p3at_mj.recording.reader import refuse_repeated_files
from p3at_mj.worlds.world import World
from p3at_mj_train.failures import (
    COLLISION_TARGETS,
    EVALUATION_LOGS,
    TIMEOUT_KINDS,
    Analysis,
    Trace,
    analyse_log,
    log_labels,
)

BEARING_BINS: tuple[tuple[str, float], ...] = (
    ("ahead (<= 30 deg)", 30.0),
    ("front side (30-90 deg)", 90.0),
    ("side or rear (> 90 deg)", 180.0),
)
"""Bins of a collision's bearing from the heading, by the absolute bearing's upper edge."""


TORTUOSITY_BINS: tuple[float, ...] = (1.05, 1.2, 1.5)
"""Upper edges of the tortuosity bins of the tables (the last bin is open)."""


def tortuosity_bin(value: float) -> str:
    """The label of the :data:`TORTUOSITY_BINS` bin that holds a tortuosity."""
    low = 1.0
    for edge in TORTUOSITY_BINS:
        if value < edge:
            return f"{low:.2f}-{edge:.2f}"
        low = edge
    return f">= {low:.2f}"


def _pct(count: int, total: int) -> str:
    return f"{100.0 * count / total:.1f}%" if total else "-"


def _median(values: Iterable[float]) -> str:
    kept = [v for v in values if math.isfinite(v)]
    return f"{float(np.median(kept)):.2f}" if kept else "-"


def markdown_tables(rows: Sequence[Analysis]) -> str:
    """The tables of ``docs/failures.md`` for the rows of one or more logs.

    Args:
        rows: :func:`analyse` rows.

    Returns:
        Markdown: outcomes per log, collisions by target and bearing, timeouts by kind, the
        goal distance at the end per failure, and outcomes by the world's tortuosity.
    """
    out: list[str] = []
    total = len(rows)
    failures = [r for r in rows if r.outcome != "success"]
    out += ["### Outcomes per log", "", "| log | episodes | success | collision | timeout |"]
    out += ["| --- | ---: | ---: | ---: | ---: |"]
    for source in sorted({r.source for r in rows}):
        mine = [r for r in rows if r.source == source]
        counts = Counter(r.outcome for r in mine)
        out.append(
            f"| {source} | {len(mine)} | "
            + " | ".join(_pct(counts[o], len(mine)) for o in ("success", "collision", "timeout"))
            + " |"
        )
    counts = Counter(r.outcome for r in rows)
    out.append(
        f"| all | {total} | "
        + " | ".join(_pct(counts[o], total) for o in ("success", "collision", "timeout"))
        + " |"
    )
    collisions = [r for r in failures if r.outcome == "collision"]
    out += ["", "### Collisions: against what, at what bearing from the heading", ""]
    out += ["| hit | collisions | share | " + " | ".join(n for n, _ in BEARING_BINS) + " |"]
    out += ["| --- | ---: | ---: |" + " ---: |" * len(BEARING_BINS)]
    for target in COLLISION_TARGETS:
        mine = [r for r in collisions if r.hit == target]
        if not mine:
            continue
        bins = Counter(_bearing_bin(r.hit_bearing_deg) for r in mine)
        out.append(
            f"| {target} | {len(mine)} | {_pct(len(mine), len(collisions))} | "
            + " | ".join(str(bins[n]) for n, _ in BEARING_BINS)
            + " |"
        )
    timeouts = [r for r in failures if r.outcome == "timeout"]
    out += ["", "### Timeouts: circling or not", ""]
    out += [
        "| kind | timeouts | share | median radius of the last half (m) | median revisits "
        "| median covered area (m^2) |"
    ]
    out += ["| --- | ---: | ---: | ---: | ---: | ---: |"]
    for kind in TIMEOUT_KINDS:
        mine = [r for r in timeouts if r.failure == f"timeout: {kind}"]
        if mine:
            out.append(
                f"| {kind} | {len(mine)} | {_pct(len(mine), len(timeouts))} | "
                f"{_median(r.late_radius for r in mine)} | "
                f"{_median(r.revisit_fraction for r in mine)} | "
                f"{_median(r.covered_area for r in mine)} |"
            )
    out += ["", "### How far from the goal failures end", ""]
    out += ["| failure | episodes | median end distance (m) | median start distance (m) |"]
    out += ["| --- | ---: | ---: | ---: |"]
    for name, n in Counter(r.failure for r in failures).most_common():
        mine = [r for r in failures if r.failure == name]
        out.append(
            f"| {name} | {n} | {_median(r.end_distance for r in mine)} | "
            f"{_median(r.start_distance for r in mine)} |"
        )
    out += ["", "### Outcomes against the world's tortuosity (A* length / straight line)", ""]
    out += ["| tortuosity | episodes | success | collision | timeout |"]
    out += ["| --- | ---: | ---: | ---: | ---: |"]
    labels = [tortuosity_bin(e - 1e-9) for e in TORTUOSITY_BINS] + [tortuosity_bin(math.inf)]
    for label in labels:
        mine = [r for r in rows if tortuosity_bin(r.tortuosity) == label]
        c = Counter(r.outcome for r in mine)
        out.append(
            f"| {label} | {len(mine)} | "
            + " | ".join(_pct(c[o], len(mine)) for o in ("success", "collision", "timeout"))
            + " |"
        )
    return "\n".join(out) + "\n"


def _bearing_bin(bearing: float | None) -> str:
    value = abs(bearing) if bearing is not None else 180.0
    for name, edge in BEARING_BINS:
        if value <= edge:
            return name
    return BEARING_BINS[-1][0]


def typical(
    episodes: Sequence[tuple[Analysis, Trace, World]], count: int
) -> list[tuple[Analysis, Trace, World]]:
    """Typical failures: one of each failure class, the most common classes first.

    Within a class the episode picked is the one whose end distance is the class's median
    (the first such in log order), so the picture shows neither the luckiest nor the worst case.

    Args:
        episodes: ``(row, episode, world)`` triples (:func:`~p3at_mj_train.failures.analyse_log`).
        count: Most pictures.

    Returns:
        Up to ``count`` triples.
    """
    failed = [e for e in episodes if e[0].outcome != "success"]
    picked = []
    for name, _ in Counter(e[0].failure for e in failed).most_common(count):
        mine = [e for e in failed if e[0].failure == name]
        distances = [e[0].end_distance for e in mine]
        middle = float(np.median(distances))
        picked.append(min(mine, key=lambda e: abs(e[0].end_distance - middle)))
    return picked


def draw_failure(world: World, trace: Trace, row: Analysis, path: str | Path) -> Path:
    """Draw one episode from above into a PNG file.

    Args:
        world: Its world.
        trace: The episode.
        row: Its analysis (the title names the failure).
        path: The PNG file (its folder is made).

    Returns:
        The path written.
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    from matplotlib.figure import Figure

    from p3at_mj.worlds.preview import draw_world

    fig = Figure(figsize=(6, 6), dpi=80)
    ax = fig.add_subplot(1, 1, 1)
    draw_world(ax, world)
    ax.plot(trace.xy[:, 0], trace.xy[:, 1], "-", color="#ff7f0e", lw=1.2, label="driven")
    x, y, yaw = row.end
    ax.plot([x], [y], "X", color="black", ms=10, label=f"end ({row.end_distance:.1f} m to go)")
    ax.arrow(x, y, 0.5 * math.cos(yaw), 0.5 * math.sin(yaw), width=0.05, color="black")
    ax.set_title(f"{world.id}: {row.failure}\n{row.source}, tortuosity {row.tortuosity:.2f}")
    ax.legend(loc="upper right", fontsize=7, framealpha=0.6)
    fig.tight_layout()
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    return out


def run(logs: Sequence[str], out: str, gallery: int = 0) -> list[Analysis]:
    """``p3at failures``: analyse logs, write ``failures.json``, ``failures.md`` and a gallery.

    Args:
        logs: MCAP files from ``p3at eval --mcap``.
        out: The folder to write into (made if missing).
        gallery: Pictures of typical failures to draw into ``out/gallery`` (0: none): one per
            failure class, most common first (:func:`typical`).

    Returns:
        Every episode's row.

    Raises:
        InputError: No log given, a file is missing, a folder or given twice, no log holds an
            ended episode, or a bad count.
        FileFormatError: A file is not an evaluation log (:func:`~p3at_mj_train.failures.read_log`).
    """
    if not logs:
        raise InputError("p3at failures needs at least one MCAP log")
    if gallery < 0:
        raise InputError(f"--gallery must be >= 0, got {gallery}")
    refuse_repeated_files(logs)
    labels = log_labels(logs)
    episodes = [
        item for path, label in zip(logs, labels, strict=True) for item in analyse_log(path, label)
    ]
    rows = [row for row, _, _ in episodes]
    if not rows:
        raise InputError(
            f"{', '.join(map(str, logs))}: no evaluation episode (none ended in "
            f"{'it' if len(logs) == 1 else 'them'}); p3at failures reads {EVALUATION_LOGS}"
        )
    folder = Path(out)
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "failures.json").write_text(json.dumps([r.to_dict() for r in rows], indent=1) + "\n")
    (folder / "failures.md").write_text(markdown_tables(rows))
    for row, trace, world in typical(episodes, gallery):
        name = f"{row.failure.replace(': ', '-').replace(' ', '-')}-{row.world_id}.png"
        draw_failure(world, trace, row, folder / "gallery" / name)
    return rows


__all__ = ["BEARING_BINS", "TORTUOSITY_BINS", "draw_failure", "markdown_tables", "run", "typical"]
