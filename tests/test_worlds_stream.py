"""The generator's buffered draws are numpy's to the bit and leave its generator as numpy would."""

from __future__ import annotations

import numpy as np
import pytest

from p3at_mj.worlds import config_for, generate_world, generator
from p3at_mj.worlds.stream import Buffered, Direct, stream


def _mixed_draws(seed: int, block: int) -> None:
    """A random mix of draws on two generators of one seed: one numpy's, one buffered."""
    ours, theirs = np.random.default_rng(seed), np.random.default_rng(seed)
    if seed % 2:  # a 32-bit half left over in the bit generator before the stream starts
        ours.integers(5)
        theirs.integers(5)
    draws = Buffered(ours, block=block)
    ops = np.random.default_rng(seed + 10**6)
    for _ in range(80):
        op = int(ops.integers(4))
        if op == 0:
            assert draws.random() == float(theirs.random())
        elif op == 1:
            low = int(ops.integers(0, 30))
            high = low + int(ops.integers(1, 10**9))
            assert draws.integers(low, high) == int(theirs.integers(low, high))
        elif op == 2:
            n = int(ops.integers(1, 12))
            k = int(ops.integers(0, n + 1))
            assert draws.choice(n, k) == theirs.choice(n, size=k, replace=False).tolist()
        else:
            mark = draws.mark()
            first = [draws.random() for _ in range(3)]
            draws.rewind(mark)
            assert [draws.random() for _ in range(3)] == first == theirs.random(3).tolist()
    draws.sync()
    assert ours.bit_generator.state == theirs.bit_generator.state
    assert ours.random() == theirs.random() and ours.integers(7) == theirs.integers(7)


@pytest.mark.parametrize("block", [1, 7, 256])
def test_buffered_draws_are_numpys_and_leave_its_state(block: int) -> None:
    for seed in range(200):
        _mixed_draws(seed, block)


def test_other_bit_generators_are_drawn_directly() -> None:
    assert isinstance(stream(np.random.default_rng(1)), Buffered)
    philox = np.random.Generator(np.random.Philox(1))
    assert isinstance(stream(philox), Direct)
    with pytest.raises(TypeError, match="PCG64"):
        Buffered(philox)
    with pytest.raises(ValueError, match="choice of 3 from 2"):
        Buffered(np.random.default_rng(1)).choice(2, 3)


def test_a_world_leaves_the_generator_as_its_own_draws_would(monkeypatch) -> None:
    config = config_for("hard")
    ours = np.random.default_rng(5)
    world = generate_world(config, ours, "w", 5, analyse=False)
    # the same world drawn with one call into the generator for each draw
    monkeypatch.setattr(generator, "stream", Direct)
    theirs = np.random.default_rng(5)
    assert generate_world(config, theirs, "w", 5, analyse=False) == world
    assert ours.bit_generator.state == theirs.bit_generator.state
