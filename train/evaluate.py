"""Greedy evaluation of a trained policy (or a planner baseline) on a world suite.

``p3at eval RUN_OR_CHECKPOINT --suite DIR --episodes K`` loads a run's ``best.pt`` (or the given
checkpoint), drives ``K`` episodes round-robin over the suite's worlds with the greedy policy and
writes ``metrics.json``: success, collision and timeout rates, path length, turning points, SPL
against each world's A* reference length and time to goal, per world and aggregated with 95%
bootstrap confidence intervals, and where it came from (:mod:`p3at_mj_train.provenance`).
:func:`eval_output` names the file so that no evaluation replaces another.
``p3at eval apf --suite DIR`` (or ``dwa``, ``apf-best``, ``dwa-best``) runs a planner through the
same code. The training loop's validation uses :func:`run_episode` too.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import gymnasium as gym
import numpy as np
import torch
from numpy.typing import NDArray

from p3at_mj import trajectory
from p3at_mj.env import NavEnv
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.files import write_error, write_json
from p3at_mj.recording import LiveServer, Recorder
from p3at_mj.recording.checked import WRITE_FAILURES, CheckedRecorder
from p3at_mj.scene import ModelCache
from p3at_mj.worlds.world import World
from p3at_mj_train.barn import barn_score
from p3at_mj_train.baselines import baseline_config, baseline_env, baseline_policy, is_baseline
from p3at_mj_train.checkpoint import Checkpoint, load_checkpoint
from p3at_mj_train.config import DEFAULT_PRESET, TrainConfig
from p3at_mj_train.envs import make_env, nav_of
from p3at_mj_train.network import NumpyPolicy, QNetwork
from p3at_mj_train.provenance import provenance
from p3at_mj_train.stats import bootstrap_ci
from p3at_mj_train.suites import suite_worlds

log = logging.getLogger(__name__)

EVALUATION_LOG = "the evaluation log"
"""What a failed write of ``p3at eval --mcap``'s file names."""

Policy = Callable[[NDArray[np.float32], gym.Env], int]
"""A policy: ``(observation, env) -> action``; the env gives access to the robot's state."""

OUTCOMES: tuple[str, ...] = ("success", "collision", "timeout")
"""How an episode can end."""


@dataclass
class Episode:
    """What one episode produced.

    Attributes:
        world_id: The world it ran in.
        outcome: ``success``, ``collision`` or ``timeout``.
        steps: Decisions taken.
        reward: Sum of the eq. 5 rewards (unshaped, unscaled).
        path_length: Length of the driven path (m).
        reference_length: Length of the world's A* reference path (m).
        turning_points: Turning points of the driven path
            (:func:`p3at_mj.trajectory.turning_points`).
        spl: Success weighted by path length.
        time_to_goal: Simulated seconds to the goal; None unless successful.
        barn_score: The BARN score (:func:`~p3at_mj_train.barn.barn_score`) against the top
            speed of the action set; 0 unless successful.
    """

    world_id: str
    outcome: str
    steps: int
    reward: float
    path_length: float
    reference_length: float
    turning_points: int
    spl: float
    time_to_goal: float | None
    barn_score: float = 0.0

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return dict(self.__dict__)


class EpisodeRecorder(Protocol):
    """What :func:`run_episode` logs an episode to: a :class:`~p3at_mj.recording.Recorder`."""

    def begin_episode(self, world: World, episode: int) -> object:
        """Start episode ``episode`` in ``world``."""

    def log_step(self, pose: Any, ranges: Any, step_info: Mapping[str, Any]) -> object:
        """Log one step."""

    def end_episode(self, outcome: str, steps: int, reward: float) -> object:
        """End the episode."""


def run_episode(
    env: gym.Env,
    policy: Policy,
    seed: int,
    world: World | None = None,
    recorder: EpisodeRecorder | None = None,
    episode: int = 0,
    stop: Callable[[], bool] | None = None,
) -> Episode | None:
    """Drive one episode with ``policy``.

    Args:
        env: An env from :func:`p3at_mj_train.envs.make_env`.
        policy: The policy.
        seed: Reset seed.
        world: A :class:`~p3at_mj.worlds.World` to drive in (``reset`` option), or None.
        recorder: A :class:`p3at_mj.recording.Recorder` (or a view of one) to log the episode
            to, or None.
        episode: Episode number for the recorder.
        stop: Polled every step; when it returns True the episode is abandoned.

    Returns:
        The episode's results, or None when ``stop`` ended it early.
    """
    nav = nav_of(env)
    obs, _ = env.reset(seed=seed, options={"world": world} if world is not None else None)
    if recorder is not None:
        recorder.begin_episode(nav.world, episode)
    total, steps = 0.0, 0
    info: dict[str, Any] = {}
    while True:
        action = policy(obs, env)
        obs, reward, terminated, truncated, info = env.step(action)
        steps += 1
        total += float(info["apf"]["env_reward"]) if "apf" in info else float(reward)
        if recorder is not None:  # a command's (v, omega) is in info: "action" is an index
            shown = {"action": action} if isinstance(action, int | np.integer) else {}
            recorder.log_step(nav.pose, nav.ranges, {**info, **shown, "reward": reward})
        if terminated or truncated:
            break
        if stop is not None and stop():
            return None
    episode_result = episode_of(nav, info, steps, total)
    if recorder is not None:
        recorder.end_episode(episode_result.outcome, steps, total)
    return episode_result


def outcome_of(info: Mapping[str, Any]) -> str:
    """``success``, ``collision`` or ``timeout``: how an episode ended, from its last ``info``."""
    if info.get("is_success", False):
        return "success"
    return "collision" if info.get("collision") else "timeout"


def episode_of(nav: NavEnv, info: Mapping[str, Any], steps: int, total: float) -> Episode:
    """The :class:`Episode` of an env whose episode just ended.

    Args:
        nav: The env, at its last step.
        info: The last step's info.
        steps: Decisions taken.
        total: Sum of the eq. 5 rewards.
    """
    outcome = outcome_of(info)
    success = outcome == "success"
    length = float(nav.path_length)
    reference = float(nav.world.reference_length)
    time_to_goal = steps * float(nav.dt) if success else None
    top_speed = float(np.max(nav.action_speeds))
    return Episode(
        world_id=str(nav.world.id),
        outcome=outcome,
        steps=steps,
        reward=total,
        path_length=length,
        reference_length=reference,
        turning_points=int(trajectory.turning_points(nav.path)),
        spl=trajectory.spl(success, length, reference),
        time_to_goal=time_to_goal,
        barn_score=barn_score(success, time_to_goal, reference, top_speed),
    )


def evaluate(
    env: gym.Env,
    policy: Policy,
    worlds: Sequence[World],
    episodes: int,
    seed: int = 0,
    recorder: EpisodeRecorder | None = None,
    stop: Callable[[], bool] | None = None,
) -> list[Episode] | None:
    """Run ``episodes`` episodes round-robin over ``worlds``.

    Args:
        env: An env from :func:`p3at_mj_train.envs.make_env`.
        policy: The policy.
        worlds: The worlds, in order.
        episodes: Number of episodes.
        seed: Reset seed of the first episode (episode ``i`` uses ``seed + i``).
        recorder: Optional recorder of every episode.
        stop: Polled every step; when it returns True the evaluation is abandoned.

    Returns:
        One :class:`Episode` per episode, or None when stopped.
    """
    results = []
    for i in range(episodes):
        ep = run_episode(env, policy, seed + i, worlds[i % len(worlds)], recorder, i, stop)
        if ep is None:
            return None
        results.append(ep)
    return results


BatchPolicy = Callable[[NDArray[np.float32]], Any]
"""A policy over a batch: observations ``(n, obs_dim)`` -> ``n`` actions, one per row."""


def evaluate_batched(
    envs: Sequence[gym.Env],
    policy: BatchPolicy,
    worlds: Sequence[World],
    seed: int = 0,
    stop: Callable[[], bool] | None = None,
    first: int = 0,
    action: Callable[[Any], Any] = int,
) -> list[Episode] | None:
    """Episodes ``first .. first + len(envs) - 1``, stepped together, one env each.

    Episode ``k`` drives world ``k`` (round-robin over ``worlds``) from reset seed ``seed + k``, as
    in :func:`evaluate`, so the episodes are the ones :func:`evaluate` drives one after another;
    each step asks ``policy`` once for the actions of every episode still running.

    Args:
        envs: One env per episode (:func:`p3at_mj_train.envs.make_env`, or ``gymnasium.make``).
        policy: The batched policy.
        worlds: The worlds, in order.
        seed: Reset seed of episode 0.
        stop: Polled every step; when it returns True the evaluation is abandoned.
        first: The index of the first env's episode.
        action: Turns one row of the policy's answer into the env's action (checks it, say).

    Returns:
        One :class:`Episode` per env, in order; None when stopped.
    """
    episodes = [first + i for i in range(len(envs))]
    obs = [
        env.reset(seed=seed + k, options={"world": worlds[k % len(worlds)]})[0]
        for env, k in zip(envs, episodes, strict=True)
    ]
    steps = [0] * len(envs)
    totals = [0.0] * len(envs)
    results: list[Episode | None] = [None] * len(envs)
    running = list(range(len(envs)))
    while running:
        if stop is not None and stop():
            return None
        answer = policy(np.stack([obs[i] for i in running]))
        still = []
        for i, row in zip(running, answer, strict=True):
            obs[i], reward, terminated, truncated, info = envs[i].step(action(row))
            steps[i] += 1
            totals[i] += float(info["apf"]["env_reward"]) if "apf" in info else float(reward)
            if terminated or truncated:
                results[i] = episode_of(nav_of(envs[i]), info, steps[i], totals[i])
            else:
                still.append(i)
        running = still
    return [r for r in results if r is not None]


def _stat(values: Sequence[float], rng: np.random.Generator | None) -> dict[str, Any]:
    out: dict[str, Any] = {
        "mean": float(np.mean(values)) if len(values) else None,
        "n": len(values),
    }
    if rng is not None and len(values):
        out["ci95"] = list(bootstrap_ci(values, rng, statistic="mean"))
    return out


def summarize(results: Sequence[Episode], seed: int = 0) -> dict[str, Any]:
    """Aggregate episodes into rates and means, per world and overall.

    Rates (success, collision, timeout) and SPL are over all episodes; path length, turning points
    and time to goal over successful episodes only (a crash's path is not a plan).

    Args:
        results: The episodes.
        seed: Seed of the bootstrap.

    Returns:
        ``{"aggregate": {...}, "per_world": {world_id: {...}}}``; aggregate statistics carry
        ``ci95``.
    """
    rng = np.random.default_rng(seed)

    def block(eps: Sequence[Episode], boot: np.random.Generator | None) -> dict[str, Any]:
        ok = [e for e in eps if e.outcome == "success"]
        out: dict[str, Any] = {
            f"{o}_rate": _stat([float(e.outcome == o) for e in eps], boot) for o in OUTCOMES
        }
        out["spl"] = _stat([e.spl for e in eps], boot)
        out["barn_score"] = _stat([e.barn_score for e in eps], boot)
        out["reward"] = _stat([e.reward for e in eps], boot)
        out["path_length"] = _stat([e.path_length for e in ok], boot)
        out["turning_points"] = _stat([float(e.turning_points) for e in ok], boot)
        out["time_to_goal"] = _stat([float(e.time_to_goal or 0.0) for e in ok], boot)
        out["episodes"] = len(eps)
        return out

    per_world: dict[str, list[Episode]] = {}
    for e in results:
        per_world.setdefault(e.world_id, []).append(e)
    return {
        "aggregate": block(results, rng),
        "per_world": {wid: block(eps, None) for wid, eps in per_world.items()},
    }


def q_policy(checkpoint: dict[str, Any]) -> tuple[TrainConfig, Policy]:
    """The greedy policy of a checkpoint (``best.pt`` or ``last.pt``).

    Args:
        checkpoint: The loaded checkpoint.

    Returns:
        The run's configuration and its greedy policy.
    """
    ckpt = Checkpoint.from_dict(checkpoint)
    cfg = ckpt.config
    net = QNetwork(ckpt.obs_dim, ckpt.n_actions, cfg.hidden, cfg.dueling)
    with torch.no_grad():
        net.load_state_dict(ckpt.q_state())
    numpy_policy = NumpyPolicy(net)

    def policy(obs: NDArray[np.float32], env: gym.Env) -> int:
        return int(np.argmax(numpy_policy.q_values(obs)))

    return cfg, policy


def resolve_checkpoint(target: str) -> Path:
    """The checkpoint file a ``p3at eval`` target names: a run directory's ``best.pt`` or a file.

    Raises:
        InputError: When neither a run directory with a checkpoint nor a file exists there.
    """
    path = Path(target)
    if path.is_dir():
        for name in ("best.pt", "last.pt"):
            if (path / name).is_file():
                return path / name
        raise InputError(f"run directory {target!r} holds no best.pt or last.pt")
    if path.is_file():
        return path
    raise InputError(f"no run directory or checkpoint at {target!r}")


def eval_output(
    target: str,
    suite: str,
    preset: str = DEFAULT_PRESET,
    overrides: Mapping[str, str] | None = None,
    out: str | None = None,
    force: bool = False,
) -> Path:
    """Where ``p3at eval`` writes its metrics, refused when an earlier output is there.

    The default name holds what tells two evaluations apart, so none replaces another:
    ``RUN/eval-<suite>/metrics.json`` for a run directory or its ``best.pt``,
    ``RUN/eval-<checkpoint>-<suite>/metrics.json`` for another checkpoint file, and
    ``logs/<planner>[-<preset>][-<field>-<value>...]-<suite>/metrics.json`` for a planner (the
    preset when not the default, each configuration flag given).

    Args:
        target: What ``p3at eval`` evaluates: a run directory, a checkpoint file or a planner.
        suite: The suite directory or shipped suite name.
        preset: With a planner: the preset its env comes from.
        overrides: With a planner: the configuration flags given, field -> its text.
        out: The file asked for with ``--out``, or None for the default name.
        force: Replace an existing file.

    Returns:
        The metrics file.

    Raises:
        InputError: The file exists and ``force`` is off.
    """
    suite_name = Path(suite).name
    if out is not None:
        path = Path(out)
    elif is_baseline(target):
        parts = [target] + ([preset] if preset != DEFAULT_PRESET else [])
        for name, text in sorted((overrides or {}).items()):
            parts += [name.replace("_", "-"), text]
        label = re.sub(r"[^A-Za-z0-9._-]+", "_", "-".join([*parts, suite_name]))
        path = Path("logs") / label / "metrics.json"
    else:
        ckpt = resolve_checkpoint(target)
        named = Path(target).is_file() and ckpt.name != "best.pt"
        folder = f"eval-{ckpt.stem}-{suite_name}" if named else f"eval-{suite_name}"
        path = ckpt.parent / folder / "metrics.json"
    if path.is_dir():
        raise InputError(f"--out {path} is a folder; --out names the metrics file (a .json)")
    if path.exists() and not force:
        raise InputError(
            f"{path} holds an earlier evaluation; pass --force to replace it, or --out FILE"
        )
    return path


Evaluation = Callable[[Sequence[World], int, int, EpisodeRecorder | None], list[Episode]]
"""How a target drives its episodes: ``(worlds, episodes, seed, recorder) -> episodes``."""


@dataclass
class Target:
    """What ``p3at eval`` evaluates, loaded: the env it drives in and its policy.

    Attributes:
        env: The env (its worlds the suite's).
        policy: The policy.
        source: What it came from (a checkpoint path, a planner's name), as the metrics say.
        config: The configuration written into the metrics (the env's settings).
        evaluation: How its episodes are driven; None: one after another with :func:`evaluate`.
    """

    env: gym.Env
    policy: Policy
    source: str
    config: dict[str, Any]
    evaluation: Evaluation | None = None

    def evaluate(
        self,
        worlds: Sequence[World],
        episodes: int,
        seed: int,
        recorder: EpisodeRecorder | None,
    ) -> list[Episode]:
        """Drive ``episodes`` episodes round-robin over ``worlds`` (see :func:`evaluate`)."""
        if self.evaluation is not None:
            return self.evaluation(worlds, episodes, seed, recorder)
        results = evaluate(self.env, self.policy, worlds, episodes, seed, recorder)
        assert results is not None  # no stop
        return results


def load_target(
    target: str,
    worlds: Sequence[World],
    apf_config: TrainConfig | None = None,
    models: ModelCache | None = None,
) -> Target:
    """A run, a checkpoint or a planner, with the env it drives in over ``worlds``.

    Args:
        target: A run directory (its ``best.pt``), a checkpoint file, or a baseline.
        worlds: The suite's worlds.
        apf_config: For a baseline: the configuration whose env it drives in (see
            :func:`run_eval`).
        models: Where the env keeps its compiled worlds (``make_env``'s ``models``).

    Returns:
        The loaded target.
    """
    if is_baseline(target):
        cfg = baseline_config(target, apf_config or TrainConfig())
        env = baseline_env(target, cfg, list(worlds), models)
        return Target(env, baseline_policy(target, env), target, cfg.to_dict())
    ckpt_path = resolve_checkpoint(target)
    checkpoint = load_checkpoint(ckpt_path)
    cfg, policy = q_policy(checkpoint)
    env = make_env(cfg, list(worlds), models=models)
    seen = int(np.prod(env.observation_space.shape or ()))
    if seen != int(checkpoint["obs_dim"]):
        env.close()
        raise FileFormatError(
            ckpt_path,
            "obs_dim",
            checkpoint["obs_dim"],
            f"its configuration's env gives the agent {seen} numbers per observation "
            f"(history {cfg.history}, map_rays {cfg.map_rays}): the network was trained on others",
        )
    return Target(env, policy, str(ckpt_path), cfg.to_dict())


def run_eval(
    target: str,
    suite: str,
    episodes: int | None = None,
    mcap: str | None = None,
    out: str | None = None,
    seed: int = 0,
    apf_config: TrainConfig | None = None,
    live: LiveServer | None = None,
    load: Callable[[list[World]], Target] | None = None,
    time_origin_ns: int | None = None,
) -> dict[str, Any]:
    """``p3at eval``: evaluate a run, a checkpoint or ``apf`` on a suite and write metrics.json.

    Args:
        target: A run directory (its ``best.pt``), a checkpoint file, or a baseline
            (:data:`~p3at_mj_train.baselines.BASELINES`: ``apf``, ``apf-best``, ``dwa``,
            ``dwa-best``).
        suite: The suite directory or shipped suite name.
        episodes: Number of episodes (default: one per world).
        mcap: Write every episode to this MCAP file.
        out: Where to write the metrics, replaced if there (default: :func:`eval_output`'s
            name with the default preset).
        seed: Reset seed of the first episode and of the bootstrap.
        apf_config: For a baseline: the configuration whose env the planner drives in (control
            period, speed, episode length; a ``-best`` baseline changes the period); the default
            preset's when None.
        live: A :class:`p3at_mj.recording.LiveServer` to show the episodes on, or None.
        load: Loads another kind of target on the suite's worlds (a user's policy,
            :mod:`p3at_mj_train.policy`); :func:`load_target` when None.
        time_origin_ns: The recording's log time of simulated time 0 (``None``: the wall clock
            at the start; 0: simulated time).

    Returns:
        The metrics written.
    """
    worlds, n = suite_worlds(suite, episodes)
    loaded = load(worlds) if load is not None else load_target(target, worlds, apf_config)
    env, source = loaded.env, loaded.source
    meta = {"policy": source, "suite": suite}
    path = Path(out) if out else eval_output(target, suite, force=True)
    recorder = _open_recorder(mcap, env, meta, live, time_origin_ns) if mcap or live else None
    try:
        results = loaded.evaluate(worlds, n, seed, recorder)
    except KeyboardInterrupt:
        kept = f"; {mcap} holds the episodes driven so far" if mcap else ""
        log.warning("evaluation stopped part-way: %s not written%s", path, kept)
        raise
    finally:
        if recorder is not None:
            recorder.close()
        env.close()
    metrics = {
        "policy": source,
        "suite": suite,
        "episodes": n,
        "seed": seed,
        "config": loaded.config,
        "provenance": provenance(),
        **summarize(results, seed),
        "episode_results": [e.to_dict() for e in results],
    }
    path.parent.mkdir(parents=True, exist_ok=True)
    write_json(path, metrics, "the evaluation's metrics")
    agg = metrics["aggregate"]
    log.info(
        "%s on %s: success %.1f%% [%.1f, %.1f], collision %.1f%%, timeout %.1f%%, SPL %.3f -> %s",
        source,
        suite,
        100 * agg["success_rate"]["mean"],
        100 * agg["success_rate"]["ci95"][0],
        100 * agg["success_rate"]["ci95"][1],
        100 * agg["collision_rate"]["mean"],
        100 * agg["timeout_rate"]["mean"],
        agg["spl"]["mean"],
        path,
    )
    return metrics


def _open_recorder(
    path: str | None,
    env: gym.Env,
    metadata: dict[str, Any],
    live: LiveServer | None,
    time_origin_ns: int | None,
) -> Recorder | CheckedRecorder:
    """The evaluation log for ``env``'s robot: the file and/or the live view.

    A file's failed writes are one :class:`~p3at_mj.errors.WriteError` naming it
    (:class:`~p3at_mj.recording.checked.CheckedRecorder`).
    """
    meta = {k: str(v) for k, v in metadata.items()}
    file = None if path is None else Path(path)
    try:
        recorder = Recorder.for_env(file, env, meta, live=live, time_origin_ns=time_origin_ns)
    except WRITE_FAILURES as exc:
        if file is None:
            raise
        raise write_error(file, EVALUATION_LOG, exc) from None
    return recorder if file is None else CheckedRecorder(recorder, file, EVALUATION_LOG)
