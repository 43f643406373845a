"""Learning speed on noisy synthetic validation curves with a known answer."""

from __future__ import annotations

import math

import numpy as np
import pytest

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj_train.bench.statistics.learning_speed import (
    ValidationCurve,
    area_under_curve,
    crossing,
    early_area,
    isotonic,
    median_ci,
    on_grid,
    read_validation,
    steps_to,
    summarize_speed,
)

TAU = 40_000.0
"""Time constant of the true success curve p(t) = 1 - exp(-t / TAU)."""

TOTAL, EVERY, VAL_WORLDS = 300_000, 5_000, 50
"""A run's budget, its validation period and the worlds of each validation."""

STEPS_PER_S = 1400.0
"""Synthetic wall clock: steps per second."""


def true_success(t: np.ndarray) -> np.ndarray:
    return 1.0 - np.exp(-t / TAU)


def noisy_curve(rng: np.random.Generator, tau: float = TAU) -> ValidationCurve:
    """A validation curve: at each validation, successes out of VAL_WORLDS ~ Binomial(p(t))."""
    steps = np.arange(0, TOTAL + 1, EVERY, dtype=float)
    p = 1.0 - np.exp(-steps / tau)
    success = rng.binomial(VAL_WORLDS, p) / VAL_WORLDS
    return ValidationCurve(steps, success, 0.8 * success, steps / STEPS_PER_S)


def test_isotonic_is_the_monotone_least_squares_fit() -> None:
    np.testing.assert_allclose(isotonic([0.0, 0.6, 0.2, 0.8, 0.7]), [0, 0.4, 0.4, 0.75, 0.75])
    np.testing.assert_allclose(isotonic([1.0, 2.0, 3.0]), [1, 2, 3])
    assert crossing([0, 10, 20], [0.0, 0.5, 1.0], 0.8) == pytest.approx(16.0)
    assert crossing([0, 10], [0.9, 1.0], 0.8) == 0.0
    assert math.isinf(crossing([0, 10], [0.1, 0.2], 0.8))


def test_steps_to_80_and_90_on_noisy_curves_recover_the_known_answer() -> None:
    rng = np.random.default_rng(80)
    t80, t90 = TAU * math.log(5.0), TAU * math.log(10.0)  # 64 378 and 92 103 steps
    curves = [noisy_curve(rng) for _ in range(10)]
    for c in curves:
        s80, sec80 = steps_to(c, 0.8)
        assert abs(s80 - t80) < 4 * EVERY, s80
        assert sec80 == pytest.approx(s80 / STEPS_PER_S)
        assert abs(steps_to(c, 0.9)[0] - t90) < 8 * EVERY
    speed = summarize_speed(curves, rng, samples=1000)
    lo, hi = speed["to_80"]["steps"]["ci95"]
    assert lo <= t80 <= hi and hi - lo < 6 * EVERY
    assert speed["to_90"]["steps"]["ci95"][0] <= t90 <= speed["to_90"]["steps"]["ci95"][1]
    assert speed["to_80"]["reached"] == 1.0
    # the area: the mean of 1 - exp(-t / TAU) over [0, TOTAL]
    auc = 1.0 - TAU / TOTAL * (1.0 - math.exp(-TOTAL / TAU))
    assert speed["auc"]["ci95"][0] <= auc <= speed["auc"]["ci95"][1]
    assert speed["auc"]["mean"] == pytest.approx(auc, abs=0.01)


def test_one_lucky_validation_does_not_count_as_reaching_the_level() -> None:
    steps = np.arange(0, 100_001, 10_000, dtype=float)
    success = np.array([0.0, 0.1, 0.9, 0.2, 0.3, 0.3, 0.5, 0.8, 0.85, 0.9, 0.8])
    curve = ValidationCurve(steps, success, success, steps)
    assert steps_to(curve, 0.8)[0] >= 60_000
    # a run that got there and collapsed for good never reached it
    collapsed = ValidationCurve(
        steps, np.r_[np.linspace(0, 0.9, 5), np.full(6, 0.1)], success, steps
    )
    assert math.isinf(steps_to(collapsed, 0.8)[0])


def test_censored_seeds_give_infinite_medians_and_bounds() -> None:
    rng = np.random.default_rng(0)
    med, lo, hi = median_ci([1.0, 2.0, math.inf], rng, samples=500)
    assert med == 2.0 and lo == 1.0 and math.isinf(hi)
    slow = [noisy_curve(rng, tau=10 * TAU) for _ in range(4)]  # p(300k) = 0.53: never 80%
    speed = summarize_speed(slow, rng, samples=200)
    assert speed["to_80"]["reached"] == 0.0 and math.isinf(speed["to_80"]["steps"]["median"])


def test_area_and_grid() -> None:
    assert area_under_curve([0, 1, 2], [0.0, 1.0, 1.0]) == pytest.approx(0.75)
    assert math.isnan(area_under_curve([0], [1.0]))
    c = ValidationCurve(
        np.array([0.0, 10.0]), np.array([0.0, 1.0]), np.zeros(2), np.array([0.0, 5.0])
    )
    (grid,) = on_grid([c], "success", "wall_s", [0.0, 2.5, 10.0])
    np.testing.assert_allclose(grid, [0.0, 0.5, 1.0])


def test_read_validation_round_trip_and_errors(tmp_path) -> None:
    path = tmp_path / "validation.csv"
    path.write_text("step,episode,success_rate,spl,wall_s\n0,0,0.0,0.0,0.1\n5000,9,0.5,0.4,3.2\n")
    curve = read_validation(path)
    assert curve.steps.tolist() == [0, 5000] and curve.spl.tolist() == [0.0, 0.4]
    path.write_text("step,success_rate,spl,wall_s\n0,0.0,0.0,0.1\n0,oops,0.4,3.2\n")
    with pytest.raises(FileFormatError, match="success_rate"):
        read_validation(path)
    path.write_text("step,success_rate,spl,wall_s\n5,0.0,0.0,0.1\n5,0.1,0.4,3.2\n")
    with pytest.raises(FileFormatError, match="increase"):
        read_validation(path)
    with pytest.raises(FileFormatError, match=r"no such|cannot read"):
        read_validation(tmp_path / "missing.csv")


def test_a_run_validated_once_has_no_area() -> None:
    once = ValidationCurve(np.array([0.0]), np.array([0.5]), np.array([0.4]), np.array([1.0]))
    speed = summarize_speed([once], np.random.default_rng(0), samples=50)
    assert math.isnan(speed["auc"]["per_seed"][0]) and math.isnan(speed["auc"]["mean"])


def curve_of(steps: list[float], success: list[float]) -> ValidationCurve:
    x = np.asarray(steps, dtype=float)
    return ValidationCurve(x, np.asarray(success, dtype=float), np.zeros(len(x)), x / 100.0)


def test_early_area_is_the_window_mean_of_the_trapezoid() -> None:
    # a ramp 0 -> 1 over [0, 10k] then flat: area over [0, 20k] is 5k + 10k = 15k, mean 0.75
    ramp = curve_of([0, 10_000, 20_000, 30_000], [0.0, 1.0, 1.0, 1.0])
    assert early_area(ramp, 20_000) == pytest.approx(0.75)
    # cut between validations: over [0, 5k] the ramp averages 0.25 (interpolated at 5k)
    assert early_area(ramp, 5_000) == pytest.approx(0.25)
    # a curve ending early is held at its last value: [0, 10k] ramp, then 1.0 to 40k
    assert early_area(ramp, 40_000) == pytest.approx((5_000 + 30_000) / 40_000)
    # a first validation after step 0 is held back to step 0
    late = curve_of([5_000, 10_000], [0.4, 0.4])
    assert early_area(late, 10_000) == pytest.approx(0.4)


def test_early_area_sees_a_faster_learner_and_the_full_area_barely_does() -> None:
    rng = np.random.default_rng(3)
    steps = np.arange(0, 200_001, 1_000, dtype=float)
    slow = curve_of(list(steps), list(1.0 - np.exp(-steps / 6_000)))
    fast = curve_of(list(steps), list(1.0 - np.exp(-steps * 1.35 / 6_000)))
    early_gain = early_area(fast, 30_000) - early_area(slow, 30_000)
    full_gain = area_under_curve(fast.steps, fast.success) - area_under_curve(
        slow.steps, slow.success
    )
    assert early_gain > 4 * full_gain > 0
    noisy = noisy_curve(rng)
    assert 0.0 <= early_area(noisy, 30_000) <= 1.0


def test_early_area_refuses_a_window_that_is_not_positive() -> None:
    with pytest.raises(InputError, match="until"):
        early_area(curve_of([0, 1], [0.0, 1.0]), 0)
