"""What a bench job's default robustness sweep costs beside its training.

Trains ``--preset`` for ``--total-steps`` (the bench's validation protocol, as a bench job trains
it) into ``--out``, or takes the run already there, then times the bench's default sweep of it
(:func:`p3at_mj_train.robustness.run_sweep` on ``DEFAULT_PERTURB_SUITE`` with
``DEFAULT_PERTURB_EPISODES`` per cell) ``--repeats`` times, and the nominal cell's decisions.
Prints one JSON line per measurement: training seconds, sweep seconds, their ratio, the sweep's
nominal success and robustness score.

Usage: ``python benchmarks/sweep_cost.py [--preset paper-classic] [--total-steps 200000]
[--out /tmp/sweep-cost] [--repeats 2]``
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

from p3at_mj_train.bench.jobs import (
    BENCH_VALIDATION,
    DEFAULT_PERTURB_EPISODES,
    DEFAULT_PERTURB_SUITE,
)
from p3at_mj_train.config import get_preset
from p3at_mj_train.evaluate import evaluate, load_target
from p3at_mj_train.loop import train
from p3at_mj_train.robustness import cells, robustness_score, run_sweep
from p3at_mj_train.suites import suite_worlds


def main() -> None:
    """Train (unless the run is there), time the sweeps, print the measurements."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="paper-classic")
    parser.add_argument("--total-steps", type=int, default=200_000)
    parser.add_argument("--out", type=Path, default=Path("/tmp/sweep-cost"))
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    run = args.out / "run"
    train_s = None
    if not (run / "best.pt").is_file():
        cfg = get_preset(args.preset).replace(**BENCH_VALIDATION, total_steps=args.total_steps)
        t0 = time.perf_counter()
        train(cfg, run, progress=False, actor=False)
        train_s = round(time.perf_counter() - t0, 1)
    worlds, n = suite_worlds(DEFAULT_PERTURB_SUITE, DEFAULT_PERTURB_EPISODES)
    nominal = load_target(str(run), worlds)
    decisions = sum(e.steps for e in evaluate(nominal.env, nominal.policy, worlds, n, 0) or [])
    nominal.env.close()
    for i in range(args.repeats):
        t0 = time.perf_counter()
        sweep = run_sweep(str(run), DEFAULT_PERTURB_SUITE, args.out / f"sweep{i}.json", n)
        sweep_s = round(time.perf_counter() - t0, 1)
        line = {
            "preset": args.preset,
            "train_s": train_s,
            "sweep_s": sweep_s,
            "sweep_over_train": round(sweep_s / train_s, 3) if train_s else None,
            "episodes": len(cells()) * n,
            "nominal_decisions": decisions,
            "nominal_success": sweep["rows"][0]["success_rate"]["mean"],
            "robustness_score": robustness_score(sweep),
        }
        print(json.dumps(line))  # the script's output, not progress


if __name__ == "__main__":
    main()
