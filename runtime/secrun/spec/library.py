"""The files of an action library: which files under a folder are action files, which are scenes.

An action library is a folder of action files; its ``scenes/`` sub-folder holds the scenes they run in
and ``tasks/`` the chained tasks. ``secrun lint actions/`` checks the actions and the scenes, each with its
own model (:func:`lint_targets`, :func:`file_kind`); tasks are left out. ``secrun inject actions/`` takes
the actions only (:func:`action_files`).
"""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path
from typing import Any, Literal

#: What counts as an action or scene file in a folder.
ACTION_SUFFIXES = (".yaml", ".yml")
#: The sub-folder of an action library that holds its scenes.
SCENES_FOLDER = "scenes"
#: Sub-folders of an action library that hold other kinds of files than actions.
NOT_ACTIONS = frozenset({SCENES_FOLDER, "tasks"})
#: Sub-folders a folder lint leaves out: no model checks their files yet.
NOT_LINTED = frozenset({"tasks"})

FileKind = Literal["action", "scene"]


def file_kind(path: str | Path, data: Any = None) -> FileKind:
    """Whether a file is a scene or an action.

    A scene is a file in a ``scenes/`` folder, or one whose top-level mapping has ``objects:`` and no
    ``sec:`` (so a scene kept elsewhere is linted as one too); everything else is read as an action.

    Args:
        path: where the file is.
        data: its loaded top-level mapping (None when it could not be loaded: then the folder decides).
    """
    if Path(path).parent.name == SCENES_FOLDER:
        return "scene"
    if isinstance(data, dict) and "objects" in data and "sec" not in data:
        return "scene"
    return "action"


def action_files(paths: Iterable[str | Path]) -> tuple[list[Path], list[str]]:
    """The action files named by ``paths``: files as given, folders searched recursively (skipping
    :data:`NOT_ACTIONS` sub-folders), in order; and the paths that do not exist."""
    return _files(paths, NOT_ACTIONS)


def lint_targets(paths: Iterable[str | Path]) -> tuple[list[Path], list[str]]:
    """The files ``secrun lint`` checks: files as given, folders searched recursively for action and scene
    files (skipping :data:`NOT_LINTED` sub-folders), in order; and the paths that do not exist."""
    return _files(paths, NOT_LINTED)


def _files(paths: Iterable[str | Path], skip: frozenset[str]) -> tuple[list[Path], list[str]]:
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
                and not skip & set(p.relative_to(path).parts[:-1])
            )
        elif path.is_file():
            files.append(path)
        else:
            missing.append(str(raw))
    return files, missing
