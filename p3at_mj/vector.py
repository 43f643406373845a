"""A batched vector env: many ``NavEnv`` copies split over a few worker processes.

Gymnasium's ``AsyncVectorEnv`` runs one env per process and pays a pipe round trip per env and
step; a ``NavEnv`` step is only a few hundred microseconds, so that overhead eats much of the
second core. :class:`BatchedNavEnv` runs ``num_envs`` envs in ``workers`` processes, each stepping
its share in a loop, and exchanges actions and results through shared memory with one short message
per worker and step.

Episodes restart in the step they end (Gymnasium's ``AutoresetMode.SAME_STEP``): the observation
returned is the new episode's first and the old episode's last is in ``info["final_obs"]`` (an
``(num_envs, obs_dim)`` array, valid where ``info["_final_obs"]`` is set), as off-policy learners
need. ``info`` also carries per-env ``is_success``, ``collision``, ``world_id`` (at episode end),
``episode_return`` and ``episode_length`` arrays.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import signal
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj.errors import InputError


def _layout(num_envs: int, obs_dim: int) -> dict[str, tuple[tuple[int, ...], np.dtype]]:
    return {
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
    }


class _Shared:
    """Named numpy views over one shared memory block."""

    def __init__(self, num_envs: int, obs_dim: int, name: str | None = None) -> None:
        layout = _layout(num_envs, obs_dim)
        sizes = {k: int(np.prod(shape)) * dt.itemsize for k, (shape, dt) in layout.items()}
        total = sum(sizes.values())
        self.shm = SharedMemory(name=name, create=name is None, size=total)
        self.arrays: dict[str, NDArray[Any]] = {}
        offset = 0
        for key, (shape, dt) in layout.items():
            self.arrays[key] = np.ndarray(shape, dtype=dt, buffer=self.shm.buf, offset=offset)
            offset += sizes[key]

    def close(self, unlink: bool = False) -> None:
        self.arrays.clear()
        self.shm.close()
        if unlink:
            self.shm.unlink()


def _worker(
    conn: Connection,
    shm_name: str,
    num_envs: int,
    obs_dim: int,
    indices: list[int],
    env_kwargs: dict[str, Any],
) -> None:
    """Own the envs ``indices`` and step them on request; errors go back to the parent."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the parent's to handle
    gym.logger.min_level = 40
    shared = _Shared(num_envs, obs_dim, name=shm_name)
    a = shared.arrays
    envs = [gym.make("P3AT-Nav-v0", **env_kwargs) for _ in indices]
    try:
        while True:
            cmd, payload = conn.recv()
            try:
                reply = _serve(cmd, payload, envs, indices, a)
            except Exception as exc:  # reported to the parent, which raises it
                conn.send(("error", f"{type(exc).__name__}: {exc}"))
                continue
            if cmd == "close":
                break
            conn.send(("ok", reply))
    finally:
        for env in envs:
            env.close()
        shared.close()
        conn.close()


def _serve(
    cmd: str, payload: Any, envs: list[gym.Env], indices: list[int], a: dict[str, NDArray[Any]]
) -> Any:
    """Carry out one command of the parent on this worker's envs; returns the reply."""
    if cmd == "reset":
        seeds = payload
        for env, i in zip(envs, indices, strict=True):
            obs, _ = env.reset(seed=seeds[i] if seeds is not None else None)
            a["obs"][i] = obs
            a["ep_return"][i] = 0.0
            a["ep_length"][i] = 0
        return None
    if cmd == "step":
        world_ids: dict[int, str] = {}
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
                world_ids[i] = info["world_id"]
                obs, _ = env.reset()
            a["obs"][i] = obs
        return world_ids
    if cmd == "close":
        return None
    raise ValueError(f"unknown command {cmd!r}")


class BatchedNavEnv(gym.vector.VectorEnv):
    """``num_envs`` copies of ``P3AT-Nav-v0`` stepped by ``workers`` processes.

    Args:
        num_envs: Number of envs.
        workers: Number of processes stepping envs, the calling one included (at most
            ``num_envs``); one per core is right.
        **env_kwargs: Arguments of :class:`~p3at_mj.env.NavEnv` (and ``max_episode_steps``).
    """

    def __init__(self, num_envs: int, workers: int = 2, **env_kwargs: Any) -> None:
        if num_envs < 1 or workers < 1:
            raise InputError(f"num_envs and workers must be >= 1, got {num_envs}, {workers}")
        workers = min(workers, num_envs)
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
        self._shared = _Shared(num_envs, obs_dim)
        ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
        splits = np.array_split(np.arange(num_envs), workers)
        # The calling process steps the first share itself while the others step theirs: the
        # wake-up latency of the worker processes (a few hundred microseconds on a VM) is then
        # hidden behind useful work instead of being waited for.
        self._local = splits[0].tolist()
        self._local_envs = [gym.make("P3AT-Nav-v0", **env_kwargs) for _ in self._local]
        self._conns: list[Connection] = []
        self._procs: list[mp.process.BaseProcess] = []
        for part in splits[1:]:
            parent, child = ctx.Pipe()
            proc = ctx.Process(
                target=_worker,
                args=(child, self._shared.shm.name, num_envs, obs_dim, part.tolist(), env_kwargs),
                daemon=True,
            )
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
        for conn in self._conns:
            conn.send(("reset", seeds))
        _serve("reset", seeds, self._local_envs, self._local, self._shared.arrays)
        for conn in self._conns:
            self._receive(conn)
        return self._shared.arrays["obs"].copy(), {}

    def _receive(self, conn: Connection) -> Any:
        """A worker's reply; its error, or its death, raised here."""
        try:
            status, reply = conn.recv()
        except EOFError:
            raise RuntimeError("a BatchedNavEnv worker died") from None
        if status == "error":
            raise RuntimeError(f"a BatchedNavEnv worker failed: {reply}")
        return reply

    def step(self, actions: NDArray[np.integer]) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        """Step every env once; finished episodes restart in the same step."""
        self.step_async(actions)
        return self.step_wait()

    def step_async(self, actions: NDArray[np.integer]) -> None:
        """Send the actions and return at once; the worker processes step while the caller works.

        The caller's own share of the envs is stepped in :meth:`step_wait`. A learner can run
        its gradient update between :meth:`step_async` and :meth:`step_wait`, so that acting and
        learning use different cores.
        """
        if self._waiting:
            raise RuntimeError("step_async called twice without step_wait")
        self._shared.arrays["actions"][:] = np.asarray(actions, dtype=np.int64)
        for conn in self._conns:
            conn.send(("step", None))
        self._waiting = True

    def step_wait(self) -> tuple[Any, Any, Any, Any, dict[str, Any]]:
        """Wait for the step sent by :meth:`step_async` and return its results."""
        if not self._waiting:
            raise RuntimeError("step_wait called without step_async")
        world_ids: dict[int, str] = {}
        errors: list[RuntimeError] = []
        try:
            world_ids.update(
                _serve("step", None, self._local_envs, self._local, self._shared.arrays)
            )
        except Exception as exc:
            errors.append(RuntimeError(f"a BatchedNavEnv env failed: {type(exc).__name__}: {exc}"))
        for conn in self._conns:  # read every reply, so no worker is left out of step
            try:
                world_ids.update(self._receive(conn))
            except RuntimeError as exc:
                errors.append(exc)
        self._waiting = False
        if errors:
            raise errors[0]
        a = self._shared.arrays
        done = a["done"].copy()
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
        for conn in self._conns:
            with contextlib.suppress(BrokenPipeError, OSError):
                conn.send(("close", None))
        for proc in self._procs:
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
        for conn in self._conns:
            conn.close()
        for env in self._local_envs:
            env.close()
        self._shared.close(unlink=True)
