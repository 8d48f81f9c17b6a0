"""Check action, scene and task files: YAML, schema, the semantic lint, and the checks that need no physics.

Folders are searched recursively: actions, scenes (a file in a `scenes/` folder, or one with `objects:` and
no `sec:`) checked as scenes, against the action they name (beside their folder, else in the project's
actions/), and tasks (a file in a `tasks/` folder, or one with `steps:`) checked as tasks: each step's
binding, and that each step's first column holds where the steps before it leave the scene. An action
that repeats another of its folder's actions is warned of (type-similar).
Exit 0 when no file has errors (warnings are printed and counted), 1 when any has, or has warnings under
--strict; 2 on usage errors or unreadable paths.
"""

from __future__ import annotations

import argparse
import json
import sys

from secrun.sec.lint import lint_files
from secrun.spec.library import lint_targets

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun lint PATH... [--strict] [--format json]     check action and scene files"
ORDER = 1


UNREADABLE = "unreadable"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "paths",
        nargs="+",
        metavar="PATH",
        help="action, scene or task files, or folders (searched recursively)",
    )
    parser.add_argument("--format", choices=("text", "json"), default="text", help="output format")
    parser.add_argument("--strict", action="store_true", help="warnings fail the lint too (exit 1)")


def run(args: argparse.Namespace) -> int:
    files, missing = lint_targets(args.paths)
    for raw in missing:
        print(f"secrun lint: error: {raw}: no such file or directory", file=sys.stderr)
    if missing:
        return 2
    findings = lint_files(files)
    errors = [f for f in findings if not f.is_warning]
    warnings = len(findings) - len(errors)
    if args.format == "json":
        records = [f.as_dict() for f in findings]
        print(json.dumps({"files": len(files), "findings": records}, indent=2))
    else:
        for finding in findings:
            print(finding)
        bad = len({f.path for f in errors})
        summary = f"{len(files)} file(s) checked, {len(errors)} finding(s) in {bad} file(s)"
        if warnings:
            summary += f", {warnings} warning(s) in {len({f.path for f in findings if f.is_warning})} file(s)"
        print(summary, file=sys.stderr)
    # A file that cannot be read was never checked: that is bad input (2), not a finding (1).
    if any(f.code == UNREADABLE for f in findings):
        return 2
    return 1 if errors or (args.strict and warnings) else 0
