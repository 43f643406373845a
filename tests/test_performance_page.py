"""``benchmarks/performance.py``: a script's printed figures land in its section of the page."""

from __future__ import annotations

import argparse
import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def performance():
    spec = importlib.util.spec_from_file_location(
        "performance", ROOT / "benchmarks" / "performance.py"
    )
    module = importlib.util.module_from_spec(spec)
    sys.modules["performance"] = module
    spec.loader.exec_module(module)
    return module


def test_a_section_is_added_then_replaced_and_others_are_kept(performance, tmp_path: Path):
    page = tmp_path / "performance.md"
    page.write_text("# Performance\n\nWhat the figures mean.\n")
    performance.write_section("a.py", "<!-- begin a.py -->\nfirst\n<!-- end a.py -->", page)
    performance.write_section("b.py", "<!-- begin b.py -->\nother\n<!-- end b.py -->", page)
    performance.write_section("a.py", "<!-- begin a.py -->\nsecond\n<!-- end a.py -->", page)
    text = page.read_text()
    assert text.startswith("# Performance\n\nWhat the figures mean.\n")
    assert "second" in text and "first" not in text and "other" in text
    assert text.index("a.py") < text.index("b.py")


def test_recorded_prints_and_writes_the_command_and_machine(
    performance, tmp_path: Path, monkeypatch, capsys
):
    page = tmp_path / "performance.md"
    monkeypatch.setattr(performance, "PAGE", page)
    monkeypatch.setattr(sys, "argv", ["x_speed.py", "--steps", "10", "--record"])
    parser = argparse.ArgumentParser()
    performance.add_record_flag(parser)
    parser.add_argument("--steps")
    assert parser.parse_args(sys.argv[1:]).record
    with performance.recorded("/somewhere/benchmarks/x_speed.py"):
        print("rate 1234 steps/s")
    assert capsys.readouterr().out == "rate 1234 steps/s\n"
    text = page.read_text()
    assert "`python benchmarks/x_speed.py --steps 10`" in text
    assert "rate 1234 steps/s" in text
    assert "cores" in text and "Python 3." in text
    # another command of the same script gets a section of its own; the same command replaces its
    monkeypatch.setattr(sys, "argv", ["x_speed.py", "--steps", "20", "--record"])
    with performance.recorded("/somewhere/benchmarks/x_speed.py"):
        print("rate 999 steps/s")
    monkeypatch.setattr(sys, "argv", ["x_speed.py", "--steps", "10", "--record"])
    with performance.recorded("/somewhere/benchmarks/x_speed.py"):
        print("rate 1500 steps/s")
    text = page.read_text()
    assert "rate 999 steps/s" in text and "rate 1500 steps/s" in text
    assert "rate 1234 steps/s" not in text


def test_without_record_nothing_is_written(performance, tmp_path: Path, monkeypatch):
    page = tmp_path / "performance.md"
    monkeypatch.setattr(performance, "PAGE", page)
    with performance.recorded("x.py", ["--steps", "10"]):
        print("nothing kept")
    assert not page.exists()
