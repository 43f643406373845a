"""BatchedNavEnv: the same results as single envs, whichever way the processes hand over."""

import os
import signal

import gymnasium as gym
import numpy as np
import pytest

import p3at_mj  # noqa: F401  (registers P3AT-Nav-v1)
from p3at_mj import vector
from p3at_mj.errors import InputError
from p3at_mj.vector import BatchedNavEnv
from p3at_mj.worlds import World, WorldConfig, load_suite


@pytest.fixture(scope="module")
def worlds():
    return list(load_suite("test-easy"))[:3]


def single_rollout(worlds, n, steps, actions):
    """What n separate envs give for the same actions, reset by hand when an episode ends."""
    envs = [gym.make("P3AT-Nav-v1", world=worlds) for _ in range(n)]
    obs = np.stack([e.reset(seed=i)[0] for i, e in enumerate(envs)])
    out = [obs]
    for t in range(steps):
        row, ends = [], {}
        for i, e in enumerate(envs):
            o, _, term, trunc, info = e.step(actions[t, i])
            if term or trunc:
                ends[i] = info["world_id"]
                o, _ = e.reset()
            row.append(o)
        out.append((np.stack(row), ends))
    return out


@pytest.mark.parametrize(
    ("workers", "spin_s", "in_order", "suite"),
    [
        (2, 0.005, True, True),
        (3, 0.0, True, True),
        (2, 0.005, False, True),
        (2, 0.005, True, False),
    ],
)
def test_batched_steps_match_single_envs(worlds, monkeypatch, workers, spin_s, in_order, suite):
    # in_order=False is the protocol of machines that may reorder stores: all through the pipe.
    # suite=False: fresh procedural worlds, which the processes prepare while they wait.
    monkeypatch.setattr(vector, "STORES_IN_ORDER", in_order)
    worlds = worlds if suite else None
    n, steps = 5, 60
    actions = np.random.default_rng(1).integers(0, 5, (steps, n))
    expected = single_rollout(worlds, n, steps, actions)
    venv = BatchedNavEnv(n, workers=workers, spin_s=spin_s, world=worlds)
    try:
        obs, _ = venv.reset(seed=0)
        assert np.array_equal(obs, expected[0])
        ended = 0
        for t in range(steps):
            obs, _, term, trunc, info = venv.step(actions[t])
            want_obs, want_ends = expected[t + 1]
            assert np.array_equal(obs, want_obs)
            assert info["world_id"] == want_ends
            assert set(np.flatnonzero(term | trunc)) == set(want_ends)
            ended += len(want_ends)
        assert ended > 0  # the comparison covered episode ends and restarts
    finally:
        venv.close()


def test_world_ids_too_long_for_the_block_still_arrive():
    long_id = "w" * (vector.WORLD_ID_BYTES + 20)
    world = World(
        id=long_id,
        seed=0,
        config=WorldConfig(difficulty="easy"),
        arena=(-5.0, -5.0, 10.0, 5.0),
        obstacles=[],
        start=(0.0, 0.0, 0.0),
        goal=(2.0, 0.0),
    )
    venv = BatchedNavEnv(2, workers=2, world=world)
    try:
        venv.reset(seed=0)
        for _ in range(100):
            _, _, term, _, info = venv.step(np.zeros(2, dtype=int))  # straight to the goal
            if term.any():
                break
        assert term.all() and info["world_id"] == {0: long_id, 1: long_id}
    finally:
        venv.close()


@pytest.mark.timeout(60)
def test_a_dead_worker_is_reported_not_waited_for(worlds):
    venv = BatchedNavEnv(2, workers=2, world=worlds)
    try:
        venv.reset(seed=0)
        os.kill(venv._procs[0].pid, signal.SIGKILL)
        venv._procs[0].join(timeout=10)
        with pytest.raises(RuntimeError, match="died"):
            venv.step(np.zeros(2, dtype=int))
    finally:
        venv.close()


@pytest.mark.timeout(60)
def test_workers_leave_sigint_and_sigterm_to_the_calling_process(worlds):
    venv = BatchedNavEnv(2, workers=2, world=worlds)
    proc = venv._procs[0]
    try:
        venv.reset(seed=0)
        for sig in (signal.SIGINT, signal.SIGTERM):  # what a signal to the process group sends
            os.kill(proc.pid, sig)
        proc.join(timeout=0.5)
        assert proc.is_alive()
        _, _, _, _, info = venv.step(np.zeros(2, dtype=int))
        assert len(info["is_success"]) == 2
    finally:
        venv.close()
    assert not proc.is_alive()  # close stops it all the same


def test_bad_arguments_are_refused():
    with pytest.raises(InputError, match="spin_s"):
        BatchedNavEnv(2, spin_s=-1.0)
    with pytest.raises(InputError, match="num_envs"):
        BatchedNavEnv(0)
