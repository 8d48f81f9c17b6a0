"""The calls ``import secrun`` offers: an action file to its model, that to its machine, a run in a scene.

    import secrun

    action = secrun.load("put_on")               # a shipped action by name, or an action file's path
    machine = secrun.compile(action)             # the Moore machine: states, expected columns, outputs
    result = secrun.run("put_on", seed=3)        # in its default scene (or scene="my_scene.yaml")
    result.outcome.success, result.outcome.failure, result.sim_time

Each is the call the command line makes (``secrun ACTION.yaml [--scene]``), so both find the same errors.
MuJoCo is loaded by :func:`run` only.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

from secrun.exceptions import SecrunError
from secrun.fsm import Machine, compile_action
from secrun.paths import action_file, default_scene_path
from secrun.spec import Action, Scene, check_action_file, load_action, load_scene_for

if TYPE_CHECKING:
    from secrun.runs.action import RunResult

__all__ = ("compile", "load", "run")


def load(action: str | Path) -> Action:
    """Load, validate and lint an action file; warnings do not stop it.

    Args:
        action: the file's path, or the name of a shipped action (``"put_on"``).

    Raises:
        SpecError: its one located error; :class:`secrun.SpecErrors` when it has several.
    """
    return load_action(action_file(action))


def compile(action: Action | str | Path) -> Machine:
    """The Moore machine of an action: a loaded one, an action file, or a shipped action's name.

    Raises:
        SpecError: the file does not load (see :func:`load`).
        CompileError: the machine could not work.
    """
    if isinstance(action, Action):
        return compile_action(action)
    path = action_file(action)
    return compile_action(load_action(path), source=path)


def run(action: Action | str | Path, scene: Scene | str | Path | None = None, **options: Any) -> RunResult:
    """Build the scene, settle it and execute the action in it; a failed action is a result, not an error.

    Args:
        action: a loaded action, an action file, or a shipped action's name.
        scene: a loaded scene, a scene file, or None for the action file's default scene
            (``scenes/<stem>.yaml`` beside it).
        **options: ``seed``, ``retry``, ``faults`` (``["knock@S3:role=obj2"]``), ``listener``, ``hooks``,
            ``max_time``, as :func:`secrun.runs.action.run_in_scene` takes them.

    Returns:
        The :class:`RunResult`: ``outcome`` (success, or the failure with its diagnosis), timings, seed.

    Raises:
        SpecError, SceneError: the action or the scene does not load, or the scene cannot serve the action.
        FaultError: a fault that does not exist, or cannot act on this scene.
    """
    if isinstance(action, Action):
        model, doc, source = action, None, "<action>"
        if scene is None:
            raise SecrunError(
                f"run({model.name!r}): a loaded action has no file to find its default scene beside; "
                "pass scene=, or the action's file or name"
            )
    else:
        path = action_file(action)
        checked = check_action_file(path)
        model, doc, source = checked.action, checked.doc, str(path)
        scene = default_scene_path(path) if scene is None else scene
    if not isinstance(scene, Scene):
        scene = load_scene_for(scene, model, doc)
    from secrun.runs.action import run_in_scene  # MuJoCo, Pinocchio and mink: only for a run

    return run_in_scene(model, scene, machine=compile_action(model, source=source), **options)
