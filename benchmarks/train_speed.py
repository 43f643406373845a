"""Training throughput: our DQN loop next to Stable-Baselines3's DQN, same env, net, batch, period.

Usage::

    .venv/bin/python benchmarks/train_speed.py [--steps 6000] [--preset classic] [--threads 1]
        [--pool 20] [--rounds 3] [--base REV | --compare-idle-work]

Both learners train on the same ``NavEnv`` settings and the same world pool (so world generation
is out of the picture), with the same MLP, batch size, replay size, learning-starts, gradient-step
period and target-copy period, with torch limited to ``--threads`` threads. Printed: the env alone
under random actions (the one-process ceiling), ours in one process, SB3's, and the ratio; then
ours with the env in a second process (the default on 2+ cores, the same run bit for bit) and its
ratio to one process.

``--base REV`` measures instead this tree's training steps/s against revision REV's (``git
archive REV`` unpacked into a temporary folder), the same preset, steps and threads, each run in a
fresh process of its own tree, in alternating rounds; printed: the best of each and the median of
the rounds' ratios.

``--compare-idle-work`` measures instead the training actor with its idle work
(:mod:`p3at_mj_train.idle_work`: the idle-priority world helper, the sleeping learner, the
prepared shaping) against the actor without it, the same preset, steps and threads, in
alternating rounds (the order swapped every round); printed: each round's steps/s and ratio
(on / off), then the median of the ratios. The two runs are the same bit for bit; only their
speed differs.
"""

from __future__ import annotations

import argparse
import logging
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from performance import add_record_flag, recorded
from revision import HERE, exported, run_in

from p3at_mj_train.config import get_preset
from p3at_mj_train.envs import WorldPool, make_env
from p3at_mj_train.loop import train


def env_only(cfg, worlds, steps: int) -> float:
    env = make_env(cfg, worlds)
    rng = np.random.default_rng(0)
    env.reset(seed=0, options={"world": worlds[0]})
    t = time.perf_counter()
    for i in range(steps):
        _, _, term, trunc, _ = env.step(int(rng.integers(5)))
        if term or trunc:
            env.reset(seed=i, options={"world": worlds[i % len(worlds)]})
    return steps / (time.perf_counter() - t)


def ours(cfg, steps: int, actor: bool, idle_work: bool = True) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        run = cfg.replace(total_steps=steps, val_every=0, checkpoint_every=0)
        t = time.perf_counter()
        train(run, Path(tmp) / "run", progress=False, actor=actor, idle_work=idle_work)
        return steps / (time.perf_counter() - t)


def idle_work_rounds(cfg, args: argparse.Namespace) -> None:
    """The actor with its idle work against without it, alternating rounds; ratios and median."""
    ratios = []
    for r in range(args.rounds):
        order = (True, False) if r % 2 == 0 else (False, True)  # neither always goes first
        rate = {on: ours(cfg, args.steps, actor=True, idle_work=on) for on in order}
        ratios.append(rate[True] / rate[False])
        print(
            f"round {r + 1}: idle work on {rate[True]:6.0f} steps/s, off {rate[False]:6.0f} "
            f"steps/s, on / off {ratios[-1]:.3f}"
        )
    print(
        f"preset {args.preset}, {args.steps} steps, torch threads {args.threads}: idle work "
        f"on / off {float(np.median(ratios)):.3f} (median of {args.rounds} alternating rounds)"
    )


def sb3(cfg, worlds, steps: int) -> float:
    from stable_baselines3 import DQN as SB3DQN

    env = make_env(cfg, worlds)
    env.unwrapped.suite_order = "sample"
    model = SB3DQN(
        "MlpPolicy",
        env,
        learning_rate=cfg.learning_rate,
        buffer_size=cfg.buffer_size,
        learning_starts=cfg.learning_starts,
        batch_size=cfg.batch_size,
        gamma=cfg.gamma,
        train_freq=cfg.train_frequency,
        gradient_steps=1,
        target_update_interval=cfg.target_update_every,
        exploration_fraction=cfg.exploration_fraction,
        exploration_initial_eps=cfg.epsilon_start,
        exploration_final_eps=cfg.epsilon_end,
        max_grad_norm=cfg.max_grad_norm or 1e9,
        policy_kwargs={"net_arch": list(cfg.hidden)},
        seed=cfg.seed,
        device="cpu",
        verbose=0,
    )
    t = time.perf_counter()
    model.learn(total_timesteps=steps)
    return steps / (time.perf_counter() - t)


TREE_RUN = """
import sys, tempfile, time
from pathlib import Path
import torch
import importlib
from pathlib import Path
# The training package of this tree: p3at_mj_train (installed from train/) or, before it was
# renamed, the bare train/ folder.
package = "p3at_mj_train" if "p3at_mj_train" in Path("pyproject.toml").read_text() else "train"
get_preset = importlib.import_module(package + ".config").get_preset
train = importlib.import_module(package + ".loop").train
preset, steps, threads, pool = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
torch.set_num_threads(threads)
cfg = get_preset(preset).replace(world_pool=pool, learning_starts=1000, torch_threads=threads)
with tempfile.TemporaryDirectory() as tmp:
    run = cfg.replace(total_steps=steps, val_every=0, checkpoint_every=0)
    t = time.perf_counter()
    train(run, Path(tmp) / "run", progress=False)
    print(steps / (time.perf_counter() - t))
"""


def against(args: argparse.Namespace) -> None:
    """This tree's training steps/s against revision ``args.base``'s, alternating rounds."""
    run = (args.preset, args.steps, args.threads, args.pool)
    ours_rates, base_rates = [], []
    with exported(args.base) as base:
        for _ in range(args.rounds):
            base_rates.append(run_in(base, TREE_RUN, *run))
            ours_rates.append(run_in(HERE, TREE_RUN, *run))
    ratio = float(np.median(np.divide(ours_rates, base_rates)))
    print(
        f"preset {args.preset}, {args.steps} steps, torch threads {args.threads}: "
        f"{args.base} best {max(base_rates):.0f} steps/s, this tree best {max(ours_rates):.0f} "
        f"steps/s; this tree / {args.base}: {ratio:.2f}x (median of {args.rounds} rounds)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=6000)
    parser.add_argument("--preset", default="classic")
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--pool", type=int, default=20, help="training worlds")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of one vs two processes")
    modes = parser.add_mutually_exclusive_group()
    modes.add_argument("--base", default=None, help="measure against this git revision instead")
    modes.add_argument(
        "--compare-idle-work",
        action="store_true",
        help="measure the actor with its idle work against without it instead",
    )
    add_record_flag(parser)
    args = parser.parse_args()
    if args.base is not None:
        against(args)
        return
    logging.basicConfig(level=logging.WARNING)
    torch.set_num_threads(args.threads)
    cfg = get_preset(args.preset).replace(
        world_pool=args.pool, learning_starts=1000, torch_threads=args.threads
    )
    if args.compare_idle_work:
        idle_work_rounds(cfg, args)
        return
    pool = WorldPool(args.pool, cfg.difficulty, cfg.seed)
    worlds = [pool.world(i) for i in range(args.pool)]
    print(
        f"preset {args.preset}: hidden {cfg.hidden}, batch {cfg.batch_size}, gradient step every "
        f"{cfg.train_frequency} env step(s), target copy every {cfg.target_update_every}, "
        f"{args.steps} steps, torch threads {args.threads}"
    )
    e = env_only(cfg, worlds, args.steps)
    print(f"env alone (random actions): {e:8.0f} steps/s")
    a = ours(cfg, args.steps, actor=False)
    print(f"ours (train.loop), 1 proc:  {a:8.0f} steps/s")
    b = sb3(cfg, worlds, args.steps)
    print(f"stable-baselines3 DQN:      {b:8.0f} steps/s")
    print(f"ratio ours / SB3:           {a / b:8.2f}x")
    ones, twos = [a], [ours(cfg, args.steps, actor=True)]
    for _ in range(args.rounds - 1):  # alternate, so the machine's drifts hit both alike
        ones.append(ours(cfg, args.steps, actor=False))
        twos.append(ours(cfg, args.steps, actor=True))
    ratio = float(np.median(np.divide(twos, ones)))
    print(
        f"ours, env in a 2nd process: {max(twos):8.0f} steps/s   {ratio:4.2f}x one process"
        f" (median of {args.rounds} alternating rounds; one process best {max(ones):.0f})"
    )


if __name__ == "__main__":
    with recorded(__file__):
        main()
