"""The reruns of the committed benchmarks under today's protocol, and what each will cost.

Plans every rerun of ``benchmarks/reruns.md`` with the benchmark's own planner
(:func:`p3at_mj_train.bench.jobs.plan_jobs`, today's defaults: seeds, budget, validation protocol,
suites) and prints its command, its jobs and the benchmark's own estimate
(:func:`p3at_mj_train.bench.estimate.estimate_seconds`, no job finished yet): CPU hours (one job
on one core) and hours of wall time at ``--jobs 2`` on the 2-core development machine, the
machine the estimate's rate was fitted on. An A/A pair ``classic,classic@N`` costs what two
``classic`` presets cost; it is planned as such here.

Usage: ``python benchmarks/reruns.py [--aa-pairs 20] [--aa-steps 30000]``
"""

from __future__ import annotations

import argparse
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from p3at_mj_train.bench.estimate import estimate_seconds
from p3at_mj_train.bench.jobs import (
    DEFAULT_BASELINES,
    DEFAULT_PRESETS,
    DEFAULT_SEEDS,
    DEFAULT_SUITES,
    DEFAULT_TOTAL_STEPS,
    plan_jobs,
)
from p3at_mj_train.config import ABLATIONS


@dataclass
class Rerun:
    """One ``p3at bench`` command of the reruns.

    Attributes:
        name: The committed folder it regenerates.
        command: The command line.
        presets: Its presets (an alias ``P@N`` costs what ``P`` costs).
        skipped: Presets whose jobs are copied in from another rerun, finished.
        total_steps: Training steps per job.
        planners: Whether it runs the planner jobs.
        repeats: How many times the command runs (A/A replicate pairs).
    """

    name: str
    command: str
    presets: list[str]
    skipped: list[str] = field(default_factory=list)
    total_steps: int = DEFAULT_TOTAL_STEPS
    planners: bool = True
    repeats: int = 1


def reruns(aa_pairs: int, aa_steps: int) -> list[Rerun]:
    """The reruns, in the order they are run."""
    ablation = ["classic", "improved", *ABLATIONS]
    return [
        Rerun("docs/bench", "p3at bench --out logs/bench", list(DEFAULT_PRESETS)),
        Rerun(
            "docs/bench-ours",
            "p3at bench --presets classic,improved --out logs/bench-ours",
            ["classic", "improved"],
        ),
        Rerun(
            "docs/bench-ablation",
            f"p3at bench --presets {','.join(ablation)} --out logs/bench-ablation",
            ablation,
            skipped=["classic", "improved"],
        ),
        Rerun(
            "docs/bench-aa",
            f"p3at bench --presets classic@$((2*K-1)),classic@$((2*K)) --seeds 10 "
            f"--total-steps {aa_steps} --no-apf --out logs/bench-aa/pair-$K",
            ["classic", "classic"],
            total_steps=aa_steps,
            planners=False,
            repeats=aa_pairs,
        ),
    ]


def cost(rerun: Rerun, seeds: int, out: Path) -> tuple[int, float]:
    """The jobs a rerun runs and their estimated CPU seconds."""
    jobs, total = 0, 0.0
    for i, preset in enumerate(rerun.presets):
        if preset in rerun.skipped:
            continue
        _, planned = plan_jobs(
            [preset.split("@")[0]],
            seeds,
            rerun.total_steps,
            list(DEFAULT_SUITES),
            out / f"{i}",
            apf=rerun.planners and i == 0,
            baselines=DEFAULT_BASELINES,
        )
        jobs += len(planned)
        total += estimate_seconds(planned, [], 1)
    return jobs * rerun.repeats, total * rerun.repeats


def main() -> None:
    """Print every rerun's command and cost."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--aa-pairs", type=int, default=20, help="A/A replicate pairs")
    parser.add_argument("--aa-steps", type=int, default=30_000, help="training steps of an A/A run")
    args = parser.parse_args()
    grand = 0.0
    with tempfile.TemporaryDirectory() as tmp:
        for rerun in reruns(args.aa_pairs, args.aa_steps):
            seeds = 10 if rerun.name == "docs/bench-aa" else DEFAULT_SEEDS
            jobs, seconds = cost(rerun, seeds, Path(tmp))
            grand += seconds
            times = f" ({rerun.repeats} times, K = 1..{rerun.repeats})" if rerun.repeats > 1 else ""
            print(f"{rerun.name}: {rerun.command}{times}")
            print(
                f"  {jobs} jobs, estimated {seconds / 3600:.1f} CPU hours, "
                f"{seconds / 3600 / 2:.1f} h of wall time at --jobs 2"
            )
    print(f"all reruns: estimated {grand / 3600:.1f} CPU hours")


if __name__ == "__main__":
    main()
