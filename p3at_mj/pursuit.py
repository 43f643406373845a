"""A map-aware baseline: the A* path on the world's own grid, followed through the five actions.

The ceiling of the benchmark rather than a fair competitor: this planner knows the world's
obstacles and its true pose, where the learner and the APF and DWA planners see 9 rays and the
goal's bearing. It drives the same robot through the same interface,
:meth:`~p3at_mj.env.NavEnv.step` with one of the five steering actions, at the env's control
period and within its episode limits.

**Path.** A* on the world's occupancy grid (:mod:`p3at_mj.worlds.grid`, shortcut twice as the
world's stored reference path), inflated by the largest radius of
:attr:`PursuitConfig.inflations` at which a path exists and is at most
:attr:`PursuitConfig.detour` times the one at the smallest. The episode ends when a ray reads less
than ``d_o`` (0.35 m from the lidar, which sits on the robot's centre) or the chassis box touches
an obstacle (its corners are ``footprint_radius``, 0.355 m, from the centre), so the centre must
keep about 0.355 m from every obstacle: the smallest inflation (0.36 m) is that rule, and the
larger ones leave room for pure pursuit's corner cutting and the drive's lag where the world has
it.

**Pure pursuit.** A lookahead point :attr:`PursuitConfig.lookahead` along the path ahead of the
robot's projection on it asks for the curvature ``2 sin(alpha) / L``; the action whose yaw rate is
nearest to that curvature times the forward speed is taken.

**Lookahead search.** The robot cannot stop or turn on the spot (every action drives forward), so
pure pursuit alone runs into corners it cuts. With :attr:`PursuitConfig.depth` > 0 every sequence
of ``depth`` actions is rolled out as arcs of the actions' ``(speed, yaw rate)`` over the control
period and checked against the occupancy grid inflated by the rule's clearance plus
:attr:`PursuitConfig.margin`: pure pursuit's action is kept when some sequence starting with it
stays clear; otherwise the clear sequence whose end lies furthest along the path (less its
distance from it) gives the action. Without a clear sequence at the margin the rule's clearance
alone is used, and without one there the sequence that stays clear longest.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.errors import InputError
from p3at_mj.worlds.grid import Grid, connected, occupancy, reference_path

if TYPE_CHECKING:
    from p3at_mj.env import NavEnv
    from p3at_mj.worlds.world import World


@dataclass(frozen=True)
class PursuitConfig:
    """Path inflation, pure pursuit and lookahead search settings.

    Attributes:
        inflations: Inflation radii (m) to plan at, largest first; the last must keep the episode
            rule's clearance (:meth:`PursuitPlanner.rule_clearance`).
        detour: A path at a larger inflation is taken only when at most this many times as long
            as the one at the smallest.
        lookahead: Pure pursuit's lookahead distance along the path (m).
        depth: Actions per sequence of the lookahead search; 0 is pure pursuit alone.
        margin: Clearance (m) beyond the rule's that the search keeps when it can.
        resolution: Cell size (m) of the grids the search checks.
        samples: Points checked per control period of a rolled-out arc.
        lateral_weight: Weight of the distance from the path against progress along it in the
            search's score.
    """

    inflations: tuple[float, ...] = (0.6, 0.5, 0.45, 0.4, 0.36)
    detour: float = 1.5
    lookahead: float = 0.6
    depth: int = 3
    margin: float = 0.1
    resolution: float = 0.05
    samples: int = 4
    lateral_weight: float = 1.0

    def __post_init__(self) -> None:
        """Reject settings no planner can use.

        Raises:
            InputError: A field out of range, named with its value.
        """
        checks = (
            ("inflations", self.inflations, len(self.inflations) > 0 and min(self.inflations) > 0),
            ("detour", self.detour, self.detour >= 1.0),
            ("lookahead", self.lookahead, self.lookahead > 0),
            ("depth", self.depth, 0 <= self.depth <= 6),
            ("margin", self.margin, self.margin >= 0),
            ("resolution", self.resolution, self.resolution > 0),
            ("samples", self.samples, self.samples >= 1),
            ("lateral_weight", self.lateral_weight, self.lateral_weight >= 0),
        )
        for name, value, ok in checks:
            if not ok:
                raise InputError(f"PursuitConfig field {name!r} = {value!r} is out of range")


@dataclass(frozen=True)
class Plan:
    """What the planner knows of one world.

    Attributes:
        path: The path ``(N, 2)`` from start to goal.
        arc: Distance along the path of each of its points ``(N,)`` (m).
        inflation: The inflation radius the path was planned at (m).
        rule: The grid inflated by the episode rule's clearance.
        safe: The grid inflated by the rule's clearance plus the margin.
    """

    path: NDArray[np.float64]
    arc: NDArray[np.float64]
    inflation: float
    rule: Grid
    safe: Grid


def bottleneck(world: World, top: float = 1.0, tolerance: float = 0.005) -> float:
    """The largest inflation radius at which start and goal stay connected on the world's grid.

    The clearance of the narrowest pass the best route must take (to ``tolerance``), found by
    bisection on :func:`p3at_mj.worlds.grid.connected`.

    Args:
        world: The world.
        top: The largest radius tried (m).
        tolerance: Precision of the answer (m).

    Returns:
        The radius (m); 0 when start and goal are apart even on the bare grid.
    """
    sx, sy, _ = world.start
    gx, gy = world.goal

    def joined(radius: float) -> bool:
        grid = occupancy(world, inflate=radius)
        return connected(grid, grid.cell(sx, sy), grid.cell(gx, gy))

    lo, hi = 0.0, float(top)
    if not joined(lo):
        return 0.0
    if joined(hi):
        return hi
    while hi - lo > tolerance:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if joined(mid) else (lo, mid)
    return lo


FAILURE_CAUSES: tuple[str, ...] = ("world", "start", "path", "time")
"""Why an episode of the map baseline failed (:func:`failure_cause`)."""


def failure_cause(
    outcome: str, narrowest: float, clearance: float, progress: float, start_stretch: float = 1.0
) -> str | None:
    """Why an episode failed: the world, the drive at the start or along the path, or time.

    Args:
        outcome: ``success``, ``collision`` or ``timeout``.
        narrowest: The world's :func:`bottleneck` (m).
        clearance: The clearance the episode rules demand (:meth:`PursuitPlanner.rule_clearance`).
        progress: How far along its path the robot came (m).
        start_stretch: A collision within this far along the path is the start's.

    Returns:
        None for a success; ``world`` when every route has a pass narrower than ``clearance``,
        ``start`` for a collision while turning from the start heading onto the path, ``path``
        for a collision further along it (the discrete actions did not follow the path's
        turn), ``time`` for a timeout.
    """
    if outcome == "success":
        return None
    if outcome == "timeout":
        return "time"
    if narrowest < clearance:
        return "world"
    return "start" if progress < start_stretch else "path"


def arc_rollouts(
    speeds: NDArray[np.float64],
    yaw_rates: NDArray[np.float64],
    sequences: NDArray[np.int64],
    pose: tuple[float, float, float],
    dt: float,
    samples: int,
) -> NDArray[np.float64]:
    """Positions along every action sequence, each action held as an arc for ``dt``.

    Args:
        speeds: Forward speed of each action (m/s).
        yaw_rates: Yaw rate of each action (rad/s).
        sequences: ``(S, depth)`` action indices.
        pose: The start ``(x, y, yaw)``.
        dt: Control period (s).
        samples: Points per control period.

    Returns:
        ``(S, depth * samples, 2)`` positions, in time order, the start left out.
    """
    n, depth = sequences.shape
    x = np.full(n, pose[0])
    y = np.full(n, pose[1])
    yaw = np.full(n, pose[2])
    fractions = np.arange(1, samples + 1) / samples
    out = np.empty((n, depth * samples, 2))
    for j in range(depth):
        v = speeds[sequences[:, j]][:, None]
        w = yaw_rates[sequences[:, j]][:, None]
        t = dt * fractions[None, :]
        half = 0.5 * w * t
        chord = v * t * np.sinc(half / math.pi)  # exact arc: chord along the mean heading
        heading = yaw[:, None] + half
        out[:, j * samples : (j + 1) * samples, 0] = x[:, None] + chord * np.cos(heading)
        out[:, j * samples : (j + 1) * samples, 1] = y[:, None] + chord * np.sin(heading)
        x, y = out[:, (j + 1) * samples - 1, 0], out[:, (j + 1) * samples - 1, 1]
        yaw = yaw + w[:, 0] * dt
    return out


def blocked_at(grid: Grid, points: NDArray[np.float64]) -> NDArray[np.bool_]:
    """Whether each point ``(..., 2)`` lies in a blocked cell (points off the grid are blocked)."""
    ny, nx = grid.shape
    cols = np.floor((points[..., 0] - grid.xmin) / grid.resolution).astype(np.int64)
    rows = np.floor((points[..., 1] - grid.ymin) / grid.resolution).astype(np.int64)
    inside = (cols >= 0) & (cols < nx) & (rows >= 0) & (rows < ny)
    hit = grid.blocked[np.clip(rows, 0, ny - 1), np.clip(cols, 0, nx - 1)]
    return hit | ~inside


def project(
    plan: Plan, points: NDArray[np.float64], lo: float, hi: float
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Nearest points on the path's stretch ``[lo, hi]`` (m along it) to each of ``points``.

    Args:
        plan: The plan.
        points: ``(M, 2)`` positions.
        lo: Start of the stretch (m along the path).
        hi: End of the stretch (m along the path).

    Returns:
        ``(s, d)``: distance along the path of each nearest point and the distance to it (m).
    """
    a, b = plan.path[:-1], plan.path[1:]
    keep = (plan.arc[1:] >= lo) & (plan.arc[:-1] <= hi)
    if not keep.any():
        keep[-1] = True
    a, b, s0 = a[keep], b[keep], plan.arc[:-1][keep]
    ab = b - a
    length = np.maximum(np.hypot(ab[:, 0], ab[:, 1]), 1e-12)
    ap = points[:, None, :] - a[None, :, :]
    t = np.clip((ap * ab[None]).sum(axis=2) / length**2, 0.0, 1.0)
    gap = np.hypot(*(ap - t[..., None] * ab[None]).transpose(2, 0, 1))
    best = np.argmin(gap, axis=1)
    rows = np.arange(len(points))
    return s0[best] + t[rows, best] * length[best], gap[rows, best]


def arc_lengths(path: NDArray[np.float64]) -> NDArray[np.float64]:
    """Distance along a path ``(N, 2)`` of each of its points ``(N,)`` (m), 0 at the first."""
    steps = np.hypot(*np.diff(path, axis=0).T)
    return np.concatenate(([0.0], np.cumsum(steps)))


def point_at(plan: Plan, s: float) -> NDArray[np.float64]:
    """The path's point ``s`` metres along it (clipped to its ends)."""
    s = min(max(s, 0.0), float(plan.arc[-1]))
    return np.array([np.interp(s, plan.arc, plan.path[:, k]) for k in range(2)])


class PursuitPlanner:
    """The map-aware baseline, usable as a policy on :class:`p3at_mj.env.NavEnv`.

    Args:
        speeds: Forward speed of each action (m/s), as ``NavEnv.action_speeds``.
        yaw_rates: Yaw rate of each action (rad/s), as ``NavEnv.action_yaw_rates``.
        dt: Control period (s).
        clearance: The distance (m) the robot's centre must keep from every obstacle under the
            episode rules (:meth:`rule_clearance`).
        config: Path, pursuit and search settings.

    Raises:
        InputError: The smallest inflation is below ``clearance``, or ``dt`` is not positive.
    """

    def __init__(
        self,
        speeds: NDArray[np.float64],
        yaw_rates: NDArray[np.float64],
        dt: float,
        clearance: float,
        config: PursuitConfig | None = None,
    ) -> None:
        self.config = config or PursuitConfig()
        if min(self.config.inflations) < clearance:
            raise InputError(
                f"PursuitConfig field 'inflations' = {self.config.inflations!r}: the smallest "
                f"must keep the episode rule's clearance of {clearance:.3f} m"
            )
        if dt <= 0:
            raise InputError(f"control period dt must be positive, got {dt!r}")
        self.speeds = np.asarray(speeds, dtype=np.float64)
        self.yaw_rates = np.asarray(yaw_rates, dtype=np.float64)
        self.dt = float(dt)
        self.clearance = float(clearance)
        n = len(self.speeds)
        self.sequences = np.array(
            list(itertools.product(range(n), repeat=self.config.depth)), dtype=np.int64
        ).reshape(n**self.config.depth, self.config.depth)
        self._world: World | None = None
        self._plan: Plan | None = None
        self._progress = 0.0
        self.kept = True
        """Whether the last :meth:`choose` took pure pursuit's action (the search kept it)."""

    @staticmethod
    def rule_clearance(env: gym.Env) -> float:
        """The centre's clearance the episode rules demand: ``d_o`` or the chassis' corners."""
        nav = cast("NavEnv", env.unwrapped)
        return max(float(nav.reward_config.d_o), float(nav.robot.footprint_radius))

    @classmethod
    def for_env(cls, env: gym.Env, config: PursuitConfig | None = None) -> PursuitPlanner:
        """A planner for a :class:`~p3at_mj.env.NavEnv` (or a wrapper of it)."""
        nav = cast("NavEnv", env.unwrapped)
        clearance = cls.rule_clearance(env)
        return cls(nav.action_speeds, nav.action_yaw_rates, nav.dt, clearance, config)

    def plan(self, world: World) -> Plan:
        """The path and the search's grids for ``world``.

        Raises:
            InputError: No path joins start and goal at the smallest inflation.
        """
        c = self.config
        paths = []
        for radius in sorted(c.inflations, reverse=True):
            found = reference_path(world, occupancy(world, inflate=radius))
            if found is not None:
                paths.append((radius, found))
        if not paths:
            raise InputError(
                f"world {world.id!r}: no path joins start {tuple(world.start[:2])} and goal "
                f"{tuple(world.goal)} with {min(c.inflations):.3f} m of clearance "
                "(field 'inflations' of the map baseline)"
            )
        shortest = paths[-1][1][1]
        radius, (points, _) = next(p for p in paths if p[1][1] <= c.detour * shortest)
        path = np.asarray(points, dtype=np.float64)
        arc = arc_lengths(path)
        rule = occupancy(world, inflate=self.clearance, resolution=c.resolution)
        safe = occupancy(world, inflate=self.clearance + c.margin, resolution=c.resolution)
        return Plan(path=path, arc=arc, inflation=radius, rule=rule, safe=safe)

    def pursuit_action(self, plan: Plan, pose: tuple[float, float, float], s: float) -> int:
        """Pure pursuit's action from ``pose`` with the robot ``s`` metres along the path."""
        x, y, yaw = pose
        tx, ty = point_at(plan, s + self.config.lookahead)
        dx, dy = tx - x, ty - y
        distance = max(math.hypot(dx, dy), 1e-6)
        alpha = math.atan2(dy, dx) - yaw
        if math.cos(alpha) < 0:  # the point lies behind: turn as hard as its side asks
            turns = self.yaw_rates
            return int(np.argmax(turns) if math.sin(alpha) > 0 else np.argmin(turns))
        wanted = 2.0 * math.sin(alpha) / distance * float(self.speeds[0])
        return int(np.argmin(np.abs(self.yaw_rates - wanted)))

    def choose(self, plan: Plan, pose: tuple[float, float, float]) -> int:
        """The action from ``pose`` on ``plan`` (updates the robot's progress along the path)."""
        c = self.config
        here = np.array([pose[:2]])
        window = 2.0 * c.lookahead + float(np.max(self.speeds)) * self.dt
        s, _ = project(plan, here, self._progress - 0.5, self._progress + window)
        self._progress = max(self._progress, float(s[0]))
        action = self.pursuit_action(plan, pose, self._progress)
        self.kept = True
        if c.depth == 0:
            return action
        points = arc_rollouts(self.speeds, self.yaw_rates, self.sequences, pose, self.dt, c.samples)
        reach = float(np.max(self.speeds)) * self.dt * c.depth
        ends, gaps = project(
            plan, points[:, -1], self._progress - 0.5, self._progress + window + reach
        )
        score = ends - c.lateral_weight * gaps
        first = self.sequences[:, 0]
        for grid in (plan.safe, plan.rule):
            clear: NDArray[np.bool_] = ~np.any(blocked_at(grid, points), axis=1)
            if clear.any():
                if clear[first == action].any():
                    return action
                self.kept = False
                return int(first[np.argmax(np.where(clear, score, -np.inf))])
        hit = blocked_at(plan.rule, points)
        lasting = np.argmax(hit, axis=1)  # index of the first blocked point
        longest = lasting == lasting.max()
        self.kept = False
        return int(first[np.argmax(np.where(longest, score, -np.inf))])

    @property
    def progress(self) -> float:
        """How far along the current plan's path the robot has come (m)."""
        return self._progress

    def act(self, env: gym.Env) -> int:
        """The action for a :class:`~p3at_mj.env.NavEnv` in its current state.

        A new episode (step 0) or world starts over from that world's plan.

        Args:
            env: The env (or a wrapper of it).

        Returns:
            The action index.

        Raises:
            InputError: The world has no path at the smallest inflation.
        """
        nav = cast("NavEnv", env.unwrapped)
        if self._plan is None or nav.world is not self._world:
            self._plan = self.plan(nav.world)
            self._world = nav.world
            self._progress = 0.0
        elif nav.steps == 0:
            self._progress = 0.0
        return self.choose(self._plan, nav.pose)
