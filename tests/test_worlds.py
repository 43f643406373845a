"""World generator, grid/A*, io and metrics."""

from __future__ import annotations

import dataclasses
import hashlib
import importlib
import itertools
import json
import math

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.reward import RewardConfig
from p3at_mj.robot import RobotParams, load_robot_model
from p3at_mj.trajectory import path_length
from p3at_mj.worlds import (
    DIFFICULTIES,
    Obstacle,
    World,
    check_training_seed,
    config_for,
    generate,
    is_training_seed,
    is_validation_seed,
    load_suite,
    load_world,
    load_worlds,
    occupancy,
    reference_path,
    resolve_suite,
    save_suite,
    save_world,
    training_seed,
    world_json,
)
from p3at_mj.worlds import grid as grid_module
from p3at_mj.worlds.geometry import (
    convex_pieces,
    is_convex,
    shapely_footprint,
    signed_area,
    world_outline,
)
from p3at_mj.worlds.grid import astar
from p3at_mj.worlds.metrics import METRIC_NAMES, ray_lengths, segments
from p3at_mj.worlds.stream import Direct

SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])

ROBOT = RobotParams.from_model(load_robot_model())
"""The robot's dimensions, read from its model."""


@pytest.mark.parametrize("difficulty", DIFFICULTIES)
def test_same_seed_same_bytes(difficulty: str) -> None:
    a = world_json(generate(difficulty, 123))
    b = world_json(generate(difficulty, 123))
    assert a == b
    assert a != world_json(generate(difficulty, 124))


PINNED_WORLDS = {
    "easy": "2f22192138810b652bb3ee69bc8914c2",
    "medium": "cd3cb9bb5a3a9bb4323a17d2379e9c84",
    "hard": "85d28fdb6947bd7b7ed4efd3c632cba3",
}
"""Digest of the worlds of seeds 0-24 (no A*) and 0-2 (analysed), as generator version 1 made
them before its placer, grid and mesh building were made cheaper (revision 9145004)."""


@pytest.mark.parametrize("difficulty", DIFFICULTIES)
def test_seeds_give_the_worlds_they_always_gave(difficulty: str) -> None:
    digest = hashlib.blake2b(digest_size=16)
    for seed in range(25):
        digest.update(world_json(generate(difficulty, seed, analyse=False)).encode())
    for seed in range(3):
        digest.update(world_json(generate(difficulty, seed)).encode())
    assert digest.hexdigest() == PINNED_WORLDS[difficulty]


def _every_cell(world: World, inflate: float) -> np.ndarray:
    """The occupancy grid with every cell tested against every obstacle (no window, no filter)."""
    grid = occupancy(world, inflate=inflate)
    ny, nx = grid.shape
    xs = grid.xmin + (np.arange(nx) + 0.5) * grid.resolution
    ys = grid.ymin + (np.arange(ny) + 0.5) * grid.resolution
    pts = np.column_stack([np.tile(xs, ny), np.repeat(ys, nx)])
    xmin, ymin, xmax, ymax = world.arena
    blocked = (pts[:, 0] - xmin < inflate) | (xmax - pts[:, 0] < inflate)
    blocked |= (pts[:, 1] - ymin < inflate) | (ymax - pts[:, 1] < inflate)
    for obstacle in world.obstacles:
        if obstacle.kind == "cylinder":
            reach = obstacle.size[0] + inflate
            blocked |= np.hypot(pts[:, 0] - obstacle.x, pts[:, 1] - obstacle.y) < reach
        else:
            outline = world_outline(obstacle)
            blocked |= grid_module._inside(pts, outline)
            if inflate > 0:
                blocked |= grid_module._segment_distance(pts, outline) < inflate
    return blocked.reshape(ny, nx)


@pytest.mark.parametrize(("difficulty", "seed"), [("easy", 3), ("medium", 5), ("hard", 11)])
def test_the_grid_is_every_cell_tested_against_every_obstacle(difficulty: str, seed: int) -> None:
    world = generate(difficulty, seed, analyse=False)
    for inflate in (0.0, world.config.robot_radius, 0.55):
        grid = occupancy(world, inflate=inflate)
        np.testing.assert_array_equal(grid.blocked, _every_cell(world, inflate))
    rotated = [
        o for o in world.obstacles if o.kind != "cylinder" and abs(math.sin(2 * o.yaw)) > 0.5
    ]
    assert rotated  # the obstacle-frame filter matters for these


def _check_world(world: World) -> None:
    cfg = world.config
    arena = shapely.box(*world.arena).buffer(1e-6)
    start = shapely.Point(world.start[:2])
    goal = shapely.Point(world.goal)
    assert math.dist(world.start[:2], world.goal) >= cfg.min_start_goal - 1e-6
    for obstacle in world.obstacles:
        shape = shapely_footprint(obstacle)
        assert shape.is_valid
        assert arena.contains(shape), obstacle
        assert shape.distance(start) >= cfg.clearance - 1e-6
        assert shape.distance(goal) >= cfg.clearance - 1e-6
    # clearance covers the collision distance d_o plus the robot's half-width
    assert cfg.clearance >= RewardConfig().d_o + ROBOT.half_width
    # narrow passages: pieces either touch or leave at least corridor_width
    shapes = [shapely_footprint(o) for o in world.obstacles]
    for i in range(len(shapes)):
        d = shapely.distance(shapes[i], shapes[i + 1 :])
        assert not np.any((d > 1e-6) & (d < cfg.corridor_width - 1e-3))
    # the stored path joins start and goal, avoids the inflated obstacles and has its length
    grid = occupancy(world)
    path = world.reference_path
    assert path[0] == pytest.approx(world.start[:2], abs=1e-3)
    assert path[-1] == pytest.approx(world.goal, abs=1e-3)
    for a, b in itertools.pairwise(path):
        assert grid.line_of_sight(a, b)
    assert path_length(path) == pytest.approx(world.reference_length, abs=1e-3)
    assert world.reference_length >= math.dist(world.start[:2], world.goal) - 1e-4
    assert set(world.metrics) == set(METRIC_NAMES)
    assert all(math.isfinite(v) for v in world.metrics.values())


@SETTINGS
@given(seed=st.integers(0, 999_999), difficulty=st.sampled_from(DIFFICULTIES))
def test_generated_worlds_are_valid(seed: int, difficulty: str) -> None:
    _check_world(generate(difficulty, seed))


def test_hard_worlds_are_far_apart_and_have_corridors() -> None:
    worlds = [generate("hard", s) for s in range(6)]
    for w in worlds:
        assert math.dist(w.start[:2], w.goal) >= 8.0
        assert w.config.corridor_width >= ROBOT.body_width + 0.3
    assert any(o.role == "wall" for w in worlds for o in w.obstacles)


def test_every_shape_kind_appears_across_a_suite() -> None:
    kinds = set()
    concave = convex = 0
    for seed in range(5):
        for o in generate("medium", seed).obstacles:
            kinds.add(o.kind)
            if o.kind == "polygon" and o.role == "obstacle":
                if is_convex(o.vertices):
                    convex += 1
                else:
                    concave += 1
    assert kinds == {"box", "cylinder", "polygon"}
    assert concave > 0 and convex > 0


def test_medium_defaults() -> None:
    cfg = config_for("medium")
    assert cfg.arena_size == (20.0, 20.0)
    assert cfg.obstacle_count == (15, 25)
    counts = [sum(o.role == "obstacle" for o in generate("medium", s).obstacles) for s in range(5)]
    assert all(12 <= c <= 25 for c in counts)
    assert sum(counts) / len(counts) >= 15


def test_difficulty_orders_density() -> None:
    density = {
        d: np.mean([generate(d, s).metrics["obstacle_density"] for s in range(4)])
        for d in DIFFICULTIES
    }
    assert density["easy"] < density["medium"] < density["hard"]


def test_config_errors() -> None:
    with pytest.raises(InputError, match="difficulty"):
        config_for("extreme")
    with pytest.raises(InputError, match="no_such_field"):
        config_for("easy", no_such_field=1)
    with pytest.raises(InputError, match="corridor_width"):
        config_for("easy", corridor_width=0.3)
    with pytest.raises(InputError, match="seed"):
        generate("easy", -1)


def test_unsolvable_worlds_are_redrawn(monkeypatch) -> None:
    gen = importlib.import_module("p3at_mj.worlds.generator")

    real = gen.reference_path
    calls = {"n": 0}

    def fail_twice(world, grid=None):
        calls["n"] += 1
        return None if calls["n"] <= 2 else real(world, grid)

    monkeypatch.setattr(gen, "reference_path", fail_twice)
    redrawn = generate("medium", 9)
    assert calls["n"] == 3
    _check_world(redrawn)
    monkeypatch.setattr(gen, "reference_path", real)
    assert world_json(redrawn) != world_json(generate("medium", 9))
    monkeypatch.setattr(gen, "reference_path", lambda world, grid=None: None)
    monkeypatch.setattr(gen, "MAX_ATTEMPTS", 3)
    with pytest.raises(InputError, match="no solvable world"):
        generate("easy", 1)


def _blocked_world() -> World:
    """A wall from side to side between start and goal: no path."""
    base = generate("easy", 3)
    wall = Obstacle(kind="box", x=0.0, y=0.0, yaw=0.0, height=0.6, size=(8.0, 0.1), role="wall")
    return dataclasses.replace(
        base, obstacles=[wall], start=(0.0, -5.0, 0.0), goal=(0.0, 5.0), reference_path=[]
    )


def test_astar_finds_no_path_through_a_wall() -> None:
    world = _blocked_world()
    assert reference_path(world) is None
    door = dataclasses.replace(
        world,
        obstacles=[
            Obstacle(kind="box", x=-4.5, y=0.0, yaw=0.0, height=0.6, size=(3.5, 0.1)),
            Obstacle(kind="box", x=4.5, y=0.0, yaw=0.0, height=0.6, size=(3.5, 0.1)),
        ],
    )
    found = reference_path(door)
    assert found is not None
    path, length = found
    # through the 2 m door at x in [-1, 1]: straight, so the shortcut gives ~10 m
    assert length == pytest.approx(10.0, abs=0.05)


def test_reference_path_approximates_the_shortest_path() -> None:
    """Around one cylinder the true shortest path hugs the inflated circle."""
    base = generate("easy", 3)
    r, inflate = 1.0, base.config.robot_radius
    world = dataclasses.replace(
        base,
        obstacles=[Obstacle(kind="cylinder", x=0.0, y=0.0, yaw=0.0, height=0.6, size=(r,))],
        start=(-5.0, 0.0, 0.0),
        goal=(5.0, 0.0),
    )
    found = reference_path(world)
    assert found is not None
    big = r + inflate
    tangent = math.sqrt(5.0**2 - big**2)
    exact = 2 * tangent + big * (math.pi - 2 * math.acos(big / 5.0))
    assert exact <= found[1] + 0.02
    assert found[1] <= exact * 1.03


def test_astar_on_small_grid() -> None:
    world = generate("easy", 0)
    grid = occupancy(world, inflate=0.0)
    cells = astar(grid, grid.cell(*world.start[:2]), grid.cell(*world.goal))
    assert cells is not None
    for (r0, c0), (r1, c1) in itertools.pairwise(cells):
        assert max(abs(r1 - r0), abs(c1 - c0)) == 1
        assert not grid.blocked[r1, c1]


def test_round_trip(tmp_path) -> None:
    world = generate("hard", 7)
    save_world(world, tmp_path / "w", xml=False, preview=False)
    loaded = load_world(tmp_path / "w")
    assert loaded == world
    assert world_json(loaded) == (tmp_path / "w" / "world.json").read_text()


def test_suite_round_trip(tmp_path) -> None:
    worlds = [generate("easy", s, world_id=f"e{s}") for s in range(3)]
    save_suite("tiny", worlds, tmp_path / "tiny", xml=False, preview=False)
    assert load_suite(tmp_path / "tiny") == worlds
    index = json.loads((tmp_path / "tiny" / "suite.json").read_text())
    assert [e["seed"] for e in index["worlds"]] == [0, 1, 2]
    assert set(index["worlds"][0]["metrics"]) == set(METRIC_NAMES)


def _saved(tmp_path):
    world = generate("easy", 2)
    save_world(world, tmp_path, xml=False, preview=False)
    return tmp_path / "world.json"


def test_truncated_file_names_file_and_line(tmp_path) -> None:
    path = _saved(tmp_path)
    text = path.read_text()
    path.write_text(text[: len(text) // 2])
    with pytest.raises(FileFormatError) as info:
        load_world(path)
    message = str(info.value)
    assert str(path) in message and "line" in message and "truncated" in message


@pytest.mark.parametrize(
    ("mutate", "field"),
    [
        (lambda d: d["obstacles"][0].update(kind="star"), "obstacles[0].kind"),
        (lambda d: d["obstacles"][0].update(size=[-1.0, 0.2]), "obstacles[0].size"),
        (lambda d: d.update(start=[1.0, 2.0]), "start"),
        (lambda d: d.update(goal=[100.0, 0.0]), "goal"),
        (lambda d: d["config"].pop("robot_radius"), "config.robot_radius"),
        (lambda d: d.update(version=99), "version"),
        (lambda d: d["config"].update(difficulty="insane"), "config.difficulty"),
    ],
)
def test_bad_field_names_file_and_field(tmp_path, mutate, field) -> None:
    path = _saved(tmp_path)
    data = json.loads(path.read_text())
    mutate(data)
    path.write_text(json.dumps(data))
    with pytest.raises(FileFormatError) as info:
        load_world(path)
    assert info.value.field == field
    assert str(path) in str(info.value)


def test_missing_file(tmp_path) -> None:
    with pytest.raises(FileFormatError, match="no such file"):
        load_world(tmp_path)


def test_convex_pieces_cover_the_polygon() -> None:
    rng = Direct(np.random.default_rng(0))
    _polygon = importlib.import_module("p3at_mj.worlds.generator")._polygon

    for _ in range(30):
        poly = _polygon(rng, rng.integers(5, 10), 1.0, concave=True)
        pieces = convex_pieces(poly)
        assert len(pieces) >= 2
        assert all(is_convex(p) and signed_area(p) > 0 for p in pieces)
        union = shapely.union_all([shapely.Polygon(p) for p in pieces])
        assert union.symmetric_difference(shapely.Polygon(poly)).area < 1e-9
        assert sum(shapely.Polygon(p).area for p in pieces) == pytest.approx(
            shapely.Polygon(poly).area
        )


def test_metric_rays_are_exact() -> None:
    world = dataclasses.replace(
        generate("easy", 3),
        obstacles=[Obstacle(kind="box", x=3.0, y=0.0, yaw=0.0, height=0.6, size=(1.0, 1.0))],
    )
    d = ray_lengths(np.array([[0.0, 0.0]]), np.array([0.0, math.pi]), segments(world))
    assert d[0, 0] == pytest.approx(2.0)
    assert d[0, 1] == pytest.approx(-world.arena[0])


def test_training_seeds_are_disjoint_from_validation_and_test_seeds() -> None:
    assert training_seed(0) == 0
    assert training_seed(499_999) == 499_999
    assert training_seed(500_000) == 0
    assert training_seed(600_000) == 100_000
    assert training_seed(3, base=499_999) == 2
    assert all(is_training_seed(training_seed(i, 7 * 100_003)) for i in range(0, 2_000_000, 9973))
    assert is_training_seed(499_999) and not is_training_seed(500_000)
    assert not is_training_seed(700_000) and not is_training_seed(-1)
    assert is_validation_seed(500_000) and is_validation_seed(999_999)
    assert not is_validation_seed(499_999) and not is_validation_seed(1_000_000)
    assert check_training_seed(5) == 5
    for seed in (500_000, 1_000_000, -1):
        with pytest.raises(InputError, match="training"):
            check_training_seed(seed)
    with pytest.raises(InputError, match="non-negative"):
        training_seed(-1)


@pytest.mark.parametrize("difficulty", ["easy", "medium", "hard"])
def test_unanalysed_worlds_have_the_same_layout(difficulty):
    from p3at_mj.worlds import config_for, generate_world

    cfg = config_for(difficulty)
    for seed in range(6):
        full = generate_world(cfg, np.random.default_rng(seed), "w", seed)
        fast = generate_world(cfg, np.random.default_rng(seed), "w", seed, analyse=False)
        assert fast.obstacles == full.obstacles
        assert fast.start == full.start and fast.goal == full.goal
        assert fast.reference_path == [] and full.reference_path


def test_world_module_names_do_not_shadow_each_other():
    from p3at_mj import worlds
    from p3at_mj.worlds import generator

    assert worlds.generate is generator.generate and callable(worlds.generate)
    assert importlib.import_module("p3at_mj.worlds.generator") is generator
    assert not hasattr(worlds, "PRESETS")  # the training presets are p3at_mj_train's
    assert set(worlds.DIFFICULTY_PRESETS) == set(DIFFICULTIES)


def _near_threshold(rng, placer, world, kind: str, k: int) -> Obstacle | None:
    """A candidate of ``kind``; for odd ``k``, sized to sit within millimetres of a rule's
    threshold (the gap to the nearest placed piece, or the clearance of the start)."""
    cfg = world.config
    x = float(rng.uniform(world.arena[0], world.arena[2]))
    y = float(rng.uniform(world.arena[1], world.arena[3]))
    r = float(rng.uniform(0.15, 1.0))
    if k % 2:
        centre = shapely.Point(x, y)
        if k % 4 == 1:
            placed = [shapely_footprint(o) for o in placer.placed]
            target = float(shapely.distance(centre, placed).min()) - cfg.corridor_width
        else:
            target = float(shapely.distance(centre, shapely.Point(world.start[:2])))
            target -= cfg.clearance
        r = target + float(rng.uniform(-0.004, 0.004))
        if not 0.1 < r < 1.5:
            return None
    if kind == "cylinder":
        return Obstacle(kind="cylinder", x=x, y=y, yaw=0.0, height=0.6, size=(r,))
    yaw = float(rng.uniform(-math.pi, math.pi))
    if kind == "box":
        return Obstacle(kind="box", x=x, y=y, yaw=yaw, height=0.6, size=(r, 0.4 * r))
    n = 7
    angles = np.arange(n) * 2 * math.pi / n
    radii = r * np.where(np.arange(n) % 3 == 0, 0.4, 1.0)
    xs, ys = (radii * np.cos(angles)).tolist(), (radii * np.sin(angles)).tolist()
    verts = tuple(zip(xs, ys, strict=True))
    return Obstacle(kind="polygon", x=x, y=y, yaw=yaw, height=0.6, vertices=verts)


def test_the_placer_brackets_never_contradict_measuring() -> None:
    """The placer's verdicts, mostly from bounds on distances, are those of measuring everything.

    Half the candidates of each kind are sized to sit within millimetres of a rule's threshold,
    where the bounds must leave the verdict to the exact measure rather than give a wrong one.
    """
    from p3at_mj.worlds.placer import Placer

    rng = np.random.default_rng(7)
    verdicts = {True: 0, False: 0}
    for seed in range(3):
        world = generate("hard", seed, analyse=False)
        placer = Placer(world.config, world.arena)
        placer.protect(*world.start[:2])
        placer.protect(*world.goal)
        for obstacle in world.obstacles:  # the placer's state as the generator left it
            assert placer.fits([obstacle], may_touch_arena=obstacle.role == "wall")
        for kind in ("cylinder", "box", "polygon"):
            candidates = [_near_threshold(rng, placer, world, kind, k) for k in range(120)]
            batch = [[c] for c in candidates if c is not None]
            judged = placer.judge(batch)
            for (candidate,), verdict in zip(batch, judged.fits, strict=True):
                assert verdict == placer.measure_all([candidate]), candidate
                verdicts[verdict] += 1
    assert verdicts[True] > 20 and verdicts[False] > 200


def test_one_resolver_for_a_suite_name_or_path(tmp_path, monkeypatch) -> None:
    from p3at_mj import WORLDS_DIR
    from p3at_mj.env import NavEnv

    assert resolve_suite("test-easy") == WORLDS_DIR / "test-easy"
    monkeypatch.chdir(tmp_path)
    (tmp_path / "test-easy").mkdir()
    assert resolve_suite("test-easy").resolve() == tmp_path / "test-easy"  # a path wins
    world = WORLDS_DIR / "paper" / "paper" / "world.json"
    assert resolve_suite(world) == world
    assert load_worlds(world) == load_suite("paper")
    for lookup in (resolve_suite, load_suite, load_worlds, lambda s: NavEnv(world=s)):
        with pytest.raises(InputError, match=r"'no-such-suite'.*shipped suite.*test-easy"):
            lookup("no-such-suite")
