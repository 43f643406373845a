"""The world as a Foxglove scene: every obstacle in the shape the simulation collides with."""

from __future__ import annotations

import math

import numpy as np
import pytest
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from recordings import CONCAVE, make_world

from p3at_mj.recording import build_scene, prism_triangles
from p3at_mj.recording.recorder import default_robot
from p3at_mj.robot import RobotParams
from p3at_mj.scene import build_model
from p3at_mj.worlds.world import Obstacle


def test_scene_holds_every_obstacle():
    world = make_world()
    scene = build_scene(world, 0, robot=default_robot())
    ents = {e.id: e for e in scene.entities}
    assert scene.deletions[0].type == 1  # ALL: nothing of a previous world survives
    for i, ob in enumerate(world.obstacles):
        entity = ents[f"obstacle/{i}"]
        meta = {kv.key: kv.value for kv in entity.metadata}
        assert meta == {"kind": ob.kind, "role": ob.role}
        if ob.kind == "box":
            cube = entity.cubes[0]
            assert (cube.size.x, cube.size.y, cube.size.z) == pytest.approx(
                (2 * ob.size[0], 2 * ob.size[1], ob.height)
            )
            assert (cube.pose.position.x, cube.pose.position.y) == pytest.approx((ob.x, ob.y))
            assert 2 * math.atan2(cube.pose.orientation.z, cube.pose.orientation.w) == (
                pytest.approx(ob.yaw)
            )
        elif ob.kind == "cylinder":
            cyl = entity.cylinders[0]
            assert (cyl.size.x, cyl.size.z) == pytest.approx((2 * ob.size[0], ob.height))
            assert cyl.bottom_scale == cyl.top_scale == 1.0
        else:
            tri = entity.triangles[0]
            pts = np.array([[p.x, p.y, p.z] for p in tri.points])
            np.testing.assert_array_equal(pts, prism_triangles(ob))
            # world-frame vertices of the mesh coincide with the footprint
            yaw = 2 * math.atan2(tri.pose.orientation.z, tri.pose.orientation.w)
            c, s = math.cos(yaw), math.sin(yaw)
            x0, y0 = tri.pose.position.x, tri.pose.position.y
            world_xy = {
                (round(x0 + c * x - s * y, 9), round(y0 + s * x + c * y, 9)) for x, y, _ in pts
            }
            assert world_xy == {(round(x, 9), round(y, 9)) for x, y in ob.footprint()}
    for entity in scene.entities:
        for prim in [*entity.cubes, *entity.cylinders, *entity.lines, *entity.triangles]:
            assert prim.color.a > 0
            q = prim.pose.orientation
            assert math.isclose(q.x**2 + q.y**2 + q.z**2 + q.w**2, 1.0, rel_tol=1e-9)
    assert {"floor", "start", "goal", "reference_path", "robot"} <= set(ents)
    assert sum(1 for e in ents if e.startswith("arena_wall/")) == 4
    ref = ents["reference_path"].lines[0]
    assert [(p.x, p.y) for p in ref.points] == world.reference_path
    assert ents["robot"].frame_id == "base_link" and ents["robot"].frame_locked


def test_concave_prism_area():
    tris = prism_triangles(Obstacle("polygon", 5.0, 2.0, 0.2, 0.6, (), CONCAVE)).reshape(-1, 3, 3)
    top = tris[np.all(tris[:, :, 2] == 0.6, axis=1)]
    a, b, c = top[:, 0, :2], top[:, 1, :2], top[:, 2, :2]
    cross = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    assert np.all(cross > 0)  # counter-clockwise from above
    xy = np.array(CONCAVE)
    shoelace = 0.5 * abs(
        np.sum(xy[:, 0] * np.roll(xy[:, 1], -1) - np.roll(xy[:, 0], -1) * xy[:, 1])
    )
    assert 0.5 * cross.sum() == pytest.approx(shoelace)  # the notch is not filled in


def test_scene_walls_are_the_simulated_walls() -> None:
    world = make_world()
    model = build_model(world)
    scene = build_scene(world, 0, robot=RobotParams.from_model(model))
    drawn = sorted(
        sorted((c.size.x, c.size.y))
        for e in scene.entities
        if e.id.startswith("arena_wall/")
        for c in e.cubes
    )
    simulated = sorted(
        sorted(2 * model.geom_size[g, :2])
        for g in range(model.ngeom)
        if (model.geom(g).name or "").endswith(tuple(f"arena_wall_{k}" for k in range(4)))
    )
    # the same thickness; the side walls are drawn without the corners the end walls cover
    np.testing.assert_allclose([d[0] for d in drawn], [s[0] for s in simulated], atol=1e-6)
    assert drawn[0][0] == pytest.approx(world.config.wall_thickness)


def test_scene_grid_lies_on_the_floor_in_world() -> None:
    world = make_world()
    scene = build_scene(world, 0, robot=default_robot())
    ents = {e.id: e for e in scene.entities}
    grid = ents["grid"]
    assert grid.frame_id == "world" and not grid.frame_locked
    (line,) = grid.lines
    assert line.type == LinePrimitive.LINE_LIST and line.scale_invariant and line.thickness == 1.0
    floor_top = ents["floor"].cubes[0].pose.position.z + 0.5 * ents["floor"].cubes[0].size.z
    assert floor_top < line.pose.position.z < ents["reference_path"].lines[0].points[0].z
    xmin, ymin, xmax, ymax = world.arena
    ends = np.array([[p.x, p.y] for p in line.points]).reshape(-1, 2, 2)
    along_y = ends[ends[:, 0, 0] == ends[:, 1, 0]]
    along_x = ends[ends[:, 0, 1] == ends[:, 1, 1]]
    assert len(along_y) + len(along_x) == len(ends)
    xs = np.arange(math.ceil(xmin), math.floor(xmax) + 1)
    ys = np.arange(math.ceil(ymin), math.floor(ymax) + 1)
    np.testing.assert_array_equal(along_y[:, 0, 0], xs)
    np.testing.assert_array_equal(along_x[:, 0, 1], ys)
    assert np.all(along_y[:, :, 1] == [ymin, ymax]) and np.all(along_x[:, :, 0] == [xmin, xmax])
