"""``p3at train`` / ``p3at eval``: error paths (one line, exit 2) and evaluation end to end."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from p3at_mj import __version__
from p3at_mj.cli import main
from p3at_mj_train.evaluate import Episode, summarize
from p3at_mj_train.stats import bootstrap_ci


@pytest.mark.parametrize(
    "argv",
    [
        ["train", "--preset", "nope"],
        ["train", "--total-steps", "-5"],
        ["train", "--gamma", "lots"],
        ["train", "--resume"],
        ["eval", "no/such/run", "--suite", "test-easy"],
        ["eval", "apf", "--suite", "no/such/suite"],
        ["eval", "apf", "--suite", "test-easy", "--episodes", "0"],
        ["eval", "apf", "--suite", "test-easy", "--speed", "3"],
        ["train", "--difficulty", "extreme"],
        ["train", "--total-steps", "0"],
        ["train", "--val-worlds", "0", "--val-every", "50"],
        ["train", "--resume", "--preset", "strong"],
        ["eval", "apf", "--suite", "test-easy", "--seed", "-1"],
        ["eval", "apf", "--suite", "test-easy", "--control-period", "1e6"],
        ["eval", "apf", "--suite", "test-easy", "--speed", "inf"],
    ],
)
def test_bad_input_exits_2_with_one_line(
    argv: list[str], capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    if argv[0] == "train":
        argv = [*argv, "--out", str(tmp_path / "run")]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"p3at {argv[0]}: error:"), err


def test_resume_refuses_changed_config(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["train", "--resume", "--out", str(tmp_path), "--gamma", "0.9"]) == 2
    assert "only --total-steps" in capsys.readouterr().err


def test_bad_checkpoint_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bad = tmp_path / "x.pt"
    bad.write_bytes(b"not a checkpoint")
    assert main(["eval", str(bad), "--suite", "test-easy"]) == 2
    assert "cannot be read" in capsys.readouterr().err


class Payload:
    """Unpickling this runs code: what a checkpoint from a stranger must not be able to do."""

    def __reduce__(self) -> tuple[object, tuple[str]]:
        return (print, ("payload ran",))


def test_a_checkpoint_that_would_run_code_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import torch

    bad = tmp_path / "best.pt"
    torch.save({"config": {}, "obs_dim": 11, "n_actions": 5, "q": Payload()}, bad)
    assert main(["eval", str(bad), "--suite", "test-easy"]) == 2
    out = capsys.readouterr()
    assert "payload ran" not in out.out
    err = out.err.strip().splitlines()
    assert len(err) == 1 and "cannot be read" in err[0] and "best.pt" in err[0]


def test_no_traceback_in_a_subprocess() -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "p3at_mj", "train", "--preset", "bogus"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
    )
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr and "unknown preset 'bogus'" in proc.stderr


def test_eval_apf_writes_metrics(tmp_path: Path) -> None:
    out = tmp_path / "metrics.json"
    mcap = tmp_path / "apf.mcap"
    argv = ["eval", "apf", "--suite", "test-easy", "--episodes", "2", "--out", str(out)]
    assert main([*argv, "--mcap", str(mcap)]) == 0
    metrics = json.loads(out.read_text())
    agg = metrics["aggregate"]
    assert metrics["episodes"] == 2 and len(metrics["episode_results"]) == 2
    rates = [agg[f"{o}_rate"]["mean"] for o in ("success", "collision", "timeout")]
    assert sum(rates) == pytest.approx(1.0)
    assert len(agg["success_rate"]["ci95"]) == 2
    assert len(metrics["per_world"]) == 2
    assert mcap.is_file()
    assert metrics["provenance"]["versions"]["p3at-mj"] == __version__


def _ep(world: str, outcome: str, length: float = 10.0) -> Episode:
    ok = outcome == "success"
    return Episode(world, outcome, 50, 1.0, length, 8.0, 2, 0.8 if ok else 0.0, 5.0 if ok else None)


def test_summarize_and_bootstrap() -> None:
    eps = [
        _ep("a", "success"),
        _ep("a", "collision"),
        _ep("b", "success", 12.0),
        _ep("b", "timeout"),
    ]
    s = summarize(eps)
    agg = s["aggregate"]
    assert agg["success_rate"]["mean"] == 0.5 and agg["collision_rate"]["mean"] == 0.25
    assert agg["path_length"]["mean"] == 11.0 and agg["path_length"]["n"] == 2
    assert agg["time_to_goal"]["mean"] == 5.0
    lo, hi = agg["success_rate"]["ci95"]
    assert 0.0 <= lo <= 0.5 <= hi <= 1.0
    assert s["per_world"]["b"]["timeout_rate"]["mean"] == 0.5
    rng = np.random.default_rng(0)
    assert bootstrap_ci([1.0, 1.0, 1.0], rng, statistic="mean") == (1.0, 1.0)


def test_one_config_flag_syntax_for_train_eval_and_bench(tmp_path: Path) -> None:
    from p3at_mj.cli import build_parser
    from p3at_mj_train.cli import config_overrides

    flags = ["--gamma", "0.9", "--hidden", "32,32", "--observe-distance", "false"]
    want = {"gamma": 0.9, "hidden": (32, 32), "observe_distance": False}
    for command in (["train"], ["bench"]):
        args = build_parser(command).parse_args([*command, *flags])
        assert config_overrides(args) == want
    # eval takes the env's fields alone, for a planner
    command = ["eval", "apf", "--suite", "test-easy"]
    args = build_parser(command).parse_args([*command, "--speed", "0.5", "--range-scale", "4"])
    assert config_overrides(args) == {"speed": 0.5, "range_scale": 4.0}
    # a former field name is no flag
    with pytest.raises(SystemExit):
        build_parser(["train"]).parse_args(["train", "--goal-distance-obs", "false"])
    # bench takes the same flags, and no FIELD=VALUE spelling of them
    args = build_parser(["bench"]).parse_args(["bench", "--gamma", "0.9"])
    assert config_overrides(args) == {"gamma": 0.9}
    with pytest.raises(SystemExit):
        build_parser(["bench"]).parse_args(["bench", "--set", "gamma=0.9"])
    # a checkpoint is evaluated in its own env: configuration flags are refused, in one line
    assert main(["eval", str(tmp_path), "--suite", "test-easy", "--speed", "0.5"]) == 2


def test_a_checkpoint_whose_config_gives_another_observation_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    from p3at_mj_train.checkpoint import Checkpoint
    from p3at_mj_train.config import TrainConfig
    from p3at_mj_train.dqn import DQN

    cfg = TrainConfig(hidden=(8, 8), buffer_size=10)
    agent = DQN.from_config(cfg, 16, 5)  # the tuned env's 16 numbers, one observation
    path = tmp_path / "best.pt"
    Checkpoint(cfg.replace(history=3), 16, 5, q=agent.q.state_dict(), step=1).save(path)
    assert main(["eval", str(path), "--suite", "test-easy", "--episodes", "1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "best.pt: field 'obs_dim' = 16" in err[0] and "48" in err[0], err


def test_eval_refuses_a_world_without_a_reference_length(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import dataclasses

    from p3at_mj.worlds import generate
    from p3at_mj.worlds.io import save_suite

    world = dataclasses.replace(generate("easy", 1_000_123), reference_length=0.0)
    suite = save_suite("flat", [world], tmp_path / "flat", False)
    assert main(["eval", "apf", "--suite", str(suite), "--out", str(tmp_path / "m")]) == 2
    err = capsys.readouterr().err
    assert f"world {world.id} has no reference_length" in err and not (tmp_path / "m").exists()


@pytest.mark.parametrize(
    ("where", "said"),
    [
        ("inside", "the robot starts inside obstacles[0]"),
        ("near", "the robot starts 0.100 m from obstacles[0], under its half-width 0.2485 m"),
        ("edge", "the robot starts 0.050 m from the arena's edge, under its half-width"),
    ],
)
def test_eval_refuses_a_world_that_starts_the_robot_in_a_collision(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], where: str, said: str
) -> None:
    import dataclasses

    from p3at_mj.worlds import generate
    from p3at_mj.worlds.geometry import shapely_footprint
    from p3at_mj.worlds.io import save_suite

    world = generate("easy", 1_000_123)
    first = world.obstacles[0]
    yaw = world.start[2]
    if where == "inside":
        start = (first.x, first.y, yaw)
    elif where == "near":  # 0.1 m to the right of the obstacle's rightmost vertex
        x, y = max(shapely_footprint(first).exterior.coords)
        start = (x + 0.1, y, yaw)
    else:
        start = (world.arena[0] + 0.05, world.start[1], yaw)
    world = dataclasses.replace(world, start=start)
    suite = save_suite("blocked", [world], tmp_path / "blocked", False)
    assert main(["eval", "apf", "--suite", str(suite), "--out", str(tmp_path / "m")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and f"world {world.id}: {said}" in err[0], err
    assert not (tmp_path / "m").exists()


def test_a_resumed_run_cannot_go_back(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from test_train_loop import tiny

    from p3at_mj_train.loop import train

    train(tiny(total_steps=300), tmp_path / "run", progress=False)
    argv = ["train", "--resume", "--out", str(tmp_path / "run"), "--total-steps", "100"]
    assert main(argv) == 2
    assert "--total-steps 100 is below the 300 steps the run" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("more", "said"),
    [
        (["--live-port", "-5"], "--live-port applies only with --live"),
        (["--live-every", "3", "--live-rate", "0"], "--live-every, --live-rate apply only with"),
        (["--live", "--live-rate", "0"], "--live-rate must be positive, got 0.0"),
        (["--out", "{tmp}"], "is a folder; --out names the metrics file"),
        (["--mcap", "{tmp}"], "is a folder; --mcap names the log file"),
    ],
)
def test_eval_refuses_options_that_would_be_ignored_or_fail_late(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], more: list[str], said: str
) -> None:
    more = [m.replace("{tmp}", str(tmp_path)) for m in more]
    out = [] if "--out" in more else ["--out", str(tmp_path / "m.json")]
    assert main(["eval", "apf", "--suite", "test-easy", "--episodes", "1", *out, *more]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and said in err[0], err


def test_a_file_in_the_way_of_a_folder_is_said_in_plain_words(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "afile").write_text("")
    assert main(["train", "--total-steps", "10", "--out", str(tmp_path / "afile")]) == 2
    err = capsys.readouterr().err.strip()
    said = "a file is in the way where a folder is to be made (give another path)"
    assert err == f"p3at train: error: {tmp_path / 'afile'}: {said}"
