"""The statistics of the difference: coverage at the benchmark's sizes, verdicts, Holm, PoI."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p3at_mj_train.bench.statistics.family import judge_family
from p3at_mj_train.bench.statistics.inference import (
    VERDICTS,
    Claim,
    crossed_means,
    difference,
    draw_counts,
    holm,
    judge,
    mean_ci,
    performance_profile,
    probability_of_improvement,
    verdict_of,
    verdict_table,
)
from p3at_mj_train.bench.statistics.permutation import TwoSample, two_sample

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


def test_a_real_difference_is_found_and_the_direction_decides() -> None:
    rng = np.random.default_rng(5)
    a = population_draw(rng)
    b = a * (rng.random(a.shape) < 0.7)  # B loses 30% of A's successes on the same worlds
    d = difference(a, b, rng, samples=1000)
    assert d.low > 0 and d.p_value < 0.01
    assert len(d.per_world) == WORLDS and min(d.per_world) >= 0
    rel = difference(a, b, rng, relative=True, samples=1000)
    assert rel.low < 1 / 0.7 - 1 < rel.high  # A / B - 1 with B = 0.7 A


def test_verdicts_read_the_direction_equivalence_and_inconclusive() -> None:
    rng = np.random.default_rng(5)
    a, b = rng.normal(1.3, 0.1, 10), rng.normal(1.0, 0.1, 10)
    test = two_sample(a, b, rng, relative=True, margin=0.05, samples=999)
    higher = Claim("higher", "A is higher", 0.3, +1, relative=True, margin=0.05)
    lower = Claim("lower", "A is lower", -0.2, -1, relative=True, better="faster", worse="slower")
    assert judge(higher, test, test.p_value) == "better"
    assert judge(lower, test, test.p_value) == "slower"
    out = [verdict_of(higher, test, test.p_value, True, "primary")]
    assert out[0].paper_inside is True
    # the same data, no difference between the arms: within +-5% (TOST), or too few to tell
    c, d = rng.normal(1.0, 0.02, 10), rng.normal(1.0, 0.02, 10)
    same = two_sample(c, d, rng, relative=True, margin=0.05, samples=999)
    assert judge(higher, same, same.p_value) == "equivalent"
    few = two_sample(a[:3], b[:3] * 0 + a[3:6], rng, relative=True, margin=0.001, samples=999)
    assert judge(higher, few, few.p_value) == "inconclusive"
    assert judge(higher, None, math.nan) == "not tested"
    out.append(verdict_of(higher, same, same.p_value, False, "secondary"))
    table = verdict_table(out)
    assert "**higher** (primary)" in table and "equivalent within ±5.0%" in table
    assert "+30.0%" in table and "no difference" not in table
    assert {v.verdict for v in out} <= set(VERDICTS)


def test_relative_difference_against_a_zero_baseline_is_nan() -> None:
    d = difference([[1.0, 0.0]], [[0.0, 0.0]], np.random.default_rng(0), relative=True)
    assert math.isnan(d.point) and math.isnan(d.p_value)
    t = two_sample([1.0, 2.0], [0.0, 0.0], np.random.default_rng(0), relative=True)
    v = verdict_of(Claim("x", "t", 0.1, +1, relative=True), t, t.p_value, True, "primary")
    assert math.isnan(t.point) and v.verdict == "not tested" and v.paper_inside is None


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


def _test(p: float) -> TwoSample:
    """A test result with a positive difference and the given p-value (no margin)."""
    return TwoSample(
        1.0, 0.5, 1.5, p, 0.0, 10, True, math.nan, None, 3.0, 18.0, p, False, 10, 10, 99
    )


def test_the_family_is_corrected_across_presets_and_claims() -> None:
    from p3at_mj_train.bench.statistics.inference import PRIMARY_METRIC

    claims = [Claim(PRIMARY_METRIC, "faster", None, +1, better="faster")] + [
        Claim(n, n, None, +1) for n in ("a", "b")
    ]
    # two presets against one baseline: 2 primary tests, 4 secondary tests
    tests = {
        "x": {PRIMARY_METRIC: _test(0.03), "a": _test(0.02), "b": _test(0.04)},
        "y": {PRIMARY_METRIC: _test(0.02), "a": _test(0.02), "b": None},
    }
    out = {
        k: {v.name: (v.verdict, v.p_adjusted) for v in rows}
        for k, rows in judge_family(tests, claims).items()
    }
    # primary {0.03, 0.02}: Holm 0.04, 0.04; secondary {0.02, 0.02, 0.04}: 0.06 each
    assert out["x"][PRIMARY_METRIC] == ("faster", pytest.approx(0.04))
    assert out["y"][PRIMARY_METRIC] == ("faster", pytest.approx(0.04))
    # each secondary claim would pass alone; in the family of three none does
    assert out["x"]["a"] == ("inconclusive", pytest.approx(0.06))
    assert out["y"]["a"] == ("inconclusive", pytest.approx(0.06))
    assert out["x"]["b"] == ("inconclusive", pytest.approx(0.06))
    assert out["y"]["b"][0] == "not tested"
    alone = judge_family({"x": tests["x"]}, claims)
    assert [v.verdict for v in alone["x"]] == ["faster", "better", "better"]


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


def test_each_claim_draws_its_own_stream_so_other_presets_change_nothing() -> None:
    from p3at_mj_train.bench.statistics.family import claim_tests
    from p3at_mj_train.bench.statistics.permutation import claim_rng

    rng = np.random.default_rng(8)

    def arm(label: str, shift: float) -> dict:
        per_seed = lambda m: {"per_seed": list(rng.normal(m, 0.1, 10))}  # noqa: E731
        return {
            "label": label,
            "jobs": [{"eval": {}} for _ in range(10)],  # no suites: path claims not tested
            "early": list(rng.normal(0.6 + shift, 0.03, 10)),
            "numbers": {"avg_loss": per_seed(1.0 - shift), "avg_reward": per_seed(1.0)},
        }

    base, a, c = arm("base", 0.0), arm("a", 0.05), arm("c", -0.02)
    alone, _ = claim_tests(a, base, [], seed=0)
    claim_tests(c, base, [], seed=0)  # another preset's tests in between
    again, _ = claim_tests(a, base, [], seed=0)
    assert alone == again and alone["path_length"] is None
    other_seed, _ = claim_tests(a, base, [], seed=1)
    assert other_seed["avg_loss"].low != alone["avg_loss"].low  # the report's seed does matter
    draws = [claim_rng(0, "a", "base", name).random() for name in ("avg_loss", "avg_reward")]
    assert draws[0] != draws[1] and claim_rng(0, "a", "base", "avg_loss").random() == draws[0]
