"""The agent's map memory: every lidar hit it has seen, read back through virtual rays.

A wrapper on the agent's side, as :mod:`p3at_mj_train.memory`'s history: the env's observation
(the 9 rays, the goal's bearing and distance, the previous action) stays what the benchmark
defines, and :class:`MapMemory` appends ``rays`` virtual ranges to it (``TrainConfig.map_rays``).
It keeps its own dead-reckoned pose, integrating the nominal twist of each action it takes (the
env's public ``action_speeds`` and ``action_yaw_rates``) over the control period as an arc from
the episode's start (the origin); it reads nothing of the simulator's state. Every observed ray
that reads less than its ``range_scale`` (a hit the observation shows) is marked at its
dead-reckoned position on a grid, with the gaps between adjacent rays' hits that no robot passes
filled (:func:`p3at_mj.seen_map.scan_points`) and each hit widened by one cell, and remembered
for :data:`HORIZON` decisions; the virtual rays,
evenly spread over the full circle from straight behind, read the distance from the estimated
pose to the first marked cell within the reach, divided by the reach. They show the agent what
its present 9 rays cannot: walls it passed, obstacles at its sides and behind it while it turns,
wall ends between two rays that an earlier scan caught.

The pose drifts where the drive departs from its nominal twists (after an action changes, in a
collision); the grid covers :data:`EXTENT` metres around the start, beyond which nothing is
marked. Under the robustness sweep's observation latency the delayed rays are marked at the
present estimated pose.
"""

from __future__ import annotations

import math
from typing import Any, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.env import NavEnv
from p3at_mj.errors import InputError
from p3at_mj.seen_map import scan_points

RESOLUTION = 0.1
"""Cell size of the memory's grid (m)."""

EXTENT = 60.0
"""Side of the square the grid covers, centred on the episode's start (m)."""

HORIZON = 25
"""Decisions after the one it was marked at that a cell still reads as a hit (5 s at the tuned
env's 0.2 s; a fresh mark at once, so 26 observations in all): the dead-reckoned
pose drifts (0.2-0.4 rad of heading after 50 decisions of random actions under the nominal
twists), so old hits would be drawn in the wrong place."""

NARROWEST = 0.72
"""Gaps between adjacent rays' hits narrower than this are filled (m): twice the clearance the
episode rules demand of the robot's centre (0.355 m), rounded up."""


class MapMemory(gym.Wrapper):
    """Append ``rays`` virtual ranges read from the agent's map of the hits it has seen.

    Args:
        env: An env over a discrete :class:`~p3at_mj.env.NavEnv` (the observation flat).
        rays: Virtual rays, evenly spaced over the full circle (>= 1).

    Raises:
        InputError: ``rays`` below 1, or an env without discrete actions.
    """

    def __init__(self, env: gym.Env, rays: int) -> None:
        super().__init__(env)
        if rays < 1:
            raise InputError(f"map memory needs rays >= 1, got {rays}")
        nav = cast(NavEnv, env.unwrapped)
        if not isinstance(nav.action_space, gym.spaces.Discrete):
            raise InputError("map memory integrates the discrete actions' twists; got a Box action")
        space = env.observation_space
        if not isinstance(space, gym.spaces.Box) or len(space.shape) != 1:
            raise InputError(f"map memory needs a flat Box observation, got {space}")
        self.rays = int(rays)
        self._layout = nav.observation_layout
        self._ray_angles = np.asarray(nav.ray_angles, dtype=np.float64)
        self._offset = np.asarray(nav.robot.lidar_offset, dtype=np.float64)
        self.reach = float(nav.range_scale)
        self._speeds = np.asarray(nav.action_speeds, dtype=np.float64)
        self._rates = np.asarray(nav.action_yaw_rates, dtype=np.float64)
        self._dt = float(nav.dt)
        self.observation_space = gym.spaces.Box(
            np.concatenate([space.low, np.zeros(self.rays, dtype=space.dtype)]),
            np.concatenate([space.high, np.ones(self.rays, dtype=space.dtype)]),
            dtype=space.dtype,
        )
        self.directions = -math.pi + 2.0 * math.pi * np.arange(self.rays) / self.rays
        self._steps = np.arange(0.5 * RESOLUTION, self.reach, 0.5 * RESOLUTION)
        n = math.ceil(EXTENT / RESOLUTION)
        self.seen = np.full((n + 2, n + 2), -HORIZON - 1, dtype=np.int64)
        """The decision at which each cell was last marked; the border is never marked."""
        self.pose = (0.0, 0.0, 0.0)
        self.decision = 0

    def _cells(self, points: NDArray[np.float64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """Grid indices of world points, off-grid ones on the (never marked) border."""
        n = self.seen.shape[0] - 2
        ij = np.floor(points / RESOLUTION + 0.5 * n).astype(np.int64) + 1
        ij = np.where((ij >= 1) & (ij <= n), ij, 0)
        return ij[..., 1], ij[..., 0]

    def _mark(self, obs: NDArray[Any]) -> None:
        """Mark the hits of an observation's rays at the estimated pose."""
        shown = np.asarray(obs[self._layout.ranges], dtype=np.float64)
        ranges = np.where(shown < 1.0 - 1e-6, shown * self.reach, self.reach)
        local = scan_points(
            ranges, self._ray_angles, self.reach, self._offset, NARROWEST, 0.5 * RESOLUTION
        )
        if len(local) == 0:
            return
        x, y, yaw = self.pose
        c, s = math.cos(yaw), math.sin(yaw)
        world = np.column_stack(
            (x + c * local[:, 0] - s * local[:, 1], y + s * local[:, 0] + c * local[:, 1])
        )
        rows, cols = self._cells(world)
        n = self.seen.shape[0] - 2
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                r, k = rows + dr, cols + dc
                inside = (rows > 0) & (cols > 0) & (r >= 1) & (r <= n) & (k >= 1) & (k <= n)
                self.seen[r[inside], k[inside]] = self.decision

    def virtual_ranges(self) -> NDArray[np.float64]:
        """The virtual rays' readings from the estimated pose, divided by the reach."""
        x, y, yaw = self.pose
        angles = yaw + self.directions
        points = np.stack(
            (
                x + np.cos(angles)[:, None] * self._steps[None, :],
                y + np.sin(angles)[:, None] * self._steps[None, :],
            ),
            axis=-1,
        )
        rows, cols = self._cells(points)
        hit = self.seen[rows, cols] >= self.decision - HORIZON
        reading = np.where(hit.any(axis=1), self._steps[np.argmax(hit, axis=1)], self.reach)
        return np.asarray(reading / self.reach)

    def _shown(self, obs: NDArray[Any]) -> NDArray[Any]:
        self._mark(obs)
        extra = self.virtual_ranges().astype(obs.dtype)
        return np.concatenate([obs, extra])

    def reset(self, **kwargs: Any) -> tuple[NDArray[Any], dict[str, Any]]:
        """Reset the env and the memory: an empty map, the pose at the origin."""
        obs, info = self.env.reset(**kwargs)
        self.seen[:] = -HORIZON - 1
        self.pose = (0.0, 0.0, 0.0)
        self.decision = 0
        return self._shown(np.asarray(obs)), info

    def step(self, action: Any) -> tuple[NDArray[Any], Any, bool, bool, dict[str, Any]]:
        """Step the env, move the estimated pose by the action's nominal arc, mark the scan."""
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.decision += 1
        a = int(action)
        v, w = float(self._speeds[a]), float(self._rates[a])
        x, y, yaw = self.pose
        half = 0.5 * w * self._dt
        chord = v * self._dt * (math.sin(half) / half if half != 0.0 else 1.0)
        self.pose = (
            x + chord * math.cos(yaw + half),
            y + chord * math.sin(yaw + half),
            yaw + 2 * half,
        )
        return self._shown(np.asarray(obs)), reward, terminated, truncated, info


def with_map_memory(env: gym.Env, rays: int) -> gym.Env:
    """``env`` with :class:`MapMemory` when ``rays > 0``, else ``env`` itself."""
    return MapMemory(env, rays) if rays > 0 else env


__all__ = ["EXTENT", "HORIZON", "RESOLUTION", "MapMemory", "with_map_memory"]
