"""Fixtures shared by the test modules."""

from __future__ import annotations

import signal
from pathlib import Path

import pytest
from recordings import record

# A test run started in the background of a script (`bash .ci/run &`, nohup) inherits SIGINT
# ignored, and so would every process the Ctrl-C tests start: they send SIGINT to see what a
# user's Ctrl-C does. Python's own handler here; a process it starts then gets the default
# (a test that wants SIGINT ignored in its child says so, tests/test_bench_stops.py).
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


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
