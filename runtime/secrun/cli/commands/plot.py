"""Draw a run's failure picture from its trace: the chain's columns against the relations observed.

    secrun plot TRACE.jsonl -o failure.png|failure.svg [--step N]

One lane per relation R1..R6 over sim time: the observed value, the value the current state's column
expects, the states as shaded bands, each injected fault at its onset and the failure marked at its rows
and time, with its sentence below. Write the trace with ``secrun ACTION.yaml --scene --trace TRACE.jsonl``;
a trace cut off by a kill still draws, up to its last whole line. A task's trace (``secrun task --trace``)
draws one step at a time, ``--step N`` (1 is the first, as ``secrun task`` counts), against its action.

Exit 0 when the file is written, 2 on bad input (a missing, unreadable or non-JSONL trace, one an older
secrun wrote, a missing output folder, an unknown extension, an output that cannot be written or would
overwrite the trace).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun plot TRACE.jsonl -o FILE.png|.svg           the chain against what was observed"
ORDER = 4


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("trace", metavar="TRACE.jsonl", help="the run's trace (secrun ... --trace)")
    parser.add_argument("-o", "--output", required=True, metavar="FILE", help="FILE.png or FILE.svg")
    parser.add_argument(
        "--step",
        type=int,
        metavar="N",
        help="a task's trace (secrun task --trace): draw its step N (1 is the first)",
    )


def run(args: argparse.Namespace) -> int:
    # Imported here so that the other commands never load matplotlib.
    from secrun.report.output import output_problem
    from secrun.report.plot import FORMATS, plot_trace
    from secrun.report.trace_records import read_records

    out = Path(args.output)
    problem = output_problem(out, {"the trace": args.trace})
    if problem:
        print(f"secrun plot: error: -o {out}: {problem}", file=sys.stderr)
        return 2
    # The extension is checked before the trace is read, so a typo costs nothing.
    if out.suffix.lower() not in FORMATS:
        print(f"secrun plot: error: -o {out}: choose {' or '.join(FORMATS)}", file=sys.stderr)
        return 2
    plot_trace(read_records(args.trace, args.step), out)
    print(f"wrote {out}")
    return 0
