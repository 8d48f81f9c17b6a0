"""Check action files: YAML, schema and the semantic lint.

Exit 0 when every file is clean, 1 when any has findings, 2 on usage errors or unreadable paths.
"""

from __future__ import annotations

import argparse
import json
import sys

from secrun.spec import lint_file
from secrun.spec.library import action_files

UNREADABLE = "unreadable"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "paths", nargs="+", metavar="PATH", help="action files or folders (searched recursively)"
    )
    parser.add_argument("--format", choices=("text", "json"), default="text", help="output format")


def run(args: argparse.Namespace) -> int:
    files, missing = action_files(args.paths)
    for raw in missing:
        print(f"secrun lint: error: {raw}: no such file or directory", file=sys.stderr)
    if missing:
        return 2
    findings = [f for path in files for f in lint_file(path)]
    if args.format == "json":
        records = [f.as_dict() for f in findings]
        print(json.dumps({"files": len(files), "findings": records}, indent=2))
    else:
        for finding in findings:
            print(finding)
        bad = len({f.path for f in findings})
        summary = f"{len(files)} file(s) checked, {len(findings)} finding(s) in {bad} file(s)"
        print(summary, file=sys.stderr)
    # A file that cannot be read was never checked: that is bad input (2), not a finding (1).
    if any(f.code == UNREADABLE for f in findings):
        return 2
    return 1 if findings else 0
