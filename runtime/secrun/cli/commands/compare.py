"""How alike two chains are, after Aksoy 2011 (docs/sec.md §3): action files, traces, or one of each.

    secrun compare A B [--roles | --free]

A file ending in .jsonl is a run's trace (`secrun ACTION.yaml --scene --trace T.jsonl`), read as the chain
the run showed; anything else is an action file. Role-aware (--roles, the default), rows correspond by
their role pairs (a trace's by its role bindings), constant rows included; role-free (--free, the paper's),
rows are matched whatever their labels (a trace's are every pair of scene objects), and rows that never
change are dropped. Prints the percentage, its spatial and temporal parts, which rows correspond and which
transitions were paired in order.

Exit 0 when both files were compared, 2 on bad input (a missing file, an action file with errors, a file
that is not a trace of this secrun, both --roles and --free).
"""

from __future__ import annotations

import argparse

from secrun.exceptions import SecrunError
from secrun.report.similarity import print_comparison
from secrun.sec import RowMatch, similarity
from secrun.sec.files import load_chain

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun compare A B [--roles | --free]              how alike two chains are (files, traces)"
ORDER = 5


def add_variant(parser: argparse.ArgumentParser, *, either: str) -> None:
    """``--roles`` and ``--free`` (read them with :func:`variant`); ``either``: what neither means."""
    parser.add_argument(
        "--roles",
        action="store_true",
        help=f"role-aware: rows correspond by role pair, constant rows kept{either}",
    )
    parser.add_argument(
        "--free",
        action="store_true",
        help="role-free, the paper's: rows matched whatever their labels, rows that never change dropped",
    )


def variant(args: argparse.Namespace, default: RowMatch | None) -> RowMatch | None:
    """The variant ``--roles`` / ``--free`` ask for (``default`` for neither).

    Raises:
        SecrunError: both given.
    """
    if args.roles and args.free:
        raise SecrunError("--roles and --free: choose one")
    return RowMatch.LABELS if args.roles else RowMatch.FREE if args.free else default


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("first", metavar="A", help="an action file or a trace (.jsonl)")
    parser.add_argument("second", metavar="B", help="an action file or a trace (.jsonl)")
    add_variant(parser, either=" (the default)")


def run(args: argparse.Namespace) -> int:
    rows = variant(args, RowMatch.LABELS) or RowMatch.LABELS
    first, second = (load_chain(p, rows=rows) for p in (args.first, args.second))
    print_comparison(first, second, similarity(first, second, rows=rows), rows)
    return 0
