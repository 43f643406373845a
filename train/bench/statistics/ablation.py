"""The benchmark report's ablations: what each variant of a preset changes, tested.

Two kinds, each ablation a Holm family of its own at 5%, apart from the paper's claims:

* The **shaping ablation** (:func:`shaping_ablation`): the shaped presets that vary one shaping
  field of the first shaped preset (:func:`p3at_mj_train.bench.report.scores.pick_ablation`),
  each tested against it on the primary metric (the early learning speed), SPL on each suite
  described.
* The **ingredient ablation** (:func:`ingredient_ablation`): a preset and its variants that each
  remove one ingredient (:data:`p3at_mj_train.config.INGREDIENT_ABLATIONS`: ``strong`` without
  its dueling head, its width, its hard training worlds, its shaping). Such variants can train on
  other worlds than the preset, so their validation curves are not comparable; the test is of
  what the preset is for, success on the frozen suite of its own training difficulty
  (:func:`judged_suite`: ``bench-hard`` for ``strong``), each variant minus the preset, worlds
  paired (:func:`p3at_mj_train.bench.statistics.twolevel.crossed_difference`: a permutation test
  over seed labels, the two-level interval). Success and SPL on every suite are described with
  their two-level intervals. A variant judged *worse* says the ingredient it removes helps.

Every test draws from its own stream (:func:`~p3at_mj_train.bench.statistics.permutation.
claim_rng`), so a variant added or missing changes no other variant's numbers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any, NamedTuple

from p3at_mj_train.bench.statistics.comparable import runs_matrix
from p3at_mj_train.bench.statistics.family import descriptive, family_claims, suite_runs
from p3at_mj_train.bench.statistics.inference import (
    PRIMARY_METRIC,
    Claim,
    holm,
    p_shown,
    p_text,
    verdict_of,
    verdict_words,
)
from p3at_mj_train.bench.statistics.inference import shown as shown_diff
from p3at_mj_train.bench.statistics.permutation import TwoSample, claim_rng, two_sample
from p3at_mj_train.bench.statistics.twolevel import crossed_difference

INGREDIENT_MARGIN = 0.05
"""The smallest effect of interest of an ingredient, in success on the judged suite, fixed before
the runs: 5 points, the margin the presets' comparisons with the planners use. Within it a
variant counts as equivalent to the preset."""


class Ablation(NamedTuple):
    """A preset and the variants a report compares with it.

    Attributes:
        reference: The preset varied.
        variants: Variant label -> what it changes (``"field a -> b, ..."``), in report order.
    """

    reference: str
    variants: dict[str, str]


def shaping_ablation(
    ablation: Ablation,
    arms: dict[str, dict[str, Any]],
    suites: Sequence[str],
    seed: int,
    data: dict[str, Any],
    md: list[str],
) -> None:
    """Each shaping variant against the preset it varies: what the changed field does.

    One family of its own: the variants' primary-metric tests, Holm-corrected together; SPL on
    each suite is described with its two-level interval, not judged. Adds ``data["ablation"]``
    and the section's markdown to ``md``.
    """
    reference, variants = ablation
    ref = arms[reference]
    claim = family_claims({"avg_loss": 0.0, "avg_reward": 0.0})[0]
    tests: dict[str, TwoSample | None] = {}
    spl: dict[str, dict[str, TwoSample]] = {}
    for label in variants:
        if label not in arms:
            continue
        own = arms[label]
        xa = [v for v in own["early"] if math.isfinite(v)]
        xb = [v for v in ref["early"] if math.isfinite(v)]
        rng = claim_rng(seed, "ablation", label, reference, PRIMARY_METRIC)
        tests[label] = (
            two_sample(xa, xb, rng, margin=claim.margin) if min(len(xa), len(xb)) >= 2 else None
        )
        spl[label] = _by_suite(descriptive(own, ref, suites, seed), "spl")
    adjusted = holm({k: t.p_value for k, t in tests.items() if t is not None})
    rows, table = {}, []
    shown = [s for s in suites if any(s in cells for cells in spl.values())]
    for label, test in tests.items():
        v = verdict_of(claim, test, adjusted.get(label, math.nan), True, "ablation")
        rows[label] = {
            "changes": variants[label],
            "test": v.to_dict(),
            "spl": {k: t.to_dict() for k, t in spl[label].items()},
        }
        table.append(
            f"| {label} | {variants[label]} | {_judged_cells(v)} | "
            + " | ".join(_cell(spl[label].get(s)) for s in shown)
            + " |"
        )
    data["ablation"] = {"reference": reference, "variants": rows}
    md.extend(
        [
            "",
            f"## Ablations: each shaping variant against {reference}",
            "",
            f"What one shaping field does: each variant minus {reference}, in the primary metric "
            f"(`{PRIMARY_METRIC}`; permutation tests over seed labels, the variants' tests a Holm "
            "family of their own, at 5%) and in SPL on each suite (two-level interval, paired by "
            "world; described, not judged).",
            "",
            "| variant | changes | difference [95%] | p | p (Holm) | verdict | "
            + " | ".join(f"SPL on {s} [95%]" for s in shown)
            + " |",
            "| --- | --- | --- | --- | --- | --- | " + " | ".join("---" for _ in shown) + " |",
            *table,
        ]
    )


def judged_suite(difficulty: str, suites: Sequence[str]) -> str | None:
    """The suite an ingredient ablation is judged on.

    The first suite whose name ends in the reference preset's training difficulty (``bench-hard``
    for ``hard``), else the last suite (the benchmark's hardest by its default order); None
    without suites.
    """
    for suite in suites:
        if suite.endswith(f"-{difficulty}"):
            return suite
    return suites[-1] if suites else None


def ingredient_ablation(
    ablation: Ablation,
    difficulty: str,
    arms: dict[str, dict[str, Any]],
    suites: Sequence[str],
    seed: int,
    data: dict[str, Any],
    md: list[str],
) -> None:
    """Each variant that removes an ingredient against the preset: what the ingredient buys.

    One family per reference preset: each variant's success on :func:`judged_suite` minus the
    preset's, Holm-corrected together; success and SPL on every suite described. Adds
    ``data["ingredients"][reference]`` and the section's markdown to ``md``.

    Args:
        ablation: The preset and its variants.
        difficulty: The preset's training difficulty (picks the judged suite).
        arms: Label -> ``{"label", "jobs", ...}`` of every preset with finished runs.
        suites: Suite keys.
        seed: The report's seed.
        data: The statistics section's numbers (``"ingredients"`` is added).
        md: The claims' markdown (the section is appended).
    """
    reference, variants = ablation
    suite = judged_suite(difficulty, suites)
    if reference not in arms or suite is None:
        return
    ref = arms[reference]
    claim = Claim(f"success on {suite}", f"success on {suite}", None, +1, margin=INGREDIENT_MARGIN)
    tests: dict[str, TwoSample | None] = {}
    described: dict[str, dict[str, dict[str, TwoSample]]] = {}
    for label in variants:
        if label not in arms:
            continue
        test = tests[label] = _suite_test(arms[label], ref, suite, seed)
        pairs = descriptive(arms[label], ref, suites, seed)
        described[label] = {m: _by_suite(pairs, m) for m in ("success", "spl")}
        if test is not None:  # one number for the judged cell in both tables
            described[label]["success"][suite] = test
    adjusted = holm({k: t.p_value for k, t in tests.items() if t is not None})
    rows: dict[str, Any] = {}
    judged_rows, described_rows = [], []
    for label, test in tests.items():
        v = verdict_of(claim, test, adjusted.get(label, math.nan), True, "ingredients")
        rows[label] = {
            "changes": variants[label],
            "test": v.to_dict(),
            **{
                m: {k: t.to_dict() for k, t in cells.items()}
                for m, cells in described[label].items()
            },
        }
        judged_rows.append(f"| {label} | {variants[label]} | {_judged_cells(v, _fixed)} |")
        for s in suites:
            cells = [described[label][m].get(s) for m in ("success", "spl")]
            if any(c is not None for c in cells):
                described_rows.append(f"| {label} | {s} | {_cell(cells[0])} | {_cell(cells[1])} |")
    tested = [t for t in tests.values() if t is not None]
    data.setdefault("ingredients", {})[reference] = {
        "suite": suite,
        "margin": INGREDIENT_MARGIN,
        "variants": rows,
    }
    own = suite.endswith(f"-{difficulty}")
    which = (
        f"the suite of {reference}'s own training difficulty"
        if own
        else f"the benchmark's last suite (none is named for {reference}'s training difficulty, "
        f"{difficulty})"
    )
    md.extend(
        [
            "",
            f"## Ablation: each ingredient of {reference} removed in turn",
            "",
            f"What each ingredient buys: each variant minus {reference} in success on {suite}, "
            f"{which}; the variants' tests one Holm family of their own, at 5%. p: the exact "
            "mid-p permutation test over seed labels (about at its level) that the variant's "
            f"runs and {reference}'s are alike on these worlds, each run's mean over them, the "
            "worlds paired; Welch's p beside it as a check. The interval adds the variance "
            "another draw of worlds brings, so it can hold 0 where p is small; TOST "
            f"(*equivalent* within ±{INGREDIENT_MARGIN}) reads that interval. A variant judged "
            "*worse* says that the ingredient it removes helps, *better* that it hurts. "
            + _power_text(tested),
            "",
            f"| variant | changes | success on {suite}, variant - {reference} [95%] | p | "
            "p (Holm) | verdict | Welch p |",
            "| --- | --- | --- | --- | --- | --- | --- |",
            *judged_rows,
            "",
            f"Described, not judged (variant minus {reference}, two-level interval, paired by "
            "world):",
            "",
            "| variant | suite | success [95%] | SPL [95%] |",
            "| --- | --- | --- | --- |",
            *described_rows,
        ]
    )


def _suite_test(a: dict[str, Any], b: dict[str, Any], suite: str, seed: int) -> TwoSample | None:
    """A minus B in success on one suite, worlds paired; None with fewer than 2 runs a side."""
    ra, rb = suite_runs(a["jobs"], suite), suite_runs(b["jobs"], suite)
    if min(len(ra), len(rb)) < 2:
        return None
    worlds = [e["world_id"] for e in ra[0]]
    return crossed_difference(
        runs_matrix(ra, "success", worlds),
        runs_matrix(rb, "success", worlds),
        claim_rng(seed, "ingredients", a["label"], b["label"], suite),
        margin=INGREDIENT_MARGIN,
    )


def _power_text(tested: Sequence[TwoSample]) -> str:
    """What the family can see: the smallest p the exact test gives at these seeds, after Holm."""
    if not tested:
        return ""
    n_a = min(t.n_a for t in tested)
    n_b = min(t.n_b for t in tested)
    splits = math.comb(n_a + n_b, n_a)
    # mid-p: the observed split counts half, and so does its mirror where the groups are equal
    smallest = (1.0 if n_a == n_b else 0.5) / splits
    family = len(tested)
    return (
        f"With {n_a} seeds against {n_b}, the smallest p the test gives is {smallest:.4f} "
        f"({splits} splits), {min(1.0, family * smallest):.4f} after Holm over {family} "
        "variant(s): a variant is judged only where its seeds and the preset's separate almost "
        "wholly, and at 5 seeds a side a 10-point effect is seen about half the time where the "
        "seeds spread by 0.05 and seldom where they spread by 0.10 (docs/benchmark.md); "
        "*inconclusive* is the expected reading of a small effect."
    )


def _by_suite(described: dict[str, TwoSample], metric: str) -> dict[str, TwoSample]:
    """Suite -> one metric's test, from ``suite:metric`` keys (:func:`descriptive`'s)."""
    return {k.split(":")[0]: t for k, t in described.items() if k.endswith(f":{metric}")}


def _fixed(value: float) -> str:
    return "n/a" if math.isnan(value) else f"{value:+.3f}"


def _judged_cells(v: Any, number: Callable[[float], str] | None = None) -> str:
    """Difference [interval] | p | p (Holm) | verdict (| Welch p, with ``number``) of a verdict.

    ``number`` formats the difference (the shaping ablation's table, without it, prints three
    significant digits and no Welch p, as its committed reports do).
    """
    t = v.test
    fmt = number or (lambda x: shown_diff(x, False))
    cells = (
        f"{fmt(t.point)} [{fmt(t.low)}, {fmt(t.high)}] "
        f"| {p_shown(t.p_value, t.p_mc_se, t.exact)} | {p_text(v.p_adjusted)} "
        f"| {verdict_words(v)}"
    )
    return cells if number is None else f"{cells} | {p_text(t.welch_p)}"


def _cell(t: TwoSample | None) -> str:
    return "-" if t is None else f"{t.point:+.3f} [{t.low:+.3f}, {t.high:+.3f}]"


__all__ = [
    "INGREDIENT_MARGIN",
    "Ablation",
    "ingredient_ablation",
    "judged_suite",
    "shaping_ablation",
]
