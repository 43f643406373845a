"""Procedural worlds generated and compiled in a helper process, ahead of the resets that draw them.

A fresh procedural world costs a generation and a compilation, the time of many env steps
(``docs/performance.md``); under random actions an episode is barely longer, so a client of the
default env spends much of its time in resets. Yet the worlds the next resets will draw are known in
advance: a procedural reset draws exactly one integer from ``np_random`` (the world's seed) and
nothing else in the episode does, so the seeds of the next ``k`` worlds are the next ``k`` integers
of a copy of the generator. :class:`WorldPrefetcher` hands them to a helper process, which generates
and compiles each and sends back the world and its model (pickled as MuJoCo's binary model format);
a reader thread unpickles each model and makes its data while the client steps, so a reset only
swaps in what is ready.

Nothing changes what a seed gives: the helper runs the same generator and compiler, and a reset
whose seed was not asked for (after ``reset(seed=...)``) or not ready, and not being built right
now, builds its world itself. So trajectories are the same with or without the helper (tested).

The helper starts at the first request as ``python -m p3at_mj.prefetch`` over a socket pair: a
new interpreter, safe beside threads (unlike a fork), that does not import the client's main
script (unlike multiprocessing's ``spawn``, which would run an unguarded script again). It is
stopped by :meth:`WorldPrefetcher.close`, when the object is collected, or when the client
exits (the socket closes). A helper that fails is reported once (a warning) and not used again.
"""

from __future__ import annotations

import contextlib
import logging
import os
import pickle
import socket
import subprocess
import sys
import threading
import traceback
import weakref
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from p3at_mj.scene import build_model
from p3at_mj.worlds import World, WorldConfig, generate_world

log = logging.getLogger(__name__)

WAIT_LIMIT_S = 5.0
"""Longest a reset waits for the world the helper is building before it builds one itself."""


def procedural_world(config: WorldConfig, seed: int) -> World:
    """The procedural world a reset draws for ``seed`` (id ``"<difficulty>-<seed>"``)."""
    rng = np.random.default_rng(seed)
    return generate_world(config, rng, f"{config.difficulty}-{seed}", seed, analyse=False)


def build_world(config: WorldConfig, seed: int) -> tuple[World, mujoco.MjModel]:
    """The procedural world of ``seed`` and its compiled model, as a procedural reset makes them."""
    world = procedural_world(config, seed)
    return world, build_model(world)


def _serve(conn: Connection) -> None:
    """The helper's loop: build the wanted seeds in order, newest wish list first.

    Messages in: the :class:`WorldConfig` first, then lists of wanted seeds (each replacing the
    last), or None to stop. Messages out:
    ``("building", seed)`` before each build, ``("built", seed, pickled (world, model))`` after it,
    ``("error", text)`` on a failure (then it stops).
    """
    wanted: list[int] = []
    sent: set[int] = set()
    try:
        config = conn.recv()
        while True:
            todo = [s for s in wanted if s not in sent]
            while conn.poll(0) or not todo:
                message = conn.recv()
                if message is None:
                    return
                wanted = [int(s) for s in message]
                sent &= set(wanted)
                todo = [s for s in wanted if s not in sent]
            seed = todo[0]
            conn.send(("building", seed))
            # pickled here, unpickled only when taken: a world no longer wanted costs a copy
            payload = pickle.dumps(build_world(config, seed), protocol=pickle.HIGHEST_PROTOCOL)
            conn.send(("built", seed, payload))
            sent.add(seed)
    except (EOFError, BrokenPipeError, KeyboardInterrupt):
        return
    except Exception:
        conn.send(("error", traceback.format_exc()))


def _stop(
    process: subprocess.Popen[bytes],
    conn: Connection,
    reader: threading.Thread,
    closing: threading.Event,
) -> None:
    """Stop a helper: ask, then wait a little, then kill; the reader ends with the socket."""
    closing.set()  # the reader then takes the end of the socket for what it is
    with contextlib.suppress(OSError, ValueError):
        conn.send(None)
    try:
        process.wait(timeout=1.0)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(timeout=1.0)
    if reader.is_alive() and reader is not threading.current_thread():
        reader.join(timeout=1.0)  # the helper's exit closes its end: the reader's recv ends
    conn.close()


class WorldPrefetcher:
    """A helper process that builds the procedural worlds of given seeds ahead of time.

    A reader thread receives what the helper sends, unpickles each wanted world's model and runs
    ``prepare`` on it (the env makes its data and views there), while the client steps: MuJoCo
    releases the GIL in ``mj_step``, so this runs beside the physics and a reset only picks up
    what is ready.

    Args:
        config: The generator's configuration (difficulty and overrides), as the env's.
        prepare: Called on each received model in the reader thread; its result is what
            :meth:`take` returns beside the world (default: the model itself). It must touch
            nothing but the model it is given.
        wait_s: Longest :meth:`take` waits for a world being built or received (None:
            :data:`WAIT_LIMIT_S`; 0: it does not wait, the client builds the world itself).
    """

    def __init__(
        self,
        config: WorldConfig,
        prepare: Callable[[mujoco.MjModel], Any] | None = None,
        wait_s: float | None = None,
    ) -> None:
        self.config = config
        self.wait_s = wait_s
        self._prepare = prepare or (lambda model: model)
        self._conn: Connection | None = None
        self._process: Any = None
        self._reader: threading.Thread | None = None
        self._closing = threading.Event()
        self._finalizer: weakref.finalize[..., WorldPrefetcher] | None = None
        self._lock = threading.Condition()
        self._ready: dict[int, tuple[World, Any]] = {}
        self._wanted: list[int] = []
        self._building: int | None = None
        self.failed = False
        self.served = 0
        """Worlds taken from the helper (a count for tests and benchmarks)."""

    def _start(self) -> None:
        ours, theirs = socket.socketpair()
        # The package's own folder first on the path: a checkout run without installing works too.
        root = str(Path(__file__).resolve().parents[1])
        path = os.pathsep.join(p for p in (root, os.environ.get("PYTHONPATH")) if p)
        try:
            process = subprocess.Popen(
                [sys.executable, "-m", "p3at_mj.prefetch", str(theirs.fileno())],
                pass_fds=(theirs.fileno(),),
                stdin=subprocess.DEVNULL,
                stdout=subprocess.DEVNULL,
                env={**os.environ, "PYTHONPATH": path},
            )
        except OSError as exc:
            ours.close()
            self._fail(f"the world prefetch helper cannot start: {exc}")
            return
        finally:
            theirs.close()
        self.started(process.pid)
        conn = Connection(ours.detach())
        self._conn, self._process, self._closing = conn, process, threading.Event()
        self._reader = threading.Thread(
            target=self._read,
            args=(conn, self._closing),
            name="p3at world prefetch reader",
            daemon=True,
        )
        self._finalizer = weakref.finalize(self, _stop, process, conn, self._reader, self._closing)
        self._send(self.config)
        self._reader.start()

    def started(self, pid: int) -> None:
        """Called once the helper process ``pid`` runs, before it gets work; a subclass may act.

        Args:
            pid: The helper's process id.
        """

    def want(self, seeds: Sequence[int]) -> None:
        """Ask for the worlds of ``seeds``, in order; ready worlds of other seeds are dropped."""
        if self.failed:
            return
        if self._conn is None:
            self._start()
            if self._conn is None:
                return
        with self._lock:
            self._wanted = [int(s) for s in seeds]
            keep = set(self._wanted)
            self._ready = {s: v for s, v in self._ready.items() if s in keep}
        self._send(self._wanted)

    def take(self, seed: int) -> tuple[World, Any] | None:
        """The world of ``seed`` if it is ready, or being built or received now.

        A world being built or received is waited for, up to ``wait_s``.

        Returns:
            ``(world, prepare(model))``, or None: the caller builds the world itself.
        """
        if self._conn is None or self.failed:
            return None
        wait_s = WAIT_LIMIT_S if self.wait_s is None else self.wait_s
        with self._lock:
            if wait_s > 0:
                self._lock.wait_for(
                    lambda: seed in self._ready or self._building != seed or self.failed,
                    timeout=wait_s,
                )
            got = self._ready.pop(seed, None)
        if got is not None:
            self.served += 1
        return got

    def pending(self) -> int:
        """How many of the wanted worlds are not ready yet: the helper's work left."""
        if self._conn is None or self.failed:
            return 0
        with self._lock:
            return sum(1 for s in self._wanted if s not in self._ready)

    def wait_ready(self, seed: int, timeout: float) -> bool:
        """Block until the world of ``seed`` is ready (for tests and benchmarks).

        Returns:
            Whether it is.
        """
        with self._lock:
            return self._lock.wait_for(lambda: seed in self._ready or self.failed, timeout)

    def _send(self, message: Any) -> None:
        conn = self._conn
        if conn is None:
            return
        try:
            conn.send(message)
        except (OSError, ValueError) as exc:
            self._fail(f"the world prefetch helper cannot be reached: {exc}")

    def _read(self, conn: Connection, closing: threading.Event) -> None:
        """The reader thread: take the helper's messages until it stops or fails."""
        try:
            while True:
                message = conn.recv()
                if message[0] == "building":
                    with self._lock:
                        self._building = message[1]
                        self._lock.notify_all()
                elif message[0] == "built":
                    _, seed, payload = message
                    with self._lock:
                        wanted = seed in self._wanted
                    # unpickled and prepared outside the lock, beside the client's stepping
                    ready = None
                    if wanted:
                        world, model = pickle.loads(payload)
                        ready = (world, self._prepare(model))
                    with self._lock:
                        if ready is not None and seed in self._wanted:
                            self._ready[seed] = ready
                        self._building = None
                        self._lock.notify_all()
                else:
                    self._fail(f"the world prefetch helper failed:\n{message[1]}")
                    return
        except (EOFError, OSError, ValueError):
            if not closing.is_set():  # not stopped on purpose (close, collection, exit)
                self._fail("the world prefetch helper exited")
        except Exception as exc:  # a world that cannot be received or prepared
            self._fail(f"a prefetched world could not be prepared: {type(exc).__name__}: {exc}")

    def _fail(self, why: str) -> None:
        with self._lock:
            first = not self.failed
            self.failed = True
            self._ready.clear()
            self._lock.notify_all()
        if first:
            log.warning("%s; worlds are built at reset from now on", why)
            if threading.current_thread() is not self._reader:
                self.close()
            else:  # the reader cannot join itself: stop the helper, leave the rest to close()
                conn, self._conn = self._conn, None
                if conn is not None:
                    with contextlib.suppress(OSError, ValueError):
                        conn.send(None)

    def close(self) -> None:
        """Stop the helper and its reader (a later :meth:`want` starts anew, unless it failed)."""
        self._conn = None
        if self._finalizer is not None:
            self._finalizer()
            self._finalizer = None
        self._process, self._building, self._reader = None, None, None


if __name__ == "__main__":
    _serve(Connection(int(sys.argv[1])))
