"""Stopping a run cleanly: the first SIGINT or SIGTERM asks the loop to stop at the episode end.

:class:`StopFlag` is what :class:`p3at_mj_train.loop.Trainer` and its validation look at; a second
SIGINT raises :class:`KeyboardInterrupt` at once.
"""

from __future__ import annotations

import logging
import signal
from types import FrameType
from typing import Any

log = logging.getLogger(__name__)


class StopFlag:
    """Set by SIGINT/SIGTERM: finish the episode, checkpoint, exit (a second SIGINT aborts)."""

    def __init__(self) -> None:
        self.requested = False
        self._previous: dict[int, Any] = {}

    def __call__(self) -> bool:
        """Whether a stop was requested."""
        return self.requested

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.requested:
            raise KeyboardInterrupt
        self.requested = True
        log.warning("signal %d: stopping at the end of this episode (again to abort)", signum)

    def install(self) -> None:
        """Install the handlers (main thread only; elsewhere a no-op)."""
        try:
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)
        except ValueError:
            self._previous.clear()

    def restore(self) -> None:
        """Put the previous handlers back."""
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()
