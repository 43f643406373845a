"""The training actor's idle work: the idle-priority world helper, the sleeping learner."""

from __future__ import annotations

import os

import numpy as np
import pytest

from p3at_mj_train.actor import EnvActor
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import episode_seed
from p3at_mj_train.idle_work import IdlePrefetcher

CFG = TrainConfig(world_pool=3, difficulty="easy", max_episode_steps=40, apf_rate_start=0.3)


@pytest.mark.timeout(120)
def test_the_helper_runs_at_idle_priority_and_is_not_waited_for() -> None:
    from p3at_mj.worlds import config_for, generate

    pf = IdlePrefetcher(config_for("easy"))
    try:
        pf.want([41])
        assert pf.wait_ready(41, timeout=60.0)
        if hasattr(os, "sched_getscheduler") and hasattr(os, "SCHED_IDLE"):
            assert os.sched_getscheduler(pf._process.pid) == os.SCHED_IDLE
        world, model = pf.take(41)
        assert world == generate("easy", 41, analyse=False)
        with pf._lock:
            pf._building = 99  # in the making: the client builds it itself rather than wait
        assert pf.take(99) is None
    finally:
        pf.close()


def test_the_learner_sleeps_only_while_pool_worlds_lie_ahead_to_build():
    """A 3-world pool: worlds to build at first (sleep), none once all three are met (watch).

    The first reply comes long before the helper, a new interpreter, has built anything.
    """
    actor = EnvActor(CFG)
    try:
        seen, sleeps = set(), []
        for episode in range(12):
            actor.reset(episode, recorded=False)
            seen.add(episode_seed(CFG.seed, episode) % CFG.world_pool)
            actor.step_async(0, 0.3, recorded=False)
            sleeps.append((len(seen), actor._peer.waiter._sleeping))  # as chosen for this step
            actor.step_wait()  # a step either way gets its own reply
        assert sleeps[0] == (1, True)
        assert len(seen) == 3 and all(not sleep for n, sleep in sleeps if n == 3)
    finally:
        actor.close()


@pytest.mark.timeout(120)
def test_the_actor_steps_alike_with_and_without_idle_work() -> None:
    """The same episodes either way; every reply the learner slept for was posted once."""
    actions = [0, 3, 3, 1, 4, 0, 2, 2, 0, 0, 1, 3] * 8
    runs = []
    for idle_work in (True, False):
        actor = EnvActor(CFG, idle_work=idle_work)
        try:
            steps = []
            for episode in range(3):
                steps.append(actor.reset(episode, recorded=False).obs)
                for i, action in enumerate(actions):
                    actor.step_async(action, 0.3, recorded=i % 7 == 0)
                    got = actor.step_wait()
                    steps.append((got.obs, got.reward, got.done))
                    if got.done:
                        break
            waiter = actor._peer.waiter
            assert (waiter is not None) is idle_work
            if waiter is not None:
                assert waiter._wake.get_value() == 0
            runs.append(steps)
        finally:
            actor.close()
    with_work, without = runs
    assert len(with_work) == len(without) > 3
    for a, b in zip(with_work, without, strict=True):
        if isinstance(a, tuple):
            np.testing.assert_array_equal(a[0], b[0])
            assert a[1:] == b[1:]
        else:
            np.testing.assert_array_equal(a, b)


@pytest.mark.timeout(120)
def test_a_prefetching_pool_hands_out_the_worlds_and_models_it_would_build(monkeypatch) -> None:
    """The helper's worlds are the pool's own, its models drive alike, and none is built twice."""
    from p3at_mj import scene
    from p3at_mj.worlds.io import world_json
    from p3at_mj.worlds.seeds import pool_seed
    from p3at_mj_train.envs import WorldPool, episode_seed, make_env, nav_of, reset_episode
    from p3at_mj_train.idle_work import PoolPrefetch

    builds: list[str] = []
    build = scene.build_model
    monkeypatch.setattr(scene, "build_model", lambda world: builds.append(world.id) or build(world))
    cfg = TrainConfig(world_pool=50, difficulty="easy", seed=3)
    pool = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed)
    prefetch = pool.prebuilder = PoolPrefetch(pool, depth=4)
    plain = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed)
    try:
        prefetch.ahead([9, 7, 9])
        helper = prefetch.helper
        assert helper is not None and helper.wait_s == 0  # its worlds are never waited for
        assert prefetch.busy()  # a new interpreter: nothing built yet
        assert helper._wanted == [pool_seed(cfg.seed, 9), pool_seed(cfg.seed, 7)]
        assert helper.wait_ready(pool_seed(cfg.seed, 9), timeout=60.0)
        world, model = pool.take(9)
        assert model is not None and world_json(world) == world_json(plain.world(9))
        assert pool.take(9) == (world, None)  # generated now: not asked for again
        assert pool.take(7, analyse=True)[1] is None  # analysed worlds are generated here
        prefetch.ahead([9, 7])
        assert helper._wanted == [] and not prefetch.busy()

        def drive(env) -> list[np.ndarray]:
            rng = np.random.default_rng(0)
            out = [env.reset(seed=5, options={"world": world})[0]]
            out += [env.step(int(rng.integers(5)))[0] for _ in range(30)]
            return out

        helped, compiled = make_env(cfg, models=scene.ModelCache()), make_env(cfg)
        nav_of(helped).add_model(world, model)
        builds.clear()
        for a, b in zip(drive(helped), drive(compiled), strict=True):
            np.testing.assert_array_equal(a, b)
        assert builds == [world.id]  # the compiled env's; the helped one bound the helper's model

        # through reset_episode: an episode's fresh world comes from the helper when it is ready
        seeds = {e: episode_seed(cfg.seed, e) for e in range(6)}
        fresh = [e for e in range(1, 6) if not pool.generated(seeds[e] % pool.size)]
        env = make_env(cfg, models=scene.ModelCache(spares=False))
        reset_episode(env, cfg, pool, 0, analyse=False)
        assert fresh and helper.wait_ready(pool_seed(cfg.seed, seeds[fresh[0]] % pool.size), 60.0)
        builds.clear()
        reset_episode(env, cfg, pool, fresh[0], analyse=False)
        assert builds == []
    finally:
        pool.close()
    assert pool.prebuilder is None and prefetch.helper is None and helper._process is None
