"""``p3at worlds generate | show | check`` and their exit codes."""

from __future__ import annotations

import json

import pytest

from p3at_mj.cli import main
from p3at_mj.worlds import load_suite


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    out = tmp_path_factory.mktemp("worlds")
    args = ["worlds", "generate", "--suite", "s", "--count", "2", "--seed", "40"]
    assert main([*args, "--difficulty", "medium", "--out", str(out), "--no-preview"]) == 0
    return out / "s"


def test_generate_writes_the_suite(suite) -> None:
    index = json.loads((suite / "suite.json").read_text())
    assert [e["seed"] for e in index["worlds"]] == [40, 41]
    for entry in index["worlds"]:
        folder = suite / entry["id"]
        assert (folder / "world.json").is_file() and (folder / "world.xml").is_file()
    assert [w.seed for w in load_suite(suite)] == [40, 41]


def test_show_prints_metrics_and_draws_previews(suite, capsys) -> None:
    assert main(["worlds", "show", str(suite), "--sort", "tortuosity"]) == 0
    out = capsys.readouterr().out
    assert "tortu" in out and "medium-0000040" in out
    assert all((suite / d / "preview.png").is_file() for d in ("medium-0000040", "medium-0000041"))


def test_check_passes_then_fails_on_broken_worlds(suite, tmp_path, capsys) -> None:
    import shutil

    assert main(["worlds", "check", str(suite)]) == 0
    broken = tmp_path / "b"
    shutil.copytree(suite, broken)
    world_json = broken / "medium-0000041" / "world.json"
    data = json.loads(world_json.read_text())
    # move an obstacle onto the goal
    data["obstacles"][0].update(x=data["goal"][0], y=data["goal"][1])
    world_json.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    assert main(["worlds", "check", str(broken)]) == 1
    assert "medium-0000041" in capsys.readouterr().err
    world_json.write_text(world_json.read_text()[:100])
    assert main(["worlds", "check", str(broken / "medium-0000041")]) == 1
    err = capsys.readouterr().err
    assert "world.json" in err and "line" in err


def test_check_names_every_broken_world_one_line_each(suite, tmp_path, capsys) -> None:
    import shutil

    broken = tmp_path / "b"
    shutil.copytree(suite, broken)
    first = broken / "medium-0000040" / "world.json"
    first.write_text(first.read_text()[:100])  # truncated
    second = broken / "medium-0000041" / "world.json"
    data = json.loads(second.read_text())
    data["obstacles"][0].update(x=data["goal"][0], y=data["goal"][1])
    second.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    assert main(["worlds", "check", str(broken)]) == 1
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 3
    assert "medium-0000040" in lines[0] and "line" in lines[0]
    assert "medium-0000041" in lines[1] and "goal" in lines[1]
    assert "2 problems" in lines[2] and str(broken) in lines[2]


def _generate(out, *more: str) -> int:
    args = ["worlds", "generate", "--suite", "g", "--difficulty", "easy", "--no-preview"]
    return main([*args, "--out", str(out), *more])


def test_generate_refuses_an_existing_suite_and_force_replaces_it_whole(tmp_path, capsys) -> None:
    assert _generate(tmp_path, "--count", "2", "--seed", "60") == 0
    before = (tmp_path / "g" / "suite.json").read_text()
    capsys.readouterr()
    assert _generate(tmp_path, "--count", "1", "--seed", "70") == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "'g'" in line and "--force" in line
    assert (tmp_path / "g" / "suite.json").read_text() == before  # untouched
    assert _generate(tmp_path, "--count", "1", "--seed", "70", "--force") == 0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["g"]  # no staging folder left
    assert sorted(p.name for p in (tmp_path / "g").iterdir()) == ["easy-0000070", "suite.json"]
    assert [w.seed for w in load_suite(tmp_path / "g")] == [70]
    assert main(["worlds", "check", str(tmp_path / "g")]) == 0


def test_generate_never_replaces_a_folder_that_is_not_a_suite(tmp_path, capsys) -> None:
    (tmp_path / "g").mkdir()
    (tmp_path / "g" / "notes.txt").write_text("mine")
    assert _generate(tmp_path, "--count", "1", "--force") == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "not a suite" in line
    assert (tmp_path / "g" / "notes.txt").read_text() == "mine"
    (tmp_path / "g" / "notes.txt").unlink()
    assert _generate(tmp_path, "--count", "1") == 0  # an empty folder is filled


def test_bad_arguments_exit_2(tmp_path) -> None:
    base = ["worlds", "generate", "--suite", "x", "--out", str(tmp_path)]
    assert main([*base, "--difficulty", "extreme"]) == 2
    assert main([*base, "--count", "0"]) == 2
    assert main(["worlds", "check", str(tmp_path / "nothing")]) == 2
    assert main(["worlds", "show", str(tmp_path)]) == 2


def test_a_shipped_suite_is_named_as_everywhere_else(capsys) -> None:
    assert main(["worlds", "show", "paper", "--sort", "tortuosity"]) == 0
    assert "paper" in capsys.readouterr().out
    assert main(["worlds", "check", "paper"]) == 0
    assert "ok: 1 world in" in capsys.readouterr().out


@pytest.mark.parametrize("command", ["show", "check"])
def test_a_missing_suite_is_one_line_naming_it_and_the_shipped_ones(command, capsys) -> None:
    assert main(["worlds", command, "no-such-suite"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert "'no-such-suite'" in line and "test-easy" in line and "paper" in line


def _edit_index(suite, tmp_path, edit) -> object:
    """A copy of ``suite`` whose suite.json ``edit`` has changed."""
    import shutil

    broken = tmp_path / "b"
    shutil.copytree(suite, broken)
    index = json.loads((broken / "suite.json").read_text())
    edit(index)
    (broken / "suite.json").write_text(json.dumps(index, indent=2))
    return broken


@pytest.mark.parametrize(
    ("edit", "named"),
    [
        (lambda i: i["worlds"].clear(), "field 'worlds' = []: a suite holds at least one world"),
        (lambda i: i["worlds"][0].update(seed=7), "field 'worlds[0].seed' = 7: disagrees"),
        (lambda i: i["worlds"].append(dict(i["worlds"][0])), "'worlds[2].id' = 'medium-0000040'"),
        (lambda i: i["worlds"][0].update(id="../s/medium-0000040"), "must name a folder"),
        (lambda i: i["worlds"][0].update(difficulty="hard"), "'worlds[0].difficulty' = 'hard'"),
        (
            lambda i: i["worlds"][1]["metrics"].update(tortuosity=9),
            "'worlds[1].metrics.tortuosity' = 9: disagrees with medium-0000041/world.json",
        ),
    ],
)
def test_check_and_every_reader_refuse_an_index_that_disagrees_with_its_worlds(
    suite, tmp_path, capsys, edit, named
) -> None:
    from p3at_mj.errors import FileFormatError

    broken = _edit_index(suite, tmp_path, edit)
    assert main(["worlds", "check", str(broken)]) == 1
    assert named in capsys.readouterr().err
    with pytest.raises(FileFormatError, match=named.replace("[", r"\[").replace("]", r"\]")):
        load_suite(broken)  # what eval, train and the env read a suite with


def test_check_names_the_field_a_hand_edit_changed(suite, tmp_path, capsys) -> None:
    import shutil

    broken = tmp_path / "b"
    shutil.copytree(suite, broken)
    world_json = broken / "medium-0000040" / "world.json"
    data = json.loads(world_json.read_text())
    data["bogus"] = 1
    world_json.write_text(json.dumps(data, indent=2, sort_keys=True) + "\n")
    assert main(["worlds", "check", str(broken / "medium-0000040")]) == 1
    assert "not in canonical form (rewritten by hand?): field 'bogus' is not a world's" in (
        capsys.readouterr().err
    )
