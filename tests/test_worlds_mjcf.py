"""The MJCF of a world: compiles, is fast, and matches the World's shapes for rays and contacts."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from p3at_mj.scene import WHEEL_CONTACT_BIT, WORLD_PREFIX, build_model, build_spec
from p3at_mj.worlds import OBSTACLE_GROUP, Obstacle, generate, obstacle_index, world_spec
from p3at_mj.worlds.geometry import prism, prism_lists
from p3at_mj.worlds.metrics import ray_lengths, segments
from p3at_mj.worlds.mjcf import write_world_xml

RAY_Z = 0.3


def _model(world):
    model = world_spec(world).compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def _mj_ray(model, data, x, y, angle):
    geomid = np.array([-1], dtype=np.int32)
    d = mujoco.mj_ray(
        model,
        data,
        np.array([x, y, RAY_Z]),
        np.array([math.cos(angle), math.sin(angle), 0.0]),
        None,
        1,
        -1,
        geomid,
    )
    return d, int(geomid[0])


@pytest.mark.parametrize(("difficulty", "seed"), [("easy", 4), ("medium", 8), ("hard", 15)])
def test_rays_match_the_world(difficulty: str, seed: int) -> None:
    world = generate(difficulty, seed)
    model, data = _model(world)
    segs = segments(world)
    # outer faces of the arena walls are the arena bounds
    origins = np.asarray(world.reference_path)
    origins = origins[np.linspace(0, len(origins) - 1, 6).astype(int)]
    angles = np.linspace(0, 2 * math.pi, 90, endpoint=False)
    expected = ray_lengths(origins, angles, segs)
    got = np.array([[_mj_ray(model, data, x, y, a)[0] for a in angles] for x, y in origins])
    assert np.all(got > 0)
    err = np.abs(got - expected)
    # cylinders are 48-gons in the exact reference: allow mm-level error and rare grazing rays
    assert np.mean(err < 0.01) > 0.98, np.sort(err.ravel())[-10:]
    assert np.median(err) < 1e-3


def _u_shape() -> Obstacle:
    verts = (
        (-1.0, -1.0),
        (1.0, -1.0),
        (1.0, 1.0),
        (0.5, 1.0),
        (0.5, -0.5),
        (-0.5, -0.5),
        (-0.5, 1.0),
        (-1.0, 1.0),
    )
    return Obstacle(kind="polygon", x=2.0, y=1.0, yaw=0.3, height=0.6, vertices=verts)


def test_concave_obstacle_is_exact_for_rays_and_contacts() -> None:
    base = generate("easy", 3)
    world = dataclasses.replace(base, obstacles=[_u_shape()])
    spec = world_spec(world)
    # a small ball resting in the notch of the U (inside the convex hull, outside the shape)
    c, s = math.cos(0.3), math.sin(0.3)
    bx, by = 2.0 + c * 0.0 - s * 0.3, 1.0 + s * 0.0 + c * 0.3
    ball = spec.worldbody.add_body(name="ball", pos=[bx, by, 0.15])
    ball.add_freejoint()
    ball.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.15, 0, 0], mass=0.5)
    model = spec.compile()
    data = mujoco.MjData(model)
    for _ in range(300):
        mujoco.mj_step(model, data)
    moved = math.dist(data.qpos[:2], (bx, by))
    assert moved < 0.02, f"ball pushed {moved:.3f} m: collision uses a convex hull"
    assert len([g for g in range(model.ngeom) if obstacle_index(model.geom(g).name) == 0]) >= 2
    # a ray from the notch's mouth along the notch axis hits its bottom, not the hull
    mujoco.mj_forward(model, data)
    ox, oy = 2.0 - s * 1.5, 1.0 + c * 1.5  # 0.5 m outside the open end
    body = model.body("ball").id
    geomid = np.array([-1], dtype=np.int32)
    d = mujoco.mj_ray(
        model,
        data,
        np.array([ox, oy, RAY_Z]),
        np.array([math.cos(0.3 - math.pi / 2), math.sin(0.3 - math.pi / 2), 0.0]),
        None,
        1,
        body,
        geomid,
    )
    assert d == pytest.approx(2.0, abs=1e-6)  # mouth (y=1.5) to notch bottom (y=-0.5)


def test_names_groups_and_static() -> None:
    world = generate("hard", 5)
    model, _ = _model(world)
    assert model.geom("floor").type == mujoco.mjtGeom.mjGEOM_PLANE
    seen = set()
    for g in range(model.ngeom):
        geom = model.geom(g)
        if geom.name == "floor":
            continue
        assert geom.group == OBSTACLE_GROUP
        assert geom.bodyid == 0
        idx = obstacle_index(geom.name)
        if idx is None:
            assert geom.name.startswith("arena_wall_")
        else:
            seen.add(idx)
    assert seen == set(range(len(world.obstacles)))
    assert model.njnt == 0


def test_world_xml_compiles_on_its_own(tmp_path) -> None:
    world = generate("medium", 3)
    path = write_world_xml(world, tmp_path)
    model = mujoco.MjModel.from_xml_path(str(path))
    ref = world_spec(world).compile()
    assert model.ngeom == ref.ngeom
    np.testing.assert_allclose(model.geom_pos, ref.geom_pos, atol=1e-5)
    np.testing.assert_allclose(model.geom_size, ref.geom_size, atol=1e-5)
    assert any(tmp_path.joinpath("meshes").glob("*.stl"))


def _mjb(model: mujoco.MjModel) -> bytes:
    buf = np.zeros(mujoco.mj_sizeModel(model), dtype=np.uint8)
    mujoco.mj_saveModel(model, None, buf)
    return buf.tobytes()


def test_robot_model_holds_the_world_geoms_and_no_other_worlds() -> None:
    first, other = generate("hard", 2, analyse=False), generate("hard", 3, analyse=False)
    combined = build_model(first)
    build_model(other)  # same arena: built from the same cached base, which must stay bare
    assert _mjb(build_model(first)) == _mjb(combined)
    alone = world_spec(first).compile()
    for g in range(alone.ngeom):
        name = alone.geom(g).name
        c = combined.geom(WORLD_PREFIX + name)
        for field in ("type", "size", "pos", "quat", "contype", "friction"):
            np.testing.assert_array_equal(getattr(c, field), getattr(alone.geom(g), field), name)
        # the floor alone gains the wheels' bit
        assert c.conaffinity & ~WHEEL_CONTACT_BIT == alone.geom(g).conaffinity & ~WHEEL_CONTACT_BIT
        if alone.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
            mine, theirs = alone.geom_dataid[g], combined.geom_dataid[c.id]
            np.testing.assert_array_equal(
                _mesh_vertices(combined, theirs), _mesh_vertices(alone, mine)
            )
    world_geoms = [combined.geom(g).name for g in range(combined.ngeom)]
    assert sum(n.startswith(WORLD_PREFIX) for n in world_geoms) == alone.ngeom


@pytest.mark.parametrize(("difficulty", "seed"), [("medium", 4), ("hard", 6)])
def test_a_world_compiles_in_the_calling_thread_to_the_same_model(difficulty, seed) -> None:
    world = generate(difficulty, seed, analyse=False)
    spec = build_spec(world)
    assert not spec.compiler.usethread
    pooled = build_spec(world)
    pooled.compiler.usethread = True  # MuJoCo's default: meshes compiled by a thread pool
    assert any(o.kind == "polygon" for o in world.obstacles)
    assert _mjb(spec.compile()) == _mjb(pooled.compile())


def test_prism_lists_are_the_prism_flattened() -> None:
    square = [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]
    verts, faces = prism(square, 0.6)
    flat_verts, flat_faces = prism_lists(square, 0.6)
    assert flat_verts == verts.ravel().tolist() and flat_faces == faces.ravel().tolist()
    assert verts.shape == (8, 3) and faces.shape == (12, 3)
    assert verts[4:, 2].tolist() == [0.6] * 4 and verts[:4, 2].tolist() == [0.0] * 4


def _mesh_vertices(model: mujoco.MjModel, mesh: int) -> np.ndarray:
    adr, n = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
    return model.mesh_vert[adr : adr + n]
