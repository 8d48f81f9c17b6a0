"""Chain pairs compared per second: a library's whole similarity matrix at once, beside one call per pair.

Usage: ``python bench/similarity.py [--chains 200] [--rounds 5] [--seed 0] [--sample 1000]``

The library is ``--chains`` random valid chains (``secrun.sec.generate.random_library``: the six role rows
of an action file, 3–12 columns, variable / constant / dont_care rows in about the shipped library's mix).
Each round draws a new library (``--seed`` + round), so nothing learnt about one library helps the next,
and runs every row once, interleaved, so a noisy neighbour hits all rows alike; the table gives medians.
The process is pinned to one core.

Rows: ``similarity(a, b)`` called once per pair (the baseline) on ``--sample`` random ordered pairs, its
matrix time extrapolated to all of them; ``similarity_matrix`` of the whole library, role-free (the
paper's row matching) and role-aware (rows matched by their role labels). A pair is an entry of the
chains x chains matrix (40,000 for 200 chains); the matrix call computes each unordered pair once.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
from collections.abc import Callable

import numpy as np
from rich.console import Console
from rich.table import Table

from secrun.sec import RowMatch, Sec, similarity, similarity_matrix
from secrun.sec.generate import random_library

#: The issue's goal for the 200 x 200 matrix on one core [s].
GOAL = 1.0


def _one_core() -> str:
    if not hasattr(os, "sched_setaffinity"):
        return "not pinned (no sched_setaffinity here)"
    core = min(os.sched_getaffinity(0))
    os.sched_setaffinity(0, {core})
    return f"pinned to core {core}"


def _per_pair(library: list[Sec], sample: np.ndarray) -> float:
    """Seconds for the whole matrix by one similarity() call per pair, from a sample of the pairs."""
    began = time.perf_counter()
    for i, j in sample:
        similarity(library[i], library[j])
    return (time.perf_counter() - began) / len(sample) * len(library) ** 2


def _matrix(rows: RowMatch) -> Callable[[list[Sec], np.ndarray], float]:
    def run(library: list[Sec], _sample: np.ndarray) -> float:
        began = time.perf_counter()
        similarity_matrix(library, rows=rows)
        return time.perf_counter() - began

    return run


ROWS: dict[str, Callable[[list[Sec], np.ndarray], float]] = {
    "similarity(a, b), one call per pair (baseline)": _per_pair,
    "similarity_matrix, role-free (paper)": _matrix(RowMatch.FREE),
    "similarity_matrix, role-aware (labels)": _matrix(RowMatch.LABELS),
}
BASELINE = next(iter(ROWS))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--chains", type=int, default=200, help="chains in the library (default 200)")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds (default 5)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the first round's library (default 0)")
    parser.add_argument("--sample", type=int, default=1000, help="pairs timed one call each (default 1000)")
    args = parser.parse_args(argv)
    pinned = _one_core()

    rng = np.random.default_rng(args.seed)
    sample = rng.integers(args.chains, size=(args.sample, 2))
    similarity_matrix(random_library(10, seed=args.seed))  # imports and first calls, untimed
    seconds: dict[str, list[float]] = {name: [] for name in ROWS}
    for r in range(args.rounds):
        library = random_library(args.chains, seed=args.seed + r)
        for name, run in ROWS.items():
            seconds[name].append(run(library, sample))

    pairs = args.chains**2
    baseline = statistics.median(seconds[BASELINE])
    table = Table(
        title=f"{args.chains} x {args.chains} similarity matrix of random chains (3–12 columns, seeds "
        f"{args.seed}..{args.seed + args.rounds - 1}), median of {args.rounds} interleaved rounds, {pinned}"
    )
    table.add_column("how")
    table.add_column("matrix [s]", justify="right")
    table.add_column("pairs / s", justify="right")
    table.add_column("µs / pair", justify="right")
    table.add_column("x one call per pair", justify="right")
    for name, times in seconds.items():
        median = statistics.median(times)
        table.add_row(
            name,
            f"{median:.3f}",
            f"{pairs / median:,.0f}",
            f"{median / pairs * 1e6:.2f}",
            f"{baseline / median:.1f}",
        )
    console = Console(width=120)
    console.print(table)
    for name in list(ROWS)[1:]:
        median = statistics.median(seconds[name])
        verdict = "met" if median < GOAL else "NOT MET"
        console.print(
            f"{name}: {median:.3f} s for {pairs:,} pairs (goal < {GOAL:.0f} s on one core: {verdict})"
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
