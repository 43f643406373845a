"""A user's own policy, or a Stable-Baselines3 model, evaluated as the benchmark evaluates ours.

``p3at eval my_package.module:make_policy --suite bench-medium`` imports ``make_policy`` from
``my_package.module`` (the current folder is searched first), calls it once to get the policy,
and drives it through the suite exactly as ``p3at eval RUN`` drives a trained run: the same env,
episodes, seeds, metrics, bootstrap intervals, ``--mcap`` recording and ``--perturb`` sweep.
``p3at eval model.zip`` loads a Stable-Baselines3 model instead (``pip install p3at-mj[sb3]``).
:class:`Policy` is the protocol; ``docs/own-policy.md`` has a ten-line example.
"""

from __future__ import annotations

import importlib
import inspect
import json
import logging
import os
import re
import sys
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any, Protocol, runtime_checkable

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj import (
    CONTINUOUS_ENV_ID,
    CONTINUOUS_TUNED_ENV_ID,
    NAV_ENV_ID,
    TUNED_ENV_ID,
)
from p3at_mj.errors import InputError, P3atError
from p3at_mj.scene import ModelCache
from p3at_mj.worlds.world import World
from p3at_mj_train.envs import nav_of
from p3at_mj_train.evaluate import (
    Episode,
    EpisodeRecorder,
    Evaluation,
    Target,
    eval_output,
    evaluate,
    evaluate_batched,
)

ENV_IDS: tuple[str, ...] = (TUNED_ENV_ID, NAV_ENV_ID, CONTINUOUS_TUNED_ENV_ID, CONTINUOUS_ENV_ID)
"""The envs a user's policy may drive (``--env``); the first, the presets' env, by default."""

log = logging.getLogger(__name__)

DEFAULT_BATCH = 16
"""Episodes a batched policy drives together unless it sets ``batch_size``."""

CALLABLE_SPEC = re.compile(r"^[A-Za-z_][\w.]*:[A-Za-z_][\w.]*$")
"""A ``package.module:callable`` spec (a user's policy factory or training function)."""


@runtime_checkable
class Policy(Protocol):
    """What ``p3at eval module:factory`` evaluates: a callable from an observation to an action.

    The target names a factory, called once before the first episode: ``factory(env)`` with the
    evaluation env when it takes an argument (its ``observation_space``, ``action_space`` and
    ``observation_structure`` say what the policy gets and gives), ``factory()`` when it takes
    none. It returns the policy:

    * ``policy(observation) -> action``: ``observation`` a float32 vector of the env's
      observation space; the action an integer index for the discrete envs (``Discrete(5)``, the
      steering angles), two numbers in [-1, 1] (forward speed, yaw rate) for the continuous ones.
    * ``reset()``, optional: called before each episode's first action (before each batch's,
      when batched).
    * ``batched = True``, optional: the policy is called with the observations of several
      episodes driven together, shape ``(k, n_obs)``, and returns their ``k`` actions (shape
      ``(k,)`` discrete, ``(k, 2)`` continuous); ``k`` shrinks as episodes end. ``batch_size``
      (default :data:`DEFAULT_BATCH`) caps ``k``. With ``--mcap`` the episodes run one at a time
      (``k = 1``), so that the recording holds one after the other. The episodes and their
      results are the same as unbatched.

    The env is ``--env`` (:data:`ENV_IDS`, the presets' ``P3AT-NavTuned-v1`` by default). A
    target that cannot be imported, is not callable or returns no callable, and an action of the
    wrong type or shape, stop the evaluation with one line naming the target (exit status 2).
    """

    def __call__(self, observation: NDArray[np.float32], /) -> Any:
        """The action for ``observation`` (or the actions of a batch of them)."""


def is_policy_target(target: str) -> bool:
    """Whether a ``p3at eval`` target names a user's policy factory or an SB3 ``.zip``."""
    if target.endswith(".zip"):
        return True
    return bool(CALLABLE_SPEC.match(target)) and not Path(target).exists()


def policy_output(target: str, suite: str, out: str | None, force: bool) -> Path:
    """Where ``p3at eval`` writes a user policy's metrics (see ``eval_output``).

    ``logs/<module>-<name>-<suite>/metrics.json`` for a factory, ``<dir>/eval-<stem>-<suite>/
    metrics.json`` beside an SB3 ``.zip``; ``out`` replaces the default.

    Raises:
        InputError: The file exists and ``force`` is off.
    """
    if out is None:
        suite_name = Path(suite).name
        if target.endswith(".zip"):
            path = Path(target)
            out = str(path.parent / f"eval-{path.stem}-{suite_name}" / "metrics.json")
        else:
            label = re.sub(r"[^A-Za-z0-9._-]+", "-", f"{target}-{suite_name}")
            out = str(Path("logs") / label / "metrics.json")
    return eval_output(target, suite, out=out, force=force)


def import_target(target: str, what: str = "policy") -> Callable[..., Any]:
    """The callable ``module:name`` names, imported with the current folder on the path.

    ``what`` is what the error calls the target (``policy``, ``training function``).

    Raises:
        InputError: The module cannot be imported, has no such name, or it is not callable.
    """
    module_name, _, attribute = target.partition(":")
    if os.getcwd() not in sys.path:
        sys.path.insert(0, os.getcwd())
    try:
        module = importlib.import_module(module_name)
    except Exception as exc:  # any failure of the user's module is reported the same way
        raise InputError(
            f"{what} {target}: importing {module_name} failed: {type(exc).__name__}: {exc}"
        ) from None
    found: Any = module
    for part in attribute.split("."):
        if not hasattr(found, part):
            raise InputError(f"{what} {target}: {module_name} has no attribute {attribute!r}")
        found = getattr(found, part)
    if not callable(found):
        raise InputError(f"{what} {target}: {attribute} is a {type(found).__name__}, not callable")
    return found  # type: ignore[no-any-return]


def _takes_argument(factory: Callable[..., Any]) -> bool:
    try:
        params = inspect.signature(factory).parameters.values()
    except (TypeError, ValueError):  # no signature to read (a builtin): hand it the env
        return True
    kinds = (inspect.Parameter.POSITIONAL_ONLY, inspect.Parameter.POSITIONAL_OR_KEYWORD)
    return any(p.kind in kinds or p.kind == inspect.Parameter.VAR_POSITIONAL for p in params)


def checked_action(action: Any, space: gym.Space[Any], source: str) -> Any:
    """``action`` when it fits the env's action space; the error names the policy otherwise.

    Raises:
        InputError: A discrete action that is not an integer index of the space, or a continuous
            one of another shape or not finite.
    """
    try:
        value = np.asarray(action)
    except (TypeError, ValueError):  # a ragged sequence
        value = np.asarray(None)
    numeric = value.dtype.kind in "iuf"
    if isinstance(space, spaces.Discrete):
        if numeric and value.dtype.kind != "f" and value.shape == () and 0 <= value < space.n:
            return int(value)
        expected = f"an integer in 0..{space.n - 1}"
    else:
        if numeric and value.shape == space.shape and np.all(np.isfinite(value)):
            return value
        expected = f"finite numbers of shape {space.shape}"
    raise InputError(
        f"policy {source} returned {action!r} for the action space {space}: expected {expected}"
    )


def _one_at_a_time(policy: Any, space: gym.Space[Any], source: str) -> Callable[..., Any]:
    """``(obs, env) -> action`` of :func:`p3at_mj_train.evaluate.evaluate` for a user's policy."""
    reset = getattr(policy, "reset", None)
    batched = bool(getattr(policy, "batched", False))

    def act(obs: NDArray[np.float32], env: gym.Env) -> Any:
        if callable(reset) and nav_of(env).steps == 0:
            reset()
        if not batched:
            return checked_action(policy(obs), space, source)
        actions = policy(obs[None])
        return checked_action(_row(actions, 0, 1, source), space, source)

    return act


def _row(actions: Any, i: int, k: int, source: str) -> Any:
    """Action ``i`` of a batched policy's answer to ``k`` observations."""
    rows = np.asarray(actions)
    if rows.ndim == 0 or len(rows) != k:
        raise InputError(
            f"policy {source} is batched but returned {actions!r} for {k} observations: "
            f"expected {k} actions, one per row"
        )
    return rows[i]


def _lockstep(
    policy: Any, make: Callable[[], gym.Env], first: gym.Env, source: str, sequential: Evaluation
) -> Evaluation:
    """A batched policy's evaluation: up to ``batch_size`` episodes stepped together."""
    size = max(1, int(getattr(policy, "batch_size", DEFAULT_BATCH)))
    reset = getattr(policy, "reset", None)
    space = first.action_space

    def run(
        worlds: Sequence[World], episodes: int, seed: int, recorder: EpisodeRecorder | None
    ) -> list[Episode]:
        if recorder is not None:  # one episode after another, so that the recording is too
            return sequential(worlds, episodes, seed, recorder)
        envs = [first] + [make() for _ in range(min(size, episodes) - 1)]
        results: list[Episode] = []

        def rows(batch: NDArray[np.float32]) -> list[Any]:
            answer = policy(batch)
            return [_row(answer, j, len(batch), source) for j in range(len(batch))]

        try:
            for start in range(0, episodes, size):
                n = min(size, episodes - start)
                if callable(reset):
                    reset()
                chunk = evaluate_batched(
                    envs[:n],
                    rows,
                    worlds,
                    seed,
                    first=start,
                    action=lambda a: checked_action(a, space, source),
                )
                assert chunk is not None  # no stop is polled
                results.extend(chunk)
        finally:
            for env in envs[1:]:
                env.close()
        return results

    return run


def _make_env(env_id: str, worlds: Sequence[World], models: ModelCache | None) -> gym.Env:
    """The env ``env_id`` (one of :data:`ENV_IDS`) over ``worlds``, from ``gymnasium.make``."""
    return gym.make(
        env_id,
        world=list(worlds),
        model_cache=models if models is not None else "shared",
        disable_env_checker=True,
    )


def _config(env_id: str, env: gym.Env) -> dict[str, Any]:
    spec = env.spec
    kwargs = {
        k: v for k, v in (spec.kwargs if spec else {}).items() if k not in ("world", "model_cache")
    }
    return {
        "env_id": env_id,
        "env_kwargs": kwargs,
        "max_episode_steps": spec.max_episode_steps if spec else None,
    }


def _target(
    policy: Any,
    source: str,
    env_id: str,
    worlds: Sequence[World],
    env: gym.Env,
    models: ModelCache | None,
) -> Target:
    def make() -> gym.Env:
        return _make_env(env_id, worlds, models)

    return policy_target(policy, source, make, _config(env_id, env), env)


def policy_target(
    policy: Any,
    source: str,
    make: Callable[[], gym.Env],
    config: dict[str, Any],
    env: gym.Env | None = None,
) -> Target:
    """A :class:`Policy` as ``run_eval``'s target, driven as ``p3at eval module:factory`` drives it.

    Args:
        policy: The policy (see :class:`Policy`: ``reset`` and ``batched`` are honoured).
        source: What the metrics name it.
        make: Builds one more env over the suite's worlds (a batched policy drives several).
        config: The env's settings, written into the metrics.
        env: The first env (``make()`` when None).

    Returns:
        The target.
    """
    first = env if env is not None else make()
    act = _one_at_a_time(policy, first.action_space, source)
    target = Target(first, act, source, config)
    if getattr(policy, "batched", False):

        def sequential(
            w: Sequence[World], episodes: int, seed: int, recorder: EpisodeRecorder | None
        ) -> list[Episode]:
            results = evaluate(first, act, w, episodes, seed, recorder)
            assert results is not None
            return results

        target.evaluation = _lockstep(policy, make, first, source, sequential)
    return target


def acting(policy: Any, env: gym.Env, source: str) -> Callable[..., Any]:
    """``(obs, env) -> action`` of a :class:`Policy` in ``env`` (what ``run_episode`` calls)."""
    return _one_at_a_time(policy, env.action_space, source)


def callable_loader(
    target: str, env_id: str | None = None, models: ModelCache | None = None
) -> Callable[[list[World]], Target]:
    """What ``p3at eval module:factory`` evaluates, loaded on a suite's worlds.

    Args:
        target: ``module:factory`` (see :class:`Policy`).
        env_id: The env (one of :data:`ENV_IDS`; the first when None).
        models: Where the env keeps its compiled worlds (``NavEnv``'s ``model_cache``).

    Returns:
        A loader for ``run_eval(load=...)``.
    """

    def load(worlds: list[World]) -> Target:
        factory = import_target(target)
        chosen = env_id or ENV_IDS[0]
        env = _make_env(chosen, worlds, models)
        try:
            try:
                policy = factory(env) if _takes_argument(factory) else factory()
            except P3atError:
                raise
            except Exception as exc:  # the user's code: one line here, its traceback with -v
                log.debug("policy %s: its factory raised", target, exc_info=True)
                raise InputError(
                    f"policy {target}: its factory raised {type(exc).__name__}: {exc} "
                    "(p3at -v eval ... shows the traceback)"
                ) from None
            if not callable(policy):
                raise InputError(
                    f"policy {target} returned {policy!r}, not a callable policy: the target names "
                    "a factory, make_policy(env) -> policy (see p3at_mj_train.policy.Policy)"
                )
        except BaseException:
            env.close()
            raise
        return _target(policy, target, chosen, worlds, env, models)

    return load


class Sb3Policy:
    """A Stable-Baselines3 model as a batched :class:`Policy` (its deterministic action)."""

    batched = True

    def __init__(self, model: Any) -> None:
        self.model = model

    def __call__(self, observation: NDArray[np.float32], /) -> Any:
        """The model's deterministic actions for a batch of observations."""
        return self.model.predict(observation, deterministic=True)[0]


def sb3_algorithm(path: Path) -> Any:
    """The SB3 (or sb3-contrib) algorithm class that saved ``path``, from its policy's module.

    Raises:
        InputError: The file is not an SB3 model, or its package is not installed.
    """
    try:
        with zipfile.ZipFile(path) as zf:
            data = json.loads(zf.read("data"))
        module = str(data["policy_class"]["__module__"])  # e.g. stable_baselines3.sac.policies
    except (OSError, KeyError, TypeError, ValueError, zipfile.BadZipFile) as exc:
        raise InputError(
            f"{path}: not a Stable-Baselines3 model ({type(exc).__name__}: {exc})"
        ) from None
    package, _, rest = module.partition(".")
    algorithm = rest.partition(".")[0]
    try:
        found = importlib.import_module(package)
    except ImportError:
        raise InputError(
            f"{path} was saved by {package}, which is not installed: pip install p3at-mj[sb3]"
        ) from None
    for name in dir(found):
        if name.lower() == algorithm and inspect.isclass(getattr(found, name)):
            return getattr(found, name)
    # a policy shared by several algorithms (``common.policies``: PPO's and A2C's): the one
    # whose constructor's parameters and the saved settings overlap most (Jaccard), so that
    # PPO's n_epochs and clip_range tell a PPO, and their absence an A2C
    classes = [c for c in vars(found).values() if inspect.isclass(c) and hasattr(c, "load")]

    def overlap(cls: type) -> float:
        params = set(inspect.signature(cls).parameters)
        return len(params & set(data)) / len(params | set(data))

    scored = sorted(((overlap(c), c.__name__, c) for c in classes), key=lambda t: (-t[0], t[1]))
    if scored and (len(scored) == 1 or scored[0][0] > scored[1][0]):
        return scored[0][2]
    raise InputError(f"{path}: no {package} algorithm is known to save a {module} policy")


def sb3_loader(
    target: str, env_id: str | None = None, models: ModelCache | None = None
) -> Callable[[list[World]], Target]:
    """What ``p3at eval model.zip`` evaluates: an SB3 model on the env its spaces match.

    Args:
        target: The ``.zip`` a Stable-Baselines3 ``model.save`` wrote.
        env_id: The env; None: the first of :data:`ENV_IDS` whose observation and action spaces
            are the model's.
        models: Where the env keeps its compiled worlds.

    Returns:
        A loader for ``run_eval(load=...)``.
    """

    def load(worlds: list[World]) -> Target:
        path = Path(target)
        if not path.is_file():
            raise InputError(f"no Stable-Baselines3 model at {target!r}")
        algorithm = sb3_algorithm(path)
        try:
            model = algorithm.load(str(path), device="cpu")
        except Exception as exc:  # a file of another version or a damaged one: one line
            raise InputError(
                f"{target}: {algorithm.__name__}.load failed: {type(exc).__name__}: {exc}"
            ) from None
        for candidate in [env_id] if env_id else list(ENV_IDS):
            env = _make_env(candidate, worlds, models)
            if _fits(model, env):
                return _target(Sb3Policy(model), target, candidate, worlds, env, models)
            env.close()
        wanted = f"--env {env_id}" if env_id else f"any of {', '.join(ENV_IDS)}"
        raise InputError(
            f"{target}: the model's spaces (observation {model.observation_space}, action "
            f"{model.action_space}) are not those of {wanted}"
        )

    return load


def _fits(model: Any, env: gym.Env) -> bool:
    obs, act = model.observation_space, model.action_space
    return bool(
        obs.shape == env.observation_space.shape
        and type(act) is type(env.action_space)
        and act.shape == env.action_space.shape
        and getattr(act, "n", None) == getattr(env.action_space, "n", None)
    )


def policy_loader(
    target: str, env_id: str | None = None, models: ModelCache | None = None
) -> Callable[[list[World]], Target]:
    """The loader of a user's target: an SB3 ``.zip`` or a ``module:factory``."""
    if env_id is not None and env_id not in ENV_IDS:
        raise InputError(f"--env {env_id}: expected one of {', '.join(ENV_IDS)}")
    loader = sb3_loader if target.endswith(".zip") else callable_loader
    return loader(target, env_id, models)
