"""Planar geometry of obstacles: footprints, convexity, convex decomposition and prism meshes.

MuJoCo collides a mesh as its convex hull, so a concave footprint is split into convex pieces
(:func:`convex_pieces`): the footprint is triangulated with earcut, then neighbouring triangles are
merged greedily while the union stays convex (Hertel-Mehlhorn). Each piece becomes one prism mesh
whose convex hull is the piece itself, so collisions and ray casts (MuJoCo intersects rays with
the mesh's faces) both see the true shape.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mapbox_earcut
import numpy as np
import shapely
from numpy.typing import NDArray

from p3at_mj.worlds.world import Obstacle, World

CYLINDER_SEGMENTS = 48
"""Vertices used to approximate a cylinder's outline in planar geometry (not in MuJoCo)."""


def yaw_quat(yaw: float) -> NDArray[np.float64]:
    """The unit quaternion ``(w, x, y, z)`` of a rotation by ``yaw`` about z (MuJoCo's order)."""
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def cross2(o: Sequence[float], a: Sequence[float], b: Sequence[float]) -> float:
    """The z component of ``(a - o) x (b - o)``."""
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def signed_area(poly: Sequence[Sequence[float]]) -> float:
    """Signed area of a polygon, positive when counter-clockwise."""
    total = 0.0
    n = len(poly)
    for i in range(n):
        x0, y0 = poly[i]
        x1, y1 = poly[(i + 1) % n]
        total += x0 * y1 - x1 * y0
    return 0.5 * total


def is_convex(poly: Sequence[Sequence[float]], eps: float = 1e-9) -> bool:
    """Whether a counter-clockwise polygon is convex (no reflex vertex)."""
    # cross2(previous, vertex, next) of each vertex, inlined, in order
    (px, py), (cx, cy) = poly[-1], poly[0]
    for nx, ny in [*poly[1:], poly[0]]:
        if (cx - px) * (ny - py) - (cy - py) * (nx - px) < -eps:
            return False
        px, py, cx, cy = cx, cy, nx, ny
    return True


def convex_pieces(poly: Sequence[Sequence[float]]) -> list[list[tuple[float, float]]]:
    """Split a simple counter-clockwise polygon into convex counter-clockwise pieces.

    Args:
        poly: The polygon's vertices.

    Returns:
        The pieces (the polygon itself when it is convex); their union is the polygon.
    """
    pts = [(float(x), float(y)) for x, y in poly]
    if is_convex(pts):
        return [pts]
    flat = np.asarray(pts, dtype=np.float64)
    tri = mapbox_earcut.triangulate_float64(flat, np.array([len(pts)], dtype=np.uint32))
    pieces: list[list[int]] = []
    for k in range(0, len(tri), 3):
        a, b, c = (int(v) for v in tri[k : k + 3])
        if cross2(pts[a], pts[b], pts[c]) < 0:
            a, b = b, a
        pieces.append([a, b, c])
    merged = True
    while merged:
        merged = False
        for i in range(len(pieces)):
            for j in range(i + 1, len(pieces)):
                union = _merge(pieces[i], pieces[j])
                if union is not None and is_convex([pts[v] for v in union]):
                    pieces[i] = union
                    del pieces[j]
                    merged = True
                    break
            if merged:
                break
    return [[pts[v] for v in piece] for piece in pieces]


def _merge(p: list[int], q: list[int]) -> list[int] | None:
    """Union of two CCW index polygons sharing exactly one edge, or None."""
    n, m = len(p), len(q)
    for i in range(n):
        b = p[(i + 1) % n]
        if b not in q:  # a polygon's vertices are distinct: b is at one place in q, if any
            continue
        j = q.index(b)
        if q[(j + 1) % m] == p[i]:
            # walk p from b around to a, then q from a (exclusive) around to b (exclusive)
            k = (j + 2) % m
            return p[i + 1 :] + p[: i + 1] + (q[k:] + q[:k])[: m - 2]
    return None


def local_outline(
    obstacle: Obstacle, segments: int = CYLINDER_SEGMENTS
) -> list[tuple[float, float]]:
    """The obstacle's outline in its own frame, counter-clockwise."""
    if obstacle.kind == "box":
        hx, hy = obstacle.size
        return [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
    if obstacle.kind == "cylinder":
        (r,) = obstacle.size
        return [
            (r * math.cos(2 * math.pi * i / segments), r * math.sin(2 * math.pi * i / segments))
            for i in range(segments)
        ]
    return [(float(x), float(y)) for x, y in obstacle.vertices]


def world_outline(obstacle: Obstacle, segments: int = CYLINDER_SEGMENTS) -> NDArray[np.float64]:
    """The obstacle's outline in the world frame as an ``(N, 2)`` array, counter-clockwise."""
    local = np.asarray(local_outline(obstacle, segments), dtype=np.float64)
    c, s = math.cos(obstacle.yaw), math.sin(obstacle.yaw)
    rot = np.array([[c, -s], [s, c]])
    outline: NDArray[np.float64] = local @ rot.T + np.array([obstacle.x, obstacle.y])
    return outline


def shapely_footprint(
    obstacle: Obstacle, outline: NDArray[np.float64] | None = None
) -> shapely.Polygon:
    """The obstacle's footprint as a shapely polygon (cylinders exact as a buffered point).

    Args:
        obstacle: The obstacle.
        outline: Its :func:`world_outline`, when the caller has it already (not for cylinders).
    """
    if obstacle.kind == "cylinder":
        centre = shapely.points(obstacle.x, obstacle.y)
        return shapely.buffer(centre, obstacle.size[0], quad_segs=16)
    return shapely.polygons(world_outline(obstacle) if outline is None else outline)


def prism(
    poly: Sequence[Sequence[float]], height: float
) -> tuple[NDArray[np.float64], NDArray[np.int32]]:
    """A closed prism over a convex counter-clockwise polygon, from z = 0 to z = height.

    Args:
        poly: The convex footprint.
        height: The prism's height (m).

    Returns:
        ``(vertices (2n, 3), faces (4n - 4, 3))`` with outward (counter-clockwise) faces.
    """
    verts, faces = prism_lists(poly, height)
    return (
        np.asarray(verts, dtype=np.float64).reshape(-1, 3),
        np.asarray(faces, dtype=np.int32).reshape(-1, 3),
    )


def prism_lists(poly: Sequence[Sequence[float]], height: float) -> tuple[list[float], list[int]]:
    """:func:`prism` as flat lists, ``(x, y, z, ...)`` and ``(a, b, c, ...)``, as a spec takes them.

    Args:
        poly: The convex footprint.
        height: The prism's height (m).

    Returns:
        The vertices and the faces, flattened row by row.
    """
    n = len(poly)
    xy = [(float(x), float(y)) for x, y in poly]
    verts = [v for x, y in xy for v in (x, y, 0.0)]
    verts += [v for x, y in xy for v in (x, y, float(height))]
    faces: list[int] = []
    for k in range(1, n - 1):
        faces += (0, k + 1, k)  # bottom, facing down
        faces += (n, n + k, n + k + 1)  # top, facing up
    for i in range(n):
        j = (i + 1) % n
        faces += (i, j, n + j)
        faces += (i, n + j, n + i)
    return verts, faces


def blocked_start(world: World, half_width: float) -> str | None:
    """Why a robot of half-width ``half_width`` collides where ``world`` starts it, or None.

    The robot's chassis, centred on its body origin, holds the disc of its half-width around that
    origin whatever its heading, so a start closer than that to an obstacle or to the arena's
    edge collides before the first step. The test is conservative: a start that passes may still
    touch an obstacle with a corner of the chassis. (A start outside the arena is refused when
    the world is read; ``p3at worlds check`` holds starts and goals to the generator's clearance.)

    Args:
        world: The world.
        half_width: The robot's half-width (m; :class:`p3at_mj.robot.RobotParams`).

    Returns:
        One phrase naming the obstacle (``obstacles[i]``) or the arena's edge; None when clear.
    """
    start = shapely.Point(*world.start[:2])
    x0, y0, x1, y1 = world.arena
    edge = min(start.x - x0, x1 - start.x, start.y - y0, y1 - start.y)
    if edge < half_width:
        return (
            f"the robot starts {edge:.3f} m from the arena's edge, under its half-width "
            f"{half_width} m"
        )
    for i, obstacle in enumerate(world.obstacles):
        shape = shapely_footprint(obstacle)
        if shape.contains(start):
            return f"the robot starts inside obstacles[{i}]"
        if (d := shape.distance(start)) < half_width:
            return (
                f"the robot starts {d:.3f} m from obstacles[{i}], under its half-width "
                f"{half_width} m"
            )
    return None
