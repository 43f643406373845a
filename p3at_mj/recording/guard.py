"""Ctrl-C and signal handlers never land in the middle of an MCAP record.

A ``KeyboardInterrupt`` raised in the middle of a record would leave the writer's chunk
half-written, and a signal handler that closes the recorder there would finish a file around a
partial record. Masking the signal does not help: a process-directed SIGINT may be taken by any
thread (BLAS workers, for one), and Python then runs the handler in the main thread at the next
bytecode. So while any recorder with a file is open and SIGINT has Python's default handler,
:class:`SigintGuard`'s handler replaces it; inside a write it only notes the interrupt, which is
raised as soon as the write is complete. A handler the application installs (the trainer's) may
close the recorder at any time: a close requested during a write is carried out right after it
(:class:`WriteGuard`).
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any


class SigintGuard:
    """Defers Ctrl-C while any recorder is inside the MCAP writer (module docstring)."""

    def __init__(self) -> None:
        self.busy = 0
        self.pending = False
        self.users = 0
        self.installed = False

    def handler(self, signum: int, frame: Any) -> None:
        """The SIGINT handler: note the interrupt inside a write, else raise it."""
        if self.busy:
            self.pending = True
            return
        raise KeyboardInterrupt

    def acquire(self) -> None:
        """A recorder opened a file: install the handler over Python's default one."""
        self.users += 1
        if self.installed or threading.current_thread() is not threading.main_thread():
            return
        if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
            signal.signal(signal.SIGINT, self.handler)
            self.installed = True

    def release(self) -> None:
        """A recorder closed its file: the last one puts Python's default handler back."""
        self.users = max(self.users - 1, 0)
        if self.users or not self.installed:
            return
        if threading.current_thread() is threading.main_thread():
            if signal.getsignal(signal.SIGINT) == self.handler:
                signal.signal(signal.SIGINT, signal.default_int_handler)
            self.installed = False

    def raise_pending(self) -> None:
        """Raise the ``KeyboardInterrupt`` that arrived during a write, once none is under way."""
        if self.pending and not self.busy:
            self.pending = False
            raise KeyboardInterrupt


SIGINT_GUARD = SigintGuard()
"""The process's guard, shared by its recorders."""


class WriteGuard:
    """One recorder's writes: while one is under way, a close waits and Ctrl-C is deferred.

    Args:
        close: The recorder's close, run right after a write during which it was asked for.
    """

    def __init__(self, close: Callable[[], None]) -> None:
        self.busy = False
        self.close_pending = False
        self._close = close

    def __enter__(self) -> WriteGuard:
        self.busy = True
        SIGINT_GUARD.busy += 1
        return self

    def __exit__(self, *exc: object) -> None:
        """End a write: carry out a close and raise a Ctrl-C that arrived during it."""
        self.busy = False
        SIGINT_GUARD.busy -= 1
        if self.close_pending:
            self.close_pending = False
            self._close()
        SIGINT_GUARD.raise_pending()

    @contextmanager
    def closing(self) -> Iterator[None]:
        """The last write, the file's close: the process's guard is released after it."""
        self.busy = True
        SIGINT_GUARD.busy += 1
        try:
            yield
        finally:
            self.busy = False
            SIGINT_GUARD.busy -= 1
            SIGINT_GUARD.release()
