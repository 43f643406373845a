"""Reading recordings back: missing, foreign, truncated, killed and damaged files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from recordings import make_world, pose_at, ranges_at, record

from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording import Recorder, read_summary
from p3at_mj.trajectory import path_length


def test_read_errors(tmp_path: Path):
    path = tmp_path / "small-chunks.mcap"
    record(path, chunk_size=2048)
    with pytest.raises(InputError, match="no such file"):
        read_summary(tmp_path / "missing.mcap")
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"definitely not mcap")
    with pytest.raises(FileFormatError, match="not an MCAP file"):
        read_summary(bad)
    cut = tmp_path / "cut.mcap"
    data = path.read_bytes()
    cut.write_bytes(data[: len(data) // 3])
    with pytest.raises(FileFormatError, match="truncated"):
        read_summary(cut, allow_truncated=False)
    partial = read_summary(cut)
    assert partial.truncated and partial.error
    assert 0 < partial.read_bytes <= len(data) // 3
    assert 0 < partial.message_count < read_summary(path).message_count


def damage(path: Path, out: Path) -> Path:
    """A copy of a closed file with bytes in the middle of its data overwritten."""
    data = bytearray(path.read_bytes())
    middle = len(data) // 2
    data[middle : middle + 64] = b"\xff" * 64
    out.write_bytes(bytes(data))
    return out


def test_a_damaged_closed_file_is_corrupt_not_truncated(tmp_path: Path):
    path = tmp_path / "whole.mcap"
    record(path, chunk_size=2048)
    bad = damage(path, tmp_path / "damaged.mcap")
    with pytest.raises(FileFormatError, match="corrupt MCAP file"):
        read_summary(bad, allow_truncated=False)
    summary = read_summary(bad)
    assert summary.corrupt and not summary.truncated and not summary.complete
    assert summary.closed and summary.error
    assert 0 < summary.read_bytes < summary.size_bytes
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(path.read_bytes()[:-300])
    assert read_summary(cut).truncated and not read_summary(cut).corrupt
    whole = read_summary(path)
    assert whole.complete and not whole.truncated and not whole.corrupt


def test_incomplete_episode_recomputed_from_tf(tmp_path: Path):
    path = tmp_path / "inc.mcap"
    rec = Recorder(path, chunk_size=1024)
    world = make_world()
    rec.begin_episode(world, 0)
    for i in range(40):
        rec.log_step(pose_at(i), ranges_at(i), {})
    rec._out.file.flush()  # what a kill leaves after a timed flush: no end line, no footer
    data = path.read_bytes()
    rec.close()
    cut = tmp_path / "killed.mcap"
    cut.write_bytes(data)
    (ep,) = read_summary(cut, allow_truncated=True).episodes
    assert ep.outcome == "incomplete" and ep.world == world.id
    n = ep.steps + 1
    assert 0 < ep.steps <= 40
    xy = np.array([world.start[:2]] + [pose_at(i)[:2] for i in range(n - 1)])
    assert ep.path_length == pytest.approx(path_length(xy))


def test_a_folder_is_not_an_mcap_file(tmp_path: Path):
    with pytest.raises(InputError, match=r"is a folder, not an MCAP file"):
        read_summary(tmp_path)
