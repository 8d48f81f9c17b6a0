"""Loading an action file with every check: all its errors raised at once, its warnings kept.

``secrun ACTION.yaml`` and a run show every error of the file, not the first alone (one line each), and the
warnings of the lint without failing on them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from secrun.exceptions import SpecError, raise_all
from secrun.spec.action import Action
from secrun.spec.internal import internal_errors_located
from secrun.spec.library import file_kind
from secrun.spec.lint import lint_action
from secrun.spec.source import Document, load_file
from secrun.spec.validate import validate


@dataclass(frozen=True)
class CheckedAction:
    """An action file that loaded without errors.

    Attributes:
        action: the model. doc: the loaded file (to locate things in it). warnings: the lint's warnings.
    """

    action: Action
    doc: Document
    warnings: tuple[SpecError, ...] = ()


def check_action_file(path: str | Path) -> CheckedAction:
    """Load, validate and lint an action file.

    Raises:
        SpecError: its one error; :class:`secrun.exceptions.SpecErrors` when it has several (every one,
            in file order); ``not-an-action`` for a scene file; ``internal-error`` for an exception secrun
            did not mean (a bug), located in the file like the others.
    """
    with internal_errors_located(path):
        return _checked(path)


def _checked(path: str | Path) -> CheckedAction:
    doc = load_file(path)
    if file_kind(path, doc.data) == "task":
        raise doc.error(
            (),
            "not-an-action",
            f"{doc.path} is a task file (a file in tasks/, or one with steps:), not an action: run it with "
            f"`secrun task {doc.path}`",
        )
    if file_kind(path, doc.data) == "scene":
        raise doc.error(
            (),
            "not-an-action",
            f"{doc.path} is a scene file (a file in scenes/, or one with objects: and no sec:), not an "
            f"action: run an action in it with `secrun ACTION.yaml --scene {doc.path}`",
        )
    action = validate(doc, Action)
    findings = lint_action(action, doc)
    raise_all([f for f in findings if not f.is_warning])
    return CheckedAction(action, doc, tuple(f for f in findings if f.is_warning))


def load_action(path: str | Path, *, lint: bool = True) -> Action:
    """Load, validate and (by default) lint an action file; warnings do not stop it.

    Raises:
        SpecError: its one error; :class:`secrun.exceptions.SpecErrors` when it has several.
    """
    if lint:
        return check_action_file(path).action
    return validate(load_file(path), Action)


__all__ = ("CheckedAction", "check_action_file", "load_action")
