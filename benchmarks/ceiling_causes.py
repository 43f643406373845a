"""Why the map baseline failed where it did: each failed episode of a metrics.json, replayed.

Usage::

    python benchmarks/ceiling_causes.py logs/ceiling/map-bench-hard/metrics.json [...]

Replays every failed episode of each ``p3at eval map`` result in the env it was evaluated in
(its ``config``) and prints, per file, the count of each cause
(:data:`p3at_mj.pursuit.FAILURE_CAUSES`) and one line per failure: the world, its outcome and
step, the world's narrowest pass (:func:`p3at_mj.pursuit.bottleneck`) and how far along its path
the robot came.
"""

from __future__ import annotations

import argparse
import collections
import json
from pathlib import Path

from p3at_mj.pursuit import FAILURE_CAUSES, PursuitConfig, PursuitPlanner, bottleneck, failure_cause
from p3at_mj.worlds.io import load_worlds
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import make_env, nav_of


def causes(path: Path) -> None:
    """Print the failure causes of one metrics.json."""
    metrics = json.loads(path.read_text())
    cfg = TrainConfig.from_dict(metrics["config"])
    worlds = {w.id: w for w in load_worlds(metrics["suite"])}
    depth = 0 if metrics["policy"] == "map-pursuit" else PursuitConfig().depth
    failed = [e for e in metrics["episode_results"] if e["outcome"] != "success"]
    env = make_env(cfg, list(worlds.values()))
    nav = nav_of(env)
    counts: collections.Counter[str] = collections.Counter()
    lines = []
    for i, episode in enumerate(metrics["episode_results"]):
        if episode["outcome"] == "success":
            continue
        world = worlds[episode["world_id"]]
        planner = PursuitPlanner.for_env(env, PursuitConfig(depth=depth))
        env.reset(seed=metrics["seed"] + i, options={"world": world})
        done = False
        while not done:
            _, _, terminated, truncated, _ = env.step(planner.act(env))
            done = terminated or truncated
        narrowest = bottleneck(world)
        cause = failure_cause(
            episode["outcome"], narrowest, PursuitPlanner.rule_clearance(env), planner.progress
        )
        assert cause is not None
        counts[cause] += 1
        lines.append(
            f"  {world.id}: {episode['outcome']} at step {nav.steps}, narrowest pass "
            f"{narrowest:.3f} m, {planner.progress:.1f} m along the path -> {cause}"
        )
    env.close()
    total = len(metrics["episode_results"])
    summary = ", ".join(f"{c} {counts[c]}" for c in FAILURE_CAUSES)
    print(f"{path}: {len(failed)} of {total} failed: {summary}")
    print("\n".join(lines))


def main() -> None:
    """Parse the arguments and print the causes of each file."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("metrics", nargs="+", type=Path, help="metrics.json of p3at eval map")
    for path in parser.parse_args().metrics:
        causes(path)


if __name__ == "__main__":
    main()
