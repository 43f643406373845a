"""The paper's step reward (eq. 5) as named terms.

Eq. 5 of the paper is a case split over the distance ``d(t)`` from the robot to the goal::

    -100  d(t) < d_o          (collision: closer than d_o to an obstacle)
      -2  others
      -1  d(t) = d(t-1)       (standing still)
      +1  d(t) < d(t-1)       (getting closer)
      +2  d(t) < d_g          (printed twice; the text says "within d_n")
     +20  d(t) < d_g          (goal reached)

This module reads it as a priority list, first match wins: collision, goal, near (within ``d_n``),
closer, still, and otherwise "away". Readings where the paper is ambiguous, each an argument:

* The first ``d(t) < d_o`` compares the *obstacle* distance with d_o (the text: "If distance is less
  than d_o, it indicates the obstacle is encountered"), not the goal distance.
* The duplicated ``d(t) < d_g`` row with +2 is the ``d_n`` case described in the text.
* ``d(t) = d(t-1)`` never holds exactly in a continuous simulation; "still" means the goal distance
  changed by less than ``still_tolerance`` metres in one step.
* Inside ``d_n`` the +2 is paid only while getting closer (``near_requires_progress=True``),
  otherwise the robot could circle the goal collecting +2 forever, which is worth more than the
  +20 goal for any discount above 0.9. ``near_requires_progress=False`` is the literal reading.

Every step exactly one term is non-zero and the reward is the sum of the terms.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from p3at_mj.errors import InputError

TERM_NAMES: tuple[str, ...] = ("collision", "goal", "near", "closer", "still", "away")
"""The reward terms, in the order eq. 5's cases are tested."""


@dataclass(frozen=True)
class RewardConfig:
    """Thresholds and values of eq. 5.

    Attributes:
        d_o: Collision distance (m): an obstacle closer than this to the lidar ends the episode.
        d_g: Goal radius (m): reaching within this of the goal ends the episode with success.
        d_n: Near-goal radius (m) inside which the +2 "near" reward is paid.
        still_tolerance: Change of goal distance (m) per step below which the robot counts as
            standing still.
        near_requires_progress: Pay "near" only while getting closer (see the module docstring).
        collision: Value of the collision term.
        goal: Value of the goal term.
        near: Value of the near-goal term.
        closer: Value of the getting-closer term.
        still: Value of the standing-still term.
        away: Value of every other step.
    """

    d_o: float = 0.35
    d_g: float = 0.5
    d_n: float = 1.5
    still_tolerance: float = 0.005
    near_requires_progress: bool = True
    collision: float = -100.0
    goal: float = 20.0
    near: float = 2.0
    closer: float = 1.0
    still: float = -1.0
    away: float = -2.0

    def __post_init__(self) -> None:
        for name in ("d_o", "d_g", "d_n"):
            if getattr(self, name) <= 0:
                raise InputError(f"RewardConfig.{name} must be positive, got {getattr(self, name)}")
        if self.d_n < self.d_g:
            raise InputError(f"RewardConfig.d_n ({self.d_n}) must be at least d_g ({self.d_g})")
        if self.still_tolerance < 0:
            raise InputError(
                f"RewardConfig.still_tolerance must be >= 0, got {self.still_tolerance}"
            )


def classify(cfg: RewardConfig, collided: bool, distance: float, previous_distance: float) -> str:
    """Which case of eq. 5 applies.

    Args:
        cfg: Thresholds.
        collided: Whether the robot touched an obstacle or came closer than ``d_o`` to one.
        distance: Goal distance after the step, d(t) (m).
        previous_distance: Goal distance before the step, d(t-1) (m).

    Returns:
        One of :data:`TERM_NAMES`.
    """
    if collided:
        return "collision"
    if distance < cfg.d_g:
        return "goal"
    change = distance - previous_distance
    closer = change < -cfg.still_tolerance
    if distance < cfg.d_n and (closer or not cfg.near_requires_progress):
        return "near"
    if closer:
        return "closer"
    if abs(change) <= cfg.still_tolerance:
        return "still"
    return "away"


def reward_terms(
    cfg: RewardConfig, collided: bool, distance: float, previous_distance: float
) -> dict[str, float]:
    """Eq. 5 as named terms: the case that applies carries its value, the others are zero.

    Args:
        cfg: Thresholds and values.
        collided: Whether the robot touched an obstacle or came closer than ``d_o`` to one.
        distance: Goal distance after the step (m).
        previous_distance: Goal distance before the step (m).

    Returns:
        Term name -> value; the reward is the sum of the values.
    """
    return dict(_term_sets(cfg)[classify(cfg, collided, distance, previous_distance)])


@functools.lru_cache(maxsize=16)
def _term_sets(cfg: RewardConfig) -> dict[str, dict[str, float]]:
    """For each case, the terms :func:`reward_terms` returns (copied for each step)."""
    return {
        case: {name: (float(getattr(cfg, name)) if name == case else 0.0) for name in TERM_NAMES}
        for case in TERM_NAMES
    }
