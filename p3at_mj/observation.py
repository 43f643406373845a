"""Where each entry of a :class:`~p3at_mj.env.NavEnv` observation lies, and its bounds."""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from p3at_mj.robot import NUM_RAYS


@dataclass(frozen=True)
class ObservationLayout:
    """Where each entry of a :class:`NavEnv` observation lies, for the env's options.

    The observation is, in this order: the lidar ranges, the goal bearing, the goal distance
    (``observe_distance``) and the previous action one-hot (``observe_previous_action``).
    Code that reads an observation indexes it with these fields, never with bare numbers.

    Args:
        observe_distance: Whether the goal distance is observed.
        previous_actions: Length of the previous action's one-hot (0: not observed).
        n_rays: Number of lidar ranges.
    """

    observe_distance: bool = True
    previous_actions: int = 0
    n_rays: int = NUM_RAYS

    @functools.cached_property
    def ranges(self) -> slice:
        """The lidar ranges, right to left."""
        return slice(0, self.n_rays)

    @functools.cached_property
    def goal_bearing(self) -> int:
        """The goal bearing's index."""
        return self.n_rays

    @functools.cached_property
    def goal_distance(self) -> int | None:
        """The goal distance's index, or None when it is not observed."""
        return self.n_rays + 1 if self.observe_distance else None

    @functools.cached_property
    def previous_action(self) -> slice:
        """The previous action's one-hot (empty when it is not observed)."""
        start = self.n_rays + 1 + int(self.observe_distance)
        return slice(start, start + self.previous_actions)

    @functools.cached_property
    def size(self) -> int:
        """The observation's length."""
        return int(self.previous_action.stop)

    @property
    def structure(self) -> dict[str, int]:
        """Entry name -> its length, in observation order (Gymnasium's ``observation_structure``).

        Only the entries observed appear.
        """
        structure = {"ranges": self.n_rays, "goal_bearing": 1}
        if self.observe_distance:
            structure["goal_distance"] = 1
        if self.previous_actions:
            structure["previous_action"] = self.previous_actions
        return structure

    def bounds(self) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
        """The observation space's ``(low, high)``: all in [0, 1], the bearing in [-1, 1]."""
        low = np.zeros(self.size, dtype=np.float32)
        low[self.goal_bearing] = -1.0
        return low, np.ones(self.size, dtype=np.float32)
