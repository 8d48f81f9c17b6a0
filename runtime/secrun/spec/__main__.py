"""``python -m secrun.spec [--check]``: write (or check) the committed JSON Schemas in schemas/."""

from __future__ import annotations

import argparse
import sys

from secrun import paths
from secrun.spec import schema


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m secrun.spec", description=__doc__)
    parser.add_argument("--check", action="store_true", help="exit 1 when a committed schema is stale")
    parser.add_argument("--out", default=str(paths.SCHEMAS), help="folder of the schema files")
    args = parser.parse_args(argv)
    from pathlib import Path

    folder = Path(args.out)
    if args.check:
        old = schema.stale(folder)
        for name in old:
            print(f"{folder / name}: stale; run `python -m secrun.spec`", file=sys.stderr)
        return 1 if old else 0
    for path in schema.write_all(folder):
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
