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
