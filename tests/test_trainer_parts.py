"""The Trainer's parts one at a time: act, step and learn, end of an episode, validate, save."""

from __future__ import annotations

import csv
import logging
import multiprocessing
from pathlib import Path

import numpy as np
import pytest

from p3at_mj_train import loop
from p3at_mj_train.checkpoint import Checkpoint
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.loop import Trainer

CFG = TrainConfig(
    total_steps=400,
    world_pool=2,
    difficulty="easy",
    max_episode_steps=40,
    val_every=200,
    val_worlds=1,
    learning_starts=50,
    batch_size=8,
    buffer_size=500,
    hidden=(8, 8),
    train_frequency=2,
    target_update_every=50,
    record_every=0,
)


@pytest.fixture
def trainer(tmp_path: Path):
    t = Trainer(CFG, tmp_path / "run", progress=False, actor=False)
    t.setup()
    yield t
    t.close()


def test_step_stores_the_transition_and_learns_when_due(trainer: Trainer) -> None:
    obs, world = trainer.start_episode()
    for k in range(1, CFG.learning_starts + 11):
        updates_before = trainer.agent.updates
        obs, done, info = trainer.step(obs, world)
        assert trainer.c.step == k
        # n-step returns hold the last n - 1 transitions back until the episode ends
        assert k - (CFG.n_step - 1) <= len(trainer.agent.buffer) <= k
        due = k > CFG.learning_starts and k % CFG.train_frequency == 0
        assert trainer.agent.updates == updates_before + int(due)
        if done:
            trainer.end_episode(info)
            obs, world = trainer.start_episode()
    assert trainer.sums.epsilon < CFG.epsilon_start  # the schedule moved with the steps


def test_end_of_episode_validation_and_save(trainer: Trainer) -> None:
    obs, world = trainer.start_episode()
    done, info = False, {}
    while not done:
        obs, done, info = trainer.step(obs, world)
    trainer.end_episode(info)
    trainer.curves.flush()
    with (trainer.out / "curves.csv").open(newline="") as f:
        (row,) = list(csv.DictReader(f))
    assert row["episode"] == "0" and int(row["length"]) == trainer.c.step
    assert trainer.c.episode == 1 and trainer.sums.length == 0

    trainer.validate()
    assert trainer.c.last_val_step == trainer.c.step
    assert (trainer.out / "best.pt").is_file()  # the first validation is the best so far
    trainer.save()
    back = Checkpoint.load_resumable(trainer.out / "last.pt")
    assert back.counters is not None and back.counters.step == trainer.c.step
    assert back.config == CFG


def test_a_failed_setup_stops_the_actor_and_releases_the_log(monkeypatch, tmp_path: Path) -> None:
    def broken(*args: object) -> None:
        raise OSError("disk full")

    monkeypatch.setattr(loop, "_open_train_recorder", broken)
    t = Trainer(CFG, tmp_path / "run", progress=False, actor=True)
    with pytest.raises(OSError, match="disk full"):
        t.setup()
    assert not multiprocessing.active_children()  # the actor process is gone
    assert t.file_log not in logging.getLogger().handlers


def test_a_pool_world_met_again_is_not_compiled_again(monkeypatch) -> None:
    """The training env keeps every pool world's model, more than the shared cache's 64."""
    from p3at_mj import scene
    from p3at_mj_train.envs import training_env, training_pool

    builds: list[str] = []
    build = scene.build_model
    monkeypatch.setattr(scene, "build_model", lambda world: builds.append(world.id) or build(world))
    cfg = TrainConfig(world_pool=70)
    env, pool = training_env(cfg), training_pool(cfg)
    assert pool is not None and pool.size > scene.SHARED_MODELS.capacity
    for _ in range(2):
        for index in range(pool.size):
            env.reset(seed=index, options={"world": pool.world(index)})
    assert len(builds) == len(set(builds)) == pool.size


@pytest.mark.timeout(120)
def test_a_prefetching_pool_hands_out_the_worlds_and_models_it_would_build(monkeypatch) -> None:
    """The helper's worlds are the pool's own, its models drive alike, and none is built twice."""
    from p3at_mj import scene
    from p3at_mj.worlds.io import world_json
    from p3at_mj.worlds.seeds import pool_seed
    from p3at_mj_train.envs import WorldPool, episode_seed, make_env, nav_of, reset_episode

    builds: list[str] = []
    build = scene.build_model
    monkeypatch.setattr(scene, "build_model", lambda world: builds.append(world.id) or build(world))
    cfg = TrainConfig(world_pool=50, difficulty="easy", seed=3)
    pool = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed, prefetch=4)
    plain = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed)
    try:
        pool.ahead([9, 7, 9])
        helper = pool._helper
        assert helper is not None and helper.background
        assert pool.helper_busy()  # a new interpreter: nothing built yet
        assert helper._wanted == [pool_seed(cfg.seed, 9), pool_seed(cfg.seed, 7)]
        assert helper.wait_ready(pool_seed(cfg.seed, 9), timeout=60.0)
        world, model = pool.take(9)
        assert model is not None and world_json(world) == world_json(plain.world(9))
        assert pool.take(9) == (world, None)  # generated now: not asked for again
        assert pool.take(7, analyse=True)[1] is None  # analysed worlds are generated here
        pool.ahead([9, 7])
        assert helper._wanted == [] and not pool.helper_busy()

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
        fresh = [e for e in range(1, 6) if seeds[e] % pool.size not in pool._worlds]
        env = make_env(cfg, models=scene.ModelCache(spares=False))
        reset_episode(env, cfg, pool, 0, analyse=False)
        assert fresh and helper.wait_ready(pool_seed(cfg.seed, seeds[fresh[0]] % pool.size), 60.0)
        builds.clear()
        reset_episode(env, cfg, pool, fresh[0], analyse=False)
        assert builds == []
    finally:
        pool.close()
    assert pool._helper is None and helper._process is None
