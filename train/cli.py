"""The ``p3at train`` and ``p3at eval`` subcommands.

Every :class:`~p3at_mj_train.config.TrainConfig` field is a ``--flag`` of ``p3at train`` (its help
is the field's docstring); flags override the chosen preset. torch and the env are imported inside
the handlers only, so ``p3at --help`` stays fast.
"""

from __future__ import annotations

import argparse
import dataclasses
import typing
from collections.abc import Collection
from pathlib import Path
from typing import Any

from p3at_mj.cli import Subparsers
from p3at_mj.errors import InputError
from p3at_mj.files import folder_lock
from p3at_mj.recording.cli import (
    add_live_arguments,
    add_log_time_argument,
    live_from_args,
    time_origin_from_args,
)
from p3at_mj_train.baselines import BASELINES
from p3at_mj_train.config import (
    DEFAULT_PRESET,
    ENV_FIELDS,
    PRESETS,
    TrainConfig,
    field_help,
    get_preset,
    parse_value,
)

INTERRUPTED_EXIT = 130
"""Exit status of a run stopped by Ctrl-C / SIGTERM after writing its checkpoint."""


def register(subparsers: Subparsers, name: str, help_text: str) -> None:
    """Add the ``train``, ``eval`` or ``failures`` parser.

    Args:
        subparsers: The ``p3at`` subparsers action.
        name: ``train``, ``eval`` or ``failures``.
        help_text: One-line help.
    """
    if name == "train":
        _register_train(subparsers, name, help_text)
    elif name == "eval":
        _register_eval(subparsers, name, help_text)
    elif name == "failures":
        _register_failures(subparsers, name, help_text)
    else:  # pragma: no cover - a wiring mistake in SUBCOMMANDS
        raise ValueError(f"p3at_mj_train.cli cannot register {name!r}")


def _register_train(subparsers: Subparsers, name: str, help_text: str) -> None:
    p = subparsers.add_parser(
        name,
        help=help_text,
        description=(
            "Train a DQN headless. Presets: "
            + ", ".join(PRESETS)
            + f" (default {DEFAULT_PRESET}). Any field below overrides the preset. Ctrl-C stops "
            f"at the end of the current episode, writes last.pt and exits {INTERRUPTED_EXIT}; "
            "--resume continues it exactly."
        ),
    )
    p.add_argument(
        "--preset", default=None, help=f"configuration preset (default {DEFAULT_PRESET})"
    )
    p.add_argument("--out", default=None, help="run directory (default logs/<preset>-s<seed>)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument(
        "--one-process",
        action="store_true",
        help="step the env in this process, not in a second one beside the learner (the run is"
        " the same bit for bit; the second process is the default on 2+ cores)",
    )
    add_config_flags(p, "configuration (defaults of the improved preset)")
    add_live_arguments(p, "training")
    add_log_time_argument(p, resumed="a resumed run keeps the timeline of its first log")
    p.set_defaults(func=_train_handler)


def add_config_flags(
    parser: argparse.ArgumentParser,
    title: str,
    skip: frozenset[str] = frozenset(),
    only: Collection[str] | None = None,
) -> None:
    """Give ``parser`` a ``--field-name VALUE`` flag per :class:`TrainConfig` field.

    The one way the ``train``, ``eval`` and ``bench`` subcommands set configuration fields; each
    flag's help is the field's docstring. :func:`config_overrides` reads them back.

    Args:
        parser: The subcommand's parser.
        title: Heading of the flags in ``--help``.
        skip: Fields the subcommand sets otherwise (``bench``'s own ``--seeds``, ...).
        only: The fields that apply to the subcommand (all when None), so that its ``--help``
            lists no flag it would not use.
    """
    group = parser.add_argument_group(title)
    docs = field_help()
    default = TrainConfig()
    hints = typing.get_type_hints(TrainConfig)
    for f in dataclasses.fields(TrainConfig):
        if f.name in skip or (only is not None and f.name not in only):
            continue
        value = getattr(default, f.name)
        shown = ",".join(map(str, value)) if isinstance(value, tuple) else value
        metavar = "BOOL" if hints[f.name] is bool else f.name.upper()
        group.add_argument(
            f"--{f.name.replace('_', '-')}",
            dest=f"cfg_{f.name}",
            default=None,
            metavar=metavar,
            help=f"{docs.get(f.name, '')} [improved: {shown}]".replace("%", "%%"),
        )


def config_texts(args: argparse.Namespace) -> dict[str, str]:
    """The configuration flags given on the command line, as field -> its text."""
    return {
        f.name: getattr(args, f"cfg_{f.name}")
        for f in dataclasses.fields(TrainConfig)
        if getattr(args, f"cfg_{f.name}", None) is not None
    }


def config_overrides(args: argparse.Namespace) -> dict[str, Any]:
    """The configuration flags given on the command line, typed.

    Raises:
        InputError: A value does not parse (the message names the flag).
    """
    return {name: parse_value(name, text) for name, text in config_texts(args).items()}


def config_from_args(args: argparse.Namespace) -> tuple[TrainConfig, dict[str, Any]]:
    """The configuration the parsed ``p3at train`` (or ``eval``) arguments ask for.

    Returns:
        The preset's configuration with the flags' overrides, and the overrides.

    Raises:
        InputError: Unknown preset or a bad value.
    """
    overrides = config_overrides(args)
    return get_preset(args.preset or DEFAULT_PRESET).replace(**overrides), overrides


def _train_handler(args: argparse.Namespace) -> int:
    cfg, overrides = config_from_args(args)
    if args.resume:
        if args.out is None:
            raise InputError("--resume needs --out RUN")
        changed = sorted(set(overrides) - {"total_steps"})
        if args.preset is not None:
            changed.insert(0, "preset")
        if changed:
            raise InputError(
                "--resume uses the run's saved configuration; only --total-steps may change "
                f"(got {', '.join('--' + c.replace('_', '-') for c in changed)})"
            )
    out = args.out or f"logs/{args.preset or DEFAULT_PRESET}-s{cfg.seed}"
    from p3at_mj_train.loop import resume_config, train

    if args.resume and not Path(out).is_dir():
        raise InputError(f"--resume: no run directory {out}")
    with folder_lock(out, "p3at train"):
        if args.resume:
            cfg = resume_config(out, overrides.get("total_steps"))
        live = live_from_args(args)
        try:
            summary = train(
                cfg,
                out,
                resume=args.resume,
                progress=not args.no_progress,
                actor=False if args.one_process else None,
                live=live,
                time_origin_ns=time_origin_from_args(args),
            )
        finally:
            if live is not None:
                live.close()
    return INTERRUPTED_EXIT if summary["interrupted"] else 0


def _register_eval(subparsers: Subparsers, name: str, help_text: str) -> None:
    p = subparsers.add_parser(
        name,
        help=help_text,
        description=(
            "Evaluate a run (its best.pt), a checkpoint file or a classical planner greedily "
            "on a world suite and write metrics.json (rates, path length, turning points, SPL, "
            "time to goal, BARN score; per world and aggregated with 95% bootstrap intervals); "
            "an earlier evaluation's file is replaced only with --force. "
            "Planners: apf and dwa at the preset's control period, apf-best and dwa-best at the "
            "period each did best at on the development suites; map and map-pursuit follow the "
            "A* path of the world's own map (the ceiling, docs/ceiling.md), map-continuous the "
            "same by velocity commands; seen-map plans the "
            "same way on the map of what its own rays have hit so far, scan-map on the present "
            "scan's hits alone. A user's policy, "
            "module:factory (docs/own-policy.md), and a Stable-Baselines3 .zip are evaluated "
            "the same way; --perturb evaluates any of them over the robustness grid instead."
        ),
    )
    p.add_argument(
        "target",
        metavar="RUN_OR_CHECKPOINT",
        help=f"run directory, .pt file, a planner ({', '.join(BASELINES)}), a user's policy "
        "factory module:name, or a Stable-Baselines3 .zip",
    )
    p.add_argument("--suite", required=True, help="suite directory or shipped suite name")
    p.add_argument("--episodes", type=int, default=None, help="episodes (default: one per world)")
    p.add_argument("--mcap", default=None, help="record every episode to this MCAP file")
    p.add_argument(
        "--out",
        default=None,
        help="metrics file (default: RUN/eval-SUITE/metrics.json for a run, "
        "logs/PLANNER[-PRESET][-FLAG-VALUE...]-SUITE/metrics.json for a planner)",
    )
    p.add_argument(
        "--force",
        action="store_true",
        help="replace the metrics file (and the --mcap file) of an earlier evaluation",
    )
    p.add_argument("--seed", type=int, default=0, help="reset and bootstrap seed")
    p.add_argument(
        "--preset",
        default=DEFAULT_PRESET,
        help=f"with a planner: drive in this preset's env (control period, speed, episode length; "
        f"default {DEFAULT_PRESET})",
    )
    p.add_argument(
        "--env",
        default=None,
        help="with a user's policy or an SB3 .zip: the env it drives (P3AT-NavTuned-v1, "
        "P3AT-Nav-v1, P3AT-NavContinuousTuned-v1, P3AT-NavContinuous-v1; default: the first "
        "for a policy, the one whose spaces the model has for a .zip)",
    )
    p.add_argument(
        "--perturb",
        action="store_true",
        help="evaluate over the robustness grid (range noise and dropout, latency, lidar mount "
        "yaw, friction, mass, motor gain) and write robustness.json, .md and .png (default "
        "folder: the metrics file's, with -perturb appended)",
    )
    add_config_flags(p, "with a planner: the env's configuration (over --preset)", only=ENV_FIELDS)
    add_live_arguments(p, "the evaluation", speed=1.0)
    add_log_time_argument(p)
    p.set_defaults(func=_eval_handler)


def _eval_handler(args: argparse.Namespace) -> int:
    from p3at_mj_train.baselines import is_baseline
    from p3at_mj_train.evaluate import eval_output, run_eval
    from p3at_mj_train.policy import is_policy_target, policy_loader, policy_output

    cfg, overrides = config_from_args(args)
    if args.seed < 0:
        raise InputError(f"--seed must be at least 0, got {args.seed}")
    planner = is_baseline(args.target)
    user = is_policy_target(args.target)
    if overrides and not planner:
        raise InputError(
            "configuration flags apply to the planners (eval apf, dwa, ...) only; a checkpoint "
            "is evaluated in the env it was trained in (got "
            f"{', '.join('--' + k.replace('_', '-') for k in overrides)})"
        )
    if args.env is not None and not user:
        raise InputError(
            f"--env {args.env} applies to a user's policy or an SB3 .zip only; a run, a "
            "checkpoint or a planner drives in its configuration's env"
        )
    apf_config = cfg if planner else None
    texts = config_texts(args)
    if user:
        out = policy_output(args.target, args.suite, args.out, args.force or args.perturb)
    else:
        out = eval_output(
            args.target, args.suite, args.preset, texts, args.out, args.force or args.perturb
        )
    if args.perturb:
        from p3at_mj_train.robustness import run_sweep, sweep_output

        if args.mcap is not None or args.live:
            raise InputError("--perturb records no episodes: drop --mcap and --live")
        sweep = sweep_output(out, args.out, args.force)
        run_sweep(args.target, args.suite, sweep, args.episodes, args.seed, apf_config, args.env)
        return 0
    if args.mcap is not None and Path(args.mcap).is_dir():
        raise InputError(f"--mcap {args.mcap} is a folder; --mcap names the log file (a .mcap)")
    if args.mcap is not None and Path(args.mcap).exists() and not args.force:
        raise InputError(
            f"--mcap {args.mcap} holds an earlier recording; pass --force to replace it"
        )
    load = policy_loader(args.target, args.env) if user else None
    live = live_from_args(args)
    try:
        run_eval(
            args.target,
            args.suite,
            args.episodes,
            args.mcap,
            str(out),
            args.seed,
            apf_config,
            live,
            load,
            time_origin_ns=time_origin_from_args(args),
        )
    finally:
        if live is not None:
            live.close()
    return 0


def _register_failures(subparsers: Subparsers, name: str, help_text: str) -> None:
    p = subparsers.add_parser(
        name,
        help=help_text,
        description=(
            "Classify every failed episode of one or more evaluation logs (p3at eval --mcap): "
            "a collision by what it hit (arena wall, inner wall, obstacle shape) and its bearing "
            "from the heading, a timeout by whether it circled in a pocket, in the open or not "
            "at all; with each episode's goal distance at the end and its world's tortuosity "
            "(A* length over the straight line). Writes OUT/failures.json, OUT/failures.md and, "
            "with --gallery N, top-down pictures of typical failures in OUT/gallery."
        ),
    )
    p.add_argument("logs", metavar="MCAP", nargs="+", help="evaluation logs (p3at eval --mcap)")
    p.add_argument("--out", required=True, help="folder for failures.json, failures.md, gallery/")
    p.add_argument(
        "--gallery", type=int, default=0, help="pictures of typical failures, one per class"
    )
    p.set_defaults(func=_failures_handler)


def _failures_handler(args: argparse.Namespace) -> int:
    from p3at_mj_train.failure_report import run

    run(args.logs, args.out, args.gallery)
    return 0
