"""Why episodes fail: read an evaluation's MCAP log back and classify every failed episode.

``p3at eval RUN --suite S --mcap FILE`` records every episode (the world as an attachment, the
pose after each step on ``/step``, the outcome on ``/episode``). :func:`read_log` turns such a
file into one :class:`Trace` per episode and the worlds they ran in; :func:`analyse` measures an
episode against its world, and :func:`failure_class` names what went wrong:

* a **collision** is put on the thing nearest the robot's centre at its last pose: the arena
  wall, an inner wall (``role == "wall"``), or an obstacle by shape (box, cylinder, convex or
  concave polygon), with the bearing of that nearest point from the robot's heading (0 straight
  ahead, positive to the left);
* a **timeout** circles when the last half of its path stays within :data:`CIRCLING_RADIUS` of
  one point; it circles *in a pocket* when that place is closed on half its sides or more
  (:data:`POCKET_ENCLOSURE` of :data:`ENCLOSURE_RAYS` rays from the centroid meet an obstacle or
  wall within :data:`ENCLOSURE_RADIUS`), else *in the open*; any other timeout is one
  *elsewhere* (a long slow way round, wandering).

Every episode also carries its world's tortuosity, the A* reference length over the straight
start-goal distance, and the goal distance at its end. :mod:`p3at_mj_train.failure_report`
turns the rows of one or more logs into tables and pictures (``p3at failures``).
"""

from __future__ import annotations

import itertools
import json
import logging
import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from foxglove_schemas_protobuf.Log_pb2 import Log
from mcap.records import Attachment, Channel, Message, Metadata
from numpy.typing import NDArray

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording.reader import ends_with_magic, walk_records
from p3at_mj.recording.schemas import (
    TOPIC_EPISODE,
    TOPIC_STEP,
    TOPIC_TRAIN,
    TOPIC_VALIDATION,
    parse_tokens,
)
from p3at_mj.trajectory import wrap_angle
from p3at_mj.worlds.geometry import is_convex, shapely_footprint, world_outline
from p3at_mj.worlds.grid import Grid, occupancy
from p3at_mj.worlds.world import Obstacle, World

log = logging.getLogger(__name__)

CELL = 0.5
"""Side (m) of the cells in which revisits and the covered area are counted."""

CIRCLING_RADIUS = 2.0
"""A timeout circles when the last half of its path stays within this distance (m) of that half's
centroid: at the presets' 0.8 m/s and 250 decisions of 0.2 s the last half drives 20 m."""

ENCLOSURE_RAYS = 32
"""Rays cast from the centre of an episode's last half to measure how closed its place is."""

ENCLOSURE_RADIUS = 2.5
"""Reach (m) of those rays: an obstacle within it closes that direction."""

POCKET_ENCLOSURE = 0.5
"""Fraction of closed directions from which a circling timeout is one in a pocket."""

COLLISION_TARGETS: tuple[str, ...] = (
    "arena wall",
    "inner wall",
    "box",
    "cylinder",
    "convex polygon",
    "concave polygon",
)
"""What a collision can be put on, in table order."""

EVALUATION_LOGS = "evaluation logs (the MCAP files p3at eval --mcap writes)"
"""What ``p3at failures`` reads, for its messages."""

TRAINING_MARKS: tuple[tuple[str, str], ...] = (
    ("metadata", "config"),
    ("topic", TOPIC_TRAIN),
    ("topic", TOPIC_VALIDATION),
)
"""What only a training log (``p3at train``'s ``train.mcap``) holds: its run's ``config``
metadata record and the ``/train`` and ``/validation`` channels. Its recorded training and
validation episodes are not an evaluation's."""

TIMEOUT_KINDS: tuple[str, ...] = ("pocket", "open", "elsewhere")
"""How a timeout can have spent its time: circling in a pocket, circling in the open, or not
circling."""


@dataclass
class Trace:
    """One recorded episode.

    Attributes:
        episode: Its number in the log.
        world_id: The world it ran in.
        outcome: ``success``, ``collision``, ``timeout`` (or what the log says).
        xy: The driven path ``(N + 1, 2)``: the start, then the pose after each step.
        yaw: The heading at each of those poses (rad).
        distance: The goal distance after the last step (m); NaN with no step.
    """

    episode: int
    world_id: str
    outcome: str
    xy: NDArray[np.float64]
    yaw: NDArray[np.float64]
    distance: float

    @property
    def steps(self) -> int:
        """Control steps taken."""
        return len(self.xy) - 1


@dataclass
class Analysis:
    """An episode measured against its world (one row of ``failures.json``).

    Attributes:
        source: The log it came from (its stem, or its last folders where stems repeat).
        episode: Its number in that log.
        world_id: Its world.
        outcome: How it ended.
        failure: :func:`failure_class`'s name for it (``success`` for a success).
        steps: Control steps taken.
        start_distance: Straight start-goal distance (m).
        end_distance: Goal distance at the end (m).
        tortuosity: The world's A* reference length over the straight start-goal distance.
        hit: For a collision, what it hit (one of :data:`COLLISION_TARGETS`); else None.
        hit_bearing_deg: The bearing of the nearest point of what it hit from the heading (deg,
            positive to the left); None unless a collision.
        revisit_fraction: Fraction of steps that re-entered a :data:`CELL` cell left earlier.
        late_radius: The largest distance of the last half of the path from its centroid (m).
        covered_area: Area of the distinct cells visited (m^2).
        enclosure: Fraction of closed directions around the centre of the episode's last half.
        end: The last pose ``(x, y, yaw)``.
    """

    source: str
    episode: int
    world_id: str
    outcome: str
    failure: str
    steps: int
    start_distance: float
    end_distance: float
    tortuosity: float
    hit: str | None
    hit_bearing_deg: float | None
    revisit_fraction: float
    late_radius: float
    covered_area: float
    enclosure: float
    end: tuple[float, float, float]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        data = asdict(self)
        data["end"] = list(self.end)
        return data


def read_log(path: str | Path) -> tuple[list[Trace], dict[str, World]]:
    """The episodes of an evaluation's MCAP log and the worlds they ran in.

    A log cut short (its writer killed) or damaged is read up to its last readable record, as
    ``p3at log`` reads it: the episodes that ended before the cut are returned, with a warning
    that names the file and what stopped the reading. A damaged log (closed by its writer) in
    which no episode ended before the damage is refused, as is a training log (see
    :data:`TRAINING_MARKS`): its episodes are not an evaluation's.

    Args:
        path: The file ``p3at eval --mcap`` wrote.

    Returns:
        The ended episodes in order, and world id -> world (from the file's attachments).

    Raises:
        InputError: No such file, or a folder.
        FileFormatError: Not an MCAP file, not a p3at log, a training log, damaged before any
            episode ended, or an episode's world is not attached.
    """
    file = Path(path)
    if file.is_dir():
        raise InputError(f"{file}: is a folder, not an MCAP file")
    if not file.is_file():
        raise InputError(f"no MCAP log at {file}")
    worlds: dict[str, World] = {}
    steps: dict[int, list[dict[str, Any]]] = {}
    ends: list[dict[str, str]] = []
    topics: dict[int, str] = {}

    def handle(record: object, _read: int) -> None:
        if isinstance(record, (Channel, Metadata)):
            field = "topic" if isinstance(record, Channel) else "metadata"
            value = record.topic if isinstance(record, Channel) else record.name
            if (field, value) in TRAINING_MARKS:
                raise FileFormatError(
                    file,
                    field,
                    value,
                    f"a training log (p3at train), not one of the {EVALUATION_LOGS}",
                )
        if isinstance(record, Channel):
            topics[record.id] = record.topic
        elif isinstance(record, Attachment) and record.name.endswith("/world.json"):
            world = World.from_dict(json.loads(record.data), f"{file}:{record.name}")
            worlds[world.id] = world
        elif isinstance(record, Message):
            topic = topics.get(record.channel_id)
            if topic == TOPIC_STEP:
                row = json.loads(record.data)
                steps.setdefault(int(row["episode"]), []).append(row)
            elif topic == TOPIC_EPISODE:
                kind, fields = parse_tokens(_log_text(record.data))
                if kind == "end":
                    ends.append(fields)

    try:
        with file.open("rb") as f:
            problem = walk_records(file, f, handle)
            closed = problem is not None and ends_with_magic(f)
    except FileFormatError:
        raise
    except (ValueError, KeyError) as exc:
        raise FileFormatError(
            file, "records", type(exc).__name__, f"not a p3at log: {exc}"
        ) from None
    if closed and not ends:
        raise FileFormatError(
            file,
            "record before the first episode's end",
            problem,
            "corrupt MCAP file (closed, but damaged): no episode could be read",
        )
    if problem is not None:
        log.warning(
            "%s: read up to a record it could not read (%s: cut short or damaged); %d ended "
            "episodes before it",
            file,
            problem,
            len(ends),
        )
    traces = []
    for fields in ends:
        index = int(fields.get("episode", -1))
        wid = fields.get("world", "")
        if wid not in worlds:
            raise FileFormatError(file, "attachments", wid, "the episode's world is not attached")
        traces.append(_trace(index, worlds[wid], fields.get("outcome", "?"), steps.get(index, [])))
    return traces, worlds


def _log_text(data: bytes) -> str:
    """The text of a ``foxglove.Log`` message (the one field the ``/episode`` lines need)."""
    return str(Log.FromString(data).message)


def _trace(index: int, world: World, outcome: str, rows: Sequence[dict[str, Any]]) -> Trace:
    sx, sy, syaw = world.start
    xy = np.array([(sx, sy)] + [(float(r["x"]), float(r["y"])) for r in rows], dtype=np.float64)
    yaw = np.array([syaw] + [float(r["yaw"]) for r in rows], dtype=np.float64)
    distance = float(rows[-1].get("distance", math.nan)) if rows else math.nan
    return Trace(index, world.id, outcome, xy, yaw, distance)


def tortuosity(world: World) -> float:
    """The world's A* reference length over its straight start-goal distance (1 for a line)."""
    straight = math.hypot(world.goal[0] - world.start[0], world.goal[1] - world.start[1])
    return float(world.reference_length) / straight if straight > 0 else math.nan


def target_name(obstacle: Obstacle) -> str:
    """What :data:`COLLISION_TARGETS` calls an obstacle."""
    if obstacle.role == "wall":
        return "inner wall"
    if obstacle.kind == "polygon":
        return "convex polygon" if is_convex(obstacle.vertices) else "concave polygon"
    return obstacle.kind


def nearest_hit(world: World, x: float, y: float, yaw: float) -> tuple[str, float, float]:
    """What lies nearest a pose, and where.

    Args:
        world: The world.
        x: The robot's x (m).
        y: The robot's y (m).
        yaw: Its heading (rad).

    Returns:
        ``(target, distance, bearing)``: one of :data:`COLLISION_TARGETS`, the distance from
        ``(x, y)`` to its nearest point (m), and that point's bearing from the heading (deg,
        positive to the left, in (-180, 180]).
    """
    xmin, ymin, xmax, ymax = world.arena
    here = np.array([x, y])
    candidates = [
        ("arena wall", np.array([xmin, y])),
        ("arena wall", np.array([xmax, y])),
        ("arena wall", np.array([x, ymin])),
        ("arena wall", np.array([x, ymax])),
    ]
    point = shapely.points(x, y)
    for obstacle in world.obstacles:
        outline = None if obstacle.kind == "cylinder" else world_outline(obstacle)
        shape = shapely_footprint(obstacle, outline)
        near = shapely.get_coordinates(shapely.shortest_line(shape.exterior, point))[0]
        candidates.append((target_name(obstacle), near))
    name, near = min(candidates, key=lambda c: float(np.hypot(*(c[1] - here))))
    dx, dy = near - here
    bearing = float(np.degrees(wrap_angle(math.atan2(dy, dx) - yaw)))
    return name, float(math.hypot(dx, dy)), bearing


def revisits(xy: NDArray[np.float64], cell: float = CELL) -> tuple[float, float]:
    """How much a path goes back over itself.

    Args:
        xy: The path ``(N, 2)``.
        cell: Cell side (m).

    Returns:
        ``(fraction, area)``: the fraction of steps that enter a cell the path had visited and
        left before, and the area of the distinct cells visited (m^2).
    """
    cells = [tuple(c) for c in np.floor(xy / cell).astype(np.int64)]
    seen = {cells[0]}
    back = 0
    for prev, cur in itertools.pairwise(cells):
        if cur != prev and cur in seen:
            back += 1
        seen.add(cur)
    steps = max(len(cells) - 1, 1)
    return back / steps, len(seen) * cell * cell


def enclosure(grid: Grid, x: float, y: float, radius: float = ENCLOSURE_RADIUS) -> float:
    """The fraction of :data:`ENCLOSURE_RAYS` directions from a point closed within ``radius``.

    Args:
        grid: The world's bare occupancy grid (``occupancy(world, inflate=0)``; the arena walls
            count at its border).
        x: The point's x (m).
        y: Its y (m).
        radius: How far a direction is looked along (m).

    Returns:
        The fraction in [0, 1].
    """
    angles = np.linspace(0.0, 2 * math.pi, ENCLOSURE_RAYS, endpoint=False)
    reach = np.arange(1, math.ceil(radius / (0.5 * grid.resolution)) + 1) * 0.5 * grid.resolution
    px = x + np.cos(angles)[:, None] * reach[None, :]
    py = y + np.sin(angles)[:, None] * reach[None, :]
    ny, nx = grid.shape
    cols = np.floor((px - grid.xmin) / grid.resolution).astype(np.int64)
    rows = np.floor((py - grid.ymin) / grid.resolution).astype(np.int64)
    outside = (cols < 0) | (cols >= nx) | (rows < 0) | (rows >= ny)
    hit = outside | grid.blocked[np.clip(rows, 0, ny - 1), np.clip(cols, 0, nx - 1)]
    return float(hit.any(axis=1).mean())


def analyse(trace: Trace, world: World, source: str = "", grid: Grid | None = None) -> Analysis:
    """Measure one episode against its world and name its failure.

    Args:
        trace: The episode.
        world: Its world.
        source: The log it came from.
        grid: The world's bare occupancy grid, when the caller has it (computed when None).

    Returns:
        The episode's row.
    """
    x, y = (float(v) for v in trace.xy[-1])
    yaw = float(trace.yaw[-1])
    hit: str | None = None
    bearing: float | None = None
    if trace.outcome == "collision":
        hit, _, bearing = nearest_hit(world, x, y, yaw)
    fraction, area = revisits(trace.xy)
    late = trace.xy[len(trace.xy) // 2 :]
    centre = late.mean(axis=0)
    cx, cy = (float(v) for v in centre)
    closed = enclosure(occupancy(world, inflate=0.0) if grid is None else grid, cx, cy)
    gx, gy = world.goal
    end_distance = trace.distance if math.isfinite(trace.distance) else math.hypot(x - gx, y - gy)
    row = Analysis(
        source=source,
        episode=trace.episode,
        world_id=trace.world_id,
        outcome=trace.outcome,
        failure="",
        steps=trace.steps,
        start_distance=math.hypot(world.start[0] - gx, world.start[1] - gy),
        end_distance=float(end_distance),
        tortuosity=tortuosity(world),
        hit=hit,
        hit_bearing_deg=bearing,
        revisit_fraction=fraction,
        late_radius=float(np.hypot(*(late - centre).T).max()),
        covered_area=area,
        enclosure=closed,
        end=(x, y, yaw),
    )
    row.failure = failure_class(row)
    return row


def failure_class(row: Analysis) -> str:
    """The name of an episode's failure: ``collision: <target>``, ``timeout: <kind>``.

    A success is ``success``; an outcome that is neither (an aborted episode) keeps its name.
    """
    if row.outcome == "collision":
        return f"collision: {row.hit}"
    if row.outcome == "timeout":
        if row.late_radius > CIRCLING_RADIUS:
            return "timeout: elsewhere"
        return "timeout: pocket" if row.enclosure >= POCKET_ENCLOSURE else "timeout: open"
    return row.outcome


def log_labels(paths: Sequence[str | Path]) -> list[str]:
    """A short name for each log that tells it from the others given with it.

    The file's stem where that is unique, else as many of its last folders as tell the logs
    apart (``a/eval`` and ``b/eval`` for two ``eval.mcap``).
    """
    parts = [Path(p).with_suffix("").parts for p in paths]
    depth = 1
    while depth < max(map(len, parts), default=1):
        labels = ["/".join(q[-depth:]) for q in parts]
        if len(set(labels)) == len(labels):
            break
        depth += 1
    return ["/".join(q[-depth:]) for q in parts]


def analyse_log(path: str | Path, source: str | None = None) -> list[tuple[Analysis, Trace, World]]:
    """:func:`analyse` every episode of one log.

    Args:
        path: The evaluation log.
        source: The rows' ``source`` (default: the file's stem; :func:`log_labels`).

    Returns:
        One ``(row, episode, world)`` per episode, in order.
    """
    traces, worlds = read_log(path)
    grids = {wid: occupancy(world, inflate=0.0) for wid, world in worlds.items()}
    source = Path(path).stem if source is None else source
    return [
        (analyse(t, worlds[t.world_id], source, grids[t.world_id]), t, worlds[t.world_id])
        for t in traces
    ]


__all__ = [
    "Analysis",
    "Trace",
    "analyse",
    "analyse_log",
    "enclosure",
    "failure_class",
    "log_labels",
    "nearest_hit",
    "read_log",
    "revisits",
    "tortuosity",
]
