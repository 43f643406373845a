"""Where a benchmark's jobs run: processes on this machine, or tasks on a Ray cluster.

A runner takes the pending jobs and yields each one's :class:`~p3at_mj_train.bench.jobs.JobResult`
as it ends. :func:`run_local` runs them in ``spawn`` processes here (``--backend local``),
:func:`run_ray` as Ray tasks, one CPU each (``--backend ray``, ``ray.init(address=...)``; without
an address a local Ray instance is started). Either way each job writes its directory under
``OUT/runs/`` itself (:func:`p3at_mj_train.bench.stages.run_job`), so a Ray cluster needs ``OUT``
on a filesystem its nodes share, and ``p3at-mj`` installed on them. A worker that dies comes back
as a failed result, never as an exception.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from p3at_mj.errors import InputError
from p3at_mj_train.bench.jobs import Job, JobResult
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


def run_ray(jobs: Sequence[Job], workers: int, address: str | None = None) -> Iterator[JobResult]:
    """Run jobs as Ray tasks, one CPU each.

    Args:
        jobs: The jobs.
        workers: CPUs of the local Ray instance started when no ``address`` is given.
        address: The cluster to connect to (``ray.init(address=...)``), e.g. ``auto`` or
            ``ray://host:10001``.

    Yields:
        Each job's result as it ends.

    Raises:
        InputError: When ray is not installed or the cluster cannot be reached.
    """
    ray = import_ray()
    if not jobs:
        return
    started = not ray.is_initialized()
    if started:
        try:
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise InputError(f"cannot start or reach Ray at {address or 'local'}: {exc}") from None
    try:
        task = ray.remote(num_cpus=1, max_retries=0)(run_job)
        refs = {task.remote(job): job for job in jobs}
        while refs:
            ready, _ = ray.wait(list(refs), num_returns=1)
            for ref in ready:
                job = refs.pop(ref)
                try:
                    yield ray.get(ref)
                except Exception as exc:  # the task's worker died
                    yield _crashed(job, exc)
    finally:
        if started:
            ray.shutdown()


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
