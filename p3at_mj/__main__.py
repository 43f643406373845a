"""``python -m p3at_mj``: the ``p3at`` command, for an environment whose scripts are not on PATH."""

from p3at_mj.cli import run

run()
