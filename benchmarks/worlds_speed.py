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

``python benchmarks/worlds_speed.py --stages [--count N]`` prints where a fresh world's time goes
in this tree, per difficulty, as a procedural reset pays it: drawing and placing the pieces (the
generation less its solvability check), the occupancy grid, the connectivity check, the spec
(the arena's copied, the obstacles added), its compilation, and the ``MjData`` the env binds;
the mean CPU time of each over N seeds (the means add up to the mean total) and the median total.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np
from performance import add_record_flag, recorded
from revision import HERE, exported, numbers_in

from p3at_mj.prefetch import build_world, procedural_world
from p3at_mj.scene import build_spec, set_start_pose
from p3at_mj.worlds import DIFFICULTIES, config_for, generate, occupancy, world_spec
from p3at_mj.worlds.grid import connected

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


def stage_costs(difficulty: str, seed: int) -> dict[str, float]:
    """The CPU seconds of each of :data:`STAGES` for one fresh world."""
    config = config_for(difficulty)
    clock = time.process_time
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
    # the generation ran the grid and the check too (once per attempt drawn): taken out of it
    return dict(
        zip(STAGES, (t1 - t0 - (t3 - t1), t2 - t1, t3 - t2, t4 - t3, t5 - t4, t6 - t5), strict=True)
    )


def stages(count: int) -> None:
    """Where a fresh world's time goes, per difficulty (see the module's docstring)."""
    for difficulty in DIFFICULTIES:
        build_world(config_for(difficulty), 0)  # imports and the arena's spec
        costs = [stage_costs(difficulty, seed) for seed in range(1000, 1000 + count)]
        mean = {name: 1e3 * float(np.mean([c[name] for c in costs])) for name in STAGES}
        total = 1e3 * float(np.median([sum(c.values()) for c in costs]))
        parts = ", ".join(f"{name} {mean[name]:.2f}" for name in STAGES)
        print(
            f"fresh {difficulty:<6} world, CPU ms, mean of {count} seeds: {parts}; "
            f"total {sum(mean.values()):.2f} (median {total:.2f})"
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
    if args.base is not None:
        against(args.base, args.count, args.rounds)
    elif args.stages:
        stages(args.count)
    else:
        rates(args.count)


if __name__ == "__main__":
    with recorded(__file__):
        main()
