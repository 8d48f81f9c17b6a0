"""A run's failure picture, drawn from its JSONL trace (what ``secrun plot`` writes).

One horizontal lane per relation R1..R6, labelled with its pair, type and sensor (dont_care lanes greyed
and hatched, constant lanes tinted). Time runs along x in sim seconds; the machine's states are shaded
bands, named at the top. In each lane a thick bar shows the observed (debounced) value over time, coloured
N / T / A / unsettled, and on watched rows a thin strip above it the value the current state's column
expects; where a watched row differs from its column, the bar is hatched red. A lane above the relations
shows the primitives that ran (and any retry). Each injected fault is a dashed line at its onset, labelled
as it was written; the failure is a red line with a marker on every row at fault (observed vs expected)
and its sentence as the caption. On the right, the whole chain: the SEC's columns, unvisited ones faded
and the cells the failure broke outlined. A trace cut off by a kill (no ``end`` or ``summary`` record)
still draws, up to its last line.

The picture needs only the trace: the chain's columns, types and sensors are in its ``start`` record.

The timeline it draws is read from the trace by :mod:`secrun.report.timeline` and its panels are drawn by
:mod:`secrun.report.lanes`; this module sizes the page, places the panels, and writes the title, the key and
the caption.
"""

from __future__ import annotations

import textwrap
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.legend_handler import HandlerPatch
from matplotlib.lines import Line2D
from matplotlib.patches import Patch, Rectangle

from secrun.report.figures import FORMATS, checked_output, save_figure
from secrun.report.lanes import (
    COLOURS,
    LABEL_ROW,
    PRIMITIVE_Y,
    draw_failure,
    draw_fault,
    draw_lanes,
    draw_primitives,
    draw_states,
)
from secrun.report.sec_panel import draw_sec
from secrun.report.timeline import (
    UNSETTLED,
    Chain,
    FaultMark,
    end_record,
    end_time,
    failure_kind,
    failure_record,
    fault_marks,
    headline,
    mismatch_spans,
    not_made_record,
    state_spans,
    summary_record,
)
from secrun.report.trace_records import check_records

__all__ = ("FORMATS", "figure", "plot_trace")

_VALUE_NAMES = {"N": "N  not touching", "T": "T  touching", "A": "A  absent", UNSETTLED: "unsettled"}

# Layout: one y unit is one lane; inches are fixed so text keeps its size whatever the run's length.
_LANE_IN = 0.5  # one lane [in]
_LEFT_IN, _MAIN_IN, _GAP_IN, _CELL_IN, _RIGHT_IN = 2.0, 9.6, 0.45, 0.42, 0.3
_TOP_IN, _AXIS_IN, _LEGEND_IN, _CAPTION_LINE_IN = 1.05, 0.55, 0.42, 0.2
_CALLOUT_IN = 1.7  # room right of the end of a failed run for the observed-vs-expected callouts [in]
_CHAR_IN = 0.055  # one character of 7.5 pt text [in]
_WRAP = 150  # characters per caption line
_MIN_SPAN = 0.5  # the time axis of a trace cut off at its start still spans this much [s]


def _subtitle(records: Sequence[dict[str, Any]], marks: Sequence[FaultMark]) -> str:
    summary = summary_record(records)
    if summary is None:
        where = "no summary record: the run was cut off"
    else:
        seed = summary.get("seed")
        where = f"scene {summary.get('scene') or '(none)'} · " + (
            "nominal (no seed)" if seed is None else f"seed {seed}"
        )
    visited = " → ".join(s.state for s in state_spans(records))
    faults = "; ".join(f"{m.fault} ({m.target})" if m.target else m.fault for m in marks)
    faults = f" · faults: {faults}" if marks else " · no faults injected"
    retries = sum(1 for r in records if r["event"] == "retry")
    again = f" · {retries} retr{'y' if retries == 1 else 'ies'}" if retries else ""
    return f"{where} · states {visited}{again}{faults}"


def _caption(records: Sequence[dict[str, Any]]) -> tuple[str, str]:
    """The caption under the picture and its colour."""
    failure, outcome = failure_record(records), end_record(records)
    not_made = not_made_record(records)
    if not_made is not None:
        return (
            f"Fault {not_made['fault']} could not be made, so the run tested nothing of it: "
            f"{not_made.get('reason') or 'no reason given'}.",
            COLOURS["failure"],
        )
    if failure is not None:
        return f"{failure_kind(failure).capitalize()}: {failure['sentence']}", COLOURS["failure"]
    end, last = end_time(records), state_spans(records)[-1]
    if outcome is not None and outcome.get("success"):
        return (
            f"Success: every column of the chain was observed in order; {last.state}, the last, was reached "
            f"at {last.t0:.2f} s and the run ended at {end:.2f} s.",
            COLOURS["success"],
        )
    return (
        f"The trace stops at {end:.2f} s without an end record: the run was cut off before it ended.",
        COLOURS["muted"],
    )


def plot_trace(records: Sequence[dict[str, Any]], out: str | Path) -> Path:
    """Write the failure picture of a run's trace records to ``out`` (``.png`` or ``.svg``).

    Raises:
        SecrunError: an extension other than :data:`FORMATS`, records that are not a secrun trace, or a path
            that cannot be written.
    """
    out = checked_output(out)
    return save_figure(figure(records), out, salt="secrun-plot")


def figure(records: Sequence[dict[str, Any]]) -> Figure:
    """The failure picture as a matplotlib figure (no pyplot, so nothing is kept open or shown).

    Raises:
        SecrunError: the records are not a secrun trace (:func:`check_records`).
    """
    check_records(records)
    chain = Chain.of(records)
    marks = fault_marks(records)
    failure = failure_record(records)
    spans = state_spans(records)
    caption, caption_colour = _caption(records)
    caption_lines = textwrap.wrap(caption, _WRAP)
    labels = len(marks) + (failure is not None)
    top = PRIMITIVE_Y + 0.5 + LABEL_ROW * labels + 0.1
    bottom = -5.55
    axes_in = (top - bottom) * _LANE_IN
    bottom_in = _AXIS_IN + _LEGEND_IN + _CAPTION_LINE_IN * len(caption_lines) + 0.1
    width_in = _LEFT_IN + _MAIN_IN + _GAP_IN + _CELL_IN * len(chain.states) + _RIGHT_IN
    height_in = _TOP_IN + axes_in + bottom_in
    fig = Figure(figsize=(width_in, height_in))
    # Drawn off screen on Agg (SVG switches canvas when saving); pyplot and a GUI backend are never touched.
    FigureCanvasAgg(fig)

    def box(left: float, w: float) -> tuple[float, float, float, float]:
        return (left / width_in, bottom_in / height_in, w / width_in, axes_in / height_in)

    ax = fig.add_axes(box(_LEFT_IN, _MAIN_IN))
    sec = fig.add_axes(box(_LEFT_IN + _MAIN_IN + _GAP_IN, _CELL_IN * len(chain.states)))
    t0, t1 = spans[0].t0, end_time(records)
    length = max(t1 - t0, _MIN_SPAN)
    # A failed run ends at its failure: the callouts go in the room right of that instant.
    room = _CALLOUT_IN if failure is not None and failure["mismatches"] else 0.15
    xmax = t1 + length * room / (_MAIN_IN - room)
    ax.set_xlim(t0, xmax)
    ax.set_ylim(bottom, top)
    sec.set_ylim(bottom, top)
    per_char = _CHAR_IN * (xmax - t0) / _MAIN_IN  # one label character in seconds

    draw_states(ax, spans, failure, per_char)
    draw_lanes(ax, chain, records, per_char)
    draw_primitives(ax, records, failure, per_char)
    y = PRIMITIVE_Y + 0.5 + LABEL_ROW / 2
    if failure is not None:
        draw_failure(ax, failure, y + LABEL_ROW * len(marks), t0, xmax)
    for k, mark in enumerate(marks):
        draw_fault(ax, mark, y + LABEL_ROW * (len(marks) - 1 - k), t0, t1, xmax)
    draw_sec(sec, chain, spans, failure)

    fig.text(0.012, 1 - 0.3 / height_in, headline(records), fontsize=13, weight="bold", va="center")
    fig.text(0.012, 1 - 0.58 / height_in, _subtitle(records, marks), fontsize=8.5, va="center")
    # Under the time axis: the key, then the caption at the foot of the picture.
    caption_in = 0.1 + _CAPTION_LINE_IN * len(caption_lines)
    _legend(
        fig,
        (caption_in + _LEGEND_IN / 2) / height_in,
        mismatched=any(mismatch_spans(records)),
        faulted=bool(marks),
        failed=failure is not None,
    )
    for k, line in enumerate(caption_lines):
        y_in = caption_in - _CAPTION_LINE_IN * (k + 0.5)
        fig.text(_LEFT_IN / width_in, y_in / height_in, line, fontsize=9, color=caption_colour, va="center")
    return fig


def _legend(fig: Figure, y: float, *, mismatched: bool, faulted: bool, failed: bool) -> None:
    """The key under the time axis at figure height ``y`` (0..1): the values, the expected strip, and the
    marks the picture holds."""
    handles: list[Patch | Line2D] = [
        Patch(
            facecolor=COLOURS[v],
            edgecolor=COLOURS["edge"],
            hatch="." if v == UNSETTLED else None,
            label=_VALUE_NAMES[v],
        )
        for v in ("N", "T", "A", UNSETTLED)
    ]
    thin = Patch(
        facecolor=COLOURS["T"],
        edgecolor=COLOURS["edge"],
        alpha=0.55,
        label="thin strip: what the state's column expects (→ the change it awaits)",
    )
    handles.append(thin)
    if mismatched:
        handles.append(
            Patch(
                facecolor="white",
                edgecolor=COLOURS["failure"],
                hatch="xxx",
                label="a value not allowed here",
            )
        )
    if faulted:
        handles.append(Line2D([], [], color=COLOURS["fault"], linestyle="--", label="fault onset"))
    if failed:
        handles.append(
            Line2D(
                [],
                [],
                color=COLOURS["failure"],
                marker="o",
                markerfacecolor="white",
                markeredgewidth=2,
                label="failure, rows at fault",
            )
        )
    fig.legend(
        handles=handles,
        loc="center",
        bbox_to_anchor=(0.5, y),
        ncol=len(handles),
        fontsize=7.5,
        frameon=False,
        handlelength=1.8,
        columnspacing=1.4,
        handler_map={thin: HandlerPatch(_thin)},
    )


def _thin(
    legend: Legend,
    orig_handle: Patch,
    xdescent: float,
    ydescent: float,
    width: float,
    height: float,
    fontsize: float,
) -> Rectangle:
    """The legend's key for the expected strip: as thin beside the bars as it is in the lanes."""
    return Rectangle((-xdescent, -ydescent + 0.55 * height), width, 0.45 * height)
