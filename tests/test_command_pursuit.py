import json
import math

import numpy as np
import pytest
from test_pursuit import BLOCKED_LINE, U_TURN, tuned_env

from p3at_mj.cli import main
from p3at_mj.command_pursuit import CommandPursuitPlanner
from p3at_mj.continuous import ContinuousNavEnv
from p3at_mj.pursuit import Plan


def continuous_env(world) -> ContinuousNavEnv:
    return tuned_env(world, env_class=ContinuousNavEnv)


def line_plan(x1: float, y1: float) -> Plan:
    path = np.array([[0.0, 0.0], [x1, y1]])
    arc = np.array([0.0, math.hypot(x1, y1)])
    return Plan(path=path, arc=arc, inflation=0.36, rule=None, safe=None)  # type: ignore[arg-type]


def test_pure_pursuit_goes_full_speed_ahead_slows_into_tight_turns_and_spins_toward_behind():
    env = continuous_env(BLOCKED_LINE)
    p = CommandPursuitPlanner.for_env(env)
    v, w = p.ideal_command(line_plan(5.0, 0.0), (0.0, 0.0, 0.0), 0.0)
    assert v == pytest.approx(env.max_speed) and w == pytest.approx(0.0)
    v, w = p.ideal_command(line_plan(0.0, 5.0), (0.0, 0.0, 0.0), 0.0)  # 90 degrees left
    assert v == pytest.approx(env.max_speed) and w / v == pytest.approx(2.0 / p.config.lookahead)
    v, w = p.ideal_command(line_plan(0.0, 0.3), (0.0, 0.0, 0.0), 0.0)  # 0.3 m away: too tight
    assert w == pytest.approx(env.max_yaw_rate) and 0.0 < v < env.max_speed
    assert w / v == pytest.approx(2.0 / 0.3)  # slowed down to the curvature pursuit asks for
    v, w = p.ideal_command(line_plan(-5.0, -0.1), (0.0, 0.0, 0.0), 0.0)  # behind, to the right
    assert v == 0.0 and w == pytest.approx(-env.max_yaw_rate)
    # the candidates' twists are the drive's: the full straight command at its top speed
    assert p.speeds[0] == pytest.approx(env.action_speeds[0])
    assert p.yaw_rates[0] == pytest.approx(0.0, abs=1e-9)
    env.close()


@pytest.mark.parametrize("w", [BLOCKED_LINE, U_TURN], ids=lambda w: w.id)
def test_it_drives_the_continuous_env_to_the_goal(w) -> None:
    env = continuous_env(w)
    p = CommandPursuitPlanner.for_env(env)
    env.reset(seed=0)
    info: dict = {}
    commands = []
    for _ in range(300):
        action = p.act_command(env)
        assert env.action_space.contains(action)
        commands.append(action)
        _, _, terminated, _, info = env.step(action)
        if terminated:
            break
    env.close()
    assert info["is_success"] and not info["collision"]
    assert len({tuple(np.round(c, 3)) for c in commands}) > 5  # not a handful of fixed commands


def test_eval_drives_map_continuous_by_velocity_commands(tmp_path) -> None:
    out = tmp_path / "metrics.json"
    argv = ["eval", "map-continuous", "--suite", "test-easy", "--episodes", "2", "--out", str(out)]
    assert main(argv) == 0
    metrics = json.loads(out.read_text())
    assert (
        metrics["policy"] == "map-continuous" and metrics["aggregate"]["success_rate"]["mean"] == 1
    )
    # the continuous env's top speed is the P3-AT's 0.7 m/s, not the steering actions' 0.8
    for episode in metrics["episode_results"]:
        assert episode["path_length"] / episode["time_to_goal"] < 0.7 + 1e-6
