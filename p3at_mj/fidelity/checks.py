"""The fidelity card's checks: the simulated P3-AT against its anchors, row by row.

Each ``*_section(model, fast)`` drives the robot of a compiled floor model (``assets/scene.xml``
by default) with constant wheel commands (:mod:`p3at_mj.fidelity.drive`) and returns its rows and
the tables of what it measured:

- :func:`chi_section`: the skid-steer ratio chi by turn radius and speed, beside the rigid
  four-contact solve (:mod:`p3at_mj.skid`) and Wang et al. 2015's measured robot;
- :func:`spin_section`: one spin in place over three revolutions: the yaw rate against world
  heading (a friction pyramid fixed in the world makes it depend on heading), the spin centre's
  drift per revolution and where the spin centre lies;
- :func:`p3at_mj.fidelity.arcs.arc_section`: the instantaneous centres of rotation (ICR) along
  arcs, the side-speed factors (effective against commanded rim speed) and which kinematic
  model, of the four Baril et al. 2020 compare, predicts held-out runs best;
- :func:`servo_section`: the step response of the wheels' velocity servos.

``fast`` runs fewer and shorter cases (what the tests run).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj import skid
from p3at_mj.fidelity.arcs import arc_section
from p3at_mj.fidelity.card import Row, Section, Table, judged, percent, span
from p3at_mj.fidelity.drive import SETTLE, ChiCase, chi_case, trace, wang_chi, wheel_centre
from p3at_mj.robot import RobotIds, RobotParams

WANG_RANGE = (1.41, 1.47)
"""chi of the real P3-AT over all turn radii (Wang et al. 2015, ``docs/calibration.md``)."""

CHI_TOLERANCE = 0.01
"""Largest relative error of chi against the rigid four-contact solve."""

HEADING_FLATNESS = 0.01
"""Largest spread of the spin's yaw rate over world headings, relative to its mean."""

SPIN_DRIFT = 0.03
"""Largest drift of the spin centre per revolution (m): "a few cm at most"."""

SPIN_CENTRE = 0.03
"""Largest distance of the spin centre from the centre of the wheel contacts (m)."""

SPIN_RIM = 0.4
"""Rim speed of the spin in place (m/s)."""


def _spin_ctrl(rim: float, radius: float) -> NDArray[np.float64]:
    ctrl: NDArray[np.float64] = np.array([-rim, rim, -rim, rim]) / radius
    return ctrl


# --- chi ---------------------------------------------------------------------------------------


def chi_cases(model: mujoco.MjModel, fast: bool) -> list[ChiCase]:
    """The turns of :func:`chi_section`: speeds 0.2-0.8 m/s, lambda 0-7 (left turns)."""
    contacts = skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms)
    speeds = (0.2, 0.8) if fast else (0.2, 0.5, 0.8)
    lams = (0.0, 1.5, 7.0) if fast else (0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0)
    duration = 3.0 if fast else 4.0
    cases = (chi_case(model, contacts, s, lam, duration) for s in speeds for lam in lams)
    return [case for case in cases if case is not None]


def chi_section(model: mujoco.MjModel, fast: bool) -> Section:
    """The skid-steer ratio against lambda and speed, beside the rigid solve and the robot."""
    cases = chi_cases(model, fast)
    rows = []
    for speed in sorted({c.speed for c in cases}):
        worst = max((c for c in cases if c.speed == speed), key=lambda c: abs(c.error))
        rows.append(
            Row(
                check=f"chi against the rigid four-contact solve, {speed:.1f} m/s, lambda 0-7",
                anchor="rigid Coulomb model (p3at_mj/skid.py, docs/calibration.md)",
                band=f"within {100 * CHI_TOLERANCE:.0f} %",
                value=f"largest error {percent(worst.error)} (lambda {worst.lam:.2f})",
                verdict=judged(abs(worst.error) <= CHI_TOLERANCE),
            )
        )
    spins = [c.chi for c in cases if c.lam < 0.05]
    low, high = min(spins), max(spins)
    rows.append(
        Row(
            check="chi in a spin in place, 0.2-0.8 m/s",
            anchor="Wang et al. 2015 (measured P3-AT)",
            band=f"{WANG_RANGE[0]:.2f}-{WANG_RANGE[1]:.2f} (the measured range)",
            value=f"{low:.4f}-{high:.4f}",
            verdict=judged(WANG_RANGE[0] <= low and high <= WANG_RANGE[1], measured_robot=True),
        )
    )
    speeds = sorted({c.speed for c in cases})
    wide = [max((c for c in cases if c.speed == s), key=lambda c: c.lam) for s in speeds]
    gaps = [c.chi / float(wang_chi(c.lam)) - 1 for c in wide]
    inside = max(abs(g) for g in gaps) <= CHI_TOLERANCE
    rows.append(
        Row(
            check="chi on wide arcs (lambda 7), 0.2-0.8 m/s",
            anchor="Wang et al. 2015 (measured P3-AT's fit)",
            band=f"within {100 * CHI_TOLERANCE:.0f} % of the fit there "
            f"({span([float(wang_chi(c.lam)) for c in wide], '.3f')})",
            value=f"{min(c.chi for c in wide):.4f}-{max(c.chi for c in wide):.4f} "
            f"({percent(min(gaps))} to {percent(max(gaps))})",
            verdict=judged(inside, measured_robot=True),
            note=""
            if inside
            else f"chi stays {percent(min(gaps))} to {percent(max(gaps))} above the measured "
            "robot's: a rigid point contact with isotropic Coulomb friction (what MuJoCo "
            "simulates, and the rigid solve beside it) keeps chi near 1 + (L/B)^2 on wide arcs; "
            "the real robot's fall is most likely its pneumatic tyres' lateral compliance "
            "(docs/calibration.md).",
        )
    )
    table = Table(
        title="chi by speed and turn radius",
        header=(
            "speed (m/s)",
            "lambda",
            "chi (MuJoCo)",
            "rigid solve",
            "error",
            "Wang et al.",
            "against Wang",
        ),
        rows=[
            (
                f"{c.speed:.1f}",
                f"{c.lam:.2f}",
                f"{c.chi:.4f}",
                f"{c.theory:.4f}",
                percent(c.error),
                f"{float(wang_chi(c.lam)):.4f}",
                percent(c.chi / float(wang_chi(c.lam)) - 1),
            )
            for c in cases
        ],
        text="Left turns driven by constant rim speeds; chi from the wheel encoders, the rigid "
        "solve at the measured rim speeds (with the chassis' inertia and load transfer); lambda "
        "is the measured turn radius over half the track. At 0.8 m/s, lambda 1-2 would need an "
        "outer rim faster than the actuators' 1.2 m/s.",
    )
    return Section(rows, [table])


# --- the spin in place -------------------------------------------------------------------------


def heading_profile(
    heading: NDArray[np.float64], yaw_rate: NDArray[np.float64], width_deg: float = 5.0
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Mean yaw rate by world heading, folded into 0-45 degrees.

    A friction pyramid fixed in the world repeats every 90 degrees of heading and mirrors about
    45, so the heading is folded there.

    Args:
        heading: World heading at each step (rad).
        yaw_rate: Yaw rate at each step (rad/s).
        width_deg: Width of a heading bin (degrees).

    Returns:
        ``(centres, means)``: the bins' centre headings (degrees) and mean yaw rates.
    """
    folded = np.degrees(heading) % 90.0
    folded = np.minimum(folded, 90.0 - folded)
    count = round(45.0 / width_deg)
    bins = np.clip((folded // width_deg).astype(int), 0, count - 1)
    means = np.array([yaw_rate[bins == b].mean() for b in range(count)])
    return (np.arange(count) + 0.5) * width_deg, means


def spin_section(model: mujoco.MjModel, fast: bool) -> Section:
    """Heading invariance, drift and position of the spin centre over three revolutions."""
    spec = RobotParams.from_model(model)
    chi0 = 1 + (spec.wheelbase / spec.track) ** 2
    period = 2 * math.pi * chi0 * spec.track / (2 * SPIN_RIM)
    run = trace(model, _spin_ctrl(SPIN_RIM, spec.wheel_radius), SETTLE + 3.2 * period, 0.0, False)
    k0 = round(SETTLE / model.opt.timestep)
    heading, rate, xy = run.heading[k0:], run.yaw_rate[k0:], run.xy[k0:]
    centres, means = heading_profile(heading, rate)
    flatness = float((means.max() - means.min()) / means.mean())
    turns = (heading - heading[0]) / (2 * math.pi)
    marks = [0, *(int(np.argmax(turns >= k)) for k in (1, 2, 3))]
    drifts = np.linalg.norm(np.diff(xy[marks], axis=0), axis=1)
    # The instantaneous centre of rotation in the chassis frame: (-v_y / w, v_x / w).
    icr = np.array([np.mean(-run.vy[k0:] / rate), np.mean(run.vx[k0:] / rate)])
    offset = icr - wheel_centre(model)
    rows = [
        Row(
            check="spin yaw rate against world heading 0-45 deg",
            anchor="peer failure: jackal_simulator #18 (the yaw rate drops when the body's "
            "diagonals line up with the world axes)",
            band=f"flat within {100 * HEADING_FLATNESS:.0f} %",
            value=f"spread {100 * flatness:.3f} % of {means.mean():.3f} rad/s",
            verdict=judged(flatness <= HEADING_FLATNESS),
        ),
        Row(
            check="spin-centre drift per revolution",
            anchor="peer failure: husky #105 (1-1.5 m sideways over three in-place turns)",
            band=f"at most {100 * SPIN_DRIFT:.0f} cm",
            value=f"largest {100 * drifts.max():.3f} cm over 3 revolutions",
            verdict=judged(float(drifts.max()) <= SPIN_DRIFT),
        ),
        Row(
            check="spin centre against the centre of the wheel contacts",
            anchor="peer failure: gz-sim #2174 (the spin centre at the rear axle, "
            f"{100 * spec.wheelbase / 2:.1f} cm behind)",
            band=f"within {100 * SPIN_CENTRE:.0f} cm",
            value=f"{100 * float(np.hypot(*offset)):.2f} cm (x {100 * offset[0]:+.2f}, "
            f"y {100 * offset[1]:+.2f})",
            verdict=judged(float(np.hypot(*offset)) <= SPIN_CENTRE),
        ),
    ]
    table = Table(
        title="the spin in place: yaw rate by world heading",
        header=("heading (deg, folded)", "yaw rate (rad/s)", "against the mean"),
        rows=[
            (f"{c:.1f}", f"{m:.4f}", percent(m / means.mean() - 1))
            for c, m in zip(centres, means, strict=True)
        ],
        text=f"Rim speeds -{SPIN_RIM} / +{SPIN_RIM} m/s from rest, three revolutions after "
        f"{SETTLE} s; the heading folded into 0-45 deg (a world-fixed friction pyramid repeats "
        "every 90 deg). Spin-centre drift per revolution: "
        + ", ".join(f"{100 * d:.3f} cm" for d in drifts)
        + ".",
    )
    return Section(rows, [table])


# --- the wheel servos --------------------------------------------------------------------------


def servo_section(model: mujoco.MjModel, fast: bool) -> Section:
    """Rise time, overshoot and settling of a wheel-speed step from rest (0 to 0.5 m/s)."""
    spec = RobotParams.from_model(model)
    ids = RobotIds.from_model(model)
    target = 0.5 / spec.wheel_radius
    run = trace(model, np.full(4, target), 1.0, 0.0, False)
    speed = run.wheels[:, 0]
    dt = model.opt.timestep
    t = np.concatenate([[0.0], run.t])
    w = np.concatenate([[0.0], speed])

    def crossing(level: float) -> float:
        k = int(np.argmax(w >= level))
        return float(t[k - 1] + (level - w[k - 1]) / (w[k] - w[k - 1]) * dt)

    rise = crossing(0.9 * target) - crossing(0.1 * target)
    overshoot = max(float(w.max()) / target - 1, 0.0)
    outside = np.nonzero(np.abs(w / target - 1) > 0.02)[0]
    settling = float(t[outside[-1] + 1]) if len(outside) else 0.0
    # Torque-limited: each wheel's torque limit accelerates its own inertia and a quarter of the
    # robot rolling on it.
    joint = ids.wheel_joints[0]
    body = int(model.jnt_bodyid[joint])
    frame = np.empty(9)
    mujoco.mju_quat2Mat(frame, model.body_iquat[body])
    axis = frame.reshape(3, 3).T @ model.jnt_axis[joint]  # in the principal axes
    inertia = float(model.dof_armature[ids.wheel_dofs[0]] + axis**2 @ model.body_inertia[body])
    torque = float(model.actuator_forcerange[ids.actuators[0]][1])
    accel = torque / (inertia + spec.mass * spec.wheel_radius**2 / 4)
    ramp = target / accel
    anchor = (
        "the servo's torque limit (assets/p3at.xml: forcerange, armature; docs/calibration.md); "
        "no measured step response of the real robot in the project's sources"
    )
    rows = [
        Row(
            check="wheel servo step 0-0.5 m/s: rise time (10-90 %)",
            anchor=anchor,
            band=f"within 25 % of the torque-limited {1000 * 0.8 * ramp:.0f} ms",
            value=f"{1000 * rise:.0f} ms",
            verdict=judged(abs(rise / (0.8 * ramp) - 1) <= 0.25),
        ),
        Row(
            check="wheel servo step 0-0.5 m/s: overshoot",
            anchor="docs/calibration.md (no chatter of the velocity servos)",
            band="at most 2 %",
            value=f"{100 * overshoot:.2f} %",
            verdict=judged(overshoot <= 0.02),
        ),
        Row(
            check="wheel servo step 0-0.5 m/s: settling time (2 %)",
            anchor=anchor,
            band=f"within 1.5 x the torque-limited ramp ({1000 * 1.5 * ramp:.0f} ms)",
            value=f"{1000 * settling:.0f} ms",
            verdict=judged(settling <= 1.5 * ramp),
        ),
    ]
    return Section(rows)


SECTIONS: tuple[Callable[[mujoco.MjModel, bool], Section], ...] = (
    chi_section,
    spin_section,
    arc_section,
    servo_section,
)
"""Every group of checks, in the card's order."""


REFERENCES = (
    "Wang et al. 2015, Sensors 15(5):9681: chi of the real P3-AT against the turn radius "
    "(1.41-1.47; the fit 1 + 0.4728 / (1 + 0.0538 sqrt(lambda))).",
    "Mandow et al. 2007: side-speed factors of the real P3-AT, 0.905-0.946.",
    "Pentzer et al. 2014: the ICRs of a skid-steer robot stay clustered at low dynamics.",
    "Baril et al. 2020: ideal differential drive, extended differential drive, radius of "
    "curvature and full linear models compared on a skid-steer robot's logs.",
    "Peer simulators' bug reports: jackal_simulator #18 (yaw rate against heading), husky #105 "
    "(drift in in-place turns), gz-sim #2174 (the spin centre at the rear axle).",
)
"""The works the anchors name, as ``docs/calibration.md`` and the project's fidelity brief cite
them (not re-checked against the papers here)."""


def model_summary(model: mujoco.MjModel) -> str:
    """The compiled model's physics options, for the card's introduction."""
    opt = model.opt
    return (
        f"MuJoCo {mujoco.__version__}, timestep {opt.timestep:g} s, "
        f"{mujoco.mjtIntegrator(opt.integrator).name[6:].lower()} integrator, "
        f"{mujoco.mjtCone(opt.cone).name[7:].lower()} friction cone, "
        f"solver tolerance {opt.tolerance:g}"
    )


def measure(model: mujoco.MjModel, fast: bool = False) -> list[Section]:
    """Run every check on ``model`` (:data:`SECTIONS`).

    Args:
        model: A compiled model of the robot on a flat floor (``assets/scene.xml``).
        fast: Fewer and shorter cases.

    Returns:
        The sections, in the card's order.
    """
    return [section(model, fast) for section in SECTIONS]
