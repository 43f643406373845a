"""Drive the robot on a flat floor with constant wheel commands and record what it does.

The measurements the calibration (``benchmarks/calibrate_drive.py``) and the fidelity card
(:mod:`p3at_mj.fidelity.checks`) share: a run of constant wheel-speed commands from the ``home``
keyframe, recorded step by step (:func:`trace`) or averaged over its settled part
(:func:`simulate`), the wheels' floor contacts, and the chi of the measured P3-AT (Wang et al.
2015's fit) with the rim speeds that reach a turn-radius ratio.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj import skid
from p3at_mj.robot import RobotIds, RobotParams

WANG = (0.4728, 0.0538)
"""Wang et al. 2015 (Sensors 15(5):9681), the P3-AT's fit: chi = 1 + a / (1 + b sqrt(lambda))."""


def wang_chi(lam: NDArray[np.float64] | float) -> NDArray[np.float64]:
    """The measured P3-AT's chi at turn-radius ratio ``lam`` (Wang et al.'s fit).

    Args:
        lam: Turn radius of the centre of mass over half the track.

    Returns:
        chi, the shape of ``lam``.
    """
    return 1 + WANG[0] / (1 + WANG[1] * np.sqrt(np.asarray(lam, dtype=np.float64)))


def rims_for(speed: float, lam_kin: float, limit: float = 1.2) -> tuple[float, float] | None:
    """Rim speeds of mean magnitude ``speed`` and ratio ``(v_r + v_l) / (v_r - v_l) = lam_kin``.

    Args:
        speed: Mean of the two sides' rim speed magnitudes (m/s).
        lam_kin: The kinematic turn-radius ratio (0 for a spin, left turns).
        limit: The largest rim speed the wheels reach (m/s).

    Returns:
        ``(v_l, v_r)``, or None where the outer wheel would exceed ``limit``.
    """
    if lam_kin >= 1:
        vl, vr = speed - speed / lam_kin, speed + speed / lam_kin
    else:
        vl, vr = speed * lam_kin - speed, speed * lam_kin + speed
    return (vl, vr) if max(abs(vl), abs(vr)) <= limit + 1e-9 else None


def wheel_floor_contacts(model: mujoco.MjModel, data: mujoco.MjData, ids: RobotIds) -> int:
    """Wheels the floor pushes with more than 1 % of their static load.

    Args:
        model: The compiled model.
        data: Its data after a step.
        ids: The robot's ids in ``model``.

    Returns:
        How many of the four wheels touch.
    """
    wheels = set(ids.wheel_geoms)
    threshold = -0.01 * model.opt.gravity[2] * model.body_subtreemass[ids.base_body] / 4
    force = np.zeros(6)
    touching = set()
    for i in range(data.ncon):
        c = data.contact[i]
        for g in (c.geom1, c.geom2):
            if g in wheels:
                mujoco.mj_contactForce(model, data, i, force)
                if force[0] > threshold:
                    touching.add(g)
    return len(touching)


SETTLE = 1.5
"""Seconds left out at the start of each constant-command run."""


def com_offset(model: mujoco.MjModel) -> NDArray[np.float64]:
    """The centre of mass in the chassis frame of ``base_link`` (x, y; m), at ``home``."""
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    mujoco.mj_forward(model, data)
    rot = data.xmat[ids.base_body].reshape(3, 3)
    com: NDArray[np.float64] = rot.T @ (data.subtree_com[ids.base_body] - data.xpos[ids.base_body])
    return com[:2]


def wheel_centre(model: mujoco.MjModel) -> NDArray[np.float64]:
    """The centre of the four wheel centres in the chassis frame (x, y; m)."""
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    rot = data.xmat[ids.base_body].reshape(3, 3)
    base = data.xpos[ids.base_body]
    local = [rot.T @ (data.geom_xpos[g] - base) for g in ids.wheel_geoms]
    centre: NDArray[np.float64] = np.mean(local, axis=0)
    return centre[:2]


@dataclass(frozen=True)
class Trace:
    """One run recorded at every physics step (arrays of one row per step).

    Attributes:
        t: Time after the step (s).
        xy: ``(n, 2)`` position of ``base_link`` in the world (m).
        heading: Yaw of ``base_link`` (rad, unwrapped).
        vx: Forward speed of ``base_link`` (m/s, chassis frame).
        vy: Lateral speed of ``base_link`` (m/s, chassis frame, left positive).
        yaw_rate: Yaw rate (rad/s).
        rim_left: Mean rim speed of the left wheels (encoders: joint speed x radius, m/s).
        rim_right: The same for the right wheels.
        wheels: ``(n, 4)`` wheel joint speeds (rad/s), actuator order.
        contacts: Wheels touching the floor (:func:`wheel_floor_contacts`).
        warnings: MuJoCo warnings raised during the run.
    """

    t: NDArray[np.float64]
    xy: NDArray[np.float64]
    heading: NDArray[np.float64]
    vx: NDArray[np.float64]
    vy: NDArray[np.float64]
    yaw_rate: NDArray[np.float64]
    rim_left: NDArray[np.float64]
    rim_right: NDArray[np.float64]
    wheels: NDArray[np.float64]
    contacts: NDArray[np.int64]
    warnings: int


def trace(
    model: mujoco.MjModel,
    ctrl: NDArray[np.float64],
    duration: float,
    start_yaw: float = 0.0,
    count_contacts: bool = True,
) -> Trace:
    """Drive with constant wheel speeds from the ``home`` keyframe and record every step.

    Args:
        model: A compiled model of the robot on a floor (``assets/scene.xml``).
        ctrl: Wheel speed commands (rad/s), actuator order.
        duration: Seconds to run.
        start_yaw: The chassis' initial world heading (rad), about the vertical.
        count_contacts: Count the touching wheels each step (:func:`wheel_floor_contacts`);
            without it ``contacts`` reads 4.

    Returns:
        The trace.
    """
    ids = RobotIds.from_model(model)
    radius = RobotParams.from_model(model).wheel_radius
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    q = ids.root_qpos
    if start_yaw:
        turn = np.array([math.cos(start_yaw / 2), 0.0, 0.0, math.sin(start_yaw / 2)])
        quat = np.empty(4)
        mujoco.mju_mulQuat(quat, turn, data.qpos[q + 3 : q + 7].copy())
        data.qpos[q + 3 : q + 7] = quat
    mujoco.mj_forward(model, data)
    data.ctrl[list(ids.actuators)] = ctrl
    n = round(duration / model.opt.timestep)
    rows = np.zeros((n, 7))
    wheels = np.zeros((n, 4))
    contacts = np.full(n, 4, dtype=np.int64)
    dof, wheel_dofs = ids.root_dof, list(ids.wheel_dofs)
    for k in range(n):
        mujoco.mj_step(model, data)
        w, x, y, z = data.qpos[q + 3 : q + 7]
        heading = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
        c, s = math.cos(heading), math.sin(heading)
        vx, vy = data.qvel[dof], data.qvel[dof + 1]
        wheels[k] = data.qvel[wheel_dofs]
        body = (c * vx + s * vy, -s * vx + c * vy, data.qvel[dof + 5])
        rows[k] = (data.qpos[q], data.qpos[q + 1], heading, *body, 0.0)
        if count_contacts:
            contacts[k] = wheel_floor_contacts(model, data, ids)
    return Trace(
        t=np.arange(1, n + 1) * model.opt.timestep,
        xy=rows[:, :2],
        heading=np.unwrap(rows[:, 2]),
        vx=rows[:, 3],
        vy=rows[:, 4],
        yaw_rate=rows[:, 5],
        rim_left=0.5 * (wheels[:, 0] + wheels[:, 2]) * radius,
        rim_right=0.5 * (wheels[:, 1] + wheels[:, 3]) * radius,
        wheels=wheels,
        contacts=contacts,
        warnings=int(sum(w.number for w in data.warning)),
    )


@dataclass(frozen=True)
class Run:
    """Steady-state averages of one constant command (:func:`simulate`).

    Attributes:
        v: Forward speed (m/s), chassis frame.
        vy: Lateral speed (m/s), chassis frame.
        yaw_rate: Yaw rate (rad/s).
        rim_left: Measured rim speed of the left wheels (m/s).
        rim_right: The same for the right wheels.
        contact_frac: Fraction of steps with all four wheels touching the floor.
        min_wheel_contacts: Fewest wheels touching in one step.
        heading_change: Total yaw over the measured window (rad).
        warnings: MuJoCo warnings.
        yaw_chatter: Standard deviation of the per-step yaw rate in the window (rad/s): 0 when
            smooth.
        t: Time of each step (s).
        yaw_series: Heading at each step (rad, unwrapped).
    """

    v: float
    vy: float
    yaw_rate: float
    rim_left: float
    rim_right: float
    contact_frac: float
    min_wheel_contacts: int
    heading_change: float
    warnings: int
    yaw_chatter: float
    t: NDArray[np.float64]
    yaw_series: NDArray[np.float64]


def simulate(
    model: mujoco.MjModel,
    ctrl: NDArray[np.float64],
    duration: float = 4.0,
    settle: float = SETTLE,
) -> Run:
    """Drive with constant wheel speeds; average over ``[settle, duration]``.

    Args:
        model: A compiled model of the robot on a floor.
        ctrl: Wheel speed commands (rad/s), actuator order.
        duration: Seconds to run.
        settle: Seconds left out of the averages.

    Returns:
        The averages.
    """
    run = trace(model, ctrl, duration)
    window = slice(round(settle / model.opt.timestep), len(run.t))
    return Run(
        v=float(run.vx[window].mean()),
        vy=float(run.vy[window].mean()),
        yaw_rate=float(run.yaw_rate[window].mean()),
        rim_left=float(run.rim_left[window].mean()),
        rim_right=float(run.rim_right[window].mean()),
        contact_frac=float(np.mean(run.contacts[window] == 4)),
        min_wheel_contacts=int(run.contacts[window].min()),
        heading_change=float(run.heading[-1] - run.heading[window.start]),
        warnings=run.warnings,
        yaw_chatter=float(np.std(run.yaw_rate[window])),
        t=run.t,
        yaw_series=run.heading,
    )


@dataclass(frozen=True)
class ChiCase:
    """chi of one constant-command turn, measured and from the rigid four-contact solve.

    Attributes:
        speed: Mean rim speed magnitude commanded (m/s).
        command: Commanded rim speeds ``(v_l, v_r)`` (m/s).
        run: The run's steady averages.
        lam: Measured turn-radius ratio: radius of the centre of mass over half the track.
        chi: chi from the wheel encoders, ``((v_r - v_l) / track) / yaw rate``.
        chi_cmd: The same from the commanded rim speeds.
        theory: chi of the rigid solve (:func:`p3at_mj.skid.steady_turn`) at the measured rim
            speeds, with the chassis' inertia and load transfer.
        equal_loads: The same without the load transfer.
        quasi_static: The same without inertia.
    """

    speed: float
    command: tuple[float, float]
    run: Run
    lam: float
    chi: float
    chi_cmd: float
    theory: float
    equal_loads: float
    quasi_static: float

    @property
    def error(self) -> float:
        """``chi / theory - 1``."""
        return self.chi / self.theory - 1


def chi_case(
    model: mujoco.MjModel, contacts: skid.Contacts, speed: float, lam: float, duration: float
) -> ChiCase | None:
    """Drive the turn of kinematic ratio ``lam / (1 + (L/B)^2)`` and solve it rigidly.

    Args:
        model: A compiled model of the robot on a floor.
        contacts: The robot's contacts in ``model`` (:func:`p3at_mj.skid.robot_contacts`).
        speed: Mean rim speed magnitude (m/s).
        lam: The turn-radius ratio aimed at (0 for a spin).
        duration: Seconds to run (the first 1.5 s are left out).

    Returns:
        The case, or None where the outer wheel would exceed the actuators' rim speed.
    """
    chi0 = 1 + (contacts.wheelbase / contacts.track) ** 2
    rims = rims_for(speed, lam / chi0)
    if rims is None:
        return None
    vl, vr = rims
    run = simulate(model, np.array([vl, vr, vl, vr]) / contacts.radius, duration=duration)
    left, right = run.rim_left, run.rim_right

    def solved(**kwargs: bool) -> float:
        turn = skid.steady_turn(contacts, left, right, **kwargs)
        return skid.chi_of(contacts, left, right, turn.omega)

    return ChiCase(
        speed=speed,
        command=(vl, vr),
        run=run,
        lam=abs(run.v) / abs(run.yaw_rate) / (0.5 * contacts.track),
        chi=skid.chi_of(contacts, left, right, run.yaw_rate),
        chi_cmd=skid.chi_of(contacts, vl, vr, run.yaw_rate),
        theory=solved(),
        equal_loads=solved(transfer=False),
        quasi_static=solved(inertia=False),
    )
