"""The Ray side of a benchmark: reaching the cluster, the workers' code, one job as a task, a stop.

:func:`p3at_mj_train.bench.runners.run_ray` drives these pieces:

- :func:`connect` starts a local Ray instance, or joins ``--address`` within
  :attr:`RayOptions.timeout_s` (an unreachable address is one line, never a hang); joining a
  cluster, it sets the runtime environment (:func:`runtime_env`) so the workers import the
  driver's code: ``code`` ships ``p3at_mj`` and ``p3at_mj_train`` with the assets (Ray's
  ``py_modules``), ``pip`` also installs the dependencies, ``installed`` trusts the nodes' own.
- :func:`run_task`, the task, refuses a job when the worker's code revision
  (:func:`~p3at_mj_train.provenance.code_revision`) differs from the driver's, runs the job in a
  folder of its own on the node it landed on and returns a :class:`TaskOutcome`: the result, the
  job's files (:mod:`p3at_mj_train.bench.transfer`) and the node's name. The suites and worlds
  the driver names by path travel with the task (:func:`inputs`), and so does an unfinished job's
  directory, whose training continues there.
- :func:`receive` files an outcome in the driver's ``--out``; a job that says it finished but whose
  results are not there fails.
- :func:`stop` cancels what a Ctrl-C or SIGTERM leaves queued and waits for the running jobs to
  stop at their next episode end and send back their checkpoints.
"""

from __future__ import annotations

import argparse
import dataclasses
import logging
import platform
import shutil
import socket
import tempfile
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import metadata as importlib_metadata
from pathlib import Path
from typing import Any

import p3at_mj
from p3at_mj import ASSETS_DIR
from p3at_mj.errors import InputError
from p3at_mj_train.bench.jobs import Job, JobResult
from p3at_mj_train.bench.stages import resumable, run_job
from p3at_mj_train.bench.transfer import (
    Parcel,
    missing_results,
    pack,
    relabel,
    result_names,
    unpack,
)
from p3at_mj_train.provenance import code_revision

log = logging.getLogger(__name__)

RUNTIME_ENVS = ("code", "pip", "installed")
"""What the workers of a cluster import: the driver's code shipped with the tasks, that and the
dependencies installed by pip, or whatever the nodes have installed."""

DEFAULT_TIMEOUT_S = 60.0
"""Seconds ``--address`` may take to answer before the bench gives up."""

DISTRIBUTION = "p3at-mj"
"""The distribution whose dependencies ``--ray-env pip`` installs on the workers."""


@dataclass(frozen=True)
class RayOptions:
    """How ``p3at bench --backend ray`` uses a cluster.

    Attributes:
        runtime_env: One of :data:`RUNTIME_ENVS`; used when joining ``--address``.
        checkpoints: Send ``best.pt`` and ``last.pt`` of finished jobs back to the driver.
        timeout_s: Seconds to wait for ``--address`` to answer.
    """

    runtime_env: str = "code"
    checkpoints: bool = False
    timeout_s: float = DEFAULT_TIMEOUT_S


@dataclass
class TaskOutcome:
    """What one task sends back.

    Attributes:
        result: The job's result as the node saw it.
        parcel: The job's files (:func:`p3at_mj_train.bench.transfer.result_names`).
        node: The node it ran on (host, address, Ray node id).
    """

    result: JobResult
    parcel: Parcel
    node: str


# --- options --------------------------------------------------------------------------------------


def add_ray_flags(parser: argparse.ArgumentParser) -> None:
    """Add ``--ray-env``, ``--ray-checkpoints`` and ``--ray-timeout`` to ``p3at bench``."""
    parser.add_argument(
        "--ray-env",
        default=RayOptions.runtime_env,
        help="what the workers of --address import: code (the driver's, shipped with the "
        "tasks), pip (that, and its dependencies installed by pip), installed (their own); "
        f"default {RayOptions.runtime_env}",
    )
    parser.add_argument(
        "--ray-checkpoints",
        action="store_true",
        help="bring best.pt and last.pt (an SB3 method's model.zip) of every finished Ray job "
        "back to --out",
    )
    parser.add_argument(
        "--ray-timeout",
        type=float,
        default=DEFAULT_TIMEOUT_S,
        help=f"seconds --address may take to answer (default {DEFAULT_TIMEOUT_S:.0f})",
    )


def ray_options(args: argparse.Namespace) -> RayOptions:
    """The :class:`RayOptions` of parsed ``p3at bench`` arguments, checked.

    Raises:
        InputError: An unknown ``--ray-env`` or a ``--ray-timeout`` that is not positive.
    """
    options = RayOptions(args.ray_env, bool(args.ray_checkpoints), float(args.ray_timeout))
    check_options(options)
    return options


def check_options(options: RayOptions) -> None:
    """Refuse an unknown runtime environment or a timeout that is not positive.

    Raises:
        InputError: Naming the flag and its value.
    """
    if options.runtime_env not in RUNTIME_ENVS:
        raise InputError(
            f"--ray-env must be one of {', '.join(RUNTIME_ENVS)}, got {options.runtime_env!r}"
        )
    if not options.timeout_s > 0:
        raise InputError(f"--ray-timeout must be above 0 seconds, got {options.timeout_s}")


def command_args(options: RayOptions) -> list[str]:
    """The ``p3at bench`` flags that give ``options`` (none for the defaults)."""
    out = []
    if options.runtime_env != RayOptions.runtime_env:
        out.append(f"--ray-env {options.runtime_env}")
    if options.checkpoints:
        out.append("--ray-checkpoints")
    if options.timeout_s != DEFAULT_TIMEOUT_S:
        out.append(f"--ray-timeout {options.timeout_s:g}")
    return out


# --- the cluster ----------------------------------------------------------------------------------


def connect(ray: Any, address: str | None, workers: int, options: RayOptions) -> None:
    """Start a local Ray instance of ``workers`` CPUs, or join the cluster at ``address``.

    Raises:
        InputError: The cluster does not answer within ``options.timeout_s``, refuses the
            connection, or Ray cannot start.
    """
    if not address:
        try:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, RuntimeError, ValueError) as exc:
            raise InputError(f"cannot start Ray here: {_first_line(exc)}") from None
        return
    _probe(address, options.timeout_s)
    with tempfile.TemporaryDirectory(prefix="p3at-ray-code-") as stage:
        env = runtime_env(options.runtime_env, Path(stage))
        _init_within(ray, address, options.timeout_s, runtime_env=env, log_to_driver=False)


def runtime_env(kind: str, stage: Path) -> dict[str, Any]:
    """The Ray runtime environment that makes the workers import the driver's code.

    Args:
        kind: One of :data:`RUNTIME_ENVS`.
        stage: An empty folder for the copy of the packages Ray uploads (``code``, ``pip``).

    Returns:
        ``{}`` for ``installed``; else ``py_modules`` (``p3at_mj`` with its assets inside, as a
        wheel installs it, and ``p3at_mj_train``), and for ``pip`` the project's dependencies.

    Raises:
        InputError: ``pip`` without the project's installed metadata to read them from.
    """
    if kind == "installed":
        return {}
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc")
    library = stage / "p3at_mj"
    shutil.copytree(Path(p3at_mj.__file__).resolve().parent, library, ignore=ignore)
    if not (library / "assets").is_dir():
        shutil.copytree(ASSETS_DIR, library / "assets", ignore=ignore)
    learning = stage / "p3at_mj_train"
    shutil.copytree(Path(__file__).resolve().parents[1], learning, ignore=ignore)
    env: dict[str, Any] = {"py_modules": [str(library), str(learning)]}
    if kind == "pip":
        env["pip"] = requirements()
    return env


def requirements() -> list[str]:
    """The project's own dependencies (no extras), as pip requirement strings.

    Raises:
        InputError: When the project's metadata is not installed here.
    """
    try:
        listed = importlib_metadata.requires(DISTRIBUTION) or []
    except importlib_metadata.PackageNotFoundError:
        raise InputError(
            f"--ray-env pip needs {DISTRIBUTION} installed here (pip install -e .) to read its "
            "dependencies; or use --ray-env code"
        ) from None
    return [r for r in listed if "extra ==" not in r]


def _probe(address: str, timeout_s: float) -> None:
    """Fail fast when a ``host:port`` (or ``ray://host:port``) address takes no connection."""
    if address == "auto" or address.startswith(("local", "anyscale://")):
        return
    host, sep, port = address.removeprefix("ray://").rpartition(":")
    if not sep or not port.isdigit():
        raise InputError(f"--address {address!r}: expected HOST:PORT, ray://HOST:PORT or auto")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=timeout_s).close()
    except OSError as exc:
        raise InputError(
            f"--address {address}: no Ray cluster there ({exc.strerror or exc}); start one with "
            "`ray start --head` or give another address"
        ) from None


def _init_within(ray: Any, address: str, timeout_s: float, **kwargs: Any) -> None:
    """``ray.init(address=...)`` in a helper thread, abandoned after ``timeout_s``.

    Ray retries an address that does not answer as a Ray cluster for as long as it runs; the
    thread is a daemon, so giving up on it lets the command exit.
    """
    box: dict[str, BaseException] = {}

    def init() -> None:
        try:
            ray.init(address=address, **kwargs)
        except BaseException as exc:  # handed to the caller's thread
            box["error"] = exc

    thread = threading.Thread(target=init, name="ray-connect", daemon=True)
    thread.start()
    thread.join(timeout_s)
    if thread.is_alive():
        raise InputError(
            f"--address {address}: no Ray cluster answered within {timeout_s:g} s (is `ray start "
            "--head` running there, on that port?); --ray-timeout waits longer"
        )
    if "error" in box:
        raise InputError(f"cannot reach Ray at {address}: {_first_line(box['error'])}")


def _first_line(exc: BaseException) -> str:
    return (f"{exc}".strip().splitlines() or [type(exc).__name__])[0]


# --- the task -------------------------------------------------------------------------------------


def inputs(jobs: Sequence[Job]) -> dict[str, Parcel]:
    """The suites and worlds the jobs name by a path on the driver, packed to travel.

    A shipped suite (``bench-easy``) is not packed: the workers have it with the code.

    Returns:
        The source as the jobs name it -> its files under its own folder or file name.
    """
    sources = dict.fromkeys(s for job in jobs for s in (*job.suites, job.paper_world))
    out: dict[str, Parcel] = {}
    for source in (s for s in sources if Path(s).exists()):
        path = Path(source).resolve()
        files = pack(path)
        out[source] = {f"{path.name}/{k}": v for k, v in files.items()} if path.is_dir() else files
    return out


def place_inputs(sources: dict[str, Parcel], folder: Path) -> dict[str, str]:
    """Write :func:`inputs`' parcels under ``folder``; the driver's source -> the path here."""
    where: dict[str, str] = {}
    for i, (source, parcel) in enumerate(sources.items()):
        if not parcel:
            continue
        unpack(parcel, folder / str(i))
        where[source] = str(folder / str(i) / next(iter(parcel)).split("/", 1)[0])
    return where


def node_name() -> str:
    """This process's node: host name, and in a Ray worker its IP address and Ray node id."""
    import ray

    if not ray.is_initialized():
        return platform.node()
    ip = ray.util.get_node_ip_address()
    return f"{platform.node()} {ip} {ray.get_runtime_context().get_node_id()[:12]}"


def run_task(
    job: Job,
    revision: str,
    checkpoints: bool,
    sources: dict[str, Parcel],
    earlier: Parcel | None,
) -> TaskOutcome:
    """One job as a Ray task on whatever node it lands: check the code, run, pack the results.

    Args:
        job: The job as the driver planned it (its directory is the driver's).
        revision: The driver's :func:`~p3at_mj_train.provenance.code_revision`.
        checkpoints: Send the checkpoints of a finished job back too.
        sources: The suites and worlds the driver names by path (:func:`inputs`).
        earlier: The job directory an earlier attempt left on the driver, to continue from.

    Returns:
        The outcome; a refused or failed job comes back as a failed result, never raised.
    """
    node = node_name()
    mine = code_revision()
    if mine != revision:
        error = (
            f"node {node} runs code revision {mine[:12]}, the driver {revision[:12]}: install the "
            "driver's revision there, or use --ray-env code"
        )
        return TaskOutcome(JobResult(job.name, False, error=error), {}, node)
    with tempfile.TemporaryDirectory(prefix=f"p3at-{job.name}-") as scratch:
        where = place_inputs(sources, Path(scratch) / "inputs")
        here = dataclasses.replace(
            job,
            directory=str(Path(scratch) / job.name),
            suites=tuple(where.get(s, s) for s in job.suites),
            paper_world=where.get(job.paper_world, job.paper_world),
        )
        if earlier:
            unpack(relabel(earlier, here.to_dict()), Path(here.directory))
        try:
            result = run_job(here)
        except KeyboardInterrupt:  # the driver's stop, outside the training's own handler
            result = JobResult(job.name, False, error="stopped by the driver; run again to go on")
        directory = Path(here.directory)
        parcel = relabel(pack(directory, result_names(directory, checkpoints)), job.to_dict())
    return TaskOutcome(result, parcel, node)


def submit(ray: Any, jobs: Sequence[Job], options: RayOptions) -> dict[Any, Job]:
    """Submit every job as a task of one CPU, with what it needs from the driver; ref -> job."""
    task = ray.remote(num_cpus=1, max_retries=0)(run_task)
    revision = code_revision()
    sources = ray.put(inputs(jobs))
    refs = {}
    for job in jobs:
        directory = Path(job.directory)
        earlier = ray.put(pack(directory)) if resumable(job) else None
        refs[task.remote(job, revision, options.checkpoints, sources, earlier)] = job
    return refs


def receive(outcome: TaskOutcome, job: Job) -> JobResult:
    """File a task's outcome in the driver's job directory; the result as the driver sees it.

    A job that reports success but whose results are not all in its directory afterwards fails,
    with an error naming what is missing.
    """
    directory = Path(job.directory)
    if outcome.parcel:
        unpack(outcome.parcel, directory)
    log_file = directory / "job.log"
    result = dataclasses.replace(
        outcome.result, node=outcome.node, log=str(log_file) if log_file.is_file() else None
    )
    if result.ok and not result.skipped:
        missing = missing_results(directory)
        if missing:
            result.ok = False
            result.error = (
                f"finished on {outcome.node}, but its results did not reach the driver "
                f"({', '.join(missing)} missing in {directory})"
            )
    return result


# --- a stop ---------------------------------------------------------------------------------------


def stop(ray: Any, refs: dict[Any, Job]) -> dict[str, JobResult]:
    """After Ctrl-C or SIGTERM: cancel every job, say what is waited for, file what comes back.

    A queued task never starts; a running one gets Ray's interrupt, which the training takes for
    a stop: it ends its episode, writes ``last.pt`` and sends the directory back, so the next
    invocation continues it. A second Ctrl-C abandons the running jobs.

    Args:
        ray: The ray module.
        refs: The tasks not yet received, ref -> job.

    Returns:
        The results that came back, by job name (the running jobs' failures).
    """
    for ref in refs:
        ray.cancel(ref, force=False)
    log.warning(
        "stop: %d unfinished job(s) cancelled: the queued ones never start, the running ones stop "
        "at their next episode end and send back their checkpoints; waiting for %s (Ctrl-C "
        "again to abandon them)",
        len(refs),
        ", ".join(job.name for job in refs.values()),
    )
    pending = dict(refs)
    came: dict[str, JobResult] = {}
    cancelled: list[str] = []
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        for ref in ready:
            job = pending.pop(ref)
            try:
                came[job.name] = receive(ray.get(ref), job)
            except ray.exceptions.RayError:  # cancelled before it started, or its worker died
                cancelled.append(job.name)
                continue
            log.warning("job %s stopped: %s", job.name, came[job.name].error or "finished")
    log.warning(
        "stop: %d job(s) cancelled before they started%s, %d sent back",
        len(cancelled),
        f" ({', '.join(cancelled)})" if cancelled else "",
        len(came),
    )
    return came


__all__ = [
    "DEFAULT_TIMEOUT_S",
    "RUNTIME_ENVS",
    "RayOptions",
    "TaskOutcome",
    "add_ray_flags",
    "check_options",
    "command_args",
    "connect",
    "inputs",
    "node_name",
    "place_inputs",
    "ray_options",
    "receive",
    "requirements",
    "run_task",
    "runtime_env",
    "stop",
    "submit",
]
