"""False-positive rate and coverage of the suite difference: the calibrated test and the old one.

Usage: ``.venv/bin/python benchmarks/calibration.py [--benchmarks 1000] [--old 400]``

For every regime of :data:`p3at_mj_train.bench.statistics.calibration.REGIMES` (10 seeds x 200
worlds a side, binary outcomes with seed and world effects), simulated A/A benchmarks give the
share of p-values below 5%, and benchmarks with an effect (0.3 on the logit scale) the share of
95% intervals holding the population difference, for

- ``calibrated``: :func:`p3at_mj_train.bench.statistics.twolevel.crossed_difference` (permutation
  of seed labels, worlds paired; bootstrap-t with the method x world term), as the reports use it;
- ``percentile``: :func:`p3at_mj_train.bench.statistics.inference.difference`, the crossed
  two-level percentile bootstrap the reports used before (2000 resamples).

Also the per-seed case the issue measured: 10 normal (and lognormal) runs against 10, the
percentile bootstrap of a mean against the permutation test and Welch's t. Prints one table.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from p3at_mj_train.bench.statistics.calibration import REGIMES, coverage, false_positive_rate
from p3at_mj_train.bench.statistics.inference import difference
from p3at_mj_train.bench.statistics.permutation import claim_rng, permutation_p, two_sample
from p3at_mj_train.bench.statistics.twolevel import crossed_difference


def calibrated(a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> tuple[float, ...]:
    t = crossed_difference(a, b, rng, samples=999, splits=999)
    return t.p_value, t.low, t.high


def percentile(a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> tuple[float, ...]:
    d = difference(a, b, rng)
    return d.p_value, d.low, d.high


def per_seed(n: int, population: str, rng: np.random.Generator) -> dict[str, float]:
    """A/A rejection rates at 5% of 10 runs against 10 for the three tests."""
    hits = {"percentile": 0, "permutation": 0, "welch": 0}
    for _ in range(n):
        if population == "normal":
            a, b = rng.normal(size=10), rng.normal(size=10)
        else:
            a, b = rng.lognormal(size=10), rng.lognormal(size=10)
        hits["percentile"] += difference(a, b, rng).p_value < 0.05
        hits["permutation"] += permutation_p(a, b, rng, splits=999)[0] < 0.05
        hits["welch"] += two_sample(a, b, rng, samples=99, splits=99).welch_p < 0.05
    return {k: v / n for k, v in hits.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n", 1)[0])
    parser.add_argument("--benchmarks", type=int, default=1000, help="simulations per cell")
    parser.add_argument("--old", type=int, default=400, help="simulations per cell, percentile")
    args = parser.parse_args()
    t0 = time.perf_counter()
    print("| success | seed-mean SD | method | false positives at 5% | coverage of 95% |")
    print("| --- | --- | --- | --- | --- |")
    for regime in REGIMES:
        for name, compare, n in (
            ("calibrated", calibrated, args.benchmarks),
            ("percentile", percentile, args.old),
        ):
            tag = f"{regime.success}-{regime.seed_sd}-{name}"
            fp = false_positive_rate(compare, regime, claim_rng(11, "fp", tag), n)
            cov = coverage(compare, regime, claim_rng(11, "cov", tag), n)
            print(
                f"| {regime.success} | {regime.seed_sd} | {name} ({n}) | {100 * fp:.1f}% | "
                f"{100 * cov:.1f}% |",
                flush=True,
            )
    for population in ("normal", "lognormal"):
        rates = per_seed(args.old * 5, population, claim_rng(12, population))
        shown = ", ".join(f"{k} {100 * v:.1f}%" for k, v in rates.items())
        print(f"\nper seed, 10 vs 10 {population} A/A ({args.old * 5}): {shown}")
    print(f"\n{time.perf_counter() - t0:.0f} s")


if __name__ == "__main__":
    main()
