"""A library's similarity matrix drawn as a heatmap (``secrun library DIR -o heatmap.png``): one panel per
variant, each cell its percentage, the cells at least τ_E framed."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.patches import Rectangle

from secrun.report.figures import FORMATS, checked_output, save_figure
from secrun.report.similarity import VARIANT
from secrun.sec import TYPE_SIMILAR, RowMatch

#: The files a heatmap can be written as.


def heatmap_figure(names: Sequence[str], matrices: Mapping[RowMatch, np.ndarray]) -> Figure:
    """The heatmap as a matplotlib figure (no pyplot, so nothing is kept open or shown)."""
    n = len(names)
    side = max(3.0, 0.55 * n + 1.5)
    fig = Figure(figsize=(side * len(matrices) + 1.0, side + 0.6), layout="constrained")
    FigureCanvasAgg(fig)  # drawn off screen on Agg; pyplot and a GUI backend are never touched
    axes = fig.subplots(1, len(matrices), squeeze=False)[0]
    image = None
    for ax, (rows, matrix) in zip(axes, matrices.items(), strict=True):
        image = ax.imshow(matrix, cmap="viridis", vmin=0.0, vmax=100.0)
        ax.set_xticks(range(n), names, rotation=60, ha="right", fontsize=8)
        ax.set_yticks(range(n), names, fontsize=8)
        ax.set_title(f"{VARIANT[rows]} [%]", fontsize=10)
        for i in range(n):
            for j in range(n):
                value = matrix[i, j]
                ax.text(
                    j,
                    i,
                    f"{value:.0f}",
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="black" if value > 60 else "white",
                )
                if value >= TYPE_SIMILAR and i != j:
                    ax.add_patch(Rectangle((j - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="#e53e3e", lw=1.2))
    if image is not None:
        fig.colorbar(
            image, ax=list(axes), shrink=0.8, label=f"similarity [%]; framed: ≥ τ_E {TYPE_SIMILAR:.0f} %"
        )
    return fig


def write_heatmap(names: Sequence[str], matrices: Mapping[RowMatch, np.ndarray], out: str | Path) -> Path:
    """Write the heatmap to ``out`` (``.png`` or ``.svg``).

    Raises:
        SecrunError: an extension other than :data:`FORMATS`, or a path that cannot be written.
    """
    out = checked_output(out)
    return save_figure(heatmap_figure(names, matrices), out, salt="secrun-library")


__all__ = ("FORMATS", "heatmap_figure", "write_heatmap")
