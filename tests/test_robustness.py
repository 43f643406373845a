import json

import pytest

from p3at_mj.cli import main
from p3at_mj_train.evaluate import run_eval
from p3at_mj_train.robustness import GRID, Knob, cells, run_sweep

SUITE = "test-easy"
SMALL = (
    Knob("friction_scale", "friction (x)", 1.0, (0.6,)),
    Knob("latency_steps", "latency", 0, (2,)),
)


def test_the_grid_spans_what_the_issue_asks():
    spans = {k.name: (min(k.values), max(k.values)) for k in GRID}
    assert spans["friction_scale"] == (0.6, 1.4)
    assert spans["mass_scale"] == (0.75, 1.25)
    assert spans["motor_gain_scale"] == (0.8, 1.2)
    assert spans["latency_steps"] == (1, 2)
    assert max(abs(v) for v in spans["mount_yaw_deg"]) <= 5
    assert cells()[0] == ("nominal", 0.0) and len(cells()) == 1 + sum(len(k.values) for k in GRID)


def test_a_sweep_writes_its_table_and_plot_and_its_nominal_cell_is_the_plain_eval(tmp_path):
    out = tmp_path / "sweep" / "robustness.json"
    sweep = run_sweep("apf", SUITE, out, episodes=3, grid=SMALL)
    plain = run_eval("apf", SUITE, 3, out=str(tmp_path / "metrics.json"))
    saved = json.loads(out.read_text())
    assert saved["rows"] == sweep["rows"] and len(saved["rows"]) == 3
    nominal = saved["rows"][0]
    assert nominal["knob"] == "nominal"
    assert nominal["success_rate"] == plain["aggregate"]["success_rate"]
    assert nominal["spl"] == plain["aggregate"]["spl"]
    table = out.with_suffix(".md").read_text()
    assert "| friction (x) | 0.6 |" in table and "| latency | 2 |" in table
    assert out.with_suffix(".png").read_bytes()[:4] == b"\x89PNG"
    for row in saved["rows"]:
        low, high = row["success_rate"]["ci95"]
        assert low <= row["success_rate"]["mean"] <= high


def test_the_sweep_leaves_the_process_shared_models_nominal(tmp_path):
    """The perturbed env's models are its own: a later plain evaluation is unchanged."""
    before = run_eval("apf", SUITE, 2, out=str(tmp_path / "a.json"))
    run_sweep("apf", SUITE, tmp_path / "s.json", episodes=2, grid=SMALL[:1])
    after = run_eval("apf", SUITE, 2, out=str(tmp_path / "b.json"))
    assert before["episode_results"] == after["episode_results"]


def test_perturb_from_the_command_line_refuses_a_recording_and_an_earlier_sweep(tmp_path, capsys):
    out = tmp_path / "r.json"
    out.write_text("{}")
    argv = ["eval", "apf", "--suite", SUITE, "--episodes", "1", "--perturb", "--out", str(out)]
    assert main(argv) == 2
    assert "holds an earlier sweep" in capsys.readouterr().err
    assert main([*argv, "--mcap", str(tmp_path / "x.mcap")]) == 2
    assert "--perturb records no episodes" in capsys.readouterr().err


@pytest.mark.slow
def test_perturb_from_the_command_line_writes_the_whole_grid(tmp_path):
    out = tmp_path / "r.json"
    argv = ["eval", "apf", "--suite", SUITE, "--episodes", "1", "--perturb", "--out", str(out)]
    assert main(argv) == 0
    rows = json.loads(out.read_text())["rows"]
    assert [(r["knob"], r["value"]) for r in rows] == cells()
