"""Which segment is the manipulator (seed 001 §III-E 1, Algorithm 1), from the chain alone.

The manipulator (the hand) keeps going from not touching a thing to touching it and back: its rows hold
many ``[N, T, ..., T, N]`` blocks, and together they stretch over most of the activity. Algorithm 1 marks,
per segment, the columns its rows' blocks span (a block from the N before its first T to the N that ends
it) and gives the segment the share of the chain marked; the manipulator is the segment of the largest
share. The seed counts columns; here a column counts for as long as it lasted (durations given), as the
seed's text says ("how wide the touching relations stretch along the temporal duration"): label noise
adds columns of a few samples each, and counted as columns they would outweigh the hand's long holds.
Segments of nearly the same share (within :data:`SAME_SHARE`: the hand, and the one cup it moves in every
step, share every block of their row) are told apart by the share of the time they touch nothing at all:
between manipulations the hand hangs free, while every thing rests on something; then by how many other
segments their blocks are with (the manipulator interacts with many things), the number of blocks and
the lower segment id, so the answer is always one.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from secrun.sec.chain import Sec


@dataclass(frozen=True)
class Manipulator:
    """The estimate and what it rests on.

    Attributes:
        segment: the manipulator's segment id.
        probability: per segment, p_k of Algorithm 1: the share of columns its blocks span.
        blocks: per segment, how many ``[N, T, ..., T, N]`` blocks its rows hold.
        partners: per segment, with how many other segments it has blocks.
        free: per segment, the share of the time it touches nothing and is not absent.
    """

    segment: str
    probability: dict[str, float]
    blocks: dict[str, int]
    partners: dict[str, int]
    free: dict[str, float]


def touch_blocks(row: str) -> Iterator[tuple[int, int]]:
    """The ``[N, T, ..., T, N]`` blocks of a row as Algorithm 1 finds them: ``(c, f)``, column c the N
    before a T and f the first N after it (0-based); a T that never returns to N ends no block."""
    m = len(row)
    for c in range(m - 2):
        if row[c] == "N" and row[c + 1] == "T":
            f = row.find("N", c + 2)
            if f > c:
                yield c, f


#: Shares closer than this are taken as equal, and the tie broken (a cup moved in every step of a task
#: covers as much of it as the hand, give or take the release of the last step).
SAME_SHARE = 0.05


def estimate_manipulator(sec: Sec, durations: Sequence[float] | np.ndarray | None = None) -> Manipulator:
    """Algorithm 1 over every segment of ``sec`` (rows labelled by segment pairs).

    Args:
        sec: the chain.
        durations: how long each column lasted [s]; None: each counts one (the seed's column count).

    Raises:
        ValueError: a chain without rows, or durations not one per column.
    """
    if not sec.pairs:
        raise ValueError("a chain without rows has no manipulator")
    m = sec.n_columns
    width = np.ones(m) if durations is None else np.asarray(durations, dtype=float)
    if width.shape != (m,):
        raise ValueError(f"{width.size} durations for a chain of {m} columns")
    marked: dict[str, np.ndarray] = {}
    count: dict[str, int] = {}
    partners: dict[str, set[str]] = {}
    for pair, row in zip(sec.pairs, sec.rows, strict=True):
        for segment in (pair.first, pair.second):
            marked.setdefault(segment, np.zeros(m, dtype=bool))
            count.setdefault(segment, 0)
            partners.setdefault(segment, set())
        for c, f in touch_blocks(row):
            for segment, other in ((pair.first, pair.second), (pair.second, pair.first)):
                marked[segment][c : f + 1] = True
                count[segment] += 1
                partners[segment].add(other)
    total = float(width.sum()) or 1.0
    probability = {s: float(width[marks].sum()) / total for s, marks in marked.items()}
    free = {s: float(width[_free(sec, s)].sum()) / total for s in marked}
    top = max(probability.values())
    tied = [s for s in probability if probability[s] >= top - SAME_SHARE]
    best = max(tied, key=lambda s: (free[s], len(partners[s]), count[s], -_number(s)))
    return Manipulator(best, probability, count, {s: len(p) for s, p in partners.items()}, free)


def _free(sec: Sec, segment: str) -> np.ndarray:
    """Per column, whether ``segment`` touches nothing and is seen (N with something, T with nothing)."""
    rows = [
        np.frombuffer(r.encode(), dtype=np.uint8)
        for p, r in zip(sec.pairs, sec.rows, strict=True)
        if segment in (p.first, p.second)
    ]
    cells = np.stack(rows)
    return ~(cells == ord("T")).any(axis=0) & (cells == ord("N")).any(axis=0)


def _number(segment: str) -> int:
    return int(segment) if segment.isdigit() else 0


__all__ = ("SAME_SHARE", "Manipulator", "estimate_manipulator", "touch_blocks")
