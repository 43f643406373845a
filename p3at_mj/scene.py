"""Build the simulation model of a world: the world's MJCF with the robot attached.

The robot's MJCF (``assets/p3at.xml``) is the parent spec, so its options (timestep, integrator),
default classes, sensors and ``home`` keyframe hold; the world (floor, walls, obstacles) is attached
to its worldbody as a frame. The robot's start pose goes into the ``home`` keyframe.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import mujoco
import numpy as np

from p3at_mj import ROBOT_XML
from p3at_mj.robot import BASE_LINK, CHASSIS_GEOM, ROOT_JOINT
from p3at_mj.worlds.mjcf import world_spec
from p3at_mj.worlds.spec import World

TOPDOWN_CAMERA = "topdown"
CHASE_CAMERA = "chase"
CONTACT_SENSOR = "chassis_contact"
"""Sensor counting the chassis' contacts (with obstacles, walls, or the floor if it tipped over)."""
WORLD_PREFIX = "world/"
"""Prefix of the world's element names (floor, walls, obstacles) in the combined model."""


def yaw_quat(yaw: float) -> np.ndarray:
    """The unit quaternion ``(w, x, y, z)`` of a rotation by ``yaw`` about z."""
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


@functools.lru_cache(maxsize=4)
def _robot_text(path: Path) -> str:
    """The robot's MJCF, read once per process (it references no mesh or include files)."""
    return path.read_text()


def build_spec(world: World, robot_xml: Path = ROBOT_XML) -> mujoco.MjSpec:
    """The spec of a world with the robot in it, before compilation.

    Args:
        world: The obstacle world.
        robot_xml: The robot's MJCF.

    Returns:
        The combined spec, with a top-down camera over the arena and a chase camera behind the
        robot.
    """
    spec = mujoco.MjSpec.from_string(_robot_text(Path(robot_xml).resolve()))
    child = world_spec(world)
    spec.attach(child, frame=spec.worldbody.add_frame(), prefix=WORLD_PREFIX)
    xmin, ymin, xmax, ymax = world.arena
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
