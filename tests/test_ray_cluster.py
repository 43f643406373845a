"""``p3at bench --backend ray`` on a two-node cluster whose worker shares no disk with the driver.

The head node has no CPUs, so every job runs on the worker node, which runs in a mount namespace
of its own (``unshare -m``) with an empty tmpfs over the test's data (the bench folder and its
suite) and over the project's packages: the results reach the driver only through Ray, and the
worker imports the project only from the runtime environment. The test starts both nodes with
ports and temp folders of its own and ends every process it started by its id.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from test_bench import TINY_OVERRIDES

import p3at_mj
import p3at_mj_train
from p3at_mj import ASSETS_DIR
from p3at_mj.cli import main
from p3at_mj.worlds import generate, save_suite
from p3at_mj_train.bench.jobs import parse_overrides, plan_jobs
from p3at_mj_train.bench.stages import resumable

pytestmark = pytest.mark.slow

TINY = [
    "--presets",
    "paper-classic,paper-improved",
    "--seeds",
    "1",
    "--no-apf",
    "--total-steps",
    "300",
    *(arg for k, v in TINY_OVERRIDES.items() for arg in (f"--{k.replace('_', '-')}", v)),
    "--no-progress",
]
"""Two tiny jobs: one seed of each preset, no planners."""

QUIET = ("--disable-usage-stats", "--block")
"""Every node: no usage report sent anywhere, and ``ray start`` stays the node's parent process."""

START_WAIT_S = 180.0
"""How long a node may take to come up on a loaded machine before the test gives up."""

PACKAGES = (
    Path(p3at_mj.__file__).resolve().parent,
    Path(p3at_mj_train.__file__).resolve().parent,
    ASSETS_DIR.resolve(),
)
"""The project's folders the worker node must not see."""


def unshare_refusal() -> str | None:
    """Why a private tmpfs in a new mount namespace cannot be made here (None: it can)."""
    if shutil.which("unshare") is None:
        return "no unshare command"
    with tempfile.TemporaryDirectory() as d:
        probe = subprocess.run(
            ["unshare", "-m", "sh", "-c", f"mount -t tmpfs tmpfs {d}"],
            capture_output=True,
            text=True,
            check=False,
        )
    if probe.returncode != 0:
        return f"unshare -m with a tmpfs is not permitted: {probe.stderr.strip()}"
    return None


def free_ports(n: int) -> list[int]:
    """``n`` distinct ports nothing listens on now."""
    sockets = [socket.socket() for _ in range(n)]
    try:
        for s in sockets:
            s.bind(("", 0))
        return [s.getsockname()[1] for s in sockets]
    finally:
        for s in sockets:
            s.close()


def node_flags(temp_dir: Path) -> list[str]:
    """The ports and temp folder of one node, all its own."""
    services = ("node-manager", "object-manager", "dashboard-agent-listen")
    services += ("dashboard-agent-grpc", "metrics-export", "runtime-env-agent")
    ports = free_ports(len(services) + 4)
    flags = [f"--{service}-port={port}" for service, port in zip(services, ports, strict=False)]
    workers = ",".join(str(p) for p in ports[len(services) :])
    return [*flags, f"--worker-port-list={workers}", f"--temp-dir={temp_dir}", *QUIET]


def status(pid: int) -> dict[str, str]:
    """The fields of ``/proc/PID/status`` (empty once the process is gone)."""
    try:
        lines = Path(f"/proc/{pid}/status").read_text().splitlines()
    except OSError:
        return {}
    return dict(line.split(":\t", 1) for line in lines if ":\t" in line)


def descendants(root: int) -> set[int]:
    """``root`` and every live process below it, or in its session."""
    table = {int(e.name): status(int(e.name)) for e in Path("/proc").iterdir() if e.name.isdigit()}
    found = {root} & set(table)
    while True:
        more = {
            pid
            for pid, fields in table.items()
            if fields.get("PPid", "").strip().isdigit()
            and (int(fields["PPid"]) in found or fields.get("NSsid", "").split()[:1] == [str(root)])
        }
        if more <= found:
            return found
        found |= more


def mentioning(texts: list[str]) -> set[int]:
    """Live processes whose command line holds one of ``texts`` (our temp folders)."""
    out = set()
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit() and int(entry.name) != os.getpid():
            try:
                cmdline = (entry / "cmdline").read_bytes().decode(errors="replace")
            except OSError:
                continue
            if any(t in cmdline for t in texts):
                out.add(int(entry.name))
    return out


def end(pids: set[int]) -> None:
    """SIGTERM each process by its id, then SIGKILL what is left after a grace period."""
    for sig, grace in ((signal.SIGTERM, 15.0), (signal.SIGKILL, 5.0)):
        for pid in pids:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, sig)
        deadline = time.monotonic() + grace
        while time.monotonic() < deadline:
            pids = {p for p in pids if Path(f"/proc/{p}").exists() and not _zombie(p)}
            if not pids:
                return
            time.sleep(0.2)


def _zombie(pid: int) -> bool:
    return status(pid).get("State", "").startswith("Z")


def wait_started(log: Path, process: subprocess.Popen[bytes]) -> None:
    """Wait until ``ray start --block`` says the node runs (fail if it exits first)."""
    deadline = time.monotonic() + START_WAIT_S
    while time.monotonic() < deadline:
        if "Ray runtime started" in log.read_text(errors="replace"):
            return
        if process.poll() is not None:
            pytest.fail(f"ray start exited with {process.returncode}:\n{log.read_text()}")
        time.sleep(0.5)
    pytest.fail(f"ray start did not come up in {START_WAIT_S:.0f} s:\n{log.read_text()}")


@pytest.fixture
def cluster(tmp_path: Path) -> Iterator[tuple[str, Path]]:
    """A head without CPUs and a worker node that sees neither ``tmp_path`` nor the project."""
    refusal = unshare_refusal()
    if refusal:
        pytest.skip(refusal)
    ray_cli = Path(sys.executable).parent / "ray"
    # short folders: Ray's unix sockets live under them, and a socket path has at most 107 bytes
    temps = [Path(tempfile.mkdtemp(prefix="p3r", dir="/tmp")) for _ in range(2)]
    (gcs,) = free_ports(1)
    started: list[subprocess.Popen[bytes]] = []
    try:
        head_log = tmp_path / "head.log"
        head_cmd = [str(ray_cli), "start", "--head", f"--port={gcs}", "--num-cpus=0"]
        head_cmd += [f"--ray-client-server-port={free_ports(1)[0]}", "--include-dashboard=false"]
        head_cmd += node_flags(temps[0])
        with head_log.open("wb") as out:
            head = subprocess.Popen(
                head_cmd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True
            )
        started.append(head)
        wait_started(head_log, head)
        (tmp_path / "data").mkdir()
        hide = " && ".join(f"mount -t tmpfs tmpfs {p}" for p in (tmp_path / "data", *PACKAGES))
        worker_cmd = [str(ray_cli), "start", f"--address=127.0.0.1:{gcs}", "--num-cpus=2"]
        worker_cmd += node_flags(temps[1])
        unshare = ["unshare", "-m", "--propagation", "private", "sh", "-c"]
        worker_log = tmp_path / "worker.log"
        with worker_log.open("wb") as out:
            worker = subprocess.Popen(
                [*unshare, f"{hide} && exec {' '.join(worker_cmd)}"],
                stdout=out,
                stderr=subprocess.STDOUT,
                start_new_session=True,
            )
        started.append(worker)
        wait_started(worker_log, worker)
        yield f"127.0.0.1:{gcs}", tmp_path / "data"
    finally:
        for process in reversed(started):
            end(descendants(process.pid))
            process.wait(timeout=30)
        end(mentioning([str(t) for t in temps]))
        left = mentioning([str(t) for t in temps])
        for t in temps:
            shutil.rmtree(t, ignore_errors=True)
        assert not left, f"Ray processes left running: {sorted(left)}"


def normalised(out: Path) -> str:
    """``report.md`` without what differs between two runs of the same jobs: the folder, times."""
    text = (out / "report.md").read_text().replace(str(out), "OUT")
    text = re.sub(r"--backend \S+( --address \S+)?", "--backend B", text)
    text = re.sub(r"\| (ok|FAILED) \| \d+ \|", r"| \1 | T |", text)
    text = re.sub(r"(training steps per second \(IQM over seeds\)): [^.]*\.", r"\1: T.", text)
    return re.sub(r"Bench wall time this invocation: \d+ s", "Bench wall time: T", text)


def without_speed(numbers: dict[str, dict[str, object]]) -> dict[str, dict[str, object]]:
    """Each preset's numbers less its training speed (steps per second: a wall time)."""
    return {k: {f: v for f, v in n.items() if f != "steps_per_s"} for k, n in numbers.items()}


def test_a_cluster_without_a_shared_disk_gives_the_local_report(
    cluster: tuple[str, Path], tmp_path: Path
) -> None:
    address, data = cluster
    worlds = [generate("easy", 1_000_900 + i) for i in range(3)]
    suite = save_suite("mini", worlds, data / "mini", preview=False)
    ray_out = data / "bench"
    argv = ["bench", *TINY, "--suite", str(suite), "--backend", "ray", "--address", address]
    assert main([*argv, "--out", str(ray_out)]) == 0

    meta = json.loads((ray_out / "results" / "meta.json").read_text())
    jobs = {j["name"]: j for j in meta["jobs"]}
    assert set(jobs) == {"paper-classic-s0", "paper-improved-s0"}
    assert all(j["ok"] and j["node"] for j in jobs.values())
    nodes = {j["node"].split()[-1] for j in jobs.values()}
    for name in jobs:  # the provenance of each job's evaluation names the node it ran on
        metrics = json.loads((ray_out / "runs" / name / "eval" / "mini.json").read_text())
        assert metrics["provenance"]["node"]["ray_node"][:12] in nodes
    head = json.loads((ray_out / "report.json").read_text())["meta"]["provenance"]["node"]
    assert "ray_node" not in head or head["ray_node"][:12] not in nodes

    local_out = tmp_path / "local"
    assert main([*argv[:-4], "--backend", "local", "--jobs", "2", "--out", str(local_out)]) == 0
    assert normalised(ray_out) == normalised(local_out)
    ours = json.loads((ray_out / "report.json").read_text())
    theirs = json.loads((local_out / "report.json").read_text())
    assert without_speed(ours["presets"]) == without_speed(theirs["presets"])
    for key in ("statistics", "reference", "failed"):
        assert ours[key] == theirs[key], key

    # A rerun finds every result on the driver and runs nothing.
    assert main([*argv, "--out", str(ray_out)]) == 0
    again = json.loads((ray_out / "results" / "meta.json").read_text())
    assert all(j["skipped"] for j in again["jobs"])


def ray_bench(argv: list[str], temp: Path, stop_once: str | None = None) -> tuple[int, str]:
    """``p3at bench ARGV`` on a local Ray instance under ``temp``: exit status and stderr.

    With ``stop_once``, a glob under ``temp``, SIGTERM goes to the bench once a file matching it
    holds two lines. Every process left under ``temp`` is ended by its id.
    """
    command = [sys.executable, "-m", "p3at_mj", "bench", *argv, "--backend", "ray"]
    bench = subprocess.Popen(
        command, env={**os.environ, "TMPDIR": str(temp)}, stderr=subprocess.PIPE, text=True
    )
    try:
        deadline = time.monotonic() + START_WAIT_S
        while stop_once and not any(f.read_text().count("\n") >= 2 for f in temp.glob(stop_once)):
            assert time.monotonic() < deadline and bench.poll() is None, "the job never trained"
            time.sleep(0.5)
        if stop_once:
            bench.send_signal(signal.SIGTERM)
        _, err = bench.communicate(timeout=600)
    finally:
        if bench.poll() is None:
            end(descendants(bench.pid))
        end(mentioning([str(temp)]))
    left = mentioning([str(temp)])
    assert not left, f"Ray processes left running: {sorted(left)}"
    return bench.returncode, err


def test_sigterm_cancels_the_queued_jobs_and_the_running_one_continues_later(
    tmp_path: Path,
) -> None:
    """One CPU, two jobs: a SIGTERM while the first trains cancels the second and waits for it."""
    temp = Path(tempfile.mkdtemp(prefix="p3s", dir="/tmp"))  # short: Ray's sockets go under it
    worlds = [generate("easy", 1_000_900 + i) for i in range(3)]
    suite = save_suite("mini", worlds, tmp_path / "mini", preview=False)
    out = tmp_path / "bench"
    flags = ["--presets", "paper-classic", *TINY[4:], "--suite", str(suite), "--out", str(out)]
    flags[flags.index("--total-steps") + 1] = "3000"
    try:
        training = "p3at-paper-classic-s0-*/paper-classic-s0/run/curves.csv"
        status, err = ray_bench([*flags, "--seeds", "2", "--jobs", "1"], temp, stop_once=training)
        assert status == 130, err
        assert "stop: 2 unfinished job(s) cancelled" in err
        assert "waiting for paper-classic-s0, paper-classic-s1 (Ctrl-C again" in err
        assert "job paper-classic-s0 stopped: RuntimeError: training was interrupted" in err
        assert "1 job(s) cancelled before they started (paper-classic-s1), 1 sent back" in err
        _, jobs = plan_jobs(
            ["paper-classic"],
            2,
            3000,
            [str(suite)],
            out / "runs",
            parse_overrides([f"{k}={v}" for k, v in TINY_OVERRIDES.items()]),
            apf=False,
        )
        assert resumable(jobs[0]) and not Path(jobs[1].directory).exists()
        # the next invocation sends the checkpoint to a worker, which continues the training
        status, err = ray_bench([*flags, "--seeds", "1", "--jobs", "1"], temp)
        assert status == 0, err
    finally:
        shutil.rmtree(temp, ignore_errors=True)
    job = out / "runs" / "paper-classic-s0"
    assert "continuing the unfinished training" in (job / "job.log").read_text()
    summary = json.loads((job / "run" / "summary.json").read_text())
    assert summary["steps"] == 3000 and summary["sessions"] == 2
    assert (job / "done.json").is_file() and not (job / "run" / "last.pt").exists()
