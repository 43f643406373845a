"""A batched vector env: many ``NavEnv`` copies split over a few worker processes.

Gymnasium's ``AsyncVectorEnv`` runs one env per process and pays a pipe round trip per env and
step; a ``NavEnv`` step is only a few hundred microseconds, so that overhead eats much of the
second core. :class:`BatchedNavEnv` runs ``num_envs`` envs in ``workers`` processes, the calling
one included, each stepping its share in a loop.

Actions and results travel through one shared memory block. So does the handshake: per worker, a
count of commands sent and of commands served. A step is a number written, not a message sent:
on a virtual machine a pipe message costs a few tens of microseconds to write and read, and waking
the sleeping process it is for costs a few hundred more, as much as stepping one env. The waiting
side watches the count for ``spin_s`` seconds, yielding its core between looks, then sleeps in
short naps until it changes. Commands with arguments (reset, close) and replies the block cannot
hold (errors) still go through a pipe, announced by the same counts.

Where the hardware may reorder stores (anything but x86), the counts alone would not guarantee
that the results written before them are visible, so there every command and reply also goes
through the pipe, whose system calls order memory.

Episodes restart in the step they end (Gymnasium's ``AutoresetMode.SAME_STEP``): the observation
returned is the new episode's first and the old episode's last is in ``info["final_obs"]`` (an
``(num_envs, obs_dim)`` array, valid where ``info["_final_obs"]`` is set), as off-policy learners
need. ``info`` also carries per-env ``is_success``, ``collision``, ``world_id`` (at episode end),
``episode_return`` and ``episode_length`` arrays.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import platform
import signal
import time
from collections.abc import Callable
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj.errors import InputError

STORES_IN_ORDER = platform.machine().lower() in ("x86_64", "amd64", "i386", "i686", "x86")
"""Whether other processes see this machine's stores in program order (x86's TSO model)."""

WORLD_ID_BYTES = 128
"""Room for a world id in the shared block; longer ids are sent through the pipe."""

MAX_NAP_S = 0.002
"""Longest nap between two looks at a count, once ``spin_s`` has passed."""

# The handover's control row (one per worker; the training actor uses the same): its columns,
SENT, SERVED, CMD, REPLY = range(4)
# CMD's values: step with what the block holds, or read the command from the pipe,
CMD_STEP, CMD_PIPE = 0, 1
# REPLY's values: the block holds everything, or a reply waits in the pipe.
REPLY_BLOCK, REPLY_PIPE = 0, 1


def _layout(
    num_envs: int, obs_dim: int, workers: int
) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    return {
        "control": ((max(workers, 1), 4), np.dtype(np.int64)),
        "obs": ((num_envs, obs_dim), np.dtype(np.float32)),
        "final_obs": ((num_envs, obs_dim), np.dtype(np.float32)),
        "reward": ((num_envs,), np.dtype(np.float64)),
        "terminated": ((num_envs,), np.dtype(np.bool_)),
        "truncated": ((num_envs,), np.dtype(np.bool_)),
        "done": ((num_envs,), np.dtype(np.bool_)),
        "success": ((num_envs,), np.dtype(np.bool_)),
        "collision": ((num_envs,), np.dtype(np.bool_)),
        "actions": ((num_envs,), np.dtype(np.int64)),
        "ep_return": ((num_envs,), np.dtype(np.float64)),
        "ep_length": ((num_envs,), np.dtype(np.int64)),
        "world_id": ((num_envs,), np.dtype(f"S{WORLD_ID_BYTES}")),
    }


class SharedArrays:
    """Named numpy arrays in one shared memory block.

    Args:
        layout: Name -> ``(shape, dtype)`` of each array, in block order.
        name: The block of another process to attach to; None creates one.
    """

    def __init__(
        self, layout: dict[str, tuple[tuple[int, ...], np.dtype]], name: str | None = None
    ) -> None:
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
    if row[column] >= target:
        return
    deadline = time.perf_counter() + spin_s
    while row[column] < target and time.perf_counter() < deadline:
        os.sched_yield()
    nap = 1e-5
    while row[column] < target:
        if not alive():
            raise RuntimeError("the process on the other side of the handover has died")
        time.sleep(nap)
        nap = min(2 * nap, MAX_NAP_S)


def _preparer(envs: list[gym.Env]) -> Callable[[], bool]:
    """Idle work for a process waiting on the other: the next procedural world of one env."""
    navs = [env.unwrapped for env in envs]
    return lambda: any(nav.prepare_next_world() for nav in navs)  # type: ignore[attr-defined]


def _worker(
    conn: Connection,
    shm_name: str,
    layout: tuple[int, int, int],
    slot: int,
    indices: list[int],
    env_kwargs: dict[str, Any],
    spin_s: float,
) -> None:
    """Own the envs ``indices`` and serve the parent's commands; errors go back to it."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    gym.logger.min_level = 40
    parent = os.getppid()
    shared = SharedArrays(_layout(*layout), name=shm_name)
    a = shared.arrays
    row = a["control"][slot]
    envs = [gym.make("P3AT-Nav-v0", **env_kwargs) for _ in indices]
    prepare = _preparer(envs)

    def parent_alive() -> bool:
        return os.getppid() == parent

    served = 0
    try:
        while True:
            await_count(row, SENT, served + 1, spin_s, parent_alive, prepare)
            served += 1
            cmd, payload = ("step", None) if row[CMD] == CMD_STEP else conn.recv()
            if cmd == "close":
                break
            try:
                reply: Any = _serve(cmd, payload, envs, indices, a)
                status = "ok"
            except Exception as exc:  # reported to the parent, which raises it
                reply, status = f"{type(exc).__name__}: {exc}", "error"
            if status == "ok" and not reply and STORES_IN_ORDER:
                row[REPLY] = REPLY_BLOCK
            else:
                conn.send((status, reply))
                row[REPLY] = REPLY_PIPE
            row[SERVED] = served
    except RuntimeError:  # the parent is gone: nobody to report to
        pass
    finally:
        for env in envs:
            env.close()
        row = None
        shared.close()
        conn.close()


def _serve(
    cmd: str, payload: Any, envs: list[gym.Env], indices: list[int], a: dict[str, NDArray[Any]]
) -> dict[int, str]:
    """Carry out one command of the parent on this process's envs.

    Returns:
        The world ids of ended episodes that do not fit the shared block (usually none).
    """
    long_ids: dict[int, str] = {}
    if cmd == "reset":
        seeds = payload
        for env, i in zip(envs, indices, strict=True):
            obs, _ = env.reset(seed=seeds[i] if seeds is not None else None)
            a["obs"][i] = obs
            a["ep_return"][i] = 0.0
            a["ep_length"][i] = 0
        return long_ids
    if cmd == "step":
        for env, i in zip(envs, indices, strict=True):
            obs, reward, term, trunc, info = env.step(a["actions"][i])
            a["reward"][i] = reward
            a["terminated"][i] = term
            a["truncated"][i] = trunc
            a["success"][i] = info["is_success"]
            a["collision"][i] = info["collision"]
            a["ep_return"][i] += reward
            a["ep_length"][i] += 1
            done = term or trunc
            a["done"][i] = done
            if done:
                a["final_obs"][i] = obs
                world_id = info["world_id"].encode()
                if len(world_id) <= WORLD_ID_BYTES:
                    a["world_id"][i] = world_id
                else:
                    long_ids[i] = info["world_id"]
                obs, _ = env.reset()
            a["obs"][i] = obs
        return long_ids
    raise ValueError(f"unknown command {cmd!r}")


class BatchedNavEnv(gym.vector.VectorEnv):
    """``num_envs`` copies of ``P3AT-Nav-v0`` stepped by ``workers`` processes.

    Args:
        num_envs: Number of envs.
        workers: Number of processes stepping envs, the calling one included (at most
            ``num_envs``); one per core is right.
        spin_s: How long (s) a process waiting for the other side keeps looking before it naps.
            Covers the gap between two steps, a learner's update included; 0 naps at once.
        **env_kwargs: Arguments of :class:`~p3at_mj.env.NavEnv` (and ``max_episode_steps``).
    """

    def __init__(
        self, num_envs: int, workers: int = 2, spin_s: float = 0.005, **env_kwargs: Any
    ) -> None:
        if num_envs < 1 or workers < 1:
            raise InputError(f"num_envs and workers must be >= 1, got {num_envs}, {workers}")
        if spin_s < 0:
            raise InputError(f"spin_s must be >= 0, got {spin_s}")
        workers = min(workers, num_envs)
        self.spin_s = float(spin_s)
        probe = gym.make("P3AT-Nav-v0", **env_kwargs)
        self.single_observation_space = probe.observation_space
        self.single_action_space = probe.action_space
        probe.close()
        self.num_envs = num_envs
        self.observation_space = gym.vector.utils.batch_space(
            self.single_observation_space, num_envs
        )
        self.action_space = gym.vector.utils.batch_space(self.single_action_space, num_envs)
        self.metadata = {"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP}
        assert isinstance(self.single_observation_space, spaces.Box)
        obs_dim = int(self.single_observation_space.shape[0])
        layout = (num_envs, obs_dim, workers - 1)
        self._shared = SharedArrays(_layout(*layout))
        self._control = self._shared.arrays["control"]
        ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
        splits = np.array_split(np.arange(num_envs), workers)
        # The calling process steps the first share itself while the others step theirs.
        self._local = splits[0].tolist()
        self._local_envs = [gym.make("P3AT-Nav-v0", **env_kwargs) for _ in self._local]
        self._prepare = _preparer(self._local_envs)
        self._conns: list[Connection] = []
        self._procs: list[mp.process.BaseProcess] = []
        for slot, part in enumerate(splits[1:]):
            parent, child = ctx.Pipe()
            args = (child, self._shared.shm.name, layout, slot, part.tolist(), env_kwargs, spin_s)
            proc = ctx.Process(target=_worker, args=args, daemon=True)
            proc.start()
            child.close()
            self._conns.append(parent)
            self._procs.append(proc)
        self._closed_flag = False
        self._waiting = False

    def reset(
        self, *, seed: int | list[int] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Reset every env; ``seed`` (an int) seeds env ``i`` with ``seed + i``."""
        if isinstance(seed, int):
            seeds: list[int] | None = [seed + i for i in range(self.num_envs)]
        else:
            seeds = seed
        self._send("reset", seeds)
        errors = self._collect(lambda: _serve("reset", seeds, *self._local_args()), {})
        if errors:
            raise errors[0]
        return self._shared.arrays["obs"].copy(), {}

    def _local_args(self) -> tuple[list[gym.Env], list[int], dict[str, NDArray[Any]]]:
        return self._local_envs, self._local, self._shared.arrays

    def _send(self, cmd: str, payload: Any) -> None:
        """Hand a command to every worker: in the block for a step, else through the pipe."""
        for slot, conn in enumerate(self._conns):
            row = self._control[slot]
            if cmd == "step" and STORES_IN_ORDER:
                row[CMD] = CMD_STEP
            else:
                row[CMD] = CMD_PIPE
                conn.send((cmd, payload))
            row[SENT] += 1

    def _receive(self, slot: int) -> dict[int, str]:
        """Wait for worker ``slot``'s reply; its error, or its death, raised here."""
        row, proc = self._control[slot], self._procs[slot]
        await_count(row, SERVED, int(row[SENT]), self.spin_s, proc.is_alive, self._prepare)
        if row[REPLY] == REPLY_BLOCK:
            return {}
        status, reply = self._conns[slot].recv()
        if status == "error":
            raise RuntimeError(f"a BatchedNavEnv worker failed: {reply}")
        return reply

    def _collect(
        self, local: Callable[[], dict[int, str]], long_ids: dict[int, str]
    ) -> list[RuntimeError]:
        """Run the caller's share, then read every worker's reply (none is left a step behind).

        Returns:
            The errors met, the caller's first; world ids too long for the block go in
            ``long_ids``.
        """
        errors: list[RuntimeError] = []
        try:
            long_ids.update(local())
        except Exception as exc:
            errors.append(RuntimeError(f"a BatchedNavEnv env failed: {type(exc).__name__}: {exc}"))
        for slot in range(len(self._conns)):
            try:
                long_ids.update(self._receive(slot))
            except RuntimeError as exc:
                errors.append(exc)
        return errors

    def step(self, actions: NDArray[np.integer]) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        """Step every env once; finished episodes restart in the same step."""
        self.step_async(actions)
        return self.step_wait()

    def step_async(self, actions: NDArray[np.integer]) -> None:
        """Hand out the actions and return at once; the workers step while the caller works.

        The caller's own share of the envs is stepped in :meth:`step_wait`. A learner can run
        its gradient update between :meth:`step_async` and :meth:`step_wait`, so that acting and
        learning use different cores.
        """
        if self._waiting:
            raise RuntimeError("step_async called twice without step_wait")
        self._shared.arrays["actions"][:] = np.asarray(actions, dtype=np.int64)
        self._send("step", None)
        self._waiting = True

    def step_wait(self) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        """Wait for the step handed out by :meth:`step_async` and return its results."""
        if not self._waiting:
            raise RuntimeError("step_wait called without step_async")
        long_ids: dict[int, str] = {}
        errors = self._collect(lambda: _serve("step", None, *self._local_args()), long_ids)
        self._waiting = False
        if errors:
            raise errors[0]
        a = self._shared.arrays
        done = a["done"].copy()
        world_ids = {int(i): a["world_id"][i].decode() for i in np.flatnonzero(done)}
        world_ids.update(long_ids)
        info: dict[str, Any] = {
            "final_obs": a["final_obs"].copy(),
            "_final_obs": done,
            "is_success": a["success"].copy(),
            "collision": a["collision"].copy(),
            "episode_return": a["ep_return"].copy(),
            "episode_length": a["ep_length"].copy(),
            "world_id": world_ids,
        }
        a["ep_return"][done] = 0.0
        a["ep_length"][done] = 0
        return (
            a["obs"].copy(),
            a["reward"].copy(),
            a["terminated"].copy(),
            a["truncated"].copy(),
            info,
        )

    def close_extras(self, **kwargs: Any) -> None:
        """Stop the workers and free the shared memory."""
        if self._closed_flag:
            return
        self._closed_flag = True
        with contextlib.suppress(BrokenPipeError, OSError):
            self._send("close", None)
        for proc in self._procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
        for conn in self._conns:
            conn.close()
        for env in self._local_envs:
            env.close()
        self._control = None
        self._shared.close(unlink=True)
