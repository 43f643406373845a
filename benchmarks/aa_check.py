"""A/A check on real training: one preset under two names, on disjoint seeds, judged like a claim.

Trains ``--preset`` on seeds ``0 .. K-1`` ("A") and on ``100 .. 100+K-1`` ("B") with the same
budget, evaluates every run on ``--suite`` (one episode per world), and runs the verdicts of
:mod:`p3at_mj_train.bench.statistics.inference` on the per-episode results: success as the
primary claim, the other episode metrics Holm-corrected. Both arms are the same method, so every
verdict should be "no difference"; the unadjusted p-values show what the correction guards against.

Usage: ``python benchmarks/aa_check.py [--preset classic] [--seeds 3] [--steps 20000]
[--suite bench-easy] [--jobs 2] [--out logs/aa]``
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import Any

import numpy as np

B_SEED_OFFSET = 100
"""Seeds of arm B start here: disjoint from arm A's."""


def run(args: tuple[str, int, int, str, str]) -> tuple[int, list[dict[str, Any]]]:
    """Train one seed and evaluate it; returns the seed and its episodes."""
    from p3at_mj_train.config import get_preset
    from p3at_mj_train.evaluate import run_eval
    from p3at_mj_train.loop import train

    preset, seed, steps, suite, out = args
    cfg = get_preset(preset).replace(seed=seed, total_steps=steps)
    directory = Path(out) / f"s{seed}"
    train(cfg, directory, progress=False, actor=False)
    metrics = run_eval(str(directory), suite, out=str(directory / f"{Path(suite).name}.json"))
    return seed, metrics["episode_results"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--preset", default="classic")
    parser.add_argument("--seeds", type=int, default=3, help="seeds per arm")
    parser.add_argument("--steps", type=int, default=20_000, help="training steps per run")
    parser.add_argument("--suite", default="bench-easy")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--out", default="logs/aa")
    args = parser.parse_args()

    from p3at_mj_train.bench.statistics.comparable import episode_differences
    from p3at_mj_train.bench.statistics.inference import Claim, probability_of_improvement, verdicts

    seeds_a = list(range(args.seeds))
    seeds_b = [B_SEED_OFFSET + s for s in seeds_a]
    t0 = time.perf_counter()
    tasks = [(args.preset, s, args.steps, args.suite, args.out) for s in seeds_a + seeds_b]
    with ProcessPoolExecutor(args.jobs) as pool:
        episodes = dict(pool.map(run, tasks))
    rng = np.random.default_rng(0)
    diffs = episode_differences([episodes[s] for s in seeds_a], [episodes[s] for s in seeds_b], rng)
    higher = ("success", "spl", "barn_score")
    claims = [Claim(k, k, None, +1 if k in higher else -1) for k, v in diffs.items() if v[1]]
    judged = verdicts(claims, {k: v[0] for k, v in diffs.items() if v[1]}, primary="success")
    print(f"A/A: {args.preset}, seeds {seeds_a} vs {seeds_b}, {args.steps} steps, {args.suite}")
    for v in judged:
        print(
            f"{v.name:<15} A-B {v.point:+.4f} [{v.low:+.4f}, {v.high:+.4f}]  p {v.p_value:.3f}  "
            f"Holm {v.p_adjusted:.3f}  {v.verdict}"
        )
    poi = probability_of_improvement(diffs["spl"][2], diffs["spl"][3], rng)
    print(f"P(A > B) in SPL: {poi.point:.3f} [{poi.low:.3f}, {poi.high:.3f}]")
    success_a, success_b = diffs["success"][2].mean(), diffs["success"][3].mean()
    print(f"success A {success_a:.3f}, B {success_b:.3f}; {time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
