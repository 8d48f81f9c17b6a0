"""Where a test's action and scene files are: a shipped action by name, or a path from the test file's folder.

A failure-injection test names its files as its author sees them:

- a shipped action by its name, ``"put_on"``, found as ``secrun put_on`` and ``secrun.load("put_on")``
  find it (:func:`secrun.paths.action_file`): the library installed with secrun, unless a file of that
  very name lies beside the test;
- a relative path, from the folder of the test file being run: ``tests/sub/test_mine.py`` naming
  ``"my_action.yaml"`` runs ``tests/sub/my_action.yaml``. Only that folder is looked in — never pytest's
  rootdir or the working folder — so a test names the same file however and wherever pytest is started;
  when the path is missing there but exists under one of those, the error says how to name it;
- an absolute path, as it is.

Outside a pytest test (a script calling :func:`secrun.testing.run_action`), a relative path is taken from
the working folder, as the command line takes it. A name that is none of these raises :class:`NoSuchFile`,
which says what was tried and which actions secrun ships.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from secrun.exceptions import SecrunError
from secrun.paths import action_file, default_scene_path, shipped_actions

__all__ = ("NoSuchFile", "RunningTest", "find_action", "find_scene", "inside_test", "running_test")


class NoSuchFile(SecrunError, FileNotFoundError):
    """An action or scene a test names that is no file: the message says what was tried."""


@dataclass(frozen=True)
class RunningTest:
    """The pytest test being run: where its relative paths are taken from.

    Attributes:
        file: the test file.
        rootdir: pytest's rootdir (only to say how to name a file found there instead).
    """

    file: Path
    rootdir: Path

    @property
    def folder(self) -> Path:
        return self.file.parent


#: Set by the pytest plugin around each test (:func:`inside_test`); None outside pytest.
_running: RunningTest | None = None


def running_test() -> RunningTest | None:
    """The test pytest is running now, or None (a script, or pytest with secrun's plugin disabled)."""
    return _running


@contextmanager
def inside_test(file: str | Path, rootdir: str | Path) -> Iterator[RunningTest]:
    """Marks ``file`` as the test being run while the block runs (the plugin wraps each test in it)."""
    global _running
    previous = _running
    _running = RunningTest(Path(file).resolve(), Path(rootdir).resolve())
    try:
        yield _running
    finally:
        _running = previous


def find_action(action: str | Path, test: RunningTest | None = None) -> Path:
    """The action file a test names (see the module docstring).

    Args:
        action: a shipped action's name (``"put_on"``) or an action file's path.
        test: the test naming it (None: the test pytest is running, else the working folder).

    Raises:
        NoSuchFile: it names no action file.
    """
    __tracebackhide__ = True
    test = test if test is not None else running_test()
    path = action_file(action, test.folder if test is not None else None)
    if path.is_file():
        return path
    shipped = ", ".join(shipped_actions())
    given = Path(action)
    bare = not given.suffix and len(given.parts) == 1
    which = "not a shipped action, and " if bare else ""
    reasons = [f"action {str(action)!r}: {which}{_tried(path, test)}"]
    reasons += _elsewhere(given, test)
    reasons.append(f"secrun ships these actions, named without .yaml: {shipped}")
    raise NoSuchFile("; ".join(reasons))


def find_scene(scene: str | Path | None, action: Path, test: RunningTest | None = None) -> Path:
    """The scene file a test names: a path (as :func:`find_action` takes one), or None for the action's own
    (``scenes/<stem>.yaml`` beside the action file).

    Raises:
        NoSuchFile: it names no scene file.
    """
    __tracebackhide__ = True
    test = test if test is not None else running_test()
    if scene is None:
        path = default_scene_path(action)
        if path.is_file():
            return path
        raise NoSuchFile(
            f"{action.name} has no scene of its own: {_tried(path, None)} (an action's scene is "
            'scenes/<its name>.yaml beside it); give the test a scene: scene="my_scene.yaml"'
        )
    given = Path(scene)
    path = given if test is None else test.folder / given
    if path.is_file():
        return path
    raise NoSuchFile("; ".join([f"scene {str(scene)!r}: {_tried(path, test)}", *_elsewhere(given, test)]))


def _tried(path: Path, test: RunningTest | None) -> str:
    """What was looked for, and from where a relative path was taken."""
    where = "is a folder" if path.is_dir() else "is no file"
    if path.is_absolute() and test is None:
        return f"{path} {where}"
    if test is None:
        return f"{Path.cwd() / path} {where} (a relative path is taken from the working folder)"
    return f"{path} {where} (a relative path is taken from the folder of the test file, {test.file.name})"


def _elsewhere(given: Path, test: RunningTest | None) -> list[str]:
    """How to name the file from the test, when the path names one under the rootdir or the working folder."""
    if test is None or given.is_absolute():
        return []
    found = dict.fromkeys(p for p in (test.rootdir / given, Path.cwd() / given) if p.is_file())
    return [
        f"{p} exists: from the test file it is {os.path.relpath(p, test.folder)!r}, or an absolute path"
        for p in found
    ]
