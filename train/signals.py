"""Stopping a run cleanly: the first SIGINT or SIGTERM asks the loop to stop at the episode end.

:class:`StopFlag` is what :class:`p3at_mj_train.loop.Trainer` and its validation look at; a second
SIGINT raises :class:`KeyboardInterrupt` at once. The flag also keeps the phase the run was in when
the stop came (:attr:`StopFlag.phase`, set by :meth:`StopFlag.during`), for the run's summary.

The processes under the learner (the actor, its world helper, the vector env's workers) ignore
both signals (:mod:`p3at_mj.ipc`): a signal to the whole process group is the learner's to handle,
and it closes them once it has stopped. A process whose own parent hands the stop on to it (a
benchmark job, :mod:`p3at_mj_train.bench.workers`) calls :func:`stop_on` first: its flags then
listen to that one signal, which the parent sends once per stop it gets.
"""

from __future__ import annotations

import contextlib
import logging
import signal
from collections.abc import Iterator
from types import FrameType
from typing import Any

log = logging.getLogger(__name__)

TRAINING = "training"
"""The phase of a run outside its validations and checkpoint writes."""

_STOP_SIGNALS: list[int] = [signal.SIGINT, signal.SIGTERM]


def stop_on(signum: int) -> None:
    """Make every :class:`StopFlag` of this process listen to ``signum`` alone.

    SIGINT and SIGTERM are then ignored here: the parent that sends ``signum`` is the one to
    handle them (a Ctrl-C or a SIGTERM to the process group reaches it too), so that each stop
    counts once.

    Args:
        signum: The signal the parent sends for a stop (a second one aborts).
    """
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, signal.SIG_IGN)
    _STOP_SIGNALS[:] = [signum]


class StopFlag:
    """Set by SIGINT/SIGTERM (or :func:`stop_on`'s signal): finish the episode, checkpoint, exit.

    A second signal aborts.

    Args:
        phase: The phase the run starts in.

    Attributes:
        requested: Whether a stop was requested.
        phase: The phase the run is in (:data:`TRAINING` outside :meth:`during`).
        stopped_in: The phase the run was in when the stop was requested, or None.
    """

    def __init__(self, phase: str = TRAINING) -> None:
        self.requested = False
        self.phase = phase
        self.stopped_in: str | None = None
        self._previous: dict[int, Any] = {}

    def __call__(self) -> bool:
        """Whether a stop was requested."""
        return self.requested

    def request(self) -> None:
        """Ask for a stop (as the first signal does), noting the phase it came in."""
        if not self.requested:
            self.requested = True
            self.stopped_in = self.phase

    @contextlib.contextmanager
    def during(self, phase: str) -> Iterator[None]:
        """Name the phase the run is in for the block's duration (a stop in it notes the name)."""
        outer, self.phase = self.phase, phase
        try:
            yield
        finally:
            self.phase = outer

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.request()
        log.warning(
            "signal %d during %s: stopping at the end of this episode (again to abort)",
            signum,
            self.phase,
        )

    def install(self) -> None:
        """Install the handlers (main thread only; elsewhere a no-op)."""
        try:
            for sig in _STOP_SIGNALS:
                self._previous[sig] = signal.signal(sig, self._handle)
        except ValueError:
            self._previous.clear()

    def restore(self) -> None:
        """Put the previous handlers back."""
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()
