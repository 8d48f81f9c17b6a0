"""Grow a library memory from actions and runs: seed 000's structural bootstrapping (docs/sec.md §5).

    secrun learn TRACE_OR_ACTION... [--library DIR] [--type-similar PERCENT]

Each input (an action file, or a trace written with `secrun ACTION.yaml --scene --trace`) is compared with
every model of the library: below the type-similar threshold (τ_E, 65 % by default) it is accommodated as
a new model, otherwise assimilated into the most similar one, keeping only the descriptors that model does
not hold yet. One line per input: what happened, the best model and its similarity, the files written.
Every input is read before the library is touched, so a bad one leaves it as it was.

Exit 0 when every input is learnt, 2 on bad input (a missing file, one that is neither an action nor a
trace, a trace an older secrun wrote, a library folder that is not one).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from secrun.cli import options
from secrun.sec import TYPE_SIMILAR
from secrun.sec.encoder import encode_file
from secrun.sec.memory import Memory

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun learn TRACE_OR_ACTION... [--library DIR]    grow a library memory (seed 000)"
ORDER = 7


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "inputs", nargs="+", metavar="TRACE_OR_ACTION", help="action files (.yaml) or traces (.jsonl)"
    )
    parser.add_argument(
        "--library", default="library", metavar="DIR", help="the library memory's folder (default: library)"
    )
    parser.add_argument(
        "--type-similar",
        type=options.percentage,
        default=TYPE_SIMILAR,
        metavar="PERCENT",
        help=f"τ_E: at least this similar is assimilated (default: {TYPE_SIMILAR:g})",
    )


def run(args: argparse.Namespace) -> int:
    missing = [p for p in args.inputs if not Path(p).is_file()]
    for path in missing:
        what = "a folder, not a file" if Path(path).is_dir() else "no such file"
        print(f"secrun learn: error: {path}: {what}", file=sys.stderr)
    if missing:
        return 2
    encodings = [encode_file(path) for path in args.inputs]
    memory = Memory(args.library, type_similar=args.type_similar)
    for encoding in encodings:
        print(memory.learn(encoding))
    return 0
