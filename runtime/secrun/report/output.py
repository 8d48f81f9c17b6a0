"""Files a command writes (a trace, a picture, a graph), checked before any work is done.

An output may not be one of the command's inputs under another name: the same file, also through a symlink
or a hard link (:func:`os.path.samefile`), is refused. Its folder must exist (none is created behind the
user's back), and it must be a file that can be written. Each refusal is the phrase that follows
``OPTION PATH:`` in the command's one-line error.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

__all__ = ("output_problem",)


def output_problem(path: str | Path, inputs: Mapping[str, str | Path] | None = None) -> str | None:
    """Why ``path`` cannot be written as an output, or None when it can.

    Args:
        path: the output file.
        inputs: what each input of the command is called (``"the action file"``) -> its path; an output
            that is one of them would destroy it.

    Returns:
        e.g. ``"the folder out does not exist"``, ``"would overwrite the action file put_on.yaml"``.
    """
    path = Path(path)
    folder = path.parent
    try:
        if not folder.is_dir():
            return f"{folder} is not a folder" if folder.exists() else f"the folder {folder} does not exist"
        if path.is_dir():
            return "is a folder; give a file name"
        for name, given in (inputs or {}).items():
            if path.exists() and Path(given).exists() and os.path.samefile(path, given):
                return f"would overwrite {name} {given}"
        if not os.access(path if path.exists() else folder, os.W_OK):
            return "cannot be written here (permission denied)"
    except OSError as err:  # a name too long, a loop of symlinks
        return f"cannot be written: {err.strerror or err}"
    return None
