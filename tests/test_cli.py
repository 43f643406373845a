import re
import subprocess
import sys

import pytest

from p3at_mj import __version__
from p3at_mj.cli import SUBCOMMANDS, HelpParser, PlainHelpFormatter, main, plain_text


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert __version__ in capsys.readouterr().out


def test_help_lists_every_subcommand(capsys):
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for name in ("worlds", "train", "eval", "bench", "log"):
        assert name in SUBCOMMANDS and name in out


def test_no_command_prints_help(capsys):
    assert main([]) == 0
    assert "COMMAND" in capsys.readouterr().out


def test_unknown_command_is_an_error(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["fly"])
    assert exc.value.code == 2


def test_world_commands_do_not_import_torch():
    code = (
        "import sys; from p3at_mj.cli import build_parser; "
        "build_parser(['worlds', 'generate']); print('torch' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_python_dash_m_runs_the_same_command():
    run = [sys.executable, "-m", "p3at_mj"]
    out = subprocess.run([*run, "--version"], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == f"p3at-mj {__version__}"
    bad = subprocess.run([*run, "worlds", "show", "no/such/suite"], capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    lines = bad.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("p3at worlds: error:"), lines


@pytest.mark.parametrize(
    ("text", "plain"),
    [
        ("the ``range_scale`` of :class:`~p3at_mj.env.NavEnv`", "the range_scale of NavEnv"),
        (":func:`p3at_mj.worlds.generate`, :data:`X`", "p3at_mj.worlds.generate, X"),
        (":py:meth:`the reset <NavEnv.reset>`, `x`", "the reset, x"),
        ("no markup: 0.8 m/s (eq. 3's 10 m) <= 1", "no markup: 0.8 m/s (eq. 3's 10 m) <= 1"),
    ],
)
def test_plain_text_drops_restructuredtext_markup(text, plain):
    assert plain_text(text) == plain


MARKUP = re.compile(r"``|:[a-z]+(:[a-z]+)?:`|`[^`\n]*`")
"""What reStructuredText leaves in a text: literals, roles, interpreted text."""

OWN_COMMANDS = (
    [],
    ["train"],
    ["eval"],
    ["worlds"],
    ["worlds", "generate"],
    ["worlds", "show"],
    ["worlds", "check"],
)
"""The commands whose help this module's parser owns (``log`` and ``bench`` test their own)."""


def _help(command: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    with pytest.raises(SystemExit) as exc:
        main([*command, "--help"])
    assert exc.value.code == 0
    return capsys.readouterr().out


@pytest.mark.parametrize("command", OWN_COMMANDS, ids=lambda c: " ".join(c) or "p3at")
def test_help_is_plain_text(command, capsys):
    out = _help(command, capsys)
    assert out.startswith(f"usage: p3at {' '.join(command)}".rstrip())
    assert not MARKUP.search(out), MARKUP.search(out)


def test_each_command_lists_only_its_own_options(capsys):
    train = _help(["train"], capsys)
    evaluate = _help(["eval"], capsys)
    for flag in ("--gamma", "--total-steps", "--apf-rate-start", "--world-pool", "--resume"):
        assert flag in train and flag not in evaluate
    for flag in ("--control-period", "--speed", "--max-episode-steps", "--suite", "--episodes"):
        assert flag in evaluate
    assert "--suite" not in train


def test_field_help_names_every_choice_and_no_figure(capsys):
    train = " ".join(_help(["train"], capsys).split())
    for mode in ("follow", "literal", "potential"):
        assert mode in train.rsplit("--apf-mode APF_MODE", 1)[1].split("--", 1)[0]
    world_pool = train.rsplit("--world-pool WORLD_POOL", 1)[1].split("--", 1)[0]
    assert not re.search(r"\d\s*(ms|s)\b", world_pool), world_pool


def test_help_never_breaks_a_hyphenated_name():
    parser = HelpParser(prog="x", description="word " * 14 + "apf-best and --total-steps")
    parser.add_argument("--opt", help="word " * 9 + "dwa-best " + "word " * 3 + "map-pursuit")
    for width in range(40, 90):
        formatter = PlainHelpFormatter("x", width=width)
        lines = formatter._split_lines(parser._actions[-1].help, width)  # type: ignore[arg-type]
        text = formatter._fill_text(parser.description, width, "")  # type: ignore[arg-type]
        for name in ("dwa-best", "map-pursuit"):
            assert any(name in line for line in lines)
        for name in ("apf-best", "--total-steps"):
            assert name in text.replace("\n", " ")
