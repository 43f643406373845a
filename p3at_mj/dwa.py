"""A dynamic window approach (DWA) planner on the same robot, rays and actions as the DQN.

After Fox, Burgard and Thrun 1997, "The Dynamic Window Approach to Collision Avoidance" (IEEE
Robotics & Automation Magazine 4(1)), the planner the BARN benchmark uses as its classical
baseline (Perille et al. 2020). Every control period it scores the velocity pairs ``(v, omega)``
the robot can reach, each held as a circular arc over a short horizon, by

    G(v, omega) = alpha * heading + beta * dist + gamma * velocity

with *heading* the alignment with the goal at the arc's end, *dist* the free distance along the
arc before it comes closer than the robot's radius to an obstacle, and *velocity* the forward
speed, each normalised over the candidates. Arcs on which the robot cannot brake before the
obstacle (``v > sqrt(2 * dist * brake)``) are not admissible; when none is, it takes the arc with
the most free distance.

It sees what the DQN and the APF planner see: the goal's bearing and distance and the 9 lidar
hits (a ray reading its cutoff sees nothing), with no map or memory, and it drives through the
same interface, :meth:`~p3at_mj.env.NavEnv.step` with one of the five steering actions. The
reachable velocities are therefore the five ``(action_speeds, action_yaw_rates)`` pairs after the
drive's wheel-speed saturation (the skid-steer drive switches between them within a control
period), so the dynamic window is the action set itself: this is DWA restricted to the actions the
learner has, not the continuous-velocity DWA of BARN with a 720-beam laser.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

if TYPE_CHECKING:
    from p3at_mj.env import NavEnv


def lidar_hits(
    ranges: NDArray[np.float64],
    ray_angles: NDArray[np.float64],
    reach: float,
    lidar_offset: NDArray[np.float64] | tuple[float, float] = (0.0, 0.0),
) -> NDArray[np.float64]:
    """The lidar hits ``(n, 2)`` in the robot frame: rays reading ``reach`` or more are left out.

    Args:
        ranges: The rays' readings (m).
        ray_angles: Their directions in the robot frame (rad, left positive).
        reach: Readings at or beyond it (less 1 um) are no hit: the cutoff, or a shorter reach.
        lidar_offset: ``(x, y)`` of the ray origin in the robot frame (m).

    Returns:
        The hit points, in the rays' order.
    """
    r = np.asarray(ranges, dtype=np.float64)
    angles = np.asarray(ray_angles, dtype=np.float64)
    hit = r < reach - 1e-6
    pts = np.stack([r[hit] * np.cos(angles[hit]), r[hit] * np.sin(angles[hit])])
    return pts.T + np.asarray(lidar_offset, dtype=np.float64)


@dataclass(frozen=True)
class DwaConfig:
    """Weights and horizon of the DWA objective.

    Attributes:
        alpha: Weight of the heading term.
        beta: Weight of the free-distance term.
        gamma: Weight of the velocity term.
        horizon: Seconds each arc is held for.
        heading_time: Seconds after which the heading to the goal is scored (Fox et al. score it
            where the robot would be after one more step).
        radius: Radius (m) around the robot centre that must stay clear of every lidar hit.
        brake: Deceleration (m/s^2) assumed by the admissibility test.
        dt: Spacing (s) of the points checked along an arc.
    """

    alpha: float = 0.8
    beta: float = 1.0
    gamma: float = 0.1
    horizon: float = 3.0
    heading_time: float = 1.0
    radius: float = 0.6
    brake: float = 0.3
    dt: float = 0.05


def arc_points(v: float, omega: float, times: NDArray[np.float64]) -> NDArray[np.float64]:
    """Poses ``(x, y, yaw)`` at ``times`` on the arc of constant ``(v, omega)`` from the origin."""
    if abs(omega) < 1e-9:
        return np.stack([v * times, np.zeros_like(times), np.zeros_like(times)], axis=1)
    r = v / omega
    yaw = omega * times
    return np.stack([r * np.sin(yaw), r * (1.0 - np.cos(yaw)), yaw], axis=1)


class DwaPlanner:
    """The DWA planner, usable as a baseline policy on :class:`p3at_mj.env.NavEnv`.

    Args:
        ray_angles: Angles of the lidar rays in the robot frame (rad, left positive).
        max_range: The rays' cutoff (m): a reading at or beyond it is no obstacle.
        lidar_offset: ``(x, y)`` of the ray origin in the robot frame (m).
        config: Objective weights and horizon.
    """

    def __init__(
        self,
        ray_angles: NDArray[np.float64],
        max_range: float,
        lidar_offset: tuple[float, float] = (0.0, 0.0),
        config: DwaConfig | None = None,
    ) -> None:
        self.config = config or DwaConfig()
        self.ray_angles = np.asarray(ray_angles, dtype=np.float64)
        self.max_range = float(max_range)
        self.lidar_offset = np.asarray(lidar_offset, dtype=np.float64)

    @classmethod
    def for_env(cls, env: gym.Env, config: DwaConfig | None = None) -> DwaPlanner:
        """A planner for a :class:`~p3at_mj.env.NavEnv` (or a wrapper of it)."""
        nav = cast("NavEnv", env.unwrapped)
        ox, oy = nav.robot.lidar_offset
        return cls(nav.ray_angles, nav.max_range, (float(ox), float(oy)), config)

    def obstacle_points(self, ranges: NDArray[np.float64]) -> NDArray[np.float64]:
        """The lidar hits ``(n, 2)`` in the robot frame; rays reading their cutoff are left out."""
        return lidar_hits(ranges, self.ray_angles, self.max_range, self.lidar_offset)

    def free_distance(self, v: float, omega: float, obstacles: NDArray[np.float64]) -> float:
        """Distance (m) driven along the arc before it comes within ``radius`` of a hit.

        A robot that starts within ``radius`` of a hit is blocked only where the arc comes closer
        to the hits than the start: driving away from a near wall stays free.
        """
        c = self.config
        times = np.arange(0.0, c.horizon + 1e-9, c.dt)
        poses = arc_points(v, omega, times)
        if not len(obstacles):
            return v * c.horizon
        gaps = np.linalg.norm(poses[:, None, :2] - obstacles[None, :, :], axis=2).min(axis=1)
        blocked = np.flatnonzero((gaps < c.radius) & (gaps < gaps[0] - 1e-9))
        if not len(blocked):
            return v * c.horizon
        clearance: float = v * times[blocked[0]]
        return clearance

    def scores(
        self,
        ranges: NDArray[np.float64],
        beta: float,
        distance: float,
        speeds: NDArray[np.float64],
        yaw_rates: NDArray[np.float64],
    ) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
        """The objective of every candidate ``(speeds[i], yaw_rates[i])`` and its admissibility.

        Args:
            ranges: Lidar ranges (m).
            beta: Goal bearing from the heading (rad, left positive).
            distance: Goal distance (m).
            speeds: Forward speed of each candidate (m/s).
            yaw_rates: Yaw rate of each candidate (rad/s).

        Returns:
            ``(G, admissible)``, one entry per candidate.
        """
        c = self.config
        obstacles = self.obstacle_points(ranges)
        goal = np.array([distance * math.cos(beta), distance * math.sin(beta)])
        heading = np.empty(len(speeds))
        free = np.empty(len(speeds))
        for i, (v, w) in enumerate(zip(speeds, yaw_rates, strict=True)):
            x, y, yaw = arc_points(float(v), float(w), np.array([c.heading_time]))[0]
            error = math.atan2(goal[1] - y, goal[0] - x) - yaw
            heading[i] = math.pi - abs((error + math.pi) % (2.0 * math.pi) - math.pi)
            free[i] = self.free_distance(float(v), float(w), obstacles)
        admissible = np.asarray(speeds) <= np.sqrt(2.0 * c.brake * free) + 1e-9
        # the goal lies on the arc before any obstacle: nothing beyond it matters
        free = np.minimum(free, max(distance, 1e-6))

        def norm(x: NDArray[np.float64]) -> NDArray[np.float64]:
            top = float(np.max(x))
            return x / top if top > 0 else np.zeros_like(x)

        g = c.alpha * norm(heading) + c.beta * norm(free) + c.gamma * norm(np.asarray(speeds))
        return g, admissible

    def choose(
        self,
        ranges: NDArray[np.float64],
        beta: float,
        distance: float,
        speeds: NDArray[np.float64],
        yaw_rates: NDArray[np.float64],
    ) -> int:
        """The candidate with the best admissible objective (arguments as :meth:`scores`).

        Returns:
            Its index; without an admissible one, the one with the most free distance.
        """
        g, admissible = self.scores(ranges, beta, distance, speeds, yaw_rates)
        if admissible.any():
            return int(np.argmax(np.where(admissible, g, -np.inf)))
        obstacles = self.obstacle_points(ranges)
        pairs = zip(speeds, yaw_rates, strict=True)
        return int(np.argmax([self.free_distance(float(v), float(w), obstacles) for v, w in pairs]))

    def act(self, env: gym.Env) -> int:
        """The action of a :class:`~p3at_mj.env.NavEnv` that :meth:`choose` picks.

        Args:
            env: The env (or a wrapper of it) in its current state.

        Returns:
            The action index.
        """
        nav = cast("NavEnv", env.unwrapped)
        speeds, rates = nav.action_speeds, nav.action_yaw_rates
        return self.choose(nav.ranges, nav.goal_bearing, nav.goal_distance, speeds, rates)
