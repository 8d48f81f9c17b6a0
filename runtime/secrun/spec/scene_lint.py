"""A scene file checked without physics: its schema, the scene checks, and whether it can serve its action.

The action is the one the scene names, found beside the scene's folder (``scenes/../<action>.yaml``, the
layout of an action library), else in the project's own library (``actions/``, where a run looks for a
scene's action by default): when it is found, :func:`secrun.spec.binding.check_binding` says whether the
scene binds what the action needs, and once it does, :mod:`secrun.spec.inside_solid` whether a position of
the action would put the hand, a held tool's tip or what the hand carries inside a solid of this scene
(located at the position in the action file). What only the built scene shows (reach, names MuJoCo
already uses, the first column once it has settled) is checked when it is built
(:mod:`secrun.sim.scene_checks`).
"""

from __future__ import annotations

import os
from pathlib import Path

from secrun.exceptions import SecrunError, SpecError, raise_all
from secrun.paths import ACTIONS
from secrun.spec.action import Action
from secrun.spec.binding import check_binding
from secrun.spec.inside_solid import scene_problems
from secrun.spec.internal import internal_errors_located
from secrun.spec.scene import Scene
from secrun.spec.scene_checks import check_scene
from secrun.spec.source import Document, load_file
from secrun.spec.validate import problems_or_model, validate


def lint_scene(doc: Document) -> list[SpecError]:
    """Every problem of a loaded scene file, in file order: schema, scene checks, binding to its action."""
    result = problems_or_model(doc, Scene)
    if isinstance(result, list):
        return result
    scene = _from_file(result, doc)
    problems = check_scene(scene)
    problems += _against_its_action(scene, doc, solids=not problems)
    located = [p for p in problems if isinstance(p, SpecError)]
    return sorted(located, key=lambda e: (e.line, e.col, e.code))


def load_scene_for(
    path: str | Path, action: Action, action_doc: Document | None = None, robot: str | None = None
) -> Scene:
    """Load a scene file that must serve ``action``, checking all that needs no physics (positions inside
    a solid included, located in ``action_doc`` when it is given).

    Args:
        path: the scene file.
        action: the action it must serve.
        action_doc: the action's loaded file, so that messages can point into it.
        robot: run it by this robot instead of the one it names (``--robot``; None: its own).

    Raises:
        SpecError: the scene's one problem; :class:`secrun.exceptions.SpecErrors` for several (all located
            in the scene file); ``internal-error`` for an exception secrun did not mean (a bug).
    """
    with internal_errors_located(path):
        doc = load_file(path)
        scene = _from_file(validate(doc, Scene), doc).run_by(robot)
        problems = check_scene(scene) + check_binding(scene, action, action_doc)
        raise_all(problems or scene_problems(scene, action, action_doc))
    return scene


def _from_file(scene: Scene, doc: Document) -> Scene:
    scene._source = doc  # the scene's errors are located in its file
    return scene


def _against_its_action(scene: Scene, doc: Document, solids: bool) -> list[SecrunError]:
    """The binding checks against the scene's action, then (when it binds, and ``solids``: the scene's own
    checks passed) the positions that would lie inside a solid; ``unknown-action`` when the scene lies in an
    action library that does not have it (nor does the project's); nothing to check against otherwise.

    An action file that does not load is left to its own lint: its problems are not the scene's.
    """
    folder = Path(os.path.normpath(Path(doc.path).parent / os.pardir))
    name = f"{scene.action}.yaml"
    path = next((p for p in (folder / name, ACTIONS / name) if p.is_file()), None)
    if path is None:
        known = sorted(p.stem for p in folder.glob("*.yaml"))
        if not known:
            return []
        return [
            scene.error(
                ("action",),
                "unknown-action",
                f"action: no action file {name} in {folder}; actions there: {', '.join(known)}",
            )
        ]
    try:
        action_doc = load_file(path)
    except SpecError:
        return []
    action = problems_or_model(action_doc, Action)
    if isinstance(action, list):
        return []
    binding = check_binding(scene, action, action_doc)
    return binding if binding or not solids else scene_problems(scene, action, action_doc)


__all__ = ("lint_scene", "load_scene_for")
