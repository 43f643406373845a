"""The world prefetch helper: the same worlds and trajectories, served from another process."""

from __future__ import annotations

import logging
import multiprocessing
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

from p3at_mj import prefetch
from p3at_mj.env import NavEnv
from p3at_mj.errors import InputError


def wait_until_ready(env: NavEnv) -> None:
    """Block until the helper holds the world of the next reset (so that it is served)."""
    pf = env._prefetcher
    (seed,) = env._peek_seeds(1)
    if pf is None or seed not in pf._wanted:
        return  # nothing asked for since a reseed: the next reset builds its world
    assert pf.wait_ready(seed, timeout=30.0), f"the helper never built world {seed}"


def drive(env: NavEnv, wait: bool) -> list[np.ndarray]:
    """Episodes on procedural worlds, with a reseed and a given world among them."""
    rng = np.random.default_rng(7)
    seen = []
    obs, _ = env.reset(seed=3)
    for episode in range(8):
        seen.append(np.concatenate([obs, np.asarray(env.model.geom_size).ravel()]))
        for _ in range(25):
            obs, _, term, _, _ = env.step(int(rng.integers(5)))
            seen.append(obs)
            if term:
                break
        if wait:
            wait_until_ready(env)
        if episode == 2:
            obs, _ = env.reset(seed=11)  # not the seed asked for: built here
        elif episode == 4:
            obs, _ = env.reset(options={"world": env.world})  # draws no seed
        else:
            obs, _ = env.reset()
        seen.append(np.asarray([float(env.world.seed)]))
    return seen


def test_prefetched_worlds_give_the_same_trajectories() -> None:
    plain = NavEnv()
    helped = NavEnv(prefetch_worlds=2)
    try:
        a, b = drive(plain, wait=False), drive(helped, wait=True)
        assert helped._prefetcher is not None and helped._prefetcher.served >= 3
        assert plain._prefetcher is None
        assert len(a) == len(b)
        for x, y in zip(a, b, strict=True):
            np.testing.assert_array_equal(x, y)
    finally:
        plain.close()
        helped.close()


def child_pids() -> set[int]:
    """The processes whose parent is this one (from /proc: any kind of child, not only
    multiprocessing's)."""
    me, children = os.getpid(), set()
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except OSError:  # gone meanwhile
            continue
        if int(fields[1]) == me:
            children.add(int(stat.parent.name))
    return children


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads /proc")
def test_the_default_env_starts_no_process() -> None:
    """``gym.make`` with no arguments, unseeded resets included, stays in this process; the
    same check sees the helper of an env that opts in."""
    before = child_pids()
    env = gym.make("P3AT-Nav-v1")
    rng = np.random.default_rng(0)
    try:
        env.reset(seed=0)
        for _ in range(4):
            env.reset()
            for _ in range(20):
                _, _, term, trunc, _ = env.step(int(rng.integers(5)))
                if term or trunc:
                    break
        assert env.unwrapped._prefetcher is None
        assert child_pids() - before == set()
        assert not multiprocessing.active_children()
    finally:
        env.close()
    helped = NavEnv(prefetch_worlds=2)
    try:
        helped.reset()
        assert helped._prefetcher is not None
        assert helped._prefetcher._process.pid in child_pids() - before
    finally:
        helped.close()


def test_close_stops_the_helper() -> None:
    env = NavEnv(prefetch_worlds=8)
    env.reset(seed=0)
    assert env._prefetcher is None  # a client that reseeds every reset never starts one
    env.reset()
    pf = env._prefetcher
    assert pf is not None and pf._process is not None
    process = pf._process
    env.close()
    assert process.poll() is not None and env._prefetcher is None


def test_a_dead_helper_warns_and_the_env_goes_on(caplog: pytest.LogCaptureFixture) -> None:
    env, plain = NavEnv(prefetch_worlds=8), NavEnv()
    try:
        env.reset(seed=0)
        plain.reset(seed=0)
        np.testing.assert_array_equal(env.reset()[0], plain.reset()[0])
        assert env._prefetcher is not None and env._prefetcher._process is not None
        env._prefetcher._process.kill()
        env._prefetcher._process.wait()
        with caplog.at_level(logging.WARNING, logger="p3at_mj.prefetch"):
            for _ in range(3):
                obs, _ = env.reset()
                np.testing.assert_array_equal(obs, plain.reset()[0])
        assert env._prefetcher.failed
        assert "worlds are built at reset from now on" in caplog.text
        assert len([r for r in caplog.records if r.name == "p3at_mj.prefetch"]) == 1
    finally:
        env.close()
        plain.close()


def test_a_helper_that_cannot_start_warns(
    monkeypatch: pytest.MonkeyPatch, caplog: pytest.LogCaptureFixture
) -> None:
    monkeypatch.setattr(prefetch.sys, "executable", "/nonexistent/python")
    env = NavEnv(prefetch_worlds=8)
    with caplog.at_level(logging.WARNING, logger="p3at_mj.prefetch"):
        env.reset(seed=0)
        env.reset()
        env.reset()
    assert "cannot start" in caplog.text and env._prefetcher is not None
    assert env._prefetcher.failed
    env.close()


def test_no_helper_without_procedural_worlds_or_with_noise() -> None:
    for env in (
        NavEnv(world="test-easy", prefetch_worlds=8),
        NavEnv(range_noise=0.01, prefetch_worlds=8),
    ):
        env.reset(seed=0)
        env.reset()
        assert env._prefetcher is None
        env.close()
    with pytest.raises(InputError, match="prefetch_worlds"):
        NavEnv(prefetch_worlds=-1)


def test_an_unguarded_script_is_not_run_again(tmp_path: Path) -> None:
    """The helper is a fresh interpreter: a client script without a main guard runs once; an
    env left open is cleaned up at exit without a warning."""
    script = tmp_path / "client.py"
    script.write_text(
        textwrap.dedent(
            """
            import gymnasium as gym
            import p3at_mj
            print("client ran", flush=True)
            env = gym.make("P3AT-Nav-v1", prefetch_worlds=8)
            env.reset(seed=0)
            env.action_space.seed(0)  # episodes that end: an unseeded reset starts the helper
            for _ in range(300):
                _, _, term, trunc, _ = env.step(env.action_space.sample())
                if term or trunc:
                    env.reset()
            print("served", env.unwrapped._prefetcher.served, flush=True)
            # not closed: the helper is stopped at exit, without a word
            """
        )
    )
    done = subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True, timeout=120, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.count("client ran") == 1
    assert "Traceback" not in done.stderr and "prefetch" not in done.stderr, done.stderr


@pytest.mark.timeout(120)
def test_a_helper_that_is_not_waited_for_and_its_start_hook(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    from p3at_mj.worlds import config_for, generate

    class Noted(prefetch.WorldPrefetcher):
        pids: list[int] = []  # noqa: RUF012

        def started(self, pid: int) -> None:
            self.pids.append(pid)

    pf = Noted(config_for("easy"), wait_s=0.0)
    try:
        pf.want([41])
        assert Noted.pids == [pf._process.pid]  # the hook hears of the helper once it runs
        assert pf.wait_ready(41, timeout=60.0)
        world, model = pf.take(41)
        assert world == generate("easy", 41, analyse=False)
        assert model.ngeom > 0
        # a world said to be in the making: a waiting client would wait for it (here until the
        # test's timeout), one with wait_s=0 builds it itself
        monkeypatch.setattr(prefetch, "WAIT_LIMIT_S", 1000.0)
        with pf._lock:
            pf._building = 99
        assert pf.take(99) is None
        pf.want([42])
        assert Noted.pids == [pf._process.pid]  # started once
    finally:
        pf.close()
