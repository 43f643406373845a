"""What a client hands :class:`~p3at_mj.env.NavEnv` at a step or a reset, checked.

Gymnasium leaves it to the env; these refuse, in one line naming the value, what would otherwise be
rounded, parsed or ignored (``step(2.7)``, ``reset(options={"world": "test-hard"})``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from p3at_mj.errors import InputError
from p3at_mj.worlds import World


def action_index(action: object, space: spaces.Discrete) -> int:
    """``action`` as an int when it is an integer: a numpy integer or a 0-d integer array.

    A float, a string or a bool is refused, not rounded or parsed: ``step(2.7)`` is a mistake,
    not action 2.

    Raises:
        InputError: ``action`` is not an integer.
    """
    if isinstance(action, np.integer) or (
        isinstance(action, np.ndarray) and action.ndim == 0 and action.dtype.kind in "iu"
    ):
        return int(action)
    raise InputError(
        f"action must be an integer in 0..{space.n - 1} (the action space {space}), got {action!r}"
    )


def option_world(options: dict[str, Any]) -> World:
    """The World of ``reset(options={"world": w})``; any other option or value is refused."""
    unknown = sorted(set(options) - {"world"}, key=repr)
    if unknown:
        raise InputError(f"reset options {unknown}: unknown; NavEnv.reset takes only 'world'")
    world = options["world"]
    if not isinstance(world, World):
        raise InputError(
            f"reset option 'world' = {world!r}: expected a World; a suite or a path is the env's "
            "configuration: gymnasium.make(..., world=...)"
        )
    return world
