import math

import gymnasium as gym
import numpy as np
import pytest
from test_pursuit import CORRIDOR, tuned_env

from p3at_mj.continuous import ContinuousNavEnv
from p3at_mj.errors import InputError
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import make_env
from p3at_mj_train.map_memory import HORIZON, MapMemory, with_map_memory
from p3at_mj_train.memory import agent_obs_dim

RAYS = 8  # from straight behind, every 45 degrees: index 4 ahead, 2 right, 6 left, 1 back-right


def corridor_env(rays: int = RAYS) -> MapMemory:
    nav = tuned_env(CORRIDOR)
    return MapMemory(gym.wrappers.TimeLimit(nav, 100), rays)


def test_the_virtual_rays_read_the_walls_its_rays_saw_and_remember_them_behind() -> None:
    env = corridor_env()
    obs, _ = env.reset(seed=0)
    n = env.env.observation_space.shape[0]
    assert obs.shape == (n + RAYS,) and env.observation_space.contains(obs)
    # the corridor's walls are 0.6 m to each side: the side rays read them, as the real rays do
    virtual = obs[n:] * env.reach
    # (a hit is widened by one 0.1 m cell, so the memory reads up to 0.2 m short)
    assert 0.4 <= virtual[2] <= 0.6 and 0.4 <= virtual[6] <= 0.6
    assert virtual[4] == pytest.approx(env.reach)  # ahead: the open corridor
    for _ in range(6):  # straight ahead, about 1 m
        obs, *_ = env.step(0)
    virtual = obs[n:] * env.reach
    # behind to the right, where no real ray looks: the wall it passed, 0.6 / sin(45 deg) away
    behind = 0.6 / math.sin(math.pi / 4)
    assert behind - 0.3 <= virtual[1] <= behind and behind - 0.3 <= virtual[7] <= behind


def test_the_pose_follows_the_actions_nominal_arcs_and_the_memory_forgets() -> None:
    env = corridor_env()
    env.reset(seed=0)
    nav = env.unwrapped
    env.step(1)
    v, w, dt = nav.action_speeds[1], nav.action_yaw_rates[1], nav.dt
    radius = v / w
    x, y, yaw = env.pose
    assert yaw == pytest.approx(w * dt)
    assert (x, y) == pytest.approx((radius * math.sin(w * dt), radius * (1 - math.cos(w * dt))))
    env.decision += HORIZON + 1  # nothing marked within the horizon: every ray reads its reach
    assert np.all(env.virtual_ranges() == 1.0)


def test_no_rays_no_wrapper_and_bad_input_is_refused() -> None:
    plain = make_env(TrainConfig(), CORRIDOR)
    assert with_map_memory(plain, 0) is plain
    with pytest.raises(InputError, match="rays >= 1"):
        MapMemory(plain, 0)
    box = ContinuousNavEnv(world=CORRIDOR, prefetch_worlds=0, model_cache="private")
    with pytest.raises(InputError, match="Box action"):
        MapMemory(box, 4)
    with pytest.raises(InputError, match="map_rays"):
        TrainConfig(map_rays=-1)


def test_the_configured_env_has_the_memory_under_the_history() -> None:
    cfg = TrainConfig(map_rays=RAYS, history=2)
    env = make_env(cfg, CORRIDOR)
    nav_dim = make_env(TrainConfig(), CORRIDOR).observation_space.shape[0]
    assert env.observation_space.shape == (agent_obs_dim(nav_dim, 2, RAYS),)
    assert agent_obs_dim(nav_dim, 2, RAYS) == 2 * (nav_dim + RAYS)


@pytest.mark.slow
def test_a_run_with_map_memory_trains_and_evaluates(tmp_path) -> None:
    from p3at_mj_train.checkpoint import Checkpoint, load_checkpoint
    from p3at_mj_train.evaluate import run_eval
    from p3at_mj_train.loop import train

    cfg = TrainConfig(
        total_steps=300,
        world_pool=2,
        difficulty="easy",
        max_episode_steps=50,
        val_every=150,
        val_worlds=2,
        learning_starts=100,
        buffer_size=1_000,
        batch_size=16,
        hidden=(16,),
        map_rays=RAYS,
    )
    train(cfg, tmp_path / "run", progress=False, actor=False)
    ckpt = Checkpoint.from_dict(load_checkpoint(tmp_path / "run" / "last.pt"))
    nav_dim = make_env(cfg.replace(map_rays=0)).observation_space.shape[0]
    assert ckpt.obs_dim == nav_dim + RAYS
    metrics = run_eval(
        str(tmp_path / "run" / "last.pt"), "test-easy", episodes=2, out=str(tmp_path / "m.json")
    )
    assert metrics["config"]["map_rays"] == RAYS and metrics["episodes"] == 2
