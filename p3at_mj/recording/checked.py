"""A recorder whose failed writes (a full disk) end as one clear error and an honest file.

:class:`CheckedRecorder` wraps a :class:`~p3at_mj.recording.Recorder` (the training log, an
evaluation's log): an ``OSError`` or the MCAP writer's ``RuntimeError`` from any of its methods
becomes a :class:`~p3at_mj.errors.WriteError` naming the file and the log, and so does a
failure the SDK only logs (:class:`~p3at_mj.recording.sinks.SdkWriteFailures`). A file whose write
failed misses the messages after the failure, so it must not read as a whole log: its close
leaves it without the MCAP footer, and :func:`~p3at_mj.recording.read_summary` (``p3at
log``) reads it up to its last complete record and says it is truncated.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from p3at_mj.files import write_error
from p3at_mj.recording.reader import MCAP_MAGIC
from p3at_mj.recording.recorder import Recorder
from p3at_mj.recording.sinks import sdk_write_failures

WRITE_FAILURES: tuple[type[Exception], ...] = (OSError, RuntimeError)
"""What a recorder's write raises when the disk is full: an ``OSError``, or foxglove-sdk's
``RuntimeError``."""


class CheckedRecorder:
    """A :class:`~p3at_mj.recording.Recorder` whose write failures are one ``WriteError``.

    Every method and attribute is the recorder's. After a failed write the recorder is closed
    (any further failure of the close is the same failure) and its file is marked truncated; the
    other methods then do nothing, so a caller's ``finally`` that closes the log does not hide
    the first error.

    Args:
        recorder: The recorder.
        path: Its file, as the error names it when the recorder has none of its own yet.
        what: The log, as the error names it (``the training log``, ``the evaluation log``).
    """

    def __init__(self, recorder: Recorder, path: Path, what: str) -> None:
        self.recorder, self.path, self.what = recorder, path, what
        self.failed = False
        self._sdk = sdk_write_failures()

    def __getattr__(self, name: str) -> Any:
        method = getattr(self.recorder, name)
        if not callable(method):
            return method

        def checked(*args: Any, **kwargs: Any) -> Any:
            return None if self.failed else self._call(method, *args, **kwargs)

        return checked

    def close(self) -> None:
        """Close the recorder; a failure is a ``WriteError`` and leaves the file truncated."""
        if not self.failed:
            self._call(self.recorder.close)

    def _call(self, method: Callable[..., Any], *args: Any, **kwargs: Any) -> Any:
        """``method(*args, **kwargs)``, a write failure in it (raised or logged) a WriteError."""
        sdk = self._sdk
        seen = sdk.count
        sdk.watching += 1
        try:
            result = method(*args, **kwargs)
        except WRITE_FAILURES as exc:
            raise self._failure(exc) from None
        finally:
            sdk.watching -= 1
        if sdk.count != seen:  # the SDK logged a failed write instead of raising it
            raise self._failure(sdk.last)
        return result

    def _failure(self, exc: BaseException) -> Exception:
        """Close the recorder after ``exc``, mark its file truncated; the error to raise."""
        paths = self.recorder.paths
        path = paths[-1] if paths else self.path
        self.failed = True
        self._sdk.watching += 1  # the close's own failures are this one
        try:
            with contextlib.suppress(*WRITE_FAILURES):
                self.recorder.close()
        finally:
            self._sdk.watching -= 1
        mark_truncated(path)
        return write_error(path, self.what, exc)


FOOTER_BYTES = 1 + 8 + 8 + 8 + 4
"""An MCAP footer record: opcode, record length, summary start, summary offset start, CRC."""

FOOTER_OPCODE = 0x02


def mark_truncated(path: Path) -> None:
    """Cut the footer and closing magic off the MCAP file ``path``, so that it reads as truncated.

    A file that does not end with them (one cut short by the failure itself) is left alone.
    """
    tail = FOOTER_BYTES + len(MCAP_MAGIC)
    with contextlib.suppress(OSError):
        size = path.stat().st_size
        if size < tail + len(MCAP_MAGIC):
            return
        with path.open("rb+") as f:
            f.seek(size - tail)
            end = f.read()
            if end[0] == FOOTER_OPCODE and end.endswith(MCAP_MAGIC):
                os.ftruncate(f.fileno(), size - tail)
