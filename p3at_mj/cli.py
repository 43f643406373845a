"""The one ``p3at`` command: ``worlds``, ``train``, ``eval``, ``bench``, ``leaderboard``, ``log``.

Each subcommand lives in its own module, which exposes ``register(subparsers, name, help_text)``;
the module is imported only when needed so that ``p3at --help`` stays fast and the library never
imports torch unless a learning subcommand runs. ``python -m p3at_mj`` runs the same command.
Every parser's help goes through :func:`plain_text`.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import re
import signal
import sys
import textwrap
from collections.abc import Sequence
from typing import Any, TypeAlias

from p3at_mj import __version__
from p3at_mj.errors import P3atError
from p3at_mj.files import LOG_FORMAT

log = logging.getLogger("p3at")

#: Subcommand name -> (module providing ``register``, one-line help).
SUBCOMMANDS: dict[str, tuple[str, str]] = {
    # Each subcommand is added here by the module that implements it.
    "worlds": ("p3at_mj.worlds.cli", "generate, show and check obstacle worlds"),
    "log": ("p3at_mj.recording.cli", "summarise MCAP logs"),
    "fidelity": ("p3at_mj.fidelity.cli", "measure the robot's physics and write its fidelity card"),
    "train": ("p3at_mj_train.cli", "train a DQN (classic or improved) headless"),
    "eval": ("p3at_mj_train.cli", "evaluate a trained policy or a planner (APF, DWA) on a suite"),
    "bench": ("p3at_mj_train.bench.cli", "compare presets over seeds and write a report"),
    "leaderboard": (
        "p3at_mj_train.bench.cli",
        "rank every method of verified benchmark folders (docs/leaderboard.md)",
    ),
    "failures": ("p3at_mj_train.cli", "classify the failed episodes of evaluation logs (MCAP)"),
}


Subparsers: TypeAlias = "argparse._SubParsersAction[argparse.ArgumentParser]"
"""What a subcommand module's ``register`` adds its parser to."""


_ROLE = re.compile(r":[a-z]+(?::[a-z]+)?:`(?P<body>[^`]+)`")
_TARGET = re.compile(r"(?P<text>.+?)\s*<[^<>]+>")
_LITERAL = re.compile(r"``(?P<body>[^`]+)``")
_INTERPRETED = re.compile(r"`(?P<body>[^`]+)`")


def _role_text(match: re.Match[str]) -> str:
    """What a reader sees of a role: its text before ``<target>``, the last part after ``~``."""
    body = match["body"]
    titled = _TARGET.fullmatch(body)
    if titled:
        return titled["text"]
    return body.removeprefix("~").rsplit(".", 1)[-1] if body.startswith("~") else body


def plain_text(text: str) -> str:
    """A help text without its reStructuredText markup.

    Help texts are written in the docstrings' markup (the configuration fields' help is their
    docstring); a terminal shows them plain: ``:class:`~a.B``` -> ``B``, ``:func:`f``` -> ``f``,
    a role's ``text <target>`` -> ``text``, double and single back-quotes dropped.

    Args:
        text: The text with markup.

    Returns:
        The text a person reads.
    """
    text = _ROLE.sub(_role_text, text)
    text = _LITERAL.sub(r"\g<body>", text)
    return _INTERPRETED.sub(r"\g<body>", text)


class PlainHelpFormatter(argparse.HelpFormatter):
    """Formats every description and option help through :func:`plain_text`."""

    def _format_text(self, text: str) -> str:
        return super()._format_text(plain_text(text))

    def _expand_help(self, action: argparse.Action) -> str:
        return plain_text(super()._expand_help(action))

    def _split_lines(self, text: str, width: int) -> list[str]:
        # never inside a hyphenated name (apf-best, --total-steps) or a long path
        text = " ".join(text.split())
        return textwrap.wrap(text, width, break_on_hyphens=False, break_long_words=False)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        text = " ".join(text.split())
        return textwrap.fill(
            text,
            width,
            initial_indent=indent,
            subsequent_indent=indent,
            break_on_hyphens=False,
            break_long_words=False,
        )


class HelpParser(argparse.ArgumentParser):
    """The parser of ``p3at`` and of each subcommand: its help is plain text."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", PlainHelpFormatter)
        super().__init__(*args, **kwargs)


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    """Build the argument parser; only the subcommand named in ``argv`` is imported.

    Args:
        argv: The command line without the program name; used to pick which subcommand module
            to import (all of them for ``--help``).

    Returns:
        The parser.
    """
    parser = HelpParser(
        prog="p3at",
        description="p3at-mj: deep-RL path planning for a Pioneer 3-AT in MuJoCo.",
    )
    parser.add_argument("--version", action="version", version=f"p3at-mj {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log debug messages")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = next((a for a in (argv or []) if not a.startswith("-")), None)
    for name, (module_name, help_text) in SUBCOMMANDS.items():
        if wanted in SUBCOMMANDS and name != wanted:
            sub.add_parser(name, help=help_text)
            continue
        importlib.import_module(module_name).register(sub, name, help_text)
    return parser


OS_ERROR_TEXT: dict[type[OSError], str] = {
    FileExistsError: "a file is in the way where a folder is to be made (give another path)",
    NotADirectoryError: "a file stands where a folder is expected on this path",
    IsADirectoryError: "is a folder, where a file is expected",
    PermissionError: "permission denied",
}
"""What the OS errors a user's paths cause mean, in the terms of the command line."""


def os_error_text(exc: OSError) -> str:
    """One line for an OS error on a path: the path first, then what went wrong in plain words.

    Args:
        exc: The error, ``filename`` set where the OS names the path.

    Returns:
        The message, without the command's prefix.
    """
    what = next((t for k, t in OS_ERROR_TEXT.items() if isinstance(exc, k)), None)
    text = what or exc.strerror or str(exc)
    return f"{exc.filename}: {text}" if exc.filename else text


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``p3at`` command.

    Args:
        argv: Arguments without the program name; ``sys.argv[1:]`` when omitted.

    Returns:
        The exit status: 0 on success, 2 on bad input, 1 when a check fails, 130 on Ctrl-C.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    logging.basicConfig(
        level=logging.DEBUG if args.verbose else logging.INFO,
        format=LOG_FORMAT,
        datefmt="%H:%M:%S",
    )
    logging.getLogger("OpenGL").setLevel(logging.WARNING)  # PyOpenGL's import chatter
    if not getattr(args, "func", None):
        parser.print_help()
        return 0 if args.command is None else 2
    try:
        return int(args.func(args) or 0)
    except P3atError as exc:
        print(f"p3at {args.command}: error: {exc}", file=sys.stderr)
        return exc.exit_code
    except OSError as exc:  # an unwritable --out, a folder where a file was expected, a full disk
        print(f"p3at {args.command}: error: {os_error_text(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"p3at {args.command}: interrupted", file=sys.stderr)
        return 130


def run() -> None:
    """The ``p3at`` program: :func:`main`, then exit with its status.

    Once a command has its status (a stopped run's 130 included), a further Ctrl-C, say the second
    of two pressed while the run was closing, is ignored during the interpreter's shutdown rather
    than ending the process by the signal with another status.
    """
    status = main()
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    sys.exit(status)


if __name__ == "__main__":  # pragma: no cover
    run()
