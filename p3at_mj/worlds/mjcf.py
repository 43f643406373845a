"""A world as MJCF: the floor, the closed arena walls and the obstacles, as a ``mujoco.MjSpec``.

Names and classes (the env relies on them):

- ``floor``: the ground plane (geom group 0).
- ``arena_wall_0`` ... ``arena_wall_3``: the arena walls (-y, +x, +y, -x sides), default class
  ``arena_wall``.
- ``obstacle_<i>``: the geom of ``world.obstacles[i]``, default class ``obstacle`` (corridor walls
  too); a concave polygon is split into convex pieces named ``obstacle_<i>_<k>``.
- Every arena wall and obstacle geom is in geom group :data:`OBSTACLE_GROUP`; all are static
  (children of the world body, no joints).

MuJoCo collides a mesh as its convex hull, so a concave prism is built from convex prisms whose
union is exactly the obstacle; ray casts (``mj_ray``, rangefinders) intersect a mesh's faces, which
for a convex piece are its hull, so rays see the true outline too.
"""

from __future__ import annotations

import re
from pathlib import Path

import mujoco
import numpy as np
from numpy.typing import NDArray

from p3at_mj.worlds.geometry import convex_pieces, local_outline, prism, prism_lists, yaw_quat
from p3at_mj.worlds.world import Obstacle, World

OBSTACLE_GROUP = 1
"""Geom group of every arena wall and obstacle geom."""

FLOOR_NAME = "floor"
OBSTACLE_CLASS = "obstacle"
ARENA_WALL_CLASS = "arena_wall"

_PIECE = re.compile(r"^obstacle_(\d+)(?:_(\d+))?$")


def obstacle_index(geom_name: str) -> int | None:
    """The index into ``world.obstacles`` of a geom named ``obstacle_<i>[_<k>]``, else None."""
    match = _PIECE.match(geom_name or "")
    return int(match.group(1)) if match else None


def obstacle_meshes(
    obstacle: Obstacle,
) -> list[tuple[NDArray[np.float64], NDArray[np.int32]]]:
    """The convex prism meshes ``(vertices, faces)`` of a polygonal obstacle, in its own frame."""
    return [prism(piece, obstacle.height) for piece in convex_pieces(local_outline(obstacle))]


def world_spec(world: World, mesh_dir: str | Path | None = None) -> mujoco.MjSpec:
    """Build the MJCF of a world.

    Args:
        world: The world.
        mesh_dir: When given, polygon meshes reference STL files ``<geom name>.stl`` in this folder
            (as written by :func:`write_world_xml`); when None, mesh vertices and faces are kept
            in memory, so no file is touched.

    Returns:
        The spec: compile it, or attach a robot to it.
    """
    spec = mujoco.MjSpec()
    spec.modelname = world.id
    spec.compiler.degree = False
    if mesh_dir is not None:
        spec.meshdir = str(mesh_dir)
    main = spec.default
    main.geom.condim = 3
    obstacle_default = spec.add_default(OBSTACLE_CLASS, main)
    obstacle_default.geom.group = OBSTACLE_GROUP
    obstacle_default.geom.rgba = [0.55, 0.45, 0.35, 1.0]
    obstacle_default.geom.friction = [0.8, 0.005, 0.0001]
    wall_default = spec.add_default(ARENA_WALL_CLASS, main)
    wall_default.geom.group = OBSTACLE_GROUP
    wall_default.geom.type = mujoco.mjtGeom.mjGEOM_BOX
    wall_default.geom.rgba = [0.6, 0.6, 0.65, 1.0]

    # 128 pixels a metre (texuniform, one repeat a metre): every compiled world carries the image,
    # and a larger one made up most of the bytes a prefetched world is sent as
    spec.add_texture(
        name="grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.2, 0.3, 0.4],
        rgb2=[0.1, 0.2, 0.3],
        width=128,
        height=128,
        mark=mujoco.mjtMark.mjMARK_EDGE,
        markrgb=[0.2, 0.3, 0.4],
    )
    mat = spec.add_material(name="grid", texrepeat=[1.0, 1.0], texuniform=True, reflectance=0.1)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "grid"

    body = spec.worldbody
    xmin, ymin, xmax, ymax = world.arena
    cx, cy = (xmin + xmax) / 2, (ymin + ymax) / 2
    hx, hy = (xmax - xmin) / 2, (ymax - ymin) / 2
    th = world.config.wall_thickness
    height = world.config.obstacle_height
    body.add_light(
        name="sun",
        pos=[cx, cy, 10.0],
        dir=[0.0, 0.0, -1.0],
        type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL,
    )
    body.add_geom(
        name=FLOOR_NAME,
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        pos=[cx, cy, 0.0],
        size=[hx + th, hy + th, 0.05],
        material="grid",
        friction=[1.0, 0.005, 0.0001],
    )
    walls = [
        ([cx, ymin - th / 2], [hx + th, th / 2]),
        ([xmax + th / 2, cy], [th / 2, hy + th]),
        ([cx, ymax + th / 2], [hx + th, th / 2]),
        ([xmin - th / 2, cy], [th / 2, hy + th]),
    ]
    for k, ((px, py), (sx, sy)) in enumerate(walls):
        body.add_geom(
            name=f"arena_wall_{k}",
            default=wall_default,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[px, py, height / 2],
            size=[sx, sy, height / 2],
        )
    for i, obstacle in enumerate(world.obstacles):
        add_obstacle(spec, body, obstacle_default, i, obstacle, mesh_dir)
    return spec


def add_obstacle(
    spec: mujoco.MjSpec,
    body: mujoco.MjsBody,
    default: mujoco.MjsDefault,
    i: int,
    obstacle: Obstacle,
    mesh_dir: str | Path | None = None,
    prefix: str = "",
) -> None:
    """Add the geoms (and meshes) of ``world.obstacles[i]`` to ``body``.

    Args:
        spec: The spec that holds the meshes.
        body: The body the geoms go in (the world body).
        default: The ``obstacle`` default class.
        i: The obstacle's index, which names its geoms.
        obstacle: The obstacle.
        mesh_dir: As for :func:`world_spec`.
        prefix: Put before every name (an attached world's prefix, say).
    """
    quat = yaw_quat(obstacle.yaw)
    h = obstacle.height
    rgba = [0.45, 0.45, 0.5, 1.0] if obstacle.role == "wall" else None
    extra = {"rgba": rgba} if rgba is not None else {}
    if obstacle.kind == "box":
        body.add_geom(
            name=f"{prefix}obstacle_{i}",
            default=default,
            type=mujoco.mjtGeom.mjGEOM_BOX,
            pos=[obstacle.x, obstacle.y, h / 2],
            quat=quat,
            size=[obstacle.size[0], obstacle.size[1], h / 2],
            **extra,
        )
        return
    if obstacle.kind == "cylinder":
        body.add_geom(
            name=f"{prefix}obstacle_{i}",
            default=default,
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            pos=[obstacle.x, obstacle.y, h / 2],
            size=[obstacle.size[0], h / 2, 0.0],
            **extra,
        )
        return
    pieces = convex_pieces(local_outline(obstacle))
    for k, piece in enumerate(pieces):
        name = prefix + (f"obstacle_{i}" if len(pieces) == 1 else f"obstacle_{i}_{k}")
        mesh = spec.add_mesh(name=name)
        if mesh_dir is None:
            mesh.uservert, mesh.userface = prism_lists(piece, obstacle.height)
        else:
            mesh.file = f"{name}.stl"
        body.add_geom(
            name=name,
            default=default,
            type=mujoco.mjtGeom.mjGEOM_MESH,
            meshname=name,
            pos=[obstacle.x, obstacle.y, 0.0],
            quat=quat,
            **extra,
        )


def write_world_xml(world: World, directory: str | Path) -> Path:
    """Write ``world.xml`` and its meshes (``meshes/*.stl``) into a folder.

    The XML compiles on its own (``mujoco.MjModel.from_xml_path``).

    Args:
        world: The world.
        directory: The world's folder (created if needed).

    Returns:
        The path of ``world.xml``.
    """
    import trimesh

    out = Path(directory)
    mesh_dir = out / "meshes"
    out.mkdir(parents=True, exist_ok=True)
    for stale in mesh_dir.glob("*.stl") if mesh_dir.is_dir() else []:
        stale.unlink()
    for i, obstacle in enumerate(world.obstacles):
        if obstacle.kind != "polygon":
            continue
        meshes = obstacle_meshes(obstacle)
        mesh_dir.mkdir(exist_ok=True)
        for k, (verts, faces) in enumerate(meshes):
            name = f"obstacle_{i}" if len(meshes) == 1 else f"obstacle_{i}_{k}"
            trimesh.Trimesh(verts, faces, process=False).export(mesh_dir / f"{name}.stl")
    spec = world_spec(world, mesh_dir=mesh_dir.resolve())
    xml = spec.to_xml()
    xml = xml.replace(f'meshdir="{mesh_dir.resolve()}/"', 'meshdir="meshes/"')
    xml = xml.replace(f'meshdir="{mesh_dir.resolve()}"', 'meshdir="meshes"')
    path = out / "world.xml"
    path.write_text(xml)
    return path
