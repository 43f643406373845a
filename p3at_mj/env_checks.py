"""What a client hands :class:`~p3at_mj.env.NavEnv` when it builds, steps or resets it, checked.

Gymnasium leaves it to the env; these refuse, in one line naming the value, what would otherwise be
rounded, parsed or ignored (``step(2.7)``, ``reset(options={"world": "test-hard"})``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj.errors import InputError
from p3at_mj.perturb import Perturbation
from p3at_mj.scene import CHASE_CAMERA, TOPDOWN_CAMERA
from p3at_mj.worlds import World

MAX_CONTROL_PERIOD = 5.0
"""The longest control period an env takes, in seconds (the paper's 0.1 s, the presets' 0.2 s)."""

RENDER_MODES: tuple[str, ...] = ("rgb_array",)
"""The render modes of :class:`~p3at_mj.env.NavEnv` (its ``metadata["render_modes"]``)."""


def check_arguments(args: Mapping[str, Any]) -> None:
    """Refuse a :class:`~p3at_mj.env.NavEnv` argument out of its range, naming it and its value.

    Args:
        args: The constructor's arguments by name (its ``locals()`` on entry).

    Raises:
        InputError: An argument is out of its range.
    """
    if args["suite_order"] not in ("cycle", "sample"):
        raise InputError(f"suite_order must be 'cycle' or 'sample', got {args['suite_order']!r}")
    for name in ("control_period", "speed", "range_scale"):
        if not math.isfinite(args[name]) or args[name] <= 0:
            raise InputError(f"{name} must be a positive number, got {args[name]}")
    if args["control_period"] > MAX_CONTROL_PERIOD:
        raise InputError(
            f"control_period must be at most {MAX_CONTROL_PERIOD} s (a decision every few "
            f"seconds is metres of blind driving), got {args['control_period']}"
        )
    noise, dropout, latency = args["range_noise"], args["range_dropout"], args["latency_steps"]
    if not 0.0 <= dropout < 1.0 or noise < 0 or latency < 0:
        raise InputError(
            "range_noise and latency_steps must be >= 0 and range_dropout in [0, 1); got "
            f"{noise}, {latency}, {dropout}"
        )
    if args["prefetch_worlds"] < 0:
        raise InputError(f"prefetch_worlds must be >= 0, got {args['prefetch_worlds']}")
    if args["render_mode"] not in (None, *RENDER_MODES):
        raise InputError(f"render_mode must be None or 'rgb_array', got {args['render_mode']!r}")
    if args["render_camera"] not in (TOPDOWN_CAMERA, CHASE_CAMERA):
        raise InputError(
            f"render_camera must be 'topdown' or 'chase', got {args['render_camera']!r}"
        )


def check_perturbation(perturbation: Perturbation | None, shared: bool) -> None:
    """Refuse a perturbation at a reset of an env that shares the process's compiled worlds.

    An env made with a perturbation keeps its worlds to itself; one made without it and given
    one later would change every env's worlds. None and the nominal one change nothing.

    Raises:
        InputError: ``shared`` and a perturbation that changes the model.
    """
    if shared and perturbation is not None and not perturbation.nominal:
        raise InputError(
            "perturbation: this env was made without one and shares its compiled worlds "
            "with the process; give perturbation= when making the env (it then keeps "
            "its worlds to itself)"
        )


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


def box_action(action: object, space: spaces.Box) -> NDArray[np.float64]:
    """``action`` as a float64 vector of the Box ``space``'s shape, clipped to its bounds.

    A sequence or an array of numbers of the space's shape is taken; a value beyond the bounds
    is clipped to them (as Gaussian exploration noise pushes it there). A wrong shape, a string,
    a bool or a value that is not finite is refused.

    Raises:
        InputError: ``action`` is not a finite numeric array of the space's shape.
    """
    try:
        values = np.asarray(action)
        ok = values.dtype.kind in "iuf" and values.shape == space.shape
    except (TypeError, ValueError):
        ok = False
    if not ok or not np.all(np.isfinite(values)):
        raise InputError(
            f"action must be {math.prod(space.shape)} finite numbers of shape {space.shape} "
            f"(the action space {space}), got {action!r}"
        )
    clipped: NDArray[np.float64] = np.clip(values.astype(np.float64), space.low, space.high)
    return clipped
