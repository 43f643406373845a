"""The local backend's processes: one ``spawn`` process per job, a few at once, stopped by us alone.

:func:`run_jobs` starts a process per job (at most ``workers`` at once) and yields each job's
result as the process ends. The stop of a benchmark is this process's to handle, in whatever way
it comes: a Ctrl-C, a SIGINT to a benchmark started in the background from a script (Python
would leave it ignored), a SIGTERM to this process or to its whole group. The job processes
ignore SIGINT and SIGTERM and listen to :data:`STOP_SIGNAL` alone, which this process sends them,
once per stop it gets (:func:`p3at_mj_train.signals.stop_on`); so each stop counts once, whoever
it was sent to.

The first stop starts no more jobs (the queued ones are cancelled, none starts after it), logs
the jobs it waits for and how they stop, and passes the stop on: a job's training stops at the
end of its episode and writes ``last.pt``, its setup or evaluation stops at once; the job is
then failed, never done, and the next run of the benchmark continues it. Once the running jobs
have ended, :func:`run_jobs` raises :class:`KeyboardInterrupt`. A second stop aborts the jobs
(a training keeps its previous ``last.pt``), kills what is still running after
:data:`ABORT_WAIT_S`, and raises. A job process whose parent dies (SIGKILL) gets the stop
signal from the system once (``PR_SET_PDEATHSIG`` on Linux): no job process outlives the
benchmark.
"""

from __future__ import annotations

import contextlib
import ctypes
import logging
import multiprocessing
import os
import signal
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait
from pathlib import Path
from types import FrameType
from typing import Any

from p3at_mj_train.bench.jobs import Job, JobResult
from p3at_mj_train.signals import stop_on

log = logging.getLogger(__name__)

STOP_SIGNAL = signal.SIGUSR1
"""What a job process hears as a stop (a second one aborts it)."""

PARENT_DIED = signal.SIGUSR2
"""What the system sends a job process when its parent dies (once per thread of the parent)."""

_HELD = {signal.SIGINT, signal.SIGTERM, STOP_SIGNAL, PARENT_DIED}
"""Held from a job process's start until it has made them its own."""

ABORT_WAIT_S = 10.0
"""How long an abort waits for the job processes before it kills them."""

POLL_S = 0.2
"""How often the wait for the job processes looks at the stops that came."""

_PR_SET_PDEATHSIG = 1


class JobStoppedError(Exception):
    """A stop came while a job was outside its training (its setup, an evaluation stage)."""


@dataclass
class _Running:
    job: Job
    process: Any
    conn: Connection


def run_jobs(
    jobs: Sequence[Job], workers: int, target: Callable[[Job], JobResult]
) -> Iterator[JobResult]:
    """Run ``target(job)`` for every job in its own process, ``workers`` at once.

    Args:
        jobs: The jobs, started in this order.
        workers: Processes at once.
        target: What a process runs (:func:`p3at_mj_train.bench.stages.run_job`); picklable.

    Yields:
        Each job's result as its process ends (a process that dies is a failed result).

    Raises:
        KeyboardInterrupt: A stop came (once the jobs it reached have ended).
    """
    context = multiprocessing.get_context("spawn")
    queued = list(jobs)
    running: dict[int, _Running] = {}
    stops = _Stops()
    stops.install()
    try:
        while queued or running:
            while queued and len(running) < workers and not stops.count:
                started = _start(context, queued.pop(0), target)
                running[started.process.sentinel] = started
            if stops.count and not stops.passed_on:
                stops.pass_on(queued, running)
                queued.clear()
            if stops.count >= 2:
                log.warning("stop again: aborting the running jobs")
                yield from _abort(running)
                break
            ready = wait([*running], timeout=POLL_S)
            for sentinel in ready:
                assert isinstance(sentinel, int)
                yield _result(running.pop(sentinel))
    finally:
        stops.restore()
        if running:
            _abort(running)
    if stops.count:
        log.warning("benchmark stopped; run the same command again to continue it")
        raise KeyboardInterrupt


def _start(context: Any, job: Job, target: Callable[[Job], JobResult]) -> _Running:
    """Start a job's process, with SIGINT and SIGTERM held until it has made them its own."""
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(
        target=_job_process, args=(target, job, sender), name=f"p3at bench {job.name}"
    )
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, _HELD)
    try:
        process.start()
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
    sender.close()
    return _Running(job, process, receiver)


def _result(done: _Running) -> JobResult:
    """The result a job's process sent, or a failure when it died without one."""
    result: JobResult | None = None
    with contextlib.suppress(EOFError, OSError):
        if done.conn.poll():
            result = done.conn.recv()
    done.conn.close()
    done.process.join()
    if result is not None:
        return result
    message = f"worker died with exit status {done.process.exitcode}"
    return JobResult(done.job.name, False, error=message, log=_log(done.job))


def _abort(running: dict[int, _Running]) -> list[JobResult]:
    """Abort the job processes (a second stop), kill those still running after a while.

    Returns:
        Their results.
    """
    for entry in running.values():
        _signal(entry.process.pid, STOP_SIGNAL)
    deadline = time.monotonic() + ABORT_WAIT_S
    for entry in running.values():
        entry.process.join(max(0.0, deadline - time.monotonic()))
        if entry.process.is_alive():
            log.warning("job %s did not stop: killing it", entry.job.name)
            entry.process.kill()
    results = [_result(entry) for entry in running.values()]
    running.clear()
    return results


def _signal(pid: int, signum: int) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, signum)


class _Stops:
    """This process's SIGINT and SIGTERM while the jobs run: counted, acted on by the loop."""

    def __init__(self) -> None:
        self.count = 0
        self.passed_on = False
        self._previous: dict[int, Any] = {}

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        self.count += 1

    def install(self) -> None:
        """Take SIGINT and SIGTERM (main thread only; elsewhere the defaults stay)."""
        with contextlib.suppress(ValueError):
            for sig in (signal.SIGINT, signal.SIGTERM):
                self._previous[sig] = signal.signal(sig, self._handle)

    def restore(self) -> None:
        """Put the previous handlers back."""
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()

    def pass_on(self, queued: Sequence[Job], running: dict[int, _Running]) -> None:
        """The first stop: say what is cancelled and what is waited for, stop the running jobs."""
        self.passed_on = True
        if queued:
            log.warning("stop: %d queued jobs will not start", len(queued))
        names = ", ".join(entry.job.name for entry in running.values())
        if names:
            log.warning(
                "stop: waiting for the running jobs %s; a job's training stops at the end of "
                "its episode and writes last.pt, its evaluation stops at once; none is marked "
                "done (again to abort)",
                names,
            )
        for entry in running.values():
            _signal(entry.process.pid, STOP_SIGNAL)


def _job_process(target: Callable[[Job], JobResult], job: Job, conn: Connection) -> None:
    """A job's process: stops come from the parent alone; the result goes back through ``conn``."""
    stop_on(STOP_SIGNAL)  # SIGINT and SIGTERM ignored; the ones held since the start dropped
    signal.signal(STOP_SIGNAL, _stopped)
    _die_with_parent()
    signal.pthread_sigmask(signal.SIG_UNBLOCK, _HELD)
    try:
        result = target(job)
    except BaseException as exc:  # a second stop aborted the training
        reason = f"{type(exc).__name__}: {exc}".rstrip(": ")
        result = JobResult(job.name, False, error=f"aborted ({reason})", log=_log(job))
    with contextlib.suppress(OSError):
        conn.send(result)
    conn.close()


def _stopped(signum: int, frame: FrameType | None) -> None:
    raise JobStoppedError(
        "stopped by the benchmark's stop; running the benchmark again continues it"
    )


_parent_gone: list[bool] = []


def _die_with_parent() -> None:
    """Have the parent's death stop this process once, as one stop does (Linux; else nothing)."""
    signal.signal(PARENT_DIED, _parent_died)
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, int(PARENT_DIED), 0, 0, 0)
    if os.getppid() == 1:  # the parent died before the request
        _parent_died(PARENT_DIED, None)


def _parent_died(signum: int, frame: FrameType | None) -> None:
    # The system signals the death of each of the parent's threads: count the first alone.
    if not _parent_gone:
        _parent_gone.append(True)
        signal.raise_signal(STOP_SIGNAL)


def _log(job: Job) -> str:
    return str(Path(job.directory) / "job.log")


__all__ = ["ABORT_WAIT_S", "STOP_SIGNAL", "JobStoppedError", "run_jobs"]
