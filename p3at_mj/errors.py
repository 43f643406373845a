"""Errors the library raises on bad input; the CLI turns them into one clear line."""

from __future__ import annotations


class P3atError(Exception):
    """Base class of every error caused by user input (files, arguments, configuration).

    Attributes:
        exit_code: The exit status the ``p3at`` command returns for this error.
    """

    exit_code: int = 2


class InputError(P3atError, ValueError):
    """A value given by the user is out of range or of the wrong kind."""


class FileFormatError(P3atError, ValueError):
    """A file is missing, truncated or holds a field with a bad value.

    The message always names the file, the field and the offending value.
    """

    def __init__(self, path: object, field: str, value: object, problem: str) -> None:
        self.path = str(path)
        self.field = field
        self.value = value
        self.problem = problem
        shown = repr(value)
        if len(shown) > 80:
            shown = shown[:77] + "..."
        super().__init__(f"{self.path}: field '{field}' = {shown}: {problem}")


class CheckFailedError(P3atError):
    """A validation command found a problem (``p3at worlds check`` exits 1 with this)."""

    exit_code = 1


class WriteError(P3atError):
    """A file could not be written (a full disk, a read-only folder).

    The message names the file and what was being written; whatever the file held before is intact.

    Attributes:
        path: The file.
        what: What was being written (``the checkpoint``, ``a row of curves.csv``).
    """

    exit_code = 1

    def __init__(self, path: object, what: str, reason: str) -> None:
        self.path = str(path)
        self.what = what
        super().__init__(f"cannot write {what} to {self.path}: {reason}")
