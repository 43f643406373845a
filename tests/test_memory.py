"""The agent's memory: ObservationHistory, and a configuration's envs with and without it."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from p3at_mj.errors import InputError
from p3at_mj.worlds import generate
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import make_env
from p3at_mj_train.memory import ObservationHistory, agent_obs_dim, with_history


class Counter(gym.Env):
    """A one-number env whose observation counts the steps since the reset (from 10 * seed)."""

    observation_space = gym.spaces.Box(-1e6, 1e6, (1,), dtype=np.float32)
    action_space = gym.spaces.Discrete(2)

    def reset(self, *, seed=None, options=None):
        self.value = 10.0 * (seed or 0)
        return np.array([self.value], dtype=np.float32), {}

    def step(self, action):
        self.value += 1.0
        return np.array([self.value], dtype=np.float32), 0.0, False, False, {}


def test_history_shows_the_newest_first_stride_apart_and_forgets_at_reset() -> None:
    env = ObservationHistory(Counter(), frames=3, stride=2)
    assert env.observation_space.shape == (3,)
    obs, _ = env.reset(seed=1)
    np.testing.assert_array_equal(obs, [10, 10, 10])  # earlier slots hold the first observation
    seen = [env.step(0)[0] for _ in range(5)]
    np.testing.assert_array_equal(seen[0], [11, 10, 10])
    np.testing.assert_array_equal(seen[1], [12, 10, 10])
    np.testing.assert_array_equal(seen[3], [14, 12, 10])
    np.testing.assert_array_equal(seen[4], [15, 13, 11])
    obs, _ = env.reset(seed=3)
    np.testing.assert_array_equal(obs, [30, 30, 30])  # nothing of the last episode


def test_one_frame_is_no_wrapper_and_bad_sizes_are_refused() -> None:
    base = Counter()
    assert with_history(base, 1) is base
    assert agent_obs_dim(14, 4) == 56 and agent_obs_dim(14, 1) == 14
    with pytest.raises(InputError, match="frames >= 1"):
        ObservationHistory(base, 0)
    with pytest.raises(InputError, match="stride"):
        ObservationHistory(base, 2, 0)
    with pytest.raises(InputError, match="history"):
        TrainConfig(history=0)


def test_configured_env_stacks_the_nav_observation_under_the_shaping() -> None:
    world = generate("easy", 500_001)
    plain = make_env(TrainConfig(), world, shaping=True)
    mem = make_env(TrainConfig(history=4, history_stride=2), world, shaping=True)
    n = plain.observation_space.shape[0]
    assert mem.observation_space.shape == (agent_obs_dim(n, 4),)
    a, _ = plain.reset(seed=5)
    b, _ = mem.reset(seed=5)
    np.testing.assert_array_equal(b, np.tile(a, 4))
    for action in (0, 2, 4, 2, 1):
        a, ra, *_ = plain.step(action)
        b, rb, *_ = mem.step(action)
        np.testing.assert_array_equal(b[:n], a)  # the env's own observation, unchanged
        assert ra == rb  # the shaping sees the same state
    assert not np.array_equal(b[n : 2 * n], b[:n])


@pytest.mark.slow
def test_a_run_with_memory_is_the_same_over_the_process_line_and_evaluates(tmp_path) -> None:
    import csv

    from p3at_mj_train.checkpoint import Checkpoint, load_checkpoint
    from p3at_mj_train.evaluate import run_eval
    from p3at_mj_train.loop import train

    cfg = TrainConfig(
        total_steps=400,
        world_pool=2,
        difficulty="easy",
        max_episode_steps=50,
        val_every=200,
        val_worlds=2,
        learning_starts=100,
        buffer_size=1_000,
        batch_size=16,
        hidden=(16,),
        history=3,
        history_stride=2,
    )
    train(cfg, tmp_path / "one", progress=False, actor=False)
    train(cfg, tmp_path / "two", progress=False, actor=True)

    def curve(run: str) -> list[dict[str, str]]:
        with (tmp_path / run / "curves.csv").open(newline="") as f:
            return [{k: v for k, v in r.items() if "wall" not in k} for r in csv.DictReader(f)]

    assert curve("one") == curve("two")
    ckpt = Checkpoint.from_dict(load_checkpoint(tmp_path / "one" / "last.pt"))
    nav_dim = make_env(cfg.replace(history=1)).observation_space.shape[0]
    assert ckpt.obs_dim == agent_obs_dim(nav_dim, 3)
    metrics = run_eval(
        str(tmp_path / "one" / "last.pt"), "test-easy", episodes=2, out=str(tmp_path / "m.json")
    )
    assert metrics["config"]["history"] == 3 and metrics["episodes"] == 2


def test_the_memory_preset_and_its_ablations() -> None:
    from p3at_mj_train.config import MEMORY_ABLATIONS, PRESETS, preset_diff

    memory = PRESETS["memory"]
    assert preset_diff(PRESETS["improved"], memory).keys() == {
        "difficulty",
        "history",
        "history_stride",
        "dueling",
        "hidden",
    }
    assert memory.history > 1 and memory.dueling and memory.difficulty == "hard"
    for name, changes in MEMORY_ABLATIONS.items():
        diff = preset_diff(memory, PRESETS[name])
        assert diff.keys() == {k for k, v in changes.items() if getattr(memory, k) != v}
        assert all(getattr(PRESETS["improved"], k) == v for k, v in changes.items())


def test_the_strong_preset_and_its_ablations() -> None:
    from p3at_mj_train.config import PRESETS, STRONG_ABLATIONS, preset_diff

    strong, improved = PRESETS["strong"], PRESETS["improved"]
    assert preset_diff(improved, strong).keys() == {
        "difficulty",
        "dueling",
        "hidden",
        "total_steps",
        "val_every",
    }
    assert strong.history == 1 and strong.dueling and strong.difficulty == "hard"
    assert preset_diff(PRESETS["memory-no-history"], strong).keys() == {"total_steps", "val_every"}
    for name, changes in STRONG_ABLATIONS.items():
        diff = preset_diff(strong, PRESETS[name])
        assert diff.keys() == set(changes) and len(changes) == 1
        key, value = next(iter(changes.items()))
        assert getattr(improved, key) == value or (key == "apf_rate_start" and value == 0.0)
