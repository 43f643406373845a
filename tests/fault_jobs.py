"""Stand-in benchmark jobs for the runner's stop tests, and the script that runs them.

``python fault_jobs.py OUT N WORKERS`` runs N :func:`waiting_job` jobs through
:func:`p3at_mj_train.bench.workers.run_jobs`, ``WORKERS`` at once, and exits 130 when a stop
ended it. A job marks ``started`` with its pid, waits for a stop as a training does (a
:class:`~p3at_mj_train.signals.StopFlag`) and marks how it ended.
"""

from __future__ import annotations

import logging
import os
import sys
import time
from pathlib import Path

from p3at_mj_train.bench.jobs import Job, JobResult
from p3at_mj_train.bench.workers import run_jobs
from p3at_mj_train.signals import StopFlag

WAIT_S = 60.0
"""How long a job waits for a stop before it ends on its own."""


def job(out: Path, k: int) -> Job:
    """The ``k``-th stand-in job, its directory under ``out``."""
    return Job(f"job{k}", "waiting", k, None, (), "paper", str(out / f"job{k}"))


def waiting_job(job: Job) -> JobResult:
    """Wait for a stop (a StopFlag, as a training waits); a second one aborts."""
    directory = Path(job.directory)
    directory.mkdir(parents=True, exist_ok=True)
    flag = StopFlag()
    flag.install()
    try:
        (directory / "started").write_text(str(os.getpid()))
        deadline = time.monotonic() + WAIT_S
        while not flag() and time.monotonic() < deadline:
            time.sleep(0.02)
        (directory / "stopped").write_text("stop" if flag() else "none")
        time.sleep(0.5)  # the end of the episode
    except KeyboardInterrupt:
        (directory / "stopped").write_text("abort")
        raise
    finally:
        flag.restore()
    return JobResult(job.name, not flag(), error="interrupted" if flag() else None)


def main(out: Path, n: int, workers: int) -> int:
    """Run the stand-in jobs; 130 when a stop ended the run, else 0."""
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(message)s")
    try:
        for result in run_jobs([job(out, k) for k in range(n)], workers, waiting_job):
            logging.info("result %s ok=%s error=%s", result.name, result.ok, result.error)
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])))
