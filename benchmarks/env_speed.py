"""Env stepping cost against the bare physics it runs, and the 2-core vector env.

Prints, all measured in this one run on one world:
  * bare physics: control steps/s of ``mj_step(model, data, nstep=n_substeps)`` alone,
  * env: ``NavEnv.step`` steps/s (ray readout, reward, observation, Python) and its overhead,
  * reset: the median cost of a reset with a fresh procedural world (generation + compile),
  * the default env as a user meets it: ``gym.make("P3AT-Nav-v1")``, random actions, every
    reset counted, as a fraction of the bare physics rate; the median and the mean cost of its
    resets (a fresh world each, built at the reset: the default env starts no helper process,
    ``NavEnv(prefetch_worlds=...)`` opts in to ``p3at_mj/prefetch.py``'s) and the share of them
    that took more than 5 ms; and the median cost of resets after 150-step episodes,
  * the same default env against bare ``mj_step`` on the same worlds with the same wheel
    commands (each round against its own replay; the median and the spread of the rounds),
  * vector: steps/s of the batched vector env on 2 processes against the same envs stepped in
    one (the one-core rate), in alternating rounds so that the machine's drifts hit both alike:
    the median of the rounds' ratios, and the ratio of the best rates (timeit's rule: the
    fastest run is the one least disturbed). Beside them, the ceiling: two processes stepping
    half the envs each with no step in common (the machine's own 2-core scaling). Gymnasium's
    AsyncVectorEnv for comparison.
  * the same with a fresh procedural world per episode, where a reset costs ~20 ms.

Usage: .venv/bin/python benchmarks/env_speed.py [--steps 5000] [--rounds 5] [--plot PNG]
    [--no-vector]

``--base REV`` measures instead ``NavEnv.step`` on one world, the median cost of a reset with a
fresh procedural world built in place, and the default env with its resets (steps/s, the median
and mean cost of those resets, the share over 5 ms) in this tree and in revision REV's, each in a
fresh process, in alternating rounds; and the default env in one process (``prefetch_worlds=0``).

``--plot`` also draws the vector env's rates (median of the rounds) as a bar chart.
"""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import time

import gymnasium as gym
import mujoco
import numpy as np
from performance import add_record_flag, recorded
from revision import HERE, exported, numbers_in, run_in

from p3at_mj.env import NavEnv, make_vector_env
from p3at_mj.worlds import generate


def env_run(env: NavEnv, steps: int) -> tuple[float, list[int], set[int]]:
    """Step the env with random actions; returns steps/s and the actions and reset indices."""
    rng = np.random.default_rng(0)
    acts = [int(a) for a in rng.integers(0, env.action_space.n, steps)]
    env.reset(seed=0)
    world = env.world
    resets: set[int] = set()
    spent = 0.0
    for i, a in enumerate(acts):
        t0 = time.perf_counter()
        _, _, term, _, _ = env.step(a)
        spent += time.perf_counter() - t0
        if term or env.steps >= 500:
            env.reset(options={"world": world})
            resets.add(i)
    return steps / spent, acts, resets


def bare_run(env: NavEnv, acts: list[int], resets: set[int]) -> float:
    """Replay the same control steps as bare ``mj_step`` calls (same states, no env code)."""
    model, data = env.model, mujoco.MjData(env.model)
    mujoco.mj_resetDataKeyframe(model, data, env.ids.home_key)
    ctrl = env._ctrl  # the wheel commands the env sends for each action
    spent = 0.0
    for i, a in enumerate(acts):
        t0 = time.perf_counter()
        data.ctrl[:] = ctrl[a]
        mujoco.mj_step(model, data, nstep=env.n_substeps)
        spent += time.perf_counter() - t0
        if i in resets:
            mujoco.mj_resetDataKeyframe(model, data, env.ids.home_key)
    return len(acts) / spent


def local_against_bare(steps: int) -> tuple[float, float]:
    """The default env in this process (``prefetch_worlds=0``) against bare physics on its worlds.

    The env runs random actions with every reset counted (each a fresh procedural world,
    generated and compiled here); then each of its episodes is replayed as bare ``mj_step`` calls
    on the episode's model, from the ``home`` keyframe, with the wheel commands the env sent.

    Returns:
        The env's steps/s and the bare replay's control steps/s.
    """
    env = gym.make("P3AT-Nav-v1", prefetch_worlds=0)
    nav = env.unwrapped
    assert isinstance(nav, NavEnv)
    env.reset(seed=0)
    env.action_space.seed(0)
    episodes: list[tuple[mujoco.MjModel, list[int]]] = []
    acts: list[int] = []
    t0 = time.perf_counter()
    for _ in range(steps):
        action = int(env.action_space.sample())
        _, _, term, trunc, _ = env.step(action)
        acts.append(action)
        if term or trunc:
            episodes.append((nav.model, acts))
            acts = []
            env.reset()
    rate = steps / (time.perf_counter() - t0)
    episodes.append((nav.model, acts))
    ctrl, substeps, home = nav._ctrl, nav.n_substeps, nav.ids.home_key
    env.close()
    spent = 0.0
    for model, episode in episodes:
        data = mujoco.MjData(model)
        mujoco.mj_resetDataKeyframe(model, data, home)
        t0 = time.perf_counter()
        for action in episode:
            data.ctrl[:] = ctrl[action]
            mujoco.mj_step(model, data, nstep=substeps)
        spent += time.perf_counter() - t0
    return rate, steps / spent


def vector_rate(mode: str, num_envs: int, workers: int, worlds: list | None, steps: int) -> float:
    """Steps/s of a vector env on random actions, after every env has met every world."""
    venv = make_vector_env(num_envs, vectorization_mode=mode, workers=workers, world=worlds)
    venv.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(max(50, steps // (2 * num_envs))):
        venv.step(rng.integers(0, 5, num_envs))
    t0 = time.perf_counter()
    for _ in range(steps // num_envs):
        venv.step(rng.integers(0, 5, num_envs))
    rate = (steps // num_envs) * num_envs / (time.perf_counter() - t0)
    venv.close()
    return rate


RESETS = 30
"""Resets with a fresh procedural world timed per round (their median is the round's figure)."""

ENV_RUN = """
import sys, time
import gymnasium as gym
import numpy as np
import p3at_mj
from p3at_mj.env import NavEnv
from p3at_mj.worlds import generate
mode, steps = sys.argv[1], int(sys.argv[2])
rng = np.random.default_rng(0)
if mode == "step":  # NavEnv.step on one medium world, resets to it not counted
    world = generate("medium", 1000)
    env = NavEnv(world=world)
    env.reset(seed=0)
    spent = 0.0
    for i in range(steps):
        t0 = time.perf_counter()
        _, _, term, _, _ = env.step(int(rng.integers(5)))
        spent += time.perf_counter() - t0
        if term or env.steps >= 500:
            env.reset(options={"world": world})
    print(steps / spent)
elif mode == "reset":  # ms of a reset with a fresh procedural world, median (steps: how many)
    env = NavEnv()
    env.reset(seed=0)
    costs = []
    for i in range(steps):
        t0 = time.perf_counter()
        env.reset(seed=100 + i)
        costs.append(time.perf_counter() - t0)
    print(1e3 * float(np.median(costs)))
elif mode == "long-reset":  # median ms of a reset after 150-step episodes
    env = gym.make("P3AT-Nav-v1")
    env.reset(seed=0)
    env.action_space.seed(0)
    costs = []
    for i in range(steps):
        env.step(env.action_space.sample())
        if (i + 1) % 150 == 0:  # a fixed length, as a policy that drives on would give
            t1 = time.perf_counter()
            env.reset()
            costs.append(time.perf_counter() - t1)
    env.close()
    print(1e3 * float(np.median(costs[1:])))
elif mode == "local":  # the default env in this one process (no helper): steps/s, resets counted
    env = gym.make("P3AT-Nav-v1", prefetch_worlds=0)
    env.reset(seed=0)
    env.action_space.seed(0)
    t0 = time.perf_counter()
    for i in range(steps):
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            env.reset()
    print(steps / (time.perf_counter() - t0))
    env.close()
else:  # "user": the default env as a user meets it: random actions, every reset counted
    env = gym.make("P3AT-Nav-v1")
    env.reset(seed=0)
    env.action_space.seed(0)
    costs = []
    t0 = time.perf_counter()
    for i in range(steps):
        _, _, term, trunc, _ = env.step(env.action_space.sample())
        if term or trunc:
            t1 = time.perf_counter()
            env.reset()
            costs.append(time.perf_counter() - t1)
    rate = steps / (time.perf_counter() - t0)
    env.close()
    ms = 1e3 * np.asarray(costs)
    # steps/s; its resets' median and mean (ms); the share of them that waited over 5 ms
    print(rate, float(np.median(ms)), float(np.mean(ms)), float(np.mean(ms > 5.0)))
"""

USER_FIGURES = ("user", "user-reset", "user-reset-mean", "user-waited")
"""What the "user" mode prints, in order."""


def against(base_rev: str, steps: int, rounds: int) -> None:
    """NavEnv.step, a fresh world's reset and the default env, this tree against ``base_rev``'s."""
    rates: dict[tuple[str, str], list[float]] = {}
    with exported(base_rev) as base:
        for _ in range(rounds):
            runs = (
                ("step", steps),
                ("reset", RESETS),
                ("user", steps),
                ("local", steps),
                ("long-reset", steps),
            )
            for mode, n in runs:
                for name, root in ((base_rev, base), ("this tree", HERE)):
                    figures = numbers_in(root, ENV_RUN, mode, n)
                    names = USER_FIGURES if mode == "user" else (mode,)
                    for figure, value in zip(names, figures, strict=True):
                        rates.setdefault((figure, name), []).append(value)
    for mode, label, count in (
        ("reset", "reset, new world (ms)", f"medians of {RESETS}"),
        ("user-reset", "default env's reset (ms)", "medians of a run's"),
        ("user-reset-mean", "  its mean (ms)", "means of a run's"),
        ("long-reset", "after 150 steps (ms)", "medians of a run's"),
    ):
        ours, theirs = rates[(mode, "this tree")], rates[(mode, base_rev)]
        print(
            f"{label:<26} {base_rev} {float(np.median(theirs)):6.1f}, this tree "
            f"{float(np.median(ours)):6.1f} (medians of {rounds} rounds' {count}): "
            f"{float(np.median(np.divide(theirs, ours))):4.2f}x faster"
        )
    ours, theirs = rates[("user-waited", "this tree")], rates[("user-waited", base_rev)]
    print(
        f"{'  resets over 5 ms':<26} {base_rev} {float(np.median(theirs)):6.0%}, this tree "
        f"{float(np.median(ours)):6.0%} (medians of {rounds} rounds)"
    )
    for mode, label in (
        ("step", "NavEnv.step, one world"),
        ("user", "default env with resets"),
        ("local", "  in one process"),
    ):
        ours, theirs = rates[(mode, "this tree")], rates[(mode, base_rev)]
        ratio = float(np.median(np.divide(ours, theirs)))
        print(
            f"{label:<26} {base_rev} best {max(theirs):6.0f}, this tree best {max(ours):6.0f} "
            f"steps/s: {ratio:4.2f}x (median of {rounds} alternating rounds)"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--no-vector", action="store_true", help="the one-env lines only")
    parser.add_argument("--plot", default=None, help="write a bar chart of the vector rates here")
    parser.add_argument("--base", default=None, help="compare the env with this git revision's")
    add_record_flag(parser)
    args = parser.parse_args()
    if args.base is not None:
        against(args.base, args.steps, args.rounds)
        return
    env = NavEnv()
    env.reset(seed=0)
    print(
        f"world {env.world.id}: {env.model.ngeom} geoms, {env.n_substeps} substeps of "
        f"{env.model.opt.timestep * 1e3:.1f} ms per {env.dt:.2f} s control step"
    )
    best_env, best_bare = 0.0, 0.0
    for _ in range(3):
        rate, acts, resets = env_run(env, args.steps)
        best_env = max(best_env, rate)
        best_bare = max(best_bare, bare_run(env, acts, resets))
    print(f"bare physics   {best_bare:9.0f} control steps/s (the same states, replayed)")
    overhead = 100 * (best_bare / best_env - 1)
    print(f"NavEnv.step    {best_env:9.0f} steps/s   overhead {overhead:5.1f} %")

    costs = []
    for i in range(RESETS):
        t0 = time.perf_counter()
        env.reset(seed=100 + i)
        costs.append(time.perf_counter() - t0)
    print(f"reset with a new procedural world: {1e3 * float(np.median(costs)):.1f} ms (median)")
    runs = [numbers_in(HERE, ENV_RUN, "user", args.steps) for _ in range(3)]
    user = max(run[0] for run in runs)
    print(
        f"gym.make('P3AT-Nav-v1'), random actions, resets counted: {user:6.0f} steps/s, "
        f"{user / best_bare:4.2f} of bare physics (best of 3 runs)"
    )
    median, mean, waited = (float(np.median([run[k] for run in runs])) for k in (1, 2, 3))
    print(
        f"  its resets (new worlds): median {median:.1f} ms, mean {mean:.1f} ms, "
        f"{waited:.0%} over 5 ms (medians of 3 runs)"
    )
    long_reset = float(
        np.median([run_in(HERE, ENV_RUN, "long-reset", args.steps) for _ in range(3)])
    )
    print(f"  resets after 150-step episodes: {long_reset:.1f} ms (median)")
    shares = [local_against_bare(args.steps) for _ in range(args.rounds)]
    local = [rate for rate, _ in shares]
    ratio = np.divide(local, [bare for _, bare in shares])
    print(
        f"the default env against its replay, resets counted: "
        f"{max(local):6.0f} steps/s, {float(np.median(ratio)):4.2f} of bare mj_step on the same "
        f"worlds (median of {args.rounds} rounds, each against its own replay; "
        f"rounds {ratio.min():4.2f}-{ratio.max():4.2f})"
    )

    if args.no_vector:
        return
    worlds = [generate("medium", 1000 + i) for i in range(8)]
    single = vector_rate("sync", 1, 1, worlds, args.steps)
    print(f"vector sync x1                   {single:6.0f} steps/s (8 cached worlds, with resets)")
    rate = vector_rate("async", 2, 2, worlds, args.steps)
    print(f"vector async    2 envs 2 procs   {rate:6.0f} steps/s   {rate / single:4.2f}x sync x1")
    rows = [compare(n, worlds, args.steps, args.rounds, "") for n in (2, 8, 16, 64)]
    rows += [compare(n, None, args.steps, args.rounds, " procedural") for n in (8, 16)]
    if args.plot:
        plot(rows, args.plot)


def plot(rows: list[tuple[str, float, float, float, float]], path: str) -> None:
    """Bars of the 1-process, 2-process and ceiling rates per line, the median ratio on top."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 3.6), dpi=120)
    x = np.arange(len(rows))
    width = 0.27
    series = (("1 process", 1, "#9aa5b1"), ("2 processes", 2, "#2f6fb0"), ("ceiling", 3, "#c9d6e3"))
    for k, (name, col, color) in enumerate(series):
        ax.bar(x + (k - 1) * width, [r[col] for r in rows], width, label=name, color=color)
    for i, r in enumerate(rows):
        ax.text(i, r[2] * 1.02, f"{r[4]:.2f}x", ha="center", fontsize=8)
    ax.set_xticks(x, [r[0] for r in rows], fontsize=8)
    ax.set_ylabel("env steps/s")
    ax.set_title(
        "BatchedNavEnv on 2 cores: steps/s, median of the rounds (ratio: to 1 process)",
        fontsize=10,
    )
    ax.legend(fontsize=8, frameon=False)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    print(f"wrote {path}")


def _half(args: tuple[int, list | None, int]) -> float:
    n, worlds, steps = args
    return vector_rate("batched", n, 1, worlds, steps)


def ceiling(n: int, worlds: list | None, steps: int) -> float:
    """Two unsynchronised processes stepping ``n / 2`` envs each: what 2 cores give at best."""
    with mp.get_context("spawn").Pool(2) as pool:
        return sum(pool.map(_half, [(n // 2, worlds, steps // 2)] * 2))


def compare(
    n: int, worlds: list | None, steps: int, rounds: int, label: str
) -> tuple[str, float, float, float, float]:
    """Print the batched env's 2-process rate against its 1-process rate over ``rounds``.

    The ceiling is measured for suite worlds only: with procedural worlds the two halves draw
    other worlds than the full run, so they would measure another workload.

    Returns:
        The line's label, the medians of the 1-process, 2-process and ceiling rates (NaN when
        not measured) and the median of the rounds' ratios.
    """
    one, two, free = [], [], []
    for _ in range(rounds):
        one.append(vector_rate("batched", n, 1, worlds, steps))
        two.append(vector_rate("batched", n, 2, worlds, steps))
        if worlds is not None:
            free.append(ceiling(n, worlds, steps))
    ratio = float(np.median(np.divide(two, one)))
    line = (
        f"vector batched {n:2d} envs{label}: 1 proc {max(one):5.0f}, 2 procs {max(two):5.0f}"
        f" steps/s  {ratio:4.2f}x one core (median of {rounds}),"
        f" {max(two) / max(one):4.2f}x best to best"
    )
    if free:
        line += f"; 2 free processes {float(np.median(np.divide(free, one))):4.2f}x"
    print(line)
    name = f"{n} envs" + ("\nprocedural" if label else "")
    ceiling_rate = float(np.median(free)) if free else math.nan
    return name, float(np.median(one)), float(np.median(two)), ceiling_rate, ratio


if __name__ == "__main__":
    with recorded(__file__):
        main()
