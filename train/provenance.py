"""Where a result came from: code version, package versions, hardware.

Training runs record it in ``summary.json``, evaluations in ``metrics.json``, benchmark reports
in ``report.json`` and their ``results/meta.json``.
"""

from __future__ import annotations

import os
import platform
import subprocess
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

from p3at_mj import __version__

PACKAGES = ("torch", "numpy", "mujoco", "gymnasium")
"""The packages whose versions are recorded beside Python's and p3at-mj's."""


def git_commit() -> str | None:
    """The checkout's commit, with ``-dirty`` when tracked files differ; None outside git."""
    here = Path(__file__).resolve().parent

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", *args], capture_output=True, text=True, timeout=5, cwd=here, check=False
        ).stdout.strip()

    try:
        commit = git("rev-parse", "HEAD") or None
        dirty = git("status", "--porcelain", "--untracked-files=no")
    except (OSError, subprocess.SubprocessError):
        return None
    return f"{commit}-dirty" if commit and dirty else commit


def versions() -> dict[str, str]:
    """Python's, p3at-mj's and :data:`PACKAGES`' versions (``unknown`` for one not installed)."""
    out = {"python": platform.python_version(), "p3at-mj": __version__}
    for pkg in PACKAGES:
        try:
            out[pkg] = importlib_metadata.version(pkg)
        except importlib_metadata.PackageNotFoundError:
            out[pkg] = "unknown"
    return out


def cpu_model() -> str:
    """The CPU's model name (from ``/proc/cpuinfo`` on Linux, else ``platform.processor``)."""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def hardware() -> dict[str, Any]:
    """The machine: OS, architecture, CPU model, cores usable by this process."""
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        cores = os.cpu_count() or 1
    return {
        "system": f"{platform.system()} {platform.release()}",
        "machine": platform.machine(),
        "cpu": cpu_model(),
        "cores": cores,
    }


def provenance(wall_s: float | None = None) -> dict[str, Any]:
    """Commit, versions, hardware and (when given) the wall time in seconds."""
    out: dict[str, Any] = {"git_commit": git_commit(), "versions": versions()}
    out["hardware"] = hardware()
    if wall_s is not None:
        out["wall_s"] = round(float(wall_s), 1)
    return out
