"""Training configuration: one dataclass, the presets, and its command-line form.

:class:`TrainConfig` holds every setting of a run. Each field carries a docstring (the string
literal right under it); :func:`field_help` reads them with :mod:`ast` so that ``p3at train --help``
shows the same text as the source.

Classic and improved DQN differ only in configuration: the improved one turns on the APF reward
shaping of eq. 6 (``apf_rate_start > 0``) with a decaying weight ``r_ate``. :func:`preset_diff`
lists the fields in which two presets differ; the tests pin that list.

Presets:

* ``paper-classic``: Table 1 of the paper as printed, eq. 5 reward alone.
* ``paper-improved``: the same plus APF shaping, ``r_ate`` starting at Table 1's beta = 0.3.
* ``classic``: the best DQN settings found here (``docs/training.md``), eq. 5 reward alone.
* ``improved``: ``classic`` plus APF shaping; the default preset.
* ``strong``: ``improved`` with a dueling head and 128-wide layers, trained on hard worlds for
  1,000,000 steps; ``strong-*`` remove one ingredient in turn (:data:`STRONG_ABLATIONS`).
* ``memory``: ``improved`` with the agent's memory, a dueling head and a wider network, trained
  on hard worlds; ``memory-*`` remove one of those in turn (:data:`MEMORY_ABLATIONS`).

How the paper presets read Table 1 (gamma, the target copy period, the hidden width, beta,
epsilon) is said, with the reasons, in ``docs/training.md``.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import inspect
import itertools
import json
import math
import types
import typing
from dataclasses import dataclass
from typing import Any

from p3at_mj.env_checks import MAX_CONTROL_PERIOD
from p3at_mj.errors import InputError
from p3at_mj.worlds.seeds import (
    EARLY_VALIDATION_SEED_BASE,
    TEST_SEED_BASE,
    VALIDATION_SEED_BASE,
    is_validation_seed,
)

_VAL_RANGE = f"{VALIDATION_SEED_BASE}, {TEST_SEED_BASE}"


_UP_TO_MAX_PERIOD = f"must be in (0, {MAX_CONTROL_PERIOD}]"


@dataclass(frozen=True)
class TrainConfig:
    """Every setting of a training run; defaults are those of the ``improved`` preset."""

    # --- run -------------------------------------------------------------------------------
    total_steps: int = 300_000
    """Environment steps to train for."""
    schedule_steps: int = 0
    """Steps over which epsilon, r_ate and the learning rate follow their schedules; 0 means
    total_steps. A --resume with a new --total-steps keeps the run's original horizon here."""
    seed: int = 0
    """Seed of everything: network initialisation, exploration, replay sampling, worlds."""
    torch_threads: int = 1
    """Threads torch may use (one is fastest for these small networks, see docs/training.md)."""

    # --- environment -----------------------------------------------------------------------
    world: str | None = None
    """Training world or suite: a path or a shipped suite's name (then world_pool is not used);
    none for random worlds of the given difficulty, drawn from the world pool."""
    difficulty: str = "medium"
    """Difficulty of the random training worlds (easy, medium, hard)."""
    world_pool: int = 1000
    """Distinct training worlds, generated lazily and drawn per episode (0: a fresh world
    every episode)."""
    control_period: float = 0.2
    """Seconds between two decisions of the agent."""
    speed: float = 0.8
    """Forward speed of the robot (m/s); the paper's 0.8."""
    max_episode_steps: int = 250
    """Decisions after which an episode is cut off (truncated, not terminated)."""
    observe_distance: bool = True
    """Append the normalised goal distance to the observation (without it the agent orbits)."""
    observe_previous_action: bool = True
    """Append the previous action, one-hot, to the observation (Algorithm 1's a_{t-1})."""
    range_scale: float = 3.0
    """Range (m) that reads 1 in the observation; eq. 3's 10 m, or less to resolve the near
    field (NavEnv's ``range_scale``)."""
    reward_scale: float = 0.1
    """Factor applied to every reward before it is stored (eq. 5 spans -100..20)."""
    history: int = 1
    """Observations the agent sees at each decision: the current one and history - 1 earlier
    ones (its memory, p3at_mj_train.memory; the env's observation is unchanged); 1: none."""
    history_stride: int = 1
    """Decisions between two observations of the agent's history."""
    map_rays: int = 0
    """Virtual rays read from the agent's map of the hits it has seen, appended to each
    observation (its map memory, p3at_mj_train.map_memory; the env's observation is unchanged);
    0: none."""

    # --- APF shaping (eq. 6) ---------------------------------------------------------------
    apf_rate_start: float = 0.3
    """Initial APF weight r_ate of eq. 6; 0 turns shaping off (classic DQN)."""
    apf_rate_end: float = 0.0
    """Final APF weight r_ate."""
    apf_decay_fraction: float = 0.3
    """Fraction of total_steps over which r_ate decays linearly from start to end."""
    apf_mode: str = "follow"
    """Eq. 6 shaping term: follow (reward staying on the APF's way), literal (|P0 - P1|, eq. 6
    as printed) or potential (potential-based shaping, Ng et al. 1999)."""

    # --- DQN -------------------------------------------------------------------------------
    learning_rate: float = 3e-4
    """Adam learning rate."""
    lr_final_fraction: float = 0.1
    """Learning rate at the end of training as a fraction of learning_rate, reached linearly
    (1: constant). Annealing damps the late swings of the greedy policy."""
    gamma: float = 0.95
    """Discount factor (Table 1's "reward decline")."""
    buffer_size: int = 100_000
    """Capacity of the replay buffer (transitions)."""
    batch_size: int = 64
    """Transitions per gradient step."""
    hidden: tuple[int, ...] = (64, 64)
    """Widths of the hidden layers of the Q-network, comma separated."""
    learning_starts: int = 2_000
    """Steps of uniform random actions before learning starts."""
    train_frequency: int = 1
    """Environment steps per gradient step."""
    target_update_every: int = 2_000
    """Environment steps between copies of the online network into the target network."""
    epsilon_start: float = 1.0
    """Exploration rate at the start of training."""
    epsilon_end: float = 0.05
    """Exploration rate after the decay."""
    exploration_fraction: float = 0.2
    """Fraction of total_steps over which epsilon decays linearly."""
    double_dqn: bool = True
    """Double DQN target: the online network picks the next action, the target one values it."""
    dueling: bool = False
    """Dueling head: separate state value and action advantage streams."""
    n_step: int = 3
    """Steps of the n-step return."""
    loss: str = "huber"
    """TD loss: huber (smooth L1) or mse (the paper's squared error)."""
    max_grad_norm: float = 10.0
    """Gradient norm clip; 0 for none."""

    # --- validation, checkpoints, logs -------------------------------------------------------
    val_every: int = 20_000
    """Environment steps between greedy validations (0 for none)."""
    val_worlds: int = 50
    """Number of fixed validation worlds; the best validation score picks best.pt, so too few
    let an early lucky checkpoint stand (docs/training.md)."""
    val_seed: int = VALIDATION_SEED_BASE
    """Seed of the first validation world: in [500000, 1000000), above the training pool's
    seeds and below the test suites' (>= 1000000)."""
    val_early_every: int = 0
    """Environment steps between the early window's extra greedy validations (0 for none): from
    step 0 while the step is at most val_early_until, one row each in validation-early.csv; they
    never pick best.pt and leave the training run as it is without them."""
    val_early_until: int = 30_000
    """Last step of the early validation window."""
    val_early_worlds: int = 50
    """Fixed worlds of each early validation: seeds from 900000 on, in the validation range and
    apart from the val_worlds ones (those pick best.pt)."""
    checkpoint_every: int = 50_000
    """Environment steps between checkpoints (written at the next episode end)."""
    record_every: int = 50
    """Record every Nth training episode, and each validation's episodes on its first two worlds,
    in full in the MCAP log (0: scalars only)."""

    def __post_init__(self) -> None:
        checks: list[tuple[bool, str, str]] = [
            (self.total_steps >= 1, "total_steps", "must be >= 1"),
            (self.schedule_steps >= 0, "schedule_steps", "must be >= 0"),
            (self.seed >= 0, "seed", "must be >= 0"),
            (self.torch_threads >= 1, "torch_threads", "must be >= 1"),
            (0 < self.control_period <= MAX_CONTROL_PERIOD, "control_period", _UP_TO_MAX_PERIOD),
            (0 < self.speed < math.inf, "speed", "must be > 0 and finite"),
            (self.max_episode_steps >= 1, "max_episode_steps", "must be >= 1"),
            (self.reward_scale > 0, "reward_scale", "must be > 0"),
            (self.range_scale > 0, "range_scale", "must be > 0"),
            (self.history >= 1, "history", "must be >= 1"),
            (self.history_stride >= 1, "history_stride", "must be >= 1"),
            (self.map_rays >= 0, "map_rays", "must be >= 0"),
            (0.0 <= self.apf_rate_start <= 1.0, "apf_rate_start", "must lie in [0, 1]"),
            (0.0 <= self.apf_rate_end <= 1.0, "apf_rate_end", "must lie in [0, 1]"),
            (0.0 <= self.apf_decay_fraction <= 1.0, "apf_decay_fraction", "must lie in [0, 1]"),
            (
                self.apf_mode in ("follow", "literal", "potential"),
                "apf_mode",
                "must be follow, literal or potential",
            ),
            (self.learning_rate > 0, "learning_rate", "must be > 0"),
            (0.0 < self.lr_final_fraction <= 1.0, "lr_final_fraction", "must lie in (0, 1]"),
            (0.0 <= self.gamma <= 1.0, "gamma", "must lie in [0, 1]"),
            (self.buffer_size >= 1, "buffer_size", "must be >= 1"),
            (self.batch_size >= 1, "batch_size", "must be >= 1"),
            (len(self.hidden) >= 1 and min(self.hidden) >= 1, "hidden", "needs widths >= 1"),
            (self.learning_starts >= 0, "learning_starts", "must be >= 0"),
            (self.train_frequency >= 1, "train_frequency", "must be >= 1"),
            (self.target_update_every >= 1, "target_update_every", "must be >= 1"),
            (0.0 <= self.epsilon_end <= 1.0, "epsilon_end", "must lie in [0, 1]"),
            (0.0 <= self.epsilon_start <= 1.0, "epsilon_start", "must lie in [0, 1]"),
            (0.0 <= self.exploration_fraction <= 1.0, "exploration_fraction", "must lie in [0, 1]"),
            (self.n_step >= 1, "n_step", "must be >= 1"),
            (self.loss in ("huber", "mse"), "loss", "must be huber or mse"),
            (self.max_grad_norm >= 0, "max_grad_norm", "must be >= 0"),
            (self.val_every >= 0, "val_every", "must be >= 0"),
            (self.val_worlds >= 0, "val_worlds", "must be >= 0"),
            (self.world_pool >= 0, "world_pool", "must be >= 0"),
            (is_validation_seed(self.val_seed), "val_seed", f"must lie in [{_VAL_RANGE})"),
            (self.val_early_every >= 0, "val_early_every", "must be >= 0"),
            (self.val_early_until >= 0, "val_early_until", "must be >= 0"),
            (self.val_early_worlds >= 1, "val_early_worlds", "must be >= 1"),
            (self.checkpoint_every >= 0, "checkpoint_every", "must be >= 0"),
            (self.record_every >= 0, "record_every", "must be >= 0"),
            (
                self.difficulty in ("easy", "medium", "hard"),
                "difficulty",
                "must be easy|medium|hard",
            ),
        ]
        for ok, name, rule in checks:
            if not ok:
                value = getattr(self, name)
                raise InputError(f"bad configuration: {name} {rule}, got {value!r}")
        if self.val_every and not self.val_worlds:
            raise InputError(
                f"bad configuration: val_every {self.val_every} validates on val_worlds "
                "worlds, got 0 (give at least 1, or val_every 0 for no validation)"
            )
        if self.val_worlds and not is_validation_seed(self.val_seed + self.val_worlds - 1):
            raise InputError(f"bad configuration: validation seeds reach {TEST_SEED_BASE}")
        self._check_early_seeds()

    def _check_early_seeds(self) -> None:
        """The early validation worlds stay in the validation range, apart from the regular ones.

        Raises:
            InputError: When they reach the test seeds or share a seed with the regular worlds.
        """
        if not self.val_early_every:
            return
        first, end = EARLY_VALIDATION_SEED_BASE, EARLY_VALIDATION_SEED_BASE + self.val_early_worlds
        if end > TEST_SEED_BASE:
            raise InputError(
                f"bad configuration: val_early_worlds {self.val_early_worlds} reach the "
                f"test seeds (early validation seeds run from {first} up to {TEST_SEED_BASE})"
            )
        if self.val_worlds and self.val_seed < end and first < self.val_seed + self.val_worlds:
            raise InputError(
                f"bad configuration: val_seed {self.val_seed} with val_worlds "
                f"{self.val_worlds} shares seeds with the early validation worlds ({first} on)"
            )

    @property
    def apf_shaping(self) -> bool:
        """Whether the APF reward shaping of eq. 6 is on (the improved DQN)."""
        return self.apf_rate_start > 0.0

    def to_dict(self) -> dict[str, Any]:
        """The JSON-ready form (tuples become lists)."""
        return dataclasses.asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> TrainConfig:
        """Rebuild a configuration from :meth:`to_dict`; unknown keys are an error.

        Args:
            data: Field name -> value.

        Returns:
            The configuration.

        Raises:
            InputError: On an unknown field, a value of the wrong type (``"gamma": "high"``) or a
                bad value.
        """
        names = {f.name for f in dataclasses.fields(cls)}
        values = dict(data)
        unknown = sorted(set(values) - names)
        if unknown:
            raise InputError(f"unknown training configuration field(s): {', '.join(unknown)}")
        return cls(**{name: checked_value(name, value) for name, value in values.items()})

    def replace(self, **changes: Any) -> TrainConfig:
        """A copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)


_CLASSIC_BEST: dict[str, Any] = {"apf_rate_start": 0.0, "apf_rate_end": 0.0}

_PAPER_TABLE1: dict[str, Any] = {
    # The env as the paper describes it: eq. 3's 10 m normalisation; T = 0.1 s (not given).
    "control_period": 0.1,
    "max_episode_steps": 400,
    "range_scale": 10.0,
    "learning_rate": 0.005,
    "lr_final_fraction": 1.0,
    "gamma": 0.8,
    "target_update_every": 400,
    "buffer_size": 10_000,
    "batch_size": 16,
    "hidden": (15, 15),
    "epsilon_start": 0.1,
    "epsilon_end": 0.0001,
    # Not in Table 1: the plain DQN of Mnih et al. with the paper's squared-error loss, one update
    # per step, no gradient clipping, eq. 5 rewards unscaled.
    "double_dqn": False,
    "dueling": False,
    "n_step": 1,
    "observe_previous_action": True,  # Algorithm 1's input [s_t, a_{t-1}]
    "loss": "mse",
    "max_grad_norm": 0.0,
    "train_frequency": 1,
    "learning_starts": 1_000,
    "exploration_fraction": 0.5,
    "reward_scale": 1.0,
}

ABLATIONS: dict[str, dict[str, Any]] = {
    "improved-rate-0.6": {"apf_rate_start": 0.6},
    "improved-rate-0.1": {"apf_rate_start": 0.1},
    "improved-decay-0.6": {"apf_decay_fraction": 0.6},
    "improved-decay-0.1": {"apf_decay_fraction": 0.1},
    "improved-literal": {"apf_mode": "literal"},
    "improved-potential": {"apf_mode": "potential"},
}
"""Ablations of ``improved``, each changing one shaping field: the weight r_ate starts at 0.6 or
0.1 (not 0.3), decays over 60% or 10% of training (not 30%), eq. 6 as printed (``literal``), or a
potential-based shaping control (Ng et al. 1999, ``potential``). Named in advance, never tuned:
``p3at bench --presets classic,improved,improved-rate-0.6,...`` puts them in one report."""

_MEMORY: dict[str, Any] = {
    "difficulty": "hard",
    "history": 4,
    "history_stride": 2,
    "dueling": True,
    "hidden": (128, 128),
}
"""``memory``: ``improved`` trained on hard worlds with the agent's memory (the current and three
earlier observations, two decisions apart), a dueling head and a wider network
(``docs/strong-agent.md``)."""

MEMORY_ABLATIONS: dict[str, dict[str, Any]] = {
    "memory-no-history": {"history": 1, "history_stride": 1},
    "memory-no-dueling": {"dueling": False},
    "memory-narrow": {"hidden": (64, 64)},
    "memory-medium": {"difficulty": "medium"},
}
"""``memory`` with one ingredient removed in turn: no memory, no dueling head, the 64-wide
network of ``improved``, training on medium worlds instead of hard ones."""

_STRONG: dict[str, Any] = {
    "difficulty": "hard",
    "dueling": True,
    "hidden": (128, 128),
    "total_steps": 1_000_000,
    "val_every": 25_000,
}
"""``strong``: ``improved`` with a dueling head and 128-wide layers, trained on hard worlds for
1,000,000 steps (its schedules stretched with it), validated every 25,000 (40 points, the
benchmark protocol's density at 200,000 steps): the best of the
development sweep in ``docs/strong-agent.md`` (the ``memory`` preset without its history)."""

STRONG_ABLATIONS: dict[str, dict[str, Any]] = {
    "strong-no-dueling": {"dueling": False},
    "strong-narrow": {"hidden": (64, 64)},
    "strong-medium": {"difficulty": "medium"},
    "strong-no-apf": {"apf_rate_start": 0.0},
}
"""``strong`` with one ingredient removed in turn: no dueling head, the 64-wide network of
``improved``, training on medium worlds instead of hard ones, no APF shaping (eq. 5 alone)."""

INGREDIENT_ABLATIONS: dict[str, dict[str, dict[str, Any]]] = {
    "strong": STRONG_ABLATIONS,
    "memory": MEMORY_ABLATIONS,
}
"""Preset -> its variants that each remove one ingredient: a benchmark report that holds the
preset and some of them tests each against it on the suite of its training difficulty
(``p3at_mj_train.bench.statistics.ablation``)."""

PRESETS: dict[str, TrainConfig] = {
    "paper-classic": TrainConfig(**_PAPER_TABLE1, apf_rate_start=0.0),
    "paper-improved": TrainConfig(**_PAPER_TABLE1, apf_rate_start=0.3),
    "classic": TrainConfig(**_CLASSIC_BEST),
    "improved": TrainConfig(),
    **{name: TrainConfig(**changes) for name, changes in ABLATIONS.items()},
    "strong": TrainConfig(**_STRONG),
    **{name: TrainConfig(**{**_STRONG, **changes}) for name, changes in STRONG_ABLATIONS.items()},
    "memory": TrainConfig(**_MEMORY),
    **{name: TrainConfig(**{**_MEMORY, **changes}) for name, changes in MEMORY_ABLATIONS.items()},
}
"""Preset name -> configuration."""

DEFAULT_PRESET = "improved"
"""The preset ``p3at train`` uses when none is given."""

SHAPING_FIELDS: frozenset[str] = frozenset(
    {"apf_rate_start", "apf_rate_end", "apf_decay_fraction", "apf_mode"}
)
"""The fields in which a classic preset may differ from its improved counterpart."""

ENV_FIELDS: tuple[str, ...] = (
    "control_period",
    "speed",
    "max_episode_steps",
    "observe_distance",
    "observe_previous_action",
    "range_scale",
)
"""The fields that make the env a policy drives in on a suite (the world and shaping aside): the
ones ``p3at eval`` takes for a planner."""


def get_preset(name: str) -> TrainConfig:
    """The configuration of a preset.

    Args:
        name: A key of :data:`PRESETS`.

    Returns:
        The preset.

    Raises:
        InputError: For an unknown name.
    """
    try:
        return PRESETS[name]
    except KeyError:
        raise InputError(f"unknown preset {name!r}; choose one of: {', '.join(PRESETS)}") from None


def preset_diff(a: TrainConfig, b: TrainConfig) -> dict[str, tuple[Any, Any]]:
    """The fields in which two configurations differ.

    Args:
        a: First configuration.
        b: Second configuration.

    Returns:
        Field name -> (value in ``a``, value in ``b``) for every differing field.
    """
    return {
        f.name: (getattr(a, f.name), getattr(b, f.name))
        for f in dataclasses.fields(TrainConfig)
        if getattr(a, f.name) != getattr(b, f.name)
    }


@functools.cache
def field_help() -> dict[str, str]:
    """Field name -> its docstring, read from the source of :class:`TrainConfig`."""
    tree = ast.parse(inspect.getsource(TrainConfig))
    (cls_def,) = tree.body
    assert isinstance(cls_def, ast.ClassDef)
    body = cls_def.body
    docs: dict[str, str] = {}
    for node, nxt in itertools.pairwise(body):
        if (
            isinstance(node, ast.AnnAssign)
            and isinstance(node.target, ast.Name)
            and isinstance(nxt, ast.Expr)
            and isinstance(nxt.value, ast.Constant)
            and isinstance(nxt.value.value, str)
        ):
            docs[node.target.id] = " ".join(nxt.value.value.split())
    return docs


def _base_type(annotation: Any) -> tuple[type, bool]:
    """The scalar type behind a field annotation and whether ``None`` is allowed."""
    hint = annotation
    optional = False
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        optional = len(args) < len(typing.get_args(hint))
        hint = args[0]
        origin = typing.get_origin(hint)
    if origin is tuple:
        return tuple, optional
    return hint, optional


_TYPE_NAMES = {bool: "true or false", int: "an integer", float: "a number", str: "a string"}


def checked_value(name: str, value: Any) -> Any:
    """A field's value read from a file (JSON), checked against the field's type.

    An integer field takes a float of integral value (``2e5``) as that integer, a float field
    takes an integer, a tuple field a list of integers; nothing else is converted.

    Args:
        name: The field name.
        value: The value as the file held it.

    Returns:
        The value, of the field's type.

    Raises:
        InputError: The value is of another type (the message names the field and the value).
    """
    kind, optional = _base_type(typing.get_type_hints(TrainConfig)[name])
    if value is None and optional:
        return None
    if kind is tuple:
        if isinstance(value, list | tuple) and all(_is_int(w) for w in value):
            return tuple(int(w) for w in value)
        expected = "a list of integers"
    elif kind is bool:
        if isinstance(value, bool):
            return value
        expected = _TYPE_NAMES[bool]
    elif kind is int:
        if _is_int(value):
            return int(value)
        expected = _TYPE_NAMES[int]
    elif kind is float:
        if isinstance(value, int | float) and not isinstance(value, bool):
            return value
        expected = _TYPE_NAMES[float]
    else:
        if isinstance(value, kind):
            return value
        expected = _TYPE_NAMES.get(kind, kind.__name__)
    raise InputError(f"bad configuration: {name} must be {expected}, got {value!r}")


def _is_int(value: Any) -> bool:
    if isinstance(value, bool):
        return False
    return isinstance(value, int) or (isinstance(value, float) and value.is_integer())


def parse_value(name: str, text: str) -> Any:
    """Parse the command-line text of a field into its typed value.

    Args:
        name: The field name.
        text: The text given on the command line.

    Returns:
        The value.

    Raises:
        InputError: When the text does not parse.
    """
    hints = typing.get_type_hints(TrainConfig)
    kind, optional = _base_type(hints[name])
    try:
        if optional and text.strip().lower() in ("", "none"):
            return None
        if kind is tuple:
            return tuple(int(part) for part in text.split(",") if part.strip())
        if kind is bool:
            lowered = text.strip().lower()
            if lowered in ("1", "true", "yes", "on"):
                return True
            if lowered in ("0", "false", "no", "off"):
                return False
            raise ValueError(text)
        if kind is int:
            return int(float(text)) if "e" in text.lower() else int(text)
        return kind(text)
    except ValueError:
        raise InputError(f"--{name.replace('_', '-')}: cannot read {text!r}") from None


def field_names() -> list[str]:
    """The names of every :class:`TrainConfig` field, in declaration order."""
    return [f.name for f in dataclasses.fields(TrainConfig)]


def config_json(config: TrainConfig) -> str:
    """The configuration as indented JSON (for logs and ``summary.json``)."""
    return json.dumps(config.to_dict(), indent=2, sort_keys=True)


__all__ = [
    "DEFAULT_PRESET",
    "ENV_FIELDS",
    "MEMORY_ABLATIONS",
    "PRESETS",
    "SHAPING_FIELDS",
    "STRONG_ABLATIONS",
    "TrainConfig",
    "config_json",
    "field_help",
    "field_names",
    "get_preset",
    "parse_value",
    "preset_diff",
]
