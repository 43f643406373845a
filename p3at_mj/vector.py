"""A batched vector env: many ``NavEnv`` copies split over a few worker processes.

Gymnasium's ``AsyncVectorEnv`` runs one env per process and pays a pipe round trip per env and
step; a ``NavEnv`` step is short enough that this overhead eats much of the second core
(``docs/performance.md``). :class:`BatchedNavEnv` runs ``num_envs`` envs in ``workers``
processes, the calling one included, each stepping its share in a loop.

Actions and results travel through one shared memory block, handed over by :mod:`p3at_mj.ipc`
(a count written per step, no pipe message; errors and resets through a pipe). While a process
waits for the others it prepares the next procedural world of its envs. The worker processes
ignore SIGINT and SIGTERM: a signal to the whole process group is the calling process's to handle,
and :meth:`BatchedNavEnv.close` then stops them.

Episodes restart in the step they end (Gymnasium's ``AutoresetMode.SAME_STEP``): the observation
returned is the new episode's first and the old episode's last is in ``info["final_obs"]`` (an
``(num_envs, obs_dim)`` array, valid where ``info["_final_obs"]`` is set), as off-policy learners
need. ``info`` also carries per-env ``is_success``, ``collision``, ``world_id`` (at episode end),
``episode_return`` and ``episode_length`` arrays.
"""

from __future__ import annotations

from collections.abc import Callable
from multiprocessing.connection import Connection
from typing import TYPE_CHECKING, Any, cast

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj.errors import InputError
from p3at_mj.ipc import (
    CONTROL_COLUMNS,
    SPIN_S,
    STORES_IN_ORDER,
    Layout,
    Peer,
    SharedArrays,
    close_peers,
    serve,
)

if TYPE_CHECKING:  # p3at_mj.env imports this module when it makes a vector env
    from p3at_mj.env import NavEnv

WORLD_ID_BYTES = 128
"""Room for a world id in the shared block; longer ids are sent through the pipe."""


def _layout(num_envs: int, obs_dim: int, workers: int) -> Layout:
    return {
        "control": ((max(workers, 1), CONTROL_COLUMNS), np.dtype(np.int64)),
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


def _preparer(envs: list[gym.Env]) -> Callable[[], bool]:
    """Idle work for a process waiting on the other: the next procedural world of one env."""
    navs = [cast("NavEnv", env.unwrapped) for env in envs]
    return lambda: any(nav.prepare_next_world() for nav in navs)


def _worker(
    conn: Connection,
    shm_name: str,
    layout: tuple[int, int, int],
    slot: int,
    indices: list[int],
    env_kwargs: dict[str, Any],
    spin_s: float,
    in_order: bool,
) -> None:
    """Own the envs ``indices`` and serve the parent's commands; errors go back to it."""
    gym.logger.min_level = 40
    shared = SharedArrays(_layout(*layout), name=shm_name)
    a = shared.arrays
    envs = [gym.make("P3AT-Nav-v1", **env_kwargs) for _ in indices]

    def handle(cmd: str, payload: Any) -> dict[int, str] | None:
        return _serve(cmd, payload, envs, indices, a) or None

    try:
        serve(conn, a["control"][slot], handle, spin_s, _preparer(envs), in_order)
    finally:
        for env in envs:
            env.close()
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
    """``num_envs`` copies of ``P3AT-Nav-v1`` stepped by ``workers`` processes.

    Args:
        num_envs: Number of envs.
        workers: Number of processes stepping envs, the calling one included (at most
            ``num_envs``); one per core is right.
        spin_s: How long (s) a process waiting for the other side keeps looking before it naps.
            Covers the gap between two steps, a learner's update included; 0 naps at once.
        **env_kwargs: Arguments of :class:`~p3at_mj.env.NavEnv` (and ``max_episode_steps``);
            leave ``prefetch_worlds`` at 0: the processes prepare their envs' next worlds in
            the time they wait (:meth:`~p3at_mj.env.NavEnv.prepare_next_world`).
    """

    def __init__(
        self, num_envs: int, workers: int = 2, spin_s: float = SPIN_S, **env_kwargs: Any
    ) -> None:
        if num_envs < 1 or workers < 1:
            raise InputError(f"num_envs and workers must be >= 1, got {num_envs}, {workers}")
        if spin_s < 0:
            raise InputError(f"spin_s must be >= 0, got {spin_s}")
        workers = min(workers, num_envs)
        self.spin_s = float(spin_s)
        probe = gym.make("P3AT-Nav-v1", **env_kwargs)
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
        control = self._shared.arrays["control"]
        splits = np.array_split(np.arange(num_envs), workers)
        # The calling process steps the first share itself while the others step theirs.
        self._local = splits[0].tolist()
        self._local_envs = [gym.make("P3AT-Nav-v1", **env_kwargs) for _ in self._local]
        self._prepare = _preparer(self._local_envs)
        in_order = STORES_IN_ORDER  # read here: a test switches the protocol by patching it
        self._peers: list[Peer] = []
        for slot, part in enumerate(splits[1:]):
            args = (
                self._shared.shm.name,
                layout,
                slot,
                part.tolist(),
                env_kwargs,
                spin_s,
                in_order,
            )
            name = "a BatchedNavEnv worker"
            self._peers.append(Peer(control[slot], _worker, args, name, spin_s, in_order))
        self._procs = [peer.proc for peer in self._peers]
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
        for peer in self._peers:
            peer.send(cmd, payload, in_block=cmd == "step")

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
        for peer in self._peers:
            try:
                long_ids.update(peer.receive(self._prepare) or {})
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
        try:  # a second Ctrl-C while the workers end still frees the block
            close_peers(self._peers)  # together: each may take up to its timeout
            for env in self._local_envs:
                env.close()
        finally:
            self._shared.close(unlink=True)
