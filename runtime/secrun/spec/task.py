"""The task file: a sequence of actions run one after another in one scene, roles re-bound per step.

A task names its objects once, keyed by name, and binds each step's roles to them::

    name: tidy_up
    scene:
      objects:                                # the hand and the table are always there: `hand`, `table`
        cup:    {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.5, -0.12]}, capabilities: [graspable]}
        bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
      randomize: {cup: {x: [-0.02, 0.02]}}    # by object name, as a scene's by role
    steps:
      - {action: put_on, bind: {tool: hand, obj1: cup, obj2: bucket, place: table}}
      - {action: take_down, bind: {tool: hand, obj1: cup, obj2: bucket, place: table}, goal: [0.5, -0.14]}

An object is a scene file's object (:class:`secrun.spec.scene.ObjectSpec`, every key but ``name``, which is
its key), except that ``rests_on`` and ``in`` name an object instead of a role. The checks of the file
alone are :func:`check_task`'s; whether the steps can follow one another is :mod:`secrun.spec.task_lint`'s.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Annotated, Any, ClassVar

from pydantic import Field, create_model

from secrun.exceptions import SecrunError, raise_all
from secrun.spec.base import FileModel, Model
from secrun.spec.scene import (
    _NAME,
    BUILTIN_SHAPES,
    SIZE_VALUES,
    SIZE_WORDS,
    Camera,
    Coordinate,
    ObjectShape,
    ObjectSpec,
    Pose,
    RobotBase,
    Variation,
)
from secrun.spec.scene_checks import HELD_SHAPES, check_held_tool, check_robot
from secrun.spec.source import Document, KeyPath, load_file
from secrun.spec.validate import validate
from secrun.spec.vocabulary import Role

#: The names the robot's own hand and the table go by in every task (they need no entry).
HAND, TABLE = "hand", "table"
BUILTIN_OBJECTS: dict[str, ObjectShape] = {HAND: ObjectShape.HAND, TABLE: ObjectShape.TABLE}


#: An object's name in a task file.
Name = Annotated[str, Field(pattern=_NAME)]


class TaskPose(Model):
    """Where an object stands, as in a scene, but ``rests_on`` names the object below."""

    pos: tuple[Coordinate, Coordinate] = Pose.model_fields["pos"]  # type: ignore[assignment]
    yaw: float = Pose.model_fields["yaw"]  # type: ignore[assignment]
    rests_on: str | None = Field(
        None,
        pattern=_NAME,
        description="rests on top of this object (inside a container or open box: on its floor; a cover: "
        "stands over it on the table)",
    )


def _object_fields() -> dict[str, Any]:
    """A scene object's fields, in their order, with ``pose`` and ``in`` naming objects and no ``name``."""
    fields: dict[str, Any] = {}
    for name, info in ObjectSpec.model_fields.items():
        if name == "name":
            continue
        if name == "pose":
            fields[name] = (TaskPose | None, Field(None, description="where it stands"))
        elif name == "inside":
            fields[name] = (
                str | None,
                Field(None, alias="in", pattern=_NAME, description="content: the container it fills"),
            )
        else:
            fields[name] = (info.annotation, copy.copy(info))
    return fields


#: An object of a task: a scene object without ``name`` (its key names it).
TaskObject = create_model(  # type: ignore[call-overload]
    "TaskObject", __base__=Model, __doc__="A real object of the task, keyed by its name.", **_object_fields()
)


class TaskScene(Model):
    """The one scene of a task: its objects by name, the camera, the robot and randomisation by name."""

    objects: dict[Name, TaskObject] = Field(  # type: ignore[valid-type]
        description="by name (lower_snake_case); the hand and the table are always there, as `hand` and "
        "`table`"
    )
    camera: Camera | None = None
    robot: RobotBase = RobotBase()
    randomize: dict[Name, Variation] = Field(
        default_factory=dict, description="uniform ranges by object name, as a scene's by role"
    )


class Binding(Model):
    """The object each role of a step's action is bound to (`hand`, `table` or an object's key)."""

    tool: Name | None = None
    obj1: Name | None = None
    obj2: Name | None = None
    place: Name | None = None


class Step(Model):
    """One action of the task and the objects that play its roles."""

    action: str = Field(min_length=1, description="a shipped action's name, or an action file's path")
    bind: Binding = Field(description="role -> object name; a role the action leaves unused takes none")
    goal: tuple[Coordinate, Coordinate] | None = Field(
        None, description="the goal point on the place for this step, world x, y [m]"
    )

    def roles(self) -> dict[Role, str]:
        """The bound roles and their objects, in role order."""
        return {role: name for role in Role if (name := getattr(self.bind, role.value)) is not None}


class Task(FileModel):
    """A task file: one scene and the steps run in it, in order."""

    name: str = Field(pattern=_NAME, description="the task's name (its file stem)")
    description: str = Field("", description="what the task does, in plain words")
    scene: TaskScene
    steps: tuple[Step, ...] = Field(description="the actions, in the order they run (at least one)")

    noun: ClassVar[str] = "task"

    def run_by(self, robot: str | None) -> Task:
        """The task with ``robot`` in place of the robot its scene names (``--robot``; None: as it is); the
        loaded file is kept, for located errors."""
        if robot is None or robot == self.scene.robot.name:
            return self
        scene = self.scene.model_copy(update={"robot": self.scene.robot.model_copy(update={"name": robot})})
        out = self.model_copy(update={"scene": scene})
        out._source = self._source
        return out

    def names(self) -> list[str]:
        """Every object of the task: the hand, the table, then the file's objects in file order."""
        return [HAND, TABLE, *self.scene.objects]

    def held(self) -> str | None:
        """The object the hand holds from the start and through every step (the first ``held``), if any."""
        return next((name for name, obj in self.scene.objects.items() if obj.held), None)

    def object_spec(self, name: str) -> ObjectSpec:
        """The scene-file object of ``name`` (``rests_on`` and ``in`` left out: they name objects here)."""
        if name in BUILTIN_OBJECTS:
            return ObjectSpec(name=name, shape=BUILTIN_OBJECTS[name])
        entry = self.scene.objects[name]
        values = {k: getattr(entry, k) for k in type(entry).model_fields if k not in ("pose", "inside")}
        pose = entry.pose
        return ObjectSpec.model_construct(
            name=name,
            pose=Pose(pos=pose.pos, yaw=pose.yaw) if pose is not None else None,
            inside=None,
            **values,
        )


def check_task(task: Task) -> list[SecrunError]:
    """What the schema cannot say: names, sizes per shape, poses, ``rests_on`` / ``in`` references, ranges."""
    out: list[SecrunError] = check_robot(task, ("scene", "robot"), task.scene.robot)
    if not task.steps:
        out.append(task.error(("steps",), "bad-length", "steps: a task has at least one step"))
    objects = task.scene.objects
    for name, obj in objects.items():
        at: KeyPath = ("scene", "objects", name)
        out += _check_object(task, name, obj, at)
    for name in task.scene.randomize:
        at = ("scene", "randomize", name)
        if name not in objects:
            why = "is built in and has no pose of its own" if name in BUILTIN_OBJECTS else "is no object"
            out.append(task.error(at, "not-randomisable", f"randomize.{name}: {name} {why}", key=True))
        elif objects[name].shape is ObjectShape.CONTENT:
            out.append(
                task.error(at, "not-randomisable", f"randomize.{name}: content moves with its container")
            )
        elif objects[name].held:
            out.append(
                task.error(
                    at, "not-randomisable", f"randomize.{name}: a held tool is in the hand, with no pose"
                )
            )
        for key in ("x", "y", "yaw", "size"):
            bounds = getattr(task.scene.randomize[name], key)
            if bounds is not None and bounds[0] > bounds[1]:
                out.append(
                    task.error(
                        (*at, key),
                        "bad-range",
                        f"randomize.{name}.{key}: [{bounds[0]}, {bounds[1]}] has low > high",
                    )
                )
    return sorted(out, key=lambda e: (getattr(e, "line", 0), getattr(e, "col", 0)))


def _check_object(task: Task, name: str, obj: Any, at: KeyPath) -> list[SecrunError]:
    out: list[SecrunError] = []
    objects = task.scene.objects
    where = f"objects.{name}"
    if name in BUILTIN_OBJECTS or obj.shape in BUILTIN_SHAPES:
        out.append(
            task.error(
                at,
                "reserved-name" if name in BUILTIN_OBJECTS else "bad-shape",
                f"{where}: the hand and the table are in every task, as `hand` and `table`; list only the "
                "other objects",
                key=True,
            )
        )
        return out
    if obj.held:
        out += _check_held(task, name, obj, at)
        if obj.shape not in HELD_SHAPES:
            return out
    if obj.shape is ObjectShape.CONTENT:
        container = objects.get(obj.inside) if obj.inside else None
        if obj.inside is None:
            out.append(task.error(at, "missing-key", f"{where}: content needs 'in': the container it fills"))
        elif container is None or container.shape is not ObjectShape.CONTAINER:
            what = "is no object" if container is None else f"is a {container.shape.value}"
            out.append(
                task.error(
                    (*at, "in"),
                    "bad-container",
                    f"{where}.in: {obj.inside} {what}; content fills a container",
                )
            )
        if obj.size is not None or obj.pose is not None:
            out.append(task.error(at, "not-applicable", f"{where}: content takes no size or pose", key=True))
        return out
    if obj.inside is not None:
        out.append(task.error((*at, "in"), "not-applicable", f"{where}.in: only content lies in a container"))
    if obj.size is None:
        out.append(
            task.error(at, "missing-key", f"{where}: a {obj.shape.value} needs size {SIZE_WORDS[obj.shape]}")
        )
    elif len(obj.size) != SIZE_VALUES[obj.shape]:
        out.append(
            task.error(
                (*at, "size"),
                "bad-length",
                f"{where}.size: a {obj.shape.value} takes {SIZE_VALUES[obj.shape]} value(s) "
                f"{SIZE_WORDS[obj.shape]}, got {len(obj.size)}",
            )
        )
    if obj.held:
        return out
    if obj.pose is None:
        out.append(task.error(at, "missing-key", f"{where}: required key 'pose' is missing"))
    elif obj.pose.rests_on is not None:
        below = objects.get(obj.pose.rests_on)
        path = (*at, "pose", "rests_on")
        if obj.pose.rests_on == name:
            out.append(
                task.error(path, "bad-value", f"{where}.pose.rests_on: an object cannot rest on itself")
            )
        elif below is None or below.shape is ObjectShape.CONTENT or below.held:
            what = "is no object with a top" if below is None else "is held" if below.held else "is content"
            out.append(task.error(path, "bad-support", f"{where}.pose.rests_on: {obj.pose.rests_on} {what}"))
        elif below.pose is not None and below.pose.rests_on is not None:
            out.append(
                task.error(
                    path,
                    "bad-support",
                    f"{where}.pose.rests_on: {obj.pose.rests_on} itself rests on "
                    "another object; stack at most two high",
                )
            )
    return out


def _check_held(task: Task, name: str, obj: Any, at: KeyPath) -> list[SecrunError]:
    """A held tool: the only one, and as a scene's (a box or cylinder, with no pose)."""
    out = check_held_tool(task, at, f"objects.{name}", obj)
    first = task.held()
    if first != name:
        out.append(
            task.error(
                (*at, "held"),
                "second-held-tool",
                f"objects.{name}.held: the one hand already holds {first} for the whole task; hold one tool",
            )
        )
    return out


def load_task_file(path: str | Path) -> Task:
    """Load and validate a task file, with the checks of :func:`check_task` (not the steps' lint).

    Raises:
        SpecError: the one problem found, located (``file:line:col: code: message``);
            :class:`secrun.exceptions.SpecErrors` for several.
    """
    return task_of(load_file(path))


def task_of(doc: Document) -> Task:
    """The task of a loaded file, checked (:func:`load_task_file` of a document)."""
    task = validate(doc, Task)
    task._source = doc
    raise_all(check_task(task))
    return task


__all__ = (
    "BUILTIN_OBJECTS",
    "Binding",
    "HAND",
    "TABLE",
    "Step",
    "Task",
    "TaskObject",
    "TaskPose",
    "TaskScene",
    "check_task",
    "load_task_file",
    "task_of",
)
