"""The Trainer's parts one at a time: act, step and learn, end of an episode, validate, save."""

from __future__ import annotations

import csv
import logging
import multiprocessing
from pathlib import Path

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

    monkeypatch.setattr(loop, "open_train_recorder", broken)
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
