"""A recognition confusion matrix as a picture (seed 001 Fig. 11 a): one row per expected label, one column
per label given, each cell the share of the row's manipulations [%] with their count."""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from secrun.report.figures import checked_output, save_figure


@dataclass(frozen=True)
class Confusion:
    """Counts of (expected, given) labels.

    Attributes:
        expected: the row labels, in order. given: the column labels, in order.
        counts: rows x columns.
    """

    expected: tuple[str, ...]
    given: tuple[str, ...]
    counts: np.ndarray

    @property
    def accuracy(self) -> float:
        """The share of manipulations given their expected label [0, 1]."""
        total = self.counts.sum()
        hits = sum(
            self.counts[i, self.given.index(e)] for i, e in enumerate(self.expected) if e in self.given
        )
        return float(hits / total) if total else 0.0


def confusion(pairs: Iterable[tuple[str, str]], order: Sequence[str] = ()) -> Confusion:
    """The confusion of ``(expected, given)`` pairs; labels in ``order`` first, the rest sorted, and the
    given labels that are no expected one after the expected ones."""
    pairs = list(pairs)
    known = [*order, *sorted({e for e, _ in pairs} - set(order))]
    expected = tuple(e for e in known if any(p[0] == e for p in pairs))
    extra = sorted({g for _, g in pairs} - set(expected))
    given = (*expected, *extra)
    counts = np.zeros((len(expected), len(given)), dtype=int)
    for e, g in pairs:
        counts[expected.index(e), given.index(g)] += 1
    return Confusion(expected, given, counts)


def confusion_figure(matrix: Confusion, title: str = "") -> Figure:
    """The matrix as a matplotlib figure (no pyplot: nothing is kept open or shown)."""
    rows, cols = matrix.counts.shape
    share = 100.0 * matrix.counts / np.maximum(matrix.counts.sum(axis=1, keepdims=True), 1)
    fig = Figure(figsize=(1.1 * cols + 3.0, 0.7 * rows + 2.4), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    image = ax.imshow(share, cmap="Blues", vmin=0.0, vmax=100.0)
    ax.set_xticks(range(cols), matrix.given, rotation=40, ha="right", fontsize=8)
    ax.set_yticks(range(rows), matrix.expected, fontsize=8)
    ax.set_xlabel("recognised as")
    ax.set_ylabel("expected (the step's action)")
    for i in range(rows):
        for j in range(cols):
            if matrix.counts[i, j]:
                colour = "white" if share[i, j] > 60 else "black"
                text = f"{share[i, j]:.0f} %\n({matrix.counts[i, j]})"
                ax.text(j, i, text, ha="center", va="center", fontsize=7, color=colour)
    fig.colorbar(image, ax=ax, label="share of the row [%]", shrink=0.8)
    ax.set_title(title or f"recognition, accuracy {100 * matrix.accuracy:.1f} %", fontsize=10)
    return fig


def write_confusion(matrix: Confusion, out: str | Path, title: str = "") -> Path:
    """Draw the matrix into ``out`` (.png or .svg).

    Raises:
        SecrunError: another extension, or the file cannot be written.
    """
    path = checked_output(out)
    return save_figure(confusion_figure(matrix, title), path, salt="secrun-confusion")


__all__ = ("Confusion", "confusion", "confusion_figure", "write_confusion")
