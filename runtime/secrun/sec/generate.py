"""Random chains that keep the rules of an action file's SEC, for benchmarks and property tests.

A chain from :func:`random_sec` has the six role rows of an action file and obeys lint's rules for the
matrix (actions/README.md §5): every column differs from the one before on a variable row, constant rows
never change, every variable row changes at least once; dont_care rows carry nominal values that now and
then change. It is not a whole action (no primitives, and its first column need not be a scene that can
start), only a chain to compare.
"""

from __future__ import annotations

import numpy as np

from secrun.exceptions import ChainError
from secrun.sec.chain import VALUES, Sec
from secrun.sec.pair import Pair
from secrun.spec import PAIR_NAMES

#: How likely a row is variable, constant or dont_care (about the mix of the shipped library).
ROW_TYPES = {"variable": 0.4, "constant": 0.3, "dont_care": 0.3}


def random_sec(rng: np.random.Generator, columns: int, *, name: str = "") -> Sec:
    """A random valid chain of ``columns`` columns (≥ 2) over the six role rows.

    Each column changes one variable row (sometimes two) to another value; a variable row that happens never
    to change is made constant.

    Raises:
        ChainError: fewer than 2 columns.
    """
    if columns < 2:
        raise ChainError(f"a chain that changes needs at least 2 columns, not {columns}")
    kinds = rng.choice(list(ROW_TYPES), size=len(PAIR_NAMES), p=list(ROW_TYPES.values()))
    if "variable" not in kinds:
        kinds[rng.integers(len(kinds))] = "variable"
    variable = np.flatnonzero(kinds == "variable")
    cells = np.empty((len(PAIR_NAMES), columns), dtype=np.int8)
    cells[:, 0] = rng.integers(len(VALUES), size=len(PAIR_NAMES))
    for j in range(1, columns):
        cells[:, j] = cells[:, j - 1]
        changing = rng.choice(variable, size=min(len(variable), 1 + int(rng.random() < 0.3)), replace=False)
        drifting = np.flatnonzero((kinds == "dont_care") & (rng.random(len(kinds)) < 0.1))
        for row in (*changing, *drifting):
            cells[row, j] = (cells[row, j] + rng.integers(1, len(VALUES))) % len(VALUES)
    pairs = tuple(Pair.parse(p) for p in PAIR_NAMES)
    rows = tuple("".join(VALUES[v] for v in row) for row in cells)
    dont_care = frozenset(p for p, kind in zip(pairs, kinds, strict=True) if kind == "dont_care")
    return Sec(pairs, rows, dont_care, name)


def random_library(count: int, *, seed: int = 0, columns: tuple[int, int] = (3, 12)) -> list[Sec]:
    """``count`` random chains named ``random_000`` ..., each of a random number of columns in
    ``columns`` (inclusive), from ``seed``."""
    rng = np.random.default_rng(seed)
    low, high = columns
    return [random_sec(rng, int(rng.integers(low, high + 1)), name=f"random_{i:03d}") for i in range(count)]


__all__ = ("ROW_TYPES", "random_library", "random_sec")
