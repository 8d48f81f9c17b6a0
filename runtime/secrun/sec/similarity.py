"""How alike two chains are, in percent, after Aksoy et al. 2011 (docs/sec.md §3).

Both chains are first reduced to what is compared: role-free, their cores (:meth:`Sec.core`: what they
assert happens, dont_care rows and rows that never change dropped, consecutive equal columns merged, as the
paper does); role-aware, what they assert (:meth:`Sec.asserted`: the rows that never change kept, since a
row that carries roles and stays as it is, "the content stays in the container", is part of the action; a
row that never changes is its one value, equal only to a row of the same value). Then:

1. **spatial** ζ_s (:mod:`secrun.sec.spatial`): rows correspond one to one (how: :class:`RowMatch`); ζ_s is
   the total row similarity Ψ of corresponding rows divided by M, the rows of the two chains with each
   corresponding two counted once (max(m, n) when every row of the smaller chain has a partner);
2. **temporal** ζ_t (:mod:`secrun.sec.temporal`): under that correspondence, the columns of the two
   derivatives are aligned in order; ties in step 1 are all tried and the best ζ_t kept (as the paper
   resolves them);
3. the **similarity** is the mean of the two, in percent. The paper reports ζ_t alone,
   but ζ_t forgives surplus columns entirely (a chain against a longer one repeating its events scores
   100); ζ_s, normalised by the longer row, is what charges for them. Both parts are in the result.

Which rows correspond is the variant (:class:`RowMatch`): ``FREE``, the paper's, ignores the labels and
takes the best correspondence — so put_on and take_down (rows 4 and 5 swapped) are 100 % alike; ``LABELS``
pairs rows with equal labels (role pairs for action files: the role-aware variant), so they are not, and a
row one chain asserts and the other does not care about (or lacks) has no partner — so cut (the cucumber
stays on the board) and stir (the milk stays in the bucket), one event row alike, are 25 % alike.

The measure is symmetric by construction: the correspondences are one to one and the column alignment is
order-preserving and one to one, so swapping the chains swaps every correspondence and alignment and
leaves every count the same. A chain against itself, or against any permutation of its rows, scores 100.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import NamedTuple

import numpy as np

from secrun.sec.chain import Sec
from secrun.sec.pair import Pair
from secrun.sec.spatial import best_assignments, row_similarity
from secrun.sec.temporal import agreement, aligned_columns, alignment

#: τ_E of seed 000: chains at least this similar [%] are type-similar (the same action, done differently).
TYPE_SIMILAR = 65.0
#: Candidate correspondences compared in one batch of the temporal step (bounds its memory).
_CHUNK = 20_000


class RowMatch(str, Enum):
    """How the rows of two chains are made to correspond."""

    FREE = "free"
    """The paper's: labels ignored, the one-to-one correspondence of most row similarity (ties resolved by
    the temporal similarity). For chains whose labels mean nothing across scenes (segment ids)."""
    LABELS = "labels"
    """Rows with equal labels correspond, the rows that never change included; a row whose label the other
    chain lacks or does not care about has no partner. With role pairs as labels (action files) this is the
    role-aware variant: put_on and take_down differ, and so do cut and stir."""


@dataclass(frozen=True)
class Similarity:
    """How alike two chains are.

    Attributes:
        percent: the similarity, the mean of ``spatial`` and ``temporal`` [%].
        spatial: ζ_s, how alike the corresponding rows' events are [%].
        temporal: ζ_t, how alike the columns are, in order, under that correspondence [%].
        rows: each compared row of the first chain (its core, or role-aware what it asserts) with the row of
            the second's it corresponds to (None: no partner).
        columns: the aligned columns, ``(i, j)``: the transition into column i + 1 of the first chain's
            compared form is paired with the one into column j + 1 of the second's (pairs that agree on no
            row left out).
    """

    percent: float
    spatial: float
    temporal: float
    rows: tuple[tuple[Pair, Pair | None], ...]
    columns: tuple[tuple[int, int], ...]

    def __str__(self) -> str:
        return f"{self.percent:.1f} % (spatial {self.spatial:.1f} %, temporal {self.temporal:.1f} %)"


class _Events(NamedTuple):
    """What is compared of a chain (its core, or role-aware :meth:`Sec.asserted`) as integer codes."""

    pairs: tuple[Pair, ...]
    changes: tuple[tuple[int, ...], ...]
    """Per row, its changes alone, each transition coded 3 * before + after (N=0, T=1, A=2); a row that
    never changes, its one no-change code."""
    transitions: np.ndarray
    """Rows x (columns - 1) transition codes."""


def _events(sec: Sec, match: RowMatch) -> _Events:
    compared = sec.core() if match is RowMatch.FREE else sec.asserted()
    codes = compared.codes
    transitions = 3 * codes[:, :-1] + codes[:, 1:]
    moved = codes[:, 1:] != codes[:, :-1]
    # A row that never changes is its one value, coded as the no-change 3 * v + v: equal only to itself.
    changes = tuple(
        tuple(int(t) for t in row[m]) if m.any() else (4 * int(values[0]),)
        for row, m, values in zip(transitions, moved, codes, strict=True)
    )
    return _Events(compared.pairs, changes, transitions)


class _Scores(NamedTuple):
    """ζ_s and ζ_t [0, 1] per compared pair of chains, and the correspondence each was reached with."""

    spatial: np.ndarray
    temporal: np.ndarray
    swapped: np.ndarray
    """Per pair, True when its chains were compared the other way round (the one with fewer rows first)."""
    rows: np.ndarray
    """(pairs x rows) the row of the second chain each row of the first corresponds to (-1: none)."""


def _padded(events: Sequence[_Events], fill: int) -> np.ndarray:
    """Every chain's transitions in one (chains x rows x columns) array, padded with ``fill``."""
    rows = max((len(e.pairs) for e in events), default=0)
    columns = max((e.transitions.shape[1] for e in events), default=0)
    out = np.full((len(events), rows, columns), fill, dtype=np.int8)
    for k, e in enumerate(events):
        out[k, : e.transitions.shape[0], : e.transitions.shape[1]] = e.transitions
    return out


def _agreements(mine: np.ndarray, theirs: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """θ counts (candidates x c1 x c2) of chains ``mine`` against ``theirs`` (both padded, candidates x
    rows x columns) with the rows of ``theirs`` put in the order ``rows`` gives (-1: a dummy row)."""
    ordered = np.take_along_axis(theirs, np.maximum(rows, 0)[:, :, None], axis=1)
    ordered[rows < 0] = -2
    return agreement(mine, ordered).astype(np.int32)


def _compare(events: Sequence[_Events], first: np.ndarray, second: np.ndarray, match: RowMatch) -> _Scores:
    """ζ_s and ζ_t of chains ``events[first[p]]`` and ``events[second[p]]`` for every pair p."""
    count = len(first)
    sizes = np.array([len(e.pairs) for e in events], dtype=np.int64)
    spatial, temporal = np.zeros(count), np.zeros(count)
    # Chains with no events at all are alike only when neither has any.
    empty = (sizes[first] == 0) | (sizes[second] == 0)
    spatial[empty] = temporal[empty] = sizes[first[empty]] == sizes[second[empty]]
    swapped = sizes[first] > sizes[second]
    small, large = np.where(swapped, second, first), np.where(swapped, first, second)
    width = int(sizes.max(initial=0))
    winners = np.full((count, width), -1, dtype=np.int64)
    todo = np.flatnonzero(~empty)
    if len(todo) == 0:
        return _Scores(spatial, temporal, swapped, winners)

    # Ψ of every two distinct rows, once; ids[k, i] is row i of chain k among them.
    known: dict[tuple[int, ...], int] = {}
    ids = np.full((len(events), width), -1, dtype=np.int64)
    for k, e in enumerate(events):
        ids[k, : len(e.changes)] = [known.setdefault(r, len(known)) for r in e.changes]
    rows = _Rows(events, row_similarity(list(known)), ids, sizes)

    # ζ_s and the candidate correspondences; then every candidate's ζ_t, and each pair keeps its best.
    small, large = small[todo], large[todo]
    if match is RowMatch.LABELS:
        maps, total, partners = _by_labels(rows, small, large)
        pair_of, rows_of = np.arange(len(todo)), maps
    else:
        pair_of, rows_of, total, partners = _best_rows(rows, small, large)
    spatial[todo] = total / partners
    mine, theirs = _padded(events, -1), _padded(events, -2)
    columns = np.array([e.transitions.shape[1] for e in events])
    span = np.minimum(columns[small], columns[large])
    best = np.full(len(todo), -1.0)
    chosen = np.full((len(todo), width), -1, dtype=np.int64)
    for start in range(0, len(pair_of), _CHUNK):
        pair, maps = pair_of[start : start + _CHUNK], rows_of[start : start + _CHUNK]
        aligned = alignment(_agreements(mine[small[pair]], theirs[large[pair]], maps))[:, -1, -1]
        # Two chains without a transition compare their one column (which gives ζ_s again; only static
        # rows are left, Ψ their equality); a chain without one against a chain with one: nothing agrees.
        still = np.where(columns[small[pair]] == columns[large[pair]], spatial[todo][pair], 0.0)
        score = np.where(span[pair] > 0, aligned / (partners[pair] * np.maximum(span[pair], 1)), still)
        # The first candidate of best score wins (a pair's candidates come in lexical order of their maps).
        order = np.lexsort((np.arange(len(pair)), -score, pair))
        lead = order[np.r_[True, pair[order][1:] != pair[order][:-1]]]
        better = lead[score[lead] > best[pair[lead]]]
        best[pair[better]] = score[better]
        chosen[pair[better]] = maps[better]
    temporal[todo] = best
    winners[todo] = chosen
    return _Scores(spatial, temporal, swapped, winners)


class _Rows(NamedTuple):
    """What the correspondence step needs of the chains being compared."""

    events: Sequence[_Events]
    psi: np.ndarray
    """Ψ of every two distinct rows."""
    ids: np.ndarray
    """(chains x rows) each row's index into ``psi``, -1 past the chain's rows."""
    sizes: np.ndarray
    """Rows per chain."""


def _by_labels(
    rows: _Rows, small: np.ndarray, large: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per pair its one candidate: rows of equal labels correspond (``RowMatch.LABELS``).

    Returns:
        per pair, (pairs x rows) its row map, the Ψ total of corresponding rows, and M: the rows of both
        chains with each corresponding two counted once.
    """
    maps = np.full((len(small), rows.ids.shape[1]), -1, dtype=np.int64)
    for n, (mine, theirs) in enumerate(zip(small, large, strict=True)):
        where = {pair: j for j, pair in enumerate(rows.events[theirs].pairs)}
        maps[n, : rows.sizes[mine]] = [where.get(pair, -1) for pair in rows.events[mine].pairs]
    held = maps >= 0
    partner_ids = np.take_along_axis(rows.ids[large], maps.clip(0), axis=1)
    total = np.where(held, rows.psi[rows.ids[small].clip(0), partner_ids.clip(0)], 0.0).sum(1)
    return maps, total, rows.sizes[small] + rows.sizes[large] - held.sum(1)


def _best_rows(
    rows: _Rows, small: np.ndarray, large: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Every one-to-one correspondence of largest Ψ total, per pair (``RowMatch.FREE``).

    Returns:
        per candidate, which pair it is of (ascending; a pair's candidates in lexical order of their maps)
        and (candidates x rows) its row map; per pair, the Ψ total and M, the bigger chain's rows.
    """
    count, width = len(small), rows.ids.shape[1]
    total = np.zeros(count)
    pair_of, maps_of = [], []
    shapes = np.stack([rows.sizes[small], rows.sizes[large]], axis=1)
    for m, n in np.unique(shapes, axis=0):
        group = np.flatnonzero((shapes[:, 0] == m) & (shapes[:, 1] == n))
        block = rows.psi[rows.ids[small[group], :m][:, :, None], rows.ids[large[group], :n][:, None, :]]
        total[group], which, maps = best_assignments(block)
        pair_of.append(group[which])
        maps_of.append(np.pad(maps.astype(np.int64), [(0, 0), (0, width - m)], constant_values=-1))
    pair = np.concatenate(pair_of)
    order = np.argsort(pair, kind="stable")
    return pair[order], np.concatenate(maps_of)[order], total, rows.sizes[large].astype(float)


def similarity(first: Sec, second: Sec, *, rows: RowMatch = RowMatch.FREE) -> Similarity:
    """How alike two chains are (module docstring; docs/sec.md).

    Args:
        first, second: the chains; their names and dont_care rows play no part, nor (role-free) their rows
            that never change.
        rows: which rows correspond: ``FREE`` (the paper's, role-free) or ``LABELS`` (role-aware).
    """
    match = RowMatch(rows)
    events = [_events(first, match), _events(second, match)]
    scores = _compare(events, np.array([0]), np.array([1]), match)
    swapped = bool(scores.swapped[0])
    mine, theirs = events[::-1] if swapped else events
    row_map = scores.rows  # (1 x rows of the bigger chain), -1 past the smaller one's rows
    links = {p: theirs.pairs[j] if j >= 0 else None for p, j in zip(mine.pairs, row_map[0], strict=False)}
    columns: tuple[tuple[int, int], ...] = ()
    if mine.pairs:
        pair = [mine, theirs]
        agree = _agreements(_padded(pair, -1)[:1], _padded(pair, -2)[1:], row_map)
        columns = aligned_columns(alignment(agree)[0], agree[0])
    if swapped:
        back = {q: p for p, q in links.items() if q is not None}
        links = {q: back.get(q) for q in theirs.pairs}
        columns = tuple((j, i) for i, j in columns)
    spatial, temporal = float(scores.spatial[0]), float(scores.temporal[0])
    return Similarity(
        percent=50.0 * (spatial + temporal),
        spatial=100.0 * spatial,
        temporal=100.0 * temporal,
        rows=tuple(links.items()),
        columns=columns,
    )


def similarity_matrix(
    chains: Sequence[Sec], others: Sequence[Sec] | None = None, *, rows: RowMatch = RowMatch.FREE
) -> np.ndarray:
    """The similarity [%] of every chain with every other: ``matrix[i, j]`` is
    ``similarity(chains[i], others[j]).percent`` (``others`` defaults to ``chains``; the matrix is then
    symmetric and each pair is computed once)."""
    match = RowMatch(rows)
    events = [_events(s, match) for s in chains]
    if others is None:
        first, second = np.triu_indices(len(chains))
        scores = _compare(events, first, second, match)
        matrix = np.zeros((len(chains), len(chains)))
        matrix[first, second] = matrix[second, first] = 50.0 * (scores.spatial + scores.temporal)
        return matrix
    events += [_events(s, match) for s in others]
    first, second = np.divmod(np.arange(len(chains) * len(others)), len(others))
    scores = _compare(events, first, second + len(chains), match)
    return (50.0 * (scores.spatial + scores.temporal)).reshape(len(chains), len(others))


__all__ = ("TYPE_SIMILAR", "RowMatch", "Similarity", "similarity", "similarity_matrix")
