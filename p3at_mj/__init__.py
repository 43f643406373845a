"""p3at-mj: a MuJoCo benchmark for deep-RL path planning of a skid-steer Pioneer 3-AT."""

from __future__ import annotations

import os
import sys
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

# Headless rendering: MuJoCo picks its OpenGL backend when it is first imported.
os.environ.setdefault("MUJOCO_GL", "egl")

NUMPY_FIRST = "numpy" in sys.modules and "OPENBLAS_NUM_THREADS" not in os.environ
"""Whether numpy was loaded before this package with its BLAS threads left to their default, so
the setting below came too late for this process (the trainer says so in its log)."""

# The agents' networks are small: numpy's OpenBLAS spreading a 64-row product over every core
# makes it many times slower on a busy machine (docs/training.md, BLAS threads), and its results
# depend on the thread count. Read when numpy loads; a value the user set is kept.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

try:
    __version__ = version("p3at-mj")
except PackageNotFoundError:  # pragma: no cover - running from a source tree without install
    __version__ = "0.0.0+unknown"

ROOT_DIR = Path(__file__).resolve().parent.parent
"""The folder above the package: the source checkout in an editable install."""

_INSTALLED_ASSETS = Path(__file__).resolve().parent / "assets"

ASSETS_DIR = _INSTALLED_ASSETS if _INSTALLED_ASSETS.is_dir() else ROOT_DIR / "assets"
"""MJCF models and the shipped world suites: ``p3at_mj/assets`` in an installed wheel, the
checkout's top-level ``assets/`` in a source tree (the wheel maps one onto the other)."""

ROBOT_XML = ASSETS_DIR / "p3at.xml"
SCENE_XML = ASSETS_DIR / "scene.xml"
WORLDS_DIR = ASSETS_DIR / "worlds"

DYNAMICS = "v1"
"""The version of the envs' dynamics, the suffix of every env id (Gymnasium's convention): it
changes whenever a seed's trajectory does (``v1``: the solver tolerance of 1e-5, CHANGELOG 0.1.0).
Provenance records carry it, so that results on different dynamics are never ranked together."""

NAV_ENV_ID = f"P3AT-Nav-{DYNAMICS}"
"""The paper's env: 0.1 s control period, ranges normalised by 10 m, 500 steps."""

TUNED_ENV_ID = f"P3AT-NavTuned-{DYNAMICS}"
"""The env the ``classic`` and ``improved`` training presets train in (``docs/training.md``): a
0.2 s control period, ranges normalised by 3 m, the previous action observed, 250 steps. A
Stable-Baselines3 user who makes this id trains on exactly what those presets train on
(``tests/test_env.py`` pins it to ``TrainConfig()``)."""

TUNED_ENV_KWARGS: dict[str, object] = {
    "control_period": 0.2,
    "range_scale": 3.0,
    "observe_previous_action": True,
}
""":class:`~p3at_mj.env.NavEnv` arguments of :data:`TUNED_ENV_ID` (the others are defaults)."""

TUNED_MAX_EPISODE_STEPS = 250
"""Episode length of :data:`TUNED_ENV_ID`."""

CONTINUOUS_ENV_ID = f"P3AT-NavContinuous-{DYNAMICS}"
""":data:`NAV_ENV_ID` driven by continuous velocity commands
(:class:`p3at_mj.continuous.ContinuousNavEnv`)."""

CONTINUOUS_TUNED_ENV_ID = f"P3AT-NavContinuousTuned-{DYNAMICS}"
""":data:`TUNED_ENV_ID` driven by continuous velocity commands: its period, range scale, episode
length and previous command observed."""

__all__ = [
    "ASSETS_DIR",
    "CONTINUOUS_ENV_ID",
    "CONTINUOUS_TUNED_ENV_ID",
    "DYNAMICS",
    "NAV_ENV_ID",
    "NUMPY_FIRST",
    "ROBOT_XML",
    "ROOT_DIR",
    "SCENE_XML",
    "TUNED_ENV_ID",
    "TUNED_ENV_KWARGS",
    "TUNED_MAX_EPISODE_STEPS",
    "WORLDS_DIR",
    "__version__",
]


def _register() -> None:
    import gymnasium

    for env_id, entry_point in (
        (NAV_ENV_ID, "p3at_mj.env:NavEnv"),
        (CONTINUOUS_ENV_ID, "p3at_mj.continuous:ContinuousNavEnv"),
    ):
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry_point, max_episode_steps=500)
    for env_id, entry_point in (
        (TUNED_ENV_ID, "p3at_mj.env:NavEnv"),
        (CONTINUOUS_TUNED_ENV_ID, "p3at_mj.continuous:ContinuousNavEnv"),
    ):
        if env_id not in gymnasium.registry:
            gymnasium.register(
                id=env_id,
                entry_point=entry_point,
                max_episode_steps=TUNED_MAX_EPISODE_STEPS,
                kwargs=dict(TUNED_ENV_KWARGS),
            )


_register()
