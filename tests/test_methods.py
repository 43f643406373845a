"""Benchmark methods besides the presets: the registry, their jobs, their training, their errors."""

from __future__ import annotations

import json
import re
import sys
import textwrap
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from p3at_mj import CONTINUOUS_TUNED_ENV_ID, TUNED_ENV_ID
from p3at_mj.cli import main
from p3at_mj.errors import InputError
from p3at_mj.worlds import World, generate, save_suite
from p3at_mj.worlds.seeds import VALIDATION_SEED_BASE
from p3at_mj_train.bench.jobs import (
    METHOD_BASE,
    check_finished_match,
    method_labels,
    plan_jobs,
)
from p3at_mj_train.bench.stages import resumable, run_job
from p3at_mj_train.config import TrainConfig
from p3at_mj_train.envs import WorldPool, episode_seed, nav_of
from p3at_mj_train.methods import (
    METHODS,
    MODEL_FILE,
    TRACKS,
    Method,
    Trained,
    algorithm_class,
    method_env,
    method_loader,
    resolve_method,
    train_method,
)

USER_MODULE = """
import numpy as np

def train(make_env, total_steps, seed):
    env = make_env()
    env.reset()
    for _ in range(total_steps):
        _, _, terminated, truncated, _ = env.step(2)
        if terminated or truncated:
            env.reset()
    return lambda obs: 2

def train_continuous(make_env, total_steps, seed):
    env = make_env(continuous=True)
    env.reset()
    env.step(np.zeros(2, dtype=np.float32))
    return lambda obs: np.array([1.0, 0.0], dtype=np.float32)

def no_policy(make_env, total_steps, seed):
    make_env()
    return 3

def no_env(make_env, total_steps, seed):
    return lambda obs: 0

def both_tracks(make_env, total_steps, seed):
    make_env()
    make_env(continuous=True)
    return lambda obs: 0

def stopped_once(make_env, total_steps, seed):
    from pathlib import Path
    from p3at_mj_train.bench.workers import JobStoppedError

    env = make_env()
    env.reset()
    for step in range(total_steps):
        if step == 50 and not Path("stopped-once").exists():
            Path("stopped-once").touch()
            raise JobStoppedError("stopped by the benchmark's stop")
        _, _, terminated, truncated, _ = env.step(0)
        if terminated or truncated:
            env.reset()
    return lambda obs: 0

NOT_CALLABLE = 5
"""


@pytest.fixture
def user_module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Iterator[str]:
    """A user's module of training functions, importable from the current folder."""
    folder = tmp_path / "user"
    folder.mkdir()
    (folder / "my_methods.py").write_text(textwrap.dedent(USER_MODULE))
    monkeypatch.chdir(folder)
    monkeypatch.syspath_prepend(str(folder))
    yield "my_methods"
    sys.modules.pop("my_methods", None)


@pytest.fixture(scope="module")
def mini_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    worlds = [generate("easy", 1_000_900 + i) for i in range(2)]
    return save_suite("mini", worlds, tmp_path_factory.mktemp("suite") / "mini", preview=False)


def tiny(seed: int = 0, steps: int = 120) -> TrainConfig:
    return METHOD_BASE.replace(
        difficulty="easy", world_pool=3, max_episode_steps=40, total_steps=steps, seed=seed
    )


def test_the_registry_holds_each_algorithm_on_its_track() -> None:
    assert {m: (METHODS[m].track) for m in METHODS} == {
        "sb3-ppo": "discrete",
        "sb3-dqn": "discrete",
        "sb3-qrdqn": "discrete",
        "sb3-sac": "continuous",
        "sb3-td3": "continuous",
    }
    assert TRACKS == {"discrete": TUNED_ENV_ID, "continuous": CONTINUOUS_TUNED_ENV_ID}
    pytest.importorskip("sb3_contrib")
    names = {m: algorithm_class(METHODS[m]).__name__ for m in METHODS}
    assert names == {
        "sb3-ppo": "PPO",
        "sb3-dqn": "DQN",
        "sb3-qrdqn": "QRDQN",
        "sb3-sac": "SAC",
        "sb3-td3": "TD3",
    }
    for name, method in METHODS.items():
        assert Method.from_dict(json.loads(json.dumps(method.to_dict()))) == method
        assert resolve_method(name) is method and not method.user_function


def test_method_jobs_are_planned_like_preset_jobs(tmp_path: Path, user_module: str) -> None:
    labels, jobs = plan_jobs(
        ["paper-classic"],
        2,
        500,
        ["bench-easy"],
        tmp_path,
        {"difficulty": "easy"},
        methods=["sb3-sac", f"{user_module}:train"],
        baselines=["apf"],
    )
    assert labels == ["paper-classic"]
    assert method_labels(jobs) == ["sb3-sac", "my_methods.train"]
    assert [j.name for j in jobs] == [
        "paper-classic-s0",
        "paper-classic-s1",
        "sb3-sac-s0",
        "sb3-sac-s1",
        "my_methods.train-s0",
        "my_methods.train-s1",
        "apf",
    ]
    preset, sac, user = jobs[0], jobs[2], jobs[5]
    assert "method" not in preset.to_dict()  # a preset's job.json is as it was
    assert sac.method == METHODS["sb3-sac"].to_dict()
    assert user.method is not None and user.method["algorithm"] == "my_methods:train"
    for job in (sac, user):
        assert job.suites == preset.suites and job.paper_world == preset.paper_world
        assert job.directory == str(tmp_path / job.name)
        assert job.config is not None
        assert job.config["total_steps"] == 500 and job.config["difficulty"] == "easy"
        assert job.config["apf_rate_start"] == 0.0  # trained on the unshaped reward
    assert (sac.seed, user.seed) == (0, 1)


@pytest.mark.parametrize(
    ("spec", "message"),
    [
        ("sb3-a2c", "unknown method 'sb3-a2c'; choose from sb3-ppo"),
        ("no_such_module_xyz:train", "importing no_such_module_xyz failed"),
        ("my_methods:missing", "training function my_methods:missing: my_methods has no attribute"),
        ("my_methods:NOT_CALLABLE", "NOT_CALLABLE is a int, not callable"),
        ("sb3-ppo,sb3-ppo", "method 'sb3-ppo' is given twice"),
    ],
)
def test_a_bad_method_is_one_line_and_exit_2(
    spec: str,
    message: str,
    user_module: str,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
) -> None:
    out = tmp_path / "b"
    argv = ["bench", "--methods", spec, "--total-steps", "10", "--out", str(out), "--no-progress"]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and message in err[0] and "Traceback" not in err[0], err
    assert not (out / "runs").exists()


def test_a_finished_method_job_is_not_reused_for_another_method(tmp_path: Path) -> None:
    _, jobs = plan_jobs([], 1, 100, ["bench-easy"], tmp_path, methods=["sb3-td3"], apf=False)
    job = jobs[0]
    Path(job.directory).mkdir()
    other = {**job.to_dict(), "method": METHODS["sb3-sac"].to_dict()}
    (Path(job.directory) / "job.json").write_text(json.dumps(other))
    with pytest.raises(InputError, match="finished with another method"):
        check_finished_match(job)


def test_a_method_trains_on_the_presets_worlds_in_their_order(
    user_module: str, tmp_path: Path
) -> None:
    cfg = tiny(seed=4)
    method = resolve_method(f"{user_module}:train")
    trained, summary = train_method(method, cfg, tmp_path / "run")
    assert trained.track == "discrete" and trained.policy(None) == 2
    assert summary["steps"] == 120 and summary["steps_per_s"] > 0
    rows = (tmp_path / "run" / "curves.csv").read_text().splitlines()
    header = rows[0].split(",")
    episodes = [dict(zip(header, r.split(","), strict=True)) for r in rows[1:]]
    assert summary["episodes"] >= len(episodes) >= 3  # 40-step episodes, the last one unfinished
    assert int(episodes[-1]["step"]) <= 120
    pool = WorldPool(cfg.world_pool, cfg.difficulty, cfg.seed)
    for e in episodes:  # the world a preset's training episode of that number drives
        assert e["world_id"] == pool.world(pool.episode_index(int(e["episode"]))).id
    saved = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert saved["method"] == method.to_dict()
    assert saved["config"] == json.loads(json.dumps(cfg.to_dict()))
    # the provenance a preset's summary carries, which the leaderboard's check reads
    assert saved["seed"] == 4 and saved["git_commit"] and saved["versions"]["p3at-mj"]
    assert episode_seed(cfg.seed, 0) != episode_seed(cfg.seed, 1)


def test_the_continuous_track_is_the_jobs_env_with_velocity_commands(
    user_module: str, tmp_path: Path
) -> None:
    cfg = tiny()
    trained, summary = train_method(
        resolve_method(f"{user_module}:train_continuous"), cfg, tmp_path
    )
    assert trained.track == "continuous" and summary["steps"] == 1
    env = method_env(cfg, trained.track)
    nav = nav_of(env)
    assert env.action_space.shape == (2,) and nav.dt == pytest.approx(cfg.control_period)
    assert nav.range_scale == cfg.range_scale and nav.observe_previous_action
    env.close()


@pytest.mark.parametrize(
    ("name", "message"),
    [
        ("no_policy", "returned 3, not a callable policy"),
        ("no_env", "made no env with the make_env it was given"),
        ("both_tracks", "made discrete envs already; one method trains on one track"),
    ],
)
def test_a_training_function_that_breaks_the_protocol_is_one_line(
    name: str, message: str, user_module: str, tmp_path: Path
) -> None:
    with pytest.raises(InputError, match=message) as info:
        train_method(resolve_method(f"{user_module}:{name}"), tiny(), tmp_path / "run")
    assert "\n" not in str(info.value)


@pytest.mark.slow
def test_an_sb3_job_keeps_its_finished_model_and_restarts_an_unfinished_training(
    mini_suite: Path, tmp_path: Path
) -> None:
    pytest.importorskip("stable_baselines3")
    overrides = {"difficulty": "easy", "world_pool": 3, "max_episode_steps": 40}
    _, jobs = plan_jobs(
        [], 1, 150, [str(mini_suite)], tmp_path, overrides, methods=["sb3-dqn"], apf=False
    )
    job = jobs[0]
    run = Path(job.directory) / "run"
    run.mkdir(parents=True)
    (run / "curves.csv").write_text("left by a stopped attempt\n")
    assert not resumable(job)  # no model yet: the next attempt starts from scratch
    result = run_job(job)
    assert result.ok, result.error
    done = json.loads((Path(job.directory) / "done.json").read_text())
    assert 150 <= done["steps"] < 154 and done["steps_per_s"] > 0  # whole train_freq=4 rounds
    assert "left by" not in (run / "curves.csv").read_text()
    metrics = json.loads((Path(job.directory) / "eval" / "mini.json").read_text())
    assert metrics["policy"] == str(run / MODEL_FILE) and metrics["episodes"] == 2
    assert metrics["config"]["env_id"] == TUNED_ENV_ID
    # stopped after its training, before done.json: the model is evaluated again, not retrained
    (Path(job.directory) / "done.json").unlink()
    model_time = (run / MODEL_FILE).stat().st_mtime_ns
    assert resumable(job)
    again = run_job(job)
    assert again.ok and (run / MODEL_FILE).stat().st_mtime_ns == model_time
    assert "its training finished before" in (Path(job.directory) / "job.log").read_text()
    again_metrics = json.loads((Path(job.directory) / "eval" / "mini.json").read_text())
    assert again_metrics["episode_results"] == metrics["episode_results"]


BENCH_FLAGS = {
    "seeds": 2,
    "suite": "bench-easy",
    "presets": "paper-classic",
    "methods": "sb3-ppo,sb3-sac",
    "total-steps": 300,
    "max-episode-steps": 60,
    "val-worlds": 2,
    "world-pool": 3,
    "difficulty": "easy",
    "learning-starts": 100,
    "record-every": 0,
    "val-early-every": 100,
    "val-early-worlds": 3,
    "baselines": "apf",
    "jobs": 2,
}
BENCH_ARGS = [*(a for k, v in BENCH_FLAGS.items() for a in (f"--{k}", str(v))), "--no-progress"]


@pytest.mark.slow
def test_one_report_ranks_a_preset_and_an_sb3_method_on_each_track(tmp_path: Path) -> None:
    pytest.importorskip("stable_baselines3")
    out = tmp_path / "bench"
    assert main(["bench", *BENCH_ARGS, "--out", str(out)]) == 0
    data = json.loads((out / "report.json").read_text())
    assert data["meta"]["presets"] == ["paper-classic"]
    assert data["meta"]["methods"] == ["sb3-ppo", "sb3-sac"]
    assert set(data["methods"]) == {"sb3-ppo", "sb3-sac"}
    rows = data["ranking"]["bench-easy"]
    assert {r["label"] for r in rows} == {"paper-classic", "sb3-ppo", "sb3-sac", "apf"}
    means = [r["success"]["mean"] for r in rows]
    assert means == sorted(means, reverse=True)
    for row in rows:
        above = sum(o["success"]["ci95"][0] > row["success"]["ci95"][1] for o in rows)
        assert row["rank"] == 1 + above
        if row["kind"] != "planner":
            assert row["seeds"] == 2 and row["steps"] >= 300 and row["steps_per_s"] > 0
            assert row["wall_s"] > 0
    assert data["statistics"]["per_suite"]["sb3-sac"]["bench-easy"]["success"]["ci95"]
    assert "sb3-ppo" not in data["statistics"]["verdicts"]  # the claims are the presets'
    for name, env_id in (("sb3-ppo-s1", TUNED_ENV_ID), ("sb3-sac-s0", CONTINUOUS_TUNED_ENV_ID)):
        metrics = json.loads((out / "results" / name / "eval" / "bench-easy.json").read_text())
        assert metrics["config"]["env_id"] == env_id and metrics["episodes"] == 200
        assert (out / "results" / name / "paper.json").is_file()
    text = (out / "report.md").read_text()
    table = text.split("## Methods ranked", 1)[1].split("\n## ", 1)[0]
    for label in ("paper-classic", "sb3-ppo", "sb3-sac", "apf"):
        assert f"| {label} |" in table
    assert re.search(r"\| sb3-sac \| [0-2]/2 \|", text)  # Table 2 has a row for it
    # the same command again: every job is finished, none runs again
    assert main(["bench", *BENCH_ARGS, "--out", str(out)]) == 0
    again = json.loads((out / "report.json").read_text())
    assert all(job["skipped"] for job in again["meta"]["jobs"])
    assert again["ranking"] == data["ranking"]
    rebuilt = tmp_path / "rebuilt"
    assert main(["bench", "report", str(out), "--to", str(rebuilt)]) == 0
    assert (rebuilt / "report.json").read_text() == (out / "report.json").read_text()


def _success(trained: Trained, cfg: TrainConfig, worlds: list[World]) -> float:
    target = method_loader(trained, cfg)(worlds)
    try:
        episodes = target.evaluate(worlds, len(worlds), 0, None)
    finally:
        target.env.close()
    return sum(e.outcome == "success" for e in episodes) / len(episodes)


@pytest.mark.slow
def test_sac_learns_on_the_continuous_env(tmp_path: Path) -> None:
    """3000 steps of SAC reach most easy validation worlds a random command reaches almost never.

    Measured on these 20 worlds (docs/benchmark.md, Methods): seeds 0-4 reach 0.70, 0.85, 0.90,
    0.80 and 0.80 of them; uniformly random commands 0.00, 0.00, 0.05, 0.00 and 0.00.
    """
    pytest.importorskip("stable_baselines3")
    cfg = METHOD_BASE.replace(difficulty="easy", total_steps=3000, seed=0)
    worlds = [generate("easy", VALIDATION_SEED_BASE + i) for i in range(20)]
    trained, summary = train_method(METHODS["sb3-sac"], cfg, tmp_path / "run")
    assert trained.track == "continuous" and summary["steps"] == 3000
    rng = np.random.default_rng(0)
    random = Trained(lambda obs: rng.uniform(-1.0, 1.0, 2).astype(np.float32), "continuous", "x")
    learned, chance = _success(trained, cfg, worlds), _success(random, cfg, worlds)
    assert learned >= chance + 0.4, (learned, chance)


def test_a_method_job_stopped_in_its_training_trains_again_from_scratch(
    user_module: str, mini_suite: Path, tmp_path: Path
) -> None:
    overrides = {"difficulty": "easy", "world_pool": 3, "max_episode_steps": 40}
    spec = f"{user_module}:stopped_once"
    _, jobs = plan_jobs(
        [], 1, 100, [str(mini_suite)], tmp_path, overrides, methods=[spec], apf=False
    )
    job = jobs[0]
    first = run_job(job)
    assert not first.ok and first.error is not None and "benchmark's stop" in first.error
    assert not (Path(job.directory) / "done.json").exists()
    assert not resumable(job)  # no saved model: the next attempt starts again
    second = run_job(job)
    assert second.ok, second.error
    summary = json.loads((Path(job.directory) / "run" / "summary.json").read_text())
    assert summary["steps"] == 100  # the stopped attempt's 50 steps are not counted
    curves = (Path(job.directory) / "run" / "curves.csv").read_text().splitlines()
    episode, step, _, length = curves[1].split(",")[:4]
    assert episode == "0" and step == length  # episode 0 again, counted from step 0
    assert len(curves) - 1 in (summary["episodes"] - 1, summary["episodes"])
    metrics = json.loads((Path(job.directory) / "eval" / "mini.json").read_text())
    assert metrics["policy"] == spec and metrics["config"]["track"] == "discrete"


@pytest.mark.slow
def test_a_method_on_ray_gives_the_local_numbers(mini_suite: Path, tmp_path: Path) -> None:
    pytest.importorskip("ray")
    pytest.importorskip("stable_baselines3")
    flags = ["--presets", "", "--methods", "sb3-dqn", "--seeds", "1", "--total-steps", "120"]
    flags += ["--suite", str(mini_suite), "--no-apf", "--max-episode-steps", "40", "--no-progress"]
    results = {}
    for backend in ("local", "ray"):
        out = tmp_path / backend
        assert main(["bench", *flags, "--backend", backend, "--jobs", "1", "--out", str(out)]) == 0
        job = out / "results" / "sb3-dqn-s0"
        results[backend] = json.loads((job / "eval" / "mini.json").read_text())["episode_results"]
        assert json.loads((job / "run" / "summary.json").read_text())["steps"] == 120
        assert "| sb3-dqn | method | 1 |" in (out / "report.md").read_text()
    assert results["ray"] == results["local"]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(METHODS))
def test_every_registered_method_trains_and_acts_on_its_track(name: str, tmp_path: Path) -> None:
    pytest.importorskip("sb3_contrib")
    method = METHODS[name]
    trained, summary = train_method(method, tiny(steps=200), tmp_path / "run")
    assert trained.track == method.track and summary["steps"] >= 200
    assert (tmp_path / "run" / MODEL_FILE).is_file()
    worlds = [generate("easy", VALIDATION_SEED_BASE)]
    target = method_loader(trained, tiny())(worlds)
    try:
        (episode,) = target.evaluate(worlds, 1, 0, None)
    finally:
        target.env.close()
    assert episode.outcome in ("success", "collision", "timeout") and episode.steps >= 1


@pytest.mark.parametrize("track", sorted(TRACKS))
def test_a_tracks_env_is_the_registered_env_under_the_default_configuration(track: str) -> None:
    import gymnasium as gym

    world = generate("easy", VALIDATION_SEED_BASE)
    ours = method_env(METHOD_BASE, track, [world])
    registered = gym.make(TRACKS[track], world=[world], disable_env_checker=True)
    try:
        assert registered.spec is not None
        assert METHOD_BASE.max_episode_steps == registered.spec.max_episode_steps
        a, _ = ours.reset(seed=3, options={"world": world})
        b, _ = registered.reset(seed=3, options={"world": world})
        np.testing.assert_array_equal(a, b)
        action = 1 if track == "discrete" else np.array([0.6, -0.3], dtype=np.float32)
        for _ in range(5):
            a, ra, *_ = ours.step(action)
            b, rb, *_ = registered.step(action)
            np.testing.assert_array_equal(a, b)
            assert ra == rb
    finally:
        ours.close()
        registered.close()
