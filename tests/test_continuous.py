import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from p3at_mj import CONTINUOUS_ENV_ID, CONTINUOUS_TUNED_ENV_ID, NAV_ENV_ID, TUNED_ENV_ID
from p3at_mj.continuous import ContinuousNavEnv
from p3at_mj.env import P3AT_TOP_SPEED, P3AT_TOP_YAW_RATE_DEG
from p3at_mj.errors import InputError
from p3at_mj.worlds import World, WorldConfig


def open_world(goal=(9.0, 0.0)) -> World:
    return World(
        id="open",
        seed=0,
        config=WorldConfig(difficulty="easy"),
        arena=(-10.0, -10.0, 10.0, 10.0),
        obstacles=[],
        start=(0.0, 0.0, 0.0),
        goal=goal,
    )


@pytest.fixture(scope="module")
def open_env():
    e = ContinuousNavEnv(world=open_world())
    yield e
    e.close()


@pytest.mark.parametrize("env_id", [CONTINUOUS_ENV_ID, CONTINUOUS_TUNED_ENV_ID])
def test_check_env_passes(env_id):
    e = gym.make(env_id).unwrapped
    check_env(e, skip_render_check=True)
    e.close()


def test_spaces_match_the_discrete_twins_but_the_action():
    for continuous, discrete, extra in (
        (CONTINUOUS_ENV_ID, NAV_ENV_ID, 0),
        (CONTINUOUS_TUNED_ENV_ID, TUNED_ENV_ID, 2),
    ):
        c, d = gym.make(continuous), gym.make(discrete)
        assert c.spec.max_episode_steps == d.spec.max_episode_steps
        assert c.action_space == gym.spaces.Box(-1.0, 1.0, (2,), np.float32)
        assert c.observation_space.shape == (11 + extra,)
        assert c.unwrapped.dt == d.unwrapped.dt
        assert c.unwrapped.range_scale == d.unwrapped.range_scale
        obs_c, info_c = c.reset(seed=5)
        obs_d, info_d = d.reset(seed=5)
        assert info_c["world_id"] == info_d["world_id"]  # the same procedural world
        assert np.array_equal(obs_c[:11], obs_d[:11])  # the same rays, bearing, distance
        if extra:
            low = c.observation_space.low
            assert c.unwrapped.observation_structure["previous_action"] == 2
            assert low[-2] == 0.0 and low[-1] == -1.0
            assert np.array_equal(obs_c[-2:], [0.0, 0.0])  # at rest before the first step
        c.close()
        d.close()


def test_full_straight_command_drives_at_the_top_speed(open_env):
    open_env.reset(seed=0)
    for _ in range(30):
        _, reward, term, _, info = open_env.step(np.array([1.0, 0.0]))
    x0 = open_env.pose[0]
    for _ in range(10):
        open_env.step(np.array([1.0, 0.0]))
    speed = (open_env.pose[0] - x0) / (10 * open_env.dt)
    assert speed == pytest.approx(P3AT_TOP_SPEED, rel=0.03)
    assert open_env.action_speeds[0] == pytest.approx(P3AT_TOP_SPEED, rel=1e-6)
    assert info["command"] == pytest.approx((P3AT_TOP_SPEED, 0.0))
    assert reward == sum(info["reward_terms"].values())
    assert not term


@pytest.mark.parametrize("turn", [0.5, -0.5, 1.0])
def test_the_yaw_rate_follows_the_command_and_its_sign(open_env, turn):
    """The drive inverts the skid-steer model: the turn it asks for is the turn it drives."""
    open_env.reset(seed=0)
    action = np.array([-0.5, turn])  # 0.175 m/s
    for _ in range(10):
        open_env.step(action)
    yaw0 = open_env.pose[2]
    for _ in range(5):
        open_env.step(action)
    rate = ((open_env.pose[2] - yaw0 + math.pi) % (2 * math.pi) - math.pi) / (5 * open_env.dt)
    v, omega = open_env.command(action)
    assert omega == pytest.approx(math.radians(P3AT_TOP_YAW_RATE_DEG) * turn)
    realised = open_env.drive.twist(open_env.drive.wheel_speeds(v, omega))[1]
    assert math.copysign(1.0, rate) == math.copysign(1.0, turn)
    assert rate == pytest.approx(realised, rel=0.03)


def test_commands_beyond_the_box_are_clipped_and_bad_ones_refused(open_env):
    assert open_env.command([3.0, -7.0]) == open_env.command([1.0, -1.0])
    assert open_env.command(np.array([-1.0, 0.0], dtype=np.float32)) == (0.0, 0.0)
    open_env.reset(seed=0)
    for bad in ([0.0, 0.0, 0.0], [np.nan, 0.0], "go", 1, [True, False], [[0.0, 0.0]]):
        with pytest.raises(InputError, match="action must be 2 finite numbers"):
            open_env.step(bad)


def test_previous_command_is_observed_after_the_clip():
    e = gym.make(CONTINUOUS_TUNED_ENV_ID, world=open_world()).unwrapped
    e.reset(seed=0)
    obs, *_ = e.step(np.array([0.0, -2.0]))
    assert obs[-2:] == pytest.approx([0.5, -1.0])
    obs, _ = e.reset(seed=0)
    assert np.array_equal(obs[-2:], [0.0, 0.0])
    e.close()


def test_same_seed_same_trajectory():
    def trace():
        e = gym.make(CONTINUOUS_TUNED_ENV_ID)
        rng = np.random.default_rng(1)
        e.reset(seed=2)
        out = []
        for _ in range(40):
            obs, r, term, trunc, _ = e.step(rng.uniform(-1, 1, 2))
            out.append((obs.tobytes(), r))
            if term or trunc:
                e.reset()
        e.close()
        return out

    assert trace() == trace()


def test_the_steering_arguments_are_refused_by_name():
    with pytest.raises(InputError, match="takes no speed, steering_deg"):
        ContinuousNavEnv(speed=0.5, steering_deg=(0.0,))
    with pytest.raises(InputError, match="max_speed must be positive"):
        ContinuousNavEnv(max_speed=0.0)
    with pytest.raises(InputError, match="max_yaw_rate_deg must be positive"):
        ContinuousNavEnv(max_yaw_rate_deg=math.inf)


def test_driving_into_a_wall_ends_in_a_collision():
    e = ContinuousNavEnv(world=open_world(goal=(-9.0, 0.0)))  # the goal behind, the wall ahead
    e.reset(seed=0)
    for _ in range(400):
        _, reward, term, _, info = e.step(np.array([1.0, 0.0]))
        if term:
            break
    assert info["collision"] and reward == -100
    e.close()


def test_the_command_table_is_the_drive_within_a_small_fraction_of_the_limit(open_env):
    rng = np.random.default_rng(0)
    drive, table = open_env.drive, open_env.commands
    for _ in range(25):
        v, omega = open_env.command(rng.uniform(-1, 1, 2))
        exact = drive.wheel_speeds(v, omega)
        assert np.max(np.abs(table.wheel_speeds(v, omega) - exact)) < 2e-3 * drive.max_wheel_speed
    saturated = table.wheel_speeds(open_env.max_speed, open_env.max_yaw_rate)
    assert np.max(np.abs(saturated)) == pytest.approx(drive.max_wheel_speed, rel=1e-9)
    corners = [table.wheel_speeds(v, w) for v in (0.0, 0.7) for w in (-2.4, 0.0, 2.4)]
    assert all(np.all(np.isfinite(c)) for c in corners)
