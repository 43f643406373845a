"""Step cost of the continuous-command env against the discrete one it shares its step with.

Three envs on the same shipped world, stepped with seeded random actions in alternating rounds
(so that the machine's drifts hit each alike), each episode restarted on the world:

* ``discrete``: ``P3AT-NavTuned-v1``, five fixed actions (their wheel speeds solved once);
* ``continuous``: ``P3AT-NavContinuousTuned-v1``, a new command every step through its
  ``CommandTable`` (exact solves on a grid, interpolated);
* ``exact``: the same env with the table replaced by the drive itself, which solves the skid-steer
  model anew for every command.

Prints each env's best and median steps/s over the rounds and the median of the per-round ratios
to ``discrete``. The machine may be shared: the ratios, measured in the same rounds, are the
figures to read.

Usage: .venv/bin/python benchmarks/continuous_speed.py [--steps 400] [--rounds 5]
"""

from __future__ import annotations

import argparse
import statistics
import time
from typing import Any

import gymnasium as gym
import numpy as np

import p3at_mj
from p3at_mj.worlds.io import load_worlds


def make(kind: str) -> Any:
    """The env of ``kind`` on the first ``test-medium`` world, unwrapped."""
    world = load_worlds("test-medium")[0]
    if kind == "discrete":
        return gym.make(p3at_mj.TUNED_ENV_ID, world=world).unwrapped
    env = gym.make(p3at_mj.CONTINUOUS_TUNED_ENV_ID, world=world).unwrapped
    if kind == "exact":
        env.commands = env.drive  # the same wheel_speeds(v, omega), solved for every command
    return env


def rate(env: Any, steps: int, seed: int) -> float:
    """Steps/s of ``env`` over ``steps`` seeded random actions (resets not counted)."""
    rng = np.random.default_rng(seed)
    discrete = isinstance(env.action_space, gym.spaces.Discrete)
    actions = rng.integers(0, 5, steps) if discrete else rng.uniform(-1, 1, (steps, 2))
    env.reset(seed=seed)
    spent = 0.0
    for action in actions:
        t0 = time.perf_counter()
        _, _, terminated, _, _ = env.step(int(action) if discrete else action)
        spent += time.perf_counter() - t0
        if terminated or env.steps >= 250:
            env.reset()
    return steps / spent


def main() -> None:
    """Alternate the rounds and print the rates and ratios."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    kinds = ("discrete", "continuous", "exact")
    envs = {kind: make(kind) for kind in kinds}
    for env in envs.values():
        rate(env, 20, 0)  # warm up (the table's and the five actions' solves)
    rates: dict[str, list[float]] = {kind: [] for kind in kinds}
    for r in range(args.rounds):
        for kind in kinds if r % 2 == 0 else reversed(kinds):
            rates[kind].append(rate(envs[kind], args.steps, r))
    for kind in kinds:
        ratios = [a / b for a, b in zip(rates[kind], rates["discrete"], strict=True)]
        print(
            f"{kind:11s} best {max(rates[kind]):7.0f} steps/s, median "
            f"{statistics.median(rates[kind]):7.0f}; against discrete (median of the rounds' "
            f"ratios) {statistics.median(ratios):.2f}x"
        )


if __name__ == "__main__":
    main()
