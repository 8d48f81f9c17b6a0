"""Otsu's method (Otsu 1979) on similarities [%]: where low similarities end and high ones begin.

Seed 001 §III-D turns a similarity matrix into a histogram, splits it by Otsu's method into low and high,
and takes the mean of the high similarities as the threshold τ (:func:`high_mean`). The histogram has one
bin per percent; among the splits of equal (largest) between-class variance, the one in the middle of the
gap is taken, so that two clusters far apart are split half way between them, not at the edge of either.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

#: Bins of the histogram: one per percent from 0 to 100.
BINS = 101


def otsu_threshold(values: Iterable[float]) -> float:
    """The split of ``values`` [%] by Otsu's method: the high class is the values above it.

    With fewer than two distinct values there is nothing to split: the threshold is just below the
    smallest value (so every value is high).

    Raises:
        ValueError: no values, or a value outside [0, 100] or not finite.
    """
    data = np.asarray(list(values), dtype=float)
    if data.size == 0:
        raise ValueError("Otsu's method needs at least one similarity")
    if not np.all(np.isfinite(data)) or data.min() < 0.0 or data.max() > 100.0:
        raise ValueError("similarities are percentages from 0 to 100")
    if np.unique(data).size < 2:
        return float(data.min()) - 0.5
    counts = np.bincount(np.rint(data).astype(int), minlength=BINS).astype(float)
    p = counts / counts.sum()
    centres = np.arange(BINS, dtype=float)
    w0 = np.cumsum(p)  # weight of the low class: bins 0..k
    mu = np.cumsum(p * centres)
    w1 = 1.0 - w0
    with np.errstate(divide="ignore", invalid="ignore"):
        between = (mu[-1] * w0 - mu) ** 2 / (w0 * w1)
    between[(w0 <= 0) | (w1 <= 0)] = -1.0
    best = np.flatnonzero(np.isclose(between, between.max(), rtol=1e-12, atol=1e-12))
    # Equal variance over a run of empty bins: split in its middle, between the two clusters' edges.
    return float((best[0] + best[-1]) / 2.0 + 0.5)


def high_mean(values: Iterable[float]) -> float:
    """τ of seed 001 §III-D: the mean of the values Otsu's method calls high [%]."""
    data = np.asarray(list(values), dtype=float)
    threshold = otsu_threshold(data)
    return float(data[data > threshold].mean())


__all__ = ("BINS", "high_mean", "otsu_threshold")
