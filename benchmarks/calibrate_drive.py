"""Calibrate the skid-steer drive of assets/scene.xml against theory: chi, yaw tracking, contact.

Usage: .venv/bin/python benchmarks/calibrate_drive.py [--plot docs/calibration.png] [--quick]

chi (effective track-width factor) = ((v_r - v_l) / track) / measured yaw rate, with v_r, v_l the
measured rim speeds (wheel encoders: joint velocity * radius, mean of each side), as in Wang et
al. 2015. "chi_cmd" uses the commanded rim speeds instead (what the controller sees). The theory
is the rigid four-contact Coulomb model of p3at_mj/skid.py, fed with the compiled robot's contact
points, mass, centre-of-mass height and friction and with the measured rim speeds; lambda is the
turn radius of the centre of mass over half the track.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time

import matplotlib
import mujoco
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import p3at_mj
from p3at_mj import skid
from p3at_mj.env import PAPER_STEERING_DEG
from p3at_mj.fidelity.drive import (
    chi_case,
    rims_for,
    simulate,
    wang_chi,
    wheel_floor_contacts,
)
from p3at_mj.robot import (
    DifferentialDrive,
    RobotIds,
    RobotParams,
    load_scene_model,
    steering_to_omega,
)


def random_drive(model: mujoco.MjModel, seconds: float, seed: int = 0) -> tuple[int, bool, float]:
    """Random (v, omega) every 0.1 s; returns (warnings, any NaN, all-four-wheels fraction)."""
    rng = np.random.default_rng(seed)
    ids = RobotIds.from_model(model)
    drive = DifferentialDrive(RobotParams.from_model(model))
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    substeps = round(0.1 / model.opt.timestep)
    bad = False
    four = steps = 0
    for _ in range(round(seconds / 0.1)):
        data.ctrl[list(ids.actuators)] = drive.wheel_speeds(
            rng.uniform(-0.3, 1.0), rng.uniform(-3, 3)
        )
        for _ in range(substeps):
            mujoco.mj_step(model, data)
            four += wheel_floor_contacts(model, data, ids) == 4
            steps += 1
        bad |= not np.all(np.isfinite(data.qpos))
    return int(sum(w.number for w in data.warning)), bad, four / steps


def theory_sweep(model: mujoco.MjModel, speeds: tuple, lams: tuple, duration: float) -> list:
    """chi of the MuJoCo robot and of the rigid Coulomb model at the same measured rim speeds."""
    contacts = skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms)
    rows = []
    print(
        f"{'speed':>6}{'lambda':>8}{'v_l':>7}{'v_r':>7}{'chi':>8}{'theory':>8}{'err %':>7}"
        f"{'equal N':>8}{'qs':>7}{'chi_cmd':>8}{'4-wheel':>8}"
    )
    for speed in speeds:
        for lam in lams:
            case = chi_case(model, contacts, speed, lam, duration)
            if case is None:
                continue
            row = (speed, case.lam, case.chi, case.theory, 100 * case.error)
            rows.append(row)
            vl, vr = case.command
            print(
                f"{speed:>6.2f}{case.lam:>8.2f}{vl:>7.3f}{vr:>7.3f}{case.chi:>8.4f}"
                f"{case.theory:>8.4f}{row[4]:>+7.2f}{case.equal_loads:>8.4f}"
                f"{case.quasi_static:>7.3f}{case.chi_cmd:>8.4f}{case.run.contact_frac:>8.3f}"
            )
    worst = max(rows, key=lambda x: abs(x[4]))
    print(
        f"largest |chi / theory - 1|: {abs(worst[4]):.2f} % "
        f"(speed {worst[0]}, lambda {worst[1]:.2f})"
    )
    return rows


COMPLIANCE = (0.001, 0.03)
"""Longitudinal and lateral slip scales (m/s) of the laterally soft tyre hypothesis."""


def compliance_curve(model: mujoco.MjModel, speed: float, lams: np.ndarray) -> np.ndarray:
    """chi of the quasi-static model with a laterally soft tyre (skid.Contacts option), by lambda.

    Rim speeds of mean magnitude ``speed`` are chosen by the kinematic ratio ``lam / 1.466``;
    the returned array holds ``(lambda, chi)`` rows of the model's own turn.
    """
    contacts = dataclasses.replace(
        skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms),
        slip_scale=COMPLIANCE[0],
        lateral_slip_scale=COMPLIANCE[1],
    )
    chi0 = 1 + (contacts.wheelbase / contacts.track) ** 2
    rows = []
    for lam in lams:
        vl, vr = rims_for(speed, max(lam, 1e-4) / chi0) or (0.0, 0.0)
        turn = skid.steady_turn(contacts, vl, vr, inertia=False)
        rows.append(
            (
                skid.turn_ratio(contacts, turn.u, turn.v, turn.omega),
                skid.chi_of(contacts, vl, vr, turn.omega),
            )
        )
    return np.array(rows)


def action_tracking(model: mujoco.MjModel, speeds: tuple, duration: float) -> list:
    """Steady yaw rate of each env action against the yaw rate the drive commands for it."""
    robot = RobotParams.from_model(model)
    drive = DifferentialDrive(robot)
    rows = []
    print(f"{'speed':>6}{'steer':>7}{'v':>8}{'w_cmd':>8}{'w':>8}{'w err %':>9}{'v err %':>9}")
    for speed in speeds:
        for deg in PAPER_STEERING_DEG:
            omega = steering_to_omega(speed, math.radians(deg), robot.wheelbase)
            ctrl = drive.wheel_speeds(speed, omega)
            v_cmd, w_cmd = drive.twist(ctrl)
            run = simulate(model, ctrl, duration=duration)
            w_err = 100 * (run.yaw_rate / w_cmd - 1) if w_cmd else 0.0
            rows.append((speed, deg, w_cmd, run.yaw_rate, w_err))
            print(
                f"{speed:>6.2f}{deg:>7.0f}{run.v:>8.3f}{w_cmd:>8.3f}{run.yaw_rate:>8.3f}"
                f"{w_err:>9.2f}{100 * (run.v / v_cmd - 1):>9.2f}"
            )
    print(f"largest |yaw rate error| over the actions: {max(abs(r[4]) for r in rows):.2f} %")
    return rows


def raw_cases(model: mujoco.MjModel, quick: bool) -> list:
    """Spins and arcs at fixed wheel speeds: chi, chi_cmd, contact, chatter."""
    r, track = RobotParams.from_model(model).wheel_radius, RobotParams.from_model(model).track
    header = (
        f"{'case':<22}{'v_l':>6}{'v_r':>6}{'v':>7}{'yaw':>7}{'chi':>7}{'chi_cmd':>8}"
        f"{'R_cmd':>7}{'R':>7}{'4-wheel':>8}{'minc':>5}{'chatter':>8}"
    )
    print(header)
    cases = [("spin 0.2 m/s", -0.2, 0.2), ("spin 0.4 m/s", -0.4, 0.4), ("spin 0.8 m/s", -0.8, 0.8)]
    for radius in (0.25, 0.5, 1.0, 2.0):
        v = 0.5
        half = v * track / (2 * radius)
        cases.append((f"arc R_kin={radius} m", v - half, v + half))
    cases.append(("arc one side stopped", 0.0, 0.6))
    if quick:
        cases = cases[1:2] + cases[4:6]
    chis = []
    turn_contacts = []
    for name, vl, vr in cases:
        ctrl = np.array([vl, vr, vl, vr]) / r
        run = simulate(model, ctrl, duration=3.0 if quick else 4.0)
        kin_meas = (run.rim_right - run.rim_left) / track
        kin_cmd = (vr - vl) / track
        chi = kin_meas / run.yaw_rate
        chi_cmd = kin_cmd / run.yaw_rate
        r_cmd = 0.5 * (vl + vr) / kin_cmd
        r_act = run.v / run.yaw_rate
        chis.append((name, chi, r_cmd))
        turn_contacts.append(run.contact_frac)
        print(
            f"{name:<22}{vl:>6.2f}{vr:>6.2f}{run.v:>7.3f}{run.yaw_rate:>7.3f}{chi:>7.3f}"
            f"{chi_cmd:>8.3f}{r_cmd:>7.2f}{r_act:>7.2f}{run.contact_frac:>8.3f}"
            f"{run.min_wheel_contacts:>5d}{run.yaw_chatter:>8.1e}"
        )
    print(
        f"chi range {min(c[1] for c in chis):.3f} .. {max(c[1] for c in chis):.3f}; "
        f"all-four-wheels contact while turning >= {min(turn_contacts):.3f} of steps"
    )

    return chis


def straight(model: mujoco.MjModel, quick: bool) -> None:
    """Straight driving: speed error and drift."""
    r = RobotParams.from_model(model).wheel_radius
    print(f"{'v_cmd':>6}{'v':>8}{'err %':>8}{'yaw rate':>10}{'heading':>9}{'v_lat':>8}")
    for v in (0.3, 0.7) if quick else (0.2, 0.5, 0.7, 0.8, 1.0):
        run = simulate(model, np.full(4, v / r), duration=4.0)
        print(
            f"{v:>6.2f}{run.v:>8.4f}{100 * (run.v / v - 1):>8.2f}{run.yaw_rate:>10.2e}"
            f"{run.heading_change:>9.1e}{run.vy:>8.1e}"
        )


def tracking(model: mujoco.MjModel, quick: bool) -> list:
    """The default drive's (feed-forward) yaw rate against a list of (v, omega) commands."""
    drive = DifferentialDrive(RobotParams.from_model(model))
    print(f"{'v_cmd':>6}{'w_cmd':>7}{'v':>8}{'w':>8}{'w err %':>8}")
    tracked = []
    commands = [(0.0, 1.0), (0.0, 2.0), (0.3, 0.6), (0.5, 1.0), (0.5, 0.3), (0.8, 0.5), (0.2, -1.5)]
    for v_cmd, w_cmd in commands[1:4] if quick else commands:
        run = simulate(model, drive.wheel_speeds(v_cmd, w_cmd), duration=3.5)
        tracked.append((w_cmd, run.yaw_rate))
        print(
            f"{v_cmd:>6.2f}{w_cmd:>7.2f}{run.v:>8.3f}{run.yaw_rate:>8.3f}"
            f"{100 * (run.yaw_rate / w_cmd - 1):>8.2f}"
        )
    return tracked


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", default=str(p3at_mj.ROOT_DIR / "docs" / "calibration.png"))
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--quick", action="store_true", help="fewer cases, shorter runs")
    args = parser.parse_args()

    model = load_scene_model()
    robot = RobotParams.from_model(model)
    t0 = time.perf_counter()
    print(
        f"model: timestep {model.opt.timestep} s, integrator "
        f"{mujoco.mjtIntegrator(model.opt.integrator).name}, cone "
        f"{mujoco.mjtCone(model.opt.cone).name}; theory chi = 1 + (L/B)^2 = "
        f"{1 + (robot.wheelbase / robot.track) ** 2:.3f}"
    )
    print("\n[against the rigid four-contact Coulomb model, wheels driven directly]")
    print("theory: with the chassis' inertia and load transfer; 'equal N': without the load")
    print("transfer; 'qs': quasi-static (no inertia)")
    speeds = (0.5,) if args.quick else (0.3, 0.5, 0.8)
    lams = (0.0, 1.5, 7.0) if args.quick else (0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0)
    sweep = theory_sweep(model, speeds, lams, 3.0 if args.quick else 4.0)
    print(
        f"\n[hypothesis: laterally soft tyre, slip scales {COMPLIANCE} m/s, quasi-static, "
        "0.5 m/s; not the simulator]"
    )
    for lam, chi in compliance_curve(model, 0.5, np.array([0.0, 1.0, 2.0, 4.0, 7.0])):
        print(f"lambda {lam:5.2f}  chi {chi:.4f}  Wang et al. {float(wang_chi(np.array(lam))):.4f}")
    print("\n[raw wheel commands]  chi = ((v_r - v_l)/track) / yaw_rate")
    raw_cases(model, args.quick)
    print("\n[straight]")
    straight(model, args.quick)
    print("\n[DifferentialDrive, the skid-steer model's feed-forward]")
    tracked = tracking(model, args.quick)
    print("\n[the env's five actions: steady yaw rate against the commanded one]")
    actions = action_tracking(model, speeds, 3.0 if args.quick else 4.0)

    seconds = 20.0 if args.quick else 60.0
    warnings, nan, four = random_drive(model, seconds)
    print(
        f"\n[random driving {seconds:.0f} s, v in [-0.3, 1], omega in [-3, 3]] MuJoCo warnings: "
        f"{warnings}, NaN: {nan}, all four wheels on the floor: {four:.4f} of steps"
    )
    print(f"(calibration took {time.perf_counter() - t0:.1f} s)")
    if not args.no_plot:
        plot(args.plot, model, sweep, tracked, actions)
    return 0


def plot(path: str, model: mujoco.MjModel, sweep: list, tracked: list, actions: list) -> None:
    """chi against lambda (ours, the theory, Wang et al.), yaw tracking of commands and actions."""
    contacts = skid.robot_contacts(model, RobotIds.from_model(model).wheel_geoms)
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    ax = axes[0]
    lam = np.linspace(0.0, 7.5, 151)
    ax.plot(lam, wang_chi(lam), "k-", lw=2, label="P3-AT measured (Wang et al. 2015 fit)")
    ax.axhline(
        1 + (contacts.wheelbase / contacts.track) ** 2, color="0.5", ls=":", label="quasi-static"
    )
    soft = compliance_curve(model, 0.5, np.linspace(0.0, 7.5, 16))
    ax.plot(
        soft[:, 0],
        soft[:, 1],
        "--",
        color="tab:green",
        lw=1,
        label="hypothesis: laterally soft tyre (model only), 0.5 m/s",
    )
    colors = {0.3: "tab:blue", 0.5: "tab:orange", 0.8: "tab:red"}
    for speed in sorted({row[0] for row in sweep}):
        rows = sorted((row for row in sweep if row[0] == speed), key=lambda x: x[1])
        xs = [row[1] for row in rows]
        # No line across lambdas the wheel speed limit left out.
        line_x, line_y = [], []
        for k, row in enumerate(rows):
            if k and row[1] - rows[k - 1][1] > 1.5:
                line_x.append(np.nan)
                line_y.append(np.nan)
            line_x.append(row[1])
            line_y.append(row[3])
        ax.plot(line_x, line_y, "-", color=colors.get(speed), lw=1)
        ax.plot(
            xs,
            [row[2] for row in rows],
            "o",
            color=colors.get(speed),
            ms=4,
            label=f"MuJoCo (dots) / rigid Coulomb (line), {speed} m/s",
        )
    ax.set_xlabel("lambda = turn radius / half track")
    ax.set_ylabel("chi (wheel encoders)")
    ax.set_xlim(-0.2, 8)
    ax.set_ylim(1.35, 1.52)
    ax.legend(fontsize=6.5, loc="lower left")
    ax.set_title("effective track-width factor")
    ax = axes[1]
    w_cmd, w_act = zip(*tracked, strict=True)
    lim = max(abs(np.array(w_cmd))) * 1.1
    ax.plot([-lim, lim], [-lim, lim], "k:", lw=1)
    ax.plot(w_cmd, w_act, "o")
    ax.set_xlabel("commanded yaw rate (rad/s)")
    ax.set_ylabel("achieved yaw rate (rad/s)")
    ax.set_title("DifferentialDrive (model feed-forward)")
    ax = axes[2]
    for speed in sorted({row[0] for row in actions}):
        rows = [row for row in actions if row[0] == speed and row[2]]
        ax.plot(
            [row[1] for row in rows],
            [row[4] for row in rows],
            "o",
            color=colors.get(speed),
            label=f"{speed} m/s",
        )
    ax.axhspan(-2, 2, color="tab:green", alpha=0.15, label="+-2 %")
    ax.set_xlabel("action's steering angle (deg)")
    ax.set_ylabel("yaw rate error (%)")
    ax.set_title("the env's actions: achieved vs commanded yaw rate")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    print(f"wrote {path}")


if __name__ == "__main__":
    sys.exit(main())
