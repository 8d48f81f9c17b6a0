"""Draw an action's machine: the chain of states above its SEC matrix.

    secrun graph ACTION.yaml -o fsm.svg|fsm.png|fsm.dot

SVG and PNG are drawn with matplotlib (no Graphviz needed); .dot is Graphviz text.
Exit 0 when the file is written; 2 on bad input, an unknown extension, or an output that cannot be written
or would overwrite the action file.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from secrun.fsm import compile_file
from secrun.report.output import output_problem

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun graph ACTION.yaml -o FILE.svg|.png|.dot     draw the machine and its SEC"
ORDER = 2


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("action", metavar="ACTION.yaml", help="the action file")
    parser.add_argument(
        "-o", "--output", required=True, metavar="FILE", help="FILE.svg, FILE.png or FILE.dot"
    )


def run(args: argparse.Namespace) -> int:
    # Imported here so that the other commands never load matplotlib.
    from secrun.report.graph import draw

    out, path = Path(args.output), Path(args.action)
    problem = output_problem(out, {"the action file": path})
    if problem:
        print(f"secrun graph: error: -o {out}: {problem}", file=sys.stderr)
        return 2
    if not path.is_file():
        print(f"secrun graph: error: {path}: no such action file", file=sys.stderr)
        return 2
    draw(compile_file(path), out)
    print(f"wrote {out}")
    return 0
