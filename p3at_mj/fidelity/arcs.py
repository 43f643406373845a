"""The fidelity card's checks along arcs: ICRs, side-speed factors and kinematic models.

One set of constant-command runs (:func:`drive_runs`: straights, spins and left and right arcs
at 0.2-0.8 m/s) gives the instantaneous centres of rotation (ICR) and their stationarity
(Pentzer et al. 2014), the side-speed factors, effective against commanded rim speed (Mandow et
al. 2007), and which of the four kinematic models Baril et al. 2020 compare predicts held-out
runs best (:mod:`p3at_mj.fidelity.kinematics`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj import skid
from p3at_mj.fidelity.card import Row, Section, Table, judged, percent, span
from p3at_mj.fidelity.drive import SETTLE, com_offset, simulate
from p3at_mj.fidelity.kinematics import (
    MODELS,
    ExtendedDifferentialDrive,
    IdealDifferentialDrive,
    lateral_error,
    twist_error,
)
from p3at_mj.robot import RobotIds, RobotParams

MANDOW_FACTORS = (0.905, 0.946)
"""Side-speed factors of the real P3-AT (Mandow et al. 2007)."""

ICR_SPREAD = 0.05
"""Largest spread of an ICR coordinate over the low-dynamics arcs, as a fraction of the track."""

LOW_ACCELERATION = 0.25
"""Largest lateral acceleration (m/s^2) of an arc at "low dynamics"."""

ICR_GAP = 0.01
"""Largest distance (m) of an ICR coordinate from the rigid solve's."""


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
    robot = RobotParams.from_model(model)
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
            if max(abs(vl), abs(vr)) > robot.max_rim_speed:
                continue
            ctrl = np.array([vl, vr, vl, vr]) / robot.wheel_radius
            run = simulate(model, ctrl, duration=3.0 if fast else 4.0, settle=SETTLE)
            runs.append(
                DriveRun(
                    speed, (vl, vr), (run.rim_left, run.rim_right), (run.v, run.vy, run.yaw_rate)
                )
            )
    return runs


def _arrays(
    runs: list[DriveRun],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    return (
        np.array([r.command for r in runs]),
        np.array([r.rims for r in runs]),
        np.array([r.twist for r in runs]),
    )


def _icrs(twists: NDArray[np.float64], rims: NDArray[np.float64]) -> NDArray[np.float64]:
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
    track = RobotParams.from_model(model).track
    contacts = skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms)
    arc_runs = [r for r in runs if abs(r.twist[2]) > 1e-3 and abs(r.twist[0]) > 0.05]
    _, rims, twists = _arrays(arc_runs)
    # The twist of the centre of mass, the rigid solve's reference point.
    com = com_offset(model)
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
    track = RobotParams.from_model(model).track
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

    def row(where: str, values: NDArray[np.float64]) -> Row:
        low, high = float(values.min()), float(values.max())
        inside = MANDOW_FACTORS[0] <= low and high <= MANDOW_FACTORS[1]
        edge = MANDOW_FACTORS[1] if low > MANDOW_FACTORS[1] else MANDOW_FACTORS[0]
        below, above = percent(low / edge - 1), percent(high / edge - 1)
        gap = (below if below == above else f"{below} to {above}") + " of the band's edge"
        return Row(
            check=f"side-speed factors on {where}",
            anchor="Mandow et al. 2007 (measured P3-AT)",
            band=band,
            value=span([low, high], ".4f"),
            verdict=judged(inside, measured_robot=True),
            note="" if inside else f"{gap}: {why}",
        )

    return [row("straights (v_x / commanded)", factors), row("arcs (fitted a_l, a_r)", edd.alpha)]


def _kinematic_rows(model: mujoco.MjModel, runs: list[DriveRun]) -> tuple[Row, Table]:
    """Which of Baril et al.'s four models predicts held-out runs best (encoder rim speeds)."""
    track = RobotParams.from_model(model).track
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
