"""Worlds generated per second per difficulty (A* and metrics included), and model build time.

Usage: ``python benchmarks/worlds_speed.py [--count N]``
"""

from __future__ import annotations

import argparse
import time

from p3at_mj.worlds import DIFFICULTIES, generate, world_spec


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--count", type=int, default=20, help="worlds per difficulty")
    args = parser.parse_args()
    print(f"{'difficulty':<10} {'worlds/s':>9} {'ms/world':>9} {'build ms':>9} {'obstacles':>9}")
    for difficulty in DIFFICULTIES:
        t0 = time.perf_counter()
        worlds = [generate(difficulty, seed) for seed in range(args.count)]
        gen = time.perf_counter() - t0
        t0 = time.perf_counter()
        for world in worlds:
            world_spec(world).compile()
        build = time.perf_counter() - t0
        n_obs = sum(len(w.obstacles) for w in worlds) / len(worlds)
        print(
            f"{difficulty:<10} {args.count / gen:>9.1f} {1e3 * gen / args.count:>9.1f} "
            f"{1e3 * build / args.count:>9.2f} {n_obs:>9.1f}"
        )


if __name__ == "__main__":
    main()
