"""Helpers of the fault tests: processes under a command, waiting, shared memory segments."""

from __future__ import annotations

import contextlib
import os
import signal
import subprocess
import time
from collections.abc import Callable
from pathlib import Path

TESTS = Path(__file__).resolve().parent
PROC = Path("/proc/self/stat").exists()


def wait_for(check: Callable[[], bool], seconds: float) -> bool:
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if check():
            return True
        time.sleep(0.05)
    return check()


def descendants(pid: int) -> list[int]:
    """The live processes under ``pid`` (re-parented ones are found by their group)."""
    children: dict[int, list[int]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError):
                fields = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                if fields[0] != "Z":
                    children.setdefault(int(fields[1]), []).append(int(entry.name))
    found, todo = [], [pid]
    while todo:
        for child in children.get(todo.pop(), []):
            found.append(child)
            todo.append(child)
    return found


def alive(pids: list[int]) -> list[int]:
    """The ones of ``pids`` still running (zombies are not)."""
    left = []
    for pid in pids:
        with contextlib.suppress(OSError):
            if Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z":
                left.append(pid)
    return left


def stop_when(
    cmd: list[str],
    ready: Callable[[], bool],
    stop: Callable[[subprocess.Popen[str]], None],
    seconds: float = 300,
) -> tuple[subprocess.Popen[str], str]:
    """Run ``cmd`` in a session of its own, ``stop`` it once ``ready``; its stderr.

    Whatever is left of its process group is killed afterwards.
    """
    proc = subprocess.Popen(
        cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    try:
        assert wait_for(ready, seconds), "the command did not get going"
        stop(proc)
        _, err = proc.communicate(timeout=seconds)
    finally:
        with contextlib.suppress(ProcessLookupError):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
    return proc, err


def segments() -> set[str]:
    shm = Path("/dev/shm")
    return {p.name for p in shm.glob("psm_*")} if shm.is_dir() else set()


def one_error_line(err: str) -> str:
    lines = [line for line in err.splitlines() if "error:" in line]
    assert len(lines) == 1 and "Traceback" not in err, err
    return lines[0]
