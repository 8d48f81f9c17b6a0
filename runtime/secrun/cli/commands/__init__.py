"""The subcommands of ``secrun``, one file each: a file ``NAME.py`` here is ``secrun NAME``.

Each defines ``USAGE`` (its line of ``secrun --help``) and ``ORDER`` (where the line stands), and
``add_arguments(parser)`` and ``run(args) -> exit code``; its module docstring is its ``--help`` text.
Adding a command is adding a file: :data:`NAMES` lists the files (without importing them, so
``secrun ACTION.yaml`` loads no other command).
"""

from __future__ import annotations

import importlib
import pkgutil
from types import ModuleType

#: Every command, by its file's name.
NAMES: tuple[str, ...] = tuple(sorted(info.name for info in pkgutil.iter_modules(__path__)))


def command(name: str) -> ModuleType:
    """The module of ``secrun NAME``."""
    return importlib.import_module(f"{__name__}.{name}")


def usage_lines() -> list[str]:
    """Every command's ``USAGE`` line, in ``ORDER``."""
    modules = sorted((command(name) for name in NAMES), key=lambda m: m.ORDER)
    return [m.USAGE for m in modules]


__all__ = ("NAMES", "command", "usage_lines")
