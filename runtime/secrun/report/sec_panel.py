"""The failure picture's chain panel, beside the timeline: the SEC's columns, each row level with its lane
(:mod:`secrun.report.lanes`), unvisited columns faded, the cells the failure broke outlined."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from matplotlib.axes import Axes
from matplotlib.patches import Rectangle

from secrun.report.lanes import COLOURS, DARK_VALUES, PRIMITIVE_Y, lane_y
from secrun.report.timeline import Chain, StateSpan

__all__ = ("draw_sec",)


def _failed_column(failure: dict[str, Any]) -> int:
    """The column the failure did not meet: the next one for a postcondition, else its own state's."""
    return int(failure["index"]) + (failure["kind"] == "postcondition")


def draw_sec(ax: Axes, chain: Chain, spans: Sequence[StateSpan], failure: dict[str, Any] | None) -> None:
    """The chain on the right, rows beside their lanes: unvisited columns faded, broken cells outlined."""
    m = len(chain.states)
    ax.set_xlim(0, m)
    ax.set_axis_off()
    visited = {s.index for s in spans}
    broken: set[tuple[int, int]] = set()
    if failure is not None:
        column = min(_failed_column(failure), m - 1)
        broken = {(column, int(mm["row"])) for mm in failure["mismatches"]}
    ax.text(
        m / 2, PRIMITIVE_Y + 0.1, "the chain (SEC)", ha="center", va="bottom", fontsize=8.5, style="italic"
    )
    for i, name in enumerate(chain.states):
        seen = i in visited
        ax.text(
            i + 0.5,
            PRIMITIVE_Y - 0.3,
            name,
            ha="center",
            va="center",
            fontsize=8.5,
            weight="bold",
            color="black" if seen else COLOURS["muted"],
        )
        for row in range(6):
            value = chain.columns[i][row]
            watched = chain.watched(row)
            alpha = (1.0 if seen else 0.3) * (1.0 if watched else 0.35)
            y = lane_y(row) - 0.4
            ax.add_patch(
                Rectangle(
                    (i + 0.06, y),
                    0.88,
                    0.8,
                    facecolor=COLOURS.get(value, "white"),
                    edgecolor=COLOURS["edge"],
                    linewidth=0.5,
                    alpha=alpha,
                )
            )
            ax.text(
                i + 0.5,
                y + 0.4,
                value if watched else value.lower(),
                ha="center",
                va="center",
                fontsize=9,
                weight="bold",
                alpha=max(alpha, 0.45),
                color="white" if value in DARK_VALUES else "black",
            )
            if (i, row) in broken:
                ax.add_patch(
                    Rectangle(
                        (i + 0.02, y - 0.04),
                        0.96,
                        0.88,
                        fill=False,
                        edgecolor=COLOURS["failure"],
                        linewidth=2.2,
                        zorder=5,
                    )
                )
