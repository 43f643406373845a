import dataclasses
import json
import math
from types import SimpleNamespace

import numpy as np
import pytest
from test_pursuit import BLOCKED_LINE, CORRIDOR, U_TURN, tuned_env

from p3at_mj.cli import main
from p3at_mj.errors import InputError
from p3at_mj.seen_map import SeenMap, SeenMapPlanner
from p3at_mj.worlds.suites import held_out_suite


def test_a_hit_blocks_the_cells_within_the_radius_and_the_arena_edges_count() -> None:
    seen = SeenMap((0.0, 0.0, 4.0, 2.0), 0.1)
    assert seen.add(np.array([[2.02, 1.03]])) and not seen.add(np.array([[2.04, 1.01]]))
    grid = seen.grid(0.3)
    assert grid.is_blocked(2.0, 1.0) and grid.is_blocked(2.25, 1.0)
    assert not grid.is_blocked(2.45, 1.0) and not grid.is_blocked(1.5, 1.0)
    assert grid.is_blocked(0.05, 1.0) and grid.is_blocked(3.95, 1.0)  # the edges, 0.05 m away
    assert not seen.add(np.array([[9.0, 9.0]]))  # off the arena: nothing to mark


def planner(reach: float = 5.0, remember: bool = True) -> SeenMapPlanner:
    angles = np.array([-math.pi / 2, 0.0, math.pi / 2])
    speeds, rates = np.full(5, 0.8), np.linspace(-1.0, 1.0, 5)
    return SeenMapPlanner(speeds, rates, 0.2, 0.36, angles, reach, remember=remember)


def test_hits_are_placed_in_the_world_frame_and_the_reach_is_kept() -> None:
    p = planner(reach=5.0)
    p.start(U_TURN)
    # facing +y at (1, -2): the forward ray hits 1 m ahead, the left one reads past the reach
    assert p.observe((1.0, -2.0, math.pi / 2), np.array([2.0, 1.0, 7.0]))
    assert p._fine is not None
    hits = np.argwhere(p._fine.hits)
    centres = [p._fine.grid(0.1).centre(r, c) for r, c in hits]
    np.testing.assert_allclose(sorted(centres), [(1.025, -0.975), (3.025, -1.975)], atol=1e-9)


def drive(world, remember: bool = True, range_scale: float = 3.0, steps: int = 400):
    env = tuned_env(world, range_scale)
    p = SeenMapPlanner.for_env(env, remember=remember)
    env.reset(seed=0)
    info: dict = {}
    first_path = None
    for _ in range(steps):
        action = p.act(env)
        if first_path is None:
            assert p._plan is not None
            first_path = p._plan.path.copy()
        _, _, terminated, _, info = env.step(action)
        if terminated:
            break
    env.close()
    return info, first_path, p


def test_it_plans_straight_through_what_it_has_not_seen_and_replans_when_it_sees_it() -> None:
    # the cylinder's near side is 3 m from the start: beyond a 2 m reach, unseen at the start
    info, first_path, p = drive(BLOCKED_LINE, range_scale=2.0)
    assert len(first_path) == 2  # the straight line to the goal
    assert info["is_success"] and p.replans >= 2
    # a scan that marks no new cell leaves the plan as it is
    view = SimpleNamespace(world=BLOCKED_LINE, pose=(-4.0, 0.0, 0.0), ranges=np.full(9, 10.0))
    view.unwrapped, view.steps = view, 0
    p.act(view)
    view.steps = 1
    p.act(view)
    assert p.replans == 1  # the new episode's first plan (counted from its start), then none


def test_it_never_reads_the_worlds_obstacles() -> None:
    world = held_out_suite("test-hard")[0]
    bare = dataclasses.replace(world, obstacles=[])

    def actions(planner_world) -> list[int]:
        env = tuned_env(world)
        p = SeenMapPlanner.for_env(env)
        env.reset(seed=0)
        nav = env.unwrapped
        out = []
        for _ in range(60):
            view = SimpleNamespace(
                world=planner_world, pose=nav.pose, ranges=nav.ranges, steps=nav.steps
            )
            view.unwrapped = view
            out.append(p.act(view))
            _, _, terminated, _, _ = env.step(out[-1])
            if terminated:
                break
        env.close()
        return out

    assert actions(world) == actions(bare)


def test_without_memory_an_empty_scan_clears_what_the_search_avoids() -> None:
    env = tuned_env(BLOCKED_LINE)
    env.reset(seed=0)
    nav = env.unwrapped
    scan = SeenMapPlanner.for_env(env, remember=False)
    seen = SeenMapPlanner.for_env(env, remember=True)
    hits = np.full(9, nav.max_range)
    hits[4] = 1.0  # one hit 1 m ahead
    empty = np.full(9, nav.max_range)
    for p in (scan, seen):
        for k, ranges in enumerate((hits, empty)):
            view = SimpleNamespace(
                world=BLOCKED_LINE, pose=(-4.0, 0.0, 0.0), ranges=ranges, steps=k
            )
            view.unwrapped = view
            p.act(view)
    assert scan._plan is not None and seen._plan is not None
    assert not scan._plan.rule.is_blocked(-3.0, 0.0)  # forgotten with the empty scan
    assert seen._plan.rule.is_blocked(-3.0, 0.0)  # remembered
    env.close()


@pytest.mark.parametrize("w", [BLOCKED_LINE, CORRIDOR], ids=lambda w: w.id)
def test_reaches_the_goal(w) -> None:
    info, _, _ = drive(w)
    assert info["is_success"] and not info["collision"]


def test_the_memory_is_what_solves_a_hard_world() -> None:
    world = held_out_suite("test-hard")[
        0
    ]  # hard-1200000: memory solves it, the present scan does not
    with_memory, _, _ = drive(world, steps=250)
    scan_only, _, _ = drive(world, remember=False, steps=250)
    assert with_memory["is_success"] and not scan_only["is_success"]


def test_adjacent_hits_closer_than_a_robot_are_joined_and_wider_gaps_are_not() -> None:
    p = planner(reach=5.0)
    p.start(U_TURN)
    # facing +x at the origin: the right and forward rays hit 0.5 m away, 0.71 m apart (< 0.72)
    assert p.observe((0.0, 0.0, 0.0), np.array([0.5, 0.5, 9.0]))
    assert p._fine is not None
    assert p._fine.hits.sum() > 10  # the stretch between them, every half cell
    q = planner(reach=5.0)
    q.start(U_TURN)
    assert q.observe((0.0, 0.0, 0.0), np.array([0.6, 0.6, 9.0]))  # 0.85 m apart: a gap
    assert q._fine is not None and q._fine.hits.sum() == 2


def test_a_reach_that_is_not_positive_is_refused() -> None:
    with pytest.raises(InputError, match="reach"):
        planner(reach=0.0)


@pytest.mark.parametrize("name", ["seen-map", "scan-map"])
def test_eval_runs_the_seen_map_baselines(name: str, tmp_path) -> None:
    out = tmp_path / "metrics.json"
    argv = ["eval", name, "--suite", "test-easy", "--episodes", "2", "--out", str(out)]
    assert main(argv) == 0
    metrics = json.loads(out.read_text())
    assert metrics["policy"] == name and metrics["episodes"] == 2
