"""Env stepping cost against the bare physics it runs, and the 2-core vector env.

Prints, all measured in this one run on one world:
  * bare physics: control steps/s of ``mj_step(model, data, nstep=n_substeps)`` alone,
  * env: ``NavEnv.step`` steps/s (ray readout, reward, observation, Python) and its overhead,
  * reset: resets/s with a fresh procedural world each time (generation + compile),
  * vector: steps/s of ``make_vector_env(2, "async")`` and its ratio to one env.

Usage: .venv/bin/python benchmarks/env_speed.py [--steps 5000]
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from p3at_mj.env import NavEnv, make_vector_env


def bare_rate(env: NavEnv, steps: int) -> float:
    model, data = env.model, mujoco.MjData(env.model)
    mujoco.mj_resetDataKeyframe(model, data, env.ids.home_key)
    ctrl = env._ctrl  # the same wheel commands the env sends
    rng = np.random.default_rng(0)
    acts = rng.integers(0, len(ctrl), steps)
    t0 = time.perf_counter()
    for a in acts:
        data.ctrl[:] = ctrl[a]
        mujoco.mj_step(model, data, nstep=env.n_substeps)
    return steps / (time.perf_counter() - t0)


def env_rate(env: NavEnv, steps: int) -> float:
    rng = np.random.default_rng(0)
    acts = rng.integers(0, env.action_space.n, steps)
    env.reset(seed=0)
    world = env.world
    spent = 0.0
    for a in acts:
        t0 = time.perf_counter()
        _, _, term, _, _ = env.step(a)
        spent += time.perf_counter() - t0
        if term or env.steps >= 500:
            env.reset(options={"world": world})
    return steps / spent


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    args = parser.parse_args()
    env = NavEnv()
    env.reset(seed=0)
    print(
        f"world {env.world.id}: {env.model.ngeom} geoms, {env.n_substeps} substeps of "
        f"{env.model.opt.timestep * 1e3:.1f} ms per {env.dt:.2f} s control step"
    )
    bare = max(bare_rate(env, args.steps) for _ in range(3))
    stepped = max(env_rate(env, args.steps) for _ in range(3))
    print(f"bare physics   {bare:9.0f} control steps/s")
    print(f"NavEnv.step    {stepped:9.0f} steps/s   overhead {100 * (bare / stepped - 1):5.1f} %")

    t0 = time.perf_counter()
    n_resets = 30
    for i in range(n_resets):
        env.reset(seed=100 + i)
    print(f"reset (new procedural world) {n_resets / (time.perf_counter() - t0):6.1f} /s")

    for mode, n in (("sync", 1), ("async", 2)):
        venv = make_vector_env(n, vectorization_mode=mode)
        venv.reset(seed=0)
        rng = np.random.default_rng(0)
        total = args.steps // 2
        t0 = time.perf_counter()
        for _ in range(total // n):
            venv.step(rng.integers(0, 5, n))
        rate = total / (time.perf_counter() - t0)
        venv.close()
        if n == 1:
            single = rate
            print(f"vector x1 (sync, with resets)  {rate:9.0f} steps/s")
        else:
            print(
                f"vector x2 (async, with resets) {rate:9.0f} steps/s   ratio {rate / single:4.2f}x"
            )


if __name__ == "__main__":
    main()
