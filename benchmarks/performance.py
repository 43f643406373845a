"""Record what a benchmark script prints into ``docs/performance.md``, with how it was measured.

Every timing script under ``benchmarks/`` takes ``--record``: the lines it prints go, unchanged,
into a section of ``docs/performance.md`` of its own (between ``<!-- begin NAME -->`` and
``<!-- end NAME -->``, NAME the script and its arguments: a run of the same command replaces its
section, another command gets one of its own), under the command that printed them, the revision,
the date and the machine. The project's measured figures live there and nowhere else: docstrings
and help texts say what a mechanism does, the page says what it measured, on which machine, so a
figure can always be traced and redone.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import io
import os
import platform
import re
import shlex
import subprocess
import sys
from collections.abc import Iterator, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
"""This tree's root."""

PAGE_PATH = "docs/performance.md"
"""The page the figures are recorded in, from the tree's root."""

PAGE = ROOT / PAGE_PATH
"""The page, as a path."""


def add_record_flag(parser: argparse.ArgumentParser) -> None:
    """Give a benchmark script's parser the ``--record`` flag."""
    parser.add_argument(
        "--record",
        action="store_true",
        help="also write what this run prints into its section of docs/performance.md",
    )


def machine() -> str:
    """One line naming the machine: CPU model, cores, memory, Python and the key packages."""
    model = platform.processor() or platform.machine()
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    memory = ""
    with contextlib.suppress(OSError, ValueError, IndexError):
        kib = int(Path("/proc/meminfo").read_text().split()[1])
        memory = f", {kib / 2**20:.0f} GiB"
    versions = []
    for name in ("mujoco", "torch", "numpy"):
        with contextlib.suppress(Exception):
            versions.append(f"{name} {__import__(name).__version__}")
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return f"{model}, {cores} cores{memory}; Python {platform.python_version()}, " + ", ".join(
        versions
    )


def revision() -> str:
    """This tree's commit, with ``+changes`` when a tracked file but the page differs from it."""
    try:
        head = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        ).stdout.strip()
        dirty = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no", "--", ".", f":!{PAGE_PATH}"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return head + ("+changes" if dirty else "")


def section(name: str, command: str, output: str) -> str:
    """The markdown section of one recorded run (markers included)."""
    stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M UTC")
    return (
        f"<!-- begin {name} -->\n"
        f"`{command}` at `{revision()}`, {stamp}, on {machine()}:\n\n"
        f"```\n{output.rstrip()}\n```\n"
        f"<!-- end {name} -->"
    )


def write_section(name: str, text: str, page: Path | None = None) -> None:
    """Replace ``name``'s section of ``page`` (:data:`PAGE`) with ``text``, or add it at the end."""
    page = PAGE if page is None else page
    old = page.read_text() if page.exists() else "# Performance\n"
    pattern = re.compile(
        rf"<!-- begin {re.escape(name)} -->.*?<!-- end {re.escape(name)} -->", re.DOTALL
    )
    if pattern.search(old):
        new = pattern.sub(lambda _: text, old, count=1)
    else:
        new = old.rstrip() + "\n\n" + text + "\n"
    page.write_text(new)


class _Tee(io.TextIOBase):
    """Writes to the real stream and keeps a copy."""

    def __init__(self, stream: io.TextIOBase) -> None:
        self.stream = stream
        self.kept = io.StringIO()

    def write(self, text: str) -> int:
        self.stream.write(text)
        self.stream.flush()
        return self.kept.write(text)


@contextlib.contextmanager
def recorded(script: str, argv: Sequence[str] | None = None) -> Iterator[None]:
    """Inside this block, what the script prints is also recorded when ``--record`` is given.

    Args:
        script: The script's ``__file__``; its file name and the arguments name the section.
        argv: The script's arguments (default ``sys.argv[1:]``); the script's own parser takes
            ``--record`` too (:func:`add_record_flag`), so that its ``--help`` lists it.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--record" not in argv:
        yield
        return
    tee = _Tee(sys.stdout)  # type: ignore[arg-type]
    with contextlib.redirect_stdout(tee):  # type: ignore[type-var]
        yield
    args = [a for a in argv if a != "--record"]
    command = shlex.join(["python", f"benchmarks/{Path(script).name}", *args])
    name = shlex.join([Path(script).name, *args])
    write_section(name, section(name, command, tee.kept.getvalue()))
