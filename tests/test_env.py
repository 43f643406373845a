import math

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import p3at_mj  # noqa: F401  (registers P3AT-Nav-v1)
from p3at_mj import TUNED_ENV_ID
from p3at_mj.apf import ApfPlanner, ApfShaping
from p3at_mj.env import PAPER_STEERING_DEG, NavEnv
from p3at_mj.errors import InputError
from p3at_mj.reward import TERM_NAMES, RewardConfig
from p3at_mj.worlds import World, WorldConfig
from p3at_mj.worlds.world import Obstacle
from p3at_mj_train.config import PRESETS, TrainConfig
from p3at_mj_train.envs import make_env


def open_world(goal=(6.0, 0.0), obstacles=(), start=(0.0, 0.0, 0.0)) -> World:
    return World(
        id="open",
        seed=0,
        config=WorldConfig(difficulty="easy"),
        arena=(-5.0, -5.0, 10.0, 5.0),
        obstacles=list(obstacles),
        start=start,
        goal=goal,
    )


@pytest.fixture(scope="module")
def env():
    e = NavEnv()
    yield e
    e.close()


def test_check_env_passes():
    e = gym.make("P3AT-Nav-v1").unwrapped
    check_env(e, skip_render_check=True)


def test_spaces_and_observation_layout(env):
    obs, info = env.reset(seed=3)
    assert env.action_space.n == 5
    assert obs.shape == (11,) and obs.dtype == np.float32
    assert env.observation_space.contains(obs)
    assert np.allclose(np.degrees(env.steering), PAPER_STEERING_DEG)
    layout = env.observation_layout
    assert env.observation_structure == {"ranges": 9, "goal_bearing": 1, "goal_distance": 1}
    assert obs[layout.goal_bearing] == pytest.approx(env.goal_bearing / math.pi, abs=1e-6)
    assert obs[layout.goal_distance] == pytest.approx(env.goal_distance / 10.0, abs=1e-6)
    assert np.array_equal(obs[layout.ranges], np.minimum(env.ranges / 10.0, 1.0).astype(np.float32))
    assert env.observation_space.low[layout.goal_bearing] == -1.0
    assert np.all(np.delete(env.observation_space.low, layout.goal_bearing) == 0.0)
    assert "world_id" in info


def test_reset_is_deterministic_per_seed():
    a, b = NavEnv(), NavEnv()
    actions = np.random.default_rng(0).integers(0, 5, 60)

    def run(e):
        obs, _ = e.reset(seed=11)
        out = [obs]
        for act in actions:
            obs, r, term, trunc, _ = e.step(act)
            out.append(np.append(obs, r))
            if term:
                break
        return e.world.id, np.concatenate(out)

    wa, ta = run(a)
    wb, tb = run(b)
    assert wa == wb
    assert np.array_equal(ta, tb)
    _, tc = run(a)
    assert np.array_equal(ta, tc)
    a.reset(seed=12)
    assert a.world.id != wa


def test_reward_is_sum_of_terms_and_obs_valid(env):
    env.reset(seed=5)
    rng = np.random.default_rng(1)
    for _ in range(300):
        obs, r, term, trunc, info = env.step(int(rng.integers(5)))
        assert set(info["reward_terms"]) == set(TERM_NAMES)
        assert r == pytest.approx(sum(info["reward_terms"].values()))
        assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs)
        if term:
            env.reset()


def test_straight_drive_to_goal_ends_with_success():
    e = NavEnv(world=open_world(goal=(4.0, 0.0)))
    e.reset(seed=0)
    for _ in range(200):
        _, r, term, _, info = e.step(0)
        if term:
            break
    assert info["is_success"] and not info["collision"]
    assert info["reward_terms"]["goal"] == 20
    assert 3.3 < e.path_length < 4.0
    # it drove at about 0.8 m/s
    assert e.path_length / (e.steps * e.dt) == pytest.approx(0.8, rel=0.08)


def test_success_follows_the_goal_distance_not_the_goal_reward():
    e = NavEnv(world=open_world(goal=(4.0, 0.0)), reward=RewardConfig(goal=0.0))
    e.reset(seed=0)
    for _ in range(200):
        _, r, term, _, info = e.step(0)
        if term:
            break
    assert term and info["is_success"] and not info["collision"]
    assert info["distance"] < e.reward_config.d_g
    assert info["reward_terms"]["goal"] == 0.0 and r == 0.0
    assert e.steps < 200


def drive_at_a_wall(height: float) -> tuple[NavEnv, float, dict]:
    """Drive straight at a 0.4 m thick wall 3 m ahead until the episode ends (100 steps at most)."""
    wall = Obstacle(kind="box", x=3.0, y=0.0, yaw=0.0, height=height, size=(0.2, 2.0), role="wall")
    e = NavEnv(world=open_world(goal=(8.0, 0.0), obstacles=[wall]))
    e.reset(seed=0)
    for _ in range(100):
        _, r, term, _, info = e.step(0)
        if term:
            break
    return e, r, info


def test_driving_into_a_wall_is_a_collision():
    e, r, info = drive_at_a_wall(height=0.6)
    assert info["collision"] and not info["is_success"]
    assert r == -100
    x, _, _ = e.pose
    assert x < 3.0 - 0.2  # stopped in front of the wall


def test_an_obstacle_below_the_rays_ends_the_episode_by_contact():
    """A wall lower than the lidar's rays (0.33 m) is felt by the chassis contact sensor alone."""
    e, r, info = drive_at_a_wall(height=0.2)
    assert info["collision"] and r == -100
    assert e.ranges.min() > 4.0  # the rays saw nothing: the contact ended it
    x, _, _ = e.pose
    assert 2.5 < x < 3.0 - 0.2  # the bumper at the wall's face


def test_left_actions_turn_left(env):
    env.reset(seed=2)
    _, _, yaw0 = env.pose
    for _ in range(3):
        env.step(3)  # +45 degrees
    _, _, yaw1 = env.pose
    assert (yaw1 - yaw0 + math.pi) % (2 * math.pi) - math.pi > 0.3


def test_timelimit_truncates():
    e = gym.make("P3AT-Nav-v1", world=open_world(goal=(9.0, 4.0)), max_episode_steps=5)
    e.reset(seed=0)
    trunc = False
    for _ in range(5):
        _, _, term, trunc, _ = e.step(1)
    assert trunc and not term


def test_bad_arguments_raise_clear_errors():
    with pytest.raises(InputError, match="suite_order"):
        NavEnv(suite_order="random")
    with pytest.raises(InputError, match="neither a path nor a shipped suite"):
        NavEnv(world="no-such-suite")
    e = NavEnv(world=open_world())
    e.reset(seed=0)
    with pytest.raises(InputError, match="action"):
        e.step(7)


@pytest.mark.parametrize(
    "action", [2.7, 2.0, "1", True, np.float64(1.0), np.bool_(True), np.array([1]), None, -1, 5]
)
def test_an_action_outside_the_integer_space_is_refused_naming_it(action):
    e = NavEnv(world=open_world())
    e.reset(seed=0)
    with pytest.raises(InputError) as raised:
        e.step(action)
    (line,) = str(raised.value).splitlines()
    assert repr(action) in line and "Discrete(5)" in line
    assert e.steps == 0  # nothing was driven


def test_numpy_integer_actions_drive_as_the_int_does():
    trajectories = []
    for convert in (int, np.int64, np.int32, np.uint8, np.array):
        e = NavEnv(world=open_world())
        obs, _ = e.reset(seed=0)
        rows = [obs]
        for a in (0, 1, 3, 2, 4, 0):
            rows.append(e.step(convert(a))[0])
        trajectories.append(np.stack(rows))
        e.close()
    for other in trajectories[1:]:
        np.testing.assert_array_equal(other, trajectories[0])


def test_reset_drives_one_episode_on_an_option_world_then_goes_back():
    worlds = [open_world(goal=(6.0, 0.0)), open_world(goal=(0.0, 4.0))]
    e = NavEnv(world=worlds)
    assert e.reset(seed=0)[1]["distance"] == pytest.approx(6.0, abs=0.05)
    other = open_world(goal=(3.0, 0.0))
    assert e.reset(options={"world": other})[1]["distance"] == pytest.approx(3.0, abs=0.05)
    assert e.world is other
    assert e.reset()[1]["distance"] == pytest.approx(4.0, abs=0.05)  # the suite goes on


@pytest.mark.parametrize(
    ("options", "named"),
    [
        ({"world": "test-hard"}, "'test-hard'"),
        ({"world": None}, "None"),
        ({"world": open_world(), "difficulty": "hard"}, "'difficulty'"),
        ({"seed": 3}, "'seed'"),
    ],
)
def test_reset_refuses_other_options_in_one_line_naming_them(options, named):
    e = NavEnv(world=open_world())
    with pytest.raises(InputError) as raised:
        e.reset(options=options)
    (line,) = str(raised.value).splitlines()
    assert named in line


def test_observation_options():
    e = NavEnv(observe_distance=False, observe_previous_action=True)
    layout = e.observation_layout
    assert e.observation_structure == {"ranges": 9, "goal_bearing": 1, "previous_action": 5}
    assert layout.goal_distance is None and layout.size == 15
    obs, _ = e.reset(seed=0)
    assert obs.shape == (15,)
    assert np.all(obs[layout.previous_action] == 0)
    obs, *_ = e.step(2)
    previous = obs[layout.previous_action]
    assert previous[2] == 1 and previous.sum() == 1
    assert obs[layout.goal_bearing] == pytest.approx(e.goal_bearing / math.pi, abs=1e-6)


def test_noise_and_latency_options_are_seeded():
    kwargs = dict(range_noise=0.05, range_dropout=0.1, latency_steps=2)
    a, b = NavEnv(**kwargs), NavEnv(**kwargs)
    oa, _ = a.reset(seed=4)
    ob, _ = b.reset(seed=4)
    assert np.array_equal(oa, ob)
    for _ in range(3):
        oa = a.step(0)[0]
        ob = b.step(0)[0]
    assert np.array_equal(oa, ob)


def test_noise_changes_the_ranges_and_latency_delays_them():
    world = open_world(goal=(8.0, 0.0))
    clean = NavEnv(world=world)
    noisy = NavEnv(world=world, range_noise=0.05)
    late = NavEnv(world=world, latency_steps=2)
    c0, _ = clean.reset(seed=0)
    n0, _ = noisy.reset(seed=0)
    l0, _ = late.reset(seed=0)
    rays = clean.observation_layout.ranges
    assert not np.array_equal(c0[rays], n0[rays]) and np.allclose(c0[rays], n0[rays], atol=0.05)
    assert np.array_equal(l0, c0)
    clean_obs = [clean.step(0)[0] for _ in range(3)]
    late_obs = [late.step(0)[0] for _ in range(3)]
    assert np.array_equal(late_obs[1], c0)  # two control periods late
    assert np.array_equal(late_obs[2], clean_obs[0])


def test_bearing_and_side_ray_geometry():
    block = Obstacle(kind="box", x=0.0, y=-1.5, yaw=0.0, height=0.6, size=(2.0, 0.2))
    e = NavEnv(world=open_world(goal=(0.0, 4.0), obstacles=[block]))
    obs, _ = e.reset(seed=0)
    ranges, bearing = e.observation_layout.ranges, e.observation_layout.goal_bearing
    assert obs[bearing] == pytest.approx(0.5, abs=0.01)  # goal straight left: beta = +pi/2
    assert e.ranges[0] == pytest.approx(1.3, abs=0.03)  # the -90 degree ray sees the box
    assert obs[ranges][0] == pytest.approx(e.ranges[0] / 10.0, rel=1e-5)
    assert e.ranges[8] > 4.0  # nothing close on the left


def test_apf_shaping_changes_only_the_reward():
    plain = NavEnv(world=open_world())
    shaped = ApfShaping(NavEnv(world=open_world()), r_ate=0.5)
    o1, _ = plain.reset(seed=0)
    o2, _ = shaped.reset(seed=0)
    for a in [0, 1, 3, 2, 0, 4]:
        o1, r1, t1, _, i1 = plain.step(a)
        o2, r2, t2, _, i2 = shaped.step(a)
        assert np.array_equal(o1, o2) and t1 == t2
        assert i2["apf"]["env_reward"] == r1
        assert r2 == pytest.approx(0.5 * i2["apf"]["shaping"] + 0.5 * r1)
    assert i1["reward_terms"] == i2["reward_terms"]


def test_apf_follow_term_peaks_when_following_the_field():
    shaped = ApfShaping(NavEnv(world=open_world(goal=(8.0, 0.0))), r_ate=1.0)
    shaped.reset(seed=0)
    _, r_follow, *_ = shaped.step(0)  # the field points straight at the goal
    shaped.reset(seed=0)
    _, r_turn, *_ = shaped.step(4)
    assert r_follow > r_turn
    literal = ApfShaping(NavEnv(world=open_world(goal=(8.0, 0.0))), r_ate=1.0, mode="literal")
    literal.reset(seed=0)
    _, l_follow, *_ = literal.step(0)
    literal.reset(seed=0)
    _, l_turn, *_ = literal.step(4)
    assert l_turn > l_follow  # as printed, eq. 6 rewards leaving the APF's way


def test_apf_planner_avoids_an_obstacle_and_reaches_the_goal():
    block = Obstacle(kind="cylinder", x=3.0, y=0.1, yaw=0.0, height=0.6, size=(0.5,))
    e = NavEnv(world=open_world(goal=(7.0, 0.0), obstacles=[block]))
    planner = ApfPlanner(e.ray_angles)
    e.reset(seed=0)
    for _ in range(300):
        _, _, term, _, info = e.step(planner.act(e))
        if term:
            break
    assert info["is_success"]


def test_rgb_render_topdown_and_chase():
    for cam in ("topdown", "chase"):
        e = NavEnv(
            world=open_world(), render_mode="rgb_array", render_camera=cam, render_size=(64, 80)
        )
        e.reset(seed=0)
        frame = e.render()
        assert frame.shape == (64, 80, 3) and frame.dtype == np.uint8
        assert frame.std() > 1.0  # not a blank image
        e.close()


def test_vector_env_steps_and_resets():
    from p3at_mj.env import make_vector_env

    venv = make_vector_env(2, vectorization_mode="sync", world=open_world(goal=(2.0, 0.0)))
    obs, _ = venv.reset(seed=0)
    assert obs.shape == (2, 11)
    ended = False
    for _ in range(50):
        obs, r, term, trunc, info = venv.step(np.array([0, 0]))
        assert obs.shape == (2, 11) and r.shape == (2,)
        if term.any():
            ended = True
            assert info["_final_obs"].all() and "final_obs" in info
            assert r[0] == pytest.approx(20.0)
            break
    venv.close()
    assert ended


def test_batched_vector_env_matches_single_envs():
    from p3at_mj.env import make_vector_env

    world = open_world(goal=(3.0, 0.0))
    venv = make_vector_env(3, vectorization_mode="batched", workers=2, world=world)
    obs, _ = venv.reset(seed=0)
    single = NavEnv(world=world)
    first, _ = single.reset(seed=0)
    assert np.array_equal(obs[1], first)
    ended = False
    for _ in range(60):
        obs, r, term, trunc, info = venv.step(np.zeros(3, dtype=int))
        if term.any():
            ended = True
            assert info["_final_obs"].all() and info["is_success"].all()
            assert np.array_equal(obs[0], first)  # restarted in the same step
            assert info["episode_length"][0] > 0 and info["world_id"][0] == "open"
            break
    venv.close()
    assert ended


def test_apf_baseline_reaches_the_goal_on_easy_worlds():
    e = NavEnv(world="test-easy")
    planner = ApfPlanner(e.ray_angles)
    successes = 0
    for i in range(10):
        e.reset(seed=i)
        for _ in range(500):
            _, _, term, _, info = e.step(planner.act(e))
            if term:
                break
        successes += info["is_success"]
    assert successes >= 9


def test_range_scale_spreads_the_near_field():
    wall = Obstacle(kind="box", x=2.0, y=0.0, yaw=0.0, height=0.6, size=(0.1, 3.0), role="wall")
    world = open_world(goal=(8.0, 0.0), obstacles=[wall])
    paper, near = NavEnv(world=world), NavEnv(world=world, range_scale=3.0)
    o1, _ = paper.reset(seed=0)
    o2, _ = near.reset(seed=0)
    front = paper.ranges[4]
    assert 1.5 < front < 2.0
    assert o1[4] == pytest.approx(front / 10.0, rel=1e-5)
    assert o2[4] == pytest.approx(front / 3.0, rel=1e-5)
    assert o2[0] == 1.0  # the side ray sees the arena wall 5 m away: clipped
    with pytest.raises(InputError, match="range_scale"):
        NavEnv(range_scale=0.0)


def test_batched_vector_env_reports_worker_errors():
    from p3at_mj.env import make_vector_env

    venv = make_vector_env(2, vectorization_mode="batched", workers=2, world=open_world())
    venv.reset(seed=0)
    with pytest.raises(RuntimeError, match="action must be in"):
        venv.step(np.array([0, 9]))
    venv.close()


def test_the_tuned_id_is_the_env_the_default_presets_train_in():

    for cfg in (TrainConfig(), PRESETS["classic"]):
        ours = make_env(cfg)
        theirs = gym.make(TUNED_ENV_ID)
        assert theirs.spec.max_episode_steps == cfg.max_episode_steps
        assert theirs.observation_space == ours.observation_space
        a, _ = ours.reset(seed=5)
        b, _ = theirs.reset(seed=5)
        assert np.array_equal(a, b)
        for action in [0, 1, 3, 2, 4] * 4:
            got, want = theirs.step(action), ours.step(action)
            assert np.array_equal(got[0], want[0]) and got[1:4] == want[1:4]
        assert ours.unwrapped.dt == theirs.unwrapped.dt == cfg.control_period
        ours.close()
        theirs.close()
