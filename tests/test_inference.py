"""The statistics of the difference: coverage at the benchmark's sizes, the A/A test, Holm, PoI."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p3at_mj_train.bench.statistics.inference import (
    Claim,
    Difference,
    crossed_means,
    difference,
    draw_counts,
    holm,
    mean_ci,
    performance_profile,
    probability_of_improvement,
    verdict_table,
    verdicts,
)

SEEDS, WORLDS = 10, 200
"""The benchmark's real sizes: 10 seeds per preset, 200 worlds per frozen suite."""

WORLD_A, WORLD_B = 2.0, 1.0
"""World difficulty p_w ~ Beta(2, 1): mean 2/3, a wide spread of easy and hard worlds."""

SKILL = (0.7, 1.0)
"""A seed's skill q_s ~ Uniform(0.7, 1.0): mean 0.85."""

TRUE_MEAN = WORLD_A / (WORLD_A + WORLD_B) * sum(SKILL) / 2
"""The population success rate: E[p_w] E[q_s], p_w and q_s independent."""


def population_draw(rng: np.random.Generator, seeds: int = SEEDS, worlds: int = WORLDS):
    """One benchmark cell: each (seed, world) episode succeeds with probability q_s p_w."""
    p = rng.beta(WORLD_A, WORLD_B, size=worlds)
    q = rng.uniform(*SKILL, size=seeds)
    return (rng.random((seeds, worlds)) < q[:, None] * p[None, :]).astype(float)


def seed_only_ci(x: np.ndarray, rng: np.random.Generator, samples: int) -> tuple[float, float]:
    """The old interval: resample seeds, each seed's score its mean over the same worlds."""
    per_seed = x.mean(axis=1)
    means = per_seed[rng.integers(0, len(per_seed), (samples, len(per_seed)))].mean(axis=1)
    lo, hi = np.percentile(means, [2.5, 97.5])
    return float(lo), float(hi)


def test_crossed_means_equal_explicit_resampling() -> None:
    rng = np.random.default_rng(0)
    x = rng.random((4, 7))
    seeds = rng.integers(0, 4, (5, 4))
    worlds = rng.integers(0, 7, (5, 7))
    explicit = np.array([x[np.ix_(s, w)].mean() for s, w in zip(seeds, worlds, strict=True)])
    cs = np.stack([np.bincount(s, minlength=4) for s in seeds]).astype(float)
    cw = np.stack([np.bincount(w, minlength=7) for w in worlds]).astype(float)
    np.testing.assert_allclose(crossed_means(x, cs, cw), explicit)
    assert draw_counts(rng, 6, 3).sum(axis=1).tolist() == [6, 6, 6]


def test_two_level_interval_covers_the_population_mean_about_95_percent() -> None:
    rng = np.random.default_rng(2026)
    reps, samples = 300, 1000
    covered = seed_only = 0
    for _ in range(reps):
        x = population_draw(rng)
        covered += mean_ci(x, rng, samples=samples).contains(TRUE_MEAN)
        lo, hi = seed_only_ci(x, rng, samples)
        seed_only += lo <= TRUE_MEAN <= hi
    # 300 replications: the binomial standard error of a 95% rate is 1.3 points
    assert 0.91 <= covered / reps <= 0.985, covered / reps
    # the seed-only interval describes these 200 worlds, not the class: it covers far less
    assert seed_only / reps < 0.85, seed_only / reps


def test_aa_two_presets_differing_only_in_name_show_no_difference() -> None:
    """A/A on synthetic per-episode data: the same population, disjoint seeds, shared worlds.

    A real training A/A (two presets alike but for the name, trained on disjoint seeds) costs two
    full benchmarks; the per-episode data here stand in for it, drawn the way a real cell is.
    """
    rng = np.random.default_rng(14)
    p = rng.beta(WORLD_A, WORLD_B, size=WORLDS)  # the shared suite

    def preset() -> np.ndarray:  # a fresh set of seeds of the same method
        q = rng.uniform(*SKILL, size=SEEDS)
        return (rng.random((SEEDS, WORLDS)) < q[:, None] * p[None, :]).astype(float)

    a, b = preset(), preset()
    claims = [
        Claim("success", "A succeeds more often", None, +1),
        Claim("success_rel", "A succeeds 10% more often", 0.10, +1, relative=True),
        Claim("poi", "unused", None, +1),
    ]
    diffs = {
        "success": difference(a, b, rng, samples=1000),
        "success_rel": difference(a, b, rng, relative=True, samples=1000),
        "poi": difference(a.mean(axis=1), b.mean(axis=1), rng, samples=1000),
    }
    out = verdicts(claims, diffs, primary="success")
    assert [v.verdict for v in out] == ["no difference"] * 3
    poi = probability_of_improvement(a, b, rng, samples=500)
    assert poi.contains(0.5)

    # and the rate over many A/A pairs stays near the level (the test can fail: see below)
    false_alarms = 0
    for _ in range(100):
        d = difference(preset(), preset(), rng, samples=400)
        false_alarms += d.p_value < 0.05
    assert false_alarms <= 12


def test_a_real_difference_is_found_and_the_direction_decides() -> None:
    rng = np.random.default_rng(5)
    a = population_draw(rng)
    b = a * (rng.random(a.shape) < 0.7)  # B loses 30% of A's successes on the same worlds
    d = difference(a, b, rng, samples=1000)
    assert d.low > 0 and d.p_value < 0.01
    assert len(d.per_world) == WORLDS and min(d.per_world) >= 0
    rel = difference(a, b, rng, relative=True, samples=1000)
    assert rel.low < 1 / 0.7 - 1 < rel.high  # A / B - 1 with B = 0.7 A
    claims = [
        Claim("higher", "A is higher", 0.43, +1, relative=True),
        Claim("lower", "A is lower", -0.2, -1, relative=True),
    ]
    out = verdicts(claims, {"higher": rel, "lower": rel}, primary="higher")
    assert [v.verdict for v in out] == ["holds", "does not hold"]
    assert out[0].paper_inside is True and out[1].paper_inside is False
    table = verdict_table(out)
    assert "**higher** (primary)" in table and "does not hold" in table and "+43.0%" in table


def test_relative_difference_against_a_zero_baseline_is_nan() -> None:
    d = difference([[1.0, 0.0]], [[0.0, 0.0]], np.random.default_rng(0), relative=True)
    assert math.isnan(d.point) and math.isnan(d.p_value)
    (v,) = verdicts([Claim("x", "t", 0.1, +1, relative=True)], {"x": d}, primary="x")
    assert v.verdict == "no difference" and v.paper_inside is None


def test_difference_rejects_mismatched_worlds_and_bad_scores() -> None:
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="same worlds"):
        difference(np.zeros((3, 4)), np.zeros((3, 5)), rng)
    with pytest.raises(ValueError, match="finite"):
        mean_ci([1.0, math.nan], rng)


def test_holm_adjusts_step_down() -> None:
    adj = holm({"a": 0.01, "b": 0.04, "c": 0.03, "d": math.nan})
    assert adj["a"] == pytest.approx(0.03)  # 3 x 0.01
    assert adj["c"] == pytest.approx(0.06)  # 2 x 0.03
    assert adj["b"] == pytest.approx(0.06)  # max(0.04, 0.06): non-decreasing
    assert math.isnan(adj["d"])
    # Holm keeps a secondary claim that would pass alone from passing in a family of three
    claims = [Claim(n, n, None, +1) for n in ("p", "a", "b", "c")]
    diffs = {
        n: Difference(1.0, 0.5, 1.5, p, False, [])
        for n, p in zip("pabc", (0.04, 0.01, 0.04, 0.03), strict=True)
    }
    out = {v.name: v.verdict for v in verdicts(claims, diffs, primary="p")}
    assert out == {"p": "holds", "a": "holds", "b": "no difference", "c": "no difference"}


def test_probability_of_improvement_on_known_cases() -> None:
    rng = np.random.default_rng(1)
    ones, zeros = np.ones((5, 8)), np.zeros((4, 8))
    assert probability_of_improvement(ones, zeros, rng, samples=200).point == 1.0
    assert probability_of_improvement(ones, ones, rng, samples=200).point == 0.5
    a = np.array([[1.0, 0.0], [0.0, 0.0]])  # world 0: A wins half its pairs; world 1: ties
    b = np.zeros((3, 2))
    assert probability_of_improvement(a, b, rng, samples=200).point == pytest.approx(0.625)


def test_performance_profile_fractions_and_bands() -> None:
    rng = np.random.default_rng(3)
    x = np.tile(np.linspace(0.0, 1.0, 11), (4, 1))  # every seed scores 0, 0.1, ..., 1 on 11 worlds
    frac, lo, hi = performance_profile(x, [-0.1, 0.45, 1.0], rng, samples=500)
    np.testing.assert_allclose(frac, [1.0, 6 / 11, 0.0])
    assert lo[0] == hi[0] == 1.0 and lo[2] == hi[2] == 0.0
    assert lo[1] < frac[1] < hi[1]
