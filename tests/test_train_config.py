"""TrainConfig, presets and their command-line form."""

from __future__ import annotations

import dataclasses

import pytest

from p3at_mj.errors import InputError
from p3at_mj_train.config import (
    DEFAULT_PRESET,
    PRESETS,
    SHAPING_FIELDS,
    TrainConfig,
    field_help,
    get_preset,
    parse_value,
    preset_diff,
)


def test_classic_and_improved_differ_only_in_shaping() -> None:
    assert preset_diff(PRESETS["paper-classic"], PRESETS["paper-improved"]).keys() == {
        "apf_rate_start"
    }
    diff = preset_diff(PRESETS["classic"], PRESETS["improved"])
    assert diff.keys() <= SHAPING_FIELDS
    assert not PRESETS["classic"].apf_shaping
    assert not PRESETS["paper-classic"].apf_shaping
    assert PRESETS["improved"].apf_shaping and PRESETS["paper-improved"].apf_shaping


def test_paper_presets_follow_table_1() -> None:
    for name in ("paper-classic", "paper-improved"):
        cfg = PRESETS[name]
        assert cfg.learning_rate == 0.005
        assert cfg.gamma == 0.8
        assert cfg.target_update_every == 400
        assert cfg.buffer_size == 10_000
        assert cfg.batch_size == 16
        assert cfg.hidden == (15, 15)
        assert (cfg.epsilon_start, cfg.epsilon_end) == (0.1, 0.0001)
        assert cfg.loss == "mse" and not cfg.double_dqn
        assert cfg.reward_scale == 1.0
    assert PRESETS["paper-improved"].apf_rate_start == 0.3  # Table 1's beta


def test_default_preset_is_improved() -> None:
    assert DEFAULT_PRESET == "improved"
    assert PRESETS["improved"] == TrainConfig()


def test_every_field_has_help() -> None:
    docs = field_help()
    names = [f.name for f in dataclasses.fields(TrainConfig)]
    assert set(names) == set(docs)
    assert all(docs[n] for n in names)
    assert "Adam" in docs["learning_rate"]


def test_parse_value_types() -> None:
    assert parse_value("hidden", "64,32") == (64, 32)
    assert parse_value("double_dqn", "no") is False
    assert parse_value("total_steps", "2e5") == 200_000
    assert parse_value("world", "none") is None
    assert parse_value("gamma", "0.9") == 0.9
    with pytest.raises(InputError, match="--total-steps"):
        parse_value("total_steps", "many")


@pytest.mark.parametrize(
    "changes",
    [
        {"total_steps": -1},
        {"gamma": 1.5},
        {"loss": "l1"},
        {"val_seed": 1_100_000},
        {"apf_rate_start": 2.0},
        {"hidden": ()},
    ],
)
def test_bad_values_raise_input_error(changes: dict) -> None:
    with pytest.raises(InputError):
        TrainConfig(**changes)


def test_unknown_preset() -> None:
    with pytest.raises(InputError, match="unknown preset 'nope'"):
        get_preset("nope")


def test_dict_round_trip() -> None:
    cfg = PRESETS["paper-improved"]
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
    with pytest.raises(InputError, match="unknown"):
        TrainConfig.from_dict({"bogus": 1})


def test_only_todays_field_names_are_read() -> None:
    cfg = TrainConfig(observe_distance=False, observe_previous_action=False)
    assert TrainConfig.from_dict(cfg.to_dict()) == cfg
    for old in ("goal_distance_obs", "previous_action_obs"):
        with pytest.raises(InputError, match=old):
            TrainConfig.from_dict({**cfg.to_dict(), old: False})
    with pytest.raises(InputError, match="unknown"):
        TrainConfig.from_dict({"no_such_field": 1})


def test_a_bad_value_is_named_with_its_field() -> None:
    with pytest.raises(InputError, match=r"difficulty must be easy\|medium\|hard, got 'extreme'"):
        TrainConfig(difficulty="extreme")
    with pytest.raises(InputError, match=r"gamma must lie in \[0, 1\], got 1.5"):
        TrainConfig(gamma=1.5)
