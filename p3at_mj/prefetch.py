"""Procedural worlds generated and compiled in a helper process, ahead of the resets that draw them.

A fresh procedural world costs about 20 ms (generation 15, compilation 5), the time of some 60 env
steps; under random actions an episode is barely longer, so a client of the default env spends
half its time in resets. Yet the worlds the next resets will draw are known in advance: a
procedural reset draws exactly one integer from ``np_random`` (the world's seed) and nothing else
in the episode does, so the seeds of the next ``k`` worlds are the next ``k`` integers of a copy of
the generator. :class:`WorldPrefetcher` hands them to a helper process, which generates and
compiles each and sends back the world and its model (pickled as MuJoCo's binary model format);
a reset then only unpickles a model and makes its data.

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
import time
import traceback
import weakref
from collections.abc import Sequence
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


def _stop(process: subprocess.Popen[bytes], conn: Connection) -> None:
    """Stop a helper: ask, then wait a little, then kill."""
    with contextlib.suppress(OSError, ValueError):
        conn.send(None)
    try:
        process.wait(timeout=1.0)
    except subprocess.TimeoutExpired:
        process.kill()
        process.wait(timeout=1.0)
    conn.close()


class WorldPrefetcher:
    """A helper process that builds the procedural worlds of given seeds ahead of time.

    Args:
        config: The generator's configuration (difficulty and overrides), as the env's.
    """

    def __init__(self, config: WorldConfig) -> None:
        self.config = config
        self._conn: Connection | None = None
        self._process: Any = None
        self._finalizer: weakref.finalize | None = None
        self._ready: dict[int, bytes] = {}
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
        self._conn, self._process = Connection(ours.detach()), process
        self._finalizer = weakref.finalize(self, _stop, process, self._conn)
        self._send(self.config)

    def want(self, seeds: Sequence[int]) -> None:
        """Ask for the worlds of ``seeds``, in order; ready worlds of other seeds are dropped."""
        if self.failed:
            return
        if self._conn is None:
            self._start()
            if self._conn is None:
                return
        self._wanted = [int(s) for s in seeds]
        keep = set(self._wanted)
        self._ready = {s: v for s, v in self._ready.items() if s in keep}
        self._send(self._wanted)

    def take(self, seed: int) -> tuple[World, mujoco.MjModel] | None:
        """The world of ``seed`` if the helper has it, or is building it now (then it waits).

        Returns:
            ``(world, model)``, or None: the caller builds the world itself.
        """
        if self._conn is None or self.failed:
            return None
        self._receive(block=False)
        if seed not in self._ready and self._building == seed:
            deadline = time.monotonic() + WAIT_LIMIT_S
            while seed not in self._ready and self._building == seed and not self.failed:
                remaining = deadline - time.monotonic()
                if remaining <= 0 or not self._receive(block=True, timeout=remaining):
                    break
        got = self._ready.pop(seed, None)
        if got is None:
            return None
        self.served += 1
        world, model = pickle.loads(got)
        return world, model

    def _send(self, message: Any) -> None:
        assert self._conn is not None
        try:
            self._conn.send(message)
        except (OSError, ValueError) as exc:
            self._fail(f"the world prefetch helper cannot be reached: {exc}")

    def _receive(self, block: bool, timeout: float = 0.0) -> bool:
        """Read the helper's messages: all waiting ones, or (``block``) at least one.

        Returns:
            Whether a message was read.
        """
        assert self._conn is not None
        got = False
        try:
            while self._conn.poll(timeout if block and not got else 0):
                message = self._conn.recv()
                got = True
                if message[0] == "building":
                    self._building = message[1]
                elif message[0] == "built":
                    _, seed, payload = message
                    self._building = None
                    if seed in self._wanted:
                        self._ready[seed] = payload
                else:
                    self._fail(f"the world prefetch helper failed:\n{message[1]}")
                    break
        except (EOFError, OSError):
            self._fail("the world prefetch helper exited")
        return got

    def _fail(self, why: str) -> None:
        if not self.failed:
            log.warning("%s; worlds are built at reset from now on", why)
        self.failed = True
        self._ready.clear()
        self.close()

    def close(self) -> None:
        """Stop the helper (a later :meth:`want` does not start another after a failure)."""
        if self._finalizer is not None:
            self._finalizer()
            self._finalizer = None
        self._conn, self._process, self._building = None, None, None


if __name__ == "__main__":
    _serve(Connection(int(sys.argv[1])))
