"""Copy the shipped action library out for editing.

    secrun init DIR      DIR/actions/ (the actions, their scenes, the authoring guides) and DIR/schemas/
                         (so that each file's `$schema=../schemas/...` line resolves in your editor)

DIR is a new folder (in one that exists) or an empty one. The copy lints clean (`secrun lint DIR`) and
runs (`secrun DIR/actions/put_on.yaml --scene`).
Exit 0 when copied, 2 when DIR is a file, not empty, or in a folder that does not exist.
"""

from __future__ import annotations

import argparse

from secrun.spec.library import copy_library

#: This command's line of ``secrun --help``, and where it stands among them.
USAGE = "secrun init DIR                                    copy the shipped actions out to edit"
ORDER = 8


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("folder", metavar="DIR", help="a new or empty folder to copy the library into")


def run(args: argparse.Namespace) -> int:
    files = copy_library(args.folder)
    actions = [p for p in files if p.suffix == ".yaml" and p.parent.name == "actions"]
    scenes = [p for p in files if p.suffix == ".yaml" and p.parent.name == "scenes"]
    schemas = [p for p in files if p.suffix == ".json"]
    print(f"{args.folder}: {len(actions)} actions, {len(scenes)} scenes and {len(schemas)} schemas copied")
    print(f"next: secrun lint {args.folder}; secrun {args.folder}/actions/put_on.yaml --scene")
    return 0
