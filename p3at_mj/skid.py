"""The rigid four-contact Coulomb model of a skid-steer robot in a steady turn.

Each wheel touches the floor at one point ``(x_i, y_i)`` (chassis frame, origin at the centre of
mass) and rolls with a rim speed ``w_i`` (the wheel's angular speed times its radius: what an
encoder reads). The chassis moves with a body twist ``(u, v, omega)``: forward and lateral speed,
yaw rate. The contact point of wheel ``i`` then slips over the floor with

    s_i = (u - omega * y_i - w_i, v + omega * x_i)

and the floor pushes it with the Coulomb force ``f_i = -mu * N_i * s_i / |s_i|``. A steady turn
is a twist at which these forces balance the chassis' centripetal acceleration and give it no yaw
moment:

    sum f_x = -m * omega * v,   sum f_y = m * omega * u,   sum (x_i f_y,i - y_i f_x,i) = 0.

Without inertia (``inertia=False``) that is the quasi-static balance: the twist that minimises the
friction power ``sum mu N_i |s_i|``, which for equal loads depends on neither ``mu`` nor the load,
and gives ``chi = 1 + (L / B)**2`` (wheelbase ``L``, track ``B``) at every turn radius. With
inertia, the centripetal force takes part of the friction and the rigid chassis' centre of mass,
``h`` above the floor, moves load to the outer wheels (``m * a_y * h / B``, split evenly between
front and rear: :meth:`Contacts.loads`).

A velocity servo of gain ``kv`` gives way under the torque ``f_x,i * r`` it must hold:
``w_i = r * command_i - f_x,i * r**2 / kv`` (:func:`servo_turn`). :func:`wheel_commands` inverts
it: the wheel commands whose steady turn has a given forward speed and yaw rate.

The balances are solved by Newton's method on a Coulomb law regularised over a slip speed that
shrinks to 1e-9 m/s, so the answers are the Coulomb ones far below the 1e-4 of chi that matters.
``benchmarks/calibrate_drive.py`` compares the MuJoCo robot against this model and
``docs/calibration.md`` reports it.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple, TypeVar

import mujoco
import numpy as np
from numpy.typing import NDArray


@dataclass(frozen=True)
class Contacts:
    """The four wheel-floor contacts of a robot and its wheel servos.

    Attributes:
        xy: ``(4, 2)`` contact points in the chassis frame relative to the centre of mass (m),
            actuator order (front left, front right, rear left, rear right).
        left: ``(4,)`` booleans, True for the left wheels.
        mass: Total mass (kg).
        mu: Sliding friction coefficient.
        gravity: Gravity (m/s^2).
        com_height: Height of the centre of mass above the floor (m).
        radius: Wheel radius (m).
        kv: Velocity-servo gain of the wheels (N m s/rad).
        slip_scale: Slip speed (m/s) over which friction rises to ``mu * N``:
            ``f = -mu N s / sqrt(|s|^2 + slip_scale^2)``; 0 for Coulomb's law.
        lateral_slip_scale: The same for the lateral force alone, ``f_y = -mu N s_y /
            sqrt(|s|^2 + lateral_slip_scale^2)``: a tyre that is laterally softer than it is
            longitudinally (off, None: ``slip_scale``). An option for the hypothesis of
            ``docs/calibration.md``; MuJoCo's contacts cannot do it.
    """

    xy: NDArray[np.float64]
    left: NDArray[np.bool_]
    mass: float
    mu: float
    gravity: float
    com_height: float
    radius: float
    kv: float
    slip_scale: float = 0.0
    lateral_slip_scale: float | None = None

    @property
    def key(self) -> tuple[float, ...]:
        """Every number of the contacts, for memoising solves."""
        return (
            *self.xy.ravel().tolist(),
            *self.left.tolist(),
            self.mass,
            self.mu,
            self.gravity,
            self.com_height,
            self.radius,
            self.kv,
            self.slip_scale,
            -1.0 if self.lateral_slip_scale is None else self.lateral_slip_scale,
        )

    @functools.cached_property
    def track(self) -> float:
        """Lateral distance between the left and right contacts (m)."""
        return float(self.xy[self.left, 1].mean() - self.xy[~self.left, 1].mean())

    @functools.cached_property
    def wheelbase(self) -> float:
        """Longitudinal distance between the front and rear contacts (m)."""
        return float(self.xy[:2, 0].mean() - self.xy[2:, 0].mean())

    def loads(self, ax: float, ay: float, transfer: bool) -> NDArray[np.float64]:
        """Normal loads (N) under the chassis acceleration ``(ax, ay)`` (body frame).

        Equal without ``transfer``; with it, a turn moves ``m * ay * h / B`` from the inner to the
        outer side and forward acceleration ``m * ax * h / L`` to the rear, each split evenly
        over the two wheels of a side or an axle.
        """
        n = np.full(4, self.mass * self.gravity / 4)
        if transfer:
            side = self.mass * ay * self.com_height / self.track / 2
            axle = self.mass * ax * self.com_height / self.wheelbase / 2
            n = n + np.where(self.left, -side, side) + np.array([-axle, -axle, axle, axle])
        return n


class Turn(NamedTuple):
    """A steady turn: the chassis twist and the wheels' rim speeds and forces."""

    u: float
    """Forward speed of the centre of mass (m/s)."""
    v: float
    """Lateral speed of the centre of mass (m/s, left positive)."""
    omega: float
    """Yaw rate (rad/s)."""
    rims: NDArray[np.float64]
    """Rim speeds of the four wheels (m/s), actuator order."""
    fx: NDArray[np.float64]
    """Longitudinal floor force on each wheel (N)."""


def robot_contacts(model: mujoco.MjModel, wheel_geoms: tuple[int, ...]) -> Contacts:
    """The contact points, mass, friction and servo gain of the robot in a compiled model.

    The contact points are the wheel centres projected on the floor; the friction is the wheels'
    (they have the higher ``priority``); the servo gain is the first actuator's.

    Args:
        model: A compiled model holding the robot upright at ``qpos0`` (``assets/scene.xml``).
        wheel_geoms: The wheel collision geoms in actuator order (``RobotIds.wheel_geoms``).

    Returns:
        The contacts.
    """
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    root = int(model.body_rootid[model.geom_bodyid[wheel_geoms[0]]])
    rot = data.xmat[root].reshape(3, 3)
    local = np.array([rot.T @ (data.geom_xpos[g] - data.subtree_com[root]) for g in wheel_geoms])
    radius = float(model.geom_size[wheel_geoms[0]][0])
    return Contacts(
        xy=local[:, :2].copy(),
        left=local[:, 1] > 0,
        mass=float(model.body_subtreemass[root]),
        mu=float(model.geom_friction[wheel_geoms[0]][0]),
        gravity=float(-model.opt.gravity[2]),
        com_height=radius - float(local[:, 2].mean()),
        radius=radius,
        kv=float(model.actuator_gainprm[0, 0]),
    )


def _forces(
    c: Contacts,
    twist: NDArray[np.float64],
    rims: NDArray[np.float64],
    eps: float,
    inertia: bool,
    transfer: bool,
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Wheel forces ``(fx, fy)`` at a twist and the residual of the chassis balance."""
    u, v, w = twist
    x, y = c.xy[:, 0], c.xy[:, 1]
    sx = u - w * y - rims
    sy = v + w * x
    n = c.loads(-w * v, w * u, transfer and inertia)
    s2 = sx * sx + sy * sy
    lateral = c.slip_scale if c.lateral_slip_scale is None else c.lateral_slip_scale
    fx = -c.mu * n * sx / np.sqrt(s2 + max(eps, c.slip_scale) ** 2)
    fy = -c.mu * n * sy / np.sqrt(s2 + max(eps, lateral) ** 2)
    m = c.mass if inertia else 0.0
    balance = np.array([fx.sum() + m * w * v, fy.sum() - m * w * u, (x * fy - y * fx).sum()])
    return fx, fy, balance


def _floor(c: Contacts) -> float:
    """The smallest slip scale of the friction law: where the continuation can stop."""
    lateral = c.slip_scale if c.lateral_slip_scale is None else c.lateral_slip_scale
    return min(c.slip_scale, lateral)


def _newton(
    fun: Callable[[NDArray[np.float64], float], NDArray[np.float64]],
    x0: NDArray[np.float64],
    speed: float,
    floor: float,
) -> NDArray[np.float64]:
    """Solve ``fun(x, eps) = 0`` by damped Newton steps while ``eps`` shrinks to ``floor``."""
    x = np.array(x0, dtype=np.float64)
    floor = max(floor, 1e-9)
    eps = max(0.05 * speed, floor)
    while True:
        for _ in range(100):
            r = fun(x, eps)
            jac = np.empty((len(r), len(x)))
            h = 1e-7 * speed
            for k in range(len(x)):
                step = np.zeros(len(x))
                step[k] = h
                jac[:, k] = (fun(x + step, eps) - r) / h
            delta = np.linalg.solve(jac, -r)
            largest = float(np.max(np.abs(delta)))
            x += delta * min(1.0, 0.5 * speed / max(largest, 1e-300))
            if largest < 1e-12 * speed:
                break
        else:
            raise ValueError("the steady-turn balance did not converge")
        if eps <= floor:
            return x
        eps = max(0.1 * eps, floor)


def _start(c: Contacts, rim_left: float, rim_right: float) -> NDArray[np.float64]:
    """The kinematic twist of chi = 1 + (L/B)^2 (a start close to every answer), as (u, v, B w)."""
    chi0 = 1 + (c.wheelbase / c.track) ** 2
    return np.array([0.5 * (rim_left + rim_right), 0.0, (rim_right - rim_left) / chi0])


def steady_turn(
    c: Contacts, rim_left: float, rim_right: float, inertia: bool = True, transfer: bool = True
) -> Turn:
    """The steady turn at given rim speeds (both wheels of a side alike, as encoders read them).

    Args:
        c: The robot's contacts (:func:`robot_contacts`).
        rim_left: Rim speed of the left wheels (m/s).
        rim_right: Rim speed of the right wheels (m/s).
        inertia: Balance the chassis' centripetal force (False: quasi-static).
        transfer: With inertia, move load to the outer wheels (:meth:`Contacts.loads`).

    Returns:
        The turn.
    """
    rims = np.where(c.left, rim_left, rim_right).astype(np.float64)
    scale = np.array([1.0, 1.0, 1.0 / c.track])  # solve for (u, v, B omega): all speeds

    def fun(x: NDArray[np.float64], eps: float) -> NDArray[np.float64]:
        return _forces(c, x * scale, rims, eps, inertia, transfer)[2]

    speed = max(abs(rim_left), abs(rim_right), 1e-6)
    u, v, w = _newton(fun, _start(c, rim_left, rim_right), speed, _floor(c)) * scale
    fx = _forces(c, np.array([u, v, w]), rims, 1e-9, inertia, transfer)[0]
    return Turn(float(u), float(v), float(w), rims, fx)


def _servo_fun(
    c: Contacts, commands: NDArray[np.float64], inertia: bool, transfer: bool
) -> Callable[[NDArray[np.float64], float], NDArray[np.float64]]:
    """Residual of the chassis balance and the four servos; unknowns (u, v, B w, rims)."""
    scale = np.array([1.0, 1.0, 1.0 / c.track])
    gain = c.radius**2 / c.kv

    def fun(x: NDArray[np.float64], eps: float) -> NDArray[np.float64]:
        fx, _, balance = _forces(c, x[:3] * scale, x[3:7], eps, inertia, transfer)
        return np.concatenate([balance, x[3:7] - c.radius * commands + fx * gain])

    return fun


_MemoKey = tuple[str, tuple[float, ...], tuple[float | bool | None, ...]]
_TURNS: dict[_MemoKey, Turn] = {}
"""Servo turns already solved (an env asks for the same five actions every time it is built)."""
_COMMANDS: dict[_MemoKey, NDArray[np.float64]] = {}
"""Wheel commands already solved, likewise."""

_Solved = TypeVar("_Solved")


def _memo(
    memo: dict[_MemoKey, _Solved],
    kind: str,
    c: Contacts,
    args: tuple[float | bool | None, ...],
    solve: Callable[[], _Solved],
) -> _Solved:
    key = (kind, c.key, args)
    if key not in memo:
        if len(memo) >= 4096:
            memo.clear()
        memo[key] = solve()
    return memo[key]


def servo_turn(
    c: Contacts, commands: NDArray[np.float64], inertia: bool = True, transfer: bool = True
) -> Turn:
    """The steady turn of four wheel-speed commands through the velocity servos.

    Args:
        c: The robot's contacts.
        commands: Commanded wheel speeds (rad/s), actuator order.
        inertia: See :func:`steady_turn`.
        transfer: See :func:`steady_turn`.

    Returns:
        The turn, with the rim speeds the wheels settle at.
    """
    commands = np.asarray(commands, dtype=np.float64)
    args = (*commands.tolist(), inertia, transfer)
    return _memo(_TURNS, "servo", c, args, lambda: _servo_turn(c, commands, inertia, transfer))


def _servo_turn(c: Contacts, commands: NDArray[np.float64], inertia: bool, transfer: bool) -> Turn:
    cmd_rims = c.radius * commands
    left, right = float(cmd_rims[c.left].mean()), float(cmd_rims[~c.left].mean())
    x0 = np.concatenate([_start(c, left, right), cmd_rims])
    speed = max(float(np.max(np.abs(cmd_rims))), 1e-6)
    x = _newton(_servo_fun(c, commands, inertia, transfer), x0, speed, _floor(c))
    w = float(x[2] / c.track)
    fx = _forces(c, np.array([x[0], x[1], w]), x[3:7], 1e-9, inertia, transfer)[0]
    return Turn(float(x[0]), float(x[1]), w, x[3:7].copy(), fx)


def wheel_commands(
    c: Contacts,
    v: float,
    omega: float,
    limit: float | None = None,
    inertia: bool = True,
    transfer: bool = True,
) -> NDArray[np.float64]:
    """Wheel-speed commands (rad/s, the two of a side alike) whose steady turn is ``(v, omega)``.

    Args:
        c: The robot's contacts.
        v: Forward speed of the centre of mass (m/s).
        omega: Yaw rate (rad/s).
        limit: Wheel speed limit (rad/s): where a command would exceed it, the commands of the
            twist ``(s v, s omega)`` with the largest ``s < 1`` that keeps them within it (the
            same turn radius, slower). None: no limit.
        inertia: See :func:`steady_turn`.
        transfer: See :func:`steady_turn`.

    Returns:
        Four wheel speeds in actuator order.
    """
    mirror = np.array([1, 0, 3, 2])
    if omega < 0 and np.allclose(c.xy[mirror] * [1.0, -1.0], c.xy):  # left-right symmetric
        mirrored: NDArray[np.float64] = wheel_commands(c, v, -omega, limit, inertia, transfer)[
            mirror
        ]
        return mirrored
    args = (float(v), float(omega), limit, inertia, transfer)
    solve = _memo(
        _COMMANDS,
        "commands",
        c,
        args,
        lambda: _wheel_commands(c, v, omega, limit, inertia, transfer),
    )
    return solve.copy()


def _wheel_commands(
    c: Contacts, v: float, omega: float, limit: float | None, inertia: bool, transfer: bool
) -> NDArray[np.float64]:
    chi0 = 1 + (c.wheelbase / c.track) ** 2
    half = 0.5 * chi0 * c.track * omega
    left0, right0 = v - half, v + half
    if abs(half) < 1e-9:  # straight: no slip, the servos hold no torque
        scale = 1.0 if limit is None else min(1.0, limit * c.radius / max(abs(v), 1e-300))
        return np.full(4, scale * v / c.radius)
    speed = max(abs(left0), abs(right0), 1e-6)

    def fun(x: NDArray[np.float64], eps: float) -> NDArray[np.float64]:
        commands = np.where(c.left, x[7], x[8]) / c.radius
        inner = _servo_fun(c, commands, inertia, transfer)(x[:7], eps)
        return np.concatenate([inner, [x[0] - v, x[2] - c.track * omega]])

    rims = np.where(c.left, left0, right0)
    x0 = np.concatenate([_start(c, left0, right0), rims, [left0, right0]])
    x = _newton(fun, x0, speed, _floor(c))
    peak = max(abs(x[7]), abs(x[8])) / c.radius
    if limit is None or peak <= limit:
        commands: NDArray[np.float64] = np.where(c.left, x[7], x[8]) / c.radius
        return commands
    outer = 7 if abs(x[7]) > abs(x[8]) else 8
    bound = math.copysign(limit * c.radius, x[outer])

    def scaled(y: NDArray[np.float64], eps: float) -> NDArray[np.float64]:
        rim_cmd = np.array([y[7], y[7]])
        rim_cmd[outer - 7] = bound
        commands = np.where(c.left, rim_cmd[0], rim_cmd[1]) / c.radius
        inner = _servo_fun(c, commands, inertia, transfer)(y[:7], eps)
        return np.concatenate([inner, [y[0] - y[8] * v, y[2] - y[8] * c.track * omega]])

    s0 = limit / peak
    y0 = np.concatenate([x[:7] * s0, [x[15 - outer] * s0, s0]])
    y = _newton(scaled, y0, speed * s0, _floor(c))
    rim_cmd = np.array([y[7], y[7]])
    rim_cmd[outer - 7] = bound
    limited: NDArray[np.float64] = np.where(c.left, rim_cmd[0], rim_cmd[1]) / c.radius
    return limited


def chi_of(c: Contacts, rim_left: float, rim_right: float, omega: float) -> float:
    """The effective track-width factor ``((rim_right - rim_left) / track) / omega``."""
    return (rim_right - rim_left) / c.track / omega


def turn_ratio(c: Contacts, u: float, v: float, omega: float) -> float:
    """lambda: the turn radius of the centre of mass over half the track (0 for a spin)."""
    return math.hypot(u, v) / abs(omega) / (0.5 * c.track)
