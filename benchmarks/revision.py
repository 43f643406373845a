"""Run a measurement in another git revision's tree: ``git archive REV`` unpacked into a folder.

Used by ``train_speed.py --base`` and ``env_speed.py --base``: each run is a fresh process of its
own tree (``PYTHONPATH`` at the tree, this venv's packages), so two revisions are measured in one
run of a script, in alternating rounds.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path

HERE = Path(__file__).resolve().parent.parent
"""This tree's root."""


@contextlib.contextmanager
def exported(rev: str) -> Iterator[Path]:
    """A temporary folder holding revision ``rev``'s files."""
    with tempfile.TemporaryDirectory() as tmp:
        archive = subprocess.run(
            ["git", "archive", rev], cwd=HERE, check=True, capture_output=True
        ).stdout
        subprocess.run(["tar", "-x", "-C", tmp], input=archive, check=True)
        yield Path(tmp)


def run_in(root: Path, code: str, *args: object) -> float:
    """Run ``code`` with ``args`` in a fresh process of the tree at ``root``; its last number."""
    return numbers_in(root, code, *args)[-1]


def numbers_in(root: Path, code: str, *args: object) -> list[float]:
    """Run ``code`` with ``args`` in a fresh process of the tree at ``root``; the numbers it prints.

    A tree whose ``train/`` installs as ``p3at_mj_train`` gets that name through a link to its own
    ``train/``, so that the tree's training code runs rather than this venv's installed one.
    """
    with tempfile.TemporaryDirectory() as links:
        path = [str(root)]
        if "p3at_mj_train" in (root / "pyproject.toml").read_text():
            (Path(links) / "p3at_mj_train").symlink_to(root / "train")
            path.append(links)
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(path)}
        out = subprocess.run(
            [sys.executable, "-c", code, *map(str, args)],
            cwd=root,
            env=env,
            check=True,
            capture_output=True,
            text=True,
        ).stdout
    return [float(word) for word in out.split()]
