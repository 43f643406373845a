"""Validation during training: the early window's dense curve, batched over its worlds."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest
import torch
from test_train_loop import rows, tiny

from p3at_mj.errors import InputError
from p3at_mj.worlds.seeds import EARLY_VALIDATION_SEED_BASE, is_validation_seed
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import early_validation_worlds, make_env, validation_worlds
from p3at_mj_train.evaluate import evaluate, evaluate_batched
from p3at_mj_train.loop import train
from p3at_mj_train.run_files import EARLY_VALIDATION_FILE, VALIDATION_FIELDS

EARLY = dict(val_early_every=100, val_early_until=500, val_early_worlds=3)


def q_weights(path: Path) -> list[np.ndarray]:
    ckpt = torch.load(path, weights_only=False)
    q = ckpt["agent"]["q"] if "agent" in ckpt else ckpt["q"]
    return [v.numpy() for v in q.values()]


def steering(obs: np.ndarray) -> np.ndarray:
    """A deterministic policy of the observation alone: toward the goal, away from a wall ahead.

    Actions: 0 straight, 1 and 3 left (30 and 45 degrees), 2 and 4 right; the rays run right to
    left, the goal bearing follows them.
    """
    x = np.atleast_2d(obs)
    right, left, ahead, bearing = x[:, :4].min(axis=1), x[:, 5:9].min(axis=1), x[:, 4], x[:, 9]
    to_goal = np.where(bearing > 0.05, 1, np.where(bearing < -0.05, 2, 0))
    away = np.where(left > right, 3, 4)
    return np.where(ahead > 0.3, to_goal, away).astype(np.int64)


@pytest.mark.parametrize("actor", [False, True])
def test_early_validation_leaves_the_training_run_as_it_was(tmp_path: Path, actor: bool) -> None:
    off = tiny()
    on = tiny(**EARLY)
    train(off, tmp_path / "off", progress=False, actor=actor)
    train(on, tmp_path / "on", progress=False, actor=actor)
    for name in ("curves.csv", "validation.csv"):
        assert rows(tmp_path / "on" / name) == rows(tmp_path / "off" / name), name
    for name in ("best.pt", "last.pt"):
        for a, b in zip(
            q_weights(tmp_path / "on" / name), q_weights(tmp_path / "off" / name), strict=True
        ):
            np.testing.assert_array_equal(a, b)
    assert not (tmp_path / "off" / EARLY_VALIDATION_FILE).exists()
    early = rows(tmp_path / "on" / EARLY_VALIDATION_FILE)
    steps = [int(r["step"]) for r in early]
    assert steps[0] == 0 and int(early[0]["episode"]) == 0
    # one validation at the first episode end at or after each multiple of 100, up to 500
    assert len(steps) == 6 and all(k * 100 <= s < k * 100 + 60 for k, s in enumerate(steps))
    assert all(r["best"] == "0" for r in early)
    with (tmp_path / "on" / EARLY_VALIDATION_FILE).open() as f:
        assert tuple(next(csv.reader(f))) == VALIDATION_FIELDS
    rates = [
        sum(float(r[k]) for k in ("success_rate", "collision_rate", "timeout_rate")) for r in early
    ]
    assert rates == pytest.approx([1.0] * len(early))


def test_the_early_file_resumes_without_lost_or_doubled_rows(tmp_path: Path) -> None:
    cfg = tiny(**EARLY)
    train(cfg, tmp_path / "full", progress=False, actor=False)
    part = train(cfg, tmp_path / "part", stop_after_steps=250, progress=False, actor=False)
    assert part["interrupted"]
    cut = rows(tmp_path / "part" / EARLY_VALIDATION_FILE)
    assert 0 < len(cut) < len(rows(tmp_path / "full" / EARLY_VALIDATION_FILE))
    resumed = train(cfg, tmp_path / "part", resume=True, progress=False, actor=False)
    assert not resumed["interrupted"]
    full = rows(tmp_path / "full" / EARLY_VALIDATION_FILE)
    assert rows(tmp_path / "part" / EARLY_VALIDATION_FILE) == full
    assert rows(tmp_path / "part" / "curves.csv") == rows(tmp_path / "full" / "curves.csv")


def test_a_stop_during_an_early_validation_leaves_it_to_the_next_session(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from p3at_mj_train import validation

    cfg = tiny(**EARLY)
    train(cfg, tmp_path / "full", progress=False, actor=False)
    real = validation.evaluate_batched
    calls = {"n": 0}

    def ctrl_c_in_the_third(envs, policy, worlds, seed=0, stop=None):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        if calls["n"] == 3:
            stop.request()  # as a first Ctrl-C in the middle of it would
        return real(envs, policy, worlds, seed, stop)

    monkeypatch.setattr(validation, "evaluate_batched", ctrl_c_in_the_third)
    part = train(cfg, tmp_path / "part", progress=False, actor=False)
    assert part["interrupted"] and part["interrupted_in"] == "validation"
    full = rows(tmp_path / "full" / EARLY_VALIDATION_FILE)
    assert rows(tmp_path / "part" / EARLY_VALIDATION_FILE) == full[:2]  # the third abandoned
    monkeypatch.setattr(validation, "evaluate_batched", real)
    train(cfg, tmp_path / "part", resume=True, progress=False, actor=False)
    assert rows(tmp_path / "part" / EARLY_VALIDATION_FILE) == full
    assert rows(tmp_path / "part" / "curves.csv") == rows(tmp_path / "full" / "curves.csv")


def test_batched_validation_drives_each_world_as_the_sequential_one() -> None:
    cfg = tiny(**EARLY)
    worlds = early_validation_worlds(cfg)
    envs = [make_env(cfg, worlds) for _ in worlds]
    batched = evaluate_batched(envs, steering, worlds)
    one = make_env(cfg, worlds)
    sequential = evaluate(one, lambda o, e: int(steering(o)[0]), worlds, len(worlds))
    assert batched is not None and sequential is not None
    assert [e.to_dict() for e in batched] == [e.to_dict() for e in sequential]
    assert len({e.steps for e in batched}) > 1  # episodes of different lengths ran side by side
    assert evaluate_batched(envs, steering, worlds, stop=lambda: True) is None
    # a later chunk of the same evaluation: episodes 1 and 2, their worlds and reset seeds
    chunk = evaluate_batched(envs[:2], steering, worlds, first=1)
    assert chunk is not None
    assert [e.to_dict() for e in chunk] == [e.to_dict() for e in sequential[1:3]]


def test_early_worlds_are_validation_worlds_apart_from_the_regular_ones() -> None:
    cfg = TrainConfig(val_early_every=1000, val_early_worlds=50, val_worlds=50)
    early = [w.seed for w in early_validation_worlds(cfg)]
    assert early == list(range(EARLY_VALIDATION_SEED_BASE, EARLY_VALIDATION_SEED_BASE + 50))
    assert all(is_validation_seed(s) for s in early)
    assert not set(early) & {w.seed for w in validation_worlds(cfg)}
    with pytest.raises(InputError, match="val_seed 899990 with val_worlds 50 shares seeds"):
        TrainConfig(val_early_every=1000, val_seed=899_990, val_worlds=50)
    with pytest.raises(InputError, match="val_early_worlds 100001 reach the test seeds"):
        TrainConfig(val_early_every=1000, val_early_worlds=100_001)
    with pytest.raises(InputError, match="val_early_every must be >= 0"):
        TrainConfig(val_early_every=-1)
    TrainConfig(val_seed=899_990, val_worlds=50)  # no early validation: no overlap to refuse
