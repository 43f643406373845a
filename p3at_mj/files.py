"""Files every part writes the same way: atomic replacement, folder locks, the log line format."""

from __future__ import annotations

import fcntl
import json
import logging
import os
import socket
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path

from p3at_mj.errors import InputError

LOG_FORMAT = "%(asctime)s %(levelname)s %(name)s: %(message)s"
"""The format of every log line, on the console (``p3at``) and in run and job log files."""


def atomic_write(path: Path, write: Callable[[Path], object]) -> None:
    """Write ``path`` so that readers see the old file or the whole new one, never a part.

    Args:
        path: The file to (re)place.
        write: Writes the content to the temporary path it is given (``path`` + ``.tmp``).
    """
    tmp = path.with_suffix(path.suffix + ".tmp")
    write(tmp)
    os.replace(tmp, path)


def file_log(path: Path) -> logging.FileHandler:
    """A handler that writes log records to ``path`` in :data:`LOG_FORMAT`."""
    handler = logging.FileHandler(path)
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
