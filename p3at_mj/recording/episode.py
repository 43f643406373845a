"""What a recorder keeps between messages: the clock, the open episode, the steps of a batch.

:class:`Clock` is the time every message is stamped with: a time origin plus simulated time;
:class:`Episode` the poses of the episode being recorded and its driven path; :class:`KeptSteps`
the steps waiting to be written to the file together (:data:`STEP_BATCH`).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from p3at_mj.recording.encoding import DrivenPath
from p3at_mj.worlds.world import World

STEP_BATCH = 32
"""Steps a file's per-step messages wait before they are serialised and written together.

Building and writing a step's ``/tf``, ``/lidar`` and ``/step`` between two physics steps costs
more than the same work in a run of steps (the physics has pushed the recorder's code and data
out of the caches in between; ``benchmarks/recorder_overhead.py``). So the recorder keeps each
step (its ``/step`` JSON encoded at once, the rest as numbers) and writes a batch when it is
full, when anything else is written to the file, and at least every ``flush_every_s / 2``
seconds: the file's messages and their order are the same.
"""


class Clock:
    """The time of a recording (ns since the Unix epoch), which never goes backwards.

    Log time is ``origin_ns`` plus simulated time: with the wall clock at the start of a run
    as the origin, a viewer's timeline shows the date and time of day the run was made, and logs
    of one run line up; with origin 0 it is simulated time from 0.

    Args:
        dt: Control period (s): the advance of a step logged without a time.
        origin_ns: The log time of simulated time 0 (ns since the epoch).
    """

    def __init__(self, dt: float, origin_ns: int = 0) -> None:
        self.dt_ns = round(dt * 1e9)
        self.origin_ns = int(origin_ns)
        self.t_ns = self.origin_ns
        self.pose_ns: int | None = None
        """Time of the last pose logged."""

    def sim_s(self, t_ns: int) -> float:
        """The simulated time (s) of log time ``t_ns``."""
        return (t_ns - self.origin_ns) * 1e-9

    def at(self, t: float) -> int:
        """The log time (ns) of simulated time ``t`` (s)."""
        return self.origin_ns + round(t * 1e9)

    def episode_start(self) -> int:
        """An episode's start: one control period after the last pose, if that is now."""
        if self.pose_ns is not None and self.t_ns <= self.pose_ns:
            self.t_ns = self.pose_ns + self.dt_ns
        self.pose_ns = self.t_ns
        return self.t_ns

    def step(self, start_ns: int, t: float | None) -> int:
        """A step's time: ``t`` s after the episode's start, or ``dt`` after the last."""
        if t is None:
            t_ns = self.t_ns + self.dt_ns
        else:
            t_ns = max(self.t_ns, start_ns + round(t * 1e9))
        self.t_ns = self.pose_ns = t_ns
        return t_ns

    def reach(self, t_ns: int) -> int:
        """Advance to ``t_ns`` unless the clock is past it already; the current time."""
        self.t_ns = max(self.t_ns, t_ns)
        return self.t_ns


@dataclass
class Episode:
    """An episode being recorded: its world, its poses so far, its driven path."""

    index: int
    world: World
    start_ns: int
    xs: list[float]
    ys: list[float]
    to_file: bool = True
    steps: int = 0
    reward_sum: float = 0.0
    yaw: float = 0.0
    label: dict[str, object] = field(default_factory=dict)
    path: DrivenPath = field(init=False)

    def __post_init__(self) -> None:
        self.path = DrivenPath(self.index, self.xs[-1], self.ys[-1])

    def add(self, x: float, y: float, yaw: float, reward: object) -> None:
        """One step's pose, and its reward when it is a number."""
        self.xs.append(x)
        self.ys.append(y)
        self.path.add(x, y)
        self.yaw = yaw
        self.steps += 1
        if isinstance(reward, (int, float, np.number)) and not isinstance(reward, bool):
            self.reward_sum += float(reward)


class KeptStep(NamedTuple):
    """A step waiting for its batch (:data:`STEP_BATCH`): its numbers and its ``/step`` JSON.

    ``path`` is the episode's driven path and ``points`` how many of its points the step's
    ``/path`` message holds (``None``: the step has none).
    """

    t_ns: int
    x: float
    y: float
    yaw: float
    ranges: NDArray[np.float64]
    step: bytes
    path: DrivenPath
    points: int | None


@dataclass
class KeptSteps:
    """The steps waiting to be written to the file, and since when the oldest has waited."""

    max_wait_s: float | None
    steps: list[KeptStep] = field(default_factory=list)
    since: float = 0.0

    def keep(self, step: KeptStep) -> bool:
        """Keep a step; whether the batch is due (full, or its first step waited too long)."""
        self.steps.append(step)
        if len(self.steps) == 1:
            self.since = time.monotonic()
            return False
        return len(self.steps) >= STEP_BATCH or (
            self.max_wait_s is not None and time.monotonic() - self.since >= self.max_wait_s
        )

    def take(self) -> list[KeptStep]:
        """The kept steps, in order; none are kept afterwards."""
        steps, self.steps = self.steps, []
        return steps
