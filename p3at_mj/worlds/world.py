"""World data: plain dataclasses, their JSON form and validation.

A :class:`World` is everything needed to rebuild an obstacle map exactly: the arena, its walls and
obstacles, the start pose, the goal, the configuration and seed that generated it, the A* reference
path and the difficulty metrics. Units are metres and radians throughout.

Validation names the file, the field and the value of every problem (:class:`FileFormatError`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from typing import Any, Literal

from p3at_mj.errors import FileFormatError

FORMAT_VERSION = 1
"""Version of the ``world.json`` format; bumped on any change that alters a world."""

ShapeKind = Literal["box", "cylinder", "polygon"]
Difficulty = Literal["easy", "medium", "hard"]
SHAPE_KINDS: tuple[str, ...] = ("box", "cylinder", "polygon")
DIFFICULTIES: tuple[str, ...] = ("easy", "medium", "hard")


@dataclass(frozen=True)
class Obstacle:
    """One obstacle: a vertical prism standing on the floor.

    Attributes:
        kind: ``box`` (``size`` = half extents ``[hx, hy]``), ``cylinder`` (``size`` = ``[radius]``)
            or ``polygon`` (``vertices`` = the footprint in the obstacle frame, counter-clockwise,
            convex or concave; ``size`` is empty).
        x: Centre x in the world frame (m).
        y: Centre y in the world frame (m).
        yaw: Rotation about z (rad).
        height: Height above the floor (m).
        size: Shape parameters as described for ``kind``.
        vertices: Footprint polygon of a ``polygon`` obstacle, ``[[x, y], ...]`` in the obstacle
            frame; empty for other kinds.
        role: ``obstacle`` for clutter, ``wall`` for corridor pieces and arena walls.
    """

    kind: ShapeKind
    x: float
    y: float
    yaw: float
    height: float
    size: tuple[float, ...] = ()
    vertices: tuple[tuple[float, float], ...] = ()
    role: Literal["obstacle", "wall"] = "obstacle"

    def footprint(self, segments: int = 24) -> list[tuple[float, float]]:
        """The obstacle's outline in the world frame, counter-clockwise.

        Args:
            segments: Number of vertices used to approximate a cylinder.

        Returns:
            The outline as a list of ``(x, y)`` points.
        """
        if self.kind == "box":
            hx, hy = self.size
            local = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        elif self.kind == "cylinder":
            (r,) = self.size
            local = [
                (r * math.cos(2 * math.pi * i / segments), r * math.sin(2 * math.pi * i / segments))
                for i in range(segments)
            ]
        else:
            local = list(self.vertices)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return [(self.x + c * px - s * py, self.y + s * px + c * py) for px, py in local]


@dataclass(frozen=True)
class WorldConfig:
    """Parameters of the world generator.

    The presets for each difficulty come from :func:`p3at_mj.worlds.generator.config_for`; every
    field can be overridden.

    Attributes:
        difficulty: ``easy``, ``medium`` or ``hard``.
        arena_size: Side lengths ``(x, y)`` of the closed rectangular arena (m).
        obstacle_count: Range ``(min, max)`` of clutter obstacles drawn.
        obstacle_radius: Range ``(min, max)`` of the obstacles' circumscribed radius (m).
        obstacle_height: Height of obstacles and walls (m); above the lidar.
        line_clutter: Fraction of obstacles placed near the straight start-goal line.
        corridor_count: Range ``(min, max)`` of wall pieces (corridor segments) drawn.
        corridor_width: Minimum free width of passages (m).
        min_start_goal: Minimum straight-line start-goal distance (m).
        max_start_goal: Maximum straight-line start-goal distance (m).
        clearance: Minimum distance from the start and goal to any obstacle (m); at least the
            collision distance d_o plus the robot's half-width.
        grid_resolution: Cell size of the occupancy grid used for A* (m).
        robot_radius: Inflation radius for the solvability check (m): the robot's half-width
            (0.2485 m for the 0.508 x 0.497 m Pioneer 3-AT) plus a safety margin.
        polygon_sides: Range ``(min, max)`` of vertices of a polygonal obstacle.
        concave_fraction: Probability that a polygonal obstacle is concave.
        line_offset: Largest distance (m) from the straight start-goal line at which line clutter
            is placed.
        corridor_length: Range ``(min, max)`` of the length of one wall piece (m).
        wall_thickness: Thickness of corridor walls and of the arena walls (m).
    """

    difficulty: Difficulty = "medium"
    arena_size: tuple[float, float] = (20.0, 20.0)
    obstacle_count: tuple[int, int] = (15, 25)
    obstacle_radius: tuple[float, float] = (0.25, 1.0)
    obstacle_height: float = 0.6
    line_clutter: float = 0.3
    corridor_count: tuple[int, int] = (0, 2)
    corridor_width: float = 1.2
    min_start_goal: float = 6.0
    max_start_goal: float = 16.0
    clearance: float = 0.8
    grid_resolution: float = 0.1
    robot_radius: float = 0.35
    polygon_sides: tuple[int, int] = (5, 9)
    concave_fraction: float = 0.5
    line_offset: float = 1.5
    corridor_length: tuple[float, float] = (2.0, 6.0)
    wall_thickness: float = 0.15


@dataclass
class World:
    """An obstacle world, addressed by its generator configuration and seed.

    Attributes:
        id: Identifier, unique within a suite (for example ``medium-00017``).
        seed: The seed the generator drew it from.
        config: The generator configuration.
        arena: Bounds ``(xmin, ymin, xmax, ymax)`` of the free floor inside the walls (m).
        obstacles: Clutter obstacles and corridor walls (arena walls are implied by ``arena``).
        start: Start pose ``(x, y, yaw)`` (m, m, rad).
        goal: Goal position ``(x, y)`` (m).
        reference_path: The A* path from start to goal on the inflated grid, ``[[x, y], ...]``.
        reference_length: Length of ``reference_path`` (m).
        metrics: Difficulty metrics (BARN definitions), name -> value.
        version: Format version (:data:`FORMAT_VERSION`).
    """

    id: str
    seed: int
    config: WorldConfig
    arena: tuple[float, float, float, float]
    obstacles: list[Obstacle]
    start: tuple[float, float, float]
    goal: tuple[float, float]
    reference_path: list[tuple[float, float]] = field(default_factory=list)
    reference_length: float = 0.0
    metrics: dict[str, float] = field(default_factory=dict)
    version: int = FORMAT_VERSION

    def to_dict(self) -> dict[str, Any]:
        """The JSON-ready form written to ``world.json``."""
        data = asdict(self)
        data["start"] = list(self.start)
        data["goal"] = list(self.goal)
        return data

    @classmethod
    def from_dict(cls, data: Any, source: object = "<world>") -> World:
        """Build and validate a world from its JSON form.

        Args:
            data: The decoded JSON.
            source: Where the data came from (a path), named in error messages.

        Returns:
            The world.

        Raises:
            FileFormatError: A field is missing or has a bad value; the message names the file,
                field and value.
        """
        return _parse_world(data, source)


def _fail(source: object, fieldname: str, value: object, problem: str) -> FileFormatError:
    return FileFormatError(source, fieldname, value, problem)


def _number(source: object, fieldname: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _fail(source, fieldname, value, "expected a finite number")
    return float(value)


def _vector(source: object, fieldname: str, value: Any, length: int | None) -> tuple[float, ...]:
    if not isinstance(value, list | tuple) or (length is not None and len(value) != length):
        want = f"a list of {length} numbers" if length is not None else "a list of numbers"
        raise _fail(source, fieldname, value, f"expected {want}")
    return tuple(_number(source, f"{fieldname}[{i}]", v) for i, v in enumerate(value))


def _point(source: object, fieldname: str, value: Any) -> tuple[float, float]:
    x, y = _vector(source, fieldname, value, 2)
    return x, y


def _get(source: object, data: dict[str, Any], key: str, prefix: str = "") -> Any:
    if key not in data:
        raise _fail(source, prefix + key, None, "missing")
    return data[key]


def _parse_config(source: object, data: Any) -> WorldConfig:
    if not isinstance(data, dict):
        raise _fail(source, "config", data, "expected an object")
    defaults = WorldConfig()
    kwargs: dict[str, Any] = {}
    for name, default in asdict(defaults).items():
        if name not in data:
            raise _fail(source, f"config.{name}", None, "missing")
        value = data[name]
        where = f"config.{name}"
        if name == "difficulty":
            if value not in DIFFICULTIES:
                raise _fail(source, where, value, f"expected one of {', '.join(DIFFICULTIES)}")
            kwargs[name] = value
        elif isinstance(default, tuple):
            vec = _vector(source, where, value, len(default))
            kwargs[name] = tuple(int(v) for v in vec) if isinstance(default[0], int) else vec
        else:
            kwargs[name] = _number(source, where, value)
    unknown = set(data) - set(kwargs)
    if unknown:
        name = sorted(unknown)[0]
        raise _fail(source, f"config.{name}", data[name], "unknown field")
    return WorldConfig(**kwargs)


def _parse_obstacle(source: object, i: int, data: Any) -> Obstacle:
    where = f"obstacles[{i}]"
    if not isinstance(data, dict):
        raise _fail(source, where, data, "expected an object")
    kind = _get(source, data, "kind", where + ".")
    if kind not in SHAPE_KINDS:
        raise _fail(source, f"{where}.kind", kind, f"expected one of {', '.join(SHAPE_KINDS)}")
    role = data.get("role", "obstacle")
    if role not in ("obstacle", "wall"):
        raise _fail(source, f"{where}.role", role, "expected 'obstacle' or 'wall'")
    size = _vector(source, f"{where}.size", data.get("size", []), None)
    raw_vertices = data.get("vertices", [])
    if not isinstance(raw_vertices, list):
        raise _fail(source, f"{where}.vertices", raw_vertices, "expected a list of [x, y]")
    vertices = tuple(
        _point(source, f"{where}.vertices[{j}]", v) for j, v in enumerate(raw_vertices)
    )
    expected = {"box": 2, "cylinder": 1, "polygon": 0}[kind]
    if len(size) != expected:
        raise _fail(source, f"{where}.size", list(size), f"a {kind} takes {expected} numbers")
    if any(s <= 0 for s in size):
        raise _fail(source, f"{where}.size", list(size), "sizes must be positive")
    if kind == "polygon" and len(vertices) < 3:
        raise _fail(source, f"{where}.vertices", raw_vertices, "a polygon needs 3 or more")
    height = _number(source, f"{where}.height", _get(source, data, "height", where + "."))
    if height <= 0:
        raise _fail(source, f"{where}.height", height, "must be positive")
    return Obstacle(
        kind=kind,
        x=_number(source, f"{where}.x", _get(source, data, "x", where + ".")),
        y=_number(source, f"{where}.y", _get(source, data, "y", where + ".")),
        yaw=_number(source, f"{where}.yaw", _get(source, data, "yaw", where + ".")),
        height=height,
        size=size,
        vertices=vertices,
        role=role,
    )


def _parse_world(data: Any, source: object) -> World:
    if not isinstance(data, dict):
        raise _fail(source, "<root>", type(data).__name__, "expected a JSON object")
    version = _get(source, data, "version")
    if version != FORMAT_VERSION:
        raise _fail(source, "version", version, f"this p3at-mj reads version {FORMAT_VERSION}")
    wid = _get(source, data, "id")
    if not isinstance(wid, str) or not wid:
        raise _fail(source, "id", wid, "expected a non-empty string")
    seed = _get(source, data, "seed")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise _fail(source, "seed", seed, "expected a non-negative integer")
    xmin, ymin, xmax, ymax = _vector(source, "arena", _get(source, data, "arena"), 4)
    arena = (xmin, ymin, xmax, ymax)
    if arena[2] <= arena[0] or arena[3] <= arena[1]:
        raise _fail(source, "arena", list(arena), "expected xmin < xmax and ymin < ymax")
    raw_obstacles = _get(source, data, "obstacles")
    if not isinstance(raw_obstacles, list):
        raise _fail(source, "obstacles", raw_obstacles, "expected a list")
    obstacles = [_parse_obstacle(source, i, o) for i, o in enumerate(raw_obstacles)]
    sx, sy, syaw = _vector(source, "start", _get(source, data, "start"), 3)
    start = (sx, sy, syaw)
    goal = _point(source, "goal", _get(source, data, "goal"))
    for name, point in (("start", start), ("goal", goal)):
        if not (arena[0] < point[0] < arena[2] and arena[1] < point[1] < arena[3]):
            raise _fail(source, name, list(point), "lies outside the arena")
    raw_path = data.get("reference_path", [])
    if not isinstance(raw_path, list):
        raise _fail(source, "reference_path", raw_path, "expected a list of [x, y]")
    path = [_point(source, f"reference_path[{j}]", p) for j, p in enumerate(raw_path)]
    length = _number(source, "reference_length", data.get("reference_length", 0.0))
    if length < 0:
        raise _fail(source, "reference_length", length, "expected a length >= 0")
    raw_metrics = data.get("metrics", {})
    if not isinstance(raw_metrics, dict):
        raise _fail(source, "metrics", raw_metrics, "expected an object")
    metrics = {k: _number(source, f"metrics.{k}", v) for k, v in raw_metrics.items()}
    return World(
        id=wid,
        seed=seed,
        config=_parse_config(source, _get(source, data, "config")),
        arena=arena,
        obstacles=obstacles,
        start=start,
        goal=goal,
        reference_path=path,
        reference_length=length,
        metrics=metrics,
        version=version,
    )
