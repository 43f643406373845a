import json
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import numpy as np
import pytest

from p3at_mj.cli import main
from p3at_mj.recording import read_summary
from p3at_mj_train.evaluate import run_eval
from p3at_mj_train.policy import is_policy_target, policy_loader, sb3_algorithm

ROOT = Path(__file__).resolve().parent.parent
SUITE = "test-easy"


def write_module(folder: Path, name: str, text: str) -> str:
    (folder / f"{name}.py").write_text(text)
    return name


def docs_example() -> str:
    page = (ROOT / "docs" / "own-policy.md").read_text()
    return re.search(r"```python\n(.*?)```", page, re.S).group(1)


def test_the_docs_example_is_ten_lines_and_runs_from_its_folder(tmp_path):
    code = docs_example()
    assert len([line for line in code.splitlines() if line.strip()]) <= 10
    (tmp_path / "my_policy.py").write_text(code)
    p3at = Path(sys.executable).parent / "p3at"
    done = subprocess.run(
        [str(p3at), "eval", "my_policy:make_policy", "--suite", SUITE, "--episodes", "3"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    metrics = json.loads(
        (tmp_path / "logs" / "my_policy-make_policy-test-easy" / "metrics.json").read_text()
    )
    assert metrics["episodes"] == 3 and len(metrics["episode_results"]) == 3
    assert metrics["config"]["env_id"] == "P3AT-NavTuned-v1"
    assert 0.0 <= metrics["aggregate"]["success_rate"]["mean"] <= 1.0
    assert "ci95" in metrics["aggregate"]["spl"]


def test_targets_are_told_apart():
    assert is_policy_target("my_pkg.mod:make_policy")
    assert is_policy_target("model.zip")
    assert not is_policy_target("logs/run")
    assert not is_policy_target("apf")


@pytest.mark.parametrize(
    ("module", "target", "message"),
    [
        (None, "no_such_module_p3at:make", "importing no_such_module_p3at failed"),
        ("pol_broken", "pol_broken:make", "importing pol_broken failed: ZeroDivisionError"),
        ("pol_noattr", "pol_noattr:make", "has no attribute 'make'"),
        ("pol_number", "pol_number:make", "make is a int, not callable"),
        ("pol_returns", "pol_returns:make", "returned 3, not a callable policy"),
        ("pol_shape", "pol_shape:make", r"returned \[0, 1, 2\] for the action space Discrete"),
        ("pol_float", "pol_float:make", "expected an integer in 0..4"),
        ("pol_raises", "pol_raises:make", "its factory raised KeyError: 'weights'"),
    ],
)
def test_a_bad_policy_is_one_line_and_exit_2(
    tmp_path, monkeypatch, capsys, module, target, message
):
    bodies = {
        "pol_broken": "1 / 0\n",
        "pol_noattr": "other = 1\n",
        "pol_number": "make = 3\n",
        "pol_returns": "def make(env):\n    return 3\n",
        "pol_shape": "def make():\n    return lambda obs: [0, 1, 2]\n",
        "pol_float": "def make():\n    return lambda obs: 1.5\n",
        "pol_raises": "def make(env):\n    return {}['weights']\n",
    }
    if module is not None:
        write_module(tmp_path, module, bodies[module])
    monkeypatch.chdir(tmp_path)
    assert main(["eval", target, "--suite", SUITE, "--episodes", "1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in err
    assert re.search(message, err), err


def test_a_continuous_policy_of_the_wrong_shape_is_refused(tmp_path, monkeypatch, capsys):
    write_module(tmp_path, "pol_cont", "def make():\n    return lambda obs: [0.0, 0.0, 0.0]\n")
    monkeypatch.chdir(tmp_path)
    argv = ["eval", "pol_cont:make", "--suite", SUITE, "--episodes", "1"]
    assert main([*argv, "--env", "P3AT-NavContinuousTuned-v1"]) == 2
    assert "expected finite numbers of shape (2,)" in capsys.readouterr().err
    assert main([*argv, "--env", "CartPole-v1"]) == 2
    assert "--env CartPole-v1: expected one of" in capsys.readouterr().err


POLICY = """
import numpy as np

class Toward:
    batched = {batched}
    batch_size = 4

    def __init__(self):
        self.resets = 0
        self.calls = []

    def reset(self):
        self.resets += 1

    def __call__(self, obs):
        self.calls.append(np.shape(obs))
        bearing = obs[..., 9]
        action = np.where(bearing > 0.05, 1, np.where(bearing < -0.05, 2, 0))
        return action if {batched} else int(action)

made = []

def make(env):
    made.append(Toward())
    return made[-1]
"""


def test_batched_and_one_at_a_time_drive_the_same_episodes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_module(tmp_path, "pol_single", POLICY.format(batched=False))
    write_module(tmp_path, "pol_batched", POLICY.format(batched=True))
    runs = {}
    for name in ("pol_single", "pol_batched"):
        target = f"{name}:make"
        out = tmp_path / f"{name}.json"
        runs[name] = run_eval(target, SUITE, 6, out=str(out), load=policy_loader(target))
    single = sys.modules["pol_single"].made[-1]
    batched = sys.modules["pol_batched"].made[-1]
    assert runs["pol_single"]["episode_results"] == runs["pol_batched"]["episode_results"]
    assert single.resets == 6 and batched.resets == 2  # per episode; per batch of four
    assert max(shape[0] for shape in batched.calls) == 4
    assert all(shape == (16,) for shape in single.calls)


def test_a_user_policy_is_recorded_to_mcap(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    write_module(tmp_path, "pol_rec", POLICY.format(batched=True))
    mcap = tmp_path / "eval.mcap"
    assert (
        main(["eval", "pol_rec:make", "--suite", SUITE, "--episodes", "3", "--mcap", str(mcap)])
        == 0
    )
    summary = read_summary(mcap)
    assert len(summary.episodes) == 3
    made = sys.modules["pol_rec"].made[-1]
    assert {shape[0] for shape in made.calls} == {1}  # one episode after another


def test_sb3_models_are_evaluated_on_the_env_their_spaces_fit(tmp_path):
    sb3 = pytest.importorskip("stable_baselines3")
    import gymnasium as gym

    cases = (
        ("DQN", "P3AT-NavTuned-v1", {"learning_starts": 10}),
        ("TD3", "P3AT-NavContinuous-v1", {"learning_starts": 10}),
        # PPO and A2C save the same policy class (common.policies): told apart by their settings
        ("PPO", "P3AT-NavTuned-v1", {"n_steps": 16, "batch_size": 16}),
        ("A2C", "P3AT-NavContinuous-v1", {}),
    )
    for algorithm, env_id, settings in cases:
        env = gym.make(env_id)
        model = getattr(sb3, algorithm)(
            "MlpPolicy", env, policy_kwargs={"net_arch": [8]}, seed=0, **settings
        )
        path = tmp_path / f"{algorithm.lower()}.zip"
        model.save(path)
        assert sb3_algorithm(path) is getattr(sb3, algorithm)
        metrics = run_eval(
            str(path),
            SUITE,
            2,
            out=str(tmp_path / f"{algorithm}.json"),
            load=policy_loader(str(path)),
        )
        assert metrics["config"]["env_id"] == env_id
        assert metrics["policy"] == str(path)
        first = metrics["episode_results"][0]
        expected = _drive(model, env_id)
        assert (first["steps"], first["outcome"]) == expected
        env.close()


def _drive(model, env_id):
    """The first episode of the model, driven by hand in the env p3at eval builds."""
    import gymnasium as gym

    from p3at_mj.worlds.io import load_worlds

    worlds = load_worlds(SUITE)
    env = gym.make(env_id, world=worlds)
    obs, _ = env.reset(seed=0, options={"world": worlds[0]})
    steps = 0
    while True:
        action = model.predict(obs[None], deterministic=True)[0][0]
        obs, _, term, trunc, info = env.step(action)
        steps += 1
        if term or trunc:
            env.close()
            outcome = (
                "success" if info["is_success"] else "collision" if info["collision"] else "timeout"
            )
            return steps, outcome


def test_an_sb3_zip_from_the_command_line(tmp_path, capsys):
    sb3 = pytest.importorskip("stable_baselines3")
    import gymnasium as gym

    env = gym.make("P3AT-NavContinuousTuned-v1")
    path = tmp_path / "sac.zip"
    sb3.SAC("MlpPolicy", env, policy_kwargs={"net_arch": [8]}, seed=0).save(path)
    env.close()
    assert main(["eval", str(path), "--suite", SUITE, "--episodes", "1"]) == 0
    metrics = json.loads((tmp_path / "eval-sac-test-easy" / "metrics.json").read_text())
    assert metrics["config"]["env_id"] == "P3AT-NavContinuousTuned-v1"
    assert main(["eval", str(path), "--suite", SUITE, "--env", "P3AT-Nav-v1", "--force"]) == 2
    assert "are not those of --env P3AT-Nav-v1" in capsys.readouterr().err
    not_a_model = tmp_path / "x.zip"
    not_a_model.write_text("no zip")
    assert main(["eval", str(not_a_model), "--suite", SUITE]) == 2
    assert "not a Stable-Baselines3 model" in capsys.readouterr().err
    damaged = tmp_path / "damaged.zip"
    with zipfile.ZipFile(damaged, "w") as zf:  # the data of a DQN, no parameters
        zf.writestr(
            "data", json.dumps({"policy_class": {"__module__": "stable_baselines3.dqn.policies"}})
        )
    assert main(["eval", str(damaged), "--suite", SUITE]) == 2
    err = capsys.readouterr().err
    assert "DQN.load failed" in err and len(err.strip().splitlines()) == 1


def test_env_is_refused_for_a_run_or_planner(capsys):
    assert main(["eval", "apf", "--suite", SUITE, "--env", "P3AT-Nav-v1"]) == 2
    assert "--env P3AT-Nav-v1 applies to a user's policy" in capsys.readouterr().err


def test_the_step_record_of_a_continuous_command_has_no_action_index():
    import gymnasium as gym

    from p3at_mj_train.evaluate import run_episode

    class Steps:
        def __init__(self):
            self.rows = []

        def begin_episode(self, world, episode):
            pass

        def log_step(self, pose, ranges, info):
            self.rows.append(info)

        def end_episode(self, *args):
            pass

    env = gym.make("P3AT-NavContinuous-v1", max_episode_steps=3)
    rec = Steps()
    from p3at_mj.worlds.io import load_worlds

    world = load_worlds(SUITE)[0]
    run_episode(env, lambda obs, e: np.array([1.0, 0.0]), 0, world=world, recorder=rec)
    assert "action" not in rec.rows[0] and rec.rows[0]["command"][0] == pytest.approx(0.7)
    env.close()
