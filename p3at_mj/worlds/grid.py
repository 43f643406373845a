"""Occupancy grid, inflation by the robot's footprint, 8-connected A* and line-of-sight smoothing.

The grid covers the arena with square cells of ``config.grid_resolution``; a cell is blocked when
its centre lies inside an obstacle or closer than the inflation radius to one (or to the arena
walls). Inflation is computed exactly from the obstacle outlines, not by dilating pixels, so the
grid is conservative only by the sampling of cell centres.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import ndimage

from p3at_mj.trajectory import path_length
from p3at_mj.worlds.geometry import local_outline, world_outline
from p3at_mj.worlds.placer import disks
from p3at_mj.worlds.world import Obstacle, World

SQRT2 = math.sqrt(2.0)


@dataclass(frozen=True)
class Grid:
    """A boolean occupancy grid over the arena.

    Attributes:
        blocked: ``(ny, nx)`` array, True where the (inflated) robot centre may not be.
        xmin: x of the grid's left edge (m).
        ymin: y of the grid's bottom edge (m).
        resolution: Cell size (m).
    """

    blocked: NDArray[np.bool_]
    xmin: float
    ymin: float
    resolution: float

    @property
    def shape(self) -> tuple[int, int]:
        """``(ny, nx)``."""
        ny, nx = self.blocked.shape
        return ny, nx

    def cell(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` of the cell that contains a point, clipped to the grid."""
        ny, nx = self.shape
        col = min(max(int((x - self.xmin) / self.resolution), 0), nx - 1)
        row = min(max(int((y - self.ymin) / self.resolution), 0), ny - 1)
        return row, col

    def centre(self, row: int, col: int) -> tuple[float, float]:
        """The world position of a cell's centre."""
        return (
            self.xmin + (col + 0.5) * self.resolution,
            self.ymin + (row + 0.5) * self.resolution,
        )

    def is_blocked(self, x: float, y: float) -> bool:
        """Whether the cell containing a point is blocked."""
        return bool(self.blocked[self.cell(x, y)])

    def line_of_sight(self, a: ArrayLike, b: ArrayLike) -> bool:
        """Whether the straight segment from ``a`` to ``b`` crosses only free cells."""
        pa = np.asarray(a, dtype=np.float64)
        pb = np.asarray(b, dtype=np.float64)
        n = max(2, math.ceil(float(np.hypot(*(pb - pa))) / (0.25 * self.resolution)) + 1)
        t = np.linspace(0.0, 1.0, n)[:, None]
        pts = pa + t * (pb - pa)
        ny, nx = self.shape
        cols = np.clip(((pts[:, 0] - self.xmin) / self.resolution).astype(np.int64), 0, nx - 1)
        rows = np.clip(((pts[:, 1] - self.ymin) / self.resolution).astype(np.int64), 0, ny - 1)
        return not bool(self.blocked[rows, cols].any())


def _segment_distance(pts: NDArray[np.float64], poly: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance from each point ``(P, 2)`` to the closed polyline ``poly`` ``(E, 2)``.

    Computed per coordinate on ``(E, P)`` arrays (a reduction over the first axis runs along
    whole rows); the arithmetic of each distance is that of the vector form ``|ap - t ab|``, and
    the square root is taken after the minimum (it is monotone and correctly rounded, so the
    result is the same to the bit).
    """
    ax, ay = poly[:, 0:1], poly[:, 1:2]
    abx, aby = _next(ax) - ax, _next(ay) - ay
    apx = pts[:, 0] - ax
    apy = pts[:, 1] - ay
    denom = np.maximum(abx * abx + aby * aby, 1e-18)
    # clipped as np.clip would, but without its overhead (a zero's sign is squared away)
    t = np.minimum(np.maximum((apx * abx + apy * aby) / denom, 0.0), 1.0)
    dx = apx - t * abx
    dy = apy - t * aby
    distance: NDArray[np.float64] = np.sqrt((dx * dx + dy * dy).min(axis=0))
    return distance


def _next(a: NDArray[np.float64]) -> NDArray[np.float64]:
    """``a`` shifted one place up its first axis, cyclically (``np.roll(a, -1, axis=0)``)."""
    return np.concatenate((a[1:], a[:1]))


def _inside(pts: NDArray[np.float64], poly: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Even-odd point-in-polygon test for ``(P, 2)`` points (on ``(E, P)`` arrays)."""
    x, y = pts[:, 0], pts[:, 1]
    x0, y0 = poly[:, 0:1], poly[:, 1:2]
    x1, y1 = _next(x0), _next(y0)
    crosses = (y0 > y) != (y1 > y)
    # an edge a row crosses is not level; a level edge's quotient is never used
    rise = np.where(y1 == y0, 1.0, y1 - y0)
    xint = x0 + (y - y0) * (x1 - x0) / rise
    inside: NDArray[np.bool_] = np.logical_xor.reduce(crosses & (x < xint), axis=0)
    return inside


NEAR_MARGIN = 1e-6
"""Slack (m) of :func:`_near`'s test, far above the rounding of the coordinates it compares."""


def _near(
    cx: NDArray[np.float64], cy: NDArray[np.float64], obstacle: Obstacle, r: float
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The cells of a window that may lie within ``r`` of a polygonal obstacle (or inside it).

    The test is on the box that bounds the outline in the obstacle's own frame, grown by ``r``
    and :data:`NEAR_MARGIN`: a cell centre outside it is farther than ``r`` from the obstacle, so
    the exact tests (:func:`_inside`, :func:`_segment_distance`) would call it free. For a
    rotated wall this box holds a fraction of the cells of the world-frame bounding box.

    Args:
        cx: The window's cell centres along x.
        cy: The window's cell centres along y.
        obstacle: The obstacle.
        r: The inflation radius.

    Returns:
        The rows and the columns (in the window) of the cells that may be blocked.
    """
    xs, ys = zip(*local_outline(obstacle), strict=True)
    grow = r + NEAR_MARGIN
    c, s = math.cos(obstacle.yaw), math.sin(obstacle.yaw)
    dx = (cx - obstacle.x)[None, :]
    dy = (cy - obstacle.y)[:, None]
    u = c * dx + s * dy
    v = c * dy - s * dx
    inside = (u >= min(xs) - grow) & (u <= max(xs) + grow)
    inside &= (v >= min(ys) - grow) & (v <= max(ys) + grow)
    rows, cols = np.nonzero(inside)
    return rows, cols


def occupancy(world: World, inflate: float | None = None, resolution: float | None = None) -> Grid:
    """Rasterise a world's obstacles and walls, inflated by a radius.

    Args:
        world: The world.
        inflate: Inflation radius (m); ``world.config.robot_radius`` when None, 0 for the bare
            obstacles.
        resolution: Cell size (m); ``world.config.grid_resolution`` when None.

    Returns:
        The grid; cells whose centre is within ``inflate`` of an obstacle or an arena wall, or
        inside an obstacle, are blocked.
    """
    r = world.config.robot_radius if inflate is None else float(inflate)
    res = world.config.grid_resolution if resolution is None else float(resolution)
    xmin, ymin, xmax, ymax = world.arena
    nx = max(1, math.ceil((xmax - xmin) / res - 1e-9))
    ny = max(1, math.ceil((ymax - ymin) / res - 1e-9))
    xs = np.asarray(xmin + (np.arange(nx) + 0.5) * res, dtype=np.float64)
    ys = np.asarray(ymin + (np.arange(ny) + 0.5) * res, dtype=np.float64)
    blocked = np.zeros((ny, nx), dtype=bool)
    blocked |= ((xs - xmin) < r)[None, :] | ((xmax - xs) < r)[None, :]
    blocked |= ((ys - ymin) < r)[:, None] | ((ymax - ys) < r)[:, None]
    for obstacle in world.obstacles:
        _stamp(blocked, obstacle, xs, ys, r, res, xmin, ymin)
    return Grid(blocked=blocked, xmin=xmin, ymin=ymin, resolution=res)


def _stamp(
    blocked: NDArray[np.bool_],
    obstacle: Obstacle,
    xs: NDArray[np.float64],
    ys: NDArray[np.float64],
    r: float,
    res: float,
    xmin: float,
    ymin: float,
) -> None:
    ny, nx = blocked.shape
    if obstacle.kind == "cylinder":
        reach = obstacle.size[0] + r
        lo = np.array([obstacle.x - reach, obstacle.y - reach])
        hi = np.array([obstacle.x + reach, obstacle.y + reach])
        poly = None
    else:
        poly = world_outline(obstacle)
        lo = poly.min(axis=0) - r
        hi = poly.max(axis=0) + r
    c0 = max(0, math.floor((lo[0] - xmin) / res))
    c1 = min(nx, math.ceil((hi[0] - xmin) / res) + 1)
    r0 = max(0, math.floor((lo[1] - ymin) / res))
    r1 = min(ny, math.ceil((hi[1] - ymin) / res) + 1)
    if c0 >= c1 or r0 >= r1:
        return
    cx, cy = xs[c0:c1], ys[r0:r1]
    if poly is None:
        hit = np.hypot(cx[None, :] - obstacle.x, cy[:, None] - obstacle.y) < obstacle.size[0] + r
        blocked[r0:r1, c0:c1] |= hit
        return
    if obstacle.kind == "box":
        sure, undecided = _box_cells(cx, cy, obstacle, r)
        blocked[r0:r1, c0:c1] |= sure
        rows, cols = np.nonzero(undecided)
    else:
        rows, cols = _near(cx, cy, obstacle, r)
        # the polygon holds the disk of its inner radius about its centre (star-shaped) and
        # lies in that of its outer radius
        ring = disks(obstacle)
        centre = np.hypot(cx[cols] - obstacle.x, cy[rows] - obstacle.y)
        sure = centre < ring.inner + r - BOX_MARGIN
        blocked[r0 + rows[sure], c0 + cols[sure]] = True
        open_ = ~sure & (centre < ring.outer + r + BOX_MARGIN)
        rows, cols = rows[open_], cols[open_]
    if not len(rows):
        return
    pts = np.column_stack((cx[cols], cy[rows]))
    inside = _inside(pts, poly)
    if r > 0:
        out = np.flatnonzero(~inside)
        inside[out] = _segment_distance(pts[out], poly) < r
    blocked[r0 + rows[inside], c0 + cols[inside]] = True


BOX_MARGIN = 1e-7
"""Distance (m) from the threshold within which a closed-form test (:func:`_box_cells`, a
polygon's inner disk) leaves a cell to the exact tests: far above the rounding of the closed
forms and of the outlines (about 1e-14 m)."""


def _box_cells(
    cx: NDArray[np.float64], cy: NDArray[np.float64], obstacle: Obstacle, r: float
) -> tuple[NDArray[np.bool_], NDArray[np.bool_]]:
    """The cells of a window a box surely blocks, and those left to the exact tests.

    A cell centre's distance to the box is found in the box's own frame in closed form; a cell
    farther than :data:`BOX_MARGIN` from the inflation radius is decided by it (the exact tests
    on the outline would decide it the same way), and the rest are left undecided.

    Returns:
        Per cell of the window, whether it is surely blocked, and whether it is undecided.
    """
    hx, hy = obstacle.size
    c, s = math.cos(obstacle.yaw), math.sin(obstacle.yaw)
    dx = (cx - obstacle.x)[None, :]
    dy = (cy - obstacle.y)[:, None]
    u = np.abs(c * dx + s * dy) - hx
    v = np.abs(c * dy - s * dx) - hy
    if r > 0:
        ex, ey = np.maximum(u, 0.0), np.maximum(v, 0.0)
        reach = ex * ex + ey * ey
        sure = reach < (r - BOX_MARGIN) ** 2
        undecided = (reach < (r + BOX_MARGIN) ** 2) & ~sure
    else:
        sure = (u < -BOX_MARGIN) & (v < -BOX_MARGIN)
        undecided = (u < BOX_MARGIN) & (v < BOX_MARGIN) & ~sure
    return sure, undecided


def astar(
    grid: Grid, start: tuple[int, int], goal: tuple[int, int]
) -> list[tuple[int, int]] | None:
    """8-connected A* with the octile heuristic; diagonal moves may not cut blocked corners.

    Args:
        grid: The (inflated) occupancy grid.
        start: Start cell ``(row, col)``.
        goal: Goal cell ``(row, col)``.

    Returns:
        The cells from start to goal inclusive, or None when the goal is unreachable.
    """
    ny, nx = grid.shape
    if grid.blocked[start] or grid.blocked[goal]:
        return None
    w = nx + 2
    free = np.zeros((ny + 2, nx + 2), dtype=bool)
    free[1:-1, 1:-1] = ~grid.blocked
    freel = free.ravel().tolist()
    s = (start[0] + 1) * w + start[1] + 1
    g = (goal[0] + 1) * w + goal[1] + 1
    gr, gc = divmod(g, w)
    straight = (1, -1, w, -w)
    diagonal = ((w + 1, 1, w), (w - 1, -1, w), (-w + 1, 1, -w), (-w - 1, -1, -w))
    cost = {s: 0.0}
    parent = {s: -1}
    closed = set()
    heap = [(0.0, 0.0, s)]
    while heap:
        _, _neg_g, u = heapq.heappop(heap)
        if u in closed:
            continue
        if u == g:
            break
        closed.add(u)
        gu = cost[u]
        for step in straight:
            v = u + step
            if freel[v] and v not in closed:
                nv = gu + 1.0
                if nv < cost.get(v, math.inf):
                    cost[v] = nv
                    parent[v] = u
                    vr, vc = divmod(v, w)
                    dr, dc = abs(vr - gr), abs(vc - gc)
                    h = (dr + dc) + (SQRT2 - 2.0) * min(dr, dc)
                    heapq.heappush(heap, (nv + h, -nv, v))
        for step, a, b in diagonal:
            v = u + step
            if freel[v] and freel[u + a] and freel[u + b] and v not in closed:
                nv = gu + SQRT2
                if nv < cost.get(v, math.inf):
                    cost[v] = nv
                    parent[v] = u
                    vr, vc = divmod(v, w)
                    dr, dc = abs(vr - gr), abs(vc - gc)
                    h = (dr + dc) + (SQRT2 - 2.0) * min(dr, dc)
                    heapq.heappush(heap, (nv + h, -nv, v))
    if g not in parent:
        return None
    cells: list[tuple[int, int]] = []
    u = g
    while u != -1:
        r, c = divmod(u, w)
        cells.append((r - 1, c - 1))
        u = parent[u]
    cells.reverse()
    return cells


def shortcut(grid: Grid, points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    """Remove waypoints that are not needed for line of sight (greedy string pulling).

    Args:
        grid: The inflated grid the path must stay free on.
        points: The path, start first.

    Returns:
        A sub-sequence of ``points`` with the same endpoints whose segments are all collision-free
        on ``grid``.
    """
    if len(points) <= 2:
        return list(points)
    out = [points[0]]
    i = 0
    n = len(points)
    while i < n - 1:
        j = i + 1
        while j + 1 < n and grid.line_of_sight(points[i], points[j + 1]):
            j += 1
        out.append(points[j])
        i = j
    return out


def reference_path(
    world: World, grid: Grid | None = None
) -> tuple[list[tuple[float, float]], float] | None:
    """The reference path from start to goal: A* on the inflated grid, then shortcut twice.

    Args:
        world: The world.
        grid: Its inflated grid (computed when None).

    Returns:
        ``(path, length)`` with ``path[0]`` the start and ``path[-1]`` the goal, or None when the
        goal cannot be reached.
    """
    grid = occupancy(world) if grid is None else grid
    path = route(grid, (world.start[0], world.start[1]), (world.goal[0], world.goal[1]))
    return None if path is None else (path, path_length(path))


def route(
    grid: Grid, start: tuple[float, float], goal: tuple[float, float]
) -> list[tuple[float, float]] | None:
    """A* from the cell of ``start`` to the cell of ``goal``, then shortcut twice.

    The cells' centres are rounded to 0.1 mm (as a world stores its reference path, so the
    stored path is exactly the one checked for sight); the path starts at ``start`` and ends at
    ``goal`` themselves.

    Returns:
        The path, or None when the goal's cell cannot be reached.
    """
    cells = astar(grid, grid.cell(*start), grid.cell(*goal))
    if cells is None:
        return None
    points = [(round(x, 4), round(y, 4)) for x, y in (grid.centre(r, c) for r, c in cells)]
    points[0] = start
    points[-1] = goal
    return shortcut(grid, shortcut(grid, points))


def connected(grid: Grid, start: tuple[int, int], goal: tuple[int, int]) -> bool:
    """Whether :func:`astar` would find a path, without searching for it.

    A* may not cut blocked corners, so every diagonal move it makes can be replaced by two
    straight ones: reachability is 4-connectivity of the free cells, which a connected-component
    labelling (in C) answers in a fraction of the search's time.

    Args:
        grid: The (inflated) occupancy grid.
        start: Start cell ``(row, col)``.
        goal: Goal cell ``(row, col)``.

    Returns:
        True when both cells are free and in the same 4-connected component.
    """
    if grid.blocked[start] or grid.blocked[goal]:
        return False
    labels, _ = ndimage.label(~grid.blocked)
    return bool(labels[start] == labels[goal])
