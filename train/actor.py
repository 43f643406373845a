"""The training env in a second process, so that the env's step and the learner's update overlap.

The trainer hands the action to :class:`EnvActor` (:meth:`EnvActor.step_async`), makes the
gradient update that will follow the step (``DQN.update_ahead``), and then collects the step
(:meth:`EnvActor.step_wait`). The env, its APF shaping and the training world pool live in the
actor process; they are built from the same configuration and reset with the same seeds as in the
one-process loop, so the run is the same bit for bit (``tests/test_train_loop.py``).

The handover is :mod:`p3at_mj.ipc`'s, as for the vector env: counts in a shared block, so that
neither side reads a pipe for a plain step. The actor watches its count for the next command, and
the trainer its count for the reply. A step's action and, on most steps, its result travel in the
block. Resets, episode ends, recorded steps and errors carry whole info dicts and go through the
pipe, pickled; so does everything on CPUs that may reorder stores.

With ``idle_work`` (the default), the time either process waits does work for the run
(:mod:`p3at_mj_train.idle_work`): a helper at idle priority builds the pool's next worlds, the
trainer sleeps rather than watches while the helper has worlds to build, and the actor prepares
the next step's APF shaping while it waits for the action.

Stops. The actor process, and the helper it starts, ignore SIGINT and SIGTERM (as every
:class:`p3at_mj.ipc.Peer`'s serving process does): a Ctrl-C or a SIGTERM to the whole process group
reaches the learner alone, which stops at the episode end, writes ``last.pt`` and then closes the
actor (:meth:`EnvActor.close`).
"""

from __future__ import annotations

import math
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from p3at_mj.env import NavEnv
from p3at_mj.ipc import CONTROL_COLUMNS, STORES_IN_ORDER, Layout, Peer, SharedArrays, serve
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import (
    nav_of,
    reset_episode,
    set_r_ate,
    training_env,
    training_pool,
)
from p3at_mj_train.idle_work import IdleWork
from p3at_mj_train.memory import agent_obs_dim
from p3at_mj_train.runner import Reset, Step


def _layout(obs_dim: int) -> Layout:
    return {
        "control": ((CONTROL_COLUMNS,), np.dtype(np.int64)),
        "action": ((1,), np.dtype(np.int64)),
        "r_ate": ((1,), np.dtype(np.float64)),
        "obs": ((obs_dim,), np.dtype(np.float32)),
        "reward": ((1,), np.dtype(np.float64)),
        "env_reward": ((1,), np.dtype(np.float64)),
    }


def _serve(
    conn: Connection,
    shm_name: str,
    obs_dim: int,
    cfg: TrainConfig,
    in_order: bool,
    idle_work: IdleWork | None,
    first_episode: int,
) -> None:
    """The actor process: build the env and pool, then answer the trainer's commands."""
    shared = SharedArrays(_layout(obs_dim), name=shm_name)
    a = shared.arrays
    env = training_env(cfg)
    nav = nav_of(env)
    pool = training_pool(cfg)

    def handle(cmd: str, arg: Any) -> Any:
        if cmd == "reset":
            episode, recorded = arg
            obs, info = reset_episode(env, cfg, pool, episode, recorded)
            return Reset(obs, info, nav.world if recorded else None)
        if arg is None:  # a plain step: its action and r_ate are in the block
            rate = float(a["r_ate"][0])
            arg = (int(a["action"][0]), None if math.isnan(rate) else rate, False)
        action, r_ate, recorded = arg
        if r_ate is not None:
            set_r_ate(env, r_ate)
        obs, reward, terminated, truncated, info = env.step(action)
        if recorded:
            return Step(obs, reward, terminated, truncated, info, nav.pose, nav.ranges.copy())
        if terminated or truncated or not in_order:
            return Step(obs, reward, terminated, truncated, info)
        # the usual step: the block holds all that the loop reads of it
        a["obs"][:] = obs
        a["reward"][0] = reward
        a["env_reward"][0] = info["apf"]["env_reward"] if "apf" in info else reward
        return None

    try:
        if idle_work is None:
            serve(conn, a["control"], handle, in_order=in_order)
        else:
            noting, idle, replied = idle_work.serving(env, pool, first_episode, handle)
            serve(conn, a["control"], noting, idle=idle, in_order=in_order, replied=replied)
    finally:
        if pool is not None:
            pool.close()
        env.close()
        shared.close()
        conn.close()


class EnvActor:
    """The training env of a configuration, stepped in its own process (an ``EnvRunner``).

    Args:
        cfg: The training configuration (env, shaping and world pool settings are used).
        first_episode: The episode the run starts (or resumes) at: the pool's helper starts on
            the worlds of the episodes from there.
        idle_work: Use the time either process waits (:mod:`p3at_mj_train.idle_work`); the run
            is the same bit for bit without it.
    """

    concurrent = True

    def __init__(self, cfg: TrainConfig, first_episode: int = 0, idle_work: bool = True) -> None:
        self._nav = nav_of(training_env(cfg))  # only read here: spaces, robot, control period
        obs_dim = agent_obs_dim(
            int(np.prod(self._nav.observation_space.shape)), cfg.history, cfg.map_rays
        )
        self._shared = SharedArrays(_layout(obs_dim))
        self._a = self._shared.arrays
        self._shaping = cfg.apf_shaping
        in_order = STORES_IN_ORDER  # read here: a test switches the protocol by patching it
        work = IdleWork() if idle_work else None
        args = (self._shared.shm.name, obs_dim, cfg, in_order, work, first_episode)
        try:
            self._peer = Peer(
                self._a["control"], _serve, args, "the training env", in_order=in_order, waiter=work
            )
        except BaseException:  # a Ctrl-C while the process starts: free the block all the same
            self._shared.close(unlink=True)
            self._nav.close()
            raise
        self._proc = self._peer.proc
        self._pending = False
        self._closed = False

    @property
    def nav(self) -> NavEnv:
        """A ``NavEnv`` of the run's settings in this process, to read (it is not stepped)."""
        return self._nav

    def reset(self, episode: int, recorded: bool) -> Reset:
        """Start training episode ``episode`` (its seed and world as in the one-process loop).

        Args:
            episode: The episode number.
            recorded: Also return the world.
        """
        self._peer.send("reset", (episode, recorded))
        reply = self._peer.receive()
        assert isinstance(reply, Reset)
        return reply

    def step_async(self, action: int, r_ate: float | None, recorded: bool) -> None:
        """Start a step; ``r_ate`` sets the APF weight first (None: shaping off).

        Args:
            action: The action.
            r_ate: The APF shaping weight for this step, or None.
            recorded: Also return the robot's pose and ranges.
        """
        if self._pending:
            raise RuntimeError("step_async called twice without step_wait")
        if not recorded:  # the block carries it (ignored where everything goes by pipe)
            self._a["action"][0] = action
            self._a["r_ate"][0] = math.nan if r_ate is None else r_ate
        self._peer.send("step", (action, r_ate, recorded), in_block=not recorded)
        self._pending = True

    def step_wait(self) -> Step:
        """The result of the step started by :meth:`step_async`.

        ``info`` is the env's whole info on recorded steps and at episode ends. On the other
        steps it holds what the training loop reads of it: ``is_success`` and ``collision``
        (both False: the episode goes on) and, with shaping, ``apf["env_reward"]``.

        Raises:
            RuntimeError: No step is pending, or the env failed (its error in the message).
        """
        if not self._pending:
            raise RuntimeError("step_wait called without step_async")
        self._pending = False
        reply = self._peer.receive()
        if reply is not None:
            assert isinstance(reply, Step)
            return reply
        reward = float(self._a["reward"][0])
        info: dict[str, Any] = {"is_success": False, "collision": False}
        if self._shaping:
            info["apf"] = {"env_reward": float(self._a["env_reward"][0])}
        return Step(self._a["obs"].copy(), reward, False, False, info)

    def close(self) -> None:
        """Stop the actor process, free the shared block and close the env read here."""
        if self._closed:
            return
        self._closed = True
        try:  # a second Ctrl-C while the process ends still frees the block
            self._peer.close()
            self._nav.close()
        finally:
            self._a = {}
            self._shared.close(unlink=True)
