"""The map-aware baseline with continuous velocity commands: the ceiling of the continuous track.

:mod:`p3at_mj.pursuit`'s planner (the A* path on the world's own grid, pure pursuit, the
lookahead search) driving :class:`~p3at_mj.continuous.ContinuousNavEnv` instead of the five
steering actions. What the commands add is the freedom to slow down and to turn on the spot: pure
pursuit asks for the curvature ``2 sin(alpha) / L`` at the top speed, or for the top yaw rate at
the speed that gives that curvature where the top speed would turn too wide, and spins on the
spot toward a lookahead point behind the robot. The lookahead search checks every sequence of
:data:`COMMAND_SPEEDS` x :data:`COMMAND_RATES` commands (15, so 3375 sequences of three), rolled
out as arcs at the twist the drive delivers for each (its wheel-speed limit slows fast sharp
turns), against the same grids; pure pursuit's own command is sent when the search keeps its
nearest candidate, else the first command of the sequence the search chose.
"""

from __future__ import annotations

import itertools
import math
from typing import TYPE_CHECKING, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.pursuit import Plan, PursuitConfig, PursuitPlanner, point_at

if TYPE_CHECKING:
    from p3at_mj.continuous import ContinuousNavEnv

COMMAND_SPEEDS: tuple[float, ...] = (1.0, 0.5, 0.0)
"""Forward speeds of the search's candidate commands, as fractions of the top speed."""

COMMAND_RATES: tuple[float, ...] = (0.0, -0.5, 0.5, -1.0, 1.0)
"""Yaw rates of the candidate commands, as fractions of the top yaw rate (left positive)."""


class CommandPursuitPlanner(PursuitPlanner):
    """The map baseline on :class:`~p3at_mj.continuous.ContinuousNavEnv`.

    Args:
        actions: ``(K, 2)`` Box actions of the candidate commands (speed, yaw rate in [-1, 1]).
        speeds: The forward speed the drive delivers for each (m/s).
        yaw_rates: The yaw rate the drive delivers for each (rad/s).
        dt: Control period (s).
        clearance: The centre's clearance the episode rules demand (m).
        max_speed: The speed of ``a[0] = 1`` (m/s).
        max_yaw_rate: The yaw rate of ``a[1] = 1`` (rad/s).
        config: Path, pursuit and search settings (those of the map baseline).
    """

    def __init__(
        self,
        actions: NDArray[np.float64],
        speeds: NDArray[np.float64],
        yaw_rates: NDArray[np.float64],
        dt: float,
        clearance: float,
        max_speed: float,
        max_yaw_rate: float,
        config: PursuitConfig | None = None,
    ) -> None:
        super().__init__(speeds, yaw_rates, dt, clearance, config)
        self.actions = np.asarray(actions, dtype=np.float64)
        self.max_speed = float(max_speed)
        self.max_yaw_rate = float(max_yaw_rate)
        self._command: NDArray[np.float64] | None = None

    @classmethod
    def for_env(cls, env: gym.Env, config: PursuitConfig | None = None) -> CommandPursuitPlanner:
        """A planner for a :class:`~p3at_mj.continuous.ContinuousNavEnv` (or a wrapper of it)."""
        nav = cast("ContinuousNavEnv", env.unwrapped)
        grid = list(itertools.product(COMMAND_SPEEDS, COMMAND_RATES))
        actions = np.array([(2.0 * fv - 1.0, fw) for fv, fw in grid])
        twists = [
            nav.drive.twist(nav.commands.wheel_speeds(*nav.command(a.astype(np.float32))))
            for a in actions
        ]
        speeds, rates = (np.array(column) for column in zip(*twists, strict=True))
        clearance = cls.rule_clearance(env)
        return cls(
            actions, speeds, rates, nav.dt, clearance, nav.max_speed, nav.max_yaw_rate, config
        )

    def ideal_command(
        self, plan: Plan, pose: tuple[float, float, float], s: float
    ) -> tuple[float, float]:
        """Pure pursuit's ``(v, omega)`` from ``pose``, the robot ``s`` metres along the path."""
        x, y, yaw = pose
        tx, ty = point_at(plan, s + self.config.lookahead)
        dx, dy = tx - x, ty - y
        distance = max(math.hypot(dx, dy), 1e-6)
        alpha = math.atan2(dy, dx) - yaw
        if math.cos(alpha) < 0:  # behind: turn on the spot toward it
            return 0.0, math.copysign(self.max_yaw_rate, math.sin(alpha))
        curvature = 2.0 * math.sin(alpha) / distance
        omega = curvature * self.max_speed
        if abs(omega) <= self.max_yaw_rate:
            return self.max_speed, omega
        return self.max_yaw_rate / abs(curvature), math.copysign(self.max_yaw_rate, omega)

    def pursuit_action(self, plan: Plan, pose: tuple[float, float, float], s: float) -> int:
        """The candidate nearest pure pursuit's command (which :meth:`act` sends if kept)."""
        v, omega = self.ideal_command(plan, pose, s)
        self._command = np.array([2.0 * v / self.max_speed - 1.0, omega / self.max_yaw_rate])
        return int(np.argmin(((self.actions - self._command) ** 2).sum(axis=1)))

    def act_command(self, env: gym.Env) -> NDArray[np.float32]:
        """The Box action for the env in its current state.

        Args:
            env: The continuous env (or a wrapper of it).

        Returns:
            ``(speed, yaw rate)`` in [-1, 1].
        """
        index = self.act(env)
        command = self._command if self.kept else self.actions[index]
        assert command is not None
        return np.clip(command, -1.0, 1.0).astype(np.float32)


__all__ = ["COMMAND_RATES", "COMMAND_SPEEDS", "CommandPursuitPlanner"]
