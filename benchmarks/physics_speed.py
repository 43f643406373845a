"""Raw physics throughput of assets/scene.xml with and without the nine rangefinders.

Usage: .venv/bin/python benchmarks/physics_speed.py [--seconds 2] [--obstacles 40]

Variants: rays removed from the model, rays cast every physics step (interval 0), and rays cast
once per 0.1 s control period (the MJCF default, sensor ``interval``). Obstacles (0.6 m tall
boxes, like the worlds) are added around the robot so rays have something to hit.
"""

from __future__ import annotations

import argparse
import sys
import time

import mujoco
import numpy as np

import p3at_mj
from p3at_mj.robot import HOME_KEY, RAY_SENSORS, DifferentialDrive, RobotSpec, refresh_rays


def build(rays: str, obstacles: int, seed: int = 0) -> mujoco.MjModel:
    spec = mujoco.MjSpec.from_file(str(p3at_mj.SCENE_XML))
    rng = np.random.default_rng(seed)
    for _ in range(obstacles):
        r = rng.uniform(1.5, 8.0)
        a = rng.uniform(-np.pi, np.pi)
        spec.worldbody.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4), 0.3],
            pos=[r * np.cos(a), r * np.sin(a), 0.3],
        )
    if rays == "none":
        for sensor in list(spec.sensors):
            if sensor.name in RAY_SENSORS:
                spec.delete(sensor)
    elif rays == "every_step":
        for sensor in spec.sensors:
            if sensor.name in RAY_SENSORS:
                sensor.interval = [0.0, 0.0]
                sensor.nsample = 0
    return spec.compile()


def steps_per_second(model: mujoco.MjModel, drive: DifferentialDrive, seconds: float) -> float:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    if model.nsensor > 2:
        refresh_rays(model, data)
    rng = np.random.default_rng(0)
    substeps = round(0.1 / model.opt.timestep)
    steps = 0
    t0 = time.process_time()
    while time.process_time() - t0 < seconds:
        data.ctrl[:] = drive.wheel_speeds(rng.uniform(0.0, 0.8), rng.uniform(-1.5, 1.5))
        for _ in range(substeps):
            mujoco.mj_step(model, data)
        steps += substeps
    return steps / (time.process_time() - t0)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=1.0, help="wall time per measurement")
    parser.add_argument("--rounds", type=int, default=3, help="interleaved rounds; best is kept")
    parser.add_argument("--obstacles", type=int, default=40)
    args = parser.parse_args()
    drive = DifferentialDrive(RobotSpec.from_model(build("interval", 0)))
    variants = ("none", "every_step", "interval")
    models = {rays: build(rays, args.obstacles) for rays in variants}
    results = dict.fromkeys(variants, 0.0)
    # Interleaved rounds, best of each: the machine is shared, so the maximum is the least noisy.
    for _ in range(args.rounds):
        for rays in variants:
            results[rays] = max(results[rays], steps_per_second(models[rays], drive, args.seconds))
    dt = build("none", 0).opt.timestep
    print(
        f"scene.xml + {args.obstacles} boxes, timestep {dt} s, one thread, CPU time, "
        f"best of {args.rounds} x {args.seconds} s"
    )
    for rays, label in (
        ("none", "no rays"),
        ("every_step", "9 rays every step"),
        ("interval", "9 rays once per 0.1 s (interval)"),
    ):
        sps = results[rays]
        print(
            f"{label:<34}{sps:>10.0f} steps/s {sps * dt:>8.1f}x real time "
            f"{sps * dt / 0.1:>8.0f} control steps/s"
        )
    print(f"ratio no rays / rays every step: {results['none'] / results['every_step']:.3f}")
    print(f"ratio no rays / rays interval:   {results['none'] / results['interval']:.3f}")
    print(f"ratio interval / every step:     {results['interval'] / results['every_step']:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
