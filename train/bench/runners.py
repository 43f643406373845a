"""Where a benchmark's jobs run: processes on this machine, or tasks on a Ray cluster.

A runner takes the pending jobs and yields each one's :class:`~p3at_mj_train.bench.jobs.JobResult`
as it ends. :func:`run_local` runs them in ``spawn`` processes here (``--backend local``),
:func:`run_ray` as Ray tasks, one CPU each (``--backend ray``, ``ray.init(address=...)``; without
an address a local Ray instance is started). A local job writes its directory under ``OUT/runs/``
itself (:func:`p3at_mj_train.bench.stages.run_job`); a Ray job writes it on its node and sends it
back (:mod:`p3at_mj_train.bench.ray_tasks`), so the nodes of a cluster share no disk with the
driver, and need not have ``p3at-mj`` installed. A worker that dies comes back as a failed result,
never as an exception.
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import FrameType
from typing import Any

from p3at_mj.errors import InputError
from p3at_mj_train.bench.jobs import Job, JobResult
from p3at_mj_train.bench.ray_tasks import RayOptions, connect, receive, stop, submit
from p3at_mj_train.bench.stages import run_job
from p3at_mj_train.bench.workers import run_jobs


def run_local(jobs: Sequence[Job], workers: int) -> Iterator[JobResult]:
    """Run jobs in parallel processes on this machine (``spawn``: no state shared with us).

    A SIGINT or SIGTERM (to this process or its group) stops them as
    :mod:`p3at_mj_train.bench.workers` says: no queued job starts, the running ones stop
    resumable, and :class:`KeyboardInterrupt` is raised once they have.

    Args:
        jobs: The jobs.
        workers: Processes at once.

    Yields:
        Each job's result as it ends.
    """
    if jobs:
        yield from run_jobs(jobs, workers, run_job)


def run_ray(
    jobs: Sequence[Job],
    workers: int,
    address: str | None = None,
    options: RayOptions | None = None,
) -> Iterator[JobResult]:
    """Run jobs as Ray tasks, one CPU each, their results sent back to the driver.

    Each task runs its job in a folder of its own on the node it lands on and returns the job's
    files, which are filed in the job's directory here
    (:func:`~p3at_mj_train.bench.ray_tasks.receive`): the nodes need no disk shared with the
    driver. A Ctrl-C or SIGTERM (or a caller that stops reading) cancels the queued jobs and waits
    for the running ones to stop (:func:`~p3at_mj_train.bench.ray_tasks.stop`).

    Args:
        jobs: The jobs.
        workers: CPUs of the local Ray instance started when no ``address`` is given.
        address: The cluster to connect to (``ray.init(address=...)``), e.g. ``auto`` or
            ``HOST:6379``.
        options: The runtime environment, checkpoints, connection timeout.

    Yields:
        Each job's result as it ends.

    Raises:
        InputError: When ray is not installed or the cluster cannot be reached.
    """
    ray = import_ray()
    if not jobs:
        return
    options = options or RayOptions()
    started = not ray.is_initialized()
    if started:
        connect(ray, address, workers, options)
    previous = _sigterm_interrupts()
    try:
        refs = submit(ray, jobs, options)
        try:
            while refs:
                ready, _ = ray.wait(list(refs), num_returns=1)
                for ref in ready:
                    job = refs.pop(ref)
                    try:
                        outcome = ray.get(ref)
                    except Exception as exc:  # the task's worker died
                        yield _crashed(job, exc)
                        continue
                    yield receive(outcome, job)
        except (KeyboardInterrupt, GeneratorExit):
            if refs:
                stop(ray, refs)
            raise
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)
        if started:
            ray.shutdown()


def _sigterm_interrupts() -> Any:
    """Make SIGTERM a KeyboardInterrupt here (main thread only); the handler it replaced."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def interrupt(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    return signal.signal(signal.SIGTERM, interrupt)


def import_ray() -> Any:
    """Import ray, or fail with one line saying how to install it.

    Raises:
        InputError: When ray is not installed.
    """
    try:
        import ray
    except ImportError:
        raise InputError(
            "--backend ray needs ray: pip install 'p3at-mj[ray]' (or use --backend local)"
        ) from None
    return ray


def _crashed(job: Job, exc: BaseException) -> JobResult:
    message = f"worker died: {type(exc).__name__}: {exc}".splitlines()[0]
    return JobResult(job.name, False, error=message, log=str(Path(job.directory) / "job.log"))


__all__ = [
    "import_ray",
    "run_local",
    "run_ray",
]
