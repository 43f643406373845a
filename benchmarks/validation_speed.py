"""What the early window's validation costs: batched against one episode at a time, and per run.

Trains ``--preset`` for ``--train-steps`` steps (seed 0, no validation) so that the network drives
like one in the early window, then validates it greedily on the early validation worlds
(:func:`p3at_mj_train.envs.early_validation_worlds`, ``--worlds`` of them) in alternating rounds:
one episode at a time through :func:`p3at_mj_train.evaluate.evaluate` (the regular validation's
way) and all worlds at once through :func:`p3at_mj_train.validation.evaluate_batched` (the early
validation's). Prints each round's seconds, the median of the rounds' ratios, whether both ways
drove the same episodes, and what the early window's validations (every ``--every`` steps from 0
to ``--until``) add to that window's training at the training rate the run measured.

Usage: ``python benchmarks/validation_speed.py [--preset classic] [--train-steps 10000]
[--worlds 50] [--every 1000] [--until 30000] [--rounds 5] [--record]``
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
import torch
from performance import add_record_flag, recorded

from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.config import get_preset
from p3at_mj_train.envs import early_validation_worlds, make_env
from p3at_mj_train.evaluate import evaluate, evaluate_batched
from p3at_mj_train.loop import train
from p3at_mj_train.network import NumpyPolicy, QNetwork
from p3at_mj_train.validation import greedy_batch


def main() -> None:
    """Measure and print."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--preset", default="classic")
    parser.add_argument("--train-steps", type=int, default=10_000)
    parser.add_argument("--worlds", type=int, default=50)
    parser.add_argument("--every", type=int, default=1_000)
    parser.add_argument("--until", type=int, default=30_000)
    parser.add_argument("--rounds", type=int, default=5)
    add_record_flag(parser)
    args = parser.parse_args()
    cfg = get_preset(args.preset).replace(
        total_steps=args.train_steps, val_every=0, val_early_worlds=args.worlds
    )
    with tempfile.TemporaryDirectory() as tmp:
        summary = train(cfg, Path(tmp) / "run", progress=False, actor=False)
        ckpt = Checkpoint.load(Path(tmp) / "run" / "last.pt")
    net = QNetwork(ckpt.obs_dim, ckpt.n_actions, cfg.hidden, cfg.dueling)
    with torch.no_grad():
        net.load_state_dict(ckpt.q_state())
    q = NumpyPolicy(net).q_values
    worlds = early_validation_worlds(cfg)
    one = make_env(cfg, worlds)
    envs = [make_env(cfg, worlds) for _ in worlds]

    def single(obs: np.ndarray, env: object) -> int:
        return int(np.argmax(q(obs)))

    ratios, times = [], []
    same = True
    for r in range(args.rounds):
        t0 = time.process_time()
        sequential = evaluate(one, single, worlds, len(worlds))
        t1 = time.process_time()
        batched = evaluate_batched(envs, greedy_batch(q), worlds)
        t2 = time.process_time()
        assert sequential is not None and batched is not None
        same &= [e.to_dict() for e in sequential] == [e.to_dict() for e in batched]
        steps = sum(e.steps for e in batched)
        ratios.append((t1 - t0) / (t2 - t1))
        times.append(t2 - t1)
        print(
            f"round {r + 1}: {len(worlds)} worlds, {steps} steps: one at a time {t1 - t0:.3f} s, "
            f"batched {t2 - t1:.3f} s, ratio {(t1 - t0) / (t2 - t1):.3f}"
        )
    rate = float(summary["steps_per_s"])
    validations = args.until // args.every + 1
    cost = validations * float(np.median(times))
    window = args.until / rate
    success = float(np.mean([e.outcome == "success" for e in batched]))
    print(
        f"preset {args.preset} after {args.train_steps} steps (success {success:.0%} on the "
        f"early worlds): batched / one at a time {1 / float(np.median(ratios)):.3f} of the CPU "
        f"time (median of {args.rounds} alternating rounds); same episodes: {same}"
    )
    print(
        f"early window: {validations} validations x {float(np.median(times)):.2f} s = {cost:.0f} s"
        f" CPU against {window:.0f} s of training to step {args.until} at the run's {rate:.0f} "
        f"steps/s: +{cost / window:.0%} in the window, +{cost / (cost + window):.0%} of its time"
    )


if __name__ == "__main__":
    with recorded(__file__):
        main()
