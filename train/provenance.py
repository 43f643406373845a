"""Where a result came from: code version, package versions, hardware.

Training runs record it in ``summary.json``, evaluations in ``metrics.json``, benchmark reports
in ``report.json`` and their ``results/meta.json``. Beside the git commit, :func:`code_revision`
is a digest of the code and assets this process runs, which a Ray worker compares with the
driver's before it runs a job; :func:`node` names the machine (and the Ray node) a result came
from.
"""

from __future__ import annotations

import functools
import hashlib
import os
import platform
import subprocess
import sys
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

import p3at_mj
from p3at_mj import ASSETS_DIR, DYNAMICS, __version__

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


def node() -> dict[str, str]:
    """The machine this process runs on: its host name and, inside a Ray task, the Ray node id."""
    out = {"host": platform.node()}
    ray = sys.modules.get("ray")  # never imported here: only a process that runs Ray has it
    if ray is not None and ray.is_initialized():
        out["ray_node"] = str(ray.get_runtime_context().get_node_id())
    return out


@functools.cache
def code_revision() -> str:
    """A digest of the code and assets this process imports: ``p3at_mj``, ``p3at_mj_train``, assets.

    The same whether the packages come from a checkout, a wheel or a Ray runtime environment's
    copy: every file is hashed by its path relative to its package (the assets under
    ``assets/``), ``__pycache__`` left out.
    """
    roots = {
        "p3at_mj": Path(p3at_mj.__file__).resolve().parent,
        "p3at_mj_train": Path(__file__).resolve().parent,
        "assets": ASSETS_DIR.resolve(),
    }
    digest = hashlib.sha256()
    for label, root in roots.items():
        for path in sorted(root.rglob("*")):
            rel = path.relative_to(root)
            if not path.is_file() or "__pycache__" in rel.parts:
                continue
            if label != "assets" and root / rel.parts[0] == roots["assets"]:
                continue  # a wheel's p3at_mj/assets: hashed as the assets
            digest.update(f"{label}/{rel.as_posix()}\0".encode())
            digest.update(path.read_bytes())
    return digest.hexdigest()


def provenance(wall_s: float | None = None) -> dict[str, Any]:
    """Commit, code revision, dynamics, versions, hardware, node and (when given) the wall time.

    ``dynamics`` is :data:`p3at_mj.DYNAMICS`, the env ids' version suffix; the wall time is in
    seconds.
    """
    out: dict[str, Any] = {"git_commit": git_commit(), "code_revision": code_revision()}
    out["dynamics"] = DYNAMICS
    out["versions"] = versions()
    out["hardware"] = hardware()
    out["node"] = node()
    if wall_s is not None:
        out["wall_s"] = round(float(wall_s), 1)
    return out
