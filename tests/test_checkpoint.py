"""Checkpoint files: both kinds written and read back, their format, and DQN.from_config."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from p3at_mj.errors import FileFormatError
from p3at_mj_train.checkpoint import Checkpoint, Counters, load_checkpoint
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.dqn import DQN

CFG = TrainConfig(hidden=(8, 8), buffer_size=50, batch_size=4, seed=3)


def test_from_config_is_the_dqn_the_config_describes() -> None:
    a = DQN.from_config(CFG, 11, 5)
    b = DQN(11, 5, seed=3, hidden=(8, 8), buffer_size=50, batch_size=4, gamma=CFG.gamma,
            learning_rate=CFG.learning_rate, double_dqn=CFG.double_dqn, dueling=CFG.dueling,
            n_step=CFG.n_step, loss=CFG.loss, max_grad_norm=CFG.max_grad_norm)  # fmt: skip
    for (ka, va), (kb, vb) in zip(a.q.state_dict().items(), b.q.state_dict().items(), strict=True):
        assert ka == kb and torch.equal(va, vb)
    assert a.buffer.capacity == 50 and a.batch_size == 4


def test_both_kinds_round_trip(tmp_path: Path) -> None:
    agent = DQN.from_config(CFG, 11, 5)
    obs = np.linspace(0.0, 1.0, 11, dtype=np.float32)
    for action in range(3):  # checkpoints are written at episode ends, the buffer never empty
        agent.buffer.add(obs, action, 1.0, obs, False, False)
    counters = Counters(
        step=120, episode=7, best_score=(0.5, -3.0), last_loss=0.25, recent=[1, 0, 1]
    )
    last = Checkpoint(
        CFG, 11, 5, agent=agent.state_dict(), torch_rng=torch.get_rng_state(), counters=counters
    )
    last.save(tmp_path / "last.pt")
    data = load_checkpoint(tmp_path / "last.pt")
    assert list(data) == ["version", "config", "obs_dim", "n_actions", "agent", "torch_rng", "loop"]
    back = Checkpoint.load_resumable(tmp_path / "last.pt")
    assert back.resumable and back.config == CFG and back.counters == counters
    assert isinstance(back.counters.best_score, tuple)
    assert torch.equal(back.q_state()["trunk.0.weight"], agent.q.state_dict()["trunk.0.weight"])

    best = Checkpoint(CFG, 11, 5, q=agent.q.state_dict(), step=120, validation={"step": 120})
    best.save(tmp_path / "best.pt")
    data = load_checkpoint(tmp_path / "best.pt")
    assert list(data) == ["version", "config", "obs_dim", "n_actions", "q", "step", "validation"]
    back = Checkpoint.load(tmp_path / "best.pt")
    assert not back.resumable and back.step == 120
    assert torch.equal(back.q_state()["trunk.0.weight"], agent.q.state_dict()["trunk.0.weight"])
    with pytest.raises(FileFormatError, match="not a resumable run"):
        Checkpoint.load_resumable(tmp_path / "best.pt")
    assert not (tmp_path / "best.pt.tmp").exists()  # written atomically


def test_a_checkpoint_with_a_former_field_name_is_refused_naming_file_and_field(
    tmp_path: Path,
) -> None:
    config = {**CFG.to_dict(), "goal_distance_obs": True}
    del config["observe_distance"]
    old = tmp_path / "best.pt"
    torch.save({"version": 1, "config": config, "obs_dim": 11, "n_actions": 5}, old)
    with pytest.raises(FileFormatError, match=r"best\.pt: field 'config'.*goal_distance_obs"):
        load_checkpoint(old)


def _best(tmp_path: Path, **changes: object) -> Path:
    """A best.pt of ``CFG`` on 11 inputs, with ``changes`` to the saved dictionary."""
    agent = DQN.from_config(CFG, 11, 5)
    path = tmp_path / "best.pt"
    Checkpoint(CFG, 11, 5, q=agent.q.state_dict(), step=1, validation={}).save(path)
    data = torch.load(path, weights_only=True)
    data.update(changes)
    torch.save(data, path)
    return path


def test_a_checkpoint_of_another_version_is_refused_naming_it(tmp_path: Path) -> None:
    with pytest.raises(FileFormatError, match=r"field 'version' = 99: this p3at reads checkpoint"):
        load_checkpoint(_best(tmp_path, version=99))


def test_a_checkpoint_with_non_finite_weights_is_refused(tmp_path: Path) -> None:
    path = _best(tmp_path)
    data = torch.load(path, weights_only=True)
    data["q"]["head.bias"][2] = float("nan")
    torch.save(data, path)
    with pytest.raises(FileFormatError, match="non-finite weights"):
        load_checkpoint(path)


@pytest.mark.parametrize("cut", [0, 100, 1000])
def test_a_truncated_or_foreign_file_says_so_without_torchs_advice(
    tmp_path: Path, cut: int
) -> None:
    path = _best(tmp_path)
    path.write_bytes(path.read_bytes()[:cut] if cut else b"\x80\x02random bytes")
    with pytest.raises(FileFormatError, match="cannot be read") as caught:
        load_checkpoint(path)
    assert "weights_only" not in str(caught.value)  # torch's advice to load it unsafely
