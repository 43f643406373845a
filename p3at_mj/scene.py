"""Build the simulation model of a world: the world's MJCF with the robot attached.

The robot's MJCF (``assets/p3at.xml``) is the parent spec, so its options (timestep, integrator),
default classes, sensors and ``home`` keyframe hold; the world (floor, walls, obstacles) is attached
to its worldbody as a frame. The robot's start pose goes into the ``home`` keyframe.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import math
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import mujoco

from p3at_mj import ROBOT_XML
from p3at_mj.errors import InputError
from p3at_mj.robot import BASE_LINK, CHASSIS_GEOM, ROOT_JOINT
from p3at_mj.worlds.geometry import yaw_quat
from p3at_mj.worlds.io import world_json
from p3at_mj.worlds.mjcf import FLOOR_NAME, OBSTACLE_CLASS, add_obstacle, world_spec
from p3at_mj.worlds.world import World, WorldConfig

TOPDOWN_CAMERA = "topdown"
CHASE_CAMERA = "chase"
CONTACT_SENSOR = "chassis_contact"
"""Sensor counting the chassis' contacts (with obstacles, walls, or the floor if it tipped over)."""
WHEEL_CONTACT_BIT = 2
"""The ``contype`` of the wheels: only a geom whose ``conaffinity`` has this bit (the floor) meets
them, so the collision stage tests each wheel against the floor and nothing else."""
WORLD_PREFIX = "world/"
"""Prefix of the world's element names (floor, walls, obstacles) in the combined model."""


@functools.lru_cache(maxsize=4)
def _robot_text(path: Path) -> str:
    """The robot's MJCF, read once per process (it references no mesh or include files)."""
    return path.read_text()


def build_spec(world: World, robot_xml: Path = ROBOT_XML) -> mujoco.MjSpec:
    """The spec of a world with the robot in it, before compilation.

    What depends only on the robot and the arena (floor, walls, cameras, sensors) is built once
    per arena and copied; the world's obstacles are then added to the copy, in the order and
    under the names that attaching the whole world would give them.

    Args:
        world: The obstacle world.
        robot_xml: The robot's MJCF.

    Returns:
        The combined spec, with a top-down camera over the arena and a chase camera behind the
        robot.
    """
    cfg = world.config
    arena = (tuple(world.arena), cfg.wall_thickness, cfg.obstacle_height)
    spec = _arena_spec(Path(robot_xml).resolve(), *arena).copy()
    default = spec.find_default(WORLD_PREFIX + OBSTACLE_CLASS)
    for i, obstacle in enumerate(world.obstacles):
        add_obstacle(spec, spec.worldbody, default, i, obstacle, prefix=WORLD_PREFIX)
    return spec


@functools.lru_cache(maxsize=8)
def _arena_spec(
    robot_xml: Path,
    arena: tuple[float, float, float, float],
    wall_thickness: float,
    obstacle_height: float,
) -> mujoco.MjSpec:
    """The robot in an arena without obstacles: what :func:`build_spec` copies."""
    config = dataclasses.replace(
        WorldConfig(), wall_thickness=wall_thickness, obstacle_height=obstacle_height
    )
    empty = World(
        id="arena", seed=0, config=config, arena=arena, obstacles=[], start=(0, 0, 0), goal=(0, 0)
    )
    spec = mujoco.MjSpec.from_string(_robot_text(robot_xml))
    # A world's few small meshes compile faster in this thread than in a pool that MuJoCo
    # starts and joins at every compilation; the compiled model is the same to the byte.
    spec.compiler.usethread = False
    spec.attach(world_spec(empty), frame=spec.worldbody.add_frame(), prefix=WORLD_PREFIX)
    # The wheels (contype 2, assets/p3at.xml) collide with the floor alone.
    spec.geom(WORLD_PREFIX + FLOOR_NAME).conaffinity |= WHEEL_CONTACT_BIT
    xmin, ymin, xmax, ymax = arena
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    span = max(xmax - xmin, ymax - ymin)
    fovy = 45.0
    height = 0.55 * span / math.tan(math.radians(fovy / 2))
    spec.worldbody.add_camera(name=TOPDOWN_CAMERA, pos=[cx, cy, height], fovy=fovy)
    spec.add_sensor(
        name=CONTACT_SENSOR,
        type=mujoco.mjtSensor.mjSENS_CONTACT,
        objtype=mujoco.mjtObj.mjOBJ_GEOM,
        objname=CHASSIS_GEOM,
        intprm=[1, 0, 1],  # data="found", unsorted, one slot: the number of matching contacts
    )
    base = spec.body(BASE_LINK)
    base.add_camera(
        name=CHASE_CAMERA,
        mode=mujoco.mjtCamLight.mjCAMLIGHT_TRACKCOM,
        pos=[-2.5, 0.0, 1.6],
        xyaxes=[0, -1, 0, 0.5, 0, 0.85],
    )
    return spec


def build_model(world: World, robot_xml: Path = ROBOT_XML) -> mujoco.MjModel:
    """Compile a world with the robot standing at its start pose.

    Args:
        world: The obstacle world.
        robot_xml: The robot's MJCF.

    Returns:
        The compiled model; its ``home`` keyframe places the robot at ``world.start``.
    """
    model = build_spec(world, robot_xml).compile()
    set_start_pose(model, world.start)
    return model


def set_start_pose(model: mujoco.MjModel, start: tuple[float, float, float]) -> None:
    """Write a start pose ``(x, y, yaw)`` into the model's ``home`` keyframe (height kept)."""
    key = model.key("home")
    adr = model.jnt_qposadr[model.joint(ROOT_JOINT).id]
    x, y, yaw = start
    key.qpos[adr : adr + 2] = (x, y)
    key.qpos[adr + 3 : adr + 7] = yaw_quat(yaw)


class ModelCache:
    """Compiled worlds, and spare simulation states for them, shared by the envs of a process.

    Envs that drive the same world share its ``MjModel``, and an env that moves on to another
    world leaves its ``MjData`` (with whatever the env derived from it) here for the next env to
    drive that world. A process with many envs over a suite then holds one model per world and
    about one data per env, instead of one of each per env and world, which keeps the working set
    in the CPU's caches (``benchmarks/env_speed.py`` measures the difference).

    Worlds are keyed by their content, so two worlds that share an id but not their obstacles
    never share a model. A shared model is read-only by convention: an env that changes its model
    (to randomise its physics, say) needs a cache of its own.

    Args:
        capacity: Most models kept; the least recently used one goes first.
        spares: Keep the states envs give back. False keeps the models alone, for one env over
            many worlds: a world met again then costs a new data instead of a compilation
            (``docs/performance.md`` has the sizes and costs).
    """

    def __init__(self, capacity: int = 64, spares: bool = True) -> None:
        if capacity < 1:
            raise ValueError(f"capacity must be >= 1, got {capacity}")
        self.capacity = capacity
        self.keep_spares = spares
        self._models: OrderedDict[str, mujoco.MjModel] = OrderedDict()
        self._spares: dict[str, list[Any]] = {}
        self._keys: OrderedDict[int, tuple[World, str]] = OrderedDict()

    def __len__(self) -> int:
        return len(self._models)

    def key(self, world: World, variant: str = "") -> str:
        """A digest of ``world``'s content (and of ``variant``), memoised per world object."""
        memo = self._keys.get(id(world))
        if memo is None or memo[0] is not world:
            digest = hashlib.blake2b(world_json(world).encode(), digest_size=16).hexdigest()
            memo = (world, digest)
            self._keys[id(world)] = memo  # holding the world keeps its id from being reused
            while len(self._keys) > 4 * self.capacity:
                self._keys.popitem(last=False)
        return f"{memo[1]}:{variant}"

    def take(self, key: str, world: World, bind: Callable[[mujoco.MjModel], Any]) -> Any:
        """A spare state of ``key``'s model, or ``bind(model)`` of a new one.

        Args:
            key: From :meth:`key`.
            world: The world, compiled with :func:`build_model` on first use.
            bind: Makes a new state (an ``MjData`` and what goes with it) for the model.
        """
        model = self._models.get(key)
        if model is None:
            model = build_model(world)
            self.put(key, model)
        else:
            self._models.move_to_end(key)
        spares = self._spares.get(key)
        return spares.pop() if spares else bind(model)

    def put(self, key: str, model: mujoco.MjModel) -> None:
        """Keep ``model``, compiled elsewhere (in a helper process, say), as ``key``'s model.

        Args:
            key: From :meth:`key`, of the world the model was compiled from with
                :func:`build_model`.
            model: The compiled model.
        """
        if key in self._models:
            self._models.move_to_end(key)
            return
        self._models[key] = model
        while len(self._models) > self.capacity:
            old, _ = self._models.popitem(last=False)
            self._spares.pop(old, None)

    def give_back(self, key: str, state: Any) -> None:
        """Leave a state taken with :meth:`take` for the next env to drive ``key``'s world."""
        if self.keep_spares and key in self._models:
            self._spares.setdefault(key, []).append(state)


SHARED_MODELS = ModelCache()
"""The process's cache, used by every ``NavEnv`` unless it is given its own."""


def named_cache(choice: ModelCache | str) -> ModelCache:
    """The cache an env's ``model_cache`` argument names (``"shared"``, ``"private"``, a cache)."""
    if isinstance(choice, ModelCache):
        return choice
    if choice == "shared":
        return SHARED_MODELS
    if choice == "private":
        return ModelCache()
    raise InputError(f"model_cache must be 'shared', 'private' or a ModelCache, got {choice!r}")
