"""The BARN score of an episode: success over the optimal time, clipped."""

from __future__ import annotations

import pytest

from p3at_mj_train.barn import barn_score


def test_barn_score_and_its_clip() -> None:
    # reference 8 m at 0.8 m/s: OT = 10 s
    assert barn_score(True, 10.0, 8.0, 0.8) == pytest.approx(0.5)  # faster than 2 OT: clipped
    assert barn_score(True, 20.0, 8.0, 0.8) == pytest.approx(0.5)
    assert barn_score(True, 40.0, 8.0, 0.8) == pytest.approx(0.25)
    assert barn_score(True, 500.0, 8.0, 0.8) == pytest.approx(0.125)  # slower than 8 OT
    assert barn_score(False, None, 8.0, 0.8) == 0.0
    with pytest.raises(ValueError, match="time"):
        barn_score(True, None, 8.0, 0.8)
    with pytest.raises(ValueError, match="positive"):
        barn_score(True, 1.0, 8.0, 0.0)
