"""The scene of a world as a Foxglove ``SceneUpdate`` message (``/world``).

Obstacles are drawn in their true shapes: boxes as cubes, cylinders as cylinders, polygons as
the same convex prisms the simulation collides with (:func:`p3at_mj.worlds.mjcf.obstacle_meshes`).
The robot's box has the chassis footprint of the :class:`~p3at_mj.robot.RobotParams` it is drawn
for. The floor carries a 1 m grid in ``world``: drawn by the log rather than by a 3D panel grid
layer, which would be in the panel's settings before any transform is (a "Missing transform"
entry in the panel's log list on every opening of the log).
"""

from __future__ import annotations

import math

import numpy as np
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneEntityDeletion_pb2 import SceneEntityDeletion
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from numpy.typing import NDArray

from p3at_mj.recording.encoding import set_color, set_pose, set_time
from p3at_mj.recording.schemas import BASE_FRAME, WORLD_FRAME
from p3at_mj.robot import RobotParams
from p3at_mj.worlds.mjcf import obstacle_meshes
from p3at_mj.worlds.world import Obstacle, World

# Colours (r, g, b, a).
_FLOOR = (0.85, 0.85, 0.82, 1.0)
_GRID = (0.14, 0.56, 1.0, 0.25)
_ARENA_WALL = (0.35, 0.35, 0.38, 1.0)
_OBSTACLE = (0.80, 0.45, 0.20, 1.0)
_WALL_PIECE = (0.50, 0.50, 0.55, 1.0)
_START = (0.10, 0.75, 0.20, 1.0)
_GOAL = (0.90, 0.10, 0.10, 0.8)
_REFERENCE = (0.15, 0.35, 0.95, 1.0)
_ROBOT = (0.95, 0.80, 0.10, 0.6)
_TEXT = (0.05, 0.05, 0.05, 1.0)
_GRID_Z = 0.002  # above the floor's top (z = 0), below the reference and driven paths


def prism_triangles(obstacle: Obstacle) -> NDArray[np.float64]:
    """The triangles of a polygonal obstacle in its own frame, as the simulation builds it.

    Args:
        obstacle: A ``polygon`` obstacle.

    Returns:
        ``(3 * T, 3)`` vertices, three per outward-facing triangle, of its convex prisms.
    """
    return np.concatenate(
        [verts[faces].reshape(-1, 3) for verts, faces in obstacle_meshes(obstacle)]
    )


def _entity(update: SceneUpdate, eid: str, t_ns: int, frame: str = WORLD_FRAME) -> SceneEntity:
    entity: SceneEntity = update.entities.add(id=eid, frame_id=frame)
    set_time(entity.timestamp, t_ns)
    return entity


def _add_kv(entity: SceneEntity, **items: object) -> None:
    for key, value in items.items():
        entity.metadata.add(key=key, value=str(value))


def _add_obstacle(entity: SceneEntity, ob: Obstacle) -> None:
    color = _WALL_PIECE if ob.role == "wall" else _OBSTACLE
    if ob.kind == "box":
        hx, hy = ob.size
        cube = entity.cubes.add()
        set_pose(cube.pose, ob.x, ob.y, 0.5 * ob.height, ob.yaw)
        cube.size.x, cube.size.y, cube.size.z = 2 * hx, 2 * hy, ob.height
        set_color(cube.color, color)
    elif ob.kind == "cylinder":
        (r,) = ob.size
        cyl = entity.cylinders.add(bottom_scale=1.0, top_scale=1.0)
        set_pose(cyl.pose, ob.x, ob.y, 0.5 * ob.height, ob.yaw)
        cyl.size.x, cyl.size.y, cyl.size.z = 2 * r, 2 * r, ob.height
        set_color(cyl.color, color)
    else:
        tri = entity.triangles.add()
        set_pose(tri.pose, ob.x, ob.y, 0.0, ob.yaw)
        for px, py, pz in prism_triangles(ob).tolist():
            p = tri.points.add()
            p.x, p.y, p.z = px, py, pz
        set_color(tri.color, color)


def build_scene(
    world: World,
    t_ns: int,
    *,
    robot: RobotParams,
) -> SceneUpdate:
    """The ``/world`` scene of a world: floor, grid, walls, obstacles, start, goal, reference path.

    The update first deletes every entity previously sent on the topic, so that switching worlds
    leaves nothing of the old one. Entity ids: ``floor``, ``grid`` (lines at every whole metre of
    ``world`` across the free floor), ``arena_wall/<i>``, ``obstacle/<i>``
    (``i`` = index in ``world.obstacles``, metadata ``kind`` and ``role``), ``start``, ``goal``,
    ``reference_path``, ``robot`` (a box in ``base_link``, frame-locked).

    Args:
        world: The world to draw.
        t_ns: Timestamp of the entities (ns).
        robot: The robot whose chassis box is drawn.

    Returns:
        The scene update.
    """
    update = SceneUpdate()
    deletion = update.deletions.add(type=SceneEntityDeletion.ALL)
    set_time(deletion.timestamp, t_ns)
    xmin, ymin, xmax, ymax = world.arena
    wall_h = world.config.obstacle_height
    w = world.config.wall_thickness  # as the simulation builds the arena walls
    cx, cy = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax)
    sx, sy = xmax - xmin, ymax - ymin

    floor = _entity(update, "floor", t_ns)
    _add_kv(floor, world=world.id)
    cube = floor.cubes.add()
    set_pose(cube.pose, cx, cy, -0.005, 0.0)
    cube.size.x, cube.size.y, cube.size.z = sx + 2 * w, sy + 2 * w, 0.01
    set_color(cube.color, _FLOOR)
    _add_grid(_entity(update, "grid", t_ns), world.arena)

    walls = (
        (cx, ymin - 0.5 * w, sx + 2 * w, w),
        (cx, ymax + 0.5 * w, sx + 2 * w, w),
        (xmin - 0.5 * w, cy, w, sy),
        (xmax + 0.5 * w, cy, w, sy),
    )
    for i, (x, y, lx, ly) in enumerate(walls):
        entity = _entity(update, f"arena_wall/{i}", t_ns)
        cube = entity.cubes.add()
        set_pose(cube.pose, x, y, 0.5 * wall_h, 0.0)
        cube.size.x, cube.size.y, cube.size.z = lx, ly, wall_h
        set_color(cube.color, _ARENA_WALL)

    for i, ob in enumerate(world.obstacles):
        entity = _entity(update, f"obstacle/{i}", t_ns)
        _add_kv(entity, kind=ob.kind, role=ob.role)
        _add_obstacle(entity, ob)

    sx0, sy0, syaw = world.start
    start = _entity(update, "start", t_ns)
    arrow = start.arrows.add(shaft_length=0.4, shaft_diameter=0.06, head_length=0.15)
    arrow.head_diameter = 0.15
    set_pose(arrow.pose, sx0, sy0, 0.02, syaw)
    set_color(arrow.color, _START)
    text = start.texts.add(billboard=True, font_size=0.25, text="start")
    set_pose(text.pose, sx0, sy0, 0.5, 0.0)
    set_color(text.color, _TEXT)

    gx, gy = world.goal
    goal = _entity(update, "goal", t_ns)
    cyl = goal.cylinders.add(bottom_scale=1.0, top_scale=1.0)
    set_pose(cyl.pose, gx, gy, 0.01, 0.0)
    cyl.size.x, cyl.size.y, cyl.size.z = 0.5, 0.5, 0.02
    set_color(cyl.color, _GOAL)
    text = goal.texts.add(billboard=True, font_size=0.25, text="goal")
    set_pose(text.pose, gx, gy, 0.5, 0.0)
    set_color(text.color, _TEXT)

    if world.reference_path:
        ref = _entity(update, "reference_path", t_ns)
        _add_kv(ref, length=f"{world.reference_length:.3f}")
        line = ref.lines.add(type=LinePrimitive.LINE_STRIP, thickness=0.03)
        set_pose(line.pose, 0.0, 0.0, 0.0, 0.0)
        for px, py in world.reference_path:
            p = line.points.add()
            p.x, p.y, p.z = float(px), float(py), 0.015
        set_color(line.color, _REFERENCE)

    _add_robot(update, robot, t_ns)
    return update


def _add_grid(entity: SceneEntity, arena: tuple[float, float, float, float]) -> None:
    """Lines at every whole metre across the free floor, 1 px wide, just above the floor."""
    xmin, ymin, xmax, ymax = arena
    line = entity.lines.add(type=LinePrimitive.LINE_LIST, thickness=1.0, scale_invariant=True)
    set_pose(line.pose, 0.0, 0.0, _GRID_Z, 0.0)
    xs = [float(x) for x in range(math.ceil(xmin), math.floor(xmax) + 1)]
    ys = [float(y) for y in range(math.ceil(ymin), math.floor(ymax) + 1)]
    segments = [((x, ymin), (x, ymax)) for x in xs] + [((xmin, y), (xmax, y)) for y in ys]
    for ends in segments:
        for px, py in ends:
            p = line.points.add()
            p.x, p.y = px, py
    set_color(line.color, _GRID)


def _add_robot(update: SceneUpdate, robot: RobotParams, t_ns: int) -> None:
    """The chassis as a box in ``base_link`` (at axle height): its footprint, axle to top."""
    entity = _entity(update, "robot", t_ns, frame=BASE_FRAME)
    entity.frame_locked = True
    cube = entity.cubes.add()
    height = robot.body_height - robot.wheel_radius
    set_pose(cube.pose, 0.0, 0.0, 0.5 * height, 0.0)
    cube.size.x, cube.size.y, cube.size.z = robot.body_length, robot.body_width, height
    set_color(cube.color, _ROBOT)
