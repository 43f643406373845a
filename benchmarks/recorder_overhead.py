"""Cost of recording an evaluation against the env step it records, file and live view.

Runs the real ``NavEnv`` (procedural medium worlds, random actions) and times its loop (CPU
time of the process, its server threads included), per step, in four ways, interleaved round by
round (the machine is shared; each figure is the median over the rounds):

- ``bare``: no recorder;
- ``file``: every step to an MCAP file (what ``p3at eval --mcap`` does);
- ``file + live, no client``: the same with a live server nobody is connected to
  (``p3at eval --mcap --live``);
- ``file + live, client``: the same with a WebSocket client on loopback subscribed to every
  channel, receiving what the server sends (per-step topics at its default ``max_rate_hz``).

The overhead is ``t_mode / t_bare - 1`` per round (the median and range over rounds are
printed), and the fastest run of the mode against the fastest bare run (the least disturbed
pair on a shared machine), against the budget of 20 % of an env step. Every file written
is then checked with the ``mcap`` package: chunk and data CRCs, and the index (messages read
through the summary equal those streamed and the statistics).

    .venv/bin/python benchmarks/recorder_overhead.py
    .venv/bin/python benchmarks/recorder_overhead.py --steps 3000 --rounds 5
    .venv/bin/python benchmarks/recorder_overhead.py --one-world
    .venv/bin/python benchmarks/recorder_overhead.py --one-world --base main

With ``--base REV`` every run is a fresh process, of this tree or of revision ``REV``'s (see
``benchmarks/revision.py``), the two alternating within each round, and each revision's
overhead is taken against its own bare runs.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import multiprocessing
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
from mcap.reader import make_reader
from mcap.stream_reader import StreamReader
from performance import add_record_flag, recorded
from revision import HERE, exported, run_in

from p3at_mj.env import NavEnv
from p3at_mj.recording import LiveServer, Recorder

BUDGET = 0.20
MODES = ("bare", "file", "file + live, no client", "file + live, client")


class Client:
    """A WebSocket client in a process of its own (as a viewer is), subscribed to everything."""

    def __init__(self, url: str) -> None:
        ctx = multiprocessing.get_context("spawn")
        self._queue = ctx.Queue()
        self._stop = ctx.Event()
        self._process = ctx.Process(target=_client_main, args=(url, self._queue, self._stop))
        self._process.start()
        if self._queue.get(timeout=60) != "subscribed":
            raise RuntimeError(f"no WebSocket connection to {url}")

    def close(self) -> int:
        """Stop the client; the number of messages it received."""
        self._stop.set()
        received = self._queue.get(timeout=30)
        self._process.join(10)
        return int(received)


def _client_main(url: str, queue: Any, stop: Any) -> None:
    asyncio.run(_client(url, queue, stop))


async def _client(url: str, queue: Any, stop: Any) -> None:
    import websockets

    protocols = ["foxglove.sdk.v1", "foxglove.websocket.v1"]
    received = 0
    async with websockets.connect(url, subprotocols=protocols, proxy=None, close_timeout=1) as ws:
        frame = await ws.recv()
        while not (isinstance(frame, str) and json.loads(frame)["op"] == "advertise"):
            frame = await ws.recv()
        channels = json.loads(frame)["channels"]
        subs = [{"id": i, "channelId": c["id"]} for i, c in enumerate(channels)]
        await ws.send(json.dumps({"op": "subscribe", "subscriptions": subs}))
        queue.put("subscribed")
        while not stop.is_set():
            try:
                frame = await asyncio.wait_for(ws.recv(), 0.2)
            except TimeoutError:
                continue
            received += isinstance(frame, bytes)
    queue.put(received)


def env_loop_us(env: NavEnv, steps: int, rec: Recorder | None, world: Any = None) -> float:
    """CPU microseconds of this process (all its threads) per env step, recording to ``rec``.

    CPU time rather than wall time: on a shared machine the other processes' load lengthens
    wall time by far more than the recorder does. Random actions, 300-step episodes, each in a
    new procedural world, or all in ``world`` (the scene and attachment are then written once).
    """
    rng = np.random.default_rng(0)
    actions = rng.integers(0, env.action_space.n, size=steps).tolist()
    seed, n, total = 0, 0, 0.0
    options = None if world is None else {"world": world}
    env.reset(seed=seed, options=options)
    if rec is not None:
        rec.begin_episode(env.world, seed)
    start = time.process_time()
    for a in actions:
        _, reward, terminated, truncated, info = env.step(a)
        n += 1
        total += reward
        if rec is not None:
            rec.log_step(env.pose, env.ranges, {**info, "action": a, "reward": reward})
        if terminated or truncated or n >= 300:
            if rec is not None:
                rec.end_episode("timeout", steps=n, reward=total)
            seed, n, total = seed + 1, 0, 0.0
            env.reset(seed=seed, options=options)
            if rec is not None:
                rec.begin_episode(env.world, seed)
    elapsed = time.process_time() - start
    return elapsed / steps * 1e6


def run_mode(mode: str, env: NavEnv, steps: int, path: Path, world: Any) -> tuple[float, int]:
    """One timed run of ``mode``; the messages a live client received (0 without one)."""
    if mode == "bare":
        return env_loop_us(env, steps, None, world), 0
    live = LiveServer(port=0) if "live" in mode else None
    client = Client(live.url) if live is not None and mode.endswith(", client") else None
    rec = Recorder.for_env(path, env, {"benchmark": "recorder_overhead"}, live=live)
    try:
        us = env_loop_us(env, steps, rec, world)
    finally:
        received = 0
        if client is not None:
            time.sleep(0.5)  # let the last frames arrive
            received = client.close()
        rec.close()
    return us, received


def check_file(path: Path) -> int:
    """Messages in a log after the CRC and index checks (raises on a failed check)."""
    with path.open("rb") as f:
        streamed = sum(1 for _ in StreamReader(f, validate_crcs=True).records)
    with path.open("rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        indexed = sum(1 for _ in reader.iter_messages(log_time_order=True))
    if summary is None or indexed != summary.statistics.message_count or streamed <= indexed:
        raise RuntimeError(f"{path}: index and data disagree")
    return indexed


_ONE_RUN = """
import sys, tempfile
from pathlib import Path
sys.path.insert(0, "benchmarks")
from recorder_overhead import check_file, env_loop_us, run_mode
from p3at_mj.env import NavEnv
mode, steps, one_world = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1"
env = NavEnv(difficulty="medium")
env_loop_us(env, 200, None)
with tempfile.TemporaryDirectory() as tmp:
    path = Path(tmp) / "run.mcap"
    us, _ = run_mode(mode, env, steps, path, env.world if one_world else None)
    if mode != "bare":
        check_file(path)
env.close()
print(us)
"""


def compare(base: str, steps: int, rounds: int, one_world: bool) -> None:
    """Each mode in this tree and in revision ``base``, fresh processes, alternating."""
    with exported(base) as base_root:
        roots = {"this tree": HERE, base: base_root}
        times = {(rev, m): [] for rev in roots for m in MODES}
        for _ in range(rounds):
            for mode in MODES:
                for rev, root in roots.items():
                    us = run_in(root, _ONE_RUN, mode, steps, int(one_world))
                    times[rev, mode].append(us)
    worlds = "one world" if one_world else "a new world each episode"
    print(f"NavEnv medium ({worlds}), {steps} steps x {rounds} rounds, a process per run,")
    print("CPU us/step (median), overhead: median over rounds against the round's bare run")
    for rev in roots:
        print(f"  {rev}")
        bare = times[rev, "bare"]
        for mode in MODES:
            us = statistics.median(times[rev, mode])
            ratios = [t / b - 1 for t, b in zip(times[rev, mode], bare, strict=True)]
            over = "" if mode == "bare" else f"  overhead {statistics.median(ratios):+6.1%}"
            print(f"    {mode:<24} {us:7.1f}{over}")
    print("  every file passed the mcap CRC and index checks")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=2000, help="env steps per run")
    parser.add_argument("--rounds", type=int, default=5, help="runs of each mode, interleaved")
    parser.add_argument(
        "--one-world", action="store_true", help="every episode in one world (per-step cost only)"
    )
    parser.add_argument("--base", metavar="REV", help="also measure git revision REV")
    add_record_flag(parser)
    args = parser.parse_args()
    if args.base:
        compare(args.base, args.steps, args.rounds, args.one_world)
        return

    env = NavEnv(difficulty="medium")
    env_loop_us(env, 200, None)  # warm up: first worlds, caches
    world = env.world if args.one_world else None
    times: dict[str, list[float]] = {m: [] for m in MODES}
    received = 0
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(args.rounds):
            for m, mode in enumerate(MODES):
                path = Path(tmp) / f"run-{r}-{m}.mcap"
                us, got = run_mode(mode, env, args.steps, path, world)
                times[mode].append(us)
                received = max(received, got)
                if mode != "bare":
                    check_file(path)
        size = (Path(tmp) / "run-0-1.mcap").stat().st_size
    env.close()
    worlds = "one world" if args.one_world else "a new world each episode"
    print(f"NavEnv medium ({worlds}), {args.steps} steps x {args.rounds} rounds,")
    print("CPU us/step (median [range]);")
    print("overhead: median over rounds of the round's time against the round's bare time")
    for mode in MODES:
        us = statistics.median(times[mode])
        spread = f"[{min(times[mode]):.0f}, {max(times[mode]):.0f}]"
        ratios = [t / b - 1 for t, b in zip(times[mode], times["bare"], strict=True)]
        over = ""
        if mode != "bare":
            mid, best = statistics.median(ratios), min(times[mode]) / min(times["bare"]) - 1
            verdict = "within" if mid < BUDGET else "OVER"
            over = (
                f"  overhead {mid:+6.1%} [{min(ratios):+.1%}, {max(ratios):+.1%}],"
                f" fastest/fastest {best:+.1%}: {verdict} {BUDGET:.0%}"
            )
        print(f"  {mode:<24} {us:7.1f} {spread:>14}{over}")
    print(f"  file size {size / args.steps * 1000 / 1024:.1f} KiB per 1000 steps")
    print(f"  live client received up to {received} messages in one run")
    print("  every file passed the mcap CRC and index checks")


if __name__ == "__main__":
    with recorded(__file__):
        main()
