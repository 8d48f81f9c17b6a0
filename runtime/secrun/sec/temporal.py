"""Temporal similarity (Aksoy et al. 2011): how alike two chains' columns are, in their order.

The rows of the second chain are put in the order the row correspondence gives; rows left without a partner
become dummy rows that never match, so both chains have M rows. Column a of the first chain's derivative and
column b of the second's agree on θ(a, b) = (number of rows with the same transition) / M.

The columns are then aligned in order (an order-preserving reading of the paper):
of all monotone one-to-one pairings of columns, the one with the largest total θ is taken, and the total
is divided by the smaller number of columns. So events in another order cost, and a chain that repeats
the other's events (chop's two strikes against cut's one) still agrees on all of the shorter one's columns
(the reference's sub-chain caveat, §1.5; the spatial part is what charges for the extra events).
"""

from __future__ import annotations

import numpy as np


def agreement(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """Rows with equal transitions, for every column of one chain against every column of the other.

    Args:
        first: (pairs x rows x c1) transition codes; padding that must not match is negative.
        second: (pairs x rows x c2) the other chain's rows in corresponding order, padded with another
            negative code (so padding never matches padding).

    Returns:
        (pairs x c1 x c2) counts of equal rows.
    """
    return (first[:, :, :, None] == second[:, :, None, :]).sum(1, dtype=np.int16)


def alignment(theta: np.ndarray) -> np.ndarray:
    """The best order-preserving pairing of columns, as its dynamic-programming table.

    ``table[k, i, j]`` is the largest total of ``theta[k]`` over monotone one-to-one pairings of the first
    i columns with the first j columns; ``table[k, -1, -1]`` is the best for the whole pair.

    Args:
        theta: (pairs x c1 x c2) column agreements, ≥ 0.
    """
    count, c1, c2 = theta.shape
    table = np.zeros((count, c1 + 1, c2 + 1), dtype=theta.dtype)
    for i in range(c1):
        # Either column i is left out (the row above), or it pairs with column j after the best of the rest;
        # then leaving out columns of the second chain is a running maximum along the row.
        reach = np.maximum(table[:, i, 1:], table[:, i, :-1] + theta[:, i, :])
        np.maximum.accumulate(reach, axis=1, out=table[:, i + 1, 1:])
    return table


def aligned_columns(table: np.ndarray, theta: np.ndarray) -> tuple[tuple[int, int], ...]:
    """The column pairs of one best alignment, read back from its table (pairs with θ = 0 left out).

    Args:
        table: (c1 + 1) x (c2 + 1), from :func:`alignment`.
        theta: c1 x c2.
    """
    i, j = theta.shape
    pairs = []
    while i > 0 and j > 0:
        if table[i, j] == table[i - 1, j]:
            i -= 1
        elif table[i, j] == table[i, j - 1]:
            j -= 1
        else:
            pairs.append((i - 1, j - 1))
            i, j = i - 1, j - 1
    return tuple(reversed(pairs))


__all__ = ("agreement", "aligned_columns", "alignment")
