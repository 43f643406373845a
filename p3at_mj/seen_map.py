"""A planner that remembers what its rays have seen: A* on the map of its own lidar hits.

Between the reactive agents (the learners, APF and DWA see the present 9 rays and the goal) and the
map-aware ceiling (:mod:`p3at_mj.pursuit`, which knows every obstacle), this planner knows its pose
and the arena's bounds and remembers every hit its 9 rays have returned within ``reach`` (by
default the env's ``range_scale``, the farthest the learner's observation tells apart), and takes
every cell no ray has hit as free. It plans on that map with A* and the map baseline's inflation
rule, replans whenever its rays mark a cell not marked before, and follows the path with the map
baseline's pure pursuit and lookahead search, checked against the obstacles seen so far.

Its success on a suite is a reference for an agent with the learner's sensor and a perfect memory
of what it sensed and where (a lower bound on what such an agent can do, since a better rule may
do more), not a fair competitor: no learner is given its pose. A wall end between two rays is seen
only once a ray falls on it, as for the learner.

**The seen map.** Hits are marked on two grids over the arena, of the search's resolution and of
the world's A* resolution, and so is the stretch between the hits of two adjacent rays where
they lie closer than twice the rule's clearance (no robot passes between them, so closing it loses
no way); the Euclidean distance transform of each gives every cell's distance to
the nearest hit's cell, and a grid inflated by a radius is that distance below the radius (the
search's grids, which keep the rule's clearance, add half a cell's diagonal: the most a hit's
cell centre can lie off the hit; the A* grid plans as the map baseline's). The arena's edges
count as seen. Within the planning inflation of the robot, the cells at least as far from every
hit as the robot's own are left free for its search (it stands where it stands, and may move
away from what is near but not through it), as is the goal's cell. It reads the env's ray
readings (``NavEnv.ranges``), not the observation, as the APF and DWA planners do: under the
robustness sweep's range noise and dropout it sees the clean rays.

**When no path exists** on the seen map at the smallest inflation (hits close every way), the
straight line to the goal is the path, and the lookahead search keeps the robot off what it has
seen until new hits open or close a way.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray
from scipy import ndimage

from p3at_mj.dwa import lidar_hits
from p3at_mj.errors import InputError
from p3at_mj.pursuit import Plan, PursuitConfig, PursuitPlanner, arc_lengths
from p3at_mj.trajectory import path_length
from p3at_mj.worlds.grid import Grid, connected, route

if TYPE_CHECKING:
    from p3at_mj.env import NavEnv
    from p3at_mj.worlds.world import World


class SeenMap:
    """The hits seen so far in one world, and their distance fields.

    Args:
        arena: ``(xmin, ymin, xmax, ymax)`` of the arena (m).
        resolution: Cell size (m).
        pad: Added to every inflation radius (m): half a cell's diagonal makes a grid safe (a
            hit is kept as its cell, whose centre may lie that far off the hit), 0 keeps the
            plain cell-centre distances.
    """

    def __init__(
        self, arena: tuple[float, float, float, float], resolution: float, pad: float = 0.0
    ) -> None:
        self.pad = float(pad)
        xmin, ymin, xmax, ymax = (float(v) for v in arena)
        self.xmin, self.ymin, self.resolution = xmin, ymin, float(resolution)
        nx = max(1, math.ceil((xmax - xmin) / self.resolution - 1e-9))
        ny = max(1, math.ceil((ymax - ymin) / self.resolution - 1e-9))
        self.hits = np.zeros((ny, nx), dtype=bool)
        xs = xmin + (np.arange(nx) + 0.5) * self.resolution
        ys = ymin + (np.arange(ny) + 0.5) * self.resolution
        edge_x = np.minimum(xs - xmin, xmax - xs)
        edge_y = np.minimum(ys - ymin, ymax - ys)
        self._edge = np.minimum(edge_x[None, :], edge_y[:, None])
        self._distance: NDArray[np.float64] | None = None

    def add(self, points: NDArray[np.float64]) -> bool:
        """Mark hit points ``(n, 2)`` (world frame); whether any fell in a cell not marked yet."""
        if len(points) == 0:
            return False
        ny, nx = self.hits.shape
        cols = np.floor((points[:, 0] - self.xmin) / self.resolution).astype(np.int64)
        rows = np.floor((points[:, 1] - self.ymin) / self.resolution).astype(np.int64)
        inside = (cols >= 0) & (cols < nx) & (rows >= 0) & (rows < ny)
        rows, cols = rows[inside], cols[inside]
        new = bool(len(rows)) and not bool(self.hits[rows, cols].all())
        if new:
            self.hits[rows, cols] = True
            self._distance = None
        return new

    def invalidate(self) -> None:
        """Drop the distance field (the hits were changed from outside :meth:`add`)."""
        self._distance = None

    def distance(self) -> NDArray[np.float64]:
        """Each cell centre's distance to the nearest hit or arena edge (m)."""
        if self._distance is None:
            to_hit = (
                ndimage.distance_transform_edt(~self.hits) * self.resolution
                if self.hits.any()
                else np.full(self.hits.shape, np.inf)
            )
            self._distance = np.minimum(to_hit, self._edge)
        return self._distance

    def grid(self, radius: float) -> Grid:
        """The seen obstacles inflated by ``radius`` plus the map's ``pad`` (m)."""
        blocked = self.distance() < radius + self.pad
        return Grid(blocked=blocked, xmin=self.xmin, ymin=self.ymin, resolution=self.resolution)

    def planning_grid(
        self, radius: float, here: tuple[float, float], goal: tuple[float, float]
    ) -> Grid:
        """:meth:`grid` with a way out for the robot and the goal's cell free.

        Within ``radius`` of the robot (which stands where it stands) the cells at least as far
        from every hit as the robot's own are free, so a path may lead away from what is near
        but never through it.
        """
        grid = self.grid(radius)
        blocked = grid.blocked.copy()
        distance = self.distance()
        r0, c0 = grid.cell(*here)
        ny, nx = blocked.shape
        n = math.ceil(radius / self.resolution) + 1
        rows = slice(max(0, r0 - n), min(ny, r0 + n + 1))
        cols = slice(max(0, c0 - n), min(nx, c0 + n + 1))
        ys = self.ymin + (np.arange(ny)[rows] + 0.5) * self.resolution
        xs = self.xmin + (np.arange(nx)[cols] + 0.5) * self.resolution
        near = (xs[None, :] - here[0]) ** 2 + (ys[:, None] - here[1]) ** 2 <= radius**2
        away = distance[rows, cols] >= distance[r0, c0]
        blocked[rows, cols] &= ~(near & away)
        blocked[grid.cell(*goal)] = False
        return Grid(blocked=blocked, xmin=grid.xmin, ymin=grid.ymin, resolution=grid.resolution)


class SeenMapPlanner(PursuitPlanner):
    """The seen-map baseline, usable as a policy on :class:`p3at_mj.env.NavEnv`.

    Args:
        speeds: Forward speed of each action (m/s).
        yaw_rates: Yaw rate of each action (rad/s).
        dt: Control period (s).
        clearance: The centre's clearance the episode rules demand (m).
        ray_angles: The rays' directions in the robot frame (rad, left positive).
        reach: Hits at this range or beyond are not remembered (m).
        lidar_offset: ``(x, y)`` of the ray origin in the robot frame (m).
        config: Path, pursuit and search settings (those of the map baseline).
        remember: Keep every hit of the episode; False keeps only the present scan's (the same
            planner without memory, the control that says what the memory buys).

    Raises:
        InputError: As :class:`~p3at_mj.pursuit.PursuitPlanner`, or ``reach`` not positive.
    """

    def __init__(
        self,
        speeds: NDArray[np.float64],
        yaw_rates: NDArray[np.float64],
        dt: float,
        clearance: float,
        ray_angles: NDArray[np.float64],
        reach: float,
        lidar_offset: tuple[float, float] = (0.0, 0.0),
        config: PursuitConfig | None = None,
        remember: bool = True,
    ) -> None:
        super().__init__(speeds, yaw_rates, dt, clearance, config)
        self.remember = bool(remember)
        if not reach > 0:
            raise InputError(f"seen-map reach must be positive, got {reach!r}")
        self.ray_angles = np.asarray(ray_angles, dtype=np.float64)
        self.reach = float(reach)
        self.lidar_offset = np.asarray(lidar_offset, dtype=np.float64)
        self._fine: SeenMap | None = None
        self._coarse: SeenMap | None = None
        self.replans = 0

    @classmethod
    def for_env(
        cls, env: gym.Env, config: PursuitConfig | None = None, remember: bool = True
    ) -> SeenMapPlanner:
        """A planner for a :class:`~p3at_mj.env.NavEnv`: hits within its ``range_scale``."""
        nav = cast("NavEnv", env.unwrapped)
        reach = min(float(nav.range_scale), float(nav.max_range))
        ox, oy = nav.robot.lidar_offset
        return cls(
            nav.action_speeds,
            nav.action_yaw_rates,
            nav.dt,
            cls.rule_clearance(env),
            nav.ray_angles,
            reach,
            (float(ox), float(oy)),
            config,
            remember,
        )

    def start(self, world: World) -> None:
        """Forget what was seen: a new episode in ``world``."""
        self._world = world
        fine = self.config.resolution
        self._fine = SeenMap(world.arena, fine, pad=fine / math.sqrt(2.0))
        self._coarse = SeenMap(world.arena, world.config.grid_resolution)
        self._plan = None
        self._progress = 0.0
        self.replans = 0

    def _forget(self) -> None:
        """Clear the seen hits but keep the plan and the progress along it."""
        assert self._fine is not None and self._coarse is not None
        for seen in (self._fine, self._coarse):
            seen.hits[:] = False
            seen.invalidate()

    def observe(self, pose: tuple[float, float, float], ranges: NDArray[np.float64]) -> bool:
        """Remember the hits of ``ranges`` read at ``pose``; whether any cell is new."""
        assert self._fine is not None and self._coarse is not None
        local = scan_points(
            ranges,
            self.ray_angles,
            self.reach,
            self.lidar_offset,
            2.0 * self.clearance,
            0.5 * self.config.resolution,
        )
        x, y, yaw = pose
        c, s = math.cos(yaw), math.sin(yaw)
        points = np.column_stack(
            (x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1])
        )
        fine = self._fine.add(points)
        coarse = self._coarse.add(points)
        return fine or coarse

    def replan(self, world: World, pose: tuple[float, float, float]) -> Plan:
        """The path from ``pose`` to the goal on the seen map, with the map baseline's rule."""
        assert self._fine is not None and self._coarse is not None
        c = self.config
        here = (float(pose[0]), float(pose[1]))
        goal = (float(world.goal[0]), float(world.goal[1]))
        paths: list[tuple[float, list[tuple[float, float]], float]] = []
        for radius in sorted(c.inflations, reverse=True):
            grid = self._coarse.planning_grid(radius, here, goal)
            if not connected(grid, grid.cell(*here), grid.cell(*goal)):
                continue
            found = route(grid, here, goal)
            if found is not None:
                paths.append((radius, found, path_length(found)))
        if paths:
            shortest = paths[-1][2]
            radius, way, _ = next(p for p in paths if p[2] <= c.detour * shortest)
        else:
            radius, way = min(c.inflations), [here, goal]
        path = np.asarray(way, dtype=np.float64)
        self.replans += 1
        return Plan(
            path=path,
            arc=arc_lengths(path),
            inflation=radius,
            rule=self._fine.grid(self.clearance),
            safe=self._fine.grid(self.clearance + c.margin),
        )

    def act(self, env: gym.Env) -> int:
        """The action for a :class:`~p3at_mj.env.NavEnv` in its current state.

        A new episode (step 0) or world starts with an empty map.

        Args:
            env: The env (or a wrapper of it).

        Returns:
            The action index.
        """
        nav = cast("NavEnv", env.unwrapped)
        if self._fine is None or nav.world is not self._world or nav.steps == 0:
            self.start(nav.world)
        elif not self.remember:
            self._forget()
        pose = nav.pose
        new = self.observe(pose, nav.ranges)
        plan = self._plan
        if plan is None or new:
            plan = self._plan = self.replan(nav.world, pose)
            self._progress = 0.0
        elif new or not self.remember:  # the present scan alone: its grids always anew
            assert self._fine is not None
            plan = self._plan = Plan(
                path=plan.path,
                arc=plan.arc,
                inflation=plan.inflation,
                rule=self._fine.grid(self.clearance),
                safe=self._fine.grid(self.clearance + self.config.margin),
            )
        return self.choose(plan, pose)


def scan_points(
    ranges: NDArray[np.float64],
    ray_angles: NDArray[np.float64],
    reach: float,
    lidar_offset: NDArray[np.float64],
    narrowest: float,
    spacing: float,
) -> NDArray[np.float64]:
    """The hits of one scan in the robot frame, and the gaps no robot passes, filled.

    A gap between two adjacent rays' hits narrower than ``narrowest`` gets points every
    ``spacing`` along it.
    """
    r = np.asarray(ranges, dtype=np.float64)
    hit = r < reach - 1e-6
    points = lidar_hits(r, ray_angles, reach, lidar_offset)
    index = np.flatnonzero(hit)
    fill = []
    for k in range(len(index) - 1):
        if index[k + 1] != index[k] + 1:
            continue  # a ray between them saw nothing within the reach
        a, b = points[k], points[k + 1]
        gap = float(np.hypot(*(b - a)))
        if gap < narrowest:
            t = np.linspace(0.0, 1.0, max(2, math.ceil(gap / spacing) + 1))[1:-1, None]
            fill.append(a + t * (b - a))
    return np.concatenate([points, *fill]) if fill else points


__all__ = ["SeenMap", "SeenMapPlanner", "scan_points"]
