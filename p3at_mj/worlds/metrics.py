"""Difficulty metrics of a world, after BARN (Perille et al. 2020).

The paper is "Benchmarking Metric Ground Navigation" (SSRR 2020).

BARN scores a world by quantities measured at the cells of its reference path and averages them
along the path. Here the path is resampled every :data:`SAMPLE_SPACING` metres (at most
:data:`MAX_SAMPLES` points) and rays are cast exactly against the obstacle outlines and the arena
walls (the arena is closed, so every ray ends on a surface):

- ``closest_obstacle_distance``: mean over path points of the distance to the nearest obstacle
  or wall (m); lower is harder.
- ``min_clearance``: the smallest such distance anywhere on the path (m).
- ``average_visibility``: mean length of :data:`RAYS` rays cast evenly around each path point (m);
  lower is harder.
- ``dispersion``: mean number of alternations between "blocked" (a ray shorter than
  :data:`DISPERSION_RADIUS`) and "open" around each path point, going once round the circle;
  higher is harder (more gaps and openings to choose between).
- ``characteristic_dimension``: mean over path points of the narrowest line through the point,
  ``min over directions of (ray(theta) + ray(theta + pi))`` (m); lower is harder.
- ``tortuosity``: reference path length over the straight start-goal distance (>= 1); higher is
  harder.
- ``obstacle_density``: fraction of the arena's area covered by obstacles and corridor walls.
- ``start_goal_distance``: the straight start-goal distance (m).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from p3at_mj.worlds.geometry import world_outline
from p3at_mj.worlds.world import World

SAMPLE_SPACING = 0.25
"""Arc-length spacing (m) of the path points at which metrics are measured."""

MAX_SAMPLES = 80
"""Cap on path points; long paths are sampled more sparsely."""

RAYS = 72
"""Rays cast around each path point (every 5 degrees)."""

DISPERSION_RADIUS = 3.0
"""A ray shorter than this (m) counts as blocked for the dispersion metric."""

METRIC_NAMES: tuple[str, ...] = (
    "closest_obstacle_distance",
    "min_clearance",
    "average_visibility",
    "dispersion",
    "characteristic_dimension",
    "tortuosity",
    "obstacle_density",
    "start_goal_distance",
)
"""The keys of ``World.metrics``, in the order the CLI lists them."""


def segments(world: World) -> NDArray[np.float64]:
    """Every edge of every obstacle outline and of the arena.

    Returns:
        An ``(M, 4)`` array of segments ``(x0, y0, x1, y1)``.
    """
    parts = []
    xmin, ymin, xmax, ymax = world.arena
    box = np.array([[xmin, ymin], [xmax, ymin], [xmax, ymax], [xmin, ymax]])
    for poly in [box, *(world_outline(o) for o in world.obstacles)]:
        parts.append(np.column_stack([poly, np.roll(poly, -1, axis=0)]))
    return np.concatenate(parts)


def even_points(
    path: ArrayLike, spacing: float = SAMPLE_SPACING, cap: int = MAX_SAMPLES
) -> NDArray[np.float64]:
    """At most ``cap`` points dividing a polyline evenly, about ``spacing`` apart, ends included.

    Unlike :func:`p3at_mj.trajectory.resample` (exactly ``spacing`` apart, the last gap
    shorter), the gaps here are all equal, so a long path never gets more than ``cap`` samples.
    """
    xy = np.asarray(path, dtype=np.float64)
    if len(xy) < 2:
        return xy.copy()
    seg = np.hypot(*np.diff(xy, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = float(s[-1])
    n = min(cap, max(2, math.ceil(total / spacing) + 1))
    t = np.linspace(0.0, total, n)
    return np.column_stack([np.interp(t, s, xy[:, 0]), np.interp(t, s, xy[:, 1])])


def ray_lengths(
    points: ArrayLike, angles: ArrayLike, segs: NDArray[np.float64]
) -> NDArray[np.float64]:
    """Exact distance from each point along each angle to the nearest segment.

    Args:
        points: ``(P, 2)`` ray origins.
        angles: ``(K,)`` ray directions (rad).
        segs: ``(M, 4)`` segments.

    Returns:
        ``(P, K)`` distances; ``inf`` where a ray meets nothing.
    """
    p = np.asarray(points, dtype=np.float64)[:, None, None, :]
    ang = np.asarray(angles, dtype=np.float64)
    d = np.stack([np.cos(ang), np.sin(ang)], axis=-1)[None, :, None, :]
    a = segs[None, None, :, 0:2]
    e = segs[None, None, :, 2:4] - segs[None, None, :, 0:2]
    w = a - p
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[..., 0] * e[..., 1] - w[..., 1] * e[..., 0]) / denom
        u = (w[..., 0] * d[..., 1] - w[..., 1] * d[..., 0]) / denom
    ok = (np.abs(denom) > 1e-12) & (t >= 0) & (u >= 0) & (u <= 1)
    hits: NDArray[np.float64] = np.where(ok, t, np.inf).min(axis=2)
    return hits


def point_distances(points: ArrayLike, segs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance from each of ``(P, 2)`` points to the nearest of ``(M, 4)`` segments."""
    p = np.asarray(points, dtype=np.float64)[:, None, :]
    a = segs[None, :, 0:2]
    ab = segs[None, :, 2:4] - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-18), 0.0, 1.0)
    q = a + t[..., None] * ab
    nearest: NDArray[np.float64] = np.hypot(*(p - q).transpose(2, 0, 1)).min(axis=1)
    return nearest


def compute_metrics(world: World) -> dict[str, float]:
    """The difficulty metrics of a world with a reference path.

    Args:
        world: The world; ``reference_path`` must hold at least two points.

    Returns:
        Metric name -> value, the keys of :data:`METRIC_NAMES`.
    """
    import shapely

    from p3at_mj.worlds.geometry import shapely_footprint

    if len(world.reference_path) < 2:
        raise ValueError(f"world {world.id} has no reference path")
    segs = segments(world)
    pts = even_points(world.reference_path)
    clearance = point_distances(pts, segs)
    angles = np.arange(RAYS) * (2 * math.pi / RAYS)
    rays = ray_lengths(pts, angles, segs)
    rays = np.where(np.isfinite(rays), rays, 0.0)
    blocked = rays < DISPERSION_RADIUS
    alternations = (blocked != np.roll(blocked, -1, axis=1)).sum(axis=1)
    half = RAYS // 2
    through = rays[:, :half] + rays[:, half:]
    straight = math.dist(world.start[:2], world.goal)
    length = float(np.hypot(*np.diff(np.asarray(world.reference_path), axis=0).T).sum())
    xmin, ymin, xmax, ymax = world.arena
    covered = shapely.union_all([shapely_footprint(o) for o in world.obstacles])
    covered = covered.intersection(shapely.box(xmin, ymin, xmax, ymax))
    return {
        "closest_obstacle_distance": float(clearance.mean()),
        "min_clearance": float(clearance.min()),
        "average_visibility": float(rays.mean()),
        "dispersion": float(alternations.mean()),
        "characteristic_dimension": float(through.min(axis=1).mean()),
        "tortuosity": length / straight if straight > 0 else 1.0,
        "obstacle_density": float(covered.area) / ((xmax - xmin) * (ymax - ymin)),
        "start_goal_distance": straight,
    }
