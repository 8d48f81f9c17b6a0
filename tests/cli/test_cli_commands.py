"""A command is one file in ``secrun/cli/commands/``: its name is the file's, its help the module's
docstring, its line of ``secrun --help`` its ``USAGE``; nothing else lists it."""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import pytest

import secrun.cli.commands as commands
from secrun.cli import COMMANDS, build_parser, main

FILES = sorted(p.stem for p in Path(commands.__file__).parent.glob("*.py") if p.stem != "__init__")


def test_every_file_is_a_command_and_every_command_a_file() -> None:
    assert list(COMMANDS) == FILES


@pytest.mark.parametrize("name", FILES)
def test_a_command_file_holds_all_the_command_is(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    module = commands.command(name)
    assert module.USAGE.startswith(f"secrun {name} ") and module.__doc__
    parser = build_parser(name)
    assert isinstance(parser, argparse.ArgumentParser) and parser.prog == f"secrun {name}"
    assert main(["--help"]) == 0
    assert module.USAGE in capsys.readouterr().out


def test_the_usage_lines_stand_in_their_order_and_line_up() -> None:
    orders = [commands.command(name).ORDER for name in FILES]
    assert len(set(orders)) == len(orders), "two commands claim the same place"
    lines = commands.usage_lines()
    columns = {re.search(r"\s{2,}(\S.*)$", line).start(1) for line in lines}
    assert len(columns) == 1, f"the descriptions start in different columns: {lines}"
