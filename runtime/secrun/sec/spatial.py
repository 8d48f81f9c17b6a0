"""Spatial similarity (Aksoy et al. 2011): how alike two chains' rows are, whatever their order.

Each row is compared by its changes alone (the compressed row, ``("NT", "TN")``). Of two rows, the shorter
slides along the longer; at each offset that keeps it inside, equal entries are counted; the best count
divided by the *longer* length is the rows' similarity Ψ in [0, 1], so missing events cost.

Rows then correspond one to one (each row used once; the rows of the bigger chain left over get none):
among all such correspondences, those with the largest total Ψ are kept — every one of them, since ties
are resolved by the temporal similarity (the paper keeps ties "as alternative hypotheses"). A
one-to-one assignment makes the measure symmetric, which the paper's arg-max per row is not.

Everything here works on integer codes (:func:`secrun.sec.similarity` makes them) and on many pairs of
chains at once, so a library's whole matrix is a few array operations.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache
from itertools import permutations

import numpy as np

from secrun.exceptions import ChainError
from secrun.sec.chain import VALUES

#: Ties between assignments closer than this (Ψ sums are sums of small fractions).
TIE = 1e-9
#: The most one-to-one correspondences tried for one pair of chains: 8 changing rows against 8.
MOST_CORRESPONDENCES = math.perm(8, 8)
#: Elements of one batched assignment step: pairs x assignments x rows, bounded to keep memory small.
_CHUNK = 4_000_000


def row_similarity(rows: list[tuple[int, ...]]) -> np.ndarray:
    """Ψ of every two compressed rows: ``psi[x, y]`` in [0, 1], symmetric.

    Args:
        rows: each row's changes as integer codes, at least one change per row.
    """
    lengths = np.array([len(r) for r in rows])
    longest = int(lengths.max(initial=1))
    slider = np.full((len(rows), longest), -1, dtype=np.int8)  # padding that never matches
    track = np.full((len(rows), longest), -2, dtype=np.int8)
    for i, r in enumerate(rows):
        slider[i, : len(r)] = r
        track[i, : len(r)] = r
    # fit[x, y]: the most equal entries of row x slid along row y, over the offsets that keep x inside y.
    fit = np.zeros((len(rows), len(rows)), dtype=np.int16)
    for offset in range(longest):
        count = (slider[:, None, : longest - offset] == track[None, :, offset:]).sum(-1, dtype=np.int16)
        inside = lengths[:, None] + offset <= lengths[None, :]
        np.maximum(fit, np.where(inside, count, 0), out=fit)
    shorter_slides = np.where(lengths[:, None] <= lengths[None, :], fit, fit.T)
    return shorter_slides / np.maximum(lengths[:, None], lengths[None, :])


def row_match(first: Sequence[str], second: Sequence[str]) -> float:
    """Ψ of two compressed rows written as transitions: ``row_match(("NT", "TN"), ("NT", "TN", "NT",
    "TN")) == 0.5`` (what :meth:`Derivative.changes <secrun.sec.Derivative.changes>` gives).

    Raises:
        ChainError: an empty row, or a transition that is not two of N, T, A that differ.
    """
    codes = []
    for row in (first, second):
        bad = [t for t in row if len(t) != 2 or t[0] == t[1] or not set(t) <= set(VALUES)]
        if bad or not row:
            raise ChainError(
                f"{tuple(row)!r} is not a compressed row: give its changes, two different letters of "
                f"{', '.join(VALUES)} each ('NT', 'TN', ...)"
            )
        codes.append(tuple(3 * VALUES.index(t[0]) + VALUES.index(t[1]) for t in row))
    return float(row_similarity(codes)[0, 1])


@cache
def injections(m: int, n: int) -> np.ndarray:
    """Every one-to-one map of m rows into n ≥ m rows, as an (assignments x m) array, in lexical order.

    Raises:
        ChainError: more than :data:`MOST_CORRESPONDENCES` of them.
    """
    count = math.perm(n, m)
    if count > MOST_CORRESPONDENCES:
        raise ChainError(
            f"role-free matching of a chain of {m} changing rows with one of {n} would try {count:,} "
            f"row correspondences (at most {MOST_CORRESPONDENCES:,}: 8 rows against 8); label the rows by "
            "roles (Sec.relabelled) and compare with RowMatch.LABELS, or compare fewer rows (Sec.select)"
        )
    return np.array(list(permutations(range(n), m)), dtype=np.int8).reshape(-1, m)


def best_assignments(psi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The one-to-one correspondences of largest total Ψ, ties and all, for a batch of chain pairs.

    Args:
        psi: (pairs x m x n) row similarities, m ≤ n: row i of the first chain against row j of the second.

    Returns:
        ``total``: per pair, the largest sum of Ψ over the m corresponding rows; ``pair``: for each kept
        correspondence, which pair it belongs to (ascending); ``rows``: (kept x m) the row of the second
        chain each row of the first corresponds to.
    """
    count, m, n = psi.shape
    maps = injections(m, n)
    chunk = max(1, _CHUNK // max(1, len(maps) * m))
    totals, pairs, rows = [], [], []
    for start in range(0, count, chunk):
        part = psi[start : start + chunk]
        sums = part[:, np.arange(m), maps].sum(-1)  # (pairs x assignments)
        best = sums.max(1)
        pair, which = np.nonzero(sums >= best[:, None] - TIE)
        totals.append(best)
        pairs.append(pair + start)
        rows.append(maps[which])
    return np.concatenate(totals), np.concatenate(pairs), np.concatenate(rows)


__all__ = ("MOST_CORRESPONDENCES", "TIE", "best_assignments", "injections", "row_match", "row_similarity")
