"""The failure analysis: a small recorded log read back, each failure named, tables and pictures."""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from p3at_mj.cli import main
from p3at_mj.errors import FileFormatError, InputError
from p3at_mj.recording import Recorder
from p3at_mj.worlds.grid import occupancy
from p3at_mj.worlds.world import Obstacle, World, WorldConfig
from p3at_mj_train.failure_report import markdown_tables, run, typical
from p3at_mj_train.failures import (
    analyse_log,
    enclosure,
    log_labels,
    nearest_hit,
    read_log,
    revisits,
    target_name,
    tortuosity,
)

NOTCH = ((0.0, 0.0), (1.2, 0.0), (1.2, 1.0), (0.6, 0.4), (0.0, 1.0))
POCKET = (7.0, 3.0)  # inside three walls, open to the north


def world() -> World:
    px, py = POCKET
    return World(
        id="w-0",
        seed=1,
        config=WorldConfig(difficulty="hard"),
        arena=(0.0, 0.0, 10.0, 10.0),
        obstacles=[
            Obstacle("box", 3.0, 5.0, 0.0, 0.6, (0.5, 0.5)),
            Obstacle("cylinder", 8.0, 8.0, 0.0, 0.6, (0.4,)),
            Obstacle("polygon", 1.5, 8.0, 0.0, 0.6, (), NOTCH),
            Obstacle("box", px, py - 1.0, 0.0, 0.6, (1.0, 0.05), role="wall"),
            Obstacle("box", px - 1.0, py, 0.0, 0.6, (0.05, 1.0), role="wall"),
            Obstacle("box", px + 1.0, py, 0.0, 0.6, (0.05, 1.0), role="wall"),
        ],
        start=(1.0, 1.0, 0.0),
        goal=(9.0, 9.0),
        reference_path=[(1.0, 1.0), (5.0, 1.0), (9.0, 9.0)],
        reference_length=4.0 + math.hypot(4.0, 8.0),
    )


def straight(a: tuple[float, float], b: tuple[float, float], n: int) -> list[tuple[float, ...]]:
    yaw = math.atan2(b[1] - a[1], b[0] - a[0])
    return [
        (a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n, yaw) for k in range(1, n + 1)
    ]


def circle(centre: tuple[float, float], radius: float, n: int) -> list[tuple[float, ...]]:
    step = 0.16 / radius  # 0.16 m a decision, as at 0.8 m/s and 0.2 s
    return [
        (
            centre[0] + radius * math.cos(k * step),
            centre[1] + radius * math.sin(k * step),
            k * step + math.pi / 2,
        )
        for k in range(1, n + 1)
    ]


EPISODES = [  # what each drives, the outcome the env gave, the failure it must be named
    (
        straight((1.0, 1.0), (3.0, 1.0), 12) + straight((3.0, 1.0), (3.0, 4.2), 20),
        "collision",
        "collision: box",
    ),
    (
        [*straight((1.0, 1.0), (0.3, 4.0), 20), (0.3, 4.0, math.pi / 2)],
        "collision",
        "collision: arena wall",
    ),
    (straight((1.0, 1.0), (7.0, 5.0), 30) + circle(POCKET, 0.3, 200), "timeout", "timeout: pocket"),
    (
        straight((1.0, 1.0), (5.0, 7.0), 30) + circle((5.0, 7.0), 0.3, 200),
        "timeout",
        "timeout: open",
    ),
    (straight((1.0, 1.0), (6.0, 9.5), 250), "timeout", "timeout: elsewhere"),
    (straight((1.0, 1.0), (9.0, 9.0), 70), "success", "success"),
]


def record(path: Path, worlds: list[World]) -> None:
    w = worlds[0]
    with Recorder(path, dt=0.2) as rec:
        for k, (poses, outcome, _) in enumerate(EPISODES):
            rec.begin_episode(w, k)
            for x, y, yaw in poses:
                distance = math.hypot(w.goal[0] - x, w.goal[1] - y)
                rec.log_step((x, y, yaw), np.full(9, 2.0), {"action": 2, "distance": distance})
            rec.end_episode(outcome, len(poses), 0.0)


@pytest.fixture
def log(tmp_path: Path) -> Path:
    path = tmp_path / "improved-s0.mcap"
    record(path, [world()])
    return path


def test_the_log_reads_back_as_episodes_with_their_paths(log: Path) -> None:
    traces, worlds = read_log(log)
    assert list(worlds) == ["w-0"]
    assert [t.outcome for t in traces] == [e[1] for e in EPISODES]
    assert [t.steps for t in traces] == [len(e[0]) for e in EPISODES]
    first = traces[0]
    np.testing.assert_allclose(first.xy[0], (1.0, 1.0))  # the start, then each pose
    np.testing.assert_allclose(first.xy[-1], EPISODES[0][0][-1][:2])
    assert first.distance == pytest.approx(math.hypot(9.0 - 3.0, 9.0 - 4.2))


def test_every_failure_gets_its_name(log: Path) -> None:
    rows = [row for row, _, _ in analyse_log(log)]
    assert [r.failure for r in rows] == [e[2] for e in EPISODES]
    box = rows[0]
    assert box.hit == "box" and abs(box.hit_bearing_deg) < 30  # driven into it head on
    wall = rows[1]
    assert wall.hit_bearing_deg == pytest.approx(90.0, abs=1.0)  # the wall on its left
    assert rows[2].enclosure >= 0.6 > rows[3].enclosure
    assert rows[2].late_radius < 0.5 and rows[3].late_radius < 0.5 < 2.0 < rows[4].late_radius
    assert rows[2].revisit_fraction >= 0.25 > rows[4].revisit_fraction
    assert rows[4].end_distance == pytest.approx(math.hypot(3.0, 0.5))
    assert all(r.tortuosity == pytest.approx(tortuosity(world())) for r in rows)


def test_geometry_measures() -> None:
    w = world()
    assert tortuosity(w) == pytest.approx((4.0 + math.hypot(4.0, 8.0)) / math.hypot(8.0, 8.0))
    assert [target_name(o) for o in w.obstacles[:4]] == [
        "box",
        "cylinder",
        "concave polygon",
        "inner wall",
    ]
    name, distance, bearing = nearest_hit(w, 8.0, 7.2, math.pi / 2)
    assert name == "cylinder" and distance == pytest.approx(0.4, abs=0.01)
    assert bearing == pytest.approx(0.0, abs=1e-6)
    grid = occupancy(w, inflate=0.0)
    assert enclosure(grid, 5.0, 5.0, radius=1.0) == 0.0
    # a corner: the walls 0.5 m away close the directions from 120 to 330 degrees
    assert enclosure(grid, 0.5, 0.5, radius=1.0) == pytest.approx(210 / 360, abs=1 / 32)
    line = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]])
    assert revisits(line) == (0.0, pytest.approx(0.75))
    back = np.array([[0.1, 0.1], [0.7, 0.1], [0.1, 0.1], [0.7, 0.1]])
    assert revisits(back)[0] == pytest.approx(2 / 3)


def test_report_writes_tables_json_and_a_gallery(log: Path, tmp_path: Path) -> None:
    out = tmp_path / "report"
    rows = run([str(log)], str(out), gallery=3)
    data = json.loads((out / "failures.json").read_text())
    assert [d["failure"] for d in data] == [r.failure for r in rows]
    text = (out / "failures.md").read_text()
    assert "| improved-s0 | 6 | 16.7% | 33.3% | 50.0% |" in text
    assert "| box | 1 | 50.0% | 1 | 0 | 0 |" in text
    assert "| pocket | 1 | 33.3% |" in text
    pictures = sorted(p.name for p in (out / "gallery").iterdir())
    assert len(pictures) == 3 and all(p.endswith("-w-0.png") for p in pictures)
    assert all((out / "gallery" / p).read_bytes()[:4] == b"\x89PNG" for p in pictures)
    assert markdown_tables(rows) == text
    picked = typical(analyse_log(log), 10)
    assert sorted(r.failure for r, _, _ in picked) == sorted(e[2] for e in EPISODES[:5])


def test_a_log_cut_short_is_read_up_to_the_cut(log: Path, tmp_path: Path, caplog) -> None:
    data = log.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[: len(data) - 300])  # a killed writer: no summary, no footer
    traces, worlds = read_log(cut)
    full, _ = read_log(log)
    assert list(worlds) == ["w-0"] and 0 < len(traces) <= len(full)
    assert [t.outcome for t in traces] == [t.outcome for t in full[: len(traces)]]
    assert [t.steps for t in traces] == [t.steps for t in full[: len(traces)]]
    (warning,) = [r for r in caplog.records if str(cut) in r.getMessage()]
    assert "cut short or damaged" in warning.getMessage()
    assert f"{len(traces)} ended episodes" in warning.getMessage()
    assert not [r for r in caplog.records if str(log) in r.getMessage()]  # the whole log: none
    head = tmp_path / "head.mcap"
    head.write_bytes(data[:20])  # cut inside the header: nothing to read
    with pytest.raises(FileFormatError, match=r"field 'header'.*corrupt MCAP file"):
        read_log(head)


def test_bad_input_is_one_line_and_a_nonzero_exit(tmp_path: Path, capsys) -> None:
    with pytest.raises(InputError, match="no MCAP log"):
        read_log(tmp_path / "missing.mcap")
    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap file at all")
    with pytest.raises(FileFormatError, match="junk"):
        read_log(junk)
    code = main(["failures", str(tmp_path / "missing.mcap"), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and "missing.mcap" in err


def _one_error_line(capsys) -> str:
    captured = capsys.readouterr()
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in captured.err, captured.err
    return lines[0]


def test_logs_of_one_name_in_two_folders_keep_their_own_rows(log: Path, tmp_path: Path) -> None:
    other = tmp_path / "seed1" / log.name
    other.parent.mkdir()
    shutil.copy(log, other)
    assert log_labels([log, other]) == [f"{tmp_path.name}/improved-s0", "seed1/improved-s0"]
    assert log_labels([log, tmp_path / "b.mcap"]) == ["improved-s0", "b"]
    text = markdown_tables(run([str(log), str(other)], str(tmp_path / "report")))
    assert f"| {tmp_path.name}/improved-s0 | 6 | 16.7% |" in text
    assert "| seed1/improved-s0 | 6 | 16.7% |" in text
    assert "| all | 12 | 16.7% |" in text


def test_a_log_given_twice_is_refused(log: Path, tmp_path: Path, capsys) -> None:
    out = tmp_path / "twice"
    with pytest.raises(InputError, match="the same file is given twice"):
        run([str(log), str(log)], str(out))
    link = tmp_path / "link.mcap"
    link.symlink_to(log)
    assert main(["failures", "--out", str(out), str(log), str(link)]) == 2
    line = _one_error_line(capsys)
    assert f"{link}: the same file is given twice (as {log} and {link})" in line
    assert not out.exists()  # no report counting every episode twice


def test_logs_without_an_evaluation_episode_are_refused(
    log: Path, tmp_path: Path, capsys, caplog
) -> None:
    from test_log_cli import damage_first_chunk, first_chunk

    out = tmp_path / "none"
    flipped = damage_first_chunk(log, tmp_path / "flipped.mcap")  # closed, damaged: corrupt
    assert main(["failures", "--out", str(out), str(flipped)]) == 2
    line = _one_error_line(capsys)
    assert str(flipped) in line and "corrupt" in line and "no episode could be read" in line
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(log.read_bytes()[: first_chunk(log)[1] - 1])  # killed before any episode
    empty = tmp_path / "empty.mcap"
    with Recorder(empty, dt=0.2):
        pass  # an evaluation of no episode
    for logs in ([cut], [empty], [cut, empty]):
        assert main(["failures", "--out", str(out), *map(str, logs)]) == 2
        line = _one_error_line(capsys)
        assert line.endswith(
            f"{', '.join(map(str, logs))}: no evaluation episode (none ended in "
            f"{'it' if len(logs) == 1 else 'them'}); p3at failures reads evaluation logs "
            "(the MCAP files p3at eval --mcap writes)"
        )
    assert not out.exists()  # no failures.md of "all | 0"


def test_a_training_log_is_not_an_evaluation_log(tmp_path: Path, capsys) -> None:
    from test_train_loop import tiny

    from p3at_mj_train.loop import train

    train(tiny(total_steps=300, record_every=2), tmp_path / "run", progress=False, actor=False)
    log = tmp_path / "run" / "train.mcap"
    with pytest.raises(FileFormatError, match="a training log"):
        read_log(log)  # its recorded training and validation episodes are not an evaluation's
    assert main(["failures", "--out", str(tmp_path / "o"), str(log)]) == 2
    assert _one_error_line(capsys).endswith(
        f"{log}: field 'metadata' = 'config': a training log (p3at train), not one of the "
        "evaluation logs (the MCAP files p3at eval --mcap writes)"
    )
    assert not (tmp_path / "o").exists()


def test_a_folder_is_not_a_log(tmp_path: Path, capsys) -> None:
    assert main(["failures", "--out", str(tmp_path / "o"), str(tmp_path)]) == 2
    assert _one_error_line(capsys).endswith(f"{tmp_path}: is a folder, not an MCAP file")
