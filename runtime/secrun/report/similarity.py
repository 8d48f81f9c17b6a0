"""How alike chains are, for people: one comparison with its row correspondence, or a library's matrix, as
rich tables (``secrun compare``, ``secrun library``)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from rich import box
from rich.console import Console, Group
from rich.table import Table
from rich.text import Text

from secrun.sec import TYPE_SIMILAR, RowMatch, Sec, Similarity

#: The width tables are printed at into a file or a pipe (a terminal's own width is kept).
WIDE = 160
#: How each variant is named in titles.
VARIANT = {RowMatch.LABELS: "role-aware", RowMatch.FREE: "role-free, the paper's"}


def comparison(first: Sec, second: Sec, result: Similarity, rows: RowMatch) -> Group:
    """The percentage and its parts, which rows correspond (each with its row in both chains) and which
    columns were paired in order."""
    a, b = first.name or "first", second.name or "second"
    verdict = "at least" if result.percent >= TYPE_SIMILAR else "below"
    head = Text.assemble(
        (f"{a} ~ {b}", "bold"),
        f", {VARIANT[RowMatch(rows)]}: ",
        (f"{result.percent:.1f} %", "bold"),
        f"\nspatial {result.spatial:.1f} %, temporal {result.temporal:.1f} %; "
        f"{verdict} τ_E {TYPE_SIMILAR:.0f} %",
    )
    table = Table(title="row correspondence", title_justify="left")
    for name in (a, "", b, ""):
        table.add_column(name)
    partnered = {theirs for _, theirs in result.rows}
    for mine, theirs in result.rows:
        shown = (str(theirs), " ".join(second.row(theirs))) if theirs else ("—", "")
        table.add_row(str(mine), " ".join(first.row(mine)), *shown)
    # The rows of the second chain compared but left without a partner (the first's are in result.rows).
    compared = second.core() if RowMatch(rows) is RowMatch.FREE else second.asserted()
    for pair in compared.pairs:
        if pair not in partnered:
            table.add_row("—", "", str(pair), " ".join(second.row(pair)))
    columns = ", ".join(f"{i + 1}↔{j + 1}" for i, j in result.columns) or "none"
    tail = Text(f"transitions paired in order ({a}↔{b}): {columns}")
    return Group(head, table, tail)


def matrix_table(chains: Sequence[Sec], matrix: np.ndarray, rows: RowMatch) -> Table:
    """The similarity [%] of every two chains, columns numbered as the rows; type-similar pairs (at least
    τ_E) in bold."""
    names = [s.name for s in chains]
    table = Table(
        title=f"similarity [%], {VARIANT[RowMatch(rows)]}; bold: type-similar (≥ τ_E {TYPE_SIMILAR:.0f} %)",
        title_justify="left",
        box=box.SIMPLE_HEAD,
        padding=(0, 1),
        pad_edge=False,
    )
    table.add_column("")
    for k in range(len(names)):
        table.add_column(str(k + 1), justify="right")
    for i, (name, values) in enumerate(zip(names, matrix, strict=True)):
        cells = [
            Text(f"{v:.1f}", style="bold" if v >= TYPE_SIMILAR and i != j else "")
            for j, v in enumerate(values)
        ]
        table.add_row(f"{i + 1:>2} {name}", *cells)
    return table


def print_comparison(
    first: Sec, second: Sec, result: Similarity, rows: RowMatch, console: Console | None = None
) -> None:
    """Print :func:`comparison`."""
    (console or Console()).print(comparison(first, second, result, rows))


def print_library(
    chains: Sequence[Sec], matrices: Mapping[RowMatch, np.ndarray], console: Console | None = None
) -> None:
    """Print the matrix of each variant."""
    console = console or Console()
    if not console.is_terminal:
        console.width = max(console.width, WIDE)  # a file or pipe has room: no cell is cut short
    for rows, matrix in matrices.items():
        console.print(matrix_table(chains, matrix, rows))


__all__ = ("VARIANT", "comparison", "matrix_table", "print_comparison", "print_library")
