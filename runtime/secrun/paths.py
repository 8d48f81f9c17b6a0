"""The one place that knows where secrun's data folders are: actions/, robots/ and schemas/.

An installed wheel carries them as package data, ``secrun/_data/{actions,robots,schemas}`` (pyproject's
wheel ``sources`` put them there at build time); a checkout (an editable install, the tests) reads the
repository's own folders, from which the wheel is built. SECRUN_ROOT, when set, names a folder holding all
three instead. The folders keep their layout in both, so an action's ``$schema=../schemas/...`` resolves.
"""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path


def _root() -> Path:
    if os.environ.get("SECRUN_ROOT"):
        return Path(os.environ["SECRUN_ROOT"])
    data = resources.files("secrun") / "_data"
    # A wheel is installed unpacked, so its data are real files that MuJoCo and the loaders can open.
    if isinstance(data, Path) and data.is_dir():
        return data
    return Path(__file__).resolve().parents[2]  # runtime/secrun/paths.py -> the checkout


#: The folder holding actions/, robots/, schemas/: the package's data, or the checkout.
ROOT = _root()
ACTIONS = ROOT / "actions"
SCENES = ACTIONS / "scenes"
TASKS = ACTIONS / "tasks"
ROBOTS = ROOT / "robots"
SCHEMAS = ROOT / "schemas"


def default_scene_path(action_path: str | Path) -> Path:
    """``scenes/<stem>.yaml`` beside the action file: the scene ``--scene`` without a value runs."""
    path = Path(action_path)
    return path.parent / "scenes" / f"{path.stem}.yaml"


def shipped_actions() -> list[str]:
    """The names of the actions secrun ships (``put_on``, ...), sorted."""
    return sorted(p.stem for p in ACTIONS.glob("*.yaml"))


def action_file(name_or_path: str | Path, base: str | Path | None = None) -> Path:
    """The action file a user names: a path as given, or the shipped action a bare name names.

    ``put_on`` is ``actions/put_on.yaml`` of the shipped library unless a file of that very name is in the
    working folder; anything with a suffix or a folder in it is a path. A name that is neither comes back
    as it was, for the caller to say it does not exist.

    Args:
        name_or_path: a shipped action's name (``"put_on"``) or an action file's path.
        base: the folder a relative path is taken from (None: the working folder, as the command line
            takes it; a test's own folder for :mod:`secrun.testing`). The path comes back joined to it.
    """
    path = Path(name_or_path)
    local = path if base is None else Path(base) / path  # an absolute path stays itself
    if local.exists() or path.suffix or len(path.parts) != 1:
        return local
    shipped = ACTIONS / f"{path.name}.yaml"
    return shipped if shipped.is_file() else local


def task_file(name_or_path: str | Path) -> Path:
    """The task file a user names: a path as given, or the shipped task a bare name names
    (``tidy_table`` is ``actions/tasks/tidy_table.yaml`` unless a file of that name is in the working
    folder)."""
    path = Path(name_or_path)
    if path.exists() or path.suffix or len(path.parts) != 1:
        return path
    shipped = TASKS / f"{path.name}.yaml"
    return shipped if shipped.is_file() else path
