"""The classical baselines ``p3at eval`` and the benchmark drive: APF and DWA planners.

Both drive the same robot through the same five steering actions and see the same 9 rays and
goal bearing as the learner (:mod:`p3at_mj.apf`, :mod:`p3at_mj.dwa`). A baseline named alone
drives at the preset's control period; ``-best`` drives at the control period that did best for it
on the development suites (:data:`BEST_CONTROL_PERIOD`), with the episode's step limit scaled so
that it has the same simulated time.

============  ==============================================  ======================
name          planner                                         control period
============  ==============================================  ======================
``apf``       potential field (Khatib 1986)                   the preset's
``apf-best``  potential field                                 0.05 s
``dwa``       dynamic window approach (Fox et al. 1997)        the preset's
``dwa-best``  dynamic window approach                         0.05 s
============  ==============================================  ======================

``map`` and ``map-pursuit`` (:mod:`p3at_mj.pursuit`) know the map and their pose: the A* path
followed by pure pursuit with a lookahead search on the grid, and by pure pursuit alone, at the
preset's control period; ``map-continuous`` (:mod:`p3at_mj.command_pursuit`) is ``map`` on the
continuous env's velocity commands. They are the benchmark's ceiling, not fair competitors
(``docs/ceiling.md``). ``seen-map`` (:mod:`p3at_mj.seen_map`) knows its pose but not the map: it
plans the same way on the map of what its own rays have hit so far, the reference for an agent
with the learner's sensor and a perfect memory; ``scan-map`` is the same planner on the present
scan's hits alone (no memory).

The best periods come from sweeping 0.05, 0.1, 0.15 and 0.2 s on ``test-medium`` and
``test-hard`` (20 worlds each, development suites, never the frozen ``bench-*``), under the
``improved`` preset's env, taking the highest mean success over the two suites:

- APF: 0.05 s: 90% and 30%; 0.1 s: 90%, 30%; 0.15 s: 85%, 25%; 0.2 s: 90%, 20% (a tie at
  0.05 and 0.1 s: the shorter period is kept).
- DWA: 0.05 s: 70%, 45%; 0.1 s: 70%, 25%; 0.15 s: 60%, 20%; 0.2 s: 70%, 30% (the DWA weights
  were chosen at 0.2 s on the same suites).

Measured at the skid-steer recalibration's physics, after the DWA fix for a robot starting
within its radius of a hit, with ``p3at eval apf|dwa --suite S --control-period P
--max-episode-steps 50/P`` (50 s of simulated time, as the preset's 250 steps of 0.2 s).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import make_env, nav_of

BEST_CONTROL_PERIOD: dict[str, float] = {"apf": 0.05, "dwa": 0.05}
"""The control period (s) each planner did best at on the development suites."""

BASELINES: tuple[str, ...] = (
    "apf",
    "apf-best",
    "dwa",
    "dwa-best",
    "map",
    "map-pursuit",
    "seen-map",
    "scan-map",
    "map-continuous",
)
"""The names ``p3at eval`` accepts as a baseline target."""

CONTINUOUS_BASELINES: frozenset[str] = frozenset({"map-continuous"})
"""The baselines that drive by velocity commands (:class:`p3at_mj.continuous.ContinuousNavEnv`)."""


def is_baseline(target: str) -> bool:
    """Whether an eval target names a baseline planner."""
    return target in BASELINES


def _check(name: str) -> None:
    """Callers pass a name :func:`is_baseline` accepted; anything else is a programming error."""
    if name not in BASELINES:
        raise ValueError(f"unknown baseline {name!r}; expected one of {', '.join(BASELINES)}")


def baseline_config(name: str, cfg: TrainConfig) -> TrainConfig:
    """The configuration a baseline drives in: ``cfg``, at the planner's best period for ``-best``.

    Args:
        name: One of :data:`BASELINES`.
        cfg: The preset's configuration (speed, observation, episode length).

    Returns:
        ``cfg`` itself, or with ``control_period`` set to the best period and
        ``max_episode_steps`` scaled to the same simulated time.

    Raises:
        ValueError: Not a baseline name.
    """
    _check(name)
    if not name.endswith("-best"):
        return cfg
    period = BEST_CONTROL_PERIOD[name.removesuffix("-best")]
    steps = max(1, round(cfg.max_episode_steps * cfg.control_period / period))
    return cfg.replace(control_period=period, max_episode_steps=steps)


def baseline_env(name: str, cfg: TrainConfig, world: Any, models: Any = None) -> gym.Env:
    """The env a baseline drives in: ``make_env``'s, by velocity commands where it takes them.

    Those are :data:`CONTINUOUS_BASELINES`.

    Args:
        name: One of :data:`BASELINES`.
        cfg: Its configuration (:func:`baseline_config`).
        world: ``make_env``'s ``world``.
        models: ``make_env``'s ``models``.
    """
    _check(name)
    cfg = cfg.replace(map_rays=0, history=1)  # a planner reads the env, not an agent's memory
    return make_env(cfg, world, models=models, continuous=name in CONTINUOUS_BASELINES)


def baseline_policy(name: str, env: gym.Env) -> Any:
    """The policy ``(obs, env) -> action`` of a baseline planner on an env it will drive.

    Raises:
        ValueError: Not a baseline name.
    """
    _check(name)
    planner: Any
    if name.startswith("apf"):
        from p3at_mj.apf import ApfPlanner

        planner = ApfPlanner(nav_of(env).ray_angles)
    elif name == "map-continuous":
        from p3at_mj.command_pursuit import CommandPursuitPlanner

        commands = CommandPursuitPlanner.for_env(env)

        def command_policy(obs: NDArray[np.float32], e: gym.Env) -> NDArray[np.float32]:
            return commands.act_command(e)

        return command_policy
    elif name in ("seen-map", "scan-map"):
        from p3at_mj.seen_map import SeenMapPlanner

        planner = SeenMapPlanner.for_env(env, remember=name == "seen-map")
    elif name.startswith("map"):
        from p3at_mj.pursuit import PursuitConfig, PursuitPlanner

        depth = 0 if name == "map-pursuit" else PursuitConfig().depth
        planner = PursuitPlanner.for_env(env, PursuitConfig(depth=depth))
    else:
        from p3at_mj.dwa import DwaPlanner

        planner = DwaPlanner.for_env(env)

    def policy(obs: NDArray[np.float32], e: gym.Env) -> int:
        action: int = planner.act(e)
        return action

    return policy
