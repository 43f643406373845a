"""Worlds generated per second per difficulty, and the cost of a fresh world against a revision.

Usage: ``python benchmarks/worlds_speed.py [--count N]`` prints, per difficulty, the worlds
generated per second with A* and metrics, and the model build time.

``python benchmarks/worlds_speed.py --base REV [--rounds R] [--count N]`` measures instead what a
procedural reset pays for a fresh world in the calling process, generation and compilation
together (``p3at_mj.prefetch.build_world``, the world without A* or metrics), in this tree and in
revision REV's (unpacked in a temporary folder), each round a fresh process of each tree in
turn, so that the machine's drifts hit both alike. Per difficulty it prints the median cost of
each tree (the median over the rounds of each round's median over N seeds), the median of the
rounds' ratios and their spread (lowest and highest), by the wall clock and by the process's
CPU time.

``python benchmarks/worlds_speed.py --stages [--base REV] [--count N]`` prints where a fresh
world's time goes, per difficulty, in this tree (and in REV's, each in a fresh process of its own
tree), as a procedural reset pays it: drawing and placing the pieces (the generation less its
solvability check), the occupancy grid, the connectivity check, the spec (the arena's copied,
the obstacles added), its compilation, and the ``MjData`` the env binds; the mean CPU time of
each over N seeds (the means add up to the mean total) and the median total.
"""

from __future__ import annotations

import argparse
import contextlib
import time

import numpy as np
from performance import add_record_flag, recorded
from revision import HERE, exported, numbers_in

from p3at_mj.worlds import DIFFICULTIES, generate, world_spec

FRESH_WORLD = """
import sys, time
import numpy as np
from p3at_mj.prefetch import build_world
from p3at_mj.worlds import config_for
difficulty, count = sys.argv[1], int(sys.argv[2])
config = config_for(difficulty)
build_world(config, 0)  # imports and the arena's spec, as a running env has them
wall, cpu = [], []
for seed in range(1000, 1000 + count):
    t0, c0 = time.perf_counter(), time.process_time()
    build_world(config, seed)
    wall.append(time.perf_counter() - t0)
    cpu.append(time.process_time() - c0)
print(1e3 * float(np.median(wall)), 1e3 * float(np.median(cpu)))
"""
"""Prints the median ms of a fresh world (generated and compiled) over ``count`` seeds: wall
clock, then the process's CPU time (all its threads), which a shared machine disturbs less."""


def against(base_rev: str, count: int, rounds: int) -> None:
    """A fresh world's cost per difficulty, this tree against ``base_rev``'s, alternating rounds."""
    costs: dict[tuple[str, str, str], list[float]] = {}
    with exported(base_rev) as base:
        for _ in range(rounds):
            for difficulty in DIFFICULTIES:
                for name, root in ((base_rev, base), ("this tree", HERE)):
                    wall, cpu = numbers_in(root, FRESH_WORLD, difficulty, count)
                    costs.setdefault((difficulty, name, "wall"), []).append(wall)
                    costs.setdefault((difficulty, name, "CPU"), []).append(cpu)
    for difficulty in DIFFICULTIES:
        for clock in ("wall", "CPU"):
            theirs = np.asarray(costs[(difficulty, base_rev, clock)])
            ours = np.asarray(costs[(difficulty, "this tree", clock)])
            ratios = theirs / ours
            print(
                f"fresh {difficulty:<6} world, {clock:<4}: {base_rev} {np.median(theirs):6.2f} ms, "
                f"this tree {np.median(ours):6.2f} ms: {np.median(ratios):4.2f}x cheaper (median "
                f"of {rounds} alternating rounds of {count} seeds; rounds "
                f"{ratios.min():4.2f}-{ratios.max():4.2f})"
            )


STAGES = ("placement", "grid", "connectivity", "spec", "compile", "MjData")
"""A fresh world's stages, in the order a procedural reset runs them."""

STAGE_COSTS = """
import sys, time
import mujoco
import numpy as np
from p3at_mj.prefetch import build_world, procedural_world
from p3at_mj.scene import build_spec, set_start_pose
from p3at_mj.worlds import config_for, occupancy
from p3at_mj.worlds.grid import connected
difficulty, count = sys.argv[1], int(sys.argv[2])
config = config_for(difficulty)
build_world(config, 0)  # imports and the arena's spec, as a running env has them
clock = time.process_time
costs = []
for seed in range(1000, 1000 + count):
    t0 = clock()
    world = procedural_world(config, seed)
    t1 = clock()
    grid = occupancy(world)
    t2 = clock()
    connected(grid, grid.cell(*world.start[:2]), grid.cell(*world.goal))
    t3 = clock()
    spec = build_spec(world)
    t4 = clock()
    model = spec.compile()
    set_start_pose(model, world.start)
    t5 = clock()
    mujoco.MjData(model)
    t6 = clock()
    # the generation ran the grid and the check too (once per world drawn): taken out of it
    costs.append((t1 - t0 - (t3 - t1), t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5))
costs = 1e3 * np.asarray(costs)
print(*costs.mean(axis=0), float(np.median(costs.sum(axis=1))))
"""
"""Prints the mean CPU ms of each of :data:`STAGES` over ``count`` seeds, then the median total."""


def stages(count: int, base_rev: str | None) -> None:
    """Where a fresh world's time goes, per difficulty, in this tree (and ``base_rev``'s)."""
    with contextlib.ExitStack() as stack:
        trees = [("this tree", HERE)]
        if base_rev is not None:
            trees.insert(0, (base_rev, stack.enter_context(exported(base_rev))))
        for difficulty in DIFFICULTIES:
            for name, root in trees:
                *mean, median = numbers_in(root, STAGE_COSTS, difficulty, count)
                parts = ", ".join(f"{s} {m:.2f}" for s, m in zip(STAGES, mean, strict=True))
                print(
                    f"fresh {difficulty:<6} world, {name}, CPU ms, mean of {count} seeds: {parts};"
                    f" total {sum(mean):.2f} (median {median:.2f})"
                )


def rates(count: int) -> None:
    """Worlds per second with A* and metrics, and the model build time, per difficulty."""
    print(f"{'difficulty':<10} {'worlds/s':>9} {'ms/world':>9} {'build ms':>9} {'obstacles':>9}")
    for difficulty in DIFFICULTIES:
        t0 = time.perf_counter()
        worlds = [generate(difficulty, seed) for seed in range(count)]
        gen = time.perf_counter() - t0
        t0 = time.perf_counter()
        for world in worlds:
            world_spec(world).compile()
        build = time.perf_counter() - t0
        n_obs = sum(len(w.obstacles) for w in worlds) / len(worlds)
        print(
            f"{difficulty:<10} {count / gen:>9.1f} {1e3 * gen / count:>9.1f} "
            f"{1e3 * build / count:>9.2f} {n_obs:>9.1f}"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=20, help="worlds per difficulty (a round)")
    parser.add_argument(
        "--base", default=None, help="compare a fresh world's cost with this git revision's"
    )
    parser.add_argument("--rounds", type=int, default=5, help="alternating rounds (with --base)")
    parser.add_argument(
        "--stages", action="store_true", help="where a fresh world's time goes, per stage"
    )
    add_record_flag(parser)
    args = parser.parse_args()
    if args.stages:
        stages(args.count, args.base)
    elif args.base is not None:
        against(args.base, args.count, args.rounds)
    else:
        rates(args.count)


if __name__ == "__main__":
    with recorded(__file__):
        main()
