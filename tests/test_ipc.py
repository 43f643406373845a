"""p3at_mj.ipc: the handover on its own, with a toy server (the vector env and actor use it too)."""

from __future__ import annotations

import os
import signal
import time
from multiprocessing.connection import Connection
from typing import Any

import numpy as np
import pytest

from p3at_mj import ipc

LAYOUT = {
    "control": ((ipc.CONTROL_COLUMNS,), np.dtype(np.int64)),
    "x": ((3,), np.dtype(np.float64)),
}


class _Sleeper:
    """A toy :class:`ipc.Waiter`: sleeps for the replies of commands sent while ``sleep`` is set.

    The server posts ``wake`` after each reply whose command ``flag`` marked as slept for.
    """

    def __init__(self) -> None:
        ctx = ipc.context()
        self.wake = ctx.Semaphore(0)
        self.flag = ctx.Value("b", 0, lock=False)
        self.sleep = True
        self.sent: list[str] = []

    def sending(self, cmd: str) -> None:
        self.sent.append(cmd)
        self.flag.value = int(self.sleep)

    def wait(self, row, column: int, target: int, alive) -> bool:
        if not self.flag.value:
            return False
        while not self.wake.acquire(timeout=0.05):
            if not alive():
                raise RuntimeError("the toy server has died")
        assert row[column] >= target  # posted only once the count has moved
        return True


def _server(conn: Connection, name: str, in_order: bool, sleeper: _Sleeper | None = None) -> None:
    shared = ipc.SharedArrays(LAYOUT, name=name)
    x = shared.arrays["x"]
    post = [False]

    def replied() -> None:
        if post[0]:
            post[0] = False
            assert sleeper is not None
            sleeper.wake.release()

    def handle(cmd: str, payload: Any) -> Any:
        post[0] = sleeper is not None and bool(sleeper.flag.value)
        if cmd == "step":  # announced in the block: double what it holds, answer there too
            x[:] *= 2.0
            return None if in_order else x.tolist()
        if cmd == "add":
            return float(x.sum()) + payload
        if cmd == "slow":
            time.sleep(payload)
            return "slept"
        raise ValueError(f"no command {cmd!r}")

    try:
        ipc.serve(
            conn,
            shared.arrays["control"],
            handle,
            spin_s=0.001,
            in_order=in_order,
            replied=replied if sleeper is not None else None,
        )
    finally:
        shared.close()
        conn.close()


@pytest.fixture(
    params=[(True, False), (False, False), (True, True)], ids=["in-order", "pipe-only", "waiter"]
)
def peer(request: pytest.FixtureRequest):
    shared = ipc.SharedArrays(LAYOUT)
    in_order, sleeps = request.param
    sleeper = _Sleeper() if sleeps else None
    args = (shared.shm.name, in_order, sleeper)
    p = ipc.Peer(shared.arrays["control"], _server, args, "the toy", 0.001, in_order, sleeper)
    yield p, shared.arrays["x"], in_order
    p.close()
    shared.close(unlink=True)


@pytest.mark.timeout(60)
def test_block_and_pipe_commands(peer) -> None:
    p, x, in_order = peer
    x[:] = [1.0, 2.0, 3.0]
    p.send("step", in_block=True)
    reply = p.receive()
    assert np.array_equal(x, [2.0, 4.0, 6.0])
    assert reply is None if in_order else reply == [2.0, 4.0, 6.0]
    assert p.row[ipc.REPLY] == (ipc.REPLY_BLOCK if in_order else ipc.REPLY_PIPE)
    p.send("add", 0.5)
    assert p.receive() == 12.5
    assert p.row[ipc.SENT] == p.row[ipc.SERVED] == 2


@pytest.mark.timeout(60)
def test_errors_come_back_with_their_traceback(peer) -> None:
    p, _, _ = peer
    p.send("nope")
    with pytest.raises(
        RuntimeError, match=r"the toy failed: ValueError: no command 'nope'\n.*Traceback"
    ):
        p.receive()
    p.send("add", 1.0)  # the server goes on after an error
    assert isinstance(p.receive(), float)


@pytest.mark.timeout(60)
def test_a_dead_server_is_reported(peer) -> None:
    p, _, _ = peer
    os.kill(p.proc.pid, signal.SIGKILL)
    p.proc.join(timeout=10)
    with pytest.raises(RuntimeError, match="died"):
        p.send("add", 1.0)
        p.receive()


def test_await_count_does_idle_work_first() -> None:
    row = np.zeros(ipc.CONTROL_COLUMNS, dtype=np.int64)
    work = [3]

    def idle() -> bool:
        work[0] -= 1
        if work[0] == 0:
            row[ipc.SERVED] = 1  # the last piece of work finds the count reached
        return work[0] > 0

    ipc.await_count(row, ipc.SERVED, 1, 0.0, lambda: True, idle)
    assert work[0] == 0
    row[:] = 0
    with pytest.raises(RuntimeError, match="died"):
        ipc.await_count(row, ipc.SERVED, 1, 0.0, lambda: False)


def test_close_peers_asks_every_process_before_waiting_and_shares_the_timeout() -> None:
    from p3at_mj.ipc import close_peers

    events: list[tuple[str, int, float]] = []

    class Slow:
        def __init__(self, k: int) -> None:
            self.k = k

        def _ask_to_close(self) -> None:
            events.append(("ask", self.k, 0.0))

        def _finish_close(self, timeout: float) -> None:
            events.append(("wait", self.k, timeout))
            time.sleep(0.2)  # a process that takes its time to stop

    close_peers([Slow(0), Slow(1), Slow(2)], timeout=0.3)  # type: ignore[list-item]
    assert [e[:2] for e in events[:3]] == [("ask", 0), ("ask", 1), ("ask", 2)]
    waits = [t for kind, _, t in events if kind == "wait"]
    assert len(waits) == 3 and waits[0] <= 0.3 and waits[1] <= 0.11 and waits[2] == 0.0


@pytest.mark.timeout(60)
def test_a_sleeping_commander_gets_every_reply_in_turn(peer) -> None:
    """Many commands in a row, some answered late: each reply is the one to its own command."""
    p, x, _ = peer
    for i in range(200):
        if p.waiter is not None:  # switched between commands: sleeping here, watching there
            p.waiter.sleep = i % 3 != 0
        x[:] = [float(i), 0.0, 0.0]
        if i % 50 == 0:  # longer than a sleeping side's wait between looks at the server's life
            p.send("slow", 0.12)
            assert p.receive() == "slept"
        p.send("add", 0.5)
        assert p.receive() == i + 0.5
    assert p.row[ipc.SENT] == p.row[ipc.SERVED] == 204
    if p.waiter is not None:
        assert p.waiter.wake.get_value() == 0  # a post for each reply slept for, and only those
        assert p.waiter.sent.count("add") == 200  # the waiter heard of every command
