import csv
import importlib.util
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "memory_worlds.py"
spec = importlib.util.spec_from_file_location("memory_worlds", SCRIPT)
assert spec is not None and spec.loader is not None
memory_worlds = importlib.util.module_from_spec(spec)
spec.loader.exec_module(memory_worlds)

FIELDS = ["job", "suite", "world_id", "outcome", "checkpoint"]


def write(tmp_path: Path, solved: dict[str, set[str]], checkpoint: dict[str, str]) -> Path:
    rows = []
    for job, worlds in solved.items():
        for w in ("w1", "w2", "w3", "w4"):
            outcome = "success" if w in worlds else "collision"
            rows.append([job, "bench-hard", w, outcome, checkpoint.get(job, "")])
    (tmp_path / "results").mkdir()
    with (tmp_path / "results" / "episodes.csv").open("w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(FIELDS)
        writer.writerows(rows)
    return tmp_path


def test_worlds_are_sorted_by_the_planners_and_each_learner_scored_per_kind(tmp_path, capsys):
    solved = {
        "scan-map": {"w1"},
        "seen-map": {"w1", "w2"},
        "map": {"w1", "w2", "w3"},
        "strong-s0": {"w1", "w2"},
        "strong-s1": {"w1"},
    }
    bench = write(tmp_path, solved, {"strong-s0": "best.pt", "strong-s1": "best.pt"})
    assert memory_worlds.main([str(bench)]) == 0
    out = capsys.readouterr().out
    assert "| method | checkpoint | reactive (1) | memory (1) | map (1) | none (1) | all |" in out
    assert "| `seen-map` | planner | 100.0 | 100.0 | 0.0 | 0.0 | 50.0 |" in out
    # seed 0 solves the memory world, seed 1 does not: 50% there, 100% on the reactive one
    assert "| `strong` (2 seeds) | best.pt | 100.0 | 50.0 | 0.0 | 0.0 | 37.5 |" in out


def test_without_scan_map_the_worlds_a_memory_solves_are_one_kind(tmp_path, capsys):
    solved = {"seen-map": {"w1", "w2"}, "map": {"w1", "w2", "w3"}, "strong-s0": {"w1", "w3"}}
    bench = write(tmp_path, solved, {"strong-s0": "best.pt"})
    assert memory_worlds.main([str(bench)]) == 0
    out = capsys.readouterr().out
    assert "| method | checkpoint | seen (2) | map (1) | none (1) | all |" in out
    assert "| `strong` (1 seeds) | best.pt | 50.0 | 100.0 | 0.0 | 50.0 |" in out


def test_a_missing_planner_or_file_is_one_line_and_exit_2(tmp_path, capsys):
    bench = write(tmp_path, {"map": {"w1"}, "scan-map": {"w1"}}, {})
    assert memory_worlds.main([str(bench)]) == 2
    assert "no episodes of seen-map" in capsys.readouterr().err
    assert memory_worlds.main([str(tmp_path / "nowhere")]) == 2
    assert "no such file" in capsys.readouterr().err


def test_a_damaged_episodes_csv_is_one_line_and_exit_2(tmp_path, capsys):
    bench = write(tmp_path, {"map": {"w1"}, "seen-map": {"w1"}}, {})
    path = bench / "results" / "episodes.csv"
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0], lines[1], "", "map,bench-hard"]) + "\n")  # cut short
    assert memory_worlds.main([str(bench)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"memory_worlds: {path}: line 4 has fewer fields than the header"]
    path.write_text("job,suite,world,outcome\n")  # a column renamed
    assert memory_worlds.main([str(bench)]) == 2
    assert "no column world_id" in capsys.readouterr().err
