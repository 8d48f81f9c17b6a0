"""Parse a long activity's trace into the library's actions (seed 001; docs/parse.md).

    secrun parse TRACE.jsonl [--library DIR] [--noise P] [--seed N] [--format text|json]

The trace's snapshots make a chain over every pair of objects, known by segment ids only; the parser finds
the manipulator, cuts the chain into fragments between its touching and letting go, names each fragment's
primary and secondary objects, weighs parallel-stream hypotheses and recognises each stream against the
library's actions (role-free models; Unknown below τ from Otsu's method). Each fragment is printed beside
the ground truth: the trace's step records (`secrun task ... --trace`), or for a single action's trace its
header. --noise adds seed 001's label noise: per snapshot, the probability that a segment id switches to
a fresh one for a few samples (seeded by --seed).

Exit 0 when the trace was parsed, 2 on bad input (a missing file, one that is not a trace of this secrun,
a snapshot that cannot be read, a library folder without action files, a noise rate outside 0..1).
"""

from __future__ import annotations

import argparse
import json
import sys

from secrun.cli import options
from secrun.exceptions import SecrunError

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun parse TRACE.jsonl [--library DIR]           decompose and recognise (seed 001)"
ORDER = 11


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "trace", metavar="TRACE.jsonl", help="a task's trace (secrun task ... --trace) or an action's"
    )
    parser.add_argument(
        "--library",
        metavar="DIR",
        help="the folder of action files to recognise against (default: the shipped ones)",
    )
    parser.add_argument(
        "--noise",
        type=options.probability,
        default=0.0,
        metavar="P",
        help="label noise: per snapshot, the probability a segment id switches (default 0)",
    )
    parser.add_argument("--seed", type=options.seed, default=0, help="the noise's seed (default 0)")
    parser.add_argument(
        "--format", choices=("text", "json"), default="text", help="text (a table, the default) or json"
    )


def run(args: argparse.Namespace) -> int:
    from secrun.report.parse import parse_record, parse_table, parse_trace

    try:
        parsed = parse_trace(args.trace, library=args.library, noise=args.noise, seed=args.seed)
    except UnicodeDecodeError as err:
        raise SecrunError(f"{args.trace}:1:1: not-a-trace: not UTF-8 text ({err.reason})") from err
    if args.format == "json":
        json.dump(parse_record(parsed), sys.stdout, indent=2)
        print()
        return 0
    from rich.console import Console

    console = Console(highlight=False)
    if not console.is_terminal:
        console.width = max(console.width, 160)  # a file or pipe has room: no cell is cut short
    console.print(parse_table(parsed))
    return 0
