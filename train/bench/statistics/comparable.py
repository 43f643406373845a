"""Episode metrics as ``(seeds, worlds)`` matrices: SPL, the BARN score and the path metrics.

- **Over all episodes**: success, SPL (Anderson et al. 2018, "On Evaluation of Embodied Navigation
  Agents"; 0 for a failure) and the **BARN score** (:func:`p3at_mj_train.barn.barn_score`) are
  defined for every episode.
- **Path metrics** (path length, turning points, time to goal) are NaN for a failed episode: a
  method that crashes on the hard worlds and solves only the easy ones has short paths and few
  turning points, so the report compares them only on the worlds every run of both methods solved
  (:func:`p3at_mj_train.bench.statistics.family.solved_cells`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import NDArray

ALL_EPISODES = ("success", "spl", "barn_score")
"""Metrics defined for every episode."""

ON_SOLVED = ("path_length", "turning_points", "time_to_goal")
"""Metrics defined for successful episodes only (NaN for a failure)."""


def episode_value(episode: Mapping[str, Any], key: str) -> float:
    """One metric of an episode dict (``Episode.to_dict()``); NaN where it is undefined."""
    success = episode["outcome"] == "success"
    if key == "success":
        return float(success)
    if key == "collision":
        return float(episode["outcome"] == "collision")
    if key in ON_SOLVED and not success:
        return math.nan
    value = episode[key]
    return math.nan if value is None else float(value)


def runs_matrix(
    runs: Sequence[Sequence[Mapping[str, Any]]], key: str, worlds: Sequence[str]
) -> NDArray[np.float64]:
    """A ``(seeds, worlds)`` matrix of one metric: one episode per world per run.

    Args:
        runs: Per seed, its episode dicts (``metrics.json``'s ``episode_results``).
        key: The metric (:data:`ALL_EPISODES`, ``collision`` or :data:`ON_SOLVED`).
        worlds: The world ids, in column order.

    Raises:
        ValueError: A run lacks a world or has two episodes on one.
    """
    out = np.full((len(runs), len(worlds)), np.nan)
    column = {w: j for j, w in enumerate(worlds)}
    for i, episodes in enumerate(runs):
        seen = set()
        for ep in episodes:
            wid = ep["world_id"]
            if wid in seen:
                raise ValueError(f"run {i}: two episodes on world {wid}")
            seen.add(wid)
            if wid in column:
                out[i, column[wid]] = episode_value(ep, key)
        missing = [w for w in worlds if w not in seen]
        if missing:
            raise ValueError(f"run {i}: no episode on world {missing[0]}")
    return out
