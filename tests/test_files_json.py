"""What an earlier attempt left: JSON objects read leniently, compared as JSON writes them."""

from __future__ import annotations

from pathlib import Path

from p3at_mj.files import read_json_object, same_as_written, write_json


def test_a_json_object_is_read_and_anything_else_is_none(tmp_path: Path) -> None:
    path = tmp_path / "job.json"
    assert read_json_object(path) is None  # missing
    write_json(path, {"seed": 3, "hidden": (64, 64)})
    assert read_json_object(path) == {"seed": 3, "hidden": [64, 64]}
    path.write_text('{"seed": 3, "hid')  # cut short by a kill mid-write
    assert read_json_object(path) is None
    path.write_text("[1, 2]")  # JSON, but not an object
    assert read_json_object(path) is None
    path.write_bytes(b"\xff\xfe")
    assert read_json_object(path) is None


def test_a_value_is_compared_as_json_would_write_it() -> None:
    assert same_as_written({"hidden": [64, 64], "1": 0.5}, {"hidden": (64, 64), 1: 0.5})
    assert not same_as_written({"hidden": [64, 64]}, {"hidden": (64, 128)})
    assert not same_as_written(None, {"seed": 0})
