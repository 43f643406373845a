"""Files every part writes the same way: atomic replacement, folder locks, the log line format.

A write that fails (a full disk) raises :class:`~p3at_mj.errors.WriteError` naming the file and
what was being written, and leaves no temporary file: the file holds what it held before.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import json
import logging
import os
import shutil
import socket
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from p3at_mj.errors import InputError, WriteError

FULL_BELOW_BYTES = 1 << 20
"""A disk with less space left than this is taken as full when a library's write error does not
say why it failed (torch, the MCAP writer)."""

LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"
"""The format of every log line, on the console (``p3at``) and in run and job log files."""


def atomic_write(
    path: Path,
    write: Callable[[Path], object],
    what: str = "",
    errors: tuple[type[Exception], ...] = (),
) -> None:
    """Write ``path`` so that readers see the old file or the whole new one, never a part.

    The temporary file is removed whatever stops the write (a full disk, a second Ctrl-C).

    Args:
        path: The file to (re)place.
        write: Writes the content to the temporary path it is given (``path`` + ``.tmp``).
        what: What the file holds, as a failure names it (default: the file's name).
        errors: Exceptions besides :class:`OSError` by which ``write`` reports a failed write
            (torch's ``RuntimeError``).

    Raises:
        WriteError: The file could not be written; ``path`` is as it was.
    """
    tmp = path.with_suffix(path.suffix + ".tmp")
    failures: tuple[type[Exception], ...] = (OSError, *errors)
    try:
        write(tmp)
        os.replace(tmp, path)
    except failures as exc:
        _remove(tmp)
        raise write_error(path, what or path.name, exc) from None
    except BaseException:
        _remove(tmp)
        raise


def write_json(path: Path, data: object, what: str = "") -> None:
    """Write ``data`` as indented JSON to ``path`` atomically (see :func:`atomic_write`)."""
    write_text(path, json.dumps(data, indent=2) + "\n", what)


def read_json_object(path: Path) -> dict[str, Any] | None:
    """The JSON object a file holds; None when it is missing, unreadable or not an object.

    For files an earlier attempt may have left in any state (a job's ``job.json``, a run's
    ``summary.json``), whose absence or damage means "start again", not an error.
    """
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


def same_as_written(stored: object, value: object) -> bool:
    """Whether ``stored``, read back from a JSON file, is ``value`` as JSON would write it.

    Tuples become lists and keys strings on the way, so ``value`` goes through JSON too.
    """
    return bool(stored == json.loads(json.dumps(value)))


def write_text(path: Path, text: str, what: str = "") -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically (see :func:`atomic_write`)."""
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"), what)


def replace_folder(new: Path, folder: Path) -> None:
    """Put the folder ``new`` in the place of ``folder``, whose old content goes whole.

    Both renames stay in one parent folder, so a reader finds the old folder or the new one;
    a stop between them leaves the old one as ``.<name>.replaced`` beside it, removed by the
    next replacement.
    """
    old = folder.with_name(f".{folder.name}.replaced")
    if old.exists():
        shutil.rmtree(old)
    if folder.exists():
        folder.rename(old)
    new.rename(folder)
    if old.exists():
        shutil.rmtree(old)


def write_error(path: Path, what: str, exc: BaseException) -> WriteError:
    """The one-line error of a failed write of ``what`` to ``path``, from its cause ``exc``."""
    if isinstance(exc, OSError) and exc.strerror:
        reason = exc.strerror
    elif _disk_full(path.parent):  # a library's own error (torch, the MCAP writer) of a full disk
        reason = os.strerror(errno.ENOSPC)
    else:
        reason = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
    return WriteError(path, what, reason)


def _disk_full(folder: Path) -> bool:
    try:
        stat = os.statvfs(folder)
    except OSError:
        return False
    return stat.f_bavail * stat.f_frsize < FULL_BELOW_BYTES


def _remove(path: Path) -> None:
    with contextlib.suppress(OSError):
        path.unlink(missing_ok=True)


class AppendLog:
    """A file of whole lines appended one record at a time (a CSV log): never a half record.

    Each :meth:`append` goes to the file at once (no buffer); a write that fails (a full disk)
    cuts the file back to its end before the record and raises
    :class:`~p3at_mj.errors.WriteError`.

    Args:
        path: The file (created if missing).
        what: What a record is, as a failure names it (``a row of curves.csv``).
    """

    def __init__(self, path: Path, what: str) -> None:
        self.path, self.what = path, what
        try:
            self._fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o644)
        except OSError as exc:
            raise write_error(path, what, exc) from None

    def append(self, data: bytes) -> None:
        """Write one record whole, or leave the file as it was and raise ``WriteError``."""
        end = os.lseek(self._fd, 0, os.SEEK_END)
        view = memoryview(data)
        try:
            while view:
                view = view[os.write(self._fd, view) :]
        except OSError as exc:
            with contextlib.suppress(OSError):
                os.ftruncate(self._fd, end)
            raise write_error(self.path, self.what, exc) from None
        except BaseException:
            with contextlib.suppress(OSError):
                os.ftruncate(self._fd, end)
            raise

    def close(self) -> None:
        """Close the file."""
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


class FileLog(logging.FileHandler):
    """A log file that a full disk stops quietly: the records that do not fit are dropped.

    A run's own write error names the full disk once; the log file's failures (every record
    after it, and the close) add nothing but tracebacks on the console, so they are dropped.
    """

    def handleError(self, record: logging.LogRecord) -> None:  # noqa: N802 (logging's name)
        """Drop ``record``, which could not be written."""

    def close(self) -> None:
        """Close the file; what did not fit is lost."""
        with contextlib.suppress(OSError):
            super().close()


def file_log(path: Path) -> logging.FileHandler:
    """A handler that writes log records to ``path`` in :data:`LOG_FORMAT` (:class:`FileLog`)."""
    handler = FileLog(path)
    handler.setFormatter(logging.Formatter(LOG_FORMAT))
    return handler


LOCK_FILE = ".p3at.lock"
"""The lock file :func:`folder_lock` holds in a folder; it names the holder."""

_held: set[Path] = set()
_held_guard = threading.Lock()


@contextmanager
def folder_lock(path: str | Path, what: str) -> Iterator[Path]:
    """Hold ``path`` (created if missing) as its one writer while the block runs.

    The lock is a POSIX record lock on :data:`LOCK_FILE`, so the system drops it when the holder
    ends in any way (SIGKILL included) and a killed holder never leaves a stale lock; processes
    the holder forks do not inherit it. The file keeps the holder's command, pid and host for the
    refusal's message. A second lock of the same folder in the same process is refused too.

    Args:
        path: The folder (a run directory, a benchmark directory).
        what: The command that holds it, as the refusal names it (``p3at train``).

    Yields:
        The folder.

    Raises:
        InputError: Another writer holds the folder (the message names its command, pid and host).
    """
    folder = Path(path)
    folder.mkdir(parents=True, exist_ok=True)
    key = folder.resolve()
    lock = folder / LOCK_FILE
    with _held_guard:
        if key in _held:
            raise _in_use(folder, f"{what} in this process (pid {os.getpid()})")
        fd = os.open(lock, os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.lockf(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            os.close(fd)
            raise _in_use(folder, _holder(lock)) from None
        _held.add(key)
    try:
        holder = {"command": what, "pid": os.getpid(), "host": socket.gethostname()}
        os.ftruncate(fd, 0)
        os.pwrite(fd, (json.dumps(holder) + "\n").encode(), 0)
        yield folder
    finally:
        with _held_guard:
            _held.discard(key)
            os.close(fd)  # closing the file releases the lock


def _holder(lock: Path) -> str:
    """Who holds ``lock``, as its file says (read without opening a second lock)."""
    try:
        holder = json.loads(lock.read_text())
        return f"{holder['command']} (pid {holder['pid']} on {holder['host']})"
    except (OSError, ValueError, KeyError, TypeError):
        return "another process (still starting)"


def _in_use(folder: Path, holder: str) -> InputError:
    return InputError(f"{folder} is in use by {holder}; wait for it to end or choose another --out")
