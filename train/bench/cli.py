"""``p3at bench`` (and its ``report`` and ``checkpoints``) and ``p3at leaderboard``.

::

    p3at bench --presets paper-classic,paper-improved --seeds 5 --backend local --out logs/bench
    p3at bench report docs/bench --to /tmp/report
    p3at bench checkpoints logs/bench --to docs/bench/checkpoints
    p3at leaderboard docs/bench docs/bench-ours --out docs/leaderboard.md --readme README.md

The first trains every preset over its seeds, evaluates them beside the planners and writes the
report (:func:`p3at_mj_train.bench.benchmark.bench`); the second writes the report of a benchmark
again from its committed results, without training (:func:`p3at_mj_train.bench.data.rebuild`);
the third copies each trained method's best seed's checkpoint out of a benchmark directory
(:func:`p3at_mj_train.bench.checkpoints.export_checkpoints`); the last verifies benchmark folders
and ranks their methods (:func:`p3at_mj_train.bench.leaderboard.write_leaderboard`).
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

from p3at_mj.cli import Subparsers
from p3at_mj_train.baselines import BASELINES
from p3at_mj_train.bench.benchmark import BenchOptions, bench
from p3at_mj_train.bench.carry import carry_finished
from p3at_mj_train.bench.checkpoints import export_checkpoints
from p3at_mj_train.bench.data import rebuild
from p3at_mj_train.bench.jobs import DEFAULT_PERTURB_EPISODES, DEFAULT_PERTURB_SUITE
from p3at_mj_train.bench.leaderboard import DEFAULT_FOLDERS, DEFAULT_OUT, write_leaderboard
from p3at_mj_train.bench.ray_tasks import add_ray_flags, ray_options
from p3at_mj_train.bench.verify import PRIMARY_SUITE
from p3at_mj_train.cli import add_config_flags, config_texts
from p3at_mj_train.config import PRESETS
from p3at_mj_train.methods import METHODS

log = logging.getLogger(__name__)

DEFAULTS = BenchOptions()
"""What ``p3at bench`` runs without options."""


def default_jobs() -> int:
    """Processes at once by default: the cores this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def register(subparsers: Subparsers, name: str, help_text: str) -> None:
    """Add the ``bench`` or ``leaderboard`` parser.

    Args:
        subparsers: The ``p3at`` subparsers action.
        name: ``bench`` or ``leaderboard``.
        help_text: One-line help.
    """
    if name == "leaderboard":
        _register_leaderboard(subparsers, name, help_text)
    else:
        _register_bench(subparsers, name, help_text)


def _register_leaderboard(subparsers: Subparsers, name: str, help_text: str) -> None:
    p = subparsers.add_parser(
        name,
        help=help_text,
        description="Verify each benchmark folder's results (suite hashes, seeds, provenance) "
        "and write the leaderboard: every method of every folder on the frozen suites, ranked "
        f"by success on {PRIMARY_SUITE} with ties. A folder that fails a check is named in one "
        "line and nothing is written.",
    )
    p.add_argument(
        "dirs",
        nargs="*",
        type=Path,
        default=[Path(f) for f in DEFAULT_FOLDERS],
        help=f"benchmark folders holding results/ (default {' '.join(DEFAULT_FOLDERS)})",
    )
    p.add_argument(
        "--out", type=Path, default=Path(DEFAULT_OUT), help=f"the page (default {DEFAULT_OUT})"
    )
    p.add_argument(
        "--readme", type=Path, default=None, help="also write the top rows into this README"
    )
    p.set_defaults(func=_leaderboard_handler)


def _leaderboard_handler(args: argparse.Namespace) -> int:
    write_leaderboard(list(args.dirs), args.out, args.readme)
    return 0


def _register_bench(subparsers: Subparsers, name: str, help_text: str) -> None:
    p = subparsers.add_parser(
        name,
        help=help_text,
        description=(
            "Train every preset on every seed, evaluate each on the suites and in the paper "
            "world, add the APF planner, and write OUT/report.md with figures (the paper's "
            "Figures 5-7 and Table 2 beside ours). Finished jobs are not run again; a failed "
            "job is reported and the command exits 1 after the others."
        ),
        # no abbreviations: the report subcommand's --to would be taken for --total-steps or
        # --torch-threads before the subcommand sees it
        allow_abbrev=False,
    )
    p.add_argument(
        "--presets",
        default=",".join(DEFAULTS.presets),
        help="comma-separated preset names or .json config files "
        f"(default {','.join(DEFAULTS.presets)}; presets: {', '.join(PRESETS)}); PRESET@N runs "
        "PRESET again under that label on seeds from N*1000 (an A/A pair: classic,classic@1)",
    )
    p.add_argument(
        "--methods",
        default="",
        help="comma-separated other training methods, ranked in the same report: "
        f"{', '.join(METHODS)}, or a training function package.module:train "
        "(docs/own-policy.md); none by default",
    )
    p.add_argument(
        "--seeds", type=int, default=DEFAULTS.seeds, help="seeds 0..K-1 per preset and method"
    )
    p.add_argument(
        "--total-steps",
        type=int,
        default=DEFAULTS.total_steps,
        help=f"training steps per job (default {DEFAULTS.total_steps})",
    )
    p.add_argument(
        "--suite",
        action="append",
        default=None,
        help=f"suite(s) to evaluate on, comma-separated or repeated (default "
        f"{','.join(DEFAULTS.suites)})",
    )
    p.add_argument(
        "--paper-world",
        default=DEFAULTS.paper_world,
        help=f"suite or world of Figure 7 and Table 2 (default {DEFAULTS.paper_world})",
    )
    p.add_argument("--backend", default=DEFAULTS.backend, help="local (processes here) or ray")
    p.add_argument("--address", default=None, help="Ray cluster address (default: start one)")
    p.add_argument(
        "--jobs",
        type=int,
        default=default_jobs(),
        help="jobs at once: local processes or CPUs of a local Ray (default: the cores)",
    )
    p.add_argument(
        "--baselines",
        default=None,
        help=f"planner jobs, comma-separated, from {', '.join(BASELINES)} "
        f"(default {','.join(DEFAULTS.planners())})",
    )
    p.add_argument(
        "--perturb",
        action="store_true",
        help="end every job with a robustness sweep of its policy (docs/robustness.md): "
        "robustness.json per job and a Robustness section in the report",
    )
    p.add_argument(
        "--perturb-suite",
        default=None,
        help=f"suite of the sweeps (default {DEFAULT_PERTURB_SUITE})",
    )
    p.add_argument(
        "--perturb-episodes",
        type=int,
        default=None,
        help=f"episodes per cell of the sweeps: the suite's first N worlds (default "
        f"{DEFAULT_PERTURB_EPISODES})",
    )
    p.add_argument(
        "--reuse",
        action="append",
        default=[],
        metavar="DIR",
        help="take the finished jobs of another benchmark (its folder, or its committed copy "
        "such as docs/bench-strong) instead of running them again: each must match the job "
        "planned here (configuration, suites and their contents, paper world); repeatable",
    )
    add_ray_flags(p)
    p.add_argument("--no-apf", action="store_true", help="leave out the planners")
    p.add_argument(
        "--out",
        default=DEFAULTS.out,
        help="benchmark directory: a new or empty folder, or an earlier benchmark's (holding "
        f"runs/ or results/) to continue (default {DEFAULTS.out})",
    )
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    add_config_flags(p, "configuration of every preset", skip=frozenset({"seed", "total_steps"}))
    p.set_defaults(func=_handler)
    actions = p.add_subparsers(dest="bench_action", metavar="[report|checkpoints|carry]")
    _dir_action(
        actions,
        "report",
        "rebuild the report of a benchmark from its committed results, without training",
        "Write DIR/report.md, report.json and the figures again from DIR/results/ "
        "(the per-episode results, curves and meta.json that p3at bench wrote).",
        ("the benchmark directory (holds results/)", "write the report here instead"),
        _report_handler,
    )
    ckpts = _dir_action(
        actions,
        "checkpoints",
        "copy each trained method's best seed's checkpoint out of a benchmark directory",
        "Verify a benchmark directory, then copy, for every trained method, the "
        "evaluated checkpoint (a preset's best.pt, an SB3 method's model.zip) of the seed with "
        "the highest mean success on --suite to TO/<method>.pt or .zip, with TO/checkpoints.json "
        "naming each one's job, seed, success per suite and the command that evaluates it.",
        ("the benchmark directory (holds results/, runs/)", "the output folder"),
        _checkpoints_handler,
    )
    ckpts.add_argument(
        "--suite", default=PRIMARY_SUITE, help=f"the suite that picks the seed ({PRIMARY_SUITE})"
    )
    _dir_action(
        actions,
        "carry",
        "copy the finished jobs of a running or stopped benchmark out, for a later --reuse",
        "Copy each finished job of DIR/runs/ into TO, the files a report reads and "
        "no checkpoints, with TO/meta.json naming the source, the unfinished jobs and the suites' "
        "digests; carrying again into TO adds the jobs finished since. A later p3at bench ... "
        "--reuse TO takes them in and runs the rest.",
        ("the benchmark directory (holds runs/)", "the carried folder"),
        _carry_handler,
    )


def _dir_action(
    actions: Subparsers,
    name: str,
    help_text: str,
    description: str,
    helps: tuple[str, str],
    handler: Callable[[argparse.Namespace], int],
) -> argparse.ArgumentParser:
    """A ``p3at bench`` action on a benchmark directory ``DIR`` with a ``--to`` folder.

    ``--to`` is optional for ``report`` (default: ``DIR``) and required for the others.
    """
    action = actions.add_parser(name, help=help_text, description=description)
    action.add_argument("dir", type=Path, help=helps[0])
    required = name != "report"
    action.add_argument("--to", type=Path, required=required, default=None, help=helps[1])
    action.set_defaults(func=handler)
    return action


def _report_handler(args: argparse.Namespace) -> int:
    report = rebuild(args.dir, args.to)
    log.info("report: %s", report)
    return 0


def _checkpoints_handler(args: argparse.Namespace) -> int:
    for entry in export_checkpoints(args.dir, args.to, args.suite):
        log.info(
            "%s: %s (%s, %s success %.1f%%)",
            entry.method,
            entry.file,
            entry.job,
            args.suite,
            100 * entry.success[args.suite],
        )
    return 0


def _carry_handler(args: argparse.Namespace) -> int:
    carry_finished(args.dir, args.to)
    return 0


def _split(values: Sequence[str]) -> list[str]:
    return [part.strip() for v in values for part in v.split(",") if part.strip()]


def _handler(args: argparse.Namespace) -> int:
    opts = BenchOptions(
        presets=_split([args.presets]),
        methods=_split([args.methods]),
        seeds=args.seeds,
        total_steps=args.total_steps,
        suites=_split(args.suite) if args.suite else list(DEFAULTS.suites),
        out=args.out,
        backend=args.backend,
        address=args.address,
        jobs=args.jobs,
        overrides=[f"{k}={v}" for k, v in config_texts(args).items()],
        paper_world=args.paper_world,
        apf=not args.no_apf,
        baselines=None if args.baselines is None else _split([args.baselines]),
        progress=not args.no_progress and sys.stderr.isatty(),
        ray=ray_options(args),
        perturb=args.perturb,
        perturb_suite=args.perturb_suite,
        perturb_episodes=args.perturb_episodes,
        reuse=list(args.reuse),
    )
    _, results = bench(opts)
    return 1 if any(not r.ok for r in results) else 0


__all__ = ["DEFAULTS", "default_jobs", "register"]
