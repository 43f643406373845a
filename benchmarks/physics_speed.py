"""Physics throughput of the robot in a medium world: this tree's model against an older one's.

Usage: .venv/bin/python benchmarks/physics_speed.py [--seconds 1] [--rounds 5] [--base REV]

Every variant is the robot of ``git show BASE:assets/p3at.xml`` (by default main before the
skid-steer recalibration) with one change of this tree's applied on its own, then all of them
together (this tree's ``assets/p3at.xml``), each attached to the same medium world by
``p3at_mj.scene.build_model`` and driven by the same random wheel commands, one per 0.1 s.
Measured in one run, interleaved rounds, the best of each (the machine is shared, so the fastest
round is the least disturbed): CPU seconds per simulated second, shown as control steps/s (0.1 s
of simulated time each) and as a ratio to BASE.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
from performance import add_record_flag, recorded

import p3at_mj
from p3at_mj.robot import (
    HOME_KEY,
    IMU_ACCELEROMETER,
    IMU_GYRO,
    RAY_SENSORS,
    WHEEL_GEOMS,
    DifferentialDrive,
    RobotParams,
    load_scene_model,
    refresh_rays,
)
from p3at_mj.scene import build_model
from p3at_mj.worlds import generate

CONTROL_PERIOD = 0.1

BEFORE = "373be02"
"""The last revision of main before the skid-steer recalibration (ellipsoid wheels, 5 ms)."""


def _wheels(spec: mujoco.MjSpec) -> list[mujoco.MjsGeom]:
    return [spec.geom(name) for name in WHEEL_GEOMS]


def _margin(spec: mujoco.MjSpec) -> None:
    head = mujoco.MjSpec.from_file(str(p3at_mj.ROBOT_XML))
    for geom in _wheels(spec):
        geom.margin = head.geom(WHEEL_GEOMS[0]).margin
    spec.key(HOME_KEY).qpos = head.key(HOME_KEY).qpos


def _sphere(spec: mujoco.MjSpec) -> None:
    for geom in _wheels(spec):
        geom.type = mujoco.mjtGeom.mjGEOM_SPHERE
        geom.size = [geom.size[0], 0.0, 0.0]


def _filter(spec: mujoco.MjSpec) -> None:
    for geom in _wheels(spec):
        geom.contype, geom.conaffinity = 2, 0  # build_model gives the floor conaffinity bit 2


def _timestep(spec: mujoco.MjSpec) -> None:
    spec.option.timestep = mujoco.MjSpec.from_file(str(p3at_mj.ROBOT_XML)).option.timestep


def _imu_interval(spec: mujoco.MjSpec) -> None:
    head = mujoco.MjSpec.from_file(str(p3at_mj.ROBOT_XML))
    for name in (IMU_ACCELEROMETER, IMU_GYRO):
        spec.sensor(name).nsample = head.sensor(name).nsample
        spec.sensor(name).interval = head.sensor(name).interval


def _no_midphase(spec: mujoco.MjSpec) -> None:
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_MIDPHASE


def _no_rays(spec: mujoco.MjSpec) -> None:
    for sensor in list(spec.sensors):
        if sensor.name in RAY_SENSORS:
            spec.delete(sensor)


CHANGES: dict[str, Callable[[mujoco.MjSpec], None] | None] = {
    "base (today's model)": None,
    "+ tyre margin (rolling radius)": _margin,
    "+ sphere wheels": _sphere,
    "+ wheels meet the floor only": _filter,
    "+ timestep of this tree": _timestep,
    "+ IMU once per control period": _imu_interval,
    "+ no mid-phase culling": _no_midphase,
}


def robot_files(base: str, folder: Path) -> dict[str, Path]:
    """The robot MJCF of each variant, written into ``folder``."""
    text = subprocess.run(
        ["git", "show", f"{base}:assets/p3at.xml"],
        cwd=p3at_mj.ROOT_DIR,
        check=True,
        capture_output=True,
        text=True,
    ).stdout
    files = {}
    for name, change in CHANGES.items():
        spec = mujoco.MjSpec.from_string(text)
        if change is not None:
            change(spec)
        path = folder / f"variant_{len(files)}.xml"
        path.write_text(spec.to_xml())
        files[name] = path
    files["this tree (all changes)"] = p3at_mj.ROBOT_XML
    no_rays = mujoco.MjSpec.from_file(str(p3at_mj.ROBOT_XML))
    _no_rays(no_rays)
    files["this tree, no rangefinders"] = folder / "no_rays.xml"
    files["this tree, no rangefinders"].write_text(no_rays.to_xml())
    return files


def control_rate(model: mujoco.MjModel, commands: np.ndarray, seconds: float) -> float:
    """Control periods (0.1 s of simulated time) per CPU second under the given commands."""
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    substeps = round(CONTROL_PERIOD / model.opt.timestep)
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, RAY_SENSORS[0]) >= 0:
        # The rays as the env sets them; every other sensor as its MJCF says (as on main).
        for name in RAY_SENSORS:
            model.sensor_interval[model.sensor(name).id] = (
                CONTROL_PERIOD,
                -1.5 * model.opt.timestep,
            )
        refresh_rays(model, data)
    periods = 0
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        data.ctrl[:] = commands[periods % len(commands)]
        mujoco.mj_step(model, data, nstep=substeps)
        periods += 1
        if periods % 200 == 0:  # back home before the robot leaves the world
            mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    return periods / (time.process_time() - t0)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0, help="CPU time per measurement")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds; best is kept")
    parser.add_argument(
        "--base", default=BEFORE, help="git revision of the model to compare against"
    )
    parser.add_argument("--seed", type=int, default=1, help="seed of the medium world")
    add_record_flag(parser)
    args = parser.parse_args()
    world = generate("medium", args.seed)
    rng = np.random.default_rng(0)
    drive = DifferentialDrive(RobotParams.from_model(load_scene_model()), chi=1.5)
    commands = np.array(
        [drive.wheel_speeds(rng.uniform(0.0, 0.8), rng.uniform(-1.5, 1.5)) for _ in range(200)]
    )
    with tempfile.TemporaryDirectory() as tmp:
        models = {
            name: build_model(world, path)
            for name, path in robot_files(args.base, Path(tmp)).items()
        }
    best = dict.fromkeys(models, 0.0)
    for _ in range(args.rounds):
        for name, model in models.items():
            best[name] = max(best[name], control_rate(model, commands, args.seconds))
    base = best["base (today's model)"]
    print(
        f"medium world seed {args.seed} ({world.id}, {len(world.obstacles)} obstacles), base "
        f"{args.base}, one thread, CPU time, best of {args.rounds} x {args.seconds} s"
    )
    print(f"{'variant':<34}{'dt (ms)':>8}{'steps/s':>10}{'control steps/s':>17}{'x base':>8}")
    for name, model in models.items():
        rate = best[name]
        steps = rate * round(CONTROL_PERIOD / model.opt.timestep)
        print(
            f"{name:<34}{1e3 * model.opt.timestep:>8.1f}{steps:>10.0f}{rate:>17.0f}"
            f"{rate / base:>8.2f}"
        )
    return 0


if __name__ == "__main__":
    with recorded(__file__):
        status = main()
    sys.exit(status)
