"""Artificial potential field (APF): a planner, a baseline policy, and the eq. 6 reward shaping.

The planner works in the robot frame from what the robot senses: the goal's bearing and distance
and the 9 lidar hits. The goal attracts with a unit force (Khatib 1986, "Real-time obstacle
avoidance for manipulators and mobile robots", conic well); each lidar hit closer than the
influence distance ``rho0`` repels with magnitude ``k_rep * (1/rho - 1/rho0) / rho**2``. The
direction of the resultant force is where the APF would drive next.

Eq. 6 of the paper mixes a term built on the APF's predicted next position ``P0`` and the actual
next position ``P1`` into the eq. 5 reward with a weight ``r_ate`` that decays over training::

    R' = r_ate * shaping(P0, P1) + (1 - r_ate) * R

As printed, ``shaping = norm(P0 - P1)`` is a bonus for *leaving* the APF's way, the opposite of the
text's intent ("guides the robot to the end faster"). :class:`ApfShaping` defaults to the reading
that rewards following it, ``mode="follow"``: ``shaping = scale * (1 - |P0 - P1| / (v T))``,
which is ``+scale`` on the APF's path and falls off linearly with the deviation (``v T`` is the
distance driven straight in one control period). P0 lies along the field's direction, as far as
the action the APF itself would pick drives in one period (the drive slows sharp turns down), so
following the APF into a sharp turn is not penalised for being slow. ``mode="literal"`` keeps the
printed form, ``|P0 - P1|`` in metres.

``mode="potential"`` is a control that is not in the paper: potential-based shaping (Ng, Harada
and Russell 1999, "Policy invariance under reward transformations: theory and application to
reward shaping", ICML), which provably leaves the optimal policy unchanged. The potential is the
field's own, ``Phi(s) = -U(s) / (v T)`` with ``U = k_att * d_goal + sum 0.5 * k_rep *
(1/rho - 1/rho0)^2`` over the hits within ``rho0`` (Khatib's potential, whose negative gradient is
:meth:`ApfPlanner.force`), in units of one straight step; the reward becomes
``R + r_ate * scale * (gamma * Phi(s') - Phi(s))`` with ``Phi = 0`` at a terminal state, so the
shaping terms of an episode that ends telescope to ``-scale * Phi(s_0)`` whatever the actions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Literal, cast

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

ApfMode = Literal["follow", "literal", "potential"]
"""How the shaping term is computed: following the field, or eq. 6 as printed."""

if TYPE_CHECKING:  # the env module imports nothing of this one; only the types are needed
    from p3at_mj.env import NavEnv


@dataclass(frozen=True)
class ApfConfig:
    """Gains of the potential field.

    Attributes:
        k_att: Weight of the (unit) attractive force towards the goal.
        k_rep: Gain of the repulsive force of each lidar hit (N m^2 in field units).
        rho0: Influence distance of obstacles (m); hits farther away do not repel.
        lookahead: Time (s) over which the policy tries to reach the field's heading; a longer one
            turns more gently.
    """

    k_att: float = 1.0
    k_rep: float = 0.6
    rho0: float = 2.0
    lookahead: float = 0.3


class ApfPlanner:
    """The APF planner, usable as a baseline policy on :class:`p3at_mj.env.NavEnv`.

    Args:
        ray_angles: Angles of the lidar rays in the robot frame (rad, left positive).
        config: Field gains.
    """

    def __init__(self, ray_angles: NDArray[np.float64], config: ApfConfig | None = None) -> None:
        self.config = config or ApfConfig()
        self.ray_angles = np.asarray(ray_angles, dtype=np.float64)
        self._cos = np.cos(self.ray_angles)
        self._sin = np.sin(self.ray_angles)

    def force(self, ranges: NDArray[np.float64], beta: float) -> NDArray[np.float64]:
        """The resultant field force in the robot frame.

        Args:
            ranges: Lidar ranges (m), one per ray.
            beta: Bearing of the goal from the robot's heading (rad, left positive).

        Returns:
            ``(fx, fy)`` with x forward and y left.
        """
        c = self.config
        fx = c.k_att * math.cos(beta)
        fy = c.k_att * math.sin(beta)
        rho = np.maximum(np.asarray(ranges, dtype=np.float64), 1e-3)
        near = rho < c.rho0
        if near.any():
            hits = rho[near]
            mag = c.k_rep * (1.0 / hits - 1.0 / c.rho0) / hits**2
            fx -= float(np.dot(mag, self._cos[near]))
            fy -= float(np.dot(mag, self._sin[near]))
        return np.array([fx, fy])

    def potential(self, ranges: NDArray[np.float64], goal_distance: float) -> float:
        """Khatib's potential ``U`` of the field at the robot (the force is its negative gradient).

        Args:
            ranges: Lidar ranges (m), one per ray.
            goal_distance: Distance to the goal (m).

        Returns:
            ``k_att * goal_distance + sum 0.5 * k_rep * (1/rho - 1/rho0)**2`` over hits within
            ``rho0``.
        """
        c = self.config
        rho = np.maximum(np.asarray(ranges, dtype=np.float64), 1e-3)
        near = rho < c.rho0
        repulsive = 0.5 * c.k_rep * float(np.sum((1.0 / rho[near] - 1.0 / c.rho0) ** 2))
        return c.k_att * goal_distance + repulsive

    def heading(self, ranges: NDArray[np.float64], beta: float) -> float:
        """Direction of the field force relative to the robot's heading (rad, left positive)."""
        fx, fy = self.force(ranges, beta)
        return math.atan2(fy, fx)

    @staticmethod
    def step_toward(heading: float, step_length: float) -> NDArray[np.float64]:
        """The point ``step_length`` (m) along ``heading`` (rad), in the robot frame (m).

        With the field's :meth:`heading`, the next position P0 of eq. 6.
        """
        return np.array([step_length * math.cos(heading), step_length * math.sin(heading)])

    def act(self, env: gym.Env) -> int:
        """Pick the discrete action of a :class:`~p3at_mj.env.NavEnv` that best follows the field.

        Args:
            env: The env (or a wrapper of it) in its current state.

        Returns:
            The action index whose yaw rate, held for ``lookahead`` seconds, comes closest to the
            field's heading.
        """
        nav = cast("NavEnv", env.unwrapped)
        return self.action_toward(nav, self.heading(nav.ranges, nav.goal_bearing))

    def action_toward(self, nav: NavEnv, heading: float) -> int:
        """The action whose yaw rate, held for ``lookahead`` seconds, comes closest to ``heading``.

        Args:
            nav: The env whose actions are chosen from.
            heading: The wanted heading change (rad, left positive).
        """
        turns = nav.action_yaw_rates * self.config.lookahead
        return int(np.argmin(np.abs(turns - heading)))


class ApfShaping(gym.Wrapper):
    """Eq. 6: mix the APF-following term into the reward with a weight ``r_ate``.

    Only the reward changes: observations, termination and the env's own ``reward_terms`` are
    passed through; ``info["apf"]`` adds ``shaping``, ``r_ate``, ``deviation`` (|P0 - P1|, m) and
    the unshaped ``env_reward``. The trainer sets ``r_ate`` (attribute) from its schedule.

    Args:
        env: A :class:`~p3at_mj.env.NavEnv` or a wrapper of it.
        r_ate: Initial weight of the shaping term, in [0, 1].
        mode: ``follow`` (reward following the APF, the default), ``literal`` (eq. 6 as printed)
            or ``potential`` (potential-based shaping added to the reward, a control).
        scale: Magnitude of the ``follow`` and ``potential`` terms (the eq. 5 step values are of
            order 1 to 2).
        protect_terminal: Pay the collision and goal terms of eq. 5 in full, mixing only the
            per-step terms (the default). As printed, eq. 6 scales them by ``1 - r_ate`` too, so
            early in training, when ``r_ate`` is near 1, a collision costs almost nothing; ``False``
            keeps that literal form.
        config: Field gains of the planner that predicts ``P0``.
        gamma: The learner's discount, for ``potential`` (``gamma * Phi(s') - Phi(s)``).
    """

    def __init__(
        self,
        env: gym.Env,
        r_ate: float = 1.0,
        mode: ApfMode = "follow",
        scale: float = 2.0,
        protect_terminal: bool = True,
        config: ApfConfig | None = None,
        gamma: float = 0.99,
    ) -> None:
        super().__init__(env)
        if mode not in ("follow", "literal", "potential"):
            raise ValueError(
                f"ApfShaping mode must be 'follow', 'literal' or 'potential', got {mode!r}"
            )
        if not 0.0 <= gamma <= 1.0:
            raise ValueError(f"ApfShaping gamma must lie in [0, 1], got {gamma}")
        if not 0.0 <= r_ate <= 1.0:
            raise ValueError(f"ApfShaping r_ate must lie in [0, 1], got {r_ate}")
        self.r_ate = float(r_ate)
        self.mode = mode
        self.scale = float(scale)
        self.protect_terminal = protect_terminal
        self.gamma = float(gamma)
        self.planner = ApfPlanner(cast("NavEnv", env.unwrapped).ray_angles, config)
        self._ahead: tuple[tuple[Any, int, float], tuple[float, float], float] | None = None
        self._started = False  # state_terms() needs a state: nothing before the first reset

    def _before(self) -> tuple[tuple[float, float], float]:
        """What the shaping needs of the state before a step: P0 (world frame) and ``Phi(s)``."""
        nav = cast("NavEnv", self.env.unwrapped)
        heading = self.planner.heading(nav.ranges, nav.goal_bearing)  # where the field points
        step_length = float(nav.action_speeds[self.planner.action_toward(nav, heading)]) * nav.dt
        x, y, yaw = nav.pose
        p0_local = self.planner.step_toward(heading, step_length)
        c, s = math.cos(yaw), math.sin(yaw)
        p0 = (x + c * p0_local[0] - s * p0_local[1], y + s * p0_local[0] + c * p0_local[1])
        phi = 0.0
        if self.mode == "potential":
            full_step = nav.speed * nav.dt
            phi = -self.planner.potential(nav.ranges, nav.goal_distance) / max(full_step, 1e-9)
        return p0, phi

    def _state(self) -> tuple[Any, int, float]:
        """What tells one state of the env from another (its data, step count and clock)."""
        nav = cast("NavEnv", self.env.unwrapped)
        return nav.data, nav.steps, float(nav.data.time)

    def state_terms(self) -> tuple[tuple[float, float], float]:
        """What the next :meth:`step` needs of the current state: ``P0`` and ``Phi(s)``.

        ``P0`` is the point (world frame, m) the APF planner's step from here would reach,
        ``Phi(s)`` the potential term (0 unless ``mode`` is ``potential``). Computed once per
        state: the step from this state uses what a call made before it, so a caller with time
        to spare before the next action (waiting for it) may call this then.

        Raises:
            RuntimeError: The env has not been reset yet.
        """
        if not self._started:
            raise RuntimeError("ApfShaping.state_terms needs a state: reset the env first")
        state = self._state()
        if self._ahead is None or not _same(self._ahead[0], state):
            self._ahead = (state, *self._before())
        return self._ahead[1], self._ahead[2]

    @property
    def started(self) -> bool:
        """Whether the env has been reset (and so has a state)."""
        return self._started

    def reset(self, **kwargs: Any) -> tuple[Any, dict[str, Any]]:
        """Reset the env (and forget the terms of the state before it)."""
        self._ahead = None
        self._started = True
        return self.env.reset(**kwargs)

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """Step the env and shape its reward by eq. 6."""
        nav = cast("NavEnv", self.env.unwrapped)
        full_step = nav.speed * nav.dt
        p0, phi = self.state_terms()
        self._ahead = None
        obs, reward, terminated, truncated, info = self.env.step(action)
        x1, y1, _ = nav.pose
        deviation = math.hypot(x1 - p0[0], y1 - p0[1])
        if self.mode == "potential":
            after = 0.0 if terminated else -self.planner.potential(nav.ranges, nav.goal_distance)
            shaping = self.scale * (self.gamma * after / max(full_step, 1e-9) - phi)
            shaped = float(reward) + self.r_ate * shaping
        else:
            if self.mode == "follow":
                shaping = self.scale * (1.0 - deviation / max(full_step, 1e-9))
            else:
                shaping = deviation
            terms = info.get("reward_terms", {})
            terminal = (
                terms.get("collision", 0.0) + terms.get("goal", 0.0)
                if self.protect_terminal
                else 0.0
            )
            shaped = (
                self.r_ate * shaping + (1.0 - self.r_ate) * (float(reward) - terminal) + terminal
            )
        info["apf"] = {
            "shaping": shaping,
            "r_ate": self.r_ate,
            "deviation": deviation,
            "env_reward": float(reward),
        }
        return obs, shaped, terminated, truncated, info


def _same(a: tuple[Any, int, float], b: tuple[Any, int, float]) -> bool:
    """Whether two :meth:`ApfShaping._state` keys name one state (the same data object)."""
    return a[0] is b[0] and a[1:] == b[1:]
