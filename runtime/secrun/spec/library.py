"""The files of an action library: which files under a folder are action files, which are scenes.

An action library is a folder of action files; its ``scenes/`` sub-folder holds the scenes they run in
and ``tasks/`` the chained tasks. ``secrun lint actions/`` checks the actions, the scenes and the tasks,
each with its own model (:func:`lint_targets`, :func:`file_kind`). ``secrun inject actions/`` takes
the actions only (:func:`action_files`). ``secrun init DIR`` copies the shipped library out for editing
(:func:`copy_library`).
"""

from __future__ import annotations

import shutil
from collections.abc import Iterable
from pathlib import Path
from typing import Any, Literal

from secrun.exceptions import SecrunError
from secrun.paths import ACTIONS, SCHEMAS

#: What counts as an action or scene file in a folder.
ACTION_SUFFIXES = (".yaml", ".yml")
#: The sub-folders of an action library that hold its scenes and its tasks.
SCENES_FOLDER, TASKS_FOLDER = "scenes", "tasks"
#: Sub-folders of an action library that hold other kinds of files than actions.
NOT_ACTIONS = frozenset({SCENES_FOLDER, TASKS_FOLDER})
#: Sub-folders a folder lint leaves out (every kind of file has its model now).
NOT_LINTED: frozenset[str] = frozenset()

FileKind = Literal["action", "scene", "task"]


def file_kind(path: str | Path, data: Any = None) -> FileKind:
    """Whether a file is a task, a scene or an action.

    A task is a file in a ``tasks/`` folder, or one whose top-level mapping has ``steps:``; a scene is a
    file in a ``scenes/`` folder, or one whose top-level mapping has ``objects:`` and no ``sec:`` (so a
    scene kept elsewhere is linted as one too); everything else is read as an action.

    Args:
        path: where the file is.
        data: its loaded top-level mapping (None when it could not be loaded: then the folder decides).
    """
    if Path(path).parent.name == TASKS_FOLDER or isinstance(data, dict) and "steps" in data:
        return "task"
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
    """The files ``secrun lint`` checks: files as given, folders searched recursively for action, scene
    and task files (skipping :data:`NOT_LINTED` sub-folders), in order; and the paths that do not exist."""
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


def copy_library(folder: str | Path) -> list[Path]:
    """Copy the shipped library out for editing: ``FOLDER/actions/`` (the actions, their ``scenes/`` and
    ``tasks/``, the authoring guides) beside ``FOLDER/schemas/``, so that every file's
    ``$schema=../schemas/...`` line resolves there as it does in the library.

    Args:
        folder: a new folder (its parent must exist), or an empty one.

    Returns:
        The files written, in order.

    Raises:
        SecrunError: ``folder`` is a file, a folder that is not empty, or in a folder that does not exist.
    """
    dest = Path(folder)
    if dest.is_file():
        raise SecrunError(f"{dest} is a file: name a new or empty folder to copy the library into")
    if dest.is_dir() and any(dest.iterdir()):
        raise SecrunError(f"{dest} is not empty: name a new or empty folder to copy the library into")
    if not dest.parent.is_dir():
        raise SecrunError(f"{dest.parent} does not exist (none is created): name a folder in one that does")
    # The library's own folders only: no caches or hidden files a checkout may hold.
    skip = shutil.ignore_patterns("__pycache__", ".*")
    dest.mkdir(exist_ok=True)
    for source in (ACTIONS, SCHEMAS):
        shutil.copytree(source, dest / source.name, ignore=skip)
    return sorted(p for p in dest.rglob("*") if p.is_file())
