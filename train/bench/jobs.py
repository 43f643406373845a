"""The benchmark's jobs: what one job is, and the plan of every job of a benchmark.

One *job* trains one preset with one seed and evaluates its ``best.pt`` on every test suite and in
the ``paper`` world (:mod:`p3at_mj_train.bench.stages` runs it); a method's job
(:mod:`p3at_mj_train.methods`: an SB3 algorithm, a user's training function) trains that method
instead and evaluates what it returns; a planner job (APF, DWA) only evaluates. :func:`plan_jobs`
turns the presets, methods, seeds and suites of ``p3at bench`` into the jobs, in a fixed order;
:func:`job_done` and :func:`check_finished_match` tell which of them a repeated command can skip.

Job directory ``OUT/runs/<preset>-s<seed>/`` (``<method>-s<seed>`` for a method, ``OUT/runs/apf/``
for the planner)::

    job.json      the job: preset, seed, configuration, suites (written first)
    job.log       everything the job logged
    run/          the training run (p3at_mj_train.loop: summary.json, curves.csv, best.pt, ...)
    eval/<suite>.json   metrics of best.pt on each suite (p3at_mj_train.evaluate.run_eval)
    eval-last/<suite>.json   metrics of last.pt, the network at the end of training, likewise
    paper.json    the greedy episode in the paper world: metrics and the driven path
    robustness.json, .md, .png   with --perturb: the robustness sweep of the evaluated policy
                  (p3at_mj_train.robustness.run_sweep)
    done.json     the finish marker: wall time and steps per second
    error.json    only for a failed job: the error and its traceback
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from p3at_mj.errors import InputError, P3atError
from p3at_mj.worlds.io import SUITE_FILE, load_worlds, resolve_suite
from p3at_mj_train.baselines import BASELINES
from p3at_mj_train.config import (
    PRESETS,
    TrainConfig,
    field_names,
    get_preset,
    parse_value,
)
from p3at_mj_train.methods import resolve_method
from p3at_mj_train.suites import suite_worlds

DEFAULT_PRESETS = ("paper-classic", "paper-improved")
"""The presets compared by default: Table 1 without and with APF shaping."""

DEFAULT_SEEDS = 30
"""Seeds per preset by default, chosen from the power table of docs/benchmark.md (Protocol;
``benchmarks/power.py``): the fewest of 5, 10, ..., 30 seeds whose test of the primary metric has
80% power against the paper's effect at the per-seed spread of the committed ``classic`` and
``improved`` runs."""

DEFAULT_TOTAL_STEPS = 200_000
"""Training steps per job by default (docs/benchmark.md, Budget, says how long the default
benchmark takes)."""

DEFAULT_SUITES = ("bench-easy", "bench-medium", "bench-hard")
"""The frozen suites every job is evaluated on by default (200 worlds each, never tuned on)."""

BENCH_VALIDATION: dict[str, int] = {
    "val_every": 5_000,
    "val_worlds": 25,
    "val_early_every": 1_000,
    "val_early_until": 30_000,
    "val_early_worlds": 50,
}
"""The validation protocol of a benchmark job (a preset file's or ``--FIELD`` value wins): a
validation every 5000 steps (40 points over the default budget, plus step 0 and the end) on 25 fixed
validation worlds, which picks ``best.pt``; and the early window's, the primary metric's curve:
every 1000 steps from step 0 to 30,000 on 50 other validation worlds (``validation-early.csv``,
docs/benchmark.md, Protocol)."""

LAST_EVAL_DIR = "eval-last"
"""The folder of a trained job's suite metrics on ``last.pt`` (``eval/`` holds ``best.pt``'s)."""

ALIAS_SEED_BLOCK = 1000
"""Seeds of an alias ``PRESET@N``: ``N * ALIAS_SEED_BLOCK`` on, so they never meet ``PRESET``'s own
(``0 .. seeds - 1``) or another alias's; ``--seeds`` may not exceed it when an alias is planned."""

DEFAULT_PAPER_WORLD = "paper"
"""The world of Figure 7 and Table 2."""

APF_JOB = "apf"
"""Name of the APF planner's job and its label in the report."""

DEFAULT_PERTURB_SUITE = "bench-medium"
"""The suite of a benchmark's robustness sweeps by default (``--perturb-suite``): the primary
suite, the difficulty the presets train on."""

DEFAULT_PERTURB_EPISODES = 20
"""Episodes per cell of a benchmark's robustness sweep by default (``--perturb-episodes``): the
suite's first 20 worlds in each of the grid's 19 cells (docs/robustness.md, The bench stage, gives
what that costs beside the training)."""

DEFAULT_BASELINES = ("apf", "apf-best", "dwa", "dwa-best")
"""The planner jobs of a benchmark by default (:data:`p3at_mj_train.baselines.BASELINES`): APF
and DWA at the first preset's control period and at their best one."""


@dataclass(frozen=True)
class Job:
    """One unit of work: train one preset with one seed and evaluate it (or evaluate the APF).

    Attributes:
        name: Directory name, ``<preset>-s<seed>`` or ``apf``.
        preset: The preset's label (``apf`` for the planner).
        seed: The training seed (None for the APF).
        config: The full :class:`~p3at_mj_train.config.TrainConfig` as a dict (None for the APF).
        suites: Suites to evaluate on (directories or shipped names).
        paper_world: The suite or world of Figure 7.
        directory: The job directory.
        method: For a method's job, its :class:`~p3at_mj_train.methods.Method` as a dict (then
            ``preset`` is the method's label and ``config`` its env, worlds and budget).
        perturb: With ``--perturb``: ``{"suite", "episodes"}`` of the robustness sweep the job
            ends with (:func:`p3at_mj_train.robustness.run_sweep`); None: no sweep.
    """

    name: str
    preset: str
    seed: int | None
    config: dict[str, Any] | None
    suites: tuple[str, ...]
    paper_world: str
    directory: str
    method: dict[str, Any] | None = None
    perturb: dict[str, Any] | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form (``method`` only in a method's job, ``perturb`` only with a sweep)."""
        data = {**dataclasses.asdict(self), "suites": list(self.suites)}
        for key in ("method", "perturb"):
            if data[key] is None:
                del data[key]
        return data


@dataclass
class JobResult:
    """What a job reported back.

    Attributes:
        name: The job's name.
        ok: Whether it finished.
        wall_s: Seconds it ran.
        error: One line naming the error (failed jobs).
        log: The job's log file.
        skipped: Whether it had finished in an earlier invocation.
        node: The Ray node it ran on (None on the local backend).
    """

    name: str
    ok: bool
    wall_s: float = 0.0
    error: str | None = None
    log: str | None = None
    skipped: bool = False
    node: str | None = None

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready form."""
        return dataclasses.asdict(self)


def suite_key(suite: str) -> str:
    """The name under which a suite's metrics are filed: its folder name."""
    return Path(suite.rstrip("/")).name


# --- planning -------------------------------------------------------------------------------------


def split_alias(spec: str) -> tuple[str, int]:
    """``PRESET@N`` as ``(PRESET, N)``; a spec without ``@`` is its own preset, block 0.

    An alias runs the same preset under another label on seeds of its own
    (:func:`preset_seeds`): ``--presets classic,classic@1`` is an A/A pair.

    Raises:
        InputError: When what follows the last ``@`` is not a positive integer.
    """
    base, sep, block = spec.rpartition("@")
    if not sep:
        return spec, 0
    if not block.isdigit() or int(block) < 1 or not base:
        raise InputError(f"preset alias {spec!r}: expected PRESET@N with N a positive integer")
    return base, int(block)


def preset_seeds(label: str, seeds: int) -> list[int]:
    """The training seeds of a preset label: ``0 .. seeds - 1``, shifted by an alias's block."""
    block = split_alias(label)[1]
    return [block * ALIAS_SEED_BLOCK + s for s in range(seeds)]


def resolve_preset(spec: str) -> tuple[str, TrainConfig]:
    """A preset name, or a JSON file of configuration fields, as ``(label, config)``.

    ``SPEC@N`` is the preset ``SPEC`` under the label ``LABEL@N`` (:func:`split_alias`).

    A JSON file holds :class:`~p3at_mj_train.config.TrainConfig` fields and optionally ``"preset"``,
    the preset they override (default: the ``improved`` defaults); its label is the file's stem.
    The benchmark's validation protocol (:data:`BENCH_VALIDATION`) replaces the preset's own; a
    file's fields replace both.

    Raises:
        InputError: For an unknown preset, a malformed alias, or an unreadable or invalid file.
    """
    aliased, block = split_alias(spec)
    if block:
        label, config = resolve_preset(aliased)
        return f"{label}@{block}", config
    if spec in PRESETS:
        return spec, get_preset(spec).replace(**BENCH_VALIDATION)
    path = Path(spec)
    if path.suffix == ".json":
        if not path.is_file():
            raise InputError(f"no preset file {spec!r}")
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as exc:
            raise InputError(f"preset file {spec!r} cannot be read: {exc}") from None
        if not isinstance(data, dict):
            raise InputError(f"preset file {spec!r} must hold a JSON object")
        base = get_preset(str(data.pop("preset"))) if "preset" in data else TrainConfig()
        base = base.replace(**BENCH_VALIDATION)
        try:
            return path.stem, TrainConfig.from_dict({**base.to_dict(), **data})
        except InputError as exc:
            raise InputError(f"preset file {spec!r}: {exc}") from None
    raise InputError(
        f"unknown preset {spec!r}; choose from {', '.join(PRESETS)} or give a .json config file"
    )


def parse_overrides(items: Sequence[str]) -> dict[str, Any]:
    """``FIELD=VALUE`` strings as typed configuration overrides.

    Raises:
        InputError: For a malformed item, an unknown field or a value that does not parse.
    """
    names = set(field_names())
    out: dict[str, Any] = {}
    for item in items:
        key, sep, value = item.partition("=")
        key = key.strip().replace("-", "_")
        if not sep or not key:
            raise InputError(f"a configuration override is FIELD=VALUE, got {item!r}")
        if key not in names:
            raise InputError(f"unknown configuration field {key!r}")
        if key in ("seed", "total_steps"):
            raise InputError(f"{key} is set by --seeds / --total-steps")
        out[key] = parse_value(key, value)
    return out


def check_suite(suite: str) -> None:
    """Fail early with one line when a suite does not exist or cannot be evaluated.

    Raises:
        InputError: When ``suite`` is neither a suite folder nor a shipped suite, or a world of
            it cannot be evaluated (:func:`p3at_mj_train.suites.suite_worlds`).
        FileFormatError: A world file of it is damaged (naming the file).
    """
    try:
        path = resolve_suite(suite)
    except InputError as exc:
        raise InputError(f"--suite: {exc}") from None
    if not (path / SUITE_FILE).is_file():
        raise InputError(f"--suite: {suite!r} is not a suite (no {SUITE_FILE} in it)")
    _evaluable(suite, "--suite")


def _evaluable(suite: str, flag: str) -> None:
    """Refuse, under ``flag``'s name, a suite whose worlds an evaluation would refuse.

    Raises:
        InputError: From :func:`p3at_mj_train.suites.suite_worlds`, prefixed with ``flag``.
    """
    try:
        suite_worlds(suite, None)
    except InputError as exc:
        raise InputError(f"{flag}: {exc}") from None


def check_paper_world(source: str) -> None:
    """Fail early with one line when the world of Figure 7 does not exist or cannot be read.

    Raises:
        InputError: When ``source`` is neither a world or suite path nor a shipped suite.
        FileFormatError: Its world file is damaged (naming the file).
    """
    try:
        resolve_suite(source)
    except InputError as exc:
        raise InputError(f"--paper-world: {exc}") from None
    load_worlds(source)


METHOD_BASE = TrainConfig().replace(**BENCH_VALIDATION, apf_rate_start=0.0)
"""The configuration of a method's jobs before ``--FIELD`` overrides: the ``improved`` preset's env
and training worlds (``P3AT-NavTuned-v1``, or its continuous twin) without APF shaping, the
benchmark's validation protocol (only a method that validates reads it)."""


def plan_jobs(
    presets: Sequence[str],
    seeds: int,
    total_steps: int,
    suites: Sequence[str],
    out: Path,
    overrides: dict[str, Any] | None = None,
    paper_world: str = DEFAULT_PAPER_WORLD,
    apf: bool = True,
    baselines: Sequence[str] = DEFAULT_BASELINES,
    methods: Sequence[str] = (),
    perturb: dict[str, Any] | None = None,
) -> tuple[list[str], list[Job]]:
    """Every job of a benchmark, in a fixed order (presets, methods, then seeds, the planners).

    Args:
        presets: Preset names or JSON config files.
        seeds: Seeds per preset (seeds ``0 .. seeds - 1``; an alias ``PRESET@N`` its own,
            :func:`preset_seeds`).
        total_steps: Training steps per job.
        suites: Suites to evaluate on.
        out: The benchmark directory.
        overrides: Configuration fields set in every preset.
        paper_world: The world of Figure 7.
        apf: Add the planners' jobs.
        baselines: The planners (:data:`p3at_mj_train.baselines.BASELINES`), one job each.
        methods: Methods (:func:`p3at_mj_train.methods.resolve_method`), each over the seeds
            ``0 .. seeds - 1`` with the step budget, suites and overrides of the presets
            (:data:`METHOD_BASE`).
        perturb: Every job's robustness sweep, ``{"suite", "episodes"}`` (None: none).

    Returns:
        The preset labels, in order, and the jobs (a method's label is its jobs' ``preset``).

    Raises:
        InputError: On a bad preset, method, seed count, budget, override or suite.
    """
    if not presets and not methods:
        raise InputError("--presets needs at least one preset (or --methods one method)")
    if seeds < 1:
        raise InputError(f"--seeds must be at least 1, got {seeds}")
    if total_steps < 1:
        raise InputError(f"--total-steps must be at least 1, got {total_steps}")
    if not suites:
        raise InputError("--suite needs at least one suite")
    for suite in suites:
        check_suite(suite)
    check_paper_world(paper_world)
    keys = [suite_key(s) for s in suites]
    if len(set(keys)) != len(keys):
        raise InputError(f"suites must have distinct folder names, got {', '.join(keys)}")
    unknown = [b for b in baselines if b not in BASELINES]
    if unknown:
        raise InputError(f"--baselines: unknown {unknown[0]!r}; expected {', '.join(BASELINES)}")
    if seeds > ALIAS_SEED_BLOCK and any(split_alias(p)[1] for p in presets):
        raise InputError(f"--seeds {seeds}: a preset alias takes at most {ALIAS_SEED_BLOCK} seeds")
    if perturb is not None:
        check_perturb(perturb)
    labels: list[str] = []
    jobs: list[Job] = []
    for spec in presets:
        label, base = resolve_preset(spec)
        if label in labels or label in BASELINES:
            raise InputError(f"preset {label!r} is given twice (or is named like a planner)")
        labels.append(label)
        for seed in preset_seeds(label, seeds):
            cfg = base.replace(**(overrides or {}), total_steps=total_steps, seed=seed)
            name = f"{label}-s{seed}"
            jobs.append(
                Job(
                    name,
                    label,
                    seed,
                    cfg.to_dict(),
                    tuple(suites),
                    paper_world,
                    str(out / name),
                    perturb=perturb,
                )
            )
    taken = list(labels)
    for spec in methods:
        method = resolve_method(spec)
        if method.name in taken or method.name in BASELINES:
            raise InputError(f"method {method.name!r} is given twice (or is named like a preset)")
        taken.append(method.name)
        for seed in range(seeds):
            cfg = METHOD_BASE.replace(**(overrides or {}), total_steps=total_steps, seed=seed)
            name = f"{method.name}-s{seed}"
            directory = str(out / name)
            spec_dict = method.to_dict()
            config = cfg.to_dict()
            jobs.append(
                Job(
                    name,
                    method.name,
                    seed,
                    config,
                    tuple(suites),
                    paper_world,
                    directory,
                    spec_dict,
                    perturb,
                )
            )
    if apf:
        # The planners drive in the env of the first preset (control period, speed, episode
        # length), so their numbers compare with the learners' (a -best one changes the period).
        env_cfg = jobs[0].config
        for name in dict.fromkeys(baselines):
            directory = str(out / name)
            jobs.append(
                Job(name, name, None, env_cfg, tuple(suites), paper_world, directory, None, perturb)
            )
    return labels, jobs


def check_perturb(perturb: dict[str, Any]) -> None:
    """Fail early with one line when a robustness sweep's suite or episode count is wrong.

    Raises:
        InputError: An unknown suite, one whose worlds an evaluation would refuse, or episodes
            below 1 or above the suite's worlds.
    """
    try:
        worlds = len(load_worlds(perturb["suite"]))
    except InputError as exc:
        raise InputError(f"--perturb-suite: {exc}") from None
    episodes = perturb["episodes"]
    if not 1 <= episodes <= worlds:
        raise InputError(
            f"--perturb-episodes must be between 1 and the {worlds} worlds of "
            f"{perturb['suite']}, got {episodes}"
        )
    _evaluable(perturb["suite"], "--perturb-suite")


def method_labels(jobs: Sequence[Job]) -> list[str]:
    """The labels of the methods among ``jobs``, in order (:func:`plan_jobs`'s ``methods``)."""
    return list(dict.fromkeys(j.preset for j in jobs if j.method is not None))


def describe_protocol(jobs: Sequence[Job], seeds: int) -> str:
    """The plan's line on the protocol: seeds, the early validation, the checkpoints evaluated."""
    trained = [j for j in jobs if j.seed is not None and j.config is not None]
    chosen = " (the default, from the power table in docs/benchmark.md)"
    text = f"protocol: {seeds} seeds per preset{chosen if seeds == DEFAULT_SEEDS else ''}"
    if not trained:
        return text
    cfg = TrainConfig.from_dict(trained[0].config or {})
    if cfg.val_early_every:
        text += (
            f"; primary metric's curve: validation every {cfg.val_early_every} steps from 0 to "
            f"{cfg.val_early_until} on {cfg.val_early_worlds} worlds (validation-early.csv)"
        )
    else:
        text += "; no early validation (val_early_every 0)"
    return text + "; suites evaluated on best.pt and last.pt"


def job_done(job: Job) -> bool:
    """Whether a job finished in an earlier invocation (its ``done.json`` exists)."""
    return (Path(job.directory) / "done.json").is_file()


def current_fields(config: Any) -> Any:
    """A configuration read back from a job's files, completed with today's fields.

    Fields added to ``TrainConfig`` since it was written take their defaults (which keep the old
    behaviour), as JSON reads it back; a configuration that does not read as one is returned as
    it was.
    """
    if not isinstance(config, dict):
        return config
    try:
        return json.loads(json.dumps(TrainConfig.from_dict(config).to_dict()))  # JSON's lists
    except P3atError:
        return config


def check_finished_match(job: Job, spec_file: Path | None = None) -> None:
    """Refuse to reuse a finished job that was run with another configuration or suites.

    Args:
        job: The job this benchmark plans.
        spec_file: The finished job's ``job.json`` (default: the one in ``job.directory``; a
            ``--reuse`` source's, :mod:`p3at_mj_train.bench.reuse`).

    Raises:
        InputError: When ``job.json`` of a finished job differs from ``job``.
    """
    spec_file = spec_file or Path(job.directory) / "job.json"
    if not spec_file.is_file():
        return
    try:
        old = json.loads(spec_file.read_text())
    except (OSError, ValueError):
        return
    new = job.to_dict()
    if "config" in old:
        old["config"] = current_fields(old["config"])
    differ = sorted(
        k
        for k in ("config", "suites", "paper_world", "method", "perturb")
        if json.dumps(old.get(k), sort_keys=True) != json.dumps(new.get(k), sort_keys=True)
    )
    if not differ:
        return
    fields: list[str] = []
    if "config" in differ and old.get("config") and new["config"]:
        fields = sorted(
            k
            for k in new["config"]
            if json.dumps(old["config"].get(k)) != json.dumps(new["config"][k])  # tuple = list
        )
    what = ", ".join(differ) + (f" ({', '.join(fields)})" if fields else "")
    if spec_file.parent == Path(job.directory):
        where, advice = job.directory, "use another --out or delete that folder"
    else:
        where, advice = str(spec_file.parent), "drop that --reuse"
    raise InputError(f"{where} finished with another {what}; {advice}")


__all__ = [
    "ALIAS_SEED_BLOCK",
    "APF_JOB",
    "BENCH_VALIDATION",
    "DEFAULT_BASELINES",
    "DEFAULT_PAPER_WORLD",
    "DEFAULT_PERTURB_EPISODES",
    "DEFAULT_PERTURB_SUITE",
    "DEFAULT_PRESETS",
    "DEFAULT_SEEDS",
    "DEFAULT_SUITES",
    "DEFAULT_TOTAL_STEPS",
    "LAST_EVAL_DIR",
    "METHOD_BASE",
    "Job",
    "JobResult",
    "check_finished_match",
    "check_paper_world",
    "check_perturb",
    "check_suite",
    "describe_protocol",
    "job_done",
    "method_labels",
    "parse_overrides",
    "plan_jobs",
    "preset_seeds",
    "resolve_preset",
    "split_alias",
    "suite_key",
]
