"""Cutting a long chain into the manipulations it holds (seed 001 §III-E 2).

Every manipulation starts when the manipulator touches a thing (N → T on one of its rows) and ends when it
lets go (T → N). The seed's tracker makes spurious relations (and :mod:`secrun.sec.long_chain` its label
noise), so the chain is first low-pass filtered (:func:`low_pass`): on every row, a value that holds for
less than :data:`LOW_PASS` seconds (an absence: :data:`LOW_PASS_ABSENT`) is taken back to the value
before it (the first run: after it), and columns that became equal are merged. The manipulator's rows
then give the candidate fragments, each from the N before a T to the N that ends it, with a confidence:
the share of its time the unfiltered row was really T. Fragments below :data:`MIN_CONFIDENCE` are
dropped; a fragment that shares time with another (inside it, or overlapping: the manipulator touching
the bucket as it sets a cup on it is part of putting the cup on), or begins less than :data:`MERGE_GAP`
after the other ends (the arm brushing a cover on its way to the box it pushes: a hand that lets go
cannot go home and come back that soon), is merged into it. The seed's "minimum common temporal zone"
is so a negative one: a gap.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.long_chain import LongChain
from secrun.sec.manipulator import touch_blocks

#: A value must hold this long to count [s]: longer than a label switch of a few samples (≤ 0.15 s at
#: 20 snapshots per second), shorter than the shortest real touch (a chop's, about 0.2 s).
LOW_PASS = 0.18
#: An absence must hold this long to count [s]: a thing that vanishes for less is a tracking glitch (a
#: segment id switched and back, once or twice in a row); a real hiding lasts seconds.
LOW_PASS_ABSENT = 0.5
#: Fragments whose row was T for less than this share of their time are spurious.
MIN_CONFIDENCE = 0.5
#: Fragments closer than this [s] are one manipulation: a hand that lets go, goes home and comes back
#: needs more (5 s and more in the shipped tasks' traces); a chop lifts its cleaver for 1.7 s between two
#: strokes, and the arm brushed a cover 0.8 s before the push it was on its way to.
MERGE_GAP = 2.0


@dataclass(frozen=True)
class Fragment:
    """One manipulation's stretch of the (filtered) long chain.

    Attributes:
        first: the column where it starts: the manipulator does not touch yet (N before the T).
        last: the column where the manipulator has let go (the N after the T).
        begin: when the manipulator's touch began [s] (column ``first`` + 1).
        end: when it let go [s] (column ``last``).
        confidence: the share of [begin, end) its row was T before filtering.
        touched: the segments the manipulator touched in it (merged fragments: all of theirs).
    """

    first: int
    last: int
    begin: float
    end: float
    confidence: float
    touched: tuple[str, ...]

    @property
    def duration(self) -> float:
        return self.end - self.begin


def _runs(row: Sequence[str]) -> list[tuple[str, int, int]]:
    """``(value, first column, last column + 1)`` per run of equal values."""
    runs: list[tuple[str, int, int]] = []
    for j, v in enumerate(row):
        if runs and runs[-1][0] == v:
            runs[-1] = (v, runs[-1][1], j + 1)
        else:
            runs.append((v, j, j + 1))
    return runs


def low_pass(
    chain: LongChain, min_duration: float = LOW_PASS, min_absent: float = LOW_PASS_ABSENT
) -> LongChain:
    """The chain with every value shorter than ``min_duration`` [s] (an A shorter than ``min_absent``)
    taken back to its neighbour's, and the columns that became equal merged (times kept for the columns
    that remain)."""
    durations = chain.durations()
    rows = []
    for row in chain.sec.rows:
        cells = list(row)
        runs = _runs(cells)
        held = [
            float(durations[a:b].sum()) >= (min_absent if value == "A" else min_duration)
            for value, a, b in runs
        ]
        # Short runs at the start take the first value that holds (a noisy start is no value of its own).
        first = next((runs[k][0] for k, ok in enumerate(held) if ok), None)
        for k, (_, a, b) in enumerate(runs):
            if held[k] or first is None:
                continue
            fill = cells[a - 1] if a > 0 else first
            cells[a:b] = [fill] * (b - a)
        rows.append("".join(cells))
    sec = Sec(chain.sec.pairs, tuple(rows), chain.sec.dont_care, chain.sec.name)
    keep = sec.kept_columns()
    return replace(chain, sec=sec.compressed(), times=tuple(chain.times[j] for j in keep))


def _touch_share(raw: LongChain, row: str, begin: float, end: float) -> float:
    """The share of [begin, end) that ``row`` of ``raw`` is T."""
    if end <= begin:
        return 0.0
    edges = np.array([*raw.times, raw.end])
    starts, stops = np.maximum(edges[:-1], begin), np.minimum(edges[1:], end)
    held = np.clip(stops - starts, 0.0, None)
    return float(held[np.frombuffer(row.encode(), dtype=np.uint8) == ord("T")].sum() / (end - begin))


def candidate_fragments(chain: LongChain, manipulator: str, raw: LongChain | None = None) -> list[Fragment]:
    """Every ``[N, T, ..., T, N]`` block of the manipulator's rows of ``chain`` (filtered), in time order,
    with its confidence read from ``raw`` (default: ``chain`` itself)."""
    raw = raw or chain
    raw_rows = dict(zip(raw.sec.pairs, raw.sec.rows, strict=True))
    found = []
    for pair, row in zip(chain.sec.pairs, chain.sec.rows, strict=True):
        if manipulator not in (pair.first, pair.second):
            continue
        other = pair.second if pair.first == manipulator else pair.first
        for c, f in touch_blocks(row):
            begin, end = chain.times[c + 1], chain.times[f]
            share = _touch_share(raw, raw_rows[pair], begin, end) if pair in raw_rows else 1.0
            found.append(Fragment(c, f, begin, end, share, (other,)))
    return sorted(found, key=lambda fr: (fr.begin, -fr.end))


def merge_fragments(fragments: Sequence[Fragment], gap: float = MERGE_GAP) -> list[Fragment]:
    """Fragments in time order with those that share time with another, or begin less than ``gap`` [s]
    after it ends, merged into it."""
    merged: list[Fragment] = []
    for fragment in sorted(fragments, key=lambda fr: (fr.begin, -fr.end)):
        if merged:
            last = merged[-1]
            common = min(last.end, fragment.end) - max(last.begin, fragment.begin)
            if common > -gap:
                weight = last.duration + fragment.duration
                merged[-1] = Fragment(
                    min(last.first, fragment.first),
                    max(last.last, fragment.last),
                    min(last.begin, fragment.begin),
                    max(last.end, fragment.end),
                    (last.confidence * last.duration + fragment.confidence * fragment.duration)
                    / max(weight, 1e-9),
                    tuple(dict.fromkeys((*last.touched, *fragment.touched))),
                )
                continue
        merged.append(fragment)
    return merged


def decompose(
    chain: LongChain,
    manipulator: str,
    raw: LongChain | None = None,
    *,
    min_confidence: float = MIN_CONFIDENCE,
    gap: float = MERGE_GAP,
) -> list[Fragment]:
    """The fragments of a filtered long chain (:func:`low_pass`), in time order."""
    found = [f for f in candidate_fragments(chain, manipulator, raw) if f.confidence >= min_confidence]
    return merge_fragments(found, gap)


__all__ = (
    "LOW_PASS",
    "LOW_PASS_ABSENT",
    "MERGE_GAP",
    "MIN_CONFIDENCE",
    "Fragment",
    "candidate_fragments",
    "decompose",
    "low_pass",
    "merge_fragments",
)
