"""The machine drawn: the chain of states above its SEC matrix (what ``secrun graph`` writes).

The machine is a chain S1 → S2 → ... → Sm, so it is laid out by hand with matplotlib (SVG, PNG) rather
than through a Graphviz install; ``.dot`` is plain text for those who have Graphviz.

Top: one box per state with its outputs Y(i); each edge labelled with the relations that change; a loop on
every state that waits for its next column; dashed exits to the failure rail. Bottom: the SEC, one row per
relation with its type and sensor, columns under their states; changed cells highlighted, constant rows
tinted, dont_care rows hatched and greyed (the machine ignores them).
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from pathlib import Path

import matplotlib
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import FancyArrowPatch, FancyBboxPatch, Rectangle

from secrun.exceptions import SecrunError
from secrun.fsm import Machine
from secrun.spec import RelationType, pair_label

#: What ``draw`` writes, by file extension.
FORMATS = (".svg", ".png", ".dot")

# Layout in data units (1 unit = 0.55 inch on the page).
_INCH = 0.55
_BOX_W = 2.7  # narrowest state box; wider when an output label needs it
_GAP = 1.5  # between state boxes, room for the edge labels
_CHAR_W = 0.12  # one character of a 7.5 pt monospace label
_LINE = 0.34  # one text line in a state box
_CELL_H = 0.55
_LABEL_W = 5.8  # the matrix's row labels, left of S1

_COLOURS = {
    "box": "#eef3fb",
    "final": "#e3f4e6",
    "edge": "#1f4e99",
    "fail": "#c0392b",
    "changed": "#ffe08a",
    "constant": "#d8f0f4",
    "dont_care": "#f0f0f0",
    "grid": "#9aa5b1",
    "muted": "#8a8a8a",
}
_FAILURE_KINDS = (
    "precondition (at S1) · unexpected change · constant violation · postcondition · misplaced · timeout · "
    "primitive"
)


def change_labels(machine: Machine, state: int) -> list[str]:
    """The relations that change from ``state`` to the next, one label each: ``R1 N→T``."""
    cols = machine.columns
    return [f"R{r + 1} {cols[state][r].value}→{cols[state + 1][r].value}" for r in machine.changes(state)]


def draw(machine: Machine, path: str | Path) -> Path:
    """Write the machine's graph to ``path``; the extension chooses the format (see :data:`FORMATS`).

    Raises:
        SecrunError: an extension secrun cannot write, naming the valid ones, or a path it cannot write.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise SecrunError(f"{path}: cannot write '{suffix or 'no extension'}'; choose {', '.join(FORMATS)}")
    try:
        if suffix == ".dot":
            path.write_text(to_dot(machine), encoding="utf-8")
        else:
            # No date and a fixed id salt keep SVG output byte-identical from run to run.
            metadata = {"Date": None} if suffix == ".svg" else {}
            with matplotlib.rc_context({"svg.hashsalt": f"secrun-{machine.name}"}):
                figure(machine).savefig(path, format=suffix[1:], dpi=150, metadata=metadata)
    except OSError as err:
        raise SecrunError(f"{path}: cannot write: {err.strerror or err}") from err
    return path


def figure(machine: Machine) -> Figure:
    """The machine and its SEC as a matplotlib figure (no pyplot, so no GUI backend is touched)."""
    m = machine.n_states
    box_h = _LINE * (1.6 + max(len(o) for o in machine.outputs))
    top = 2.2  # room for loops and the title above the boxes
    rail = -box_h - 1.3
    matrix_top = rail - 1.1
    bottom = matrix_top - 6 * _CELL_H - 1.5
    lay = _Layout.of(machine)
    left, right = -_LABEL_W - 0.6, lay.x(m - 1) + lay.box_w / 2 + 0.6
    width, height = right - left, top - bottom
    fig = Figure(figsize=(width * _INCH, height * _INCH))
    ax = fig.add_axes((0, 0, 1, 1))
    ax.set_xlim(left, right)
    ax.set_ylim(bottom, top)
    ax.set_axis_off()
    ax.text(left + 0.3, top - 0.35, machine.name, fontsize=13, weight="bold", va="top")
    if machine.description:
        ax.text(left + 0.3, top - 0.95, machine.description, fontsize=9, style="italic", va="top")
    _draw_chain(ax, lay, machine, box_h, rail)
    _draw_matrix(ax, lay, machine, matrix_top)
    return fig


@dataclass(frozen=True)
class _Layout:
    """Where the states sit: centres ``dx`` apart, boxes ``box_w`` wide."""

    box_w: float

    @property
    def dx(self) -> float:
        return self.box_w + _GAP

    def x(self, state: int) -> float:
        return state * self.dx

    @staticmethod
    def of(machine: Machine) -> _Layout:
        longest = max((len(p.label) for outputs in machine.outputs for p in outputs), default=0)
        return _Layout(max(_BOX_W, _CHAR_W * longest + 0.5))


def _draw_chain(ax: Axes, lay: _Layout, machine: Machine, box_h: float, rail: float) -> None:
    last = machine.last
    for i, name in enumerate(machine.states):
        x = lay.x(i)
        colour = _COLOURS["final"] if i == last else _COLOURS["box"]
        ax.add_patch(
            FancyBboxPatch(
                (x - lay.box_w / 2, -box_h),
                lay.box_w,
                box_h,
                boxstyle="round,pad=0.05,rounding_size=0.2",
                facecolor=colour,
                edgecolor=_COLOURS["edge"],
                linewidth=1.6 if i == last else 1.2,
            )
        )
        ax.text(
            x,
            -0.12,
            name + ("  (final)" if i == last else ""),
            ha="center",
            va="top",
            fontsize=11,
            weight="bold",
        )
        outputs = [p.label for p in machine.outputs[i]] or ["(no outputs)"]
        for k, label in enumerate(outputs):
            ax.text(
                x,
                -0.12 - _LINE * (1.3 + k),
                label,
                ha="center",
                va="top",
                fontsize=7.5,
                family="monospace",
                color=_COLOURS["muted"] if i == last else "black",
            )
        if i == last:
            continue
        # Self-loop: f1 keeps the state until the next column is sensed.
        ax.add_patch(
            FancyArrowPatch(
                (x - 0.5, 0.05),
                (x + 0.5, 0.05),
                connectionstyle="arc3,rad=-1.1",
                arrowstyle="-|>",
                mutation_scale=10,
                color=_COLOURS["edge"],
                linewidth=1,
            )
        )
        ax.text(x, 0.75, "wait", ha="center", va="bottom", fontsize=7, color=_COLOURS["edge"])
        # The transition, labelled with what changes.
        y = -0.3
        ax.add_patch(
            FancyArrowPatch(
                (x + lay.box_w / 2 + 0.05, y),
                (lay.x(i + 1) - lay.box_w / 2 - 0.05, y),
                arrowstyle="-|>",
                mutation_scale=14,
                color=_COLOURS["edge"],
                linewidth=1.4,
            )
        )
        labels = change_labels(machine, i)
        for k, label in enumerate(labels):
            ax.text(
                (x + lay.x(i + 1)) / 2,
                y + 0.12 + 0.3 * (len(labels) - 1 - k),
                label,
                ha="center",
                va="bottom",
                fontsize=7.5,
                color=_COLOURS["edge"],
                family="monospace",
            )
        # Failure exit of this state.
        ax.add_patch(
            FancyArrowPatch(
                (x, -box_h - 0.05),
                (x, rail + 0.18),
                arrowstyle="-|>",
                mutation_scale=10,
                color=_COLOURS["fail"],
                linewidth=1,
                linestyle="--",
            )
        )
    x0, x1 = lay.x(0) - lay.box_w / 2, lay.x(last) + lay.box_w / 2
    ax.add_patch(Rectangle((x0, rail - 0.18), x1 - x0, 0.36, facecolor="#fbe9e7", edgecolor=_COLOURS["fail"]))
    ax.text(
        (x0 + x1) / 2,
        rail,
        f"failure: {_FAILURE_KINDS}",
        ha="center",
        va="center",
        fontsize=7,
        color=_COLOURS["fail"],
    )


def _draw_matrix(ax: Axes, lay: _Layout, machine: Machine, top: float) -> None:
    cols = machine.columns
    for i, name in enumerate(machine.states):
        ax.text(lay.x(i), top + 0.1, name, ha="center", va="bottom", fontsize=9, weight="bold")
    for row in range(6):
        y = top - (row + 1) * _CELL_H
        kind = machine.types[row]
        muted = kind is RelationType.DONT_CARE
        ax.text(
            -_LABEL_W,
            y + _CELL_H / 2,
            f"{pair_label(row)}",
            va="center",
            fontsize=8.5,
            family="monospace",
            color=_COLOURS["muted"] if muted else "black",
        )
        ax.text(
            -_LABEL_W + 2.7,
            y + _CELL_H / 2,
            f"{kind.value}, {machine.sensors[row].value}",
            va="center",
            fontsize=7.5,
            style="italic",
            color=_COLOURS["muted"] if muted else "black",
        )
        for i in range(machine.n_states):
            value = cols[i][row]
            changed = not muted and i > 0 and cols[i - 1][row] is not value
            fill = (
                _COLOURS["dont_care"]
                if muted
                else _COLOURS["constant"]
                if kind is RelationType.CONSTANT
                else _COLOURS["changed"]
                if changed
                else "white"
            )
            ax.add_patch(
                Rectangle(
                    (lay.x(i) - 0.5, y),
                    1.0,
                    _CELL_H,
                    facecolor=fill,
                    edgecolor=_COLOURS["grid"],
                    hatch="///" if muted else None,
                    linewidth=0.8,
                )
            )
            ax.text(
                lay.x(i),
                y + _CELL_H / 2,
                _cell_text(machine, i, row),
                ha="center",
                va="center",
                fontsize=10,
                weight="normal" if muted else "bold",
                color=_COLOURS["muted"] if muted else "black",
            )
    legend_y = top - 6 * _CELL_H - 0.7
    items = [
        (_COLOURS["changed"], None, "changes here"),
        (_COLOURS["constant"], None, "constant row"),
        (_COLOURS["dont_care"], "///", "dont_care row (ignored)"),
    ]
    x = -_LABEL_W
    for fill, hatch, text in items:
        ax.add_patch(
            Rectangle((x, legend_y), 0.45, 0.3, facecolor=fill, edgecolor=_COLOURS["grid"], hatch=hatch)
        )
        ax.text(x + 0.6, legend_y + 0.15, text, va="center", fontsize=7.5)
        x += 0.9 + 0.13 * len(text)


def to_dot(machine: Machine) -> str:
    """The machine and its SEC as Graphviz dot text (the SEC as an HTML-like table node)."""
    q = _dot_string
    lines = [
        f"digraph {q(machine.name)} {{",
        "  rankdir=LR;",
        '  node [shape=box, style="rounded,filled", fillcolor="#eef3fb", fontname="Helvetica"];',
        '  edge [fontname="Helvetica", fontsize=10];',
    ]
    for i, name in enumerate(machine.states):
        outputs = [p.label for p in machine.outputs[i]]
        label = "\n".join([name + (" (final)" if i == machine.last else ""), *outputs])
        extra = ', fillcolor="#e3f4e6", peripheries=2' if i == machine.last else ""
        lines.append(f"  {name} [label={q(label)}{extra}];")
    lines.append('  failure [shape=octagon, style=filled, fillcolor="#fbe9e7", color="#c0392b"];')
    for i in range(machine.last):
        a, b = machine.states[i], machine.states[i + 1]
        lines.append(f"  {a} -> {b} [label={q(chr(10).join(change_labels(machine, i)))}];")
        lines.append(f'  {a} -> {a} [label="wait", style=dotted];')
        lines.append(f'  {a} -> failure [style=dashed, color="#c0392b"];')
    lines.append(f'  sec [shape=plaintext, style="", label=<{_sec_table(machine)}>];')
    lines.append("}")
    return "\n".join(lines) + "\n"


def _dot_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _cell_text(machine: Machine, state: int, row: int) -> str:
    """A cell's letter; lower case on dont_care rows, as the reference tables write them."""
    value = machine.columns[state][row].value
    return value.lower() if machine.types[row] is RelationType.DONT_CARE else value


def _sec_table(machine: Machine) -> str:
    head = "".join(f"<TD><B>{s}</B></TD>" for s in machine.states)
    rows = [f'<TR><TD ALIGN="LEFT"><B>relation</B></TD><TD>type, sensor</TD>{head}</TR>']
    for row in range(6):
        kind = machine.types[row]
        colour = {RelationType.CONSTANT: "#d8f0f4", RelationType.DONT_CARE: "#f0f0f0"}.get(kind, "white")
        cells = "".join(
            f'<TD BGCOLOR="{colour}">{_cell_text(machine, i, row)}</TD>' for i in range(machine.n_states)
        )
        what = f"{kind.value}, {machine.sensors[row].value}"
        rows.append(f'<TR><TD ALIGN="LEFT">{html.escape(pair_label(row))}</TD><TD>{what}</TD>{cells}</TR>')
    return '<TABLE BORDER="0" CELLBORDER="1" CELLSPACING="0">' + "".join(rows) + "</TABLE>"
