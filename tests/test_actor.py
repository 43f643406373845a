"""EnvActor: the training env in its own process; errors and a dead process are reported."""

import os
import signal

import numpy as np
import pytest

from train.actor import EnvActor
from train.config import TrainConfig
from train.evaluate import make_env
from train.loop import WorldPool, reset_episode

CFG = TrainConfig(world_pool=3, difficulty="easy", max_episode_steps=40, apf_rate_start=0.3)


def test_steps_match_the_env_in_this_process():
    env = make_env(CFG, None, shaping=True)
    pool = WorldPool(CFG.world_pool, CFG.difficulty, CFG.seed)
    actor = EnvActor(CFG)
    try:
        here, _ = reset_episode(env, CFG, pool, 0)
        there, info = actor.reset(0, recorded=True)
        assert np.array_equal(here, there) and info["world"].id == env.unwrapped.world.id
        for action in [0, 3, 3, 1, 4, 0, 2, 2]:
            env.r_ate = 0.25
            want = env.step(action)
            actor.step_async(action, 0.25, recorded=True)
            got = actor.step_wait()
            assert np.array_equal(want[0], got[0]) and want[1:4] == got[1:4]
            assert got[4].pop("pose") == env.unwrapped.pose
            assert np.array_equal(got[4].pop("ranges"), env.unwrapped.ranges)
            assert got[4] == want[4]
    finally:
        actor.close()


def test_an_env_error_is_raised_here():
    actor = EnvActor(CFG)
    try:
        actor.reset(0, recorded=False)
        actor.step_async(9, None, recorded=False)
        with pytest.raises(RuntimeError, match="training env failed: InputError: action must be"):
            actor.step_wait()
        with pytest.raises(RuntimeError, match="without step_async"):
            actor.step_wait()
    finally:
        actor.close()


@pytest.mark.timeout(60)
def test_a_dead_actor_is_reported_not_waited_for():
    actor = EnvActor(CFG)
    try:
        actor.reset(0, recorded=False)
        os.kill(actor._proc.pid, signal.SIGKILL)
        actor._proc.join(timeout=10)
        with pytest.raises(RuntimeError, match="died"):
            actor.step_async(0, None, recorded=False)
            actor.step_wait()
    finally:
        actor.close()
