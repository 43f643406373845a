"""``python -m p3at_mj``: the ``p3at`` command, for an environment whose scripts are not on PATH."""

import sys

from p3at_mj.cli import main

sys.exit(main())
