"""The world generator: a pure function of a :class:`WorldConfig` and a numpy ``Generator``.

A world is drawn in this order: start and goal (at a distance within the configured range, both
clear of the arena walls), corridor structures (a barrier across the start-goal line with one door,
or a pair of parallel walls), then clutter obstacles (boxes, cylinders, convex and concave polygonal
prisms), a configured fraction of them near the straight start-goal line. Every piece keeps a gap
of at least ``corridor_width`` to every other piece and to the arena walls, or touches them: so
there is no passage narrower than ``corridor_width``. The world is then rasterised and inflated by
``robot_radius``; A* must find a path from start to goal, otherwise the whole world is redrawn from
the same random stream. The reference path and the difficulty metrics are stored in the world.

All numbers written to a world are rounded (positions to 0.1 mm) so that ``world.json`` is short
and a saved world loads back to identical bytes.
"""

from __future__ import annotations

import dataclasses
import itertools
import logging
import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj.errors import InputError
from p3at_mj.worlds.geometry import is_convex, signed_area
from p3at_mj.worlds.grid import connected, occupancy, reference_path
from p3at_mj.worlds.metrics import compute_metrics
from p3at_mj.worlds.placer import Judged, Placer
from p3at_mj.worlds.stream import Buffered, Direct, stream
from p3at_mj.worlds.world import DIFFICULTIES, Obstacle, World, WorldConfig

log = logging.getLogger(__name__)

MAX_ATTEMPTS = 200
"""Worlds drawn (and rejected as unsolvable) before :func:`generate_world` gives up."""

PLACEMENT_TRIES = 40
"""Positions tried for one obstacle before it is skipped."""

DIGITS = 4
"""Decimal places kept for positions and sizes (0.1 mm)."""

DIFFICULTY_PRESETS: dict[str, dict[str, Any]] = {
    "easy": dict(
        difficulty="easy",
        arena_size=(16.0, 16.0),
        obstacle_count=(6, 10),
        obstacle_radius=(0.25, 0.8),
        line_clutter=0.2,
        corridor_count=(0, 0),
        corridor_width=1.6,
        min_start_goal=4.0,
        max_start_goal=9.0,
    ),
    "medium": dict(
        difficulty="medium",
        arena_size=(20.0, 20.0),
        obstacle_count=(15, 25),
        obstacle_radius=(0.25, 1.0),
        line_clutter=0.3,
        corridor_count=(0, 2),
        corridor_width=1.2,
        min_start_goal=6.0,
        max_start_goal=16.0,
    ),
    "hard": dict(
        difficulty="hard",
        arena_size=(20.0, 20.0),
        obstacle_count=(28, 38),
        obstacle_radius=(0.35, 1.4),
        line_clutter=0.5,
        line_offset=2.0,
        corridor_count=(2, 4),
        corridor_length=(4.0, 9.0),
        corridor_width=1.0,
        min_start_goal=8.0,
        max_start_goal=18.0,
    ),
}
"""Overrides of :class:`WorldConfig` defaults per difficulty (see ``docs/worlds.md``)."""


def config_for(difficulty: str, **overrides: Any) -> WorldConfig:
    """The generator configuration of a difficulty preset.

    Args:
        difficulty: ``easy``, ``medium`` or ``hard``.
        **overrides: Fields of :class:`WorldConfig` to change.

    Returns:
        The configuration.

    Raises:
        InputError: Unknown difficulty or field, or an inconsistent value.
    """
    if difficulty not in DIFFICULTY_PRESETS:
        raise InputError(f"unknown difficulty {difficulty!r}; expected one of {DIFFICULTIES}")
    names = {f.name for f in dataclasses.fields(WorldConfig)}
    unknown = sorted(set(overrides) - names)
    if unknown:
        raise InputError(f"unknown WorldConfig field {unknown[0]!r}")
    config = WorldConfig(**{**DIFFICULTY_PRESETS[difficulty], **overrides})
    check_config(config)
    return config


def check_config(config: WorldConfig) -> None:
    """Reject configurations the generator cannot honour.

    Raises:
        InputError: Naming the field and its value.
    """

    def bad(name: str, problem: str) -> InputError:
        return InputError(f"WorldConfig.{name} = {getattr(config, name)!r}: {problem}")

    for name in ("obstacle_count", "obstacle_radius", "corridor_count", "polygon_sides"):
        lo, hi = getattr(config, name)
        if lo < 0 or hi < lo:
            raise bad(name, "expected 0 <= min <= max")
    if config.polygon_sides[0] < 3:
        raise bad("polygon_sides", "a polygon needs at least 3 sides")
    if config.obstacle_radius[0] <= 0.05:
        raise bad("obstacle_radius", "obstacles must be larger than 0.05 m")
    if min(config.arena_size) <= 2 * config.clearance:
        raise bad("arena_size", "too small for the start and goal clearance")
    if config.corridor_width < 2 * config.robot_radius:
        raise bad("corridor_width", "narrower than the inflated robot (2 * robot_radius)")
    if config.clearance < config.robot_radius:
        raise bad("clearance", "smaller than robot_radius: the start would be blocked")
    if not 0 < config.min_start_goal <= config.max_start_goal:
        raise bad("min_start_goal", "expected 0 < min_start_goal <= max_start_goal")
    if config.min_start_goal > math.hypot(*config.arena_size) - 2 * config.clearance:
        raise bad("min_start_goal", "longer than the arena allows")
    if not 0 < config.grid_resolution <= 0.5:
        raise bad("grid_resolution", "expected 0 < resolution <= 0.5 m")
    for name in ("line_clutter", "concave_fraction"):
        if not 0 <= getattr(config, name) <= 1:
            raise bad(name, "expected a probability in [0, 1]")
    if config.wall_thickness <= 0 or config.obstacle_height <= 0:
        raise bad("wall_thickness", "wall thickness and obstacle height must be positive")


def generate(
    difficulty: str,
    seed: int,
    world_id: str | None = None,
    analyse: bool = True,
    **overrides: Any,
) -> World:
    """Generate the world of a difficulty preset and a seed.

    Args:
        difficulty: ``easy``, ``medium`` or ``hard``.
        seed: The seed (non-negative); the same seed and configuration give the same world.
        world_id: The world's id; ``<difficulty>-<seed>`` when None.
        analyse: Compute the reference path and metrics (see :func:`generate_world`).
        **overrides: Fields of :class:`WorldConfig` to change.

    Returns:
        The world.
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise InputError(f"seed = {seed!r}: expected a non-negative integer")
    config = config_for(difficulty, **overrides)
    wid = world_id if world_id is not None else f"{difficulty}-{int(seed)}"
    return generate_world(config, np.random.default_rng(int(seed)), wid, int(seed), analyse)


def generate_world(
    config: WorldConfig,
    rng: np.random.Generator,
    world_id: str,
    seed: int,
    analyse: bool = True,
) -> World:
    """Draw a solvable world.

    Args:
        config: The generator configuration.
        rng: The random stream; worlds rejected as unsolvable consume it, so the result depends
            only on the stream's state at the call.
        world_id: The world's id.
        seed: The seed recorded in the world (the one ``rng`` was made from).
        analyse: Compute the A* reference path and the difficulty metrics. Without, solvability
            is checked by connectivity (the same verdict as A*, for less work) and the world
            has no reference path or metrics: what training on fresh worlds needs. The
            obstacles, start and goal are the same either way.

    Returns:
        A world, with its reference path and metrics when ``analyse``.

    Raises:
        InputError: The configuration is invalid, or no solvable world was drawn in
            :data:`MAX_ATTEMPTS` tries.
    """
    check_config(config)
    draws = stream(rng)
    try:
        return _solvable(config, draws, world_id, seed, analyse)
    finally:
        draws.sync()


def _solvable(config: WorldConfig, rng: Draws, world_id: str, seed: int, analyse: bool) -> World:
    """:func:`generate_world` on the generator's draws."""
    for attempt in range(MAX_ATTEMPTS):
        world = _draw(config, rng, world_id, seed)
        if world is None:
            continue
        grid = occupancy(world)
        if not analyse:
            if connected(grid, grid.cell(*world.start[:2]), grid.cell(*world.goal)):
                return world
            continue
        found = reference_path(world, grid)
        if found is None:
            log.debug("world %s attempt %d has no path; redrawing", world_id, attempt)
            continue
        path, _ = found
        path = [(_r(x), _r(y)) for x, y in path]
        world.reference_path = path
        world.reference_length = _r(_length(path))
        world.metrics = {k: _r(v) for k, v in compute_metrics(world).items()}
        return world
    raise InputError(
        f"no solvable world for seed {seed} after {MAX_ATTEMPTS} attempts; "
        "lower the obstacle count or widen the arena"
    )


def _r(value: float) -> float:
    """``value`` rounded to :data:`DIGITS` places, as ``round(value, DIGITS)``, to the bit.

    ``round`` finds the nearest decimal of that many places and converts it back; away from a
    half, the nearest integer ``k`` of ``value * 10**DIGITS`` is that decimal's digits (the
    product is rounded by far less than the margin kept from a half), and ``k / 10**DIGITS``,
    a correctly rounded division of two exact numbers, is the double nearest the decimal: the
    same number for a fraction of the cost. Near a half, ``round`` itself decides.
    """
    scaled = float(value) * _SCALE
    k = math.floor(scaled + 0.5)
    out = round(float(value), DIGITS) if abs(scaled - k) > 0.4999 else k / _SCALE
    return 0.0 if out == 0 else out


_SCALE = 10.0**DIGITS


Draws = Buffered | Direct
"""The generator's random draws (:mod:`p3at_mj.worlds.stream`)."""


def _uniform(rng: Draws, low: float, high: float) -> float:
    """``rng.uniform(low, high)``: the same draw and arithmetic (``low + (high - low) * u``)."""
    return low + (high - low) * rng.random()


def _length(path: list[tuple[float, float]]) -> float:
    return sum(math.dist(a, b) for a, b in itertools.pairwise(path))


def _uniforms(rng: Draws, low: float, high: float, n: int) -> list[float]:
    """``rng.uniform(low, high, n)`` as a list: the same draws and arithmetic as numpy's."""
    span = high - low
    return [low + span * rng.random() for _ in range(n)]


def _draw(config: WorldConfig, rng: Draws, world_id: str, seed: int) -> World | None:
    w, h = config.arena_size
    arena = (_r(-w / 2), _r(-h / 2), _r(w / 2), _r(h / 2))
    start_goal = _draw_start_goal(config, rng, arena)
    if start_goal is None:
        return None
    sx, sy, gx, gy = start_goal
    placer = Placer(config, arena)
    placer.protect(sx, sy)
    placer.protect(gx, gy)
    obstacles: list[Obstacle] = []
    lo, hi = config.corridor_count
    for _ in range(rng.integers(lo, hi + 1)):
        for _ in range(PLACEMENT_TRIES):
            if rng.random() < 0.5:
                pieces, touch = _barrier(config, rng, arena, (sx, sy), (gx, gy)), True
            else:
                pieces, touch = _corridor(config, rng, arena, (sx, sy), (gx, gy)), False
            if pieces and placer.fits(pieces, may_touch_arena=touch):
                obstacles.extend(pieces)
                break
    lo, hi = config.obstacle_count
    clutter = _Clutter(config, rng, arena, start_goal, placer)
    for _ in range(rng.integers(lo, hi + 1)):
        for _ in range(PLACEMENT_TRIES):
            obstacle = clutter.take()
            if obstacle is not None:
                obstacles.append(obstacle)
                break
    clutter.rewind()
    yaw = math.atan2(gy - sy, gx - sx) + _uniform(rng, -math.pi / 2, math.pi / 2)
    yaw = math.atan2(math.sin(yaw), math.cos(yaw))
    return World(
        id=world_id,
        seed=seed,
        config=config,
        arena=arena,
        obstacles=obstacles,
        start=(sx, sy, _r(yaw)),
        goal=(gx, gy),
    )


class _Clutter:
    """A world's clutter candidates in the order they are drawn, drawn ahead in batches.

    Each try draws its candidate the same way whatever the verdicts on the earlier ones, so the
    candidates can be drawn before they are judged, and a batch judged at once against the
    pieces placed by then (:meth:`Placer.judge`); a refusal stays true as pieces are placed, and
    a candidate that fits is checked against those placed since (:meth:`Placer.recheck`). The
    stream is then rewound to just after the last candidate taken (:meth:`rewind`), so what
    follows draws what it drew when each candidate was drawn at its turn.
    """

    BATCH = 32

    def __init__(
        self,
        config: WorldConfig,
        rng: Draws,
        arena: tuple[float, float, float, float],
        start_goal: tuple[float, float, float, float],
        placer: Placer,
    ) -> None:
        self.config, self.rng, self.arena, self.placer = config, rng, arena, placer
        self.start_goal = start_goal
        sx, sy, gx, gy = start_goal
        u = np.array([gx - sx, gy - sy])
        u /= np.linalg.norm(u)
        self.normal = (float(-u[1]), float(u[0]))
        self._judged: Judged | None = None
        self._taken = 0
        self._size = 4  # the first batch; each next one twice as large, up to BATCH
        self._states: list[Any] = []  # the stream's mark after each candidate drawn

    def take(self) -> Obstacle | None:
        """Judge the next candidate: the obstacle, placed, if it keeps the rules, else None."""
        judged = self._judged
        if judged is None or self._taken == len(judged.pieces):
            drawn = []
            self._states = []
            for _ in range(self._size):
                drawn.append([self._draw()])
                self._states.append(self.rng.mark())
            self._size = min(2 * self._size, self.BATCH)
            judged = self.placer.judge(drawn)
            self._judged = judged
            self._taken = 0
        c = self._taken
        self._taken += 1
        if not judged.fits[c]:
            return None
        if len(self.placer.placed) > judged.placed and not self.placer.recheck(judged, c):
            return None
        self.placer.place(judged, c)
        return judged.pieces[c][0]

    def rewind(self) -> None:
        """Leave the stream just after the last candidate taken."""
        if self._judged is not None and self._taken < len(self._judged.pieces):
            self.rng.rewind(self._states[self._taken - 1])

    def _draw(self) -> Obstacle:
        config, rng, arena = self.config, self.rng, self.arena
        sx, sy, gx, gy = self.start_goal
        if rng.random() < config.line_clutter:
            t = _uniform(rng, 0.15, 0.85)
            off = _uniform(rng, -config.line_offset, config.line_offset)
            x = sx + t * (gx - sx) + off * self.normal[0]
            y = sy + t * (gy - sy) + off * self.normal[1]
        else:
            x = _uniform(rng, arena[0], arena[2])
            y = _uniform(rng, arena[1], arena[3])
        return _draw_obstacle(config, rng, x, y)


def _draw_start_goal(
    config: WorldConfig, rng: Draws, arena: tuple[float, float, float, float]
) -> tuple[float, float, float, float] | None:
    m = config.clearance
    x0, y0, x1, y1 = arena[0] + m, arena[1] + m, arena[2] - m, arena[3] - m
    for _ in range(200):
        sx, sy = _uniform(rng, x0, x1), _uniform(rng, y0, y1)
        d = _uniform(rng, config.min_start_goal, config.max_start_goal)
        a = _uniform(rng, -math.pi, math.pi)
        gx, gy = sx + d * math.cos(a), sy + d * math.sin(a)
        if x0 <= gx <= x1 and y0 <= gy <= y1:
            return _r(sx), _r(sy), _r(gx), _r(gy)
    return None


def _draw_obstacle(config: WorldConfig, rng: Draws, x: float, y: float) -> Obstacle:
    kind = ("box", "cylinder", "polygon")[rng.integers(0, 3)]
    r = _uniform(rng, *config.obstacle_radius)
    yaw = _uniform(rng, -math.pi, math.pi)
    common: dict[str, Any] = dict(x=_r(x), y=_r(y), height=config.obstacle_height)
    if kind == "box":
        aspect = _uniform(rng, 0.3, 1.0)
        hx = r / math.sqrt(1 + aspect * aspect)
        hy = max(0.05, aspect * hx)
        return Obstacle(kind="box", yaw=_r(yaw), size=(_r(hx), _r(hy)), **common)
    if kind == "cylinder":
        return Obstacle(kind="cylinder", yaw=0.0, size=(_r(r * _uniform(rng, 0.6, 1.0)),), **common)
    lo, hi = config.polygon_sides
    n = rng.integers(lo, hi + 1)
    concave = n >= 4 and rng.random() < config.concave_fraction
    return Obstacle(kind="polygon", yaw=_r(yaw), vertices=_polygon(rng, n, r, concave), **common)


def _polygon(rng: Draws, n: int, r: float, concave: bool) -> tuple[tuple[float, float], ...]:
    """A star-shaped polygon around the origin: on a circle when convex, dented when concave."""
    while True:
        spacing = 2 * math.pi / n
        # on Python floats, whose arithmetic is numpy's to the bit and several times cheaper
        jitter = _uniforms(rng, -0.3, 0.3, n)
        angles = [i * spacing + u * spacing for i, u in enumerate(jitter)]
        if concave:
            radii = [r * u for u in _uniforms(rng, 0.55, 1.0, n)]
            dents = rng.choice(n, max(1, n // 3))
            for dent, u in zip(dents, _uniforms(rng, 0.25, 0.45, len(dents)), strict=True):
                radii[dent] = r * u
        else:
            radii = [r] * n
        verts = tuple(
            (_r(rad * math.cos(a)), _r(rad * math.sin(a)))
            for rad, a in zip(radii, angles, strict=True)
        )
        # the angles rise by at least 0.4 spacing around one turn and the radii are positive,
        # so the polygon is simple (star-shaped about the origin) and counter-clockwise
        if signed_area(verts) < 0.05 * r * r:
            continue
        if is_convex(verts) != concave:
            return verts


def _wall(cx: float, cy: float, yaw: float, length: float, thickness: float, height: float):
    return Obstacle(
        kind="box",
        x=_r(cx),
        y=_r(cy),
        yaw=_r(math.atan2(math.sin(yaw), math.cos(yaw))),
        height=height,
        size=(_r(length / 2), _r(thickness / 2)),
        role="wall",
    )


def _exit(
    p: NDArray[np.float64], d: NDArray[np.float64], arena: tuple[float, float, float, float]
) -> tuple[float, float]:
    """Where a ray from inside the arena leaves it.

    Returns:
        The distance from ``p`` along unit ``d`` to the boundary, and the tangent of the angle
        between ``d`` and the normal of the side it meets.
    """
    best, slope = math.inf, 0.0
    for axis, (lo, hi) in enumerate(((arena[0], arena[2]), (arena[1], arena[3]))):
        if abs(d[axis]) < 1e-12:
            continue
        t = ((hi if d[axis] > 0 else lo) - p[axis]) / d[axis]
        if t < best:
            best, slope = t, abs(d[1 - axis]) / abs(d[axis])
    return best, slope


def _barrier(
    config: WorldConfig,
    rng: Draws,
    arena: tuple[float, float, float, float],
    start: tuple[float, float],
    goal: tuple[float, float],
) -> list[Obstacle]:
    """A wall across the start-goal line with one door; ends near the arena reach its walls."""
    s, g = np.asarray(start), np.asarray(goal)
    u = (g - s) / np.linalg.norm(g - s)
    angle = math.atan2(u[1], u[0]) + math.pi / 2 + _uniform(rng, -0.5, 0.5)
    nrm = np.array([math.cos(angle), math.sin(angle)])
    door = s + _uniform(rng, 0.3, 0.7) * (g - s) + nrm * _uniform(rng, -2.0, 2.0)
    if not (arena[0] < door[0] < arena[2] and arena[1] < door[1] < arena[3]):
        return []
    width = config.corridor_width * _uniform(rng, 1.0, 1.5)
    th = config.wall_thickness
    pieces = []
    for sign in (1.0, -1.0):
        d = sign * nrm
        reach, slope = _exit(door, d, arena)
        inner = width / 2
        length = _uniform(rng, *config.corridor_length)
        # the wall's side corners must stay inside the arena: shorten by the corner overhang
        overhang = 0.5 * th * slope
        if inner + length > reach - overhang - config.corridor_width:
            length = reach - overhang - inner - 2e-3
        if length < 0.3:
            continue
        mid = door + d * (inner + length / 2)
        pieces.append(_wall(mid[0], mid[1], angle, length, th, config.obstacle_height))
    return pieces


def _corridor(
    config: WorldConfig,
    rng: Draws,
    arena: tuple[float, float, float, float],
    start: tuple[float, float],
    goal: tuple[float, float],
) -> list[Obstacle]:
    """Two parallel walls with a passage between them, along or across the start-goal line."""
    s, g = np.asarray(start), np.asarray(goal)
    if rng.random() < 0.6:
        centre = s + _uniform(rng, 0.3, 0.7) * (g - s)
        angle = math.atan2(g[1] - s[1], g[0] - s[0]) + _uniform(rng, -0.4, 0.4)
    else:
        centre = np.array([_uniform(rng, arena[0], arena[2]), _uniform(rng, arena[1], arena[3])])
        angle = _uniform(rng, -math.pi, math.pi)
    length = _uniform(rng, *config.corridor_length)
    width = config.corridor_width * _uniform(rng, 1.0, 1.4)
    th = config.wall_thickness
    nrm = np.array([-math.sin(angle), math.cos(angle)])
    off = width / 2 + th / 2
    ends = [centre + sign * off * nrm for sign in (1.0, -1.0)]
    return [_wall(c[0], c[1], angle, length, th, config.obstacle_height) for c in ends]
