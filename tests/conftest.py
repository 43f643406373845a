"""Fixtures shared by the test modules."""

from __future__ import annotations

from pathlib import Path

import pytest
from recordings import record


@pytest.fixture
def recording(tmp_path: Path):
    """A recording of the three episodes of ``recordings.EPISODES``, rays on: path, recorder,
    summaries."""
    path = tmp_path / "run.mcap"
    rec, summaries = record(path, log_rays=True)
    return path, rec, summaries


@pytest.fixture(scope="module")
def full_run(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The uninterrupted run of ``test_train_loop.tiny()`` that stopped and resumed runs equal."""
    from test_train_loop import tiny

    from p3at_mj_train.loop import train

    out = tmp_path_factory.mktemp("stops") / "full"
    summary = train(tiny(), out, progress=False, actor=False)
    assert not summary["interrupted"] and summary["interrupted_in"] is None
    return out
