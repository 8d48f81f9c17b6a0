"""The command line: argument parsing, wiring and exit codes only (DESIGN.md §6).

``secrun ACTION.yaml [--scene [SCENE]] ...`` shows (or runs) an action; ``secrun COMMAND ...`` runs one of
the subcommands. Exit codes everywhere: 0 success, 1 the action or lint failed, 2 bad input or usage.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from secrun.exceptions import SecrunError

#: Subcommand name -> the module under secrun.cli that implements it (``add_arguments``, ``run``).
COMMANDS: dict[str, str] = {
    "lint": "lint",
    "graph": "graph",
    "inject": "inject",
    "plot": "plot",
}

#: The module behind ``secrun ACTION.yaml ...``.
ACTION_COMMAND = "action"


class _Parser(argparse.ArgumentParser):
    """argparse that exits 2 with one line, never a usage dump and traceback mix."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser(command: str | None) -> argparse.ArgumentParser:
    """The parser of one subcommand (None: the ``secrun ACTION.yaml`` form)."""
    name = COMMANDS.get(command, ACTION_COMMAND) if command else ACTION_COMMAND
    module = importlib.import_module(f"secrun.cli.{name}")
    prog = f"secrun {command}" if command else "secrun"
    parser = _Parser(
        prog=prog, description=module.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    module.add_arguments(parser)
    parser.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``secrun`` console script; returns the exit code."""
    args = list(sys.argv[1:] if argv is None else argv)
    if not args or args[0] in ("-h", "--help"):
        # Asked for, the usage is the output; missing arguments make it an error message.
        print(_usage(), file=sys.stdout if args else sys.stderr)
        return 0 if args else 2
    command = args[0] if args[0] in COMMANDS else None
    parser = build_parser(command)
    try:
        ns = parser.parse_args(args[1:] if command else args)
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        return int(ns._run(ns))
    except SecrunError as exc:
        # Several findings of one file are one line each (SpecErrors), all of them bad input.
        for line in str(exc).splitlines() or [type(exc).__name__]:
            print(f"secrun: {line}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("secrun: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # The reader went away (`secrun lint actions/ | head`): nothing left to say, and no traceback.
        # Point stdout at devnull so the interpreter's final flush does not fail again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1


def _usage() -> str:
    return (
        "usage: secrun ACTION.yaml [--scene [SCENE]] [options]     show the machine, or run it in MuJoCo\n"
        "       secrun lint PATH... [--strict] [--format json]     check action and scene files\n"
        "       secrun graph ACTION.yaml -o FILE.svg|.png|.dot     draw the machine and its SEC\n"
        "       secrun inject ACTION.yaml... [--all] | --list      failure injection: the generated suite\n"
        "       secrun plot TRACE.jsonl -o FILE.png|.svg           the chain against what was observed\n"
        "run `secrun COMMAND --help` for a command's options"
    )


if __name__ == "__main__":
    sys.exit(main())
