"""The similarity matrix of every action file in a folder (docs/sec.md §3), as tables and a heatmap.

    secrun library DIR [-o heatmap.png|.svg] [--roles | --free]

Action files are searched recursively (scenes/ and tasks/ left out). Both variants are shown unless one is
asked for: role-aware (--roles: rows by role pair, constant rows included) and role-free (--free, the
paper's). Pairs at least seed 000's τ_E (65 %) are type-similar: bold in the tables, framed in the heatmap.

Exit 0 when the matrix is printed (and the heatmap written), 2 on bad input (no such folder, no action file
in it, an action file with errors, an output that cannot be written or has another extension).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from secrun.cli.commands.compare import add_variant, variant
from secrun.report.output import output_problem
from secrun.report.similarity import print_library
from secrun.sec import RowMatch, similarity_matrix
from secrun.sec.files import library_chains

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun library DIR [-o heatmap.png]                the similarity matrix of a folder"
ORDER = 6


#: The heatmap's formats (as secrun.report.heatmap has them, without loading matplotlib to check).
FORMATS = (".png", ".svg")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("folder", metavar="DIR", help="a folder of action files (e.g. actions/)")
    parser.add_argument("-o", "--output", metavar="FILE", help="also draw the heatmap: FILE.png or FILE.svg")
    add_variant(parser, either=" (neither: both variants)")


def run(args: argparse.Namespace) -> int:
    rows = variant(args, None)
    if args.output:
        out = Path(args.output)
        problem = output_problem(out) or (
            f"choose {' or '.join(FORMATS)}" if out.suffix.lower() not in FORMATS else None
        )
        if problem:
            print(f"secrun library: error: -o {out}: {problem}", file=sys.stderr)
            return 2
    chains = library_chains(args.folder)
    variants = [rows] if rows else [RowMatch.LABELS, RowMatch.FREE]
    matrices = {match: similarity_matrix(chains, rows=match) for match in variants}
    print_library(chains, matrices)
    if args.output:
        # Imported here so that the tables alone never load matplotlib.
        from secrun.report.heatmap import write_heatmap

        write_heatmap([s.name for s in chains], matrices, args.output)
        print(f"wrote {args.output}")
    return 0
