"""The scene files a task is seen as: its world's (no role bound) and each step's (the step's roles bound to
the task's objects), so that the scene checks and the world builder of single actions serve tasks unchanged;
each locates its problems in the task file (the world's in its ``scene``, a step's at the step).
"""

from __future__ import annotations

from secrun.exceptions import SecrunError
from secrun.spec.scene import Objects, Randomize, Scene
from secrun.spec.source import Document, KeyPath
from secrun.spec.task import Task
from secrun.spec.vocabulary import Role

__all__ = ("step_scene", "world_scene")


class _StepSource:
    """Where a step's scene locates its problems: in the task file, at the step's binding."""

    def __init__(self, doc: Document, index: int, action: str) -> None:
        self.doc, self.index, self.action = doc, index, action

    def error(self, path: KeyPath, code: str, message: str, *, key: bool = False) -> SecrunError:
        step: KeyPath = ("steps", self.index)
        if path[:1] == ("objects",):
            step = (*step, "bind", *path[1:2])
        elif path[:1] == ("goal",):
            step = (*step, "goal")
        return self.doc.error(step, code, f"steps[{self.index}] ({self.action}): {message}", key=key)


class _SceneSource:
    """Where the task's world locates its problems: in the task file's ``scene``; the held tool's, which
    the world's checks name as the tool's (``objects.tool``), at its object."""

    def __init__(self, doc: Document, held: str | None) -> None:
        self.doc, self.held = doc, held

    def error(self, path: KeyPath, code: str, message: str, *, key: bool = False) -> SecrunError:
        if self.held is not None and path[:2] == ("objects", Role.TOOL.value):
            path = ("objects", self.held, *path[2:])
            message = message.replace(f"objects.{Role.TOOL.value}", f"objects.{self.held}", 1)
        return self.doc.error(("scene", *path), code, message, key=key)


def world_scene(task: Task) -> Scene:
    """The task's scene as a scene file's model with no role bound: its camera and robot, for building
    the world; problems found in it are located in the task file's ``scene``."""
    scene = Scene.model_construct(
        action=task.name,
        description=task.description,
        objects=Objects.model_construct(tool=None, obj1=None, obj2=None, place=None),
        goal=None,
        camera=task.scene.camera,
        robot=task.scene.robot,
        randomize=Randomize(),
    )
    if task.source is not None:
        scene._source = _SceneSource(task.source, task.held())  # type: ignore[assignment]
    return scene


def step_scene(task: Task, index: int, action: str) -> Scene:
    """The scene step ``index`` sees: its roles bound to the task's objects, its goal, the task's camera and
    robot; problems found in it are located at the step in the task file.

    Args:
        task: the task. index: the step (0-based). action: the name of the action the step runs.
    """
    step = task.steps[index]
    known = set(task.names())
    bound = {role.value: task.object_spec(name) for role, name in step.roles().items() if name in known}
    scene = Scene.model_construct(
        action=action,
        description="",
        objects=Objects.model_construct(**{r.value: bound.get(r.value) for r in Role}),
        goal=step.goal,
        camera=task.scene.camera,
        robot=task.scene.robot,
        randomize=Randomize(),
    )
    if task.source is not None:
        scene._source = _StepSource(task.source, index, action)  # type: ignore[assignment]
    return scene
