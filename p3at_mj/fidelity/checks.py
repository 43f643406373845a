"""The fidelity card's checks: the simulated P3-AT against its anchors, row by row.

Each ``*_section(model, fast)`` drives the robot of a compiled floor model (``assets/scene.xml``
by default) with constant wheel commands (:mod:`p3at_mj.fidelity.drive`) and returns its rows and
the tables of what it measured:

- :func:`chi_section`: the skid-steer ratio chi by turn radius and speed, beside the rigid
  four-contact solve (:mod:`p3at_mj.skid`) and Wang et al. 2015's measured robot;
- :func:`spin_section`: one spin in place over three revolutions: the yaw rate against world
  heading (a friction pyramid fixed in the world makes it depend on heading), the spin centre's
  drift per revolution and where the spin centre lies;
- :func:`arc_section`: the instantaneous centres of rotation (ICR) along arcs, the side-speed
  factors (effective against commanded rim speed) and which kinematic model, of the four
  Baril et al. 2020 compare, predicts held-out runs best;
- :func:`servo_section`: the step response of the wheels' velocity servos.

``fast`` runs fewer and shorter cases (what the tests run).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj import skid
from p3at_mj.fidelity.card import Row, Section, Table, judged
from p3at_mj.fidelity.drive import ChiCase, chi_case, simulate, trace, wang_chi
from p3at_mj.fidelity.kinematics import (
    MODELS,
    ExtendedDifferentialDrive,
    IdealDifferentialDrive,
    lateral_error,
    twist_error,
)
from p3at_mj.robot import RobotIds, RobotSpec

WANG_RANGE = (1.41, 1.47)
"""chi of the real P3-AT over all turn radii (Wang et al. 2015, ``docs/calibration.md``)."""

MANDOW_FACTORS = (0.905, 0.946)
"""Side-speed factors of the real P3-AT (Mandow et al. 2007)."""

CHI_TOLERANCE = 0.01
"""Largest relative error of chi against the rigid four-contact solve."""

HEADING_FLATNESS = 0.01
"""Largest spread of the spin's yaw rate over world headings, relative to its mean."""

SPIN_DRIFT = 0.03
"""Largest drift of the spin centre per revolution (m): "a few cm at most"."""

SPIN_CENTRE = 0.03
"""Largest distance of the spin centre from the centre of the wheel contacts (m)."""

ICR_SPREAD = 0.05
"""Largest spread of an ICR coordinate over the low-dynamics arcs, as a fraction of the track."""

LOW_ACCELERATION = 0.25
"""Largest lateral acceleration (m/s^2) of an arc at "low dynamics"."""

ICR_GAP = 0.01
"""Largest distance (m) of an ICR coordinate from the rigid solve's."""

SPIN_RIM = 0.4
"""Rim speed of the spin in place (m/s)."""

SETTLE = 1.5
"""Seconds left out at the start of each constant-command run."""


def _pct(x: float) -> str:
    return f"{100 * x:+.2f} %"


def _span(values: list[float], spec: str) -> str:
    """``low-high`` of the values as printed, one figure where both print alike."""
    low, high = format(min(values), spec), format(max(values), spec)
    return low if low == high else f"{low}-{high}"


def _spin_ctrl(rim: float, radius: float) -> NDArray[np.float64]:
    return np.array([-rim, rim, -rim, rim]) / radius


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
                value=f"largest error {_pct(worst.error)} (lambda {worst.lam:.2f})",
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
            f"({_span([float(wang_chi(c.lam)) for c in wide], '.3f')})",
            value=f"{min(c.chi for c in wide):.4f}-{max(c.chi for c in wide):.4f} "
            f"({_pct(min(gaps))} to {_pct(max(gaps))})",
            verdict=judged(inside, measured_robot=True),
            note=""
            if inside
            else f"chi stays {_pct(min(gaps))} to {_pct(max(gaps))} above the measured robot's: "
            "a rigid point contact with isotropic Coulomb friction (what MuJoCo simulates, and "
            "the rigid solve beside it) keeps chi near 1 + (L/B)^2 on wide arcs; the real robot's "
            "fall is most likely its pneumatic tyres' lateral compliance (docs/calibration.md).",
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
                _pct(c.error),
                f"{float(wang_chi(c.lam)):.4f}",
                _pct(c.chi / float(wang_chi(c.lam)) - 1),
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


def _com_offset(model: mujoco.MjModel) -> NDArray[np.float64]:
    """The centre of mass in the chassis frame of ``base_link`` (x, y; m), at ``home``."""
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    mujoco.mj_forward(model, data)
    rot = data.xmat[ids.base_body].reshape(3, 3)
    return (rot.T @ (data.subtree_com[ids.base_body] - data.xpos[ids.base_body]))[:2]


def _wheel_centre(model: mujoco.MjModel) -> NDArray[np.float64]:
    """The centre of the four wheel centres in the chassis frame (x, y; m)."""
    ids = RobotIds.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    rot = data.xmat[ids.base_body].reshape(3, 3)
    base = data.xpos[ids.base_body]
    local = [rot.T @ (data.geom_xpos[g] - base) for g in ids.wheel_geoms]
    return np.mean(local, axis=0)[:2]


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
    spec = RobotSpec.from_model(model)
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
    offset = icr - _wheel_centre(model)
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
            (f"{c:.1f}", f"{m:.4f}", _pct(m / means.mean() - 1))
            for c, m in zip(centres, means, strict=True)
        ],
        text=f"Rim speeds -{SPIN_RIM} / +{SPIN_RIM} m/s from rest, three revolutions after "
        f"{SETTLE} s; the heading folded into 0-45 deg (a world-fixed friction pyramid repeats "
        "every 90 deg). Spin-centre drift per revolution: "
        + ", ".join(f"{100 * d:.3f} cm" for d in drifts)
        + ".",
    )
    return Section(rows, [table])


# --- arcs: ICRs, side-speed factors, kinematic models ------------------------------------------


@dataclass(frozen=True)
class DriveRun:
    """One constant command's steady motion, for the arc checks.

    Attributes:
        speed: The speed it was chosen by: the faster side's rim speed in a spin, else the mean
            of the two (m/s).
        command: Commanded rim speeds ``(v_l, v_r)`` (m/s).
        rims: Measured rim speeds ``(v_l, v_r)`` (m/s, encoders).
        twist: Steady ``(v_x, v_y, omega)`` of ``base_link`` (chassis frame; m/s, rad/s).
    """

    speed: float
    command: tuple[float, float]
    rims: tuple[float, float]
    twist: tuple[float, float, float]


def drive_runs(model: mujoco.MjModel, fast: bool) -> list[DriveRun]:
    """Straights, left and right arcs and spins at 0.2-0.8 m/s (constant commands)."""
    spec = RobotSpec.from_model(model)
    speeds = (0.2, 0.5, 0.8) if fast else (0.2, 0.35, 0.5, 0.65, 0.8)
    ratios = (0.0, 0.4, 1.5, 4.0) if fast else (0.0, 0.25, 0.5, 1.0, 1.5, 2.5, 4.0, 7.0)
    runs = []
    for speed in speeds:
        for k, ratio in enumerate((*ratios, math.inf)):
            half = speed if ratio == 0 else speed / ratio
            vl, vr = speed - half, speed + half
            if ratio < 1:
                vl, vr = speed * ratio - speed, speed * ratio + speed
            if k % 2:  # every other turn to the right
                vl, vr = vr, vl
            if max(abs(vl), abs(vr)) > spec.max_rim_speed:
                continue
            ctrl = np.array([vl, vr, vl, vr]) / spec.wheel_radius
            run = simulate(model, ctrl, duration=3.0 if fast else 4.0, settle=SETTLE)
            runs.append(
                DriveRun(
                    speed, (vl, vr), (run.rim_left, run.rim_right), (run.v, run.vy, run.yaw_rate)
                )
            )
    return runs


def _arrays(runs: list[DriveRun]) -> tuple[NDArray, NDArray, NDArray]:
    return (
        np.array([r.command for r in runs]),
        np.array([r.rims for r in runs]),
        np.array([r.twist for r in runs]),
    )


def _icrs(twists: NDArray, rims: NDArray) -> NDArray:
    """ICRs ``(n, 3)``: y of each side's wheels' and x of the chassis' (m, chassis frame).

    ``y_l`` and ``y_r`` are where the chassis moves forward at the left and right rim speeds,
    ``x`` where it does not move sideways.
    """
    omega = twists[:, 2]
    return np.stack(
        [(twists[:, 0] - rims[:, 0]) / omega, (twists[:, 0] - rims[:, 1]) / omega,
         -twists[:, 1] / omega], axis=1,
    )  # fmt: skip


def _icr_rows(model: mujoco.MjModel, runs: list[DriveRun]) -> tuple[list[Row], Table]:
    """The ICRs along arcs: stationary at low dynamics (Pentzer et al. 2014), as the rigid solve."""
    track = RobotSpec.from_model(model).track
    contacts = skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms)
    arc_runs = [r for r in runs if abs(r.twist[2]) > 1e-3 and abs(r.twist[0]) > 0.05]
    _, rims, twists = _arrays(arc_runs)
    # The twist of the centre of mass, the rigid solve's reference point.
    com = _com_offset(model)
    twists = twists + np.stack([-twists[:, 2] * com[1], twists[:, 2] * com[0], 0 * twists[:, 2]], 1)
    icr = _icrs(twists, rims)
    solved = [skid.steady_turn(contacts, left, right) for left, right in rims]
    rigid = _icrs(np.array([(t.u, t.v, t.omega) for t in solved]), rims)
    low = np.abs(twists[:, 0] * twists[:, 2]) <= LOW_ACCELERATION
    spreads = np.ptp(icr[low], axis=0)
    gaps = np.abs(icr - rigid).max(axis=0)
    worst = int(np.argmax(np.abs(icr - rigid)[:, 2]))
    rows = [
        Row(
            check="ICRs along arcs at low dynamics, stationary",
            anchor="Pentzer et al. 2014 (ICRs clustered at low dynamics)",
            band=f"each coordinate's spread within {100 * ICR_SPREAD:.0f} % of the track "
            f"({100 * ICR_SPREAD * track:.1f} cm) over the arcs of lateral acceleration up to "
            f"{LOW_ACCELERATION} m/s^2",
            value=f"spread y_l {100 * spreads[0]:.2f} cm, y_r {100 * spreads[1]:.2f} cm, "
            f"x {100 * spreads[2]:.2f} cm over {int(low.sum())} arcs",
            verdict=judged(float(spreads.max()) <= ICR_SPREAD * track),
        ),
        Row(
            check="wheels' ICRs (y_l, y_r) along every arc against the rigid four-contact solve",
            anchor="rigid Coulomb model (p3at_mj/skid.py)",
            band=f"within {100 * ICR_GAP:.0f} cm",
            value=f"largest gap {100 * gaps[:2].max():.2f} cm over {len(arc_runs)} arcs",
            verdict=judged(float(gaps[:2].max()) <= ICR_GAP),
        ),
        Row(
            check="chassis ICR (x: the side-slip) along every arc against the rigid solve",
            anchor="rigid Coulomb model (p3at_mj/skid.py)",
            band=f"within {100 * ICR_GAP:.0f} cm",
            value=f"largest gap {100 * gaps[2]:.2f} cm ({100 * icr[worst, 2]:.2f} against "
            f"{100 * rigid[worst, 2]:.2f} cm at lateral acceleration "
            f"{abs(twists[worst, 0] * twists[worst, 2]):.2f} m/s^2)",
            verdict=judged(float(gaps[2]) <= ICR_GAP),
            note=""
            if gaps[2] <= ICR_GAP
            else "MuJoCo's chassis slides out of a turn faster than the rigid Coulomb model's: "
            "its soft friction rises with the slip over a few cm/s instead of jumping to mu N "
            "(docs/calibration.md), and the centripetal force asks for little of mu N, so the "
            "side-slip it needs is set by that rise rather than by the wheels' slip directions. "
            "The wheels' ICRs, and with them chi and the yaw rate, are not affected (row above).",
        ),
    ]
    table = Table(
        title="instantaneous centres of rotation along arcs",
        header=("v_l, v_r commanded (m/s)", "v_x (m/s)", "yaw rate (rad/s)", "y_l (m)",
                "y_r (m)", "x (m)", "rigid solve y_l, y_r, x (m)", "low dynamics"),
        rows=[
            (
                f"{r.command[0]:+.3f}, {r.command[1]:+.3f}",
                f"{twists[k, 0]:.3f}",
                f"{twists[k, 2]:+.3f}",
                *(f"{c:+.4f}" for c in icr[k]),
                ", ".join(f"{c:+.4f}" for c in rigid[k]),
                "yes" if low[k] else "no",
            )
            for k, r in enumerate(arc_runs)
        ],
        text="In the chassis frame at the centre of mass; y_l and y_r are where the chassis "
        "moves forward at the left and right rim speeds (encoders), x where it does not move "
        "sideways; the rigid solve at the same measured rim speeds. Low dynamics: lateral "
        f"acceleration |v_x yaw rate| up to {LOW_ACCELERATION} m/s^2; beyond it the chassis "
        "slides out of the turn and x moves forward, in MuJoCo as in the rigid solve.",
    )  # fmt: skip
    return rows, table


def _side_speed_rows(model: mujoco.MjModel, runs: list[DriveRun]) -> list[Row]:
    """Effective against commanded rim speed on straights and on arcs (Mandow et al. 2007)."""
    track = RobotSpec.from_model(model).track
    commands, _, twists = _arrays(runs)
    straight = np.abs(commands[:, 0] - commands[:, 1]) < 1e-9
    factors = twists[straight, 0] / commands[straight, 0]
    arcs = ~straight & (np.abs(commands.sum(axis=1)) > 1e-9)
    edd = ExtendedDifferentialDrive(track)
    edd.fit(commands[arcs], twists[arcs])
    band = f"{MANDOW_FACTORS[0]:.3f}-{MANDOW_FACTORS[1]:.3f} (measured)"
    why = (
        "the simulated wheel rolls on its nominal 0.111 m radius by construction (the tyre's "
        "margin equals its static deflection, docs/calibration.md) and slips only as much as "
        "the rigid Coulomb model needs; the real robot's factors also hold its tyres' "
        "effective rolling radius and longitudinal slip, which the model leaves out."
    )

    def row(where: str, values: NDArray) -> Row:
        low, high = float(values.min()), float(values.max())
        inside = MANDOW_FACTORS[0] <= low and high <= MANDOW_FACTORS[1]
        edge = MANDOW_FACTORS[1] if low > MANDOW_FACTORS[1] else MANDOW_FACTORS[0]
        below, above = _pct(low / edge - 1), _pct(high / edge - 1)
        gap = (below if below == above else f"{below} to {above}") + " of the band's edge"
        return Row(
            check=f"side-speed factors on {where}",
            anchor="Mandow et al. 2007 (measured P3-AT)",
            band=band,
            value=_span([low, high], ".4f"),
            verdict=judged(inside, measured_robot=True),
            note="" if inside else f"{gap}: {why}",
        )

    return [row("straights (v_x / commanded)", factors), row("arcs (fitted a_l, a_r)", edd.alpha)]


def _kinematic_rows(model: mujoco.MjModel, runs: list[DriveRun]) -> tuple[Row, Table]:
    """Which of Baril et al.'s four models predicts held-out runs best (encoder rim speeds)."""
    track = RobotSpec.from_model(model).track
    _, rims, twists = _arrays(runs)
    fit, held = np.arange(len(runs)) % 2 == 0, np.arange(len(runs)) % 2 == 1
    results = []
    for kind in MODELS:
        km = kind(track)
        km.fit(rims[fit], twists[fit])
        results.append(
            (
                km,
                twist_error(track, km.predict(rims[fit]), twists[fit]),
                twist_error(track, km.predict(rims[held]), twists[held]),
                lateral_error(km.predict(rims[held]), twists[held]),
            )
        )
    best = min(results, key=lambda r: r[2])
    speed = float(np.mean(np.abs(rims[held]).max(axis=1)))
    inside = best[0].name != IdealDifferentialDrive.name and best[2] <= 0.05 * speed
    row = Row(
        check="kinematic model that best predicts held-out runs",
        anchor="Baril et al. 2020 (four models compared on logs)",
        band="a skid-aware model, held-out error within 5 % of the runs' mean outer rim speed "
        f"({100 * 0.05 * speed:.1f} cm/s)",
        value=f"{best[0].name}: {100 * best[2]:.2f} cm/s",
        verdict=judged(inside),
    )
    table = Table(
        title="kinematic models fitted on one half of the runs, tested on the other",
        header=(
            "model",
            "parameters",
            "fit error (cm/s)",
            "held-out error (cm/s)",
            "held-out v_y error (cm/s)",
        ),
        rows=[
            (km.name, km.describe(), f"{100 * e:.3f}", f"{100 * h:.3f}", f"{100 * y:.3f}")
            for km, e, h, y in results
        ],
        text=f"{int(fit.sum())} runs to fit, {int(held.sum())} held out (alternate runs of "
        "straights, spins and left and right arcs at 0.2-0.8 m/s); the models take the "
        "encoders' rim speeds; error: RMS of v_x and of the yaw rate times half the track "
        "(v_y, the side-slip, apart: only the full linear model predicts one, and no linear map "
        "follows it, as it grows with the speed times the yaw rate).",
    )
    return row, table


def arc_section(model: mujoco.MjModel, fast: bool) -> Section:
    """ICRs, side-speed factors and kinematic models over one set of constant-command runs."""
    runs = drive_runs(model, fast)
    icr_rows, icr_table = _icr_rows(model, runs)
    kin_row, kin_table = _kinematic_rows(model, runs)
    return Section([*icr_rows, *_side_speed_rows(model, runs), kin_row], [icr_table, kin_table])


# --- the wheel servos --------------------------------------------------------------------------


def servo_section(model: mujoco.MjModel, fast: bool) -> Section:
    """Rise time, overshoot and settling of a wheel-speed step from rest (0 to 0.5 m/s)."""
    spec = RobotSpec.from_model(model)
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
