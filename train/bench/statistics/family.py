"""The claims a report judges, named in advance, their tests, and Holm over the family.

The family is the paper's own claims, one set per preset compared with the baseline:

- **primary**: learning speed, ``early_success_auc`` (the mean validation success over the early
  window, :func:`p3at_mj_train.bench.statistics.learning_speed.early_success_auc`);
- **secondary**: the average TD loss and the average episode reward (relative to the baseline,
  as the paper states them), path length and turning points (on the worlds every run of both
  presets solved, over every suite).

Each is a per-seed comparison (for the path metrics: each run's mean over those worlds) tested by
:func:`p3at_mj_train.bench.statistics.permutation.two_sample` (path metrics:
:func:`p3at_mj_train.bench.statistics.twolevel.crossed_difference`). Holm's correction runs over
the primary claims of every preset compared with the same baseline, and separately over every
secondary claim of every such preset. A verdict's words come from
:func:`p3at_mj_train.bench.statistics.inference.judge`, its equivalence margin from
:data:`SMALLEST_EFFECTS`. Success, SPL and the BARN score per suite are described, A minus B with
the calibrated two-level interval (:func:`descriptive`), outside the family: they are nearly one
claim three times and the paper makes none of them.

Every test draws from its own generator, :func:`p3at_mj_train.bench.statistics.permutation.
claim_rng` of the report's seed and the names ``(A, B, claim)``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.inference import (
    PRIMARY_METRIC,
    Claim,
    Verdict,
    holm,
    verdict_of,
)
from p3at_mj_train.bench.statistics.learning_speed import early_success_auc
from p3at_mj_train.bench.statistics.permutation import TwoSample, claim_rng, two_sample
from p3at_mj_train.bench.statistics.twolevel import crossed_difference

PAPER_EARLY_EFFECT = 0.026
"""The paper's speed-up (its classic curve stable after about 270 episodes, the APF one after 200:
1.35x) in the primary metric's units: the mean early validation success gained by running the
committed classic curves of ``docs/bench-ours`` 1.35x faster in time (+0.0258, ``python
benchmarks/power.py --other improved`` at the revision that fixed it, before the reruns)."""

SMALLEST_EFFECTS: dict[str, float] = {
    PRIMARY_METRIC: 0.025,
    "avg_loss": 0.10,
    "avg_reward": 0.05,
    "path_length": 0.5,
    "turning_points": 0.5,
}
"""The smallest effect of interest of each claim, on its difference's scale, fixed before the
runs: 2.5 points of mean early validation success (just under the paper's own effect,
:data:`PAPER_EARLY_EFFECT`, so that "equivalent" rules the paper's speed-up out); 10% of the
baseline's average loss and 5% of its average reward (relative claims); half a metre of path;
half a turning point. Within it a difference counts as equivalent."""

PATH_METRICS: tuple[tuple[str, str], ...] = (
    ("path_length", "drives shorter paths"),
    ("turning_points", "turns fewer times"),
)
"""Episode metrics in the family, compared on the worlds every run of both presets solved."""

DESCRIBED: tuple[str, ...] = ("success", "spl", "barn_score")
"""Per-suite metrics described with an interval, outside the family."""


def family_claims(paper: Mapping[str, float]) -> list[Claim]:
    """The claims of one preset against the baseline, primary first.

    Args:
        paper: The paper's relative effects: ``avg_loss`` (-0.3687) and ``avg_reward`` (+0.1296).
    """
    m = SMALLEST_EFFECTS
    return [
        Claim(
            PRIMARY_METRIC,
            "learns faster (mean validation success over the early window)",
            PAPER_EARLY_EFFECT,
            +1,
            margin=m[PRIMARY_METRIC],
            better="faster",
            worse="slower",
        ),
        Claim(
            "avg_loss", "has a lower average TD loss", paper["avg_loss"], -1, True, m["avg_loss"]
        ),
        Claim(
            "avg_reward",
            "has a higher average episode reward",
            paper["avg_reward"],
            +1,
            True,
            m["avg_reward"],
        ),
        *(
            Claim(key, f"{text} (worlds every run of both solved)", None, -1, margin=m[key])
            for key, text in PATH_METRICS
        ),
    ]


def early_per_seed(runs: Path, label: str, jobs: Sequence[dict[str, Any]]) -> list[float]:
    """Each finished seed's ``early_success_auc`` (NaN for a run without validations)."""
    return [
        early_success_auc(runs / f"{label}-s{job['job']['seed']}" / "run", job["job"].get("config"))
        for job in jobs
    ]


def suite_runs(jobs: Sequence[dict[str, Any]], suite: str) -> list[list[dict[str, Any]]]:
    """The episodes of every job evaluated on ``suite`` (``metrics.json``'s ``episode_results``)."""
    return [j["eval"][suite]["episode_results"] for j in jobs if suite in j["eval"]]


def _finite(values: Sequence[float | None]) -> list[float]:
    return [float(v) for v in values if v is not None and math.isfinite(float(v))]


def solved_cells(
    a_jobs: Sequence[dict[str, Any]],
    b_jobs: Sequence[dict[str, Any]],
    suites: Sequence[str],
    metric: str,
) -> tuple[NDArray[np.float64], NDArray[np.float64], list[str]]:
    """Both presets' ``(seeds, worlds)`` values on the worlds every run of both solved.

    Returns:
        A's matrix, B's matrix and the ``suite:world`` ids of their columns (all suites).
    """
    cols_a, cols_b, names = [], [], []
    for suite in suites:
        ra, rb = suite_runs(a_jobs, suite), suite_runs(b_jobs, suite)
        if len(ra) != len(a_jobs) or len(rb) != len(b_jobs) or not ra or not rb:
            continue
        worlds = [e["world_id"] for e in ra[0]]
        xa, xb = runs_matrix(ra, metric, worlds), runs_matrix(rb, metric, worlds)
        keep = np.asarray(np.isfinite(xa).all(axis=0) & np.isfinite(xb).all(axis=0), dtype=bool)
        cols_a.append(xa[:, keep])
        cols_b.append(xb[:, keep])
        names += [f"{suite}:{w}" for w, k in zip(worlds, keep.tolist(), strict=True) if k]
    if not names:
        return np.zeros((len(a_jobs), 0)), np.zeros((len(b_jobs), 0)), []
    return np.concatenate(cols_a, axis=1), np.concatenate(cols_b, axis=1), names


def claim_tests(
    a: Mapping[str, Any],
    b: Mapping[str, Any],
    suites: Sequence[str],
    seed: int,
) -> tuple[dict[str, TwoSample | None], dict[str, int]]:
    """Every family claim's test of preset ``a`` against ``b`` (None: too few runs to test).

    Args:
        a: ``{"label", "jobs", "early": per-seed primary, "numbers": preset_numbers}`` of A.
        b: The same for B.
        suites: Suite keys.
        seed: The report's seed (each claim's generator derives from it and the names).

    Returns:
        Claim name -> test, and for each path metric the number of worlds it compared.
    """
    tests: dict[str, TwoSample | None] = {}
    margins = SMALLEST_EFFECTS

    def rng(name: str) -> np.random.Generator:
        return claim_rng(seed, a["label"], b["label"], name)

    xa, xb = _finite(a["early"]), _finite(b["early"])
    tests[PRIMARY_METRIC] = (
        two_sample(xa, xb, rng(PRIMARY_METRIC), margin=margins[PRIMARY_METRIC])
        if min(len(xa), len(xb)) >= 2
        else None
    )
    for key in ("avg_loss", "avg_reward"):
        xa = _finite(a["numbers"][key]["per_seed"])
        xb = _finite(b["numbers"][key]["per_seed"])
        ok = min(len(xa), len(xb)) >= 2
        tests[key] = (
            two_sample(xa, xb, rng(key), relative=True, margin=margins[key]) if ok else None
        )
    worlds: dict[str, int] = {}
    for key, _ in PATH_METRICS:
        ma, mb, names = solved_cells(a["jobs"], b["jobs"], suites, key)
        worlds[key] = len(names)
        ok = bool(names) and min(ma.shape[0], mb.shape[0]) >= 2
        tests[key] = crossed_difference(ma, mb, rng(key), margin=margins[key]) if ok else None
    return tests, worlds


def descriptive(
    a: Mapping[str, Any], b: Mapping[str, Any], suites: Sequence[str], seed: int
) -> dict[str, TwoSample]:
    """Success, SPL and BARN score per suite, A minus B, worlds paired (``suite:metric`` keys)."""
    out: dict[str, TwoSample] = {}
    for suite in suites:
        ra, rb = suite_runs(a["jobs"], suite), suite_runs(b["jobs"], suite)
        if min(len(ra), len(rb)) < 2:
            continue
        worlds = [e["world_id"] for e in ra[0]]
        for metric in DESCRIBED:
            key = f"{suite}:{metric}"
            out[key] = crossed_difference(
                runs_matrix(ra, metric, worlds),
                runs_matrix(rb, metric, worlds),
                claim_rng(seed, a["label"], b["label"], key),
            )
    return out


def judge_family(
    tests: Mapping[str, Mapping[str, TwoSample | None]], claims: Sequence[Claim]
) -> dict[str, list[Verdict]]:
    """Every preset's verdicts, Holm-corrected over the family of all presets compared.

    Args:
        tests: Preset -> claim name -> its test (None: not tested), every preset against the
            same baseline.
        claims: The claims (:func:`family_claims`), primary first.

    Returns:
        Preset -> one verdict per claim, in the claims' order.
    """
    families: dict[str, dict[str, float]] = {"primary": {}, "secondary": {}}
    for label, by_claim in tests.items():
        for claim in claims:
            t = by_claim.get(claim.name)
            if t is not None and not math.isnan(t.point):
                family = "primary" if claim.name == PRIMARY_METRIC else "secondary"
                families[family][f"{label}\x1f{claim.name}"] = t.p_value
    adjusted = {k: v for fam in families.values() for k, v in holm(fam).items()}
    out: dict[str, list[Verdict]] = {}
    for label, by_claim in tests.items():
        out[label] = []
        for claim in claims:
            primary = claim.name == PRIMARY_METRIC
            out[label].append(
                verdict_of(
                    claim,
                    by_claim.get(claim.name),
                    adjusted.get(f"{label}\x1f{claim.name}", math.nan),
                    primary,
                    "primary" if primary else "secondary",
                )
            )
    return out


def family_sizes(verdicts: Mapping[str, Sequence[Verdict]]) -> dict[str, int]:
    """How many tests each Holm family holds (a claim not tested is in none)."""
    sizes = {"primary": 0, "secondary": 0}
    for rows in verdicts.values():
        for v in rows:
            if v.verdict != "not tested":
                sizes[v.family] += 1
    return sizes
