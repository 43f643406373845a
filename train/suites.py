"""The worlds of a suite an evaluation drives, refused where an episode would say nothing.

Every evaluation (``p3at eval``, the benchmark's jobs and their robustness sweeps) takes its
worlds from :func:`suite_worlds`, so a world without a reference length (SPL and the BARN score
divide by it) or one that starts the robot in a collision stops the command before any episode,
naming the world.
"""

from __future__ import annotations

from p3at_mj.errors import InputError
from p3at_mj.robot import RobotParams, load_robot_model
from p3at_mj.worlds.geometry import blocked_start
from p3at_mj.worlds.io import load_worlds
from p3at_mj.worlds.world import World


def suite_worlds(suite: str, episodes: int | None) -> tuple[list[World], int]:
    """The worlds of ``suite`` and the number of episodes to drive on them (one per world).

    Raises:
        InputError: ``episodes`` is below 1 or above the number of worlds; a world has no
            reference length, or a start where the robot overlaps an obstacle or the arena's
            edge.
    """
    if episodes is not None and episodes < 1:
        raise InputError(f"--episodes must be at least 1, got {episodes}")
    worlds = load_worlds(suite)
    unmeasured = [w.id for w in worlds if w.reference_length <= 0]
    if unmeasured:
        raise InputError(
            f"suite {suite}: world {unmeasured[0]} has no reference_length (the A* path's length "
            "that SPL and the BARN score divide by); `p3at worlds check` names what else is wrong"
        )
    half_width = RobotParams.from_model(load_robot_model()).half_width
    for world in worlds:
        if (problem := blocked_start(world, half_width)) is not None:
            raise InputError(
                f"suite {suite}: world {world.id}: {problem}, so its episode would say nothing "
                "of the policy; `p3at worlds check` names what else is wrong"
            )
    if episodes is not None and episodes > len(worlds):
        raise InputError(
            f"--episodes {episodes} exceeds the {len(worlds)} worlds of {suite}: the env is "
            "deterministic, so a second episode on a world repeats the first and would only "
            "narrow the confidence intervals falsely"
        )
    return worlds, episodes or len(worlds)


__all__ = ["suite_worlds"]
