"""Unit tests of train/dqn.py: network, numpy forward/backward, Adam, replay, n-step."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from p3at_mj_train.dqn import DQN
from p3at_mj_train.network import NumpyAdam, NumpyPolicy, QNetwork
from p3at_mj_train.replay import ReplayBuffer


def _filled(agent: DQN, n: int = 300, seed: int = 0) -> None:
    rng = np.random.default_rng(seed)
    dim = agent.buffer.obs.shape[1]
    for _ in range(n):
        agent.buffer.add(
            rng.standard_normal(dim, dtype=np.float32),
            int(rng.integers(agent.n_actions)),
            float(rng.standard_normal() * 3),
            rng.standard_normal(dim, dtype=np.float32),
            bool(rng.random() < 0.1),
            False,
        )


@pytest.mark.parametrize("dueling", [False, True])
def test_numpy_forward_matches_torch(dueling: bool) -> None:
    net = QNetwork(7, 5, (13, 11), dueling=dueling)
    obs = np.random.default_rng(1).standard_normal((9, 7), dtype=np.float32)
    with torch.no_grad():
        ref = net(torch.from_numpy(obs)).numpy()
    np.testing.assert_allclose(NumpyPolicy(net).q_values(obs), ref, rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(NumpyPolicy(net).q_values(obs[0]), ref[0], rtol=1e-5, atol=1e-6)


def test_parameters_are_views_of_flat() -> None:
    net = QNetwork(4, 3, (8,))
    policy = NumpyPolicy(net)
    with torch.no_grad():
        net.head.bias.add_(1.0)
    assert np.allclose(policy.layers[-1][1], net.head.bias.detach().numpy())
    assert net.flat.numel() == sum(p.numel() for p in net.parameters())


@pytest.mark.parametrize(
    ("dueling", "double", "loss", "clip"),
    [
        (False, True, "huber", 10.0),
        (True, False, "mse", 0.0),
        (True, True, "huber", 0.5),
        (False, False, "mse", 1.0),
    ],
)
def test_numpy_update_matches_torch_autograd(
    dueling: bool, double: bool, loss: str, clip: float
) -> None:
    kwargs = dict(
        hidden=(16, 12),
        dueling=dueling,
        double_dqn=double,
        loss=loss,
        max_grad_norm=clip,
        learning_rate=1e-2,
        gamma=0.9,
        batch_size=32,
        buffer_size=500,
        seed=3,
    )
    a = DQN(6, 5, backend="numpy", **kwargs)
    b = DQN(6, 5, backend="torch", **kwargs)
    _filled(a)
    _filled(b)
    np.testing.assert_array_equal(a.q.flat.numpy(), b.q.flat.numpy())
    for i in range(20):
        la, lb = a.update(), b.update()
        assert la == pytest.approx(lb, rel=1e-4, abs=1e-6)
        if i == 9:
            a.sync_target()
            b.sync_target()
    np.testing.assert_allclose(a.q.flat.numpy(), b.q.flat.numpy(), rtol=1e-4, atol=1e-5)


def test_numpy_adam_matches_torch() -> None:
    rng = np.random.default_rng(0)
    p = torch.nn.Parameter(torch.from_numpy(rng.standard_normal(50, dtype=np.float32)))
    mine = p.detach().numpy().copy()
    opt = torch.optim.Adam([p], lr=0.01)
    adam = NumpyAdam(mine, 0.01)
    for _ in range(30):
        g = rng.standard_normal(50, dtype=np.float32)
        p.grad = torch.from_numpy(g.copy())
        opt.step()
        adam.step(g)
    np.testing.assert_allclose(mine, p.detach().numpy(), rtol=1e-5, atol=1e-6)


def test_replay_ring_wraps() -> None:
    buf = ReplayBuffer(4, 2, gamma=0.5)
    for i in range(6):
        o = np.full(2, i, dtype=np.float32)
        buf.add(o, i % 3, float(i), o + 1, terminated=(i == 5), truncated=False)
    assert len(buf) == 4 and buf.pos == 2
    assert sorted(buf.rewards.tolist()) == [2.0, 3.0, 4.0, 5.0]
    assert buf.discounts[buf.rewards.tolist().index(5.0)] == 0.0
    assert buf.discounts[buf.rewards.tolist().index(4.0)] == 0.5


def test_n_step_returns() -> None:
    gamma = 0.5
    buf = ReplayBuffer(10, 1, gamma=gamma, n_step=3)
    obs = [np.array([float(i)], dtype=np.float32) for i in range(6)]
    # Five steps with rewards 1..5, the episode terminates on the last one.
    for t in range(5):
        buf.add(obs[t], 0, float(t + 1), obs[t + 1], terminated=(t == 4), truncated=False)
    assert len(buf) == 5
    first = buf.rewards[0], buf.discounts[0], buf.next_obs[0, 0]
    assert first == (pytest.approx(1 + 0.5 * 2 + 0.25 * 3), pytest.approx(gamma**3), 3.0)
    # The last three flush at the terminal step with no bootstrap.
    assert buf.rewards[2] == pytest.approx(3 + 0.5 * 4 + 0.25 * 5)
    assert buf.discounts[2:5].tolist() == [0.0, 0.0, 0.0]
    assert buf.rewards[4] == pytest.approx(5.0)


def test_n_step_truncation_bootstraps() -> None:
    buf = ReplayBuffer(10, 1, gamma=0.9, n_step=3)
    o = np.zeros(1, dtype=np.float32)
    buf.add(o, 0, 1.0, o, terminated=False, truncated=False)
    buf.add(o, 0, 1.0, o, terminated=False, truncated=True)
    assert buf.discounts[:2].tolist() == pytest.approx([0.9**2, 0.9])


def test_state_dict_round_trip() -> None:
    a = DQN(4, 3, hidden=(8,), buffer_size=50, batch_size=8, seed=5, n_step=2)
    _filled(a, 80)
    for _ in range(5):
        a.update()
    state = a.state_dict()
    b = DQN(4, 3, hidden=(8,), buffer_size=50, batch_size=8, seed=99, n_step=2)
    b.load_state_dict(state)
    for _ in range(5):
        assert a.update() == b.update()
    np.testing.assert_array_equal(a.q.flat.numpy(), b.q.flat.numpy())
    obs = np.ones(4, dtype=np.float32)
    assert [a.act(obs, 0.5) for _ in range(20)] == [b.act(obs, 0.5) for _ in range(20)]


def test_same_seed_same_init_and_global_rng_untouched() -> None:
    torch.manual_seed(123)
    before = torch.get_rng_state()
    a, b = DQN(4, 3, seed=7), DQN(4, 3, seed=7)
    assert torch.equal(before, torch.get_rng_state())
    np.testing.assert_array_equal(a.q.flat.numpy(), b.q.flat.numpy())
    np.testing.assert_array_equal(a.q.flat.numpy(), a.target.flat.numpy())
    assert not np.array_equal(a.q.flat.numpy(), DQN(4, 3, seed=8).q.flat.numpy())


@pytest.mark.parametrize("backend", ["numpy", "torch"])
def test_set_learning_rate_scales_the_step(backend: str) -> None:
    kwargs = dict(hidden=(8,), learning_rate=1e-2, batch_size=16, buffer_size=200, seed=1)
    full, none = DQN(4, 3, backend=backend, **kwargs), DQN(4, 3, backend=backend, **kwargs)
    _filled(full)
    _filled(none)
    none.set_learning_rate(1e-12)
    before = full.q.flat.numpy().copy()
    full.update()
    none.update()
    assert np.abs(full.q.flat.numpy() - before).max() > 1e-4
    np.testing.assert_allclose(none.q.flat.numpy(), before, atol=1e-8)


def _pair(n_step: int, capacity: int = 1000) -> tuple[DQN, DQN]:
    kw = dict(seed=3, hidden=(16,), n_step=n_step, buffer_size=capacity, batch_size=32)
    a, b = DQN(6, 4, **kw), DQN(6, 4, **kw)
    _filled(a, 200)
    _filled(b, 200)
    return a, b


def _transition(seed: int, done: bool) -> tuple:
    rng = np.random.default_rng(seed)
    obs, nxt = rng.standard_normal(6, dtype=np.float32), rng.standard_normal(6, dtype=np.float32)
    return obs, int(rng.integers(4)), float(rng.standard_normal()), nxt, done, False


@pytest.mark.parametrize(("n_step", "capacity"), [(1, 1000), (3, 1000), (3, 200)])
def test_an_update_ahead_equals_the_update_after_the_add(n_step: int, capacity: int) -> None:
    # capacity 200: the buffer is full, so the add overwrites the oldest row
    plain, ahead = _pair(n_step, capacity)
    held = undone = 0
    for t in range(60):
        step = _transition(t, done=t % 17 == 16)  # episode ends now and then
        plain.buffer.add(*step)
        want = plain.update()
        spec = ahead.update_ahead()
        ahead.buffer.add(*step)
        if spec is not None and spec.holds(ahead.buffer, step[4]):
            got, held = spec.loss, held + 1
        else:
            if spec is not None:
                ahead.undo(spec)
                undone += 1
            got = ahead.update()
        assert got == want
        np.testing.assert_array_equal(ahead._params, plain._params)
        assert ahead.rng.bit_generator.state == plain.rng.bit_generator.state
    assert held > 40 and undone > 0  # both paths were taken


def test_an_update_ahead_that_would_read_the_row_being_written_is_not_made() -> None:
    agent = DQN(6, 4, seed=3, hidden=(16,), buffer_size=1000, batch_size=32)
    _filled(agent, 31)  # after the next add, 32 rows: a batch of 32 often hits the new one
    refused = 0
    for t in range(20):
        before = agent._params.copy(), agent.rng.bit_generator.state, agent.updates
        spec = agent.update_ahead()
        if spec is None:  # the batch hit the row the add writes: nothing was changed
            refused += 1
            np.testing.assert_array_equal(agent._params, before[0])
            assert agent.rng.bit_generator.state == before[1] and agent.updates == before[2]
        agent.buffer.add(*_transition(100 + t, done=False))
        agent.batch_size = len(agent.buffer) + 1
    assert refused > 0
