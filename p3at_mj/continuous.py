"""The navigation env with continuous velocity commands instead of five steering angles.

Registered as ``P3AT-NavContinuous-v1`` and ``P3AT-NavContinuousTuned-v1``; see
:class:`ContinuousNavEnv` for its spaces and arguments.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj import skid
from p3at_mj.env import P3AT_TOP_SPEED, P3AT_TOP_YAW_RATE_DEG, NavEnv
from p3at_mj.env_checks import box_action
from p3at_mj.errors import InputError
from p3at_mj.observation import ObservationLayout
from p3at_mj.robot import DifferentialDrive

COMMAND_SIZE = 2
"""Entries of an action: forward speed and yaw rate."""

DISCRETE_ONLY: tuple[str, ...] = ("speed", "real_limits", "steering_deg")
""":class:`~p3at_mj.env.NavEnv` arguments of the five steering actions, which this env has not."""

TABLE_SIZE = 9
"""Forward speeds (from 0 to the top speed) and yaw rates (from 0 to the top rate, mirrored) at
which :class:`CommandTable` solves the drive exactly."""

MAX_ITERATIONS = 60
"""Most steps of the search for the slow-down factor of a command beyond the wheel speed limit."""

TOLERANCE = 1e-12
"""How far below the limit (a fraction of it) a slowed-down command's peak wheel speed may end."""


class CommandTable:
    """The drive's wheel speeds for any twist in its limits, interpolated between exact solves.

    :meth:`p3at_mj.robot.DifferentialDrive.wheel_speeds` solves the skid-steer model anew for
    every new twist, which costs more than the control step it drives: right for five fixed
    actions, not for a command that changes every step. The table solves the model (without the
    wheel speed limit) on a grid of :data:`TABLE_SIZE` forward speeds by ``2 TABLE_SIZE - 1``
    yaw rates once per process (the model memoises its solves) and interpolates bilinearly
    between them; where a command's wheel speeds exceed the limit, it slows the twist down by
    the largest factor that keeps them within it, as the drive does (the same turn radius).
    ``tests/test_continuous.py`` bounds its difference from the exact solve.

    Args:
        drive: The drive (its skid-steer model and wheel speed limit).
        max_speed: The top forward speed (m/s).
        max_yaw_rate: The top yaw rate (rad/s).
    """

    def __init__(self, drive: DifferentialDrive, max_speed: float, max_yaw_rate: float) -> None:
        self.drive = drive
        self.limit = drive.max_wheel_speed
        self.speeds = np.linspace(0.0, max_speed, TABLE_SIZE)
        self.rates = np.linspace(-max_yaw_rate, max_yaw_rate, 2 * TABLE_SIZE - 1)
        model = drive.model
        self.table: NDArray[np.float64] | None = None
        """Wheel speeds (rad/s) at each (speed, rate) of the grid; None: the drive's formula."""
        if model is not None:
            self.table = np.array(
                [[skid.wheel_commands(model, v, w) for w in self.rates] for v in self.speeds]
            )

    def _at(self, v: float, omega: float) -> NDArray[np.float64]:
        assert self.table is not None
        fi = v / self.speeds[1]
        fj = (omega - self.rates[0]) / (self.rates[1] - self.rates[0])
        i = min(max(int(fi), 0), len(self.speeds) - 2)
        j = min(max(int(fj), 0), len(self.rates) - 2)
        a, b = fi - i, fj - j
        t = self.table
        low = (1 - b) * t[i, j] + b * t[i, j + 1]
        high = (1 - b) * t[i + 1, j] + b * t[i + 1, j + 1]
        commands: NDArray[np.float64] = (1 - a) * low + a * high
        return commands

    def wheel_speeds(self, v: float, omega: float) -> NDArray[np.float64]:
        """Wheel speeds (rad/s, actuator order) of a twist within the limits.

        Args:
            v: Forward speed, in [0, ``max_speed``] (m/s).
            omega: Yaw rate, within +-``max_yaw_rate`` (rad/s).
        """
        if self.table is None:
            return self.drive.wheel_speeds(v, omega)
        commands = self._at(v, omega)
        if np.max(np.abs(commands)) <= self.limit:
            return commands
        # The slow-down s in (0, 1) where the peak wheel speed meets the limit: regula falsi
        # (Illinois) on peak(s) - limit, bracketed by s = 0 (at rest) and s = 1.
        low, high = 0.0, 1.0
        f_low, f_high = -self.limit, float(np.max(np.abs(commands))) - self.limit
        side = 0
        for _ in range(MAX_ITERATIONS):
            mid = (low * f_high - high * f_low) / (f_high - f_low)
            f_mid = float(np.max(np.abs(self._at(mid * v, mid * omega)))) - self.limit
            if f_mid > 0:
                high, f_high = mid, f_mid
                f_low = 0.5 * f_low if side == -1 else f_low
                side = -1
            else:
                low, f_low = mid, f_mid
                f_high = 0.5 * f_high if side == 1 else f_high
                side = 1
            if -TOLERANCE * self.limit <= f_mid <= 0 or high - low < 1e-15:
                break
        return self._at(low * v, low * omega)


class ContinuousNavEnv(NavEnv):
    """Point-to-goal navigation of the Pioneer 3-AT driven by continuous velocity commands.

    ## Description
    :class:`~p3at_mj.env.NavEnv` with a ``Box`` action: the same worlds, lidar rays, goal terms,
    reward, episode ends, robustness knobs and arguments, but each control period the agent sends
    a forward speed and a yaw rate, as most navigation work since 2020 does (TD3 in
    DRL-robot-navigation, SAC and TD3 on BARN, PPO in Arena-Rosnav), instead of choosing one of
    the paper's five steering angles. The command goes through the same skid-steer
    :class:`~p3at_mj.robot.DifferentialDrive` as the discrete actions, with the real robot's
    limits: it clips the speed to ``max_speed`` (the P3-AT's 0.7 m/s) and the yaw rate to
    ``max_yaw_rate_deg`` (its 140 deg/s spin), inverts the steady-turn model of the wheels' slip
    and the servos' give (:mod:`p3at_mj.skid`; :class:`CommandTable` interpolates its exact
    solves), and where a wheel would exceed the actuators' speed limit it slows the whole command
    down, keeping the turn radius (so fast sharp turns drive slower than commanded).

    ## Action Space
    ``Box(-1, 1, (2,), float32)``: ``a[0]`` the forward speed, ``v = max_speed (a[0] + 1) / 2``
    in [0, ``max_speed``] (forward only, as DRL-robot-navigation's TD3: the lidar sees only
    ahead); ``a[1]`` the yaw rate, ``omega = max_yaw_rate a[1]`` (left positive). Values beyond
    [-1, 1] are clipped; a wrong shape, a string or a value that is not finite is refused with
    :class:`~p3at_mj.errors.InputError`.

    ## Observation Space
    As :class:`~p3at_mj.env.NavEnv`'s: the 9 ranges, the goal bearing, the goal distance
    (``observe_distance``); with ``observe_previous_action`` the previous one-hot becomes the
    previous command, 2 entries: ``v / max_speed`` in [0, 1] and ``omega / max_yaw_rate`` in
    [-1, 1] after the clip, both 0 (at rest) before the first step.

    ## Rewards
    Eq. 5 of the paper, term for term as :class:`~p3at_mj.env.NavEnv`'s: no term depends on the
    action (``docs/paper-readings.md`` row 24). ``info`` adds ``command``, the ``(v, omega)``
    (m/s, rad/s) sent to the drive after the clip.

    ## Starting State
    As :class:`~p3at_mj.env.NavEnv`'s.

    ## Episode End
    As :class:`~p3at_mj.env.NavEnv`'s: a collision or the goal terminates; Gymnasium's
    ``TimeLimit`` truncates after 500 steps (``P3AT-NavContinuous-v1``, 0.1 s control period)
    or 250 (``P3AT-NavContinuousTuned-v1``, the tuned env's 0.2 s, 3 m range scale and previous
    command observed).

    ## Arguments
    ``gymnasium.make("P3AT-NavContinuous-v1", **kwargs)`` takes every argument of
    :class:`~p3at_mj.env.NavEnv` but those of the steering actions (``speed``, ``real_limits``,
    ``steering_deg``), and:

    * ``max_speed`` (0.7 m/s): the forward speed of ``a[0] = 1``.
    * ``max_yaw_rate_deg`` (140 deg/s): the yaw rate of ``a[1] = +-1``.

    ``action_speeds`` holds one entry, the forward speed of the full straight command (what
    evaluation's BARN score takes as the top speed), ``action_yaw_rates`` its yaw rate 0.

    ## Version History
    * v1: first release, on the discrete env's v1 physics.
    """

    def __init__(
        self,
        max_speed: float = P3AT_TOP_SPEED,
        max_yaw_rate_deg: float = P3AT_TOP_YAW_RATE_DEG,
        **kwargs: Any,
    ) -> None:
        discrete = sorted(set(kwargs) & set(DISCRETE_ONLY))
        if discrete:
            raise InputError(
                f"ContinuousNavEnv takes no {', '.join(discrete)}: those set the discrete "
                "steering actions; max_speed and max_yaw_rate_deg bound the commands"
            )
        for name, value in (("max_speed", max_speed), ("max_yaw_rate_deg", max_yaw_rate_deg)):
            if not math.isfinite(value) or value <= 0:
                raise InputError(f"{name} must be positive and finite, got {value!r}")
        self.max_speed = float(max_speed)
        self.max_yaw_rate = math.radians(max_yaw_rate_deg)
        """The yaw rate of ``a[1] = 1`` (rad/s)."""
        self._prev_command = np.zeros(COMMAND_SIZE)
        super().__init__(speed=self.max_speed, **kwargs)  # NavEnv binds the robot (see below)
        self._box = spaces.Box(-1.0, 1.0, (COMMAND_SIZE,), dtype=np.float32)
        self.action_space = self._box  # type: ignore[assignment]  # NavEnv's is Discrete
        self.observation_layout = ObservationLayout(
            self.observe_distance, COMMAND_SIZE if self.observe_previous_action else 0
        )
        self.observation_structure = self.observation_layout.structure
        low, high = self.observation_layout.bounds()
        if self.observe_previous_action:
            low[self.observation_layout.previous_action.start + 1] = -1.0  # the yaw rate's sign
        self.observation_space: spaces.Box = spaces.Box(low, high, dtype=np.float32)
        self._obs = np.zeros(self.observation_layout.size, dtype=np.float32)

    def _bind_robot(self) -> None:
        """The robot's drive with the command limits, and the speed of the full straight command."""
        super()._bind_robot()
        self.drive = DifferentialDrive(
            self.robot, max_speed=self.max_speed, max_yaw_rate=self.max_yaw_rate
        )
        self.commands = CommandTable(self.drive, self.max_speed, self.max_yaw_rate)
        """The wheel speeds of each command."""
        v, _ = self.drive.twist(self.commands.wheel_speeds(self.max_speed, 0.0))
        self.action_speeds = np.array([v])
        self.action_yaw_rates = np.zeros(1)

    def command(self, action: object) -> tuple[float, float]:
        """The ``(v, omega)`` (m/s, rad/s) an action asks the drive for (see the Action Space).

        Raises:
            InputError: ``action`` is not two finite numbers.
        """
        a = box_action(action, self._box)
        return self.max_speed * 0.5 * (a[0] + 1.0), self.max_yaw_rate * a[1]

    def _mark_previous(self, previous: NDArray[np.float32]) -> None:
        previous[:] = self._prev_command

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Start an episode, at rest (see :meth:`p3at_mj.env.NavEnv.reset`)."""
        self._prev_command[:] = 0.0
        return super().reset(seed=seed, options=options)

    def step(
        self, action: NDArray[np.floating[Any]] | Any
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        """Drive one control period with the command of ``action``.

        Args:
            action: Forward speed and yaw rate, each in [-1, 1] (see the Action Space).

        Returns:
            ``(obs, reward, terminated, truncated, info)`` as :meth:`p3at_mj.env.NavEnv.step`,
            ``info`` with ``command`` added.

        Raises:
            InputError: ``action`` is not two finite numbers.
        """
        v, omega = self.command(action)
        self._prev_command[:] = (v / self.max_speed, omega / self.max_yaw_rate)
        obs, reward, terminated, truncated, info = self._drive(self.commands.wheel_speeds(v, omega))
        info["command"] = (v, omega)
        return obs, reward, terminated, truncated, info
