"""The command line: argument parsing, wiring and exit codes only (docs/design.md §6).

``secrun ACTION.yaml [--scene [SCENE]] ...`` shows (or runs) an action; ``secrun COMMAND ...`` runs one of
the subcommands. Exit codes everywhere: 0 success, 1 the action or lint failed, 2 bad input or usage, 130
interrupted. The process around it (signals, closed pipes, SIGTERM's 143) is :mod:`secrun.cli.__main__`.
"""

from __future__ import annotations

import argparse
import difflib
import importlib
import re
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from secrun.cli import commands
from secrun.exceptions import SecrunError

#: The subcommands, one file each in :mod:`secrun.cli.commands`.
COMMANDS: tuple[str, ...] = commands.NAMES

#: The module behind ``secrun ACTION.yaml ...``.
ACTION_COMMAND = "action"


class _Parser(argparse.ArgumentParser):
    """argparse that exits 2 with one line, never a usage dump and traceback mix, and names an unknown
    option as such (argparse would first complain of a missing argument). Options are never abbreviated."""

    def __init__(self, **kwargs: Any) -> None:
        self.options: list[str] = []  # before argparse adds -h/--help
        super().__init__(allow_abbrev=False, **kwargs)

    def add_argument(self, *names: Any, **kwargs: Any) -> argparse.Action:
        action = super().add_argument(*names, **kwargs)
        self.options += action.option_strings
        return action

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")

    def parse_args(self, args: Sequence[str] | None = None, namespace: Any = None) -> Any:  # type: ignore[override]
        given = list(sys.argv[1:] if args is None else args)
        unknown = next((a for a in given[: _end_of_options(given)] if self._is_unknown(a)), None)
        if unknown is not None:
            self.error(self._unknown(unknown.split("=", 1)[0]))
        return super().parse_args(given, namespace)

    def _is_unknown(self, arg: str) -> bool:
        if not arg.startswith("-") or arg == "-" or _NEGATIVE_NUMBER.fullmatch(arg):
            return False
        if arg.startswith("--"):
            return arg.split("=", 1)[0] not in self.options
        return arg[:2] not in self.options  # -oFILE: a short option with its value attached

    def _unknown(self, option: str) -> str:
        close = difflib.get_close_matches(option, self.options, n=1)
        if close:
            return f"unknown option {option} (did you mean {close[0]}?)"
        return f"unknown option {option}; the options are {', '.join(self.options)}"


#: What argparse takes for a negative number rather than an option (``--seed -3``, refused by its type).
_NEGATIVE_NUMBER = re.compile(r"-\d+|-\d*\.\d+")


def _end_of_options(args: list[str]) -> int:
    """Where the options end: at ``--``, after which everything is an argument."""
    return args.index("--") if "--" in args else len(args)


def build_parser(command: str | None) -> argparse.ArgumentParser:
    """The parser of one subcommand (None: the ``secrun ACTION.yaml`` form)."""
    module = commands.command(command) if command else importlib.import_module(f"secrun.cli.{ACTION_COMMAND}")
    prog = f"secrun {command}" if command else "secrun"
    parser = _Parser(
        prog=prog, description=module.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    module.add_arguments(parser)
    parser.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """``secrun`` with ``argv`` (default: this process's arguments), in-process; returns the exit code.

    The console script is :func:`secrun.cli.__main__.main`, which wraps this in the process's signal and
    pipe handling.
    """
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
    except OSError as exc:
        # A path the system refuses wherever it is first touched (a name too long, a loop of symlinks).
        where = f"{exc.filename}: " if exc.filename else ""
        print(f"secrun: {where}{exc.strerror or exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # In-process (the console script ends the process on SIGINT itself, before this is reached).
        print("secrun: interrupted", file=sys.stderr)
        return 130


def _usage() -> str:
    lines = [
        "usage: secrun ACTION.yaml [--scene [SCENE]] [options]     show the machine, or run it in MuJoCo",
        *(f"       {line}" for line in commands.usage_lines()),
        "run `secrun COMMAND --help` for a command's options",
    ]
    return "\n".join(lines)
