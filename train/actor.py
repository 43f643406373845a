"""The training env in a second process, so that the env's step and the learner's update overlap.

The trainer hands the action to :class:`EnvActor` (:meth:`EnvActor.step_async`), makes the
gradient update that will follow the step (``DQN.update_ahead``), and then collects the step
(:meth:`EnvActor.step_wait`). The env, its APF shaping and the training world pool live in the
actor process; they are built from the same configuration and reset with the same seeds as in the
one-process loop, so the run is the same bit for bit (``tests/test_train_loop.py``).

Commands and replies are pickled through a pipe. As in :mod:`p3at_mj.vector`, each is counted in
a small shared block right after it is sent, and the receiving side watches the count before it
reads the pipe, so that it never sleeps in the read waiting for the scheduler to wake it.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import signal
import traceback
from multiprocessing.connection import Connection
from multiprocessing.shared_memory import SharedMemory
from typing import Any

import numpy as np

from p3at_mj.vector import await_count
from train.config import TrainConfig

SPIN_S = 0.005
"""How long a waiting side watches the count before it naps (s); covers a learner's update."""

_SENT, _SERVED = 0, 1


def _serve(conn: Connection, shm_name: str, cfg: TrainConfig, parent: int) -> None:
    """The actor process: build the env and pool, then answer the trainer's commands."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the trainer's to handle
    from train.evaluate import make_env
    from train.loop import WorldPool, reset_episode

    shm = SharedMemory(name=shm_name)
    counts = np.ndarray((2,), dtype=np.int64, buffer=shm.buf)
    env = make_env(cfg, cfg.world, shaping=cfg.apf_shaping)
    nav = env.unwrapped
    use_pool = cfg.world_pool and cfg.world is None
    pool = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed) if use_pool else None
    received = 0
    try:
        while True:
            await_count(counts, _SENT, received + 1, SPIN_S, lambda: os.getppid() == parent)
            cmd, arg = conn.recv()
            received += 1
            if cmd == "close":
                break
            try:
                if cmd == "reset":
                    episode, recorded = arg
                    obs, info = reset_episode(env, cfg, pool, episode)
                    if recorded:
                        info["world"] = nav.world
                    reply: Any = ("ok", (obs, info))
                else:  # step
                    action, r_ate, recorded = arg
                    if r_ate is not None:
                        env.r_ate = r_ate
                    obs, reward, terminated, truncated, info = env.step(action)
                    if recorded:
                        info["pose"], info["ranges"] = nav.pose, nav.ranges.copy()
                    reply = ("ok", (obs, reward, terminated, truncated, info))
            except Exception as exc:  # reported to the trainer, which raises it
                reply = ("error", f"{type(exc).__name__}: {exc}\n{traceback.format_exc()}")
            conn.send(reply)
            counts[_SERVED] = received
    except RuntimeError:  # the trainer is gone
        pass
    finally:
        env.close()
        del counts
        shm.close()
        conn.close()


class EnvActor:
    """The training env of a configuration, stepped in its own process.

    Args:
        cfg: The training configuration (env, shaping and world pool settings are used).
    """

    def __init__(self, cfg: TrainConfig) -> None:
        self._shm = SharedMemory(create=True, size=16)
        self._counts = np.ndarray((2,), dtype=np.int64, buffer=self._shm.buf)
        self._counts[:] = 0
        ctx = mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(
            target=_serve, args=(child, self._shm.name, cfg, os.getpid()), daemon=True
        )
        self._proc.start()
        child.close()
        self._pending = False
        self._closed = False

    def _send(self, cmd: str, arg: Any) -> None:
        try:
            self._conn.send((cmd, arg))
        except (BrokenPipeError, ConnectionResetError):
            raise RuntimeError("the training env process has died") from None
        self._counts[_SENT] += 1

    def _receive(self) -> Any:
        await_count(self._counts, _SERVED, int(self._counts[_SENT]), SPIN_S, self._proc.is_alive)
        status, reply = self._conn.recv()
        if status == "error":
            raise RuntimeError(f"the training env failed: {reply}")
        return reply

    def reset(self, episode: int, recorded: bool) -> tuple[Any, dict[str, Any]]:
        """Start training episode ``episode`` (its seed and world as in the one-process loop).

        Args:
            episode: The episode number.
            recorded: Also return the world, as ``info["world"]``.
        """
        self._send("reset", (episode, recorded))
        return self._receive()

    def step_async(self, action: int, r_ate: float | None, recorded: bool) -> None:
        """Start a step; ``r_ate`` sets the APF weight first (None: shaping off).

        Args:
            action: The action.
            r_ate: The APF shaping weight for this step, or None.
            recorded: Also return the robot's pose and ranges, as ``info["pose"]`` and
                ``info["ranges"]``.
        """
        if self._pending:
            raise RuntimeError("step_async called twice without step_wait")
        self._send("step", (action, r_ate, recorded))
        self._pending = True

    def step_wait(self) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """The result of the step started by :meth:`step_async`."""
        if not self._pending:
            raise RuntimeError("step_wait called without step_async")
        self._pending = False
        return self._receive()

    def close(self) -> None:
        """Stop the actor process and free the shared block."""
        if self._closed:
            return
        self._closed = True
        with contextlib.suppress(RuntimeError, OSError):
            self._send("close", None)
        self._proc.join(timeout=5)
        if self._proc.is_alive():
            self._proc.terminate()
        self._conn.close()
        del self._counts
        self._shm.close()
        self._shm.unlink()
