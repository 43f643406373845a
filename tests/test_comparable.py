"""Episode metrics as (seeds, worlds) matrices: undefined path metrics for failures, every world."""

from __future__ import annotations

import math

import pytest

from p3at_mj_train.barn import barn_score
from p3at_mj_train.bench.statistics.comparable import episode_value, runs_matrix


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
