"""numpy's BLAS runs on one thread in the processes of p3at-mj, unless the user says otherwise."""

from __future__ import annotations

import os
import subprocess
import sys

PROBE = (
    "import os, sys; {first}import p3at_mj; "
    "print(os.environ.get('OPENBLAS_NUM_THREADS'), p3at_mj.NUMPY_FIRST)"
)


def _probe(first: str, **env: str) -> str:
    environ = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"} | env
    code = PROBE.format(first=first)
    done = subprocess.run(
        [sys.executable, "-c", code], env=environ, capture_output=True, text=True, check=True
    )
    return done.stdout.strip()


def test_p3at_mj_sets_one_blas_thread_before_numpy_loads() -> None:
    assert _probe("") == "1 False"
    assert _probe("", OPENBLAS_NUM_THREADS="4") == "4 False"  # the user's own setting is kept


def test_numpy_loaded_first_is_noticed() -> None:
    assert _probe("import numpy; ") == "1 True"  # set, but too late for this process
    assert _probe("import numpy; ", OPENBLAS_NUM_THREADS="2") == "2 False"
