import dataclasses
import math

import numpy as np
import pytest

from p3at_mj.cli import main
from p3at_mj.env import NavEnv
from p3at_mj.errors import InputError
from p3at_mj.pursuit import (
    PursuitConfig,
    PursuitPlanner,
    arc_rollouts,
    bottleneck,
    failure_cause,
)
from p3at_mj.worlds import World, WorldConfig
from p3at_mj.worlds.io import save_suite
from p3at_mj.worlds.world import Obstacle


def tuned_env(world: World, range_scale: float = 3.0, env_class: type = NavEnv) -> NavEnv:
    """The tuned env's control period and range scale on one world, no helper, a private model."""
    return env_class(
        world=world,
        control_period=0.2,
        range_scale=range_scale,
        prefetch_worlds=0,
        model_cache="private",
    )


def wall(x0: float, y0: float, x1: float, y1: float) -> Obstacle:
    """An axis-aligned box covering ``[x0, x1] x [y0, y1]``."""
    return Obstacle(
        "box", (x0 + x1) / 2, (y0 + y1) / 2, 0.0, 0.6, ((x1 - x0) / 2, (y1 - y0) / 2), role="wall"
    )


def world(name, arena, obstacles, start, goal) -> World:
    return World(
        id=name,
        seed=0,
        config=WorldConfig(difficulty="easy"),
        arena=arena,
        obstacles=list(obstacles),
        start=start,
        goal=goal,
    )


CORRIDOR = world(
    "corridor",
    (-6.0, -3.0, 6.0, 3.0),
    [wall(-6.0, 0.6, 6.0, 0.8), wall(-6.0, -0.8, 6.0, -0.6)],
    (-5.0, 0.0, 0.0),
    (5.0, 0.0),
)
"""A straight corridor 1.2 m wide between start and goal."""

BLOCKED_LINE = world(
    "obstacle",
    (-6.0, -6.0, 6.0, 6.0),
    [Obstacle("cylinder", 0.0, 0.0, 0.0, 0.6, (1.0,))],
    (-4.0, 0.0, 0.0),
    (4.0, 0.0),
)
"""One obstacle on the straight line from start to goal."""

U_TURN = world(
    "u-turn",
    (-6.0, -4.0, 6.0, 4.0),
    [wall(-6.0, 1.2, 2.5, 1.6)],
    (-3.0, 0.0, 0.0),
    (-3.0, 3.0),
)
"""The goal behind a wall off the left arena wall: drive past its end and come back."""


def drive(w: World, planner_config: PursuitConfig | None = None, steps: int = 400):
    """Run the planner on ``w``; the actions, the positions and the last info."""
    env = NavEnv(world=w, control_period=0.2, prefetch_worlds=0, model_cache="private")
    planner = PursuitPlanner.for_env(env, planner_config)
    env.reset(seed=0)
    actions, info = [], {}
    for _ in range(steps):
        action = planner.act(env)
        actions.append(action)
        _, _, terminated, _, info = env.step(action)
        if terminated:
            break
    path = env.path
    env.close()
    return actions, path, info


@pytest.mark.parametrize("w", [CORRIDOR, BLOCKED_LINE, U_TURN], ids=lambda w: w.id)
def test_reaches_the_goal(w):
    _, path, info = drive(w)
    assert info["is_success"] and not info["collision"]
    assert math.dist(path[-1], w.goal) < 0.5


def test_u_turn_needs_the_map_and_gets_around_the_wall():
    _, path, info = drive(U_TURN)
    assert info["is_success"]
    assert path[:, 0].max() > 2.5  # it went past the wall's end before turning back


def test_pure_pursuit_alone_reaches_the_goal_around_an_obstacle():
    _, _, info = drive(BLOCKED_LINE, PursuitConfig(depth=0))
    assert info["is_success"]


def test_same_world_same_actions():
    a_actions, a_path, _ = drive(U_TURN)
    b_actions, b_path, _ = drive(U_TURN)
    assert a_actions == b_actions
    np.testing.assert_array_equal(a_path, b_path)


BOXED_IN = world(
    "boxed-in",
    (-6.0, -6.0, 6.0, 6.0),
    [
        wall(2.0, -2.0, 2.2, 2.0),
        wall(5.8, -2.0, 6.0, 2.0),
        wall(2.0, 1.8, 6.0, 2.0),
        wall(2.0, -2.0, 6.0, -1.8),
    ],
    (-4.0, 0.0, 0.0),
    (4.0, 0.0),
)
"""The goal inside a closed box: no path."""


def test_a_world_without_a_path_is_a_clear_error():
    env = NavEnv(world=BOXED_IN, control_period=0.2, prefetch_worlds=0, model_cache="private")
    env.reset(seed=0)
    planner = PursuitPlanner.for_env(env)
    with pytest.raises(InputError, match=r"world 'boxed-in': no path .* 0\.360 m"):
        planner.act(env)
    env.close()
    assert bottleneck(BOXED_IN) == 0.0


@pytest.mark.parametrize(
    ("reference_length", "said"),
    [
        (0.0, "world boxed-in has no reference_length"),  # as the generator leaves it
        (8.0, "world 'boxed-in': no path"),  # a hand edit claiming a path: the planner says
    ],
)
def test_eval_map_on_a_world_without_a_path_prints_one_line(
    tmp_path, capsys, reference_length, said
):
    boxed = dataclasses.replace(BOXED_IN, reference_length=reference_length)
    save_suite("boxed", [boxed], tmp_path / "boxed", xml=False, preview=False)
    out = tmp_path / "metrics.json"
    status = main(["eval", "map", "--suite", str(tmp_path / "boxed"), "--out", str(out)])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and not out.exists()
    assert len(err) == 1 and said in err[0], err


def test_bottleneck_is_the_narrowest_pass():
    # the corridor is 1.2 m wide: its centre line keeps 0.6 m from both walls
    assert bottleneck(CORRIDOR) == pytest.approx(0.6, abs=0.06)


@pytest.mark.parametrize(
    ("field", "value"), [("lookahead", 0.0), ("depth", -1), ("inflations", ()), ("detour", 0.5)]
)
def test_bad_settings_name_the_field_and_value(field, value):
    with pytest.raises(InputError, match=f"field '{field}'") as err:
        PursuitConfig(**{field: value})
    assert repr(value) in str(err.value)


def test_inflation_below_the_rule_clearance_is_refused():
    env = NavEnv(world=CORRIDOR, control_period=0.2, prefetch_worlds=0, model_cache="private")
    with pytest.raises(InputError, match=r"clearance of 0\.355"):
        PursuitPlanner.for_env(env, PursuitConfig(inflations=(0.5, 0.3)))
    env.close()


def test_rollouts_follow_the_arcs():
    speeds = np.array([1.0, 1.0])
    rates = np.array([0.0, math.pi / 2])
    seqs = np.array([[0, 0], [1, 1]])
    pts = arc_rollouts(speeds, rates, seqs, (0.0, 0.0, 0.0), 1.0, 2)
    np.testing.assert_allclose(pts[0, -1], [2.0, 0.0], atol=1e-12)
    r = 1.0 / (math.pi / 2)  # a half circle of radius v / omega after 2 s
    np.testing.assert_allclose(pts[1, -1], [0.0, 2 * r], atol=1e-12)
    np.testing.assert_allclose(pts[1, 1], [r, r], atol=1e-12)


@pytest.mark.parametrize(
    ("outcome", "narrowest", "progress", "cause"),
    [
        ("success", 0.2, 0.0, None),
        ("timeout", 0.6, 5.0, "time"),
        ("collision", 0.3, 5.0, "world"),
        ("collision", 0.6, 0.4, "start"),
        ("collision", 0.6, 5.0, "path"),
    ],
)
def test_failure_causes(outcome, narrowest, progress, cause):
    assert failure_cause(outcome, narrowest, 0.355, progress) == cause


def test_progress_reaches_the_path_end_at_the_goal():
    env = NavEnv(world=U_TURN, control_period=0.2, prefetch_worlds=0, model_cache="private")
    planner = PursuitPlanner.for_env(env)
    env.reset(seed=0)
    terminated = False
    while not terminated:
        _, _, terminated, _, _ = env.step(planner.act(env))
    length = planner.plan(U_TURN).arc[-1]
    assert length - 0.6 < planner.progress <= length
    env.close()
