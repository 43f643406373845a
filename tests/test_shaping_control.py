"""The potential-based shaping control (Ng et al. 1999) and the named ablation presets."""

from __future__ import annotations

import numpy as np
import pytest

from p3at_mj.apf import ApfPlanner, ApfShaping
from p3at_mj.env import NavEnv
from p3at_mj.worlds import generate
from p3at_mj_train.config import ABLATIONS, PRESETS, SHAPING_FIELDS, TrainConfig, preset_diff


def drive(gamma: float, r_ate: float = 1.0):
    """One episode of the APF planner in a cluttered world under potential shaping."""
    env = ApfShaping(
        NavEnv(world=generate("medium", 1_100_005)), r_ate=r_ate, mode="potential", gamma=gamma
    )
    nav = env.unwrapped
    planner = ApfPlanner(nav.ray_angles)
    step = nav.speed * nav.dt
    env.reset(seed=0)
    phi0 = -env.planner.potential(nav.ranges, nav.goal_distance) / step
    steps = []
    for _ in range(400):
        phi = -env.planner.potential(nav.ranges, nav.goal_distance) / step
        _, reward, terminated, truncated, info = env.step(planner.act(env))
        after = 0.0 if terminated else -env.planner.potential(nav.ranges, nav.goal_distance) / step
        steps.append((phi, after, reward, info))
        if terminated or truncated:
            break
    return env, phi0, steps, terminated


def test_potential_shaping_telescopes_over_an_episode() -> None:
    env, phi0, steps, terminated = drive(gamma=1.0)
    assert terminated, "the planner should reach the goal or hit something within 400 steps"
    total = sum(info["apf"]["shaping"] for *_, info in steps)
    # with gamma = 1 and Phi = 0 at the end, the shaping sums to -scale * Phi(s_0), whatever
    # was driven in between
    assert total == pytest.approx(-env.scale * phi0, rel=1e-9, abs=1e-9)
    assert phi0 < 0  # the potential of a start away from the goal


def test_potential_shaping_is_added_to_the_reward() -> None:
    env, _, steps, _ = drive(gamma=0.9, r_ate=0.5)
    for phi, after, reward, info in steps:
        shaping = env.scale * (0.9 * after - phi)
        assert info["apf"]["shaping"] == pytest.approx(shaping, rel=1e-9, abs=1e-9)
        # added in full to the unchanged eq. 5 reward (eq. 6 mixes instead)
        assert reward == pytest.approx(info["apf"]["env_reward"] + 0.5 * shaping)


def test_the_potential_grows_near_obstacles_and_with_the_goal_distance() -> None:
    planner = ApfPlanner(np.radians(np.linspace(-90.0, 90.0, 9)))
    far = np.full(9, 10.0)
    near = far.copy()
    near[4] = 0.5
    assert planner.potential(far, 3.0) == pytest.approx(3.0)  # k_att = 1, no hit within rho0
    assert planner.potential(near, 3.0) > planner.potential(far, 3.0)
    assert planner.potential(far, 4.0) > planner.potential(far, 3.0)


def test_ablations_change_one_shaping_field_of_improved() -> None:
    for name, changes in ABLATIONS.items():
        diff = preset_diff(PRESETS["improved"], PRESETS[name])
        assert set(diff) == set(changes) and set(diff) <= SHAPING_FIELDS, name
    assert PRESETS["improved-potential"].apf_mode == "potential"
    with pytest.raises(ValueError, match="apf_mode"):
        TrainConfig(apf_mode="other")
    with pytest.raises(ValueError, match="mode"):
        ApfShaping(NavEnv(world=generate("easy", 1)), mode="other")  # type: ignore[arg-type]


@pytest.mark.parametrize("mode", ["follow", "potential"])
def test_state_terms_asked_before_a_step_are_the_ones_it_would_compute(mode: str) -> None:
    """state_terms() before a step (as the training actor's idle work does) changes nothing."""
    worlds = [generate("easy", 4), generate("easy", 5)]

    def run(prepare: bool) -> list[tuple[float, float]]:
        env = ApfShaping(NavEnv(world=worlds, prefetch_worlds=0), r_ate=0.5, mode=mode)
        rng = np.random.default_rng(1)
        assert not env.started
        with pytest.raises(RuntimeError, match="reset"):
            env.state_terms()  # no state before the first reset
        out = []
        for episode in range(3):
            env.reset(seed=episode)
            for _ in range(20):
                if prepare:
                    p0, phi = env.state_terms()
                    assert env.state_terms() == (p0, phi)  # once per state
                    assert (phi != 0.0) is (mode == "potential")
                _, reward, term, _, info = env.step(int(rng.integers(5)))
                out.append((reward, info["apf"]["deviation"]))
                if term:
                    break
            if prepare:
                env.state_terms()  # asked, then the episode is reset: the reset's state counts
        return out

    assert run(prepare=True) == run(prepare=False)
