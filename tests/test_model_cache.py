"""The process's model cache: shared models, handed-on data, and trajectories left unchanged."""

import dataclasses

import numpy as np
import pytest

from p3at_mj.env import NavEnv
from p3at_mj.errors import InputError
from p3at_mj.scene import SHARED_MODELS, ModelCache
from p3at_mj.worlds import load_suite
from p3at_mj.worlds.world import Obstacle


@pytest.fixture(scope="module")
def worlds():
    return list(load_suite("test-easy"))[:2]


def rollout(env, world, steps=80):
    obs, _ = env.reset(seed=3, options={"world": world})
    out = [obs]
    actions = np.random.default_rng(7).integers(0, 5, steps)
    for a in actions:
        obs, reward, term, _, _ = env.step(a)
        out.append(np.append(obs, reward))
        if term:
            break
    return np.concatenate(out)


def test_envs_on_one_world_share_its_model_and_hand_on_their_data(worlds):
    cache = ModelCache()
    a = NavEnv(world=worlds, model_cache=cache)
    b = NavEnv(world=worlds, model_cache=cache)
    assert a.model is b.model and a.data is not b.data
    assert len(cache) == 1
    first_data = a.data
    a.reset(options={"world": worlds[1]})  # a moves on and leaves world 0's data behind
    assert len(cache) == 2
    c = NavEnv(world=worlds, model_cache=cache)
    assert c.data is first_data


def test_a_handed_on_data_drives_exactly_like_a_fresh_one(worlds):
    cache = ModelCache()
    used = NavEnv(world=worlds, model_cache=cache)
    rollout(used, worlds[0], steps=150)  # leaves contacts, warm start and rays behind
    assert used.data.time > 0
    old = used.data
    used.reset(options={"world": worlds[1]})
    heir = NavEnv(world=worlds, model_cache=cache)
    fresh = NavEnv(world=worlds, model_cache="private")
    assert heir.data is old
    assert np.array_equal(rollout(heir, worlds[0]), rollout(fresh, worlds[0]))


def test_worlds_are_told_apart_by_content_not_id(worlds):
    cache = ModelCache()
    block = Obstacle(kind="box", x=1.0, y=1.0, yaw=0.0, height=0.5, size=(0.3, 0.3))
    twin = dataclasses.replace(worlds[0], obstacles=[*worlds[0].obstacles, block])
    assert twin.id == worlds[0].id
    a = NavEnv(world=worlds[0], model_cache=cache)
    b = NavEnv(world=twin, model_cache=cache)
    assert a.model is not b.model and b.model.ngeom == a.model.ngeom + 1
    # the control period is part of the key: the rays' sensor interval lives in the model
    c = NavEnv(world=worlds[0], model_cache=cache, control_period=0.2)
    assert c.model is not a.model and len(cache) == 3


def test_an_env_with_its_own_cache_shares_nothing(worlds):
    a = NavEnv(world=worlds[0])
    b = NavEnv(world=worlds[0], model_cache="private")
    assert a.model is not b.model
    b.model.geom_friction[:] *= 0.5  # randomising b's physics leaves a's alone
    assert not np.array_equal(a.model.geom_friction, b.model.geom_friction)


def test_a_cache_without_spares_keeps_models_but_not_data(worlds):
    cache = ModelCache(spares=False)
    env = NavEnv(world=worlds, model_cache=cache)
    first_model, first_data = env.model, env.data
    env.reset(options={"world": worlds[1]})
    env.reset(options={"world": worlds[0]})  # back: the same model, a new data
    assert len(cache) == 2
    assert env.model is first_model and env.data is not first_data
    assert np.array_equal(rollout(env, worlds[0]), rollout(NavEnv(world=worlds[0]), worlds[0]))


def test_the_cache_keeps_at_most_its_capacity(worlds):
    cache = ModelCache(capacity=1)
    env = NavEnv(world=worlds, model_cache=cache)
    env.reset(options={"world": worlds[1]})
    assert len(cache) == 1
    with pytest.raises(ValueError, match="capacity"):
        ModelCache(capacity=0)


def episodes(env, prepare, count=3):
    """Observations and world ids over ``count`` short episodes of random actions."""
    rng = np.random.default_rng(0)
    out, hits = [env.reset(seed=5)[0]], 0
    for _ in range(count):
        for _ in range(40):
            obs, _, term, _, _ = env.step(rng.integers(0, 5))
            out.append(obs)
            if term:
                break
        ready = env._prepared[1] if prepare and env.prepare_next_world() else None
        out.append(env.reset()[0])
        hits += env.world is ready
        out.append(env.world.id)
    return out, hits


def test_a_prepared_world_is_the_one_the_reset_would_draw():
    with_prep, hits = episodes(NavEnv(), prepare=True)
    without, _ = episodes(NavEnv(), prepare=False)
    assert hits == 3  # every reset used the world prepared for it
    assert len(with_prep) == len(without)
    for a, b in zip(with_prep, without, strict=True):
        assert a == b if isinstance(a, str) else np.array_equal(a, b)


def test_a_reseeded_reset_ignores_the_prepared_world():
    env, plain = NavEnv(), NavEnv()
    env.reset(seed=1)
    assert env.prepare_next_world() and not env.prepare_next_world()  # one at a time
    obs, _ = env.reset(seed=2)
    want, _ = plain.reset(seed=2)
    assert np.array_equal(obs, want) and env.world.id == plain.world.id
    # nothing to prepare for suites, or when noise draws from np_random during the episode
    assert not NavEnv(world="test-easy").prepare_next_world()
    assert not NavEnv(range_noise=0.01).prepare_next_world()


def test_model_cache_is_named_shared_or_private(worlds):
    mine, yours = (NavEnv(world=worlds[0], model_cache="private") for _ in range(2))
    assert mine._models is not yours._models and SHARED_MODELS not in (mine._models, yours._models)
    assert NavEnv(world=worlds[0])._models is SHARED_MODELS
    with pytest.raises(InputError, match="model_cache"):
        NavEnv(world=worlds[0], model_cache=None)
    with pytest.raises(InputError, match="model_cache"):
        NavEnv(world=worlds[0], model_cache="global")
