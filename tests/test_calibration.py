"""Calibration of the verdicts' tests: false positives and coverage on simulated benchmarks.

The two-level checks draw binary outcomes with seed and world effects in the regimes the committed
reports show (:data:`p3at_mj_train.bench.statistics.calibration.REGIMES`); the per-seed checks draw
10 runs against 10 from normal and skewed populations. ``benchmarks/calibration.py`` runs the same
simulations on the percentile bootstrap the reports used before, which fails them.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from p3at_mj_train.bench.statistics.calibration import (
    REGIMES,
    Regime,
    coverage,
    draw_cell,
    draw_fixed,
    false_positive_rate,
    logit_params,
    population_difference,
)
from p3at_mj_train.bench.statistics.inference import difference
from p3at_mj_train.bench.statistics.permutation import claim_rng, permutation_p, two_sample
from p3at_mj_train.bench.statistics.twolevel import (
    DISCORDANT_WORLD,
    crossed_difference,
    fixed_difference,
    world_term,
)


def test_a_regime_has_the_success_and_seed_spread_it_names() -> None:
    rng = np.random.default_rng(0)
    for regime in (Regime(0.30, 0.15), Regime(0.98, 0.02)):
        cells = [draw_cell(rng, regime, rng.normal(0, 1.5, 200), 10) for _ in range(300)]
        success = np.mean([c.mean() for c in cells])
        spread = np.sqrt(np.mean([c.mean(axis=1).var(ddof=1) for c in cells]))
        assert success == pytest.approx(regime.success, abs=0.01)
        assert spread == pytest.approx(regime.seed_sd, rel=0.15)
    assert logit_params(0.5, 0.05)[0] == pytest.approx(0.0, abs=1e-6)  # symmetric population
    assert population_difference(Regime(0.5, 0.05), 0.3) > 0


def _permutation(
    a: np.ndarray, b: np.ndarray, rng: np.random.Generator
) -> tuple[float, float, float]:
    t = crossed_difference(a, b, rng, samples=99, splits=999)
    return t.p_value, t.low, t.high


def _interval(a: np.ndarray, b: np.ndarray, rng: np.random.Generator) -> tuple[float, float, float]:
    t = crossed_difference(a, b, rng, samples=999, splits=99)
    return t.p_value, t.low, t.high


@pytest.mark.slow
@pytest.mark.parametrize("regime", REGIMES, ids=lambda r: f"{r.success}-{r.seed_sd}")
def test_the_two_level_difference_is_calibrated(regime: Regime) -> None:
    """10 seeds x 200 worlds a side: A/A false positives 4-6% at 5%, coverage 93-97%."""
    name = f"{regime.success}-{regime.seed_sd}"
    fp = false_positive_rate(_permutation, regime, claim_rng(1, "fp", name), 2000)
    assert 0.04 <= fp <= 0.06, fp
    cov = coverage(_interval, regime, claim_rng(1, "coverage", name), 1000, delta=0.3)
    assert 0.93 <= cov <= 0.97, cov


def _against_fixed(
    a: np.ndarray, b: np.ndarray, rng: np.random.Generator
) -> tuple[float, float, float]:
    t = fixed_difference(a, b)
    return t.p_value, t.low, t.high


def _percentile(
    a: np.ndarray, b: np.ndarray, rng: np.random.Generator
) -> tuple[float, float, float]:
    d = difference(a, b, rng, samples=499)
    return d.p_value, d.low, d.high


@pytest.mark.slow
def test_a_preset_against_a_planner_holds_its_level_where_the_percentile_bootstrap_does_not() -> (
    None
):
    """10 seeds x 200 worlds against a deterministic method alike in expectation: 4-6% at 5%.

    Near success 1 (the easy suite) the level stays at or below 5% and the interval covers: without
    the discordant world in the world term it rejected 8-14% there and covered 87-94%.
    """
    for regime in (Regime(0.30, 0.15), Regime(0.90, 0.04), Regime(0.985, 0.01), Regime(0.99, 0.01)):
        rng = claim_rng(5, "planner", str(regime.success))
        fp = false_positive_rate(_against_fixed, regime, rng, 4000, fixed_b=True)
        low = 0.04 if regime.success < 0.95 else 0.0
        assert low <= fp <= 0.06, (regime, fp)
        cover_rng = claim_rng(7, "planner-cover", str(regime.success))
        cover = coverage(_against_fixed, regime, cover_rng, 2000, fixed_b=True)
        assert 0.93 <= cover <= 0.98, (regime, cover)
    # where the seeds spread most, the percentile bootstrap's ten seeds are under-dispersed
    old = false_positive_rate(
        _percentile, Regime(0.40, 0.15), claim_rng(6, "old", "0.4"), 3000, fixed_b=True
    )
    assert old > 0.06, old


def test_a_planner_has_the_populations_success_and_no_seed_level() -> None:
    rng = np.random.default_rng(8)
    regime = Regime(0.30, 0.15)
    rows = [draw_fixed(rng, regime, rng.normal(0, 1.5, 200)) for _ in range(300)]
    assert all(r.shape == (1, 200) for r in rows)
    assert np.mean(rows) == pytest.approx(regime.success, abs=0.01)


def test_the_difference_to_a_fixed_method_adds_the_world_term() -> None:
    rng = np.random.default_rng(9)
    a = rng.normal(0.0, 1.0, (10, 50)) + rng.normal(0.0, 0.2, (10, 1))
    b = rng.normal(0.0, 1.0, (1, 50))
    t = fixed_difference(a, b, margin=10.0)
    per_seed = a.mean(axis=1) - b.mean()
    se = np.sqrt(per_seed.var(ddof=1) / 10 + world_term(a, b) + DISCORDANT_WORLD / 50**2)
    assert world_term(a, b) > 0 and t.point == pytest.approx(per_seed.mean())
    assert 10 - 1 < t.welch_df < 10 - 1 + 50 - 1
    half = stats.t.ppf(0.975, t.welch_df) * se
    assert (t.low, t.high) == pytest.approx((t.point - half, t.point + half))
    assert t.p_value == pytest.approx(2 * stats.t.sf(abs(t.point) / se, t.welch_df))
    assert t.tost_p < 0.05 and t.n_b == 1 and t.splits == 0
    with pytest.raises(ValueError, match="expected"):
        fixed_difference(a, np.vstack([b, b]))


@pytest.mark.slow
@pytest.mark.parametrize("population", ["normal", "lognormal"])
def test_per_seed_tests_hold_their_level_and_cover(population: str) -> None:
    """10 runs against 10: the permutation test's false positives and the bootstrap-t coverage."""
    rng = claim_rng(2, population)

    def draw(n: int = 10) -> np.ndarray:
        return rng.normal(0.0, 1.0, n) if population == "normal" else rng.lognormal(0.0, 0.5, n)

    rejections = np.mean(
        [permutation_p(draw(), draw(), rng, splits=999)[0] < 0.05 for _ in range(2000)]
    )
    assert 0.04 <= rejections <= 0.06, rejections
    shift, covered = 0.4, 0
    for _ in range(1000):
        t = two_sample(draw() + shift, draw(), rng, samples=999, splits=99)
        covered += t.low <= shift <= t.high
    assert 0.93 <= covered / 1000 <= 0.97, covered / 1000


def test_the_world_term_sees_a_method_by_world_interaction_and_only_it() -> None:
    rng = np.random.default_rng(4)
    worlds = rng.normal(0.0, 1.0, 400)
    noise = lambda: rng.normal(0.0, 0.5, (10, 400))  # noqa: E731
    alike = world_term(worlds + noise(), worlds + noise())
    interaction = rng.normal(0.0, 0.3, 400)  # sigma2_wm = 0.09
    differ = world_term(worlds + interaction + noise(), worlds + noise())
    assert alike < 0.01 / 400 and differ == pytest.approx(0.09 / 400, rel=0.35)


def test_exact_enumeration_and_random_splits_agree() -> None:
    rng = np.random.default_rng(7)
    a, b = rng.normal(0.8, 1.0, 8), rng.normal(0.0, 1.0, 8)
    exact, se0, splits, is_exact = permutation_p(a, b, rng)
    assert is_exact and se0 == 0.0 and splits == 12_870  # C(16, 8)
    approx, se, _, is_random = permutation_p(a, b, rng, splits=40_000)
    assert not is_random and abs(approx - exact) < 4 * se
    # ties: two values only, every split of the same counts ties with the observed one
    p, *_ = permutation_p([0.0, 0.0, 1.0], [0.0, 1.0, 1.0], rng)
    assert 0.5 < p <= 1.0


def test_tost_p_grows_past_one_half_once_the_difference_lies_beyond_the_margin() -> None:
    rng = np.random.default_rng(3)
    a, b = rng.normal(1.0, 0.5, 10), rng.normal(0.0, 0.5, 10)
    d = float(a.mean() - b.mean())
    margins = (2.0 * abs(d), 1.2 * abs(d), abs(d), 0.8 * abs(d), 0.2 * abs(d))
    ps = [two_sample(a, b, claim_rng(1, "tost"), margin=m).tost_p for m in margins]
    assert ps == sorted(ps) and ps[0] < 0.05  # a narrower margin is harder to be within
    assert ps[2] == pytest.approx(0.5, abs=0.01)  # at the margin: half the pivot beyond it
    assert ps[3] > 0.5 and ps[4] > 0.95  # beyond it: the nearer one-sided test fails more
