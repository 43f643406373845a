"""EnvActor: the training env in its own process; errors and a dead process are reported."""

import os
import signal

import numpy as np
import pytest

from p3at_mj_train import actor as actor_module
from p3at_mj_train.actor import EnvActor
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.evaluate import make_env
from p3at_mj_train.loop import WorldPool, reset_episode
from p3at_mj_train.runner import InProcessRunner, Reset, Step

CFG = TrainConfig(world_pool=3, difficulty="easy", max_episode_steps=40, apf_rate_start=0.3)


@pytest.mark.parametrize("in_order", [True, False])
def test_steps_match_the_env_in_this_process(monkeypatch, in_order):
    # in_order=False: the protocol of CPUs that may reorder stores, everything through the pipe
    monkeypatch.setattr(actor_module, "STORES_IN_ORDER", in_order)
    env = make_env(CFG, None, shaping=True)
    pool = WorldPool(CFG.world_pool, CFG.difficulty, CFG.seed)
    actor = EnvActor(CFG)
    try:
        here, here_info = reset_episode(env, CFG, pool, 0)
        there = actor.reset(0, recorded=True)
        assert isinstance(there, Reset) and np.array_equal(here, there.obs)
        assert there.world is not None and there.world.id == env.unwrapped.world.id
        assert there.info == here_info
        assert actor.reset(0, recorded=False).world is None
        for i, action in enumerate([0, 3, 3, 1, 4, 0, 2, 2, 0, 0, 1, 3]):
            recorded = i % 2 == 0  # recorded steps come whole through the pipe
            env.r_ate = 0.25 + 0.01 * i
            obs, reward, terminated, truncated, info = env.step(action)
            actor.step_async(action, 0.25 + 0.01 * i, recorded=recorded)
            got = actor.step_wait()
            assert isinstance(got, Step) and np.array_equal(obs, got.obs)
            assert (reward, terminated, truncated) == (got.reward, got.terminated, got.truncated)
            if recorded:
                assert got.pose == env.unwrapped.pose
                assert got.ranges is not None and np.array_equal(got.ranges, env.unwrapped.ranges)
                assert got.info == info
            else:
                assert got.pose is None and got.ranges is None
            if not recorded and in_order:  # the usual step, through the block: what the loop reads
                assert got.info["apf"]["env_reward"] == info["apf"]["env_reward"]
                assert got.info["is_success"] is info["is_success"] is False
                assert got.info["collision"] is info["collision"] is False
            elif not recorded:
                assert got.info == info
            if got.done:
                break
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


def test_both_runners_give_the_same_episodes():
    """The in-process runner and the actor: the same resets, steps and recorded frames."""
    here, there = InProcessRunner(CFG), EnvActor(CFG)
    rng = np.random.default_rng(1)
    try:
        for episode in range(3):
            recorded = episode == 1
            a, b = here.reset(episode, recorded), there.reset(episode, recorded)
            assert np.array_equal(a.obs, b.obs) and a.info == b.info
            assert (a.world is None) is (b.world is None) is (not recorded)
            for step in range(60):
                action, r_ate = int(rng.integers(5)), 0.3 + 0.001 * step
                here.step_async(action, r_ate, recorded)
                there.step_async(action, r_ate, recorded)
                x, y = here.step_wait(), there.step_wait()
                assert np.array_equal(x.obs, y.obs) and x.reward == y.reward
                assert (x.terminated, x.truncated) == (y.terminated, y.truncated)
                assert x.info["apf"]["env_reward"] == y.info["apf"]["env_reward"]
                assert x.pose == y.pose and (x.pose is None) is (not recorded)
                if recorded:
                    assert np.array_equal(x.ranges, y.ranges)
                if x.done:
                    assert x.info == y.info
                    break
    finally:
        here.close()
        there.close()


def test_the_in_process_runner_keeps_step_order():
    runner = InProcessRunner(CFG)
    try:
        runner.reset(0, recorded=False)
        with pytest.raises(RuntimeError, match="without step_async"):
            runner.step_wait()
        runner.step_async(0, None, recorded=False)
        with pytest.raises(RuntimeError, match="twice"):
            runner.step_async(0, None, recorded=False)
        assert runner.step_wait().pose is None
    finally:
        runner.close()
