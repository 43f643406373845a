"""Metrics over comparable episodes: all episodes, and paired path metrics on worlds both solve."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p3at_mj_train.barn import barn_score
from p3at_mj_train.bench.statistics.comparable import (
    compare_episodes,
    episode_value,
    paired_on_solved,
    runs_matrix,
)


def episode(world: str, ok: bool, length: float = 10.0, turns: int = 3) -> dict:
    return {
        "world_id": world,
        "outcome": "success" if ok else "collision",
        "path_length": length,
        "reference_length": 8.0,
        "turning_points": turns,
        "spl": 8.0 / max(length, 8.0) if ok else 0.0,
        "time_to_goal": length / 0.8 if ok else None,
        "barn_score": barn_score(ok, length / 0.8, 8.0, 0.8),
    }


def test_path_metrics_are_nan_for_failures_and_runs_need_every_world() -> None:
    assert math.isnan(episode_value(episode("w", False), "path_length"))
    assert episode_value(episode("w", False), "spl") == 0.0
    runs = [[episode("w0", True), episode("w1", False)]]
    x = runs_matrix(runs, "path_length", ["w0", "w1"])
    assert x[0, 0] == 10.0 and math.isnan(x[0, 1])
    with pytest.raises(ValueError, match="no episode on world w2"):
        runs_matrix(runs, "spl", ["w0", "w1", "w2"])
    with pytest.raises(ValueError, match="two episodes"):
        runs_matrix([[episode("w0", True), episode("w0", True)]], "spl", ["w0"])


def test_paths_are_compared_only_on_worlds_both_solve() -> None:
    """A solves only easy worlds with short paths; B solves all with longer paths on each.

    Averaged over each method's own successes, A's paths look shorter (it skipped the hard,
    long worlds); paired on the worlds both solve, B's are the shorter ones.
    """
    rng = np.random.default_rng(0)
    worlds = [f"w{i}" for i in range(40)]
    easy = 20  # worlds 0..19: 8 m; worlds 20..39: 30 m
    ref = [8.0 if i < easy else 30.0 for i in range(40)]
    a_runs = [[episode(w, i < easy, ref[i] * 1.2) for i, w in enumerate(worlds)] for _ in range(5)]
    b_runs = [[episode(w, True, ref[i] * 1.1) for i, w in enumerate(worlds)] for _ in range(5)]
    out = compare_episodes(a_runs, b_runs, rng, samples=500)
    assert out["path_length"]["a"] < out["path_length"]["b"]  # the misleading unpaired means
    assert out["path_length"]["worlds"] == easy
    point, low, high = out["path_length"]["difference"]
    assert point == pytest.approx(8.0 * 0.1) and low > 0  # A drives 0.8 m more where both solve
    assert out["success"]["difference"][0] == pytest.approx(-0.5)
    assert out["spl"]["difference"][2] < 0 and out["barn_score"]["difference"][2] < 0


def test_paired_on_solved_without_common_worlds_is_nan() -> None:
    a = np.array([[1.0, np.nan]])
    b = np.array([[np.nan, 2.0]])
    d, n = paired_on_solved(a, b, np.random.default_rng(0), samples=100)
    assert n == 0 and math.isnan(d.point)


def test_paired_on_solved_interval_covers_a_known_difference() -> None:
    rng = np.random.default_rng(7)
    covered = 0
    for _ in range(100):
        base = rng.uniform(5.0, 30.0, size=60)  # world path lengths
        a = base + rng.normal(1.0, 1.0, size=(6, 60))  # A drives 1 m more on average
        b = base + rng.normal(0.0, 1.0, size=(6, 60))
        a[rng.random(a.shape) < 0.3] = np.nan  # failures
        b[rng.random(b.shape) < 0.3] = np.nan
        d, _ = paired_on_solved(a, b, rng, samples=400)
        covered += d.low <= 1.0 <= d.high
    assert covered >= 88
