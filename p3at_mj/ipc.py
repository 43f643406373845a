"""The one shared-memory handover between a commanding process and a serving one.

:class:`~p3at_mj.vector.BatchedNavEnv` (its worker processes) and the training actor
(``train/actor.py``, the env beside the learner) both hand work over this way.

Each pair of processes shares a *control row* of four counts in a shared memory block
(:class:`SharedArrays`): commands sent, commands served, how the command travels and how its reply
does. A plain command (a step, its arguments already written in the block) is a number written,
not a message sent: a pipe message costs system calls to write and read, and waking the sleeping
process it is for costs more (``docs/performance.md``). The waiting side watches the count for
``spin_s`` seconds (:data:`SPIN_S`), yielding its core between looks, then sleeps in short naps
until it changes (:func:`await_count`). Commands with arguments and replies the block cannot hold
(errors, whole info dicts) go through a pipe, announced by the same counts.

Two hooks let a pair wait its own way: the commanding side may wait for replies otherwise than by
watching the count (``Peer(waiter=...)``, a :class:`Waiter`), and the serving side may act after
each reply is handed over (``serve(replied=...)``), for instance to wake a commanding side that
sleeps.

Where the hardware may reorder stores (anything but x86, :data:`STORES_IN_ORDER`), the counts
alone would not guarantee that the results written before them are visible, so there every
command and reply also goes through the pipe, whose system calls order memory.

:class:`Peer` is the commanding side of one control row, :func:`serve` the serving side's loop.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import platform
import signal
import time
import traceback
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

STORES_IN_ORDER = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686", "x86")
"""Whether other processes see this machine's stores in program order (x86's TSO model)."""

SPIN_S = 0.005
"""How long a waiting side watches a count before it naps (s); covers a learner's update."""

MAX_NAP_S = 0.002
"""Longest nap between two looks at a count, once ``spin_s`` has passed."""

# The control row's columns,
SENT, SERVED, CMD, REPLY = range(4)
CONTROL_COLUMNS = 4
# CMD's values: the block holds the command, or read the command from the pipe,
CMD_BLOCK, CMD_PIPE = 0, 1
# REPLY's values: the block holds the reply, or a reply waits in the pipe.
REPLY_BLOCK, REPLY_PIPE = 0, 1

Layout = dict[str, tuple[tuple[int, ...], np.dtype]]
"""Name -> ``(shape, dtype)`` of each array of a shared block, in block order."""

Handler = Callable[[str, Any], Any]
"""The serving side's work: ``(command, payload) -> reply``; None means the block holds it."""


class Waiter(Protocol):
    """A commanding side's own way of waiting for its replies (``Peer(waiter=...)``)."""

    def sending(self, cmd: str) -> None:
        """Called before command ``cmd`` is handed over (before the sent count moves)."""

    def wait(
        self, row: NDArray[np.int64], column: int, target: int, alive: Callable[[], bool]
    ) -> bool:
        """Wait until ``row[column] >= target``, or decline to.

        Returns:
            Whether it waited; False: the :class:`Peer` watches the count (:func:`await_count`).

        Raises:
            RuntimeError: ``alive()`` turned false while waiting.
        """


class SharedArrays:
    """Named numpy arrays in one shared memory block.

    Args:
        layout: Name -> ``(shape, dtype)`` of each array, in block order.
        name: The block of another process to attach to; None creates one (zeroed).
    """

    def __init__(self, layout: Layout, name: str | None = None) -> None:
        sizes = {k: int(np.prod(shape)) * dt.itemsize for k, (shape, dt) in layout.items()}
        self.shm = SharedMemory(name=name, create=name is None, size=sum(sizes.values()))
        self.arrays: dict[str, NDArray[Any]] = {}
        offset = 0
        for key, (shape, dt) in layout.items():
            self.arrays[key] = np.ndarray(shape, dtype=dt, buffer=self.shm.buf, offset=offset)
            offset += sizes[key]

    def close(self, unlink: bool = False) -> None:
        """Drop the views and detach (``unlink``: and free the block; its creator does)."""
        self.arrays.clear()
        self.shm.close()
        if unlink:
            self.shm.unlink()


def await_count(
    row: NDArray[np.int64],
    column: int,
    target: int,
    spin_s: float,
    alive: Callable[[], bool],
    idle: Callable[[], bool] | None = None,
) -> None:
    """Return once ``row[column] >= target``.

    Meanwhile calls ``idle`` (work for a waiting process, one piece a call) for as long as it
    returns True; then looks for ``spin_s`` seconds, yielding the core between looks (a process
    with other work gets it), then naps up to :data:`MAX_NAP_S` between looks.

    Raises:
        RuntimeError: ``alive()`` turned false while waiting.
    """
    while row[column] < target and idle is not None and idle():
        pass
    deadline = time.perf_counter() + spin_s
    while row[column] < target and time.perf_counter() < deadline:
        os.sched_yield()
    nap = 1e-5
    while row[column] < target:
        if not alive():
            raise RuntimeError("the process on the other side of the handover has died")
        time.sleep(nap)
        nap = min(2 * nap, MAX_NAP_S)


def context() -> Any:
    """The multiprocessing context of every handover: fork where the platform has it, else spawn."""
    return mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")


def _child(target: Callable[..., None], conn: Connection, args: tuple[Any, ...]) -> None:
    # A Ctrl-C or a SIGTERM to the process group is the commanding process's to handle: it stops
    # cleanly, then closes this one. The processes this one starts inherit the ignoring.
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, signal.SIG_IGN)
    target(conn, *args)


class Peer:
    """The commanding side of one control row: the serving process, its pipe, the handshake.

    Args:
        row: The control row (:data:`CONTROL_COLUMNS` int64 counts in a shared block, zeroed).
        target: The serving process's function, called as ``target(conn, *args)``; it ends by
            :func:`serve`. It runs with SIGINT and SIGTERM ignored, as do the processes it
            starts; :meth:`close` kills it if it does not stop when asked.
        args: Its other arguments (picklable where the platform spawns).
        name: How errors name the serving side, as in "``name`` failed: ...".
        spin_s: How long :meth:`receive` watches the count before it naps.
        in_order: Whether plain commands and replies may travel in the block
            (:data:`STORES_IN_ORDER`); False sends everything through the pipe.
        waiter: Waits for the replies instead of watching the count (where it says it waited),
            and hears of each command before it goes out.
    """

    def __init__(
        self,
        row: NDArray[np.int64],
        target: Callable[..., None],
        args: tuple[Any, ...],
        name: str,
        spin_s: float = SPIN_S,
        in_order: bool = STORES_IN_ORDER,
        waiter: Waiter | None = None,
    ) -> None:
        self.row, self.name, self.spin_s, self.in_order = row, name, spin_s, in_order
        self.waiter = waiter
        ctx = context()
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_child, args=(target, child, args), daemon=True)
        self.proc.start()
        child.close()

    def send(self, cmd: str, payload: Any = None, in_block: bool = False) -> None:
        """Hand a command over: announced in the block when ``in_block``, else through the pipe.

        Args:
            cmd: The command's name.
            payload: Its arguments, sent with it when it goes through the pipe.
            in_block: The block already holds what the command needs (a plain step); it still
                goes through the pipe where stores may be reordered.

        Raises:
            RuntimeError: The serving process has died.
        """
        if self.waiter is not None:
            self.waiter.sending(cmd)
        if in_block and self.in_order:
            self.row[CMD] = CMD_BLOCK
        else:
            self.row[CMD] = CMD_PIPE
            try:
                self.conn.send((cmd, payload))
            except (BrokenPipeError, ConnectionResetError):
                raise RuntimeError(f"{self.name} has died") from None
        self.row[SENT] += 1

    def receive(self, idle: Callable[[], bool] | None = None) -> Any:
        """Wait for the reply to the last command (``idle``: work to do meanwhile).

        Returns:
            The reply, or None where the block holds it.

        Raises:
            RuntimeError: The serving side raised (its error and traceback in the message), or
                its process died.
        """
        sent = int(self.row[SENT])
        alive = self.proc.is_alive
        if self.waiter is None or not self.waiter.wait(self.row, SERVED, sent, alive):
            await_count(self.row, SERVED, sent, self.spin_s, alive, idle)
        if self.row[REPLY] == REPLY_BLOCK:
            return None
        status, reply = self.conn.recv()
        if status == "error":
            raise RuntimeError(f"{self.name} failed: {reply}")
        return reply

    def close(self) -> None:
        """Ask the serving process to stop, wait for it (5 s, then kill), close the pipe."""
        close_peers([self])

    def _ask_to_close(self) -> None:
        with contextlib.suppress(RuntimeError, OSError):
            self.send("close")

    def _finish_close(self, timeout: float) -> None:
        self.proc.join(timeout=timeout)
        if self.proc.is_alive():  # it ignores SIGTERM
            self.proc.kill()
            self.proc.join(timeout=1.0)
        self.conn.close()


def close_peers(peers: Sequence[Peer], timeout: float = 5.0) -> None:
    """Stop several serving processes: ask them all at once, then wait for them together.

    Args:
        peers: The commanding sides.
        timeout: Seconds the processes get in all before the ones still running are killed.
    """
    for peer in peers:
        peer._ask_to_close()
    deadline = time.monotonic() + timeout
    for peer in peers:
        peer._finish_close(max(0.0, deadline - time.monotonic()))


def serve(
    conn: Connection,
    row: NDArray[np.int64],
    handle: Handler,
    spin_s: float = SPIN_S,
    idle: Callable[[], bool] | None = None,
    in_order: bool = STORES_IN_ORDER,
    replied: Callable[[], None] | None = None,
) -> None:
    """The serving side's loop: answer the commanding process until it says ``close`` or dies.

    A command announced in the block reaches ``handle`` as ``("step", None)``. A reply of None
    travels in the block (the handler wrote it there); anything else, and every error the handler
    raises, through the pipe.

    Args:
        conn: The pipe to the commanding process.
        row: This pair's control row.
        handle: The work, one command a call.
        spin_s: How long to watch the count before napping.
        idle: Work to do while no command is waiting (one piece a call; False: none left).
        in_order: As :class:`Peer`'s; both sides must agree.
        replied: Called after each reply is handed over (the served count moved).
    """
    parent = os.getppid()
    served = 0
    try:
        while True:
            await_count(row, SENT, served + 1, spin_s, lambda: os.getppid() == parent, idle)
            served += 1
            cmd, payload = ("step", None) if row[CMD] == CMD_BLOCK else conn.recv()
            if cmd == "close":
                break
            try:
                reply, status = handle(cmd, payload), "ok"
            except Exception as exc:  # reported to the commanding side, which raises it
                reply = f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}"
                status = "error"
            if status == "ok" and reply is None and in_order:
                row[REPLY] = REPLY_BLOCK
            else:
                conn.send((status, reply))
                row[REPLY] = REPLY_PIPE
            row[SERVED] = served
            if replied is not None:
                replied()
    except RuntimeError:  # the commanding process is gone: nobody to report to
        pass
