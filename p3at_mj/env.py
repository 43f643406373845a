"""The navigation env: a Pioneer 3-AT drives to a goal through an obstacle world.

Registered as ``P3AT-Nav-v1``; see :class:`NavEnv` for its spaces, rewards and arguments.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium import spaces
from numpy.typing import NDArray

from p3at_mj.binding import BoundModel, bind
from p3at_mj.env_checks import (
    RENDER_MODES,
    action_index,
    check_arguments,
    check_perturbation,
    option_world,
)
from p3at_mj.errors import InputError
from p3at_mj.observation import ObservationLayout
from p3at_mj.perturb import Applied, Perturbation, reapply
from p3at_mj.prefetch import WorldPrefetcher, procedural_world
from p3at_mj.reward import RewardConfig, reward_terms
from p3at_mj.robot import DifferentialDrive, RobotParams, refresh_rays, steering_to_omega
from p3at_mj.scene import (
    SHARED_MODELS,
    TOPDOWN_CAMERA,
    ModelCache,
    build_model,
    named_cache,
)
from p3at_mj.worlds import World, config_for
from p3at_mj.worlds.io import load_worlds
from p3at_mj.worlds.seeds import VALIDATION_SEED_BASE

PAPER_STEERING_DEG: tuple[float, ...] = (0.0, 30.0, -30.0, 45.0, -45.0)
"""The paper's eq. 4 steering angles in action-index order (degrees, left positive)."""

TRAINING_SEED_LIMIT = VALIDATION_SEED_BASE
"""Procedural worlds draw seeds below this; validation worlds and the shipped test suites use
seeds from it up (``p3at_mj/worlds/seeds.py``)."""

PAPER_SPEED = 0.8
"""Forward speed of the paper (m/s)."""

P3AT_TOP_SPEED = 0.7
"""Top speed of the real P3-AT (m/s), the cap of ``real_limits=True``."""

P3AT_TOP_YAW_RATE_DEG = 140.0
"""Top yaw rate of the real P3-AT (deg/s), the cap of ``real_limits=True``."""


class NavEnv(gym.Env):
    """Point-to-goal navigation of a skid-steer Pioneer 3-AT among static obstacles.

    ## Description
    The robot starts at a world's start pose and must reach its goal without touching an
    obstacle, driving at a set forward speed and choosing one of five steering angles every
    control period, as in the paper "Path Planning Method of Mobile Robot Using Improved Deep
    Reinforcement Learning" (sections 3.2 to 3.5). The steering angle ``delta`` becomes a yaw
    rate by the paper's eq. 2, ``omega = v tan(delta) / d`` with ``d`` the wheelbase, and a
    skid-steer differential controller turns ``(v, omega)`` into the four wheel speeds: it
    inverts a steady-turn model of the wheels' lateral slip and the servos' give
    (:mod:`p3at_mj.skid`), so each action turns at the yaw rate it commands (how closely:
    ``docs/calibration.md``), and it slows both sides down at the wheel speed limit, keeping the
    turn radius (so the sharpest turns drive slower: at 0.8 m/s the +-30 and +-45 degree actions
    move at about 0.76 and 0.59 m/s, ``action_speeds``). Worlds are fixed, drawn from a suite, or
    generated anew from the reset seed.

    ## Action Space
    ``Discrete(5)``: the steering angle, index -> degrees (left positive): 0 -> 0, 1 -> +30,
    2 -> -30, 3 -> +45, 4 -> -45 (``steering_deg`` changes the set). The forward speed is
    ``speed``.

    ## Observation Space
    ``Box(float32)``, dimensionless, in this order:

    * 0-8: lidar ranges at -90, -67.5, ..., +90 deg (right to left) divided by ``range_scale``
      (10 m, the lidar's range, as in eq. 3) and clipped to [0, 1]; a ray that hits nothing
      within 10 m reads 1.
    * 9: beta, the bearing of the goal from the heading, divided by pi (left positive), in
      (-1, 1].
    * 10: the goal distance divided by ``distance_scale`` and clipped to [0, 1]
      (``observe_distance``, on by default).
    * next 5: the previous action, one-hot (``observe_previous_action``, off by default).

    ## Rewards
    Eq. 5 of the paper as named terms (:mod:`p3at_mj.reward`), exactly one non-zero per step,
    ``reward == sum(info["reward_terms"].values())``: ``collision`` -100, ``goal`` +20 within
    ``d_g``, ``near`` +2 within ``d_n`` while getting closer, ``closer`` +1, ``still`` -1 when the
    goal distance changes by less than ``still_tolerance``, ``away`` -2 otherwise. The APF
    shaping of eq. 6 is a wrapper, :class:`p3at_mj.apf.ApfShaping`.

    ## Starting State
    The robot stands at the world's start pose ``(x, y, yaw)`` at rest. With procedural worlds
    (``world=None``), every reset draws a new world from ``self.np_random``, so ``reset(seed=s)``
    gives the same world and the same trajectory for the same actions. ``reset(options={"world":
    w})`` drives one episode on the World ``w`` and leaves the env's own worlds as they were (the
    next reset without it goes on with them); it is the only option, and ``w`` must be a World:
    which worlds an env draws from is its configuration (``world`` below, set at
    ``gymnasium.make``), not a per-episode option, so a suite name or a path there is refused.

    ## Episode End
    Terminated when the robot touches an obstacle (a contact of the chassis, whose box covers
    the wheels' footprint, with an obstacle or wall) or a lidar ray reads less than ``d_o``
    (``info["collision"]``), or when the goal distance drops below ``d_g``
    (``info["is_success"]``). Truncated after ``max_episode_steps`` steps by Gymnasium's
    ``TimeLimit`` (500 for ``P3AT-Nav-v1``, 50 s at the default control period).

    ## Arguments
    ``gymnasium.make("P3AT-Nav-v1", **kwargs)`` takes every argument of ``__init__``:

    * ``world`` (None): None for procedural worlds, a World, a list of Worlds, a path to a world
      or a suite folder, or a shipped suite name (``test-medium``, ``paper``).
    * ``difficulty`` ("medium") and ``world_overrides`` (None, WorldConfig fields): the
      generator of procedural worlds.
    * ``suite_order`` ("cycle"): ``cycle`` through a suite in order or ``sample`` one per reset.
    * ``control_period`` (0.1 s): the paper's T, rounded to whole physics steps (``dt``).
    * ``speed`` (0.8 m/s): forward speed; the real P3-AT tops out at 0.7 m/s.
    * ``real_limits`` (False): cap the drive at the real robot's 0.7 m/s and 140 deg/s.
    * ``steering_deg`` ((0, 30, -30, 45, -45)): steering angle of each action (deg).
    * ``reward`` (RewardConfig()): eq. 5 thresholds (d_o 0.35 m, d_g 0.5 m, d_n 1.5 m) and values.
    * ``range_scale`` (10 m): the range that reads 1. Eq. 3 divides by the lidar's 10 m, which
      squeezes the 0.35 m between a safe pass and a collision into 0.035 of the input; a smaller
      scale (say 3 m) spreads the near field over more of it.
    * ``observe_distance`` (True), ``distance_scale`` (10 m), ``observe_previous_action``
      (False): the optional observation entries.
    * ``range_noise`` (0 m, Gaussian standard deviation), ``range_dropout`` (0, probability a ray
      reads no hit), ``latency_steps`` (0 control periods): robustness knobs, seeded.
    * ``render_mode`` (None or ``rgb_array``), ``render_camera`` (``topdown`` or ``chase``),
      ``render_size`` ((480, 480) pixels): offscreen rendering through ``mujoco.Renderer``
      (EGL, no display).
    * ``model_cache`` (``"shared"``, the process's :data:`p3at_mj.scene.SHARED_MODELS`): where
      compiled worlds live; envs of one process that drive the same world share its model, and a
      data an env leaves behind when it moves on is reused by the next. ``"private"`` gives this
      env a cache of its own, for an env whose model is to be changed (domain randomisation); a
      :class:`~p3at_mj.scene.ModelCache` is used as given.
    * ``prefetch_worlds`` (0): how many procedural worlds a helper process generates and compiles
      ahead of the resets that will draw them (:mod:`p3at_mj.prefetch`), so that a reset only
      binds a ready world instead of building one; the worlds and trajectories are the same as
      without it. Opt-in: the default env starts no process. The helper starts at the first
      procedural reset without a seed (a reset with one draws a world no one could foresee, and
      one after it is asked for only when the client resets without seeding again); each
      waiting world holds its model and data. Vector envs and training prepare
      worlds their own way and leave it at 0. Off with ``range_noise`` or ``range_dropout``,
      which draw from ``np_random`` during the episode.
    * ``perturbation`` (None): a :class:`~p3at_mj.perturb.Perturbation` of floor friction, mass,
      motor gain and lidar mount yaw, applied to the model at every reset and undone at the next
      (the attribute may change between episodes); an env given one keeps its models to itself
      (``"shared"`` becomes ``"private"``; one sharing them refuses one set later). None or the
      nominal one leaves the model as compiled.

    ## Version History
    * v1: the constraint solver stops at a tolerance of 1e-5 instead of MuJoCo's default 1e-8
      (``assets/p3at.xml``): a cheaper control step, every calibration figure of
      ``docs/calibration.md`` unchanged to its printed digits, but trajectories (and so training
      runs) differ from v0's in their last digits and then beyond.
    * v0: first release (eq. 5 reward, eq. 2 steering, chi-compensated skid-steer drive).
    """

    metadata = {"render_modes": list(RENDER_MODES), "render_fps": 10}  # noqa: RUF012

    def __init__(
        self,
        world: World | Sequence[World] | str | Path | None = None,
        difficulty: str = "medium",
        world_overrides: dict[str, Any] | None = None,
        suite_order: str = "cycle",
        control_period: float = 0.1,
        speed: float = PAPER_SPEED,
        real_limits: bool = False,
        steering_deg: Sequence[float] = PAPER_STEERING_DEG,
        reward: RewardConfig | None = None,
        observe_distance: bool = True,
        distance_scale: float = 10.0,
        range_scale: float = 10.0,
        observe_previous_action: bool = False,
        range_noise: float = 0.0,
        range_dropout: float = 0.0,
        latency_steps: int = 0,
        render_mode: str | None = None,
        render_camera: str = TOPDOWN_CAMERA,
        render_size: tuple[int, int] = (480, 480),
        model_cache: ModelCache | Literal["shared", "private"] = "shared",
        prefetch_worlds: int = 0,
        perturbation: Perturbation | None = None,
    ) -> None:
        check_arguments(locals())  # every argument as given, by name
        self.worlds = load_worlds(world)
        self.world_config = config_for(difficulty, **(world_overrides or {}))
        self.suite_order = suite_order
        self.speed = float(speed)
        self.real_limits = real_limits
        self.steering = np.radians(np.asarray(steering_deg, dtype=np.float64))
        self.reward_config = reward or RewardConfig()
        self.observe_distance = observe_distance
        self.distance_scale = float(distance_scale)
        self.range_scale = float(range_scale)
        self.observe_previous_action = observe_previous_action
        self.range_noise = float(range_noise)
        self.range_dropout = float(range_dropout)
        self.latency_steps = int(latency_steps)
        self.render_mode = render_mode
        self.render_camera = render_camera
        self.render_size = render_size
        self._requested_period = float(control_period)

        self.perturbation = perturbation
        self._perturbed: Applied | None = None  # what the episode's perturbation changed
        self._models = named_cache(
            "private" if perturbation is not None and model_cache == "shared" else model_cache
        )
        self._held: tuple[str, BoundModel] | None = None
        self._prepared: tuple[int, World, BoundModel] | None = None
        self.prefetch_worlds = int(prefetch_worlds)
        self._prefetcher: WorldPrefetcher | None = None
        self._suite_index = 0
        self._renderer: mujoco.Renderer | None = None
        n_actions = len(self.steering)
        self.action_space: spaces.Discrete = spaces.Discrete(n_actions)
        self.observation_layout = ObservationLayout(
            observe_distance, n_actions if observe_previous_action else 0
        )
        self.observation_structure = self.observation_layout.structure
        low, high = self.observation_layout.bounds()
        self.observation_space: spaces.Box = spaces.Box(low, high, dtype=np.float32)
        self.world: World = self.worlds[0] if self.worlds else self._draw_world(0)
        self._load(self.world, procedural=not self.worlds)

    # ------------------------------------------------------------------ model
    def _draw_world(self, seed: int) -> World:
        return procedural_world(self.world_config, seed)

    def _peek_seeds(self, count: int) -> list[int]:
        """The world seeds of the next ``count`` procedural resets.

        Read from a copy of ``np_random``: a procedural reset draws one integer, nothing else does.
        """
        peek = np.random.Generator(type(self.np_random.bit_generator)())
        peek.bit_generator.state = self.np_random.bit_generator.state
        return [int(peek.integers(TRAINING_SEED_LIMIT)) for _ in range(count)]

    def _procedural(self, world_seed: int) -> tuple[World, BoundModel | None]:
        """The world of a procedural reset: prepared, prefetched, or (None) to be built now."""
        ahead, self._prepared = self._prepared, None
        if ahead is not None and ahead[0] == world_seed:
            return ahead[1], ahead[2]
        if self._prefetcher is not None:
            got = self._prefetcher.take(world_seed)
            if got is not None:
                return got  # (world, its model bound by _bind in the prefetcher's reader)
        return self._draw_world(world_seed), None

    def _prefetch_next(self) -> None:
        """Ask the helper for the worlds of the next resets (see ``prefetch_worlds``)."""
        if not self.prefetch_worlds or self.range_noise or self.range_dropout:
            return
        if self._prefetcher is None:
            self._prefetcher = WorldPrefetcher(self.world_config, prepare=self._bind)
        self._prefetcher.want(self._peek_seeds(self.prefetch_worlds))

    def _model_key(self, world: World) -> str:
        """``world``'s key in the model cache (models are bound per control period)."""
        return self._models.key(world, f"{self._requested_period!r}")

    def add_model(self, world: World, model: mujoco.MjModel) -> None:
        """Keep a model of ``world`` compiled elsewhere, for a reset with ``options["world"]``.

        The reset then binds ``model`` instead of compiling the world (the model must be
        :func:`p3at_mj.scene.build_model` of ``world``, as a helper process that built the world
        ahead makes it). A model the cache already holds for the world is kept instead.

        Args:
            world: The world.
            model: Its compiled model.
        """
        self._models.put(self._model_key(world), model)

    def _load(self, world: World, procedural: bool, prepared: BoundModel | None = None) -> None:
        """Bind ``world``'s model and a data for it.

        A procedural world is compiled for its one episode (unless ``prepared`` holds it
        already). Any other world comes from the model cache, compiled once per process and
        period, with a data another env left there if any.
        """
        if self._held is not None:
            self._models.give_back(*self._held)
            self._held = None
        if prepared is not None:
            bound = prepared
        elif procedural:
            bound = self._bind(build_model(world))
        else:
            key = self._model_key(world)
            bound = self._models.take(key, world, self._bind)
            self._held = (key, bound)
        self.world = world
        self.model, self.data, self.ids = bound.model, bound.data, bound.ids
        self._rays, self._contact = bound.rays, bound.contact
        self._xy, self._quat = bound.xy, bound.quat
        self._goal = np.asarray(world.goal, dtype=np.float64)
        if not hasattr(self, "drive"):  # first world: bind what depends on the robot alone
            self._bind_robot()
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    def _bind(self, model: mujoco.MjModel) -> BoundModel:
        """Data, ids and the views into mjData the step reads, for one compiled model."""
        return bind(model, self._requested_period)

    def _bind_robot(self) -> None:
        """What depends on the robot alone: limits, timing and the wheel commands per action."""
        self.robot = RobotParams.from_model(self.model)  # the same robot in every world
        self.drive = DifferentialDrive(
            self.robot,
            max_speed=P3AT_TOP_SPEED if self.real_limits else None,
            max_yaw_rate=math.radians(P3AT_TOP_YAW_RATE_DEG) if self.real_limits else None,
        )
        self.n_substeps = max(1, round(self._requested_period / self.model.opt.timestep))
        self.dt = self.n_substeps * self.model.opt.timestep
        self.ray_angles = np.asarray(self.robot.ray_angles)
        self.max_range = self.robot.ray_range
        self._obs = np.zeros(self.observation_space.shape[0], dtype=np.float32)
        v = min(self.speed, P3AT_TOP_SPEED) if self.real_limits else self.speed
        omegas = [steering_to_omega(v, d, self.robot.wheelbase) for d in self.steering]
        self._ctrl = np.array([self.drive.wheel_speeds(v, w) for w in omegas])
        twists = np.array([self.drive.twist(c) for c in self._ctrl])
        self.action_speeds = twists[:, 0]
        """Forward speed (m/s) each action drives at, after wheel-speed saturation."""
        self.action_yaw_rates = twists[:, 1]
        """Yaw rate (rad/s) each action commands, after saturation."""

    # ------------------------------------------------------------------ state
    def _planar(self) -> tuple[float, float, float]:
        x, y = self._xy.tolist()
        w, qx, qy, qz = self._quat.tolist()
        return x, y, math.atan2(2.0 * (w * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))

    def _goal_polar(self, x: float, y: float, yaw: float) -> tuple[float, float]:
        dx, dy = self._goal[0] - x, self._goal[1] - y
        beta = (math.atan2(dy, dx) - yaw + math.pi) % (2 * math.pi) - math.pi
        return math.hypot(dx, dy), (math.pi if beta == -math.pi else beta)

    @property
    def pose(self) -> tuple[float, float, float]:
        """The robot's planar pose ``(x, y, yaw)`` (m, m, rad)."""
        return self._planar()

    @property
    def goal_distance(self) -> float:
        """Distance from the robot to the goal (m)."""
        return self._goal_polar(*self._planar())[0]

    @property
    def goal_bearing(self) -> float:
        """Bearing beta of the goal from the robot's heading, in (-pi, pi] (rad, left positive)."""
        return self._goal_polar(*self._planar())[1]

    @property
    def path(self) -> NDArray[np.float64]:
        """Positions ``(N, 2)`` the robot has driven through this episode, one per step."""
        return np.asarray(self._path, dtype=np.float64)

    def _read_ranges(self) -> NDArray[np.float64]:
        rays = self._rays  # rangefinders read -1 when nothing is within the cutoff
        return np.where(rays < 0, self.max_range, rays)

    def _observe(self, distance: float, beta: float) -> NDArray[np.float32]:
        ranges = self.ranges
        if self.range_noise > 0 or self.range_dropout > 0:
            ranges = ranges.copy()
            if self.range_noise > 0:
                ranges += self.np_random.normal(0.0, self.range_noise, ranges.shape)
            if self.range_dropout > 0:
                ranges[self.np_random.random(ranges.shape) < self.range_dropout] = self.max_range
            ranges = np.clip(ranges, 0.0, self.max_range)
        obs, layout = self._obs, self.observation_layout
        obs[layout.ranges] = np.minimum(ranges * (1.0 / self.range_scale), 1.0)
        obs[layout.goal_bearing] = beta / math.pi
        if layout.goal_distance is not None:
            obs[layout.goal_distance] = min(distance / self.distance_scale, 1.0)
        if layout.previous_actions:
            self._mark_previous(obs[layout.previous_action])
        if self.latency_steps:
            self._obs_queue.append(obs.copy())
            return self._obs_queue[0].copy()
        return obs.copy()

    def _mark_previous(self, previous: NDArray[np.float32]) -> None:
        """Write the previous action into its observation entries: one-hot, zeros at the start."""
        previous[:] = 0.0
        if self._prev_action >= 0:
            previous[self._prev_action] = 1.0

    # ------------------------------------------------------------------ API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[NDArray[np.float32], dict[str, Any]]:
        """Start an episode.

        Args:
            seed: Seeds ``self.np_random``; the world (when procedural), noise and trajectory all
                follow from it.
            options: ``{"world": World}`` drives one episode on the given world.

        Returns:
            The first observation and an info dict with ``world_id``.

        Raises:
            InputError: ``options`` holds another key, or a ``world`` that is not a World.
        """
        super().reset(seed=seed)
        procedural = False
        prepared: BoundModel | None = None
        if options:
            world = option_world(options)
        elif not self.worlds:
            world_seed = int(self.np_random.integers(TRAINING_SEED_LIMIT))
            world, prepared = self._procedural(world_seed)
            if seed is None:  # a client that reseeds every reset would waste the helper's work
                self._prefetch_next()  # the helper builds the next worlds while this one drives
            procedural = True
        elif self.suite_order == "sample":
            world = self.worlds[int(self.np_random.integers(len(self.worlds)))]
        else:
            world = self.worlds[self._suite_index % len(self.worlds)]
            self._suite_index += 1
        if world is not self.world or procedural:
            self._load(world, procedural, prepared)
        check_perturbation(self.perturbation, shared=self._models is SHARED_MODELS)
        self._perturbed = reapply(
            self.model, self.data, self.ids, self.perturbation, self._perturbed
        )
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.ids.home_key)
        refresh_rays(self.model, self.data, self.ids)
        self.ranges = self._read_ranges()
        self._prev_action = -1
        x, y, yaw = self._planar()
        self._distance, beta = self._goal_polar(x, y, yaw)
        self._path = [(x, y)]
        self.path_length = 0.0
        self.steps = 0
        if self.latency_steps:
            self._obs_queue: deque[NDArray[np.float32]] = deque(maxlen=self.latency_steps + 1)
            first = self._observe(self._distance, beta)
            for _ in range(self.latency_steps):
                self._obs_queue.append(first.copy())
            obs = self._obs_queue[0].copy()
        else:
            obs = self._observe(self._distance, beta)
        return obs, {"world_id": self.world.id, "distance": self._distance}

    def step(
        self, action: int | np.integer
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        """Drive one control period with the steering of ``action``.

        Args:
            action: Index into the steering angles: an int, a numpy integer or a 0-d integer
                array (a float, a string or a bool is refused, not rounded or parsed).

        Returns:
            ``(obs, reward, terminated, truncated, info)``; ``info`` has ``reward_terms``,
            ``is_success``, ``collision``, ``distance``, ``world_id`` and ``path_length``.

        Raises:
            InputError: ``action`` is not an integer of the action space.
        """
        a = action if type(action) is int else action_index(action, self.action_space)
        if not 0 <= a < len(self._ctrl):
            raise InputError(
                f"action must be in 0..{len(self._ctrl) - 1} (the action space "
                f"{self.action_space}), got {action!r}"
            )
        self._prev_action = a
        return self._drive(self._ctrl[a])

    def _drive(
        self, ctrl: NDArray[np.float64]
    ) -> tuple[NDArray[np.float32], float, bool, bool, dict[str, Any]]:
        """One control period with the wheel speeds ``ctrl``: the step after its action's check."""
        self.data.ctrl[:] = ctrl
        mujoco.mj_step(self.model, self.data, nstep=self.n_substeps)
        self.ranges = self._read_ranges()
        x, y, yaw = self._planar()
        px, py = self._path[-1]
        self.path_length += math.hypot(x - px, y - py)
        self._path.append((x, y))
        self.steps += 1
        distance, beta = self._goal_polar(x, y, yaw)
        collided = bool(self._contact[0] > 0 or self.ranges.min() < self.reward_config.d_o)
        terms = reward_terms(self.reward_config, collided, distance, self._distance)
        self._distance = distance
        success = not collided and distance < self.reward_config.d_g  # as eq. 5's goal case
        reward = sum(terms.values())
        info = {
            "reward_terms": terms,
            "is_success": success,
            "collision": collided,
            "distance": distance,
            "world_id": self.world.id,
            "path_length": self.path_length,
        }
        return self._observe(distance, beta), reward, collided or success, False, info

    def prepare_next_world(self) -> bool:
        """Generate and compile now the procedural world that the next reset will draw.

        For a process that would otherwise wait: :class:`p3at_mj.vector.BatchedNavEnv` calls
        it while one process waits for another, so that building a new world takes time that
        was idle, and a reset only binds what is ready. The next world's seed is read
        from a copy of ``np_random``; the reset draws its own as always and uses the prepared
        world only if the seeds agree (not after ``reset(seed=...)``), so trajectories are the
        same with or without it. Nothing is prepared for suites, or when noise or dropout draw
        from ``np_random`` during the episode.

        Returns:
            Whether a world was prepared (False: one is ready, or there is none to prepare).
        """
        if self._prepared is not None or self.worlds or self.range_noise or self.range_dropout:
            return False
        (world_seed,) = self._peek_seeds(1)
        world = self._draw_world(world_seed)
        self._prepared = (world_seed, world, self._bind(build_model(world)))
        return True

    def render(self) -> NDArray[np.uint8] | None:
        """Render the current state as an RGB array (``render_mode="rgb_array"``)."""
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            h, w = self.render_size
            self.model.vis.global_.offwidth = max(self.model.vis.global_.offwidth, w)
            self.model.vis.global_.offheight = max(self.model.vis.global_.offheight, h)
            self._renderer = mujoco.Renderer(self.model, height=h, width=w)
        self._renderer.update_scene(self.data, camera=self.render_camera)
        frame: NDArray[np.uint8] = self._renderer.render()
        return frame

    def close(self) -> None:
        """Release the renderer and the prefetch helper; the world's data stays for other envs."""
        if self._prefetcher is not None:
            self._prefetcher.close()
            self._prefetcher = None
        if self._held is not None:
            self._models.give_back(*self._held)
            self._held = None
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def make_vector_env(
    num_envs: int, vectorization_mode: str = "batched", workers: int = 2, **kwargs: Any
) -> gym.vector.VectorEnv:
    """Several ``P3AT-Nav-v1`` envs stepping together.

    Episodes restart in the same step they end (``AutoresetMode.SAME_STEP``): the observation
    returned is the new episode's first, and the last one of the old episode is in
    ``info["final_obs"]``, which is what off-policy learners store.

    Args:
        num_envs: Number of envs.
        vectorization_mode: ``batched`` (:class:`p3at_mj.vector.BatchedNavEnv`: the envs split
            over ``workers`` processes, the fastest), ``async`` (Gymnasium's, one process per env)
            or ``sync`` (one process).
        workers: Worker processes of the ``batched`` mode.
        **kwargs: Arguments of :class:`NavEnv` (and ``max_episode_steps``); ``prefetch_worlds``
            is best left at 0 (a helper process per env would crowd the cores the envs use).

    Returns:
        The vector env.
    """
    if num_envs < 1:
        raise InputError(f"num_envs must be at least 1, got {num_envs}")
    if vectorization_mode == "batched":
        from p3at_mj.vector import BatchedNavEnv

        return BatchedNavEnv(num_envs, workers=workers, **kwargs)
    if vectorization_mode not in ("sync", "async"):
        raise InputError(
            f"vectorization_mode must be batched, async or sync, got {vectorization_mode!r}"
        )
    return gym.make_vec(
        "P3AT-Nav-v1",
        num_envs=num_envs,
        vectorization_mode=vectorization_mode,
        vector_kwargs={"autoreset_mode": gym.vector.AutoresetMode.SAME_STEP},
        **kwargs,
    )
