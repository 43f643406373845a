"""The wheel works outside the checkout: built, installed in a fresh venv, run from another folder.

The fresh venv gets the wheel itself (not editable, no dependencies); its dependencies (torch,
mujoco, ...) come from this environment's site-packages through a ``.pth`` line, so the test reads
no package index. A path added by a ``.pth`` file is not scanned for further ``.pth`` files, so
this environment's editable install of the checkout stays out of the fresh venv.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import sysconfig
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

pytestmark = [pytest.mark.slow, pytest.mark.timeout(600)]


def run(cmd: list[str], cwd: Path, env: dict[str, str] | None = None) -> str:
    done = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, check=False)
    assert done.returncode == 0, f"{cmd} failed:\n{done.stdout}\n{done.stderr}"
    return done.stdout


def source_copy(dest: Path) -> Path:
    """The checkout's files as git sees them (tracked or new, not ignored), without build debris."""
    listed = subprocess.run(
        ["git", "ls-files", "-co", "--exclude-standard", "-z"],
        cwd=ROOT,
        capture_output=True,
        check=False,
    )
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    for name in listed.stdout.decode().split("\0"):
        if name and (ROOT / name).is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / name, dest / name)
    return dest


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    src = source_copy(tmp_path_factory.mktemp("src"))
    out = tmp_path_factory.mktemp("dist")
    pip = [sys.executable, "-m", "pip"]
    run([*pip, "wheel", "--no-deps", "--no-build-isolation", "--quiet", "-w", str(out), "."], src)
    (whl,) = out.glob("p3at_mj-*.whl")
    return whl


@pytest.fixture(scope="module")
def venv(wheel: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("venv")
    run([sys.executable, "-m", "venv", "--without-pip", str(root)], root)
    python = root / "bin" / "python"
    pip = [sys.executable, "-m", "pip", "--python", str(python)]
    run([*pip, "install", "--no-deps", "--no-index", "--quiet", str(wheel)], root)
    site = run([str(python), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"], root)
    deps = sysconfig.get_path("purelib")
    (Path(site.strip()) / "zz_p3at_test_deps.pth").write_text(deps + "\n")
    return root


def test_the_wheel_holds_the_assets_and_no_bare_train_package(wheel: Path) -> None:
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names}
    assert tops == {"p3at_mj", "p3at_mj_train", f"{wheel.name.split('-py3')[0]}.dist-info"}
    assert "p3at_mj/assets/p3at.xml" in names and "p3at_mj/assets/scene.xml" in names
    assert "p3at_mj/assets/worlds/test-medium/suite.json" in names
    assert "p3at_mj_train/loop.py" in names
    info = f"{wheel.name.split('-py3')[0]}.dist-info"
    licence = zipfile.ZipFile(wheel).read(f"{info}/licenses/LICENSE").decode()
    assert licence == (ROOT / "LICENSE").read_text() and "Apache License" in licence
    metadata = zipfile.ZipFile(wheel).read(f"{info}/METADATA").decode()
    assert "License-Expression: Apache-2.0" in metadata.splitlines()
    # every package of the source tree is in the wheel
    packages = {str(p.parent.relative_to(ROOT)) for p in (ROOT / "p3at_mj").rglob("__init__.py")}
    assert all(f"{p}/__init__.py" in names for p in packages), packages
    learning = {p.parent.relative_to(ROOT / "train") for p in (ROOT / "train").rglob("__init__.py")}
    assert all(str("p3at_mj_train" / p / "__init__.py") in names for p in learning), learning


def test_installed_wheel_runs_from_another_folder(venv: Path, tmp_path: Path) -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env.get('PATH', '')}"
    python, p3at = str(venv / "bin" / "python"), str(venv / "bin" / "p3at")
    probe = (
        "import json, importlib.util, gymnasium as gym, p3at_mj, p3at_mj_train\n"
        "env = gym.make('P3AT-Nav-v1')\n"
        "obs, _ = env.reset(seed=0)\n"
        "print(json.dumps({'pkg': p3at_mj.__file__, 'train': p3at_mj_train.__file__,\n"
        "  'assets': str(p3at_mj.ASSETS_DIR), 'obs': len(obs),\n"
        "  'bare_train': importlib.util.find_spec('train') is not None}))\n"
    )
    seen = json.loads(run([python, "-c", probe], tmp_path, env))
    site = str(venv)
    assert seen["pkg"].startswith(site) and seen["train"].startswith(site)
    assert seen["assets"].startswith(site) and seen["obs"] > 0
    assert not seen["bare_train"]

    run([p3at, "worlds", "generate", "--suite", "w", "--count", "2", "--seed", "3"], tmp_path, env)
    assert len(json.loads((tmp_path / "logs" / "worlds" / "w" / "suite.json").read_text())) > 0
    short = ["--total-steps", "200", "--learning-starts", "50", "--world-pool", "2"]
    run(
        [p3at, "train", *short, "--record-every", "0", "--no-progress", "--out", "run"],
        tmp_path,
        env,
    )
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["steps"] >= 200 and (tmp_path / "run" / "last.pt").is_file()
    version = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]
    assert summary["versions"]["p3at-mj"] == version
    for command in ([p3at], [python, "-m", "p3at_mj"]):
        assert run([*command, "--version"], tmp_path, env).strip() == f"p3at-mj {version}"


def test_installed_wheel_evaluates_a_policy_module_from_its_folder(
    venv: Path, tmp_path: Path
) -> None:
    from test_policy import docs_example

    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    (tmp_path / "my_policy.py").write_text(docs_example())
    p3at = str(venv / "bin" / "p3at")
    argv = ["eval", "my_policy:make_policy", "--suite", "test-easy", "--episodes", "2"]
    run([p3at, *argv], tmp_path, env)
    metrics = json.loads(
        (tmp_path / "logs" / "my_policy-make_policy-test-easy" / "metrics.json").read_text()
    )
    assert metrics["episodes"] == 2
    probe = (
        "import gymnasium as gym, p3at_mj\n"
        "print(gym.make('P3AT-NavContinuous-v1').reset(seed=0)[0].shape)"
    )
    assert run([str(venv / "bin" / "python"), "-c", probe], tmp_path, env).strip() == "(11,)"


def test_installed_wheel_evaluates_the_committed_checkpoints(venv: Path, tmp_path: Path) -> None:
    folder = ROOT / "docs" / "bench-methods" / "checkpoints"
    index = json.loads((folder / "checkpoints.json").read_text())
    files = {c["method"]: c["file"] for c in index["checkpoints"]}
    assert {"improved", "sb3-ppo", "sb3-sac"} <= set(files)  # a preset and both SB3 tracks
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    p3at = str(venv / "bin" / "p3at")
    for method in ("improved", "sb3-ppo", "sb3-sac"):
        out = tmp_path / f"{method}.json"
        checkpoint = str(folder / files[method])
        argv = ["eval", checkpoint, "--suite", "test-easy", "--episodes", "2", "--out", str(out)]
        run([p3at, *argv], tmp_path, env)
        assert json.loads(out.read_text())["episodes"] == 2
