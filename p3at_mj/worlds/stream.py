"""The generator's random draws, made from blocks of a numpy ``Generator``'s raw output.

The world generator draws some thousand numbers a world, one at a time, and each call into a
numpy ``Generator`` costs about a microsecond (``rng.choice`` several), so the calls alone make
up a good share of a world's generation. :func:`stream` gives the generator an object with the
draws it needs (:meth:`Buffered.random`, :meth:`Buffered.integers`, :meth:`Buffered.choice`) that,
for numpy's default bit generator (PCG64), makes each draw as numpy makes it from the bit
generator's raw 64-bit output, fetched in blocks: ``random`` is ``(raw >> 11) * 2**-53``, a
bounded integer is Lemire's method on the 32-bit halves that PCG64 hands out in turn, and a
choice without replacement is Floyd's algorithm followed by a shuffle, as ``Generator.choice``
draws it. The numbers are numpy's, to the bit, in the same order; when the generator is done,
:meth:`Buffered.sync` leaves the ``Generator`` in the state its own calls would have left it
(``tests/test_worlds_stream.py`` checks both against numpy). Any other bit generator is called
directly (:class:`Direct`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

_MASK32 = 0xFFFFFFFF
_DOUBLE = 1.0 / 9007199254740992.0  # 2**-53: numpy's next_double from a raw 64-bit draw


class Direct:
    """The draws of any numpy ``Generator``, each one a call into it.

    Args:
        rng: The generator.
    """

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def random(self) -> float:
        """``rng.random()``."""
        return float(self.rng.random())

    def integers(self, low: int, high: int) -> int:
        """``rng.integers(low, high)`` (``high`` excluded)."""
        return int(self.rng.integers(low, high))

    def choice(self, n: int, size: int) -> list[int]:
        """``rng.choice(n, size=size, replace=False)``, as a list."""
        out: list[int] = self.rng.choice(n, size=size, replace=False).tolist()
        return out

    def mark(self) -> Any:
        """The stream's position, for :meth:`rewind`."""
        return self.rng.bit_generator.state

    def rewind(self, mark: Any) -> None:
        """Go back (or forth) to a position :meth:`mark` gave."""
        self.rng.bit_generator.state = mark

    def sync(self) -> None:
        """Nothing to do: every draw went through the generator."""


class Buffered:
    """The draws of a numpy ``Generator`` on PCG64, made from blocks of its raw output.

    Until :meth:`sync`, the generator itself is ahead of the draws made (by up to a block), so
    nothing else may draw from it in between.

    Args:
        rng: The generator; its bit generator must be ``numpy.random.PCG64``.
        block: Raw 64-bit values fetched at a time.
    """

    def __init__(self, rng: np.random.Generator, block: int = 256) -> None:
        if type(rng.bit_generator) is not np.random.PCG64:
            raise TypeError(f"Buffered needs a PCG64 generator, got {type(rng.bit_generator)}")
        self.rng = rng
        self.block = block
        self._start = rng.bit_generator.state
        self._raw: list[int] = []
        self._doubles: list[float] = []
        self._pos = 0  # raw values used
        # PCG64 hands out a raw value's two 32-bit halves in turn: the high one is kept here
        self._has32 = int(self._start["has_uint32"])
        self._u32 = int(self._start["uinteger"])

    def _fill(self) -> None:
        raw = self.rng.bit_generator.random_raw(self.block)
        self._raw += raw.tolist()
        self._doubles += ((raw >> np.uint64(11)) * _DOUBLE).tolist()

    def random(self) -> float:
        """``rng.random()``: the next raw value as a double in [0, 1)."""
        i = self._pos
        if i == len(self._doubles):
            self._fill()
        self._pos = i + 1
        return self._doubles[i]

    def _next32(self) -> int:
        """PCG64's next 32-bit value: the low half of a new raw value, then its high half."""
        if self._has32:
            self._has32 = 0
            return self._u32
        i = self._pos
        if i == len(self._raw):
            self._fill()
        self._pos = i + 1
        raw = self._raw[i]
        self._has32, self._u32 = 1, raw >> 32
        return raw & _MASK32

    def _bounded(self, span: int) -> int:
        """A uniform integer in ``[0, span]`` (``span < 2**32 - 1``), by Lemire's method."""
        if span == 0:
            return 0
        excl = span + 1
        m = self._next32() * excl
        left = m & _MASK32
        if left < excl:
            threshold = (_MASK32 - span) % excl
            while left < threshold:
                m = self._next32() * excl
                left = m & _MASK32
        return m >> 32

    def integers(self, low: int, high: int) -> int:
        """``rng.integers(low, high)`` (``high`` excluded)."""
        return low + self._bounded(high - 1 - low)

    def choice(self, n: int, size: int) -> list[int]:
        """``rng.choice(n, size=size, replace=False)`` for ``n`` up to 10000, as a list.

        Floyd's algorithm picks the set, then a Fisher-Yates pass shuffles it, as numpy does.
        """
        if not 0 <= size <= n <= 10000:
            raise ValueError(f"choice of {size} from {n}: expected 0 <= size <= n <= 10000")
        out: list[int] = []
        chosen: set[int] = set()
        for j in range(n - size, n):
            val = self._bounded(j)
            pick = j if val in chosen else val
            chosen.add(pick)
            out.append(pick)
        for i in range(size - 1, 0, -1):
            j = self._bounded(i)
            out[i], out[j] = out[j], out[i]
        return out

    def mark(self) -> tuple[int, int, int]:
        """The stream's position, for :meth:`rewind`."""
        return self._pos, self._has32, self._u32

    def rewind(self, mark: tuple[int, int, int]) -> None:
        """Go back (or forth, within what was drawn) to a position :meth:`mark` gave."""
        self._pos, self._has32, self._u32 = mark

    def sync(self) -> None:
        """Leave the generator where numpy's own calls for these draws would have left it."""
        bitgen = self.rng.bit_generator
        assert isinstance(bitgen, np.random.PCG64)  # checked at construction
        bitgen.state = self._start
        bitgen.advance(self._pos)
        state = bitgen.state
        state["has_uint32"], state["uinteger"] = self._has32, self._u32
        bitgen.state = state


def stream(rng: np.random.Generator) -> Buffered | Direct:
    """The draws of ``rng``: buffered on PCG64 (numpy's default), direct otherwise."""
    return Buffered(rng) if type(rng.bit_generator) is np.random.PCG64 else Direct(rng)
