import pytest

from p3at_mj.errors import InputError
from p3at_mj.reward import TERM_NAMES, RewardConfig, classify, reward_terms

CFG = RewardConfig()


@pytest.mark.parametrize(
    ("collided", "d", "d_prev", "case"),
    [
        (True, 0.1, 0.2, "collision"),  # collision beats the goal
        (False, 0.4, 0.6, "goal"),
        (False, 1.0, 1.1, "near"),
        (False, 1.0, 0.9, "away"),  # inside d_n but moving away: no +2
        (False, 5.0, 5.1, "closer"),
        (False, 5.0, 5.002, "still"),
        (False, 5.1, 5.0, "away"),
    ],
)
def test_cases_in_priority_order(collided, d, d_prev, case):
    assert classify(CFG, collided, d, d_prev) == case


def test_one_term_nonzero_and_values_match_eq5():
    values = {"collision": -100, "goal": 20, "near": 2, "closer": 1, "still": -1, "away": -2}
    examples = {
        "collision": (True, 3.0, 3.0),
        "goal": (False, 0.1, 0.2),
        "near": (False, 1.0, 1.2),
        "closer": (False, 4.0, 4.5),
        "still": (False, 4.0, 4.0),
        "away": (False, 4.5, 4.0),
    }
    for case, args in examples.items():
        terms = reward_terms(CFG, *args)
        assert set(terms) == set(TERM_NAMES)
        assert [k for k, v in terms.items() if v != 0] == [case]
        assert sum(terms.values()) == values[case]


def test_literal_near_pays_even_when_moving_away():
    literal = RewardConfig(near_requires_progress=False)
    assert classify(literal, False, 1.0, 0.9) == "near"


@pytest.mark.parametrize("field", ["d_o", "d_g", "d_n"])
def test_bad_thresholds_raise(field):
    with pytest.raises(InputError, match=field):
        RewardConfig(**{field: 0.0})


def test_d_n_below_d_g_raises():
    with pytest.raises(InputError, match="d_n"):
        RewardConfig(d_g=1.0, d_n=0.5)
