"""Calibrate the skid-steer drive of assets/scene.xml: chi, speed tracking, wheel contact.

Usage: .venv/bin/python benchmarks/calibrate_drive.py [--plot docs/calibration.png] [--quick]

chi (effective track-width factor) = ((v_r - v_l) / track) / measured yaw rate, with v_r, v_l the
measured rim speeds (wheel encoders: joint velocity * radius, mean of each side), as in Wang et
al. 2015. "chi_cmd" uses the commanded rim speeds instead (what the controller sees).
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass

import matplotlib
import mujoco
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import p3at_mj
from p3at_mj.robot import DifferentialDrive, RobotIds, RobotSpec, load_scene_model


@dataclass
class Run:
    """Steady-state averages of one constant command."""

    v: float  # forward speed (m/s), body frame
    vy: float  # lateral speed (m/s), body frame
    yaw_rate: float  # rad/s
    rim_left: float  # measured rim speed (m/s)
    rim_right: float
    contact_frac: float  # fraction of steps with all four wheels touching the floor
    min_wheel_contacts: int
    heading_change: float  # total yaw over the measured window (rad)
    warnings: int
    yaw_chatter: float  # std of the per-step yaw rate in the window (rad/s): 0 when smooth
    t: np.ndarray
    yaw_series: np.ndarray


def wheel_floor_contacts(model: mujoco.MjModel, data: mujoco.MjData, ids: RobotIds) -> int:
    wheels = set(ids.wheel_geoms)
    touching = set()
    for i in range(data.ncon):
        c = data.contact[i]
        if c.dist > 1e-3:
            continue
        for g in (c.geom1, c.geom2):
            if g in wheels:
                touching.add(g)
    return len(touching)


def simulate(
    model: mujoco.MjModel,
    ctrl: np.ndarray,
    duration: float = 4.0,
    settle: float = 1.5,
) -> Run:
    """Drive with constant wheel speeds; average over [settle, duration]."""
    ids = RobotIds.from_model(model)
    spec = RobotSpec.from_model(model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, ids.home_key)
    mujoco.mj_forward(model, data)
    data.ctrl[list(ids.actuators)] = ctrl
    n = round(duration / model.opt.timestep)
    n0 = round(settle / model.opt.timestep)
    rec = np.zeros((n, 6))
    contacts = np.zeros(n, dtype=int)
    yaw = np.zeros(n)
    yaw_rates = np.zeros(n)
    dof = ids.root_dof
    for k in range(n):
        mujoco.mj_step(model, data)
        q = data.qpos[ids.root_qpos + 3 : ids.root_qpos + 7]
        heading = math.atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] ** 2 + q[3] ** 2))
        c, s = math.cos(heading), math.sin(heading)
        vx, vy = data.qvel[dof], data.qvel[dof + 1]
        wv = data.qvel[list(ids.wheel_dofs)]
        rec[k] = (
            c * vx + s * vy,
            -s * vx + c * vy,
            data.qvel[dof + 5],
            0.5 * (wv[0] + wv[2]) * spec.wheel_radius,
            0.5 * (wv[1] + wv[3]) * spec.wheel_radius,
            0.0,
        )
        yaw[k] = heading
        yaw_rates[k] = data.qvel[dof + 5]
        contacts[k] = wheel_floor_contacts(model, data, ids)
    window = slice(n0, n)
    unwrapped = np.unwrap(yaw)
    mean = rec[window].mean(axis=0)
    return Run(
        v=mean[0],
        vy=mean[1],
        yaw_rate=mean[2],
        rim_left=mean[3],
        rim_right=mean[4],
        contact_frac=float(np.mean(contacts[window] == 4)),
        min_wheel_contacts=int(contacts[window].min()),
        heading_change=float(unwrapped[-1] - unwrapped[n0]),
        warnings=int(sum(w.number for w in data.warning)),
        yaw_chatter=float(np.std(yaw_rates[window])),
        t=np.arange(1, n + 1) * model.opt.timestep,
        yaw_series=unwrapped,
    )


def random_drive(model: mujoco.MjModel, seconds: float, seed: int = 0) -> tuple[int, bool, float]:
    """Random (v, omega) every 0.1 s; returns (warnings, any NaN, all-four-wheels fraction)."""
    rng = np.random.default_rng(seed)
    ids = RobotIds.from_model(model)
    drive = DifferentialDrive(RobotSpec.from_model(model))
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


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", default=str(p3at_mj.ROOT_DIR / "docs" / "calibration.png"))
    parser.add_argument("--no-plot", action="store_true")
    parser.add_argument("--quick", action="store_true", help="fewer cases, shorter runs")
    args = parser.parse_args()

    model = load_scene_model()
    spec = RobotSpec.from_model(model)
    r, track = spec.wheel_radius, spec.track
    t0 = time.perf_counter()
    print(
        f"model: timestep {model.opt.timestep} s, integrator "
        f"{mujoco.mjtIntegrator(model.opt.integrator).name}, cone "
        f"{mujoco.mjtCone(model.opt.cone).name}; theory chi = 1 + (L/B)^2 = "
        f"{1 + (spec.wheelbase / track) ** 2:.3f}"
    )

    # 1) Raw wheel commands (no compensation): spin in place and arcs.
    print("\n[raw wheel commands]  chi = ((v_r - v_l)/track) / yaw_rate")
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
    if args.quick:
        cases = cases[1:2] + cases[4:6]
    chis = []
    turn_contacts = []
    spin_series = None
    for name, vl, vr in cases:
        ctrl = np.array([vl, vr, vl, vr]) / r
        run = simulate(model, ctrl, duration=3.0 if args.quick else 4.0)
        kin_meas = (run.rim_right - run.rim_left) / track
        kin_cmd = (vr - vl) / track
        chi = kin_meas / run.yaw_rate
        chi_cmd = kin_cmd / run.yaw_rate
        r_cmd = 0.5 * (vl + vr) / kin_cmd
        r_act = run.v / run.yaw_rate
        chis.append((name, chi, r_cmd))
        turn_contacts.append(run.contact_frac)
        if spin_series is None:
            spin_series = run
        print(
            f"{name:<22}{vl:>6.2f}{vr:>6.2f}{run.v:>7.3f}{run.yaw_rate:>7.3f}{chi:>7.3f}"
            f"{chi_cmd:>8.3f}{r_cmd:>7.2f}{r_act:>7.2f}{run.contact_frac:>8.3f}"
            f"{run.min_wheel_contacts:>5d}{run.yaw_chatter:>8.1e}"
        )
    print(
        f"chi range {min(c[1] for c in chis):.3f} .. {max(c[1] for c in chis):.3f}; "
        f"all-four-wheels contact while turning >= {min(turn_contacts):.3f} of steps"
    )

    # 2) Straight driving.
    print("\n[straight]")
    print(f"{'v_cmd':>6}{'v':>8}{'err %':>8}{'yaw rate':>10}{'heading':>9}{'v_lat':>8}")
    for v in (0.3, 0.7) if args.quick else (0.2, 0.5, 0.7, 0.8, 1.0):
        run = simulate(model, np.full(4, v / r), duration=4.0)
        print(
            f"{v:>6.2f}{run.v:>8.4f}{100 * (run.v / v - 1):>8.2f}{run.yaw_rate:>10.2e}"
            f"{run.heading_change:>9.1e}{run.vy:>8.1e}"
        )

    # 3) With the controller's chi compensation.
    drive = DifferentialDrive(spec)
    print(f"\n[DifferentialDrive, chi = {drive.chi}]")
    print(f"{'v_cmd':>6}{'w_cmd':>7}{'v':>8}{'w':>8}{'w err %':>8}")
    tracked = []
    commands = [(0.0, 1.0), (0.0, 2.0), (0.3, 0.6), (0.5, 1.0), (0.5, 0.3), (0.8, 0.5), (0.2, -1.5)]
    if args.quick:
        commands = commands[1:4]
    for v_cmd, w_cmd in commands:
        run = simulate(model, drive.wheel_speeds(v_cmd, w_cmd), duration=3.5)
        tracked.append((w_cmd, run.yaw_rate))
        print(
            f"{v_cmd:>6.2f}{w_cmd:>7.2f}{run.v:>8.3f}{run.yaw_rate:>8.3f}"
            f"{100 * (run.yaw_rate / w_cmd - 1):>8.2f}"
        )

    # 4) Random driving.
    seconds = 20.0 if args.quick else 60.0
    warnings, nan, four = random_drive(model, seconds)
    print(
        f"\n[random driving {seconds:.0f} s, v in [-0.3, 1], omega in [-3, 3]] MuJoCo warnings: "
        f"{warnings}, NaN: {nan}, all four wheels on the floor: {four:.4f} of steps"
    )
    print(f"(calibration took {time.perf_counter() - t0:.1f} s)")

    if not args.no_plot:
        fig, axes = plt.subplots(1, 3, figsize=(14, 4))
        ax = axes[0]
        ax.axhspan(1.41, 1.47, color="tab:green", alpha=0.3, label="P3-AT measured (Wang 2015)")
        ax.axhline(1.49, color="tab:orange", ls="--", label="ARIA DiffConvFactor")
        xs = [0.0 if c[0].startswith("spin") else c[2] for c in chis]
        ax.plot(xs, [c[1] for c in chis], "o", label="simulated")
        ax.set_xlabel("commanded turn radius (m), 0 = spin")
        ax.set_ylabel("chi")
        ax.set_ylim(1.0, 2.0)
        ax.legend(fontsize=8)
        ax.set_title("effective track-width factor")
        ax = axes[1]
        w_cmd, w_act = zip(*tracked, strict=True)
        lim = max(abs(np.array(w_cmd))) * 1.1
        ax.plot([-lim, lim], [-lim, lim], "k:", lw=1)
        ax.plot(w_cmd, w_act, "o")
        ax.set_xlabel("commanded yaw rate (rad/s)")
        ax.set_ylabel("achieved yaw rate (rad/s)")
        ax.set_title("DifferentialDrive with chi compensation")
        ax = axes[2]
        ax.plot(spin_series.t, spin_series.yaw_series)
        ax.set_xlabel("t (s)")
        ax.set_ylabel("heading (rad)")
        ax.set_title(f"{chis[0][0]}: heading")
        fig.tight_layout()
        fig.savefig(args.plot, dpi=110)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
