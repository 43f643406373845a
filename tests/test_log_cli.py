"""``p3at log info`` / ``p3at log episodes`` against the files they describe."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from p3at_mj.cli import main
from p3at_mj.recording import Recorder, read_summary
from p3at_mj.worlds.world import Obstacle, World, WorldConfig

RUNS = [
    ("w-0001", 12, "success", 3.5),
    ("w-0001", 7, "collision", -100.0),
    ("w-0002", 20, "timeout", -2.0),
]


def world(wid: str) -> World:
    return World(
        id=wid,
        seed=1,
        config=WorldConfig(),
        arena=(0.0, 0.0, 8.0, 8.0),
        obstacles=[
            Obstacle("box", 4.0, 4.0, 0.0, 0.6, (0.5, 0.5)),
            Obstacle(
                "polygon", 2.0, 5.0, 0.0, 0.6, (), ((0, 0), (1, 0), (0.5, 0.3), (1, 1), (0, 1))
            ),
        ],
        start=(1.0, 1.0, 0.0),
        goal=(7.0, 7.0),
        reference_path=[(1.0, 1.0), (7.0, 7.0)],
        reference_length=8.49,
    )


@pytest.fixture
def log_file(tmp_path: Path) -> Path:
    path = tmp_path / "eval.mcap"
    with Recorder(path, metadata={"seed": "5", "git_commit": "deadbeef"}) as rec:
        for k, (wid, steps, outcome, reward) in enumerate(RUNS):
            rec.begin_episode(world(wid), k)
            for i in range(steps):
                # an L-shaped drive: east, then north
                x, y = (1.0 + 0.1 * min(i, 6), 1.0 + 0.1 * max(i - 6, 0))
                rec.log_step((x, y, 0.0 if i < 6 else math.pi / 2), np.full(9, 3.0), {"reward": 0})
            rec.end_episode(outcome, steps, reward)
    return path


def test_info_matches_file(log_file: Path, capsys):
    assert main(["log", "info", str(log_file)]) == 0
    out = capsys.readouterr().out
    summary = read_summary(log_file)
    for channel in summary.channels:
        line = next(row for row in out.splitlines() if row.startswith(channel.topic + " "))
        assert line.split() == [channel.topic, channel.schema, channel.encoding, str(channel.count)]
    steps = sum(r[1] for r in RUNS)
    assert next(c.count for c in summary.channels if c.topic == "/lidar") == steps
    assert f"messages:    {summary.message_count}" in out
    gaps = len(RUNS) - 1  # each episode starts one control period after the previous one
    assert f"({(steps + gaps) * 0.1:.3f} s of sim time, log time from 20" in out  # the date
    assert "episodes:    3 (collision 1, success 1, timeout 1)" in out
    assert "attachments: w-0001/world.json, w-0002/world.json" in out
    assert "metadata:    run: git_commit, seed" in out
    assert "complete" in out.splitlines()[0]


def test_episodes_table(log_file: Path, capsys):
    assert main(["log", "episodes", str(log_file)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == [
        "episode",
        "world",
        "steps",
        "outcome",
        "reward",
        "path_m",
        "turns",
        "t0_s",
    ]
    rows = [line.split() for line in lines[2:]]
    assert [(r[1], int(r[2]), r[3], float(r[4])) for r in rows] == [
        (w, s, o, rw) for w, s, o, rw in RUNS
    ]
    # first episode: 0.6 m east then 0.5 m north, one turn
    assert float(rows[0][5]) == pytest.approx(1.1, abs=1e-3)
    assert int(rows[0][6]) == 1
    assert [float(r[7]) for r in rows] == pytest.approx([0.0, 1.3, 2.1])


def test_json_output(log_file: Path, capsys):
    assert main(["log", "episodes", "--json", str(log_file)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert [d["outcome"] for d in data] == [r[2] for r in RUNS]
    assert data[2]["steps"] == 20


def test_rotated_parts_listed_together(tmp_path: Path, capsys):
    path = tmp_path / "rot.mcap"
    with Recorder(path, max_bytes=3000, chunk_size=2048) as rec:
        for k in range(4):
            rec.begin_episode(world("w-0001"), k)
            for i in range(40):
                rec.log_step((1.0 + 0.05 * i, 1.0, 0.0), np.full(9, 3.0), {})
            rec.end_episode("timeout", 40, -1.0)
    assert len(rec.paths) > 1
    assert main(["log", "episodes", *map(str, rec.paths)]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()[2:]]
    assert [(int(r[0]), r[3]) for r in rows] == [(k, "timeout") for k in range(4)]


def _one_error_line(capsys, expect: str) -> str:
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1, captured.err
    assert expect in lines[0] and "Traceback" not in captured.err
    return lines[0]


def test_missing_file(tmp_path: Path, capsys):
    missing = tmp_path / "nope.mcap"
    assert main(["log", "info", str(missing)]) == 2
    assert str(missing) in _one_error_line(capsys, "no such file")


def test_corrupt_file(tmp_path: Path, capsys):
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(b"\x00" * 100)
    assert main(["log", "episodes", str(bad)]) == 2
    assert str(bad) in _one_error_line(capsys, "not an MCAP file")


def test_truncated_file(log_file: Path, tmp_path: Path, capsys, caplog):
    cut = tmp_path / "cut.mcap"
    data = log_file.read_bytes()
    cut.write_bytes(data[: len(data) - 300])
    assert main(["log", "info", str(cut)]) == 0
    captured = capsys.readouterr()
    assert "TRUNCATED" in captured.out.splitlines()[0]
    recovered = read_summary(cut)
    note = next(line for line in captured.out.splitlines() if line.startswith("recovered:"))
    assert f"recovered {recovered.message_count} messages" in note
    assert f"from the first {recovered.read_bytes} of {len(data) - 300} bytes" in note
    assert any(str(cut) in r.message and "truncated" in r.message for r in caplog.records)
    assert main(["log", "episodes", str(cut)]) == 0
    rows = capsys.readouterr().out.splitlines()[2:]
    assert len(rows) == len(recovered.episodes) > 0


def test_damaged_file_is_reported_corrupt(log_file: Path, tmp_path: Path, capsys, caplog):
    data = bytearray(log_file.read_bytes())
    data[len(data) // 2 : len(data) // 2 + 64] = b"\xff" * 64
    bad = tmp_path / "damaged.mcap"
    bad.write_bytes(bytes(data))
    assert main(["log", "info", str(bad)]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    assert "CORRUPT" in first and "TRUNCATED" not in first
    (record,) = [r for r in caplog.records if str(bad) in r.message]
    assert "corrupt" in record.message and "truncated" not in record.message


def test_a_reader_bug_is_not_reported_as_a_truncated_file(log_file, monkeypatch):
    """Only reading a record may fail for a cut file; an error in handling one propagates."""
    from p3at_mj.recording import reader

    def broken(self, record):
        raise ZeroDivisionError("a bug in the reader")

    monkeypatch.setattr(reader._Scan, "message", broken)
    with pytest.raises(ZeroDivisionError, match="a bug in the reader"):
        read_summary(log_file)


@pytest.mark.parametrize("argv", [["log"], ["log", "info"], ["log", "episodes"]])
def test_help_is_plain_text(argv: list[str], capsys):
    with pytest.raises(SystemExit) as exit_info:
        main([*argv, "--help"])
    assert exit_info.value.code == 0
    out = capsys.readouterr().out
    assert out.startswith("usage: p3at log")
    for markup in ("``", ":class:", ":func:", ":mod:", ":meth:"):
        assert markup not in out, (markup, out)


def first_chunk(path: Path) -> tuple[int, int]:
    """Where the chunk that holds a log's first message begins and ends (bytes)."""
    from mcap.records import Message

    from p3at_mj.recording.reader import walk_records

    marks: list[tuple[bool, int]] = []
    with path.open("rb") as f:
        walk_records(
            path, f, lambda record, read: marks.append((isinstance(record, Message), read))
        )
    end = next(read for message, read in marks if message)
    return max(read for _, read in marks if read < end), end  # its records all end at its end


def damage_first_chunk(path: Path, out: Path) -> Path:
    """A copy of a closed log with the length of its first message's chunk overwritten."""
    data = bytearray(path.read_bytes())
    start, _ = first_chunk(path)
    assert data[start] == 0x06  # the opcode of an MCAP chunk
    data[start + 1 : start + 9] = b"\xff" * 8
    out.write_bytes(bytes(data))
    return out


def test_a_cut_before_the_first_message_prints_no_time_range(log_file: Path, tmp_path, capsys):
    start, end = first_chunk(log_file)
    cut = tmp_path / "head.mcap"
    cut.write_bytes(log_file.read_bytes()[: end - 1])  # the writer killed inside its first chunk
    assert read_summary(cut).message_count == 0
    assert main(["log", "info", str(cut)]) == 0
    out = capsys.readouterr().out
    assert "TRUNCATED" in out.splitlines()[0]
    assert "no message could be read" in out and " s .. " not in out and "-17" not in out
    assert next(line for line in out.splitlines() if line.startswith("time:")).startswith(
        "time:        - (no message"
    )
    assert main(["log", "episodes", str(cut)]) == 0
    assert len(capsys.readouterr().out.splitlines()) == 2  # the header: no episode


@pytest.mark.parametrize("action", ["info", "episodes"])
def test_a_file_damaged_before_its_first_message_is_refused(
    log_file: Path, tmp_path: Path, action: str, capsys
):
    bad = damage_first_chunk(log_file, tmp_path / "flipped.mcap")
    assert read_summary(bad).corrupt and read_summary(bad).message_count == 0
    assert main(["log", action, str(bad)]) == 2
    line = _one_error_line(capsys, "no message could be read")
    assert str(bad) in line and "corrupt" in line


@pytest.mark.parametrize("action", ["info", "episodes"])
def test_a_file_given_twice_is_refused(log_file: Path, tmp_path: Path, action: str, capsys):
    assert main(["log", action, str(log_file), str(log_file)]) == 2
    assert str(log_file) in _one_error_line(capsys, "the same file is given twice")
    link = tmp_path / "link.mcap"
    link.symlink_to(log_file)
    other = tmp_path / "sub" / ".." / "eval.mcap"
    for second in (link, other):
        assert main(["log", action, str(log_file), str(second)]) == 2
        line = _one_error_line(capsys, "the same file is given twice")
        assert f"(as {log_file} and {second})" in line


@pytest.mark.parametrize("action", ["info", "episodes"])
def test_a_folder_is_not_an_mcap_file(tmp_path: Path, action: str, capsys):
    assert main(["log", action, str(tmp_path)]) == 2
    assert _one_error_line(capsys, "is a folder, not an MCAP file").endswith(
        f"{tmp_path}: is a folder, not an MCAP file"
    )
