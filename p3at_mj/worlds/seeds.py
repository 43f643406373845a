"""The seed policy, its one owner: which seeds train, which validate, which test.

Training draws fresh worlds from seeds below :data:`VALIDATION_SEED_BASE`; validation during
training uses seeds from there up to :data:`TEST_SEED_BASE`; the shipped test suites use seeds at
or above it, so a policy is never validated or evaluated on a world it trained on.

=================  ======================  =====================================
range              use                     helper
=================  ======================  =====================================
0 .. 499_999       training (fresh draws)  :func:`training_seed`, :func:`is_training_seed`
500_000 .. 999_999 validation (training)   :func:`is_validation_seed`, ``TrainConfig.val_seed``
900_000 ..         early validation        :data:`EARLY_VALIDATION_SEED_BASE`
1_000_000 ..       ``test-easy``           :data:`TEST_SUITES` (+ index)
1_100_000 ..       ``test-medium``
1_200_000 ..       ``test-hard``
2_000_000 ..       ``paper`` (searched)
3_000_000 ..       ``bench-easy``          :data:`BENCH_SUITES` (+ index), frozen
3_100_000 ..       ``bench-medium``
3_200_000 ..       ``bench-hard``
=================  ======================  =====================================

The ``test-*`` suites are the development suites: presets were tuned on them. The ``bench-*``
suites are frozen: results are reported on them, and nothing is ever tuned on them.
"""

from __future__ import annotations

from p3at_mj.errors import InputError

VALIDATION_SEED_BASE = 500_000
"""The smallest validation seed; training worlds draw below it."""

TEST_SEED_BASE = 1_000_000
"""The smallest seed reserved for evaluation; training and validation seeds are below it."""

EARLY_VALIDATION_SEED_BASE = 900_000
"""The first seed of the early window's validation worlds (``TrainConfig.val_early_worlds``):
in the validation range, above the regular validation worlds (``val_seed`` from 500,000), so the
worlds that pick ``best.pt`` never score the learning-speed curve."""

TEST_SUITES: dict[str, tuple[str, int]] = {
    "test-easy": ("easy", 1_000_000),
    "test-medium": ("medium", 1_100_000),
    "test-hard": ("hard", 1_200_000),
}
"""Shipped held-out suite name -> (difficulty, first seed); world ``k`` uses ``first + k``."""

TEST_SUITE_SIZE = 20
"""Worlds per shipped test suite."""

PAPER_SEED_BASE = 2_000_000
"""Seeds searched for the ``paper`` world start here."""

POOL_STRIDE = 100_003
"""A run's training world pool starts at ``run seed * POOL_STRIDE`` (wrapped into the range)."""

BENCH_SEED_BASE = 3_000_000
"""The smallest seed of the frozen benchmark suites; no tuning and no training ever drew one."""

BENCH_SUITES: dict[str, tuple[str, int]] = {
    "bench-easy": ("easy", 3_000_000),
    "bench-medium": ("medium", 3_100_000),
    "bench-hard": ("hard", 3_200_000),
}
"""Frozen benchmark suite name -> (difficulty, first seed); world ``k`` uses ``first + k``."""

BENCH_SUITE_SIZE = 200
"""Worlds per frozen benchmark suite (BARN, Perille et al. 2020, ships 300 over all classes)."""


def training_seed(index: int, base: int = 0) -> int:
    """The seed of the ``index``-th training world.

    Args:
        index: Non-negative episode or world counter.
        base: Offset (for example a run's seed times :data:`POOL_STRIDE`), also non-negative.

    Returns:
        ``(base + index) % VALIDATION_SEED_BASE``: always a training seed, never a validation or
        test one.

    Raises:
        InputError: ``index`` or ``base`` is negative.
    """
    if index < 0 or base < 0:
        raise InputError(f"training_seed({index}, base={base}): expected non-negative integers")
    return (base + index) % VALIDATION_SEED_BASE


def pool_seed(run_seed: int, index: int) -> int:
    """The seed of world ``index`` of the training world pool of the run seeded ``run_seed``."""
    return training_seed(index, base=run_seed * POOL_STRIDE)


def is_training_seed(seed: int) -> bool:
    """Whether a seed is in the training range ``[0, VALIDATION_SEED_BASE)``."""
    return 0 <= seed < VALIDATION_SEED_BASE


def is_validation_seed(seed: int) -> bool:
    """Whether a seed is in the validation range ``[VALIDATION_SEED_BASE, TEST_SEED_BASE)``."""
    return VALIDATION_SEED_BASE <= seed < TEST_SEED_BASE


def check_training_seed(seed: int) -> int:
    """Reject a seed outside the training range.

    Returns:
        The seed.

    Raises:
        InputError: The seed is negative or at least :data:`VALIDATION_SEED_BASE`.
    """
    if not is_training_seed(seed):
        raise InputError(
            f"seed {seed} is not a training seed: training uses 0 <= seed < "
            f"{VALIDATION_SEED_BASE}; seeds up to {TEST_SEED_BASE} are for validation, larger "
            "ones are the held-out test suites"
        )
    return seed
