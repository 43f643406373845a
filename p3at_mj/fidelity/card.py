"""The fidelity card's rows and its markdown: what :mod:`p3at_mj.fidelity.checks` measured.

Every figure in the card comes from a :class:`Row` or a :class:`Table` filled by a measurement;
this module only lays them out.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Literal

Verdict = Literal["pass", "fail", "departs"]
"""``pass`` / ``fail``: the simulation inside / outside a band it must meet (the rigid model it
is built to follow, or a peer simulator's failure it must not repeat); ``departs``: outside the
band of a figure measured on the real robot, a known departure the row's note explains."""


@dataclass(frozen=True)
class Row:
    """One row of the card.

    Attributes:
        check: What is checked.
        anchor: Where the band comes from (a paper, a peer simulator's bug report, the model).
        band: The pass band, as printed.
        value: The measured value, as printed.
        verdict: See :data:`Verdict`.
        note: For a departure or a failure: by how much and why.
    """

    check: str
    anchor: str
    band: str
    value: str
    verdict: Verdict
    note: str = ""


def judged(inside: bool, measured_robot: bool = False) -> Verdict:
    """The verdict of a row whose value is (or is not) ``inside`` its band.

    Args:
        inside: The value lies in the band.
        measured_robot: The band is a figure measured on the real robot: outside it, the row
            reports a departure rather than a failure.

    Returns:
        The verdict.
    """
    if inside:
        return "pass"
    return "departs" if measured_robot else "fail"


@dataclass(frozen=True)
class Table:
    """A table of the measurements behind some rows.

    Attributes:
        title: Its heading.
        header: Column names.
        rows: Cells, already formatted.
        text: A paragraph printed above the table.
    """

    title: str
    header: tuple[str, ...]
    rows: list[tuple[str, ...]] = field(default_factory=list)
    text: str = ""


@dataclass(frozen=True)
class Section:
    """The rows and tables of one group of checks."""

    rows: list[Row]
    tables: list[Table] = field(default_factory=list)


def percent(x: float) -> str:
    """A ratio minus one, as a signed percentage (``+1.23 %``)."""
    return f"{100 * x:+.2f} %"


def span(values: list[float], spec: str) -> str:
    """``low-high`` of the values as printed, one figure where both print alike."""
    low, high = format(min(values), spec), format(max(values), spec)
    return low if low == high else f"{low}-{high}"


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return lines


def markdown(sections: Sequence[Section], intro: str, references: Sequence[str]) -> str:
    """The card: the rows' table, the departures, the tables of measurements, the references.

    Args:
        sections: The checks' results, in order.
        intro: The paragraph under the title (how the card was made).
        references: One line per work the anchors name.

    Returns:
        The markdown text.
    """
    rows = [row for section in sections for row in section.rows]
    lines = ["# Fidelity card of the P3-AT model", "", intro, ""]
    header = ("check", "anchor", "pass band", "measured", "verdict")
    lines += _table(header, [(r.check, r.anchor, r.band, r.value, r.verdict) for r in rows])
    notes = [r for r in rows if r.note]
    if notes:
        lines += ["", "## Where the simulation departs or fails, and why", ""]
        lines += [f"- **{r.check}** ({r.verdict}): {r.note}" for r in notes]
    lines += ["", "## Measurements"]
    for table in (t for section in sections for t in section.tables):
        lines += ["", f"### {table.title}", ""]
        if table.text:
            lines += [table.text, ""]
        lines += _table(table.header, table.rows)
    lines += ["", "## References", ""]
    lines += [f"- {ref}" for ref in references]
    return "\n".join(lines) + "\n"


def verdicts(text: str) -> dict[str, str]:
    """Read the rows' verdicts back from a card's markdown (check -> verdict).

    Args:
        text: A card written by :func:`markdown`.

    Returns:
        The verdict of each check, in the order of the table.
    """
    out: dict[str, str] = {}
    lines = text.splitlines()
    start = lines.index("| check | anchor | pass band | measured | verdict |") + 2
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip("|").split(" | ")]
        out[cells[0]] = cells[-1]
    return out
