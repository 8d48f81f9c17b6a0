"""The files of an action library: which files under a folder are action files.

An action library is a folder of action files; its ``scenes/`` and ``tasks/`` sub-folders hold other kinds
of files with their own models, so ``secrun lint actions/`` and the pre-commit hook leave them out.
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path

#: What counts as an action file in a folder.
ACTION_SUFFIXES = (".yaml", ".yml")
#: Sub-folders of an action library that hold other kinds of files (they have their own models).
NOT_ACTIONS = frozenset({"scenes", "tasks"})


def action_files(paths: Iterable[str | Path]) -> tuple[list[Path], list[str]]:
    """The action files named by ``paths``: files as given, folders searched recursively (skipping
    :data:`NOT_ACTIONS` sub-folders), in order; and the paths that do not exist."""
    files: list[Path] = []
    missing: list[str] = []
    for raw in paths:
        path = Path(raw)
        if path.is_dir():
            files += sorted(
                p
                for p in path.rglob("*")
                if p.suffix in ACTION_SUFFIXES
                and p.is_file()
                and not NOT_ACTIONS & set(p.relative_to(path).parts[:-1])
            )
        elif path.is_file():
            files.append(path)
        else:
            missing.append(str(raw))
    return files, missing
