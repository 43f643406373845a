"""The leaderboard: every method of every verified results folder, ranked with ties.

::

    p3at leaderboard       # the committed folders, DEFAULT_FOLDERS
    p3at leaderboard docs/bench-ours my-bench --out docs/leaderboard.md --readme README.md

Each folder is checked first (:func:`p3at_mj_train.bench.verify.verify_results`: suite hashes,
seeds, provenance); one that fails ends the command with one line and exit status 2 and nothing is
written. Each method of a folder (whatever labels its jobs carry: presets, planners, any other
method) is one row: success, SPL and BARN score on each frozen suite, the mean over its seeds and
the suite's worlds with the two-level 95% bootstrap interval (seeds and worlds crossed,
:func:`p3at_mj_train.bench.statistics.inference.mean_ci`), the same numbers as the folder's report
gives (its suite table's random streams); a planner, one deterministic run, has an interval over
worlds alone. Rows are sorted by success on :data:`~p3at_mj_train.bench.verify.PRIMARY_SUITE`; a
row's rank is one plus the number of rows whose interval lies wholly above its own
(:func:`rank_rows`, the report's rule). Rows are ranked only against rows of the
same env dynamics (``provenance.dynamics`` of ``meta.json``, :data:`p3at_mj.DYNAMICS`): a table
per dynamics, the newest first. ``--readme`` also rewrites the block between :data:`README_START`
and :data:`README_END` with the top :data:`README_ROWS` rows of the newest dynamics.
"""

from __future__ import annotations

import logging
import math
import os
import re
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from p3at_mj import DYNAMICS
from p3at_mj.errors import InputError
from p3at_mj.files import write_text
from p3at_mj.worlds.io import read_json
from p3at_mj.worlds.seeds import BENCH_SUITE_SIZE, BENCH_SUITES
from p3at_mj_train.bench.data import RESULTS_DIR
from p3at_mj_train.bench.report import BOOTSTRAP_SEED
from p3at_mj_train.bench.report.ranking import interval_ranks
from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.family import suite_runs
from p3at_mj_train.bench.statistics.inference import Interval, mean_ci
from p3at_mj_train.bench.statistics.permutation import claim_rng
from p3at_mj_train.bench.verify import PRIMARY_SUITE, Method, VerifiedResults, verify_results
from p3at_mj_train.robustness import ROBUSTNESS_FILE, robustness_score

log = logging.getLogger(__name__)

DEFAULT_FOLDERS: tuple[str, ...] = (
    "docs/bench",
    "docs/bench-ours",
    "docs/bench-ablation",
    "docs/bench-methods",
    "docs/bench-strong",
    "docs/bench-strong-ablation",
)
"""The committed results folders the leaderboard is built from by default."""

DEFAULT_OUT = "docs/leaderboard.md"
"""Where the page is written by default."""

SUITES: tuple[str, ...] = tuple(BENCH_SUITES)
"""The suites of the columns: the frozen suites."""

METRICS: tuple[tuple[str, str], ...] = (
    ("success", "success %"),
    ("spl", "SPL"),
    ("barn_score", "BARN score"),
)
"""Episode metrics of the columns (:func:`~p3at_mj_train.bench.statistics.comparable.episode_value`
keys) and their headings."""

README_ROWS = 5
"""Rows of the leaderboard the README shows."""

README_START = "<!-- leaderboard: the top rows, written by p3at leaderboard --readme -->"
"""The line that opens the README's leaderboard block."""

README_END = "<!-- /leaderboard -->"
"""The line that closes it."""


@dataclass(frozen=True)
class Row:
    """One method of one folder.

    Attributes:
        label: The method's label.
        folder: The results folder, as given.
        runs: How many runs it has (seeds; 1 for a planner).
        seeded: Whether the runs are seeds (False: a planner, one deterministic run).
        cells: ``(suite, metric)`` -> mean and two-level interval (a planner's: over worlds);
            absent where the folder did not evaluate that suite.
        steps: Training steps per run (mean over runs; None for a planner).
        wall_s: Wall time per run in seconds (mean over runs): training and evaluation, or a
            planner's evaluation.
        robustness: The mean over runs of their robustness sweeps' scores
            (:func:`p3at_mj_train.robustness.robustness_score`, the benchmark report's), and how
            many runs have one (None: not run).
        dynamics: The env dynamics' version its runs drove (``v1``, :data:`p3at_mj.DYNAMICS`).
        rank: Its place (tied rows share one; 0 before :func:`rank_rows`).
        also: The later folders that hold the same runs (a benchmark that reused this
            folder's jobs, ``p3at bench --reuse``): one row, not one per copy
            (:func:`merge_reused`).
    """

    label: str
    folder: str
    runs: int
    seeded: bool
    cells: dict[tuple[str, str], Interval]
    steps: float | None
    wall_s: float | None
    robustness: tuple[float, int] | None
    dynamics: str = DYNAMICS
    rank: int = 0
    also: tuple[str, ...] = ()

    @property
    def primary(self) -> Interval:
        """Success on the primary suite."""
        return self.cells[(PRIMARY_SUITE, "success")]


def _mean(values: Sequence[Any]) -> float | None:
    finite = [float(v) for v in values if isinstance(v, int | float) and math.isfinite(v)]
    return float(np.mean(finite)) if finite else None


def _robustness(runs: Sequence[Path]) -> tuple[float, int] | None:
    """The mean robustness score over the runs that carry a sweep, and how many do."""
    scores = []
    for run in runs:
        if not (run / ROBUSTNESS_FILE).is_file():
            continue
        sweep = read_json(run / ROBUSTNESS_FILE)
        score = robustness_score(sweep) if isinstance(sweep, dict) else None
        if score is not None:
            scores.append(score)
    return (float(np.mean(scores)), len(scores)) if scores else None


def method_row(results: VerifiedResults, method: Method) -> Row:
    """The leaderboard row of one method of a verified folder."""
    cells = {}
    for suite in results.suites:
        episodes = suite_runs(method.jobs, suite)
        worlds = [e["world_id"] for e in episodes[0]]
        for metric, _ in METRICS:  # the report's suite table's interval, from its stream
            rng = claim_rng(BOOTSTRAP_SEED, "suite", method.label, suite, metric)
            cells[(suite, metric)] = mean_ci(runs_matrix(episodes, metric, worlds), rng)
    done = [j["done"] or {} for j in method.jobs]
    names = [j["job"]["name"] for j in method.jobs]
    return Row(
        label=method.label,
        folder=str(results.directory),
        dynamics=results.dynamics,
        runs=len(method.jobs),
        seeded=method.seeded,
        cells=cells,
        steps=_mean([d.get("steps") for d in done]) if method.seeded else None,
        wall_s=_mean([d.get("wall_s") for d in done]),
        robustness=_robustness([results.directory / RESULTS_DIR / n for n in names]),
    )


def merge_reused(rows: Sequence[Row]) -> list[Row]:
    """One row for the same runs in several folders, the first folder's, naming the others.

    A benchmark that reuses another's finished jobs (``p3at bench --reuse``) holds copies of
    their results, so both folders give the method the same row; ranked twice, the one set of
    runs would crowd the table and share ties with itself. Rows are the same runs when
    everything but the folder is equal (label, dynamics, runs, every cell's mean and interval,
    steps, wall time, robustness): a retrained method differs at least in its wall time.
    """
    kept: list[Row] = []
    for row in rows:
        same = replace(row, folder="", also=())
        for i, first in enumerate(kept):
            if replace(first, folder="", also=()) == same:
                kept[i] = replace(first, also=(*first.also, row.folder))
                break
        else:
            kept.append(row)
    return kept


def rank_rows(rows: Sequence[Row]) -> list[Row]:
    """Rows sorted by primary success (then label and folder), ranked with ties.

    A row's rank is one plus the number of rows whose interval lies wholly above its own
    (:func:`p3at_mj_train.bench.report.ranking.interval_ranks`, the report's rule), so rows
    whose intervals overlap share a rank, and ``1, 1, 3`` reads "the first two are tied".
    """
    ordered = sorted(rows, key=lambda r: (-r.primary.point, r.label, r.folder))
    ranks = interval_ranks([(r.primary.low, r.primary.high) for r in ordered])
    return [replace(row, rank=rank) for row, rank in zip(ordered, ranks, strict=True)]


def _dynamics_order(dynamics: str) -> tuple[int, str]:
    """Sort key of a dynamics version: the newest (``v2`` before ``v1``) first."""
    match = re.fullmatch(r"v(\d+)", dynamics)
    return (-int(match.group(1)) if match else 1, dynamics)


def dynamics_groups(rows: Sequence[Row]) -> list[tuple[str, list[Row]]]:
    """The rows of each dynamics, in their order, the newest dynamics first."""
    groups: dict[str, list[Row]] = {}
    for row in rows:
        groups.setdefault(row.dynamics, []).append(row)
    return sorted(groups.items(), key=lambda g: _dynamics_order(g[0]))


def _refuse_repeated(folders: Sequence[Path]) -> None:
    """Refuse a folder given twice (by one path or two paths to it): its rows would count twice.

    Raises:
        InputError: Naming the folder as given (both ways when they differ).
    """
    seen: dict[Path, Path] = {}
    for folder in folders:
        first = seen.setdefault(folder.resolve(), folder)
        if first is not folder:
            also = "" if str(first) == str(folder) else f" (as {first} and {folder})"
            raise InputError(f"{folder}: the same folder is given twice{also}; give each once")


def leaderboard_rows(folders: Sequence[Path]) -> tuple[list[Row], list[VerifiedResults]]:
    """Verify every folder, then rank every method of every folder among its dynamics' rows.

    Returns:
        The rows of the newest dynamics ranked, then those of the next, and so on; and the
        verified folders.

    Raises:
        InputError: A folder is missing or has no results; or the same folder is given twice.
        FileFormatError: A folder failed a check (:func:`verify_results`).
    """
    _refuse_repeated(folders)
    verified = [verify_results(f) for f in folders]
    rows = merge_reused([method_row(v, m) for v in verified for m in v.methods.values()])
    return [r for _, group in dynamics_groups(rows) for r in rank_rows(group)], verified


# --- the page -------------------------------------------------------------------------------------


def _cell(row: Row, suite: str, metric: str) -> str:
    c = row.cells.get((suite, metric))
    if c is None:
        return "not run"
    scale, fmt = (100.0, "{:.1f}") if metric == "success" else (1.0, "{:.3f}")
    point = fmt.format(scale * c.point)
    return f"{point} [{fmt.format(scale * c.low)}, {fmt.format(scale * c.high)}]"


def _runs(row: Row) -> str:
    return f"{row.runs} seeds" if row.seeded else "planner, 1 run"


def _rank(rows: Sequence[Row], row: Row) -> str:
    tied = sum(r.rank == row.rank for r in rows) > 1
    return f"={row.rank}" if tied else str(row.rank)


def _robust(row: Row) -> str:
    if row.robustness is None:
        return "not run"
    score, runs = row.robustness
    return f"{100 * score:.1f} ({runs} of {row.runs} runs)"


def _link(folder: str, page: Path) -> str:
    """The folder, linked to its report relative to the page."""
    target = os.path.relpath(Path(folder) / "report.md", page.parent).replace(os.sep, "/")
    return f"[{Path(folder).as_posix()}]({target})"


def _folders(row: Row, page: Path) -> str:
    """The row's folder, then those that hold the same runs, each linked to its report."""
    also = ", ".join(_link(f, page) for f in row.also)
    return _link(row.folder, page) + (f" (also {also})" if also else "")


def table(rows: Sequence[Row], page: Path) -> list[str]:
    """The full table: every metric on every suite, steps, wall time, robustness."""
    head = ["rank", "method", "folder", "runs"]
    head += [f"{s} {name}" for s in SUITES for _, name in METRICS]
    head += ["steps per run", "wall time per run", "robustness (success %)"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for row in rows:
        cells = [_rank(rows, row), f"`{row.label}`", _folders(row, page), _runs(row)]
        cells += [_cell(row, s, m) for s in SUITES for m, _ in METRICS]
        cells += [f"{row.steps:,.0f}" if row.steps is not None else "none (planner)"]
        cells += [f"{row.wall_s / 60:.1f} min" if row.wall_s is not None else "not recorded"]
        cells += [_robust(row)]
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def top_rows(rows: Sequence[Row], page: Path, count: int = README_ROWS) -> list[str]:
    """The first rows, success on each suite: the README's short table."""
    head = ["rank", "method", "folder", "runs", *(f"{s} success %" for s in SUITES)]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for row in rows[:count]:
        cells = [_rank(rows, row), f"`{row.label}`", _folders(row, page), _runs(row)]
        lines.append("| " + " | ".join(cells + [_cell(row, s, "success") for s in SUITES]) + " |")
    return lines


def _dynamics_tables(rows: Sequence[Row], page: Path) -> list[str]:
    """A heading and the table of each dynamics' rows, the newest dynamics first."""
    lines: list[str] = []
    for i, (dynamics, group) in enumerate(dynamics_groups(rows)):
        what = "the current envs" if dynamics == DYNAMICS else f"superseded by {DYNAMICS}"
        if i:
            what += "; not comparable with the rows above"
        lines += [f"### On the {dynamics} dynamics ({what})", "", *table(group, page), ""]
    return lines


def _folder_lines(verified: Sequence[VerifiedResults]) -> list[str]:
    lines = [
        "| folder | command | commit | dynamics | machine | suites (digest) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for v in verified:
        prov = v.meta["provenance"]
        hw = prov["hardware"]
        machine = f"{hw.get('cpu', '?')}, {hw.get('cores', '?')} cores"
        digests = ", ".join(f"{s} `{v.meta['suite_hashes'][s][:12]}`" for s in v.suites)
        lines.append(
            f"| `{v.directory}` | `{v.meta.get('command', '')}` | `{prov['git_commit'][:10]}` "
            f"| {v.dynamics} | {machine} | {digests} |"
        )
    return lines


def page_text(rows: Sequence[Row], verified: Sequence[VerifiedResults], page: Path) -> str:
    """The whole leaderboard page (``page`` is where it goes: its links are relative to it)."""
    folders = " ".join(str(v.directory) for v in verified)
    lines = [
        "# Leaderboard",
        "",
        "<!-- written by p3at leaderboard from the committed results; do not edit -->",
        "",
        f"Written by `p3at leaderboard {folders} --out {page.as_posix()}` from each folder's "
        "`results/` (the per-episode results and `meta.json` that `p3at bench report` rebuilds "
        "the folder's report from); the same command writes this page again, byte for byte "
        "(with `--readme README.md` also the README's top rows).",
        "",
        f"**Ranked by success on `{PRIMARY_SUITE}`**, the frozen suite of the difficulty the "
        "presets train on. Each cell is the mean over the method's seeds and the suite's "
        f"{BENCH_SUITE_SIZE} worlds, with the two-level 95% bootstrap interval (seeds and "
        "worlds resampled crossed, `mean_ci` of `p3at_mj_train.bench.statistics.inference`): "
        "it holds for a retrained method on worlds drawn like these, and it is the interval "
        "the folder's own report gives (its suite table and *Methods ranked*). A planner "
        "(`apf`, `dwa`, their `-best` periods, `map`) is one deterministic run: its interval "
        "is over the worlds alone.",
        "",
        "**Ties**: rows are sorted by mean success on the primary suite; a row's rank is one "
        "plus the number of rows whose interval lies wholly above its own, the rule of the "
        "reports' *Methods ranked*, so rows whose intervals overlap share a rank, written "
        "`=N`. A tie says the runs cannot order the two rows, not that they are equal; the "
        "reports' Planners and statistics sections test pairs of methods.",
        "",
        "A method that appears in several folders has a row for each set of runs: where a "
        "folder reused another's finished jobs (`p3at bench --reuse`), the one set of runs is "
        "one row, the first folder's, the others named after it (the folder column). Steps "
        "and wall time are per run, on the folder's machine (below): a trained run's wall time "
        "is its training and evaluation, a planner's its evaluation. The robustness score is the "
        "mean success over the perturbed cells of a run's robustness sweep "
        f"(`results/<run>/{ROBUSTNESS_FILE}`, [docs/robustness.md](robustness.md)); "
        '"not run" where the folder has none.',
        "",
        "## Adding an entry",
        "",
        "1. Run `p3at bench --out OUT` with your method on the frozen suites (the default "
        "`--suite`; `bench-medium` at least); it writes `OUT/results/` with `meta.json` (the "
        "suites' digests, the seeds, the provenance).",
        "2. Check that `p3at bench report OUT` rebuilds its report from `OUT/results/` alone.",
        f"3. Run `p3at leaderboard {folders} OUT --out {page.as_posix()} --readme README.md`. "
        "Every folder is verified before anything is written: each frozen suite's recorded "
        "digest must be the shipped suite's, every run must hold one episode per shipped world "
        "in order, every job must have finished with the seeds `meta.json` names, and the "
        "provenance (commit, versions, hardware) must be there. A folder that fails is named "
        "in one line with the file, field and value, the command exits 2, and the page is "
        "left as it was.",
        "",
        "## Methods",
        "",
        "Rows are ranked only against rows on the same env dynamics (the folders' "
        "`provenance.dynamics`, the suffix of the env ids they drove): a change of dynamics "
        "changes every trajectory, so a table per dynamics, the newest first; the README shows "
        "the first.",
        "",
        *_dynamics_tables(rows, page),
        "## Folders",
        "",
        *_folder_lines(verified),
        "",
    ]
    return "\n".join(lines)


def readme_block(text: str, block: Sequence[str], path: Path) -> str:
    """``text`` with the lines between :data:`README_START` and :data:`README_END` replaced.

    Raises:
        InputError: The file lacks the two marker lines, in that order.
    """
    lines = text.split("\n")
    try:
        start = lines.index(README_START)
        end = lines.index(README_END, start)
    except ValueError:
        raise InputError(
            f"{path}: no leaderboard block (a line {README_START!r}, later {README_END!r})"
        ) from None
    return "\n".join([*lines[: start + 1], *block, *lines[end:]])


def render(
    folders: Sequence[Path], out: Path, readme: Path | None = None
) -> tuple[list[Row], dict[Path, str]]:
    """Verify the folders and compose the page and, with ``readme``, the README with its top rows.

    Returns:
        The ranked rows, and each file to write with its text.

    Raises:
        InputError: A folder is missing or has no results, or the README has no leaderboard
            block.
        FileFormatError: A folder failed a check.
    """
    rows, verified = leaderboard_rows(folders)
    files = {out: page_text(rows, verified, out)}
    if readme is not None:
        if not readme.is_file():
            raise InputError(f"--readme {readme}: no such file")
        link = os.path.relpath(out, readme.parent).replace(os.sep, "/")
        dynamics, newest = dynamics_groups(rows)[0]
        block = [f"On the {dynamics} dynamics:", "", *top_rows(newest, readme), ""]
        block += [f"All {len(rows)} rows: [{link}]({link})."]
        files[readme] = readme_block(readme.read_text(encoding="utf-8"), block, readme)
    return rows, files


def write_leaderboard(folders: Sequence[Path], out: Path, readme: Path | None = None) -> list[Row]:
    """Write what :func:`render` composes; nothing is written unless every folder passes.

    Returns:
        The ranked rows.
    """
    rows, files = render(folders, out, readme)
    out.parent.mkdir(parents=True, exist_ok=True)
    for path, text in files.items():
        write_text(path, text, "the leaderboard")
    log.info("leaderboard: %d rows from %d folders -> %s", len(rows), len(folders), out)
    return rows


__all__ = [
    "DEFAULT_FOLDERS",
    "DEFAULT_OUT",
    "README_END",
    "README_START",
    "Row",
    "dynamics_groups",
    "leaderboard_rows",
    "method_row",
    "page_text",
    "rank_rows",
    "render",
    "top_rows",
    "write_leaderboard",
]
