"""Work for the time the training actor's two processes would otherwise spend waiting.

One option turns all of it on or off: ``EnvActor(idle_work=...)`` (on by default;
``Trainer(idle_work=...)`` passes it on). The runs are the same bit for bit either way
(``tests/test_actor.py``): everything here only moves work to a time when a core would idle.

- The pool's worlds ahead: a helper process at idle priority (Linux's ``SCHED_IDLE``, else the
  lowest nice level) generates and compiles the worlds that the next :data:`POOL_PREFETCH`
  episodes will meet first (:class:`PoolPrefetch`, the pool's
  :class:`~p3at_mj_train.envs.Prebuilder`), so that the actor's resets only bind them. It runs only
  while every core would otherwise idle; a world it has not finished is built by the actor, as
  without it.
- The learner sleeps while the helper has worlds to build: instead of watching the control row
  for the env's reply (:func:`p3at_mj.ipc.await_count`), which keeps its core busy, it waits on a
  semaphore that the actor posts after each reply it was told the learner sleeps for
  (:class:`IdleWork`, the :class:`p3at_mj.ipc.Waiter` of the actor's ``Peer`` and its
  ``serve(replied=...)``). Its core is then free for the helper, and the post takes it back at
  once. It sleeps through every reset (which may build a world) and, after one, through the
  episode's steps while the helper has worlds left; otherwise it watches, which answers sooner.
- While the actor waits for the next action, it computes what the APF shaping needs of the state
  the step will start from (:meth:`p3at_mj.apf.ApfShaping.state_terms`).
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np
from numpy.typing import NDArray

from p3at_mj.apf import ApfShaping
from p3at_mj.ipc import Handler, context
from p3at_mj.prefetch import WorldPrefetcher
from p3at_mj.worlds import World, WorldConfig, config_for
from p3at_mj_train.envs import WorldPool

POOL_PREFETCH = 32
"""How many episodes ahead the pool's helper builds the worlds they will meet first.

Deep enough for the helper to use long idle spells (a validation, the learner's setup) to get
ahead; each world waiting holds its model.
"""

SLEEP_LOOK_S = 0.05
"""How often a sleeping learner looks whether the actor process still lives (s)."""


def lower_priority(pid: int) -> None:
    """Put process ``pid`` at idle priority: it runs only on cores nothing else wants."""
    if hasattr(os, "sched_setscheduler") and hasattr(os, "SCHED_IDLE"):
        with contextlib.suppress(OSError):
            os.sched_setscheduler(pid, os.SCHED_IDLE, os.sched_param(0))
            return
    with contextlib.suppress(OSError, AttributeError):
        os.setpriority(os.PRIO_PROCESS, pid, 19)


class IdlePrefetcher(WorldPrefetcher):
    """A world helper at idle priority, whose worlds in the making are never waited for.

    Started by the actor process, it inherits its ignored SIGINT and SIGTERM: a signal to the
    process group leaves it to the learner, whose stop closes the actor and, with it, the helper.

    Args:
        config: The generator's configuration, as :class:`~p3at_mj.prefetch.WorldPrefetcher`'s.
    """

    def __init__(self, config: WorldConfig) -> None:
        super().__init__(config, wait_s=0.0)

    def started(self, pid: int) -> None:
        """Lower the new helper to idle priority."""
        lower_priority(pid)


class PoolPrefetch:
    """A world pool's :class:`~p3at_mj_train.envs.Prebuilder`: an :class:`IdlePrefetcher`.

    It asks for the worlds that the next ``depth`` episodes meet and the pool has not generated
    yet, in order; the helper starts at the first such request.

    Args:
        pool: The pool.
        depth: How many episodes ahead it looks.
    """

    def __init__(self, pool: WorldPool, depth: int = POOL_PREFETCH) -> None:
        self.pool = pool
        self.depth = depth
        self.helper: IdlePrefetcher | None = None
        self._wanted: list[int] = []

    def ahead(self, indices: list[int]) -> None:
        """Have the helper build, in order, those of the worlds ``indices`` not generated yet."""
        pool = self.pool
        wanted = [pool.world_seed(i) for i in dict.fromkeys(indices) if not pool.generated(i)]
        if wanted == self._wanted:
            return
        if self.helper is None:
            self.helper = IdlePrefetcher(config_for(pool.difficulty))
        self._wanted = wanted
        self.helper.want(wanted)

    def coming(self, episode: int) -> None:
        """Ask for the worlds that episode ``episode`` and the next ones meet first."""
        self.ahead([self.pool.episode_index(e) for e in range(episode, episode + self.depth)])

    def take(self, index: int) -> tuple[World, Any] | None:
        """Pool world ``index`` and its model if the helper has it ready, else None."""
        if self.helper is None:
            return None
        return self.helper.take(self.pool.world_seed(index))

    def busy(self) -> bool:
        """Whether the helper has worlds left to build for the episodes asked for."""
        return self.helper is not None and self.helper.pending() > 0

    def close(self) -> None:
        """Stop the helper, if any."""
        if self.helper is not None:
            self.helper.close()
            self.helper = None


class IdleWork:
    """The idle work of one :class:`~p3at_mj_train.actor.EnvActor`, for both of its processes.

    Made by the learner, handed to the actor process with the ``Peer``'s arguments: the learner
    uses it as its :class:`p3at_mj.ipc.Waiter`, the actor process through :meth:`serving`.
    A reset is the command ``"reset"``; every other command is a step of the episode.
    """

    def __init__(self) -> None:
        ctx = context()
        self._wake = ctx.Semaphore(0)
        self._sleeps = ctx.Value("b", 0, lock=False)  # the learner sleeps for the command sent
        self._busy = ctx.Value("b", 0, lock=False)  # the helper has worlds left, as of a reset
        self._sleeping = False
        self._post = False

    # ------------------------------------------------------------------ learner
    def sending(self, cmd: str) -> None:
        """How to wait for ``cmd``'s reply: sleep through resets and while the helper works."""
        self._sleeping = cmd == "reset" or bool(self._busy.value)
        self._sleeps.value = int(self._sleeping)

    def wait(
        self, row: NDArray[np.int64], column: int, target: int, alive: Callable[[], bool]
    ) -> bool:
        """Sleep until the actor's post for the reply, where the learner sleeps for it.

        Each reply slept for is posted once and taken once, so no post is left over for the next.

        Returns:
            Whether it waited (False: the learner watches the count).

        Raises:
            RuntimeError: The actor process died.
        """
        if not self._sleeping:
            return False
        while not self._wake.acquire(timeout=SLEEP_LOOK_S):  # posted once the count has moved
            if not alive():
                raise RuntimeError("the process on the other side of the handover has died")
        return True

    # ------------------------------------------------------------------ actor process
    def serving(
        self, env: gym.Env, pool: WorldPool | None, first_episode: int, handle: Handler
    ) -> tuple[Handler, Callable[[], bool] | None, Callable[[], None]]:
        """Set the actor process's idle work up around its env, pool and command handler.

        The pool gets a :class:`PoolPrefetch`, which starts on the worlds of the episodes from
        ``first_episode`` (while the learner sets up).

        Args:
            env: The training env (its shaping is prepared while the actor waits).
            pool: The training pool, or None.
            first_episode: The episode the run starts (or resumes) at.
            handle: The actor's command handler.

        Returns:
            ``(handle, idle, replied)`` for :func:`p3at_mj.ipc.serve`.
        """
        prefetch: PoolPrefetch | None = None
        if pool is not None:
            prefetch = PoolPrefetch(pool)
            pool.prebuilder = prefetch
            pool.coming(first_episode)

        def handle_noting(cmd: str, payload: Any) -> Any:
            self._post = bool(self._sleeps.value)  # read before the reply frees the row
            reply = handle(cmd, payload)
            if cmd == "reset":
                self._busy.value = int(prefetch is not None and prefetch.busy())
            return reply

        def prepare_step() -> bool:
            if isinstance(env, ApfShaping) and env.started:
                env.state_terms()
            return False  # nothing more to do until the next command

        idle = prepare_step if isinstance(env, ApfShaping) else None
        return handle_noting, idle, self._replied

    def _replied(self) -> None:
        """Wake the learner if it sleeps for the reply just handed over."""
        if self._post:
            self._post = False
            self._wake.release()
