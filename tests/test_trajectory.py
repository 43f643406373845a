import math

import numpy as np
import pytest

from p3at_mj import trajectory


def test_length_of_straight_and_l_shape():
    assert trajectory.path_length([[0, 0], [3, 4]]) == pytest.approx(5.0)
    assert trajectory.path_length([[0, 0], [2, 0], [2, 2]]) == pytest.approx(4.0)
    assert trajectory.path_length([[1, 1]]) == 0.0


def test_straight_line_has_no_turning_points_even_with_jitter():
    rng = np.random.default_rng(0)
    x = np.linspace(0, 10, 200)
    y = rng.normal(0, 0.002, x.shape)
    assert trajectory.turning_points(np.column_stack([x, y])) == 0


def test_l_shape_has_one_turn_and_zigzag_counts_each_swing():
    l_shape = [[0, 0], [5, 0], [5, 5]]
    assert trajectory.turning_points(l_shape) == 1
    zigzag = [[0, 0], [2, 2], [4, 0], [6, 2], [8, 0]]
    assert trajectory.turning_points(zigzag) == 3


def test_smooth_quarter_arc_counts_once():
    t = np.linspace(0, math.pi / 2, 100)
    arc = np.column_stack([3 * np.sin(t), 3 - 3 * np.cos(t)])
    assert trajectory.turning_points(np.vstack([[[-3, 0]], arc, [[3, 6]]])) == 1


def test_spl():
    assert trajectory.spl(True, 10.0, 8.0) == pytest.approx(0.8)
    assert trajectory.spl(True, 7.0, 8.0) == pytest.approx(1.0)
    assert trajectory.spl(False, 8.0, 8.0) == 0.0


def test_resample_spacing_and_endpoints():
    pts = trajectory.resample([[0, 0], [1, 0]], spacing=0.3)
    assert np.allclose(pts[0], [0, 0]) and np.allclose(pts[-1], [1, 0])
    assert np.allclose(np.diff(pts[:, 0])[:-1], 0.3)


def test_smoothness_zero_for_line_positive_for_turn():
    assert trajectory.smoothness([[0, 0], [10, 0]]) == pytest.approx(0.0)
    assert trajectory.smoothness([[0, 0], [5, 0], [5, 5]]) > 0


def test_bad_shape_raises():
    with pytest.raises(ValueError, match="shape"):
        trajectory.path_length([1, 2, 3])
