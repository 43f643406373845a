"""The power table of the primary metric, from a benchmark's committed validation curves.

Reads every run of ``--baseline`` (and of ``--other``, when given, for a pooled spread) in a
benchmark's ``results/`` folder: its ``validation-early.csv`` when the run has one (the dense early
curve), else its ``validation.csv``. Prints the early area over ``[0, --until]`` per seed, its
standard deviation over seeds, the paper's effect (the baseline's mean curve run 1.35 times
faster, :data:`p3at_mj_train.bench.power.PAPER_SPEEDUP`) and a 2x speed-up in the metric's units,
then per seed count the minimum detectable effect at 80% power and the power against both
(:mod:`p3at_mj_train.bench.power`), and the fewest seeds that reach 80% against the paper's effect.

Usage: ``python benchmarks/power.py [--results docs/bench-ours/results] [--baseline classic]
[--other improved] [--until 30000] [--seeds 5,10,15,20,25,30]``
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from p3at_mj.errors import InputError
from p3at_mj_train.bench.power import (
    PAPER_SPEEDUP,
    TARGET_POWER,
    compression_effect,
    pooled_sd,
    power_table,
    seeds_for,
)
from p3at_mj_train.bench.statistics.learning_speed import (
    ValidationCurve,
    early_area,
    read_validation,
)
from p3at_mj_train.run_files import EARLY_VALIDATION_FILE


def curves_of(results: Path, preset: str) -> tuple[list[ValidationCurve], str]:
    """The validation curves of every seed of a preset, and which file they came from."""
    runs = sorted(results.glob(f"{preset}-s*"), key=lambda p: int(p.name.rsplit("-s", 1)[1]))
    if not runs:
        raise InputError(f"{results}: no runs of preset {preset!r} ({preset}-s<seed>/)")
    dense = all((r / "run" / EARLY_VALIDATION_FILE).is_file() for r in runs)
    name = EARLY_VALIDATION_FILE if dense else "validation.csv"
    return [read_validation(r / "run" / name) for r in runs], name


def main() -> int:
    """Print the table; 0 on success."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--results", type=Path, default=Path("docs/bench-ours/results"))
    parser.add_argument("--baseline", default="classic")
    parser.add_argument("--other", default=None, help="a second preset pooled into the spread")
    parser.add_argument("--until", type=int, default=30_000, help="the early window's end")
    parser.add_argument("--seeds", default="5,10,15,20,25,30", help="seed counts of the table")
    args = parser.parse_args()
    seeds = [int(s) for s in args.seeds.split(",")]
    base, source = curves_of(args.results, args.baseline)
    groups = {args.baseline: [early_area(c, args.until) for c in base]}
    if args.other:
        other = curves_of(args.results, args.other)[0]
        groups[args.other] = [early_area(c, args.until) for c in other]
    for name, values in groups.items():
        print(
            f"{name}: early area over [0, {args.until}] from {source}, {len(values)} seeds: "
            f"mean {np.mean(values):.4f}, SD {np.std(values, ddof=1):.4f}"
        )
        print("  per seed " + " ".join(f"{v:.3f}" for v in values))
    sd = pooled_sd(list(groups.values()))
    paper = compression_effect(base, args.until, PAPER_SPEEDUP)
    double = compression_effect(base, args.until, 2.0)
    spread = "pooled over " + ", ".join(groups) if len(groups) > 1 else args.baseline
    print(f"per-seed SD {sd:.4f} ({spread})")
    print(
        f"the paper's effect ({args.baseline}'s mean curve {PAPER_SPEEDUP:.2f}x faster) "
        f"{paper:+.4f}; a 2x speed-up {double:+.4f}"
    )
    print("| seeds per method | MDE at 80% power | power vs the paper's effect | power vs 2x |")
    print("| --- | --- | --- | --- |")
    for row in power_table(sd, [paper, double], seeds):
        print(f"| {row.seeds} | {row.mde:.4f} | {row.power[0]:.2f} | {row.power[1]:.2f} |")
    try:
        need = str(seeds_for(paper, sd))
    except ValueError:
        need = "more than 100"
    print(f"seeds per method for {TARGET_POWER:.0%} power against the paper's effect: {need}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
