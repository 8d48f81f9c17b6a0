"""The failure picture's two panels, drawn on matplotlib axes: x in sim seconds, y in lanes (R1 at 0, down).

The timeline panel: the machine's states as shaded bands named above it, one lane per relation R1..R6
(its label, the expected strip, the observed bar, mismatches hatched), the primitives lane above them, each
injected fault at its onset and the failure with a callout on every row at fault. Beside it the chain panel
(:mod:`secrun.report.sec_panel`): the SEC's columns, rows level with their lanes. :mod:`secrun.report.plot`
sizes the page and places them.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from matplotlib.axes import Axes
from matplotlib.patches import Rectangle
from matplotlib.transforms import blended_transform_factory

from secrun.report.timeline import (
    UNSETTLED,
    Chain,
    FaultMark,
    PrimitiveSpan,
    Segment,
    StateSpan,
    expected_timeline,
    failure_kind,
    mismatch_spans,
    primitive_spans,
    state_spans,
    timeline,
)
from secrun.spec import RelationType, pair_label

__all__ = (
    "COLOURS",
    "LABEL_ROW",
    "DARK_VALUES",
    "PRIMITIVE_Y",
    "draw_failure",
    "draw_fault",
    "draw_lanes",
    "draw_primitives",
    "draw_states",
    "lane_y",
)

#: The picture's palette: the relation values, the state bands, the lane tints, the marks.
COLOURS = {
    "N": "#d3dae3",
    "T": "#2b6cb0",
    "A": "#dd8a1f",
    UNSETTLED: "#ffffff",
    "band": ("#eef1f5", "#fbfcfd"),
    "constant": "#dff1f4",
    "dont_care": "#f1f1f1",
    "primitive": ("#e4ebf5", "#d4dfee"),
    "fault": "#7b3294",
    "failure": "#c0392b",
    "success": "#1e7b34",
    "muted": "#8a8a8a",
    "edge": "#6b7785",
}
#: Letters drawn in white on these fills, in black on the others.
DARK_VALUES = {"T"}

# One y unit is one lane, time runs along x in sim seconds.
LABEL_ROW = 0.5  # one row of fault / failure labels above the lanes [lanes]
PRIMITIVE_Y = 1.0  # centre of the primitives lane; relation row r is centred at y = -r


def lane_y(row: int) -> float:
    """The centre of row ``row``'s lane (R1 on top)."""
    return -float(row)


def draw_states(
    ax: Axes, spans: Sequence[StateSpan], failure: dict[str, Any] | None, per_char: float
) -> None:
    """The state bands, their names above the axes, and a line at each transition."""
    above = blended_transform_factory(ax.transData, ax.transAxes)
    for k, span in enumerate(spans):
        ax.axvspan(span.t0, span.t1, color=COLOURS["band"][k % 2], zorder=0, linewidth=0)
        if k:
            ax.axvline(span.t0, color=COLOURS["edge"], linewidth=0.7, zorder=1)
    # States passed in an instant would print their names over each other: the last state's name is
    # always written (where the run ended or failed), the others where they leave room.
    width = per_char * 10 / 7.5  # one character of a 10 pt name [s]
    written: list[float] = []
    for k in (len(spans) - 1, *range(len(spans) - 1)):
        span = spans[k]
        x = (span.t0 + span.t1) / 2
        if any(abs(x - other) < width * (len(span.state) + 1) for other in written):
            continue
        written.append(x)
        failed = failure is not None and k == len(spans) - 1
        ax.text(
            x,
            1.01,
            span.state,
            transform=above,
            ha="center",
            va="bottom",
            fontsize=10,
            weight="bold",
            color=COLOURS["failure"] if failed else "black",
        )
    ax.set_xlabel("sim time [s]", fontsize=9)
    ax.tick_params(axis="x", labelsize=8)
    ax.set_yticks([])
    for side in ("top", "right", "left"):
        ax.spines[side].set_visible(False)


def draw_lanes(ax: Axes, chain: Chain, records: Sequence[dict[str, Any]], per_char: float) -> None:
    """Each relation's lane: its label, the expected strip and the observed bar, mismatches hatched."""
    observed, expected, mismatched = timeline(records), expected_timeline(records), mismatch_spans(records)
    spans = state_spans(records)
    for row in range(6):
        y = lane_y(row)
        watched = chain.watched(row)
        _draw_lane_label(ax, chain, row, spans[0].t0, spans[-1].t1)
        # The machine expects nothing of a dont_care row, so it gets no expected strip.
        if watched:
            for seg, span in zip(expected[row], spans, strict=True):
                awaited = chain.awaited(span.index, row)
                _bar(ax, seg, y + 0.2, 0.2, alpha=0.55)
                text = f"{seg.value} → {awaited}" if awaited else seg.value
                _letter(ax, seg, y + 0.3, text, per_char=per_char, fontsize=6.5, colour="#333333")
        for seg in observed[row]:
            _bar(ax, seg, y - 0.38, 0.5, alpha=1.0 if watched else 0.35)
            ink = COLOURS["muted"] if not watched else "white" if seg.value in DARK_VALUES else "black"
            # Lettered once per state, so each band reads on its own against its expected strip.
            for span in spans:
                piece = Segment(max(seg.t0, span.t0), min(seg.t1, span.t1), seg.value)
                _letter(ax, piece, y - 0.13, seg.value, per_char=per_char, fontsize=8.5, colour=ink)
        for a, b in mismatched[row]:
            ax.add_patch(
                Rectangle(
                    (a, y - 0.38),
                    b - a,
                    0.5,
                    fill=False,
                    hatch="xxx",
                    linewidth=1.2,
                    edgecolor=COLOURS["failure"],
                    zorder=4,
                )
            )


def _draw_lane_label(ax: Axes, chain: Chain, row: int, t0: float, t1: float) -> None:
    """A lane's pair, type and sensor left of the axes; constant lanes tinted and dont_care lanes hatched
    over the run from ``t0`` to ``t1`` [s]."""
    y, kind, watched = lane_y(row), chain.types[row], chain.watched(row)
    if kind in (RelationType.CONSTANT.value, RelationType.DONT_CARE.value):
        ax.add_patch(
            Rectangle(
                (t0, y - 0.5),
                t1 - t0,
                1.0,
                facecolor=COLOURS["constant" if watched else "dont_care"],
                hatch=None if watched else "////",
                edgecolor="#dcdcdc",
                linewidth=0,
                alpha=0.6,
                zorder=0.5,
            )
        )
    ax.axhline(y - 0.5, color="#c9ced6", linewidth=0.6, zorder=1)
    left = blended_transform_factory(ax.transAxes, ax.transData)
    colour = "black" if watched else COLOURS["muted"]
    weight = "bold" if watched else "normal"
    ax.text(
        -0.012,
        y + 0.13,
        pair_label(row),
        transform=left,
        ha="right",
        va="center",
        fontsize=9.5,
        family="monospace",
        color=colour,
        weight=weight,
    )
    what = f"{kind}, {chain.sensors[row]}" + ("" if watched else " (ignored)")
    ax.text(
        -0.012,
        y - 0.22,
        what,
        transform=left,
        ha="right",
        va="center",
        fontsize=7.5,
        style="italic",
        color=colour,
    )


def _bar(ax: Axes, seg: Segment, y: float, height: float, *, alpha: float) -> None:
    """One segment of a lane, from ``y`` up by ``height`` [lanes], coloured by its value."""
    if seg.t1 <= seg.t0:
        return
    ax.add_patch(
        Rectangle(
            (seg.t0, y),
            seg.t1 - seg.t0,
            height,
            facecolor=COLOURS.get(seg.value, COLOURS[UNSETTLED]),
            edgecolor=COLOURS["edge"],
            hatch="." if seg.value == UNSETTLED else None,
            linewidth=0.5,
            alpha=alpha,
            zorder=3,
        )
    )


def _letter(
    ax: Axes, seg: Segment, y: float, text: str, *, per_char: float, fontsize: float, colour: str
) -> None:
    """A segment's value written inside it, when it fits (``per_char``: one 7.5 pt character [s])."""
    if seg.value == UNSETTLED or seg.t1 - seg.t0 < per_char * (len(text) + 1.5) * fontsize / 7.5:
        return
    ax.text(
        (seg.t0 + seg.t1) / 2,
        y,
        text,
        ha="center",
        va="center",
        fontsize=fontsize,
        weight="bold",
        color=colour,
        zorder=5,
    )


def draw_primitives(
    ax: Axes, records: Sequence[dict[str, Any]], failure: dict[str, Any] | None, per_char: float
) -> None:
    """The lane of primitives (the one running at the failure outlined red), and a tick at each retry."""
    y = PRIMITIVE_Y
    left = blended_transform_factory(ax.transAxes, ax.transData)
    ax.text(-0.012, y, "primitives", transform=left, ha="right", va="center", fontsize=9, style="italic")
    ax.axhline(y - 0.5, color="#9aa5b1", linewidth=0.8, zorder=1)
    spans = primitive_spans(records)
    failed = _failed_primitive(spans, failure)
    for k, span in enumerate(spans):
        width = span.t1 - span.t0
        ax.add_patch(
            Rectangle(
                (span.t0, y - 0.28),
                width,
                0.56,
                facecolor=COLOURS["primitive"][k % 2],
                edgecolor=COLOURS["failure"] if k == failed else COLOURS["edge"],
                linewidth=1.8 if k == failed else 0.5,
                zorder=4 if k == failed else 3,
            )
        )
        if width > per_char * (len(span.label) + 1):
            ax.text(
                span.t0 + width / 2,
                y,
                span.label,
                ha="center",
                va="center",
                fontsize=7.5,
                family="monospace",
                zorder=5,
            )
    for record in records:
        if record["event"] == "retry":
            t = float(record["t"])
            ax.plot([t, t], [y - 0.45, y + 0.45], color=COLOURS["failure"], linewidth=1.2, zorder=6)
            ax.text(
                t,
                y + 0.3,
                f" retry {record['attempt']}",
                ha="left",
                va="center",
                fontsize=7.5,
                color=COLOURS["failure"],
                zorder=6,
            )


def _failed_primitive(spans: Sequence[PrimitiveSpan], failure: dict[str, Any] | None) -> int | None:
    """Which of ``spans`` was running when the run failed (the last of its label started by then), or None."""
    if failure is None or not failure.get("primitive"):
        return None
    t = float(failure["time"])
    running = [k for k, s in enumerate(spans) if s.label == failure["primitive"] and s.t0 <= t]
    return running[-1] if running else None


def _label_at(ax: Axes, t: float, y: float, text: str, colour: str, t0: float, xmax: float) -> None:
    """A label beside the line at ``t``: to its right in the left half of the picture, else to its left."""
    right = t < t0 + 0.5 * (xmax - t0)
    ax.text(
        t + (1 if right else -1) * 0.004 * (xmax - t0),
        y,
        text,
        ha="left" if right else "right",
        va="center",
        fontsize=8,
        color=colour,
        zorder=7,
        bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": colour, "linewidth": 0.6},
    )


def draw_fault(ax: Axes, mark: FaultMark, y: float, t0: float, end: float, xmax: float) -> None:
    """A fault: a dashed line at its onset (dotted if skipped), a bar while it acted, and its label."""
    colour = COLOURS["muted"] if mark.skipped else COLOURS["fault"]
    if mark.t is None:
        _label_at(ax, t0, y, f"fault {mark.label}", colour, t0, xmax)
        return
    ax.axvline(mark.t, color=colour, linestyle=":" if mark.skipped else "--", linewidth=1.4, zorder=6)
    if not mark.skipped:
        # How long it acted: a knock's push is a sliver, a stall lasts to the end.
        until = mark.clear if mark.clear is not None else end
        ax.add_patch(
            Rectangle(
                (mark.t, y - LABEL_ROW / 2),
                until - mark.t,
                0.07,
                facecolor=colour,
                linewidth=0,
                alpha=0.6,
                zorder=6,
            )
        )
    _label_at(ax, mark.t, y, f"fault {mark.label}", colour, t0, xmax)


def draw_failure(ax: Axes, failure: dict[str, Any], y: float, t0: float, xmax: float) -> None:
    """The failure: a red line at its time, a marker and a callout on each row at fault, its label."""
    t = float(failure["time"])
    red = COLOURS["failure"]
    ax.axvline(t, color=red, linewidth=1.8, zorder=6)
    during = f" during {failure['primitive']}" if failure.get("primitive") else ""
    _label_at(ax, t, y, f"failure: {failure_kind(failure)} in {failure['state']}{during}", red, t0, xmax)
    for m in failure["mismatches"]:
        row, seen = int(m["row"]), m.get("observed") or UNSETTLED
        ax.plot(
            [t],
            [lane_y(row) - 0.13],
            marker="o",
            markersize=12,
            markerfacecolor=COLOURS.get(seen, "white"),
            markeredgecolor=red,
            markeredgewidth=2.2,
            zorder=8,
            clip_on=False,
        )
        expected = " or ".join(m.get("expected") or ()) or "?"
        observed = seen if seen != UNSETTLED else "unsettled"
        said = f"R{row + 1} is {observed} ({m.get('sensor', '?')}), expected {expected}"
        away = failure.get("misplacement")
        if isinstance(away, dict):
            # The relation is what the chain wants; where it happened is what is wrong.
            off = float(away.get("distance", 0.0)) * 100
            said = f"R{row + 1} {observed}, with {away.get('role')} {off:.1f} cm from where it was going"
        ax.text(
            t + 0.012 * (xmax - t0),
            lane_y(row) - 0.13,
            said,
            ha="left",
            va="center",
            fontsize=8,
            color=red,
            weight="bold",
            zorder=8,
        )
