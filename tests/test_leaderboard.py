"""The leaderboard: rebuilt from the committed results, verified folders only, ties as ties."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from p3at_mj.cli import main
from p3at_mj.worlds.frozen import MANIFEST_FILE, suite_digest
from p3at_mj.worlds.io import resolve_suite
from p3at_mj_train.bench.leaderboard import (
    DEFAULT_FOLDERS,
    DEFAULT_OUT,
    README_END,
    README_START,
    Row,
    leaderboard_rows,
    rank_rows,
    render,
    table,
)
from p3at_mj_train.bench.statistics.inference import Interval
from p3at_mj_train.bench.verify import PRIMARY_SUITE, shipped_suite, suite_hashes

ROOT = Path(__file__).resolve().parents[1]
OURS = ROOT / "docs" / "bench-ours"


def _copy(tmp_path: Path, name: str = "entry") -> Path:
    """A copy of the committed docs/bench-ours results (what a user submits), no report."""
    folder = tmp_path / name
    shutil.copytree(OURS / "results", folder / "results")
    return folder


def _edit_meta(folder: Path, **changes: object) -> None:
    path = folder / "results" / "meta.json"
    meta = json.loads(path.read_text())
    meta.update(changes)
    path.write_text(json.dumps(meta, indent=2) + "\n")


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


@pytest.mark.slow
def test_the_committed_page_and_readme_rebuild_byte_for_byte(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.chdir(ROOT)  # the command's defaults are the committed folders, from the root
    rows, files = render([Path(f) for f in DEFAULT_FOLDERS], Path(DEFAULT_OUT), Path("README.md"))
    assert set(files) == {Path(DEFAULT_OUT), Path("README.md")}
    for path, text in files.items():
        assert text == path.read_text(encoding="utf-8"), path
    # whatever labels the folders hold: presets, ablation variants and planners
    labels = {r.label for r in rows}
    assert {"paper-classic", "classic", "improved-literal", "apf-best", "dwa"} <= labels
    assert {"sb3-ppo", "sb3-dqn", "sb3-qrdqn", "sb3-sac", "sb3-td3", "map"} <= labels
    assert {"strong", "map-continuous", "strong-no-apf", "seen-map", "scan-map"} <= labels
    # bench-ablation reused bench-ours' six methods, bench-strong-ablation bench-strong's three
    assert len(rows) == 6 + 6 + 12 + 10 + 3 + 9 - 6 - 3 and rows[0].rank == 1
    merged = {(r.label, r.folder): r.also for r in rows if r.also}
    assert merged[("strong", "docs/bench-strong")] == ("docs/bench-strong-ablation",)
    assert merged[("classic", "docs/bench-ours")] == ("docs/bench-ablation",)
    assert len(merged) == 9
    newest = [r for r in rows if r.dynamics == "v1"]  # ranked first, apart from the v0 rows
    assert rows[: len(newest)] == newest
    folders = {"docs/bench-methods", "docs/bench-strong", "docs/bench-strong-ablation"}
    assert {r.folder for r in newest} == folders
    for group in (newest, rows[len(newest) :]):
        first = [r.primary.point for r in group]
        assert first == sorted(first, reverse=True) and group[0].rank == 1
    readme = files[Path("README.md")]
    assert readme.count(README_START) == 1 and readme.count(README_END) == 1


def test_every_row_has_the_two_level_interval_its_report_gives() -> None:
    rows, verified = leaderboard_rows([OURS])
    assert [v.directory for v in verified] == [OURS]
    by_label = {r.label: r for r in rows}
    assert set(by_label) == {"classic", "improved", "apf", "apf-best", "dwa", "dwa-best"}
    improved, planner = by_label["improved"], by_label["apf-best"]
    assert improved.seeded and improved.runs == 10 and improved.steps == 200_000
    assert not planner.seeded and planner.runs == 1 and planner.steps is None
    for row in rows:
        assert len(row.cells) == 9 and row.robustness is None  # 3 suites x 3 metrics
        for cell in row.cells.values():
            assert cell.low <= cell.point <= cell.high
    assert planner.primary.low < planner.primary.high  # one run: an interval over worlds
    # the report's own per-seed values: the mean of the seeds' suite success rates
    seeds = [
        json.loads(p.read_text())["aggregate"]["success_rate"]["mean"]
        for p in sorted((OURS / "results").glob(f"improved-s*/eval/{PRIMARY_SUITE}.json"))
    ]
    assert improved.primary.point == pytest.approx(sum(seeds) / len(seeds))
    # and the report's own interval: its suite table, every method, suite and metric
    report = json.loads((OURS / "report.json").read_text())["statistics"]["per_suite"]
    for row in rows:
        for (suite, metric), cell in row.cells.items():
            shown = report[row.label][suite][metric]
            assert (cell.point, cell.low, cell.high) == pytest.approx(
                (shown["mean"], *shown["ci95"])
            ), (row.label, suite, metric)
    lines = table(rows, Path(DEFAULT_OUT))
    assert any("| `apf-best` |" in line and "planner, 1 run" in line for line in lines)
    assert all(line.endswith("| not run |") for line in lines[2:])  # no robustness sweep


def _row(label: str, point: float, low: float | None = None, high: float | None = None) -> Row:
    cell = Interval(point, point if low is None else low, point if high is None else high)
    return Row(label, "f", 3, low is not None, {(PRIMARY_SUITE, "success"): cell}, 0, 0, None)


def test_the_same_runs_in_two_folders_are_one_row_and_other_runs_are_not(tmp_path: Path) -> None:
    first, copy, rerun = _copy(tmp_path, "first"), _copy(tmp_path, "copy"), _copy(tmp_path, "rerun")
    done = rerun / "results" / "classic-s0" / "done.json"
    record = json.loads(done.read_text())
    record["wall_s"] += 1.0  # the same episodes from another run of classic seed 0
    done.write_text(json.dumps(record))
    rows, _ = leaderboard_rows([first, copy, rerun])
    by_label: dict[str, list[Row]] = {}
    for row in rows:
        by_label.setdefault(row.label, []).append(row)
    assert [(r.folder, r.also) for r in by_label["improved"]] == [
        (str(first), (str(copy), str(rerun)))
    ]
    assert sorted((r.folder, r.also) for r in by_label["classic"]) == [
        (str(first), (str(copy),)),
        (str(rerun), ()),
    ]
    lines = table(rows, tmp_path / "page.md")
    assert sum("`improved`" in line for line in lines) == 1
    assert any("(also [" in line and "copy/report.md" in line for line in lines)


def test_a_rank_counts_the_intervals_wholly_above() -> None:
    rows = rank_rows(
        [
            _row("c", 0.70, 0.69, 0.71),
            _row("a", 0.90, 0.85, 0.95),
            _row("e", 0.50),  # a single value
            _row("b", 0.88, 0.80, 0.90),  # overlaps a
            _row("d", 0.70),  # inside c's interval
            _row("f", 0.50),  # the same value as e
            _row("g", 0.30, 0.25, 0.45),
            _row("h", 0.20, 0.15, 0.26),  # overlaps g: below a to f only
            _row("i", 0.12, 0.05, 0.16),  # overlaps h, not g: below a to g
        ]
    )
    assert [(r.label, r.rank) for r in rows] == [
        ("a", 1),
        ("b", 1),
        ("c", 3),
        ("d", 3),
        ("e", 5),
        ("f", 5),
        ("g", 7),
        ("h", 7),
        ("i", 8),  # ties do not chain: g lies wholly above i
    ]
    assert rank_rows([_row("x", 0.5, 0.4, 0.6), _row("y", 0.3, 0.2, 0.39)])[1].rank == 2
    shown = table(rows, Path("docs/leaderboard.md"))
    assert shown[2].startswith("| =1 | `a` |") and shown[5].startswith("| =3 | `d` |")
    assert shown[10].startswith("| 8 | `i` |")


def test_a_tampered_suite_hash_is_refused_and_nothing_written(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    entry = _copy(tmp_path, "tampered")
    meta = json.loads((entry / "results" / "meta.json").read_text())
    _edit_meta(entry, suite_hashes=meta["suite_hashes"] | {"bench-hard": "0" * 64})
    out = tmp_path / "leaderboard.md"
    assert main(["leaderboard", str(OURS), str(entry), "--out", str(out)]) == 2
    line = _error_line(capsys)
    assert str(entry / "results" / "meta.json") in line
    assert "suite_hashes.bench-hard" in line and "0" * 20 in line
    assert not out.exists()  # the good folder is not listed alone either


def test_a_folder_without_hashes_or_with_other_worlds_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    entry = _copy(tmp_path)
    meta = json.loads((entry / "results" / "meta.json").read_text())
    meta.pop("suite_hashes")
    (entry / "results" / "meta.json").write_text(json.dumps(meta))
    assert main(["leaderboard", str(entry), "--out", str(tmp_path / "a.md")]) == 2
    assert "field 'suite_hashes' = None" in _error_line(capsys)

    _edit_meta(entry, suite_hashes=suite_hashes(["bench-easy", "bench-medium", "bench-hard"]))
    evaluation = entry / "results" / "classic-s3" / "eval" / "bench-medium.json"
    data = json.loads(evaluation.read_text())
    data["episode_results"][7]["world_id"] = "medium-0000007"
    evaluation.write_text(json.dumps(data))
    assert main(["leaderboard", str(entry), "--out", str(tmp_path / "b.md")]) == 2
    line = _error_line(capsys)
    assert str(evaluation) in line and "episode_results[7].world_id" in line
    assert "medium-0000007" in line


def test_missing_seeds_and_provenance_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    entry = _copy(tmp_path)
    meta = json.loads((entry / "results" / "meta.json").read_text())
    _edit_meta(entry, jobs=[j for j in meta["jobs"] if j["name"] != "improved-s4"])
    assert main(["leaderboard", str(entry), "--out", str(tmp_path / "a.md")]) == 2
    line = _error_line(capsys)
    assert "field 'seeds' = 10" in line and "improved has seeds 0, 1, 2, 3, 5" in line

    _edit_meta(entry, jobs=meta["jobs"], provenance=meta["provenance"] | {"git_commit": ""})
    assert main(["leaderboard", str(entry), "--out", str(tmp_path / "b.md")]) == 2
    assert "field 'provenance.git_commit' = ''" in _error_line(capsys)

    no_dynamics = {k: v for k, v in meta["provenance"].items() if k != "dynamics"}
    _edit_meta(entry, provenance=no_dynamics)
    assert main(["leaderboard", str(entry), "--out", str(tmp_path / "c.md")]) == 2
    line = _error_line(capsys)
    assert "field 'provenance.dynamics' = None" in line and "dynamics' version" in line


def test_rows_of_different_dynamics_are_ranked_apart_and_the_readme_shows_the_newest(
    tmp_path: Path,
) -> None:
    old = _copy(tmp_path, "old")  # the committed results: on the v0 dynamics
    new = _copy(tmp_path, "new")
    meta = json.loads((new / "results" / "meta.json").read_text())
    assert meta["provenance"]["dynamics"] == "v0"
    _edit_meta(new, provenance=meta["provenance"] | {"dynamics": "v1"})
    readme = tmp_path / "README.md"
    readme.write_text(f"{README_START}\n{README_END}\n")
    out = tmp_path / "leaderboard.md"
    args = ["leaderboard", str(old), str(new), "--out", str(out), "--readme", str(readme)]
    assert main(args) == 0
    rows, _ = leaderboard_rows([old, new])
    assert [r.dynamics for r in rows] == ["v1"] * 6 + ["v0"] * 6  # the newest first
    assert [r.rank for r in rows[:6]] == [r.rank for r in rows[6:]]  # each ranked on its own
    assert {r.folder for r in rows[:6]} == {str(new)}
    page = out.read_text()
    v1, v0 = page.index("### On the v1 dynamics"), page.index("### On the v0 dynamics")
    assert v1 < v0 and "not comparable with the rows above" in page[v0 : v0 + 200]
    block = readme.read_text().split(README_START)[1].split(README_END)[0]
    assert block.startswith("\nOn the v1 dynamics:")
    assert block.count("(new/report.md)") == 5 and "(old/report.md)" not in block


def test_bad_folders_give_one_line_and_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    missing = tmp_path / "nowhere"
    assert main(["leaderboard", str(missing), "--out", str(tmp_path / "a.md")]) == 2
    assert str(missing) in _error_line(capsys)
    (tmp_path / "empty").mkdir()
    assert main(["leaderboard", str(tmp_path / "empty"), "--out", str(tmp_path / "a.md")]) == 2
    assert "no results/meta.json" in _error_line(capsys)
    readme = tmp_path / "README.md"
    readme.write_text("# no block\n")
    assert (
        main(["leaderboard", str(OURS), "--out", str(tmp_path / "a.md"), "--readme", str(readme)])
        == 2
    )
    assert "no leaderboard block" in _error_line(capsys)
    assert not (tmp_path / "a.md").exists()


def test_a_folder_given_twice_is_refused_by_any_path(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    entry = _copy(tmp_path)
    (tmp_path / "link").symlink_to(entry)
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "a.md"
    (tmp_path / "other").mkdir()
    twice = "the same folder is given twice"
    for again, named in [
        ("entry", f"entry: {twice};"),  # the same path
        ("./entry/", f"entry: {twice};"),  # the same path written otherwise
        (str(entry), f"{entry}: {twice} (as entry and {entry});"),
        ("link", f"link: {twice} (as entry and link);"),
        ("other/../entry", f"other/../entry: {twice} (as entry and other/../entry);"),
    ]:
        assert main(["leaderboard", "entry", again, "--out", str(out)]) == 2
        assert named in _error_line(capsys)
    assert not out.exists()


def test_an_entry_is_written_with_its_readme_rows_and_robustness(tmp_path: Path) -> None:
    entry = _copy(tmp_path)
    sweep = {
        "rows": [
            {"knob": "nominal", "value": 0.0, "success_rate": {"mean": 0.9}},
            {"knob": "friction", "value": 0.6, "success_rate": {"mean": 0.6}},
            {"knob": "mass", "value": 1.25, "success_rate": {"mean": 0.8}},
        ]
    }
    (entry / "results" / "classic-s0" / "robustness.json").write_text(json.dumps(sweep))
    readme = tmp_path / "README.md"
    readme.write_text(f"# x\n\n{README_START}\nold\n{README_END}\n\nafter\n")
    out = tmp_path / "docs" / "leaderboard.md"
    assert main(["leaderboard", str(entry), "--out", str(out), "--readme", str(readme)]) == 0
    page = out.read_text()
    classic = next(
        line for line in page.splitlines() if line.startswith("| ") and "`classic`" in line
    )
    assert classic.endswith("| 70.0 (1 of 10 runs) |")  # the perturbed cells' mean success
    assert f"[{entry.as_posix()}](../entry/report.md)" in classic
    text = readme.read_text()
    assert "\nold\n" not in text and text.endswith(f"{README_END}\n\nafter\n")
    block = text.split(README_START)[1].split(README_END)[0]
    assert block.count("\n| ") == 2 + 5 and "(docs/leaderboard.md)" in block


def test_a_suite_digest_names_the_frozen_suite_content(tmp_path: Path) -> None:
    folder = resolve_suite("bench-easy")
    assert suite_digest(folder) == shipped_suite("bench-easy")[0]
    assert suite_hashes(["bench-easy", "test-medium"]) == {
        "bench-easy": suite_digest(folder),
        "test-medium": None,  # a development suite: no manifest
    }
    copy = tmp_path / "suite"
    copy.mkdir()
    manifest = json.loads((folder / MANIFEST_FILE).read_text())
    (copy / MANIFEST_FILE).write_text(json.dumps(manifest | {"package_version": "9.9"}))
    assert suite_digest(copy) == suite_digest(folder)  # only the worlds count
    manifest["worlds"][3]["sha256"] = "f" * 64
    (copy / MANIFEST_FILE).write_text(json.dumps(manifest))
    assert suite_digest(copy) != suite_digest(folder)
