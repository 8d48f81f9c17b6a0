"""Positions that would put the hand, a held tool's tip or what the hand carries inside a solid.

A position is resolved from where the objects stand, so whether it lies inside a solid depends on the scene
as much as on the action: ``{at: obj1, height: -0.02}`` dips a spoon 2 cm into soup filling two thirds of a
bowl, and into the bowl's floor when the soup is 1 cm deep. Such a move cannot arrive: it pushes against
the solid until something gives, and the run then fails on whatever relation that disturbs, far from the
cause. So it is refused before the run: ``inside-solid``, located at the position in the action file when
the action's file is known (else at the scene's object), by ``secrun lint`` of the scene or task, before a
run of the scene file, and when a run builds a randomised variant or a scene built in code.

What is judged, and against what, is :mod:`secrun.spec.working_points`'s walk; the solids are those of
:mod:`secrun.spec.solids` (content is none, a cuttable object is one: objects are rigid, and pressing into
one is an ``exert``'s job, which names no position).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from secrun.exceptions import SecrunError, SpecError
from secrun.spec.action import Action
from secrun.spec.layout import (
    TABLE_TOP_Z,
    Placement,
    draw,
    draw_goal,
    draw_task,
    rest_heights,
    scaled,
    task_rest_heights,
)
from secrun.spec.robot import load_robot
from secrun.spec.scene import ObjectShape, ObjectSpec, Scene
from secrun.spec.solids import Depth, Piece, deepest
from secrun.spec.source import Document, KeyPath, load_file
from secrun.spec.stage import at_home
from secrun.spec.targets import MoveTarget
from secrun.spec.task import Task
from secrun.spec.vocabulary import Role
from secrun.spec.working_points import PADS, Body, Reach, Stage, Standing, walk

CODE = "inside-solid"


@dataclass(frozen=True)
class Finding:
    """A move whose target puts something inside a solid.

    Attributes:
        reach: the move, its position and what the hand brings there. body: what would be inside.
        depth: how deep, and in what. point: the deepest point, world [m].
    """

    reach: Reach
    body: Body
    depth: Depth
    point: np.ndarray

    @property
    def target(self) -> MoveTarget:
        return self.reach.target


def findings(action: Action, stage: Stage) -> list[Finding]:
    """Every position of ``action`` that would put something inside a solid in ``stage``, the first move
    to each (a named position is reported once); the stage is left as the action leaves it."""
    out: dict[object, Finding] = {}
    for reach in walk(action, stage):
        key = reach.target.name or reach.target.path
        if key in out:
            continue
        for body in reach.bodies:  # the working point first: what the position itself names
            worst: Finding | None = None
            for point, depth in deepest(body.points, list(body.pieces)):
                if body.sideways and depth.up <= depth.side:
                    continue  # pressed down on what is under it, which the pads may be
                if worst is None or depth.depth > worst.depth.depth:
                    worst = Finding(reach, body, depth, point)
            if worst is not None:
                out[key] = worst
                break
    return list(out.values())


def scene_stage(scene: Scene, placements: dict[Role, Placement], goal: np.ndarray | None) -> Stage:
    """The stage of a scene whose objects stand at ``placements`` (its layout: nominal, or a run's
    variant), with the goal at ``goal``.

    Raises:
        SpecError: ``cover-too-small`` (a cover that cannot stand over what it rests on).
    """
    bound = scene.objects.bound()
    sizes = {role: scaled(spec, placements.get(role)) for role, spec in bound.items()}
    rests = rest_heights(scene, sizes, placements)
    names = {role: spec.name for role, spec in bound.items()}
    objects: dict[str, Standing] = {}
    for role, spec in bound.items():
        below = spec.pose.rests_on if spec.pose is not None else None
        at = placements.get(role)
        objects[spec.name] = _standing(
            spec,
            sizes[role],
            at if role in rests else None,
            rests.get(role),
            names.get(below) if below is not None else None,
            names.get(spec.inside) if spec.inside is not None else None,
        )
    tool = bound.get(Role.TOOL)
    robot = load_robot(scene.robot.name)
    xy = (float(goal[0]), float(goal[1])) if goal is not None else None
    stage = Stage(objects, names, robot, at_home(robot), xy)
    _hold(stage, tool)
    return stage


def task_problems(
    task: Task, actions: Sequence[Action], placements: dict[str, Placement] | None = None
) -> list[SecrunError]:
    """The ``inside-solid`` findings of a task's steps, each located at its step in the task file (the
    message names the position's line in the action file), the objects standing where the task's layout
    puts them (``placements``: a run's variant; None: nominal), then where each step leaves them."""
    specs = {name: task.object_spec(name) for name in task.names()}
    drawn = placements if placements is not None else draw_task(task, specs, None)
    sizes = {name: scaled(spec, drawn.get(name)) for name, spec in specs.items()}
    try:
        rests = task_rest_heights(task, specs, sizes, drawn)
    except SpecError:
        return []  # a cover that cannot stand over its object: the world's build says so
    entries = task.scene.objects
    objects = {
        name: _standing(
            spec,
            sizes[name],
            drawn.get(name),
            rests.get(name),
            entries[name].pose.rests_on if name in entries and entries[name].pose is not None else None,
            entries[name].inside if name in entries else None,
        )
        for name, spec in specs.items()
    }
    robot = load_robot(task.scene.robot.name)
    stage = Stage(objects, {}, robot, at_home(robot))
    held = task.held()
    _hold(stage, specs[held] if held is not None else None)
    out: list[SecrunError] = []
    for i, (step, action) in enumerate(zip(task.steps, actions, strict=True)):
        bound = {role: name for role, name in step.roles().items() if action.roles.used(role)}
        stage = Stage(objects, bound, robot, stage.hand, step.goal)
        found = findings(action, stage)
        doc = _action_doc(step.action, task) if found else None
        for finding in found:
            where = "as the task's objects stand by then"
            if doc is not None:
                mark = doc.locate(position_path(finding.target), key=finding.target.name is not None)
                where += f" (the position is at {doc.path}:{mark.line}:{mark.col})"
            message = f"steps[{i}] ({action.name}): {explain(finding, stage, where, in_task=True)}"
            out.append(task.error(("steps", i, "action"), CODE, message))
    return out


def _action_doc(name: str, task: Task) -> Document | None:
    """The file of a step's action, to point into (None: no file to read)."""
    # Imported here: the task lint, which finds the file, imports this module.
    from secrun.spec.task_lint import action_path

    if task.source is None:
        return None
    try:
        return load_file(action_path(name, task.source.path))
    except (SpecError, OSError):
        return None


def scene_problems(scene: Scene, action: Action, action_doc: Document | None) -> list[SecrunError]:
    """The ``inside-solid`` findings of ``action`` in the scene file's nominal layout, located at the
    position in ``action_doc`` (None: at the scene's object); none when the layout cannot be drawn (the
    scene's own checks say why)."""
    try:
        stage = scene_stage(scene, draw(scene, None), draw_goal(scene, None))
    except SpecError:
        return []
    where = f"in the scene {scene.source.path}" if scene.source is not None else "in this scene"
    return [locate(f, scene, stage, where, action_doc) for f in findings(action, stage)]


def locate(
    finding: Finding,
    scene: Scene,
    stage: Stage,
    where: str,
    action_doc: Document | None,
    blame: KeyPath | None = None,
) -> SecrunError:
    """The finding as a located error: at the position in ``action_doc`` when given, else at ``blame``
    in the scene file (default: the object it would be inside, or the position's anchor)."""
    message = explain(finding, stage, where)
    if action_doc is not None:
        return action_doc.error(
            position_path(finding.target), CODE, message, key=finding.target.name is not None
        )
    if blame is None:
        blame = ("objects", owner_role(finding, stage).value)
    return scene.error(blame, CODE, message)


def position_path(target: MoveTarget) -> KeyPath:
    """Where a move's position is written: ``positions.NAME``, or the move's own inline position."""
    if target.name is not None:
        return ("positions", target.name)
    return (*target.path, "move", "to")


def owner_role(finding: Finding, stage: Stage) -> Role:
    """The role of the object the finding's point would be inside, else of the position's anchor (the
    place, for the table top)."""
    by_name = {name: role for role, name in stage.bound.items()}
    for name in (finding.depth.piece.owner, finding.reach.anchor):
        if name in by_name:
            return by_name[name]
    return Role.PLACE


def explain(finding: Finding, stage: Stage, where: str, in_task: bool = False) -> str:
    """The finding in one sentence: the position, what would be inside what, how deep, and the fix
    (``in_task``: a task's, whose objects are keyed by name under ``scene.objects``)."""
    target, depth = finding.target, finding.depth
    position = target.position
    assert position is not None
    inside, top = _piece(depth.piece, stage), _piece(depth.top, stage)
    if depth.side < depth.up:
        where_in = f"{_length(depth.side)} inside {inside}"
    elif top == TABLE:
        where_in = f"{_length(depth.up)} below the table top"
    elif inside == top:
        where_in = f"{_length(depth.up)} deep inside {inside}"
    else:
        where_in = f"{_length(depth.up)} below the top of {top}, inside {inside}"
    height = math.ceil(round((position.height + depth.up) * 1000, 6)) / 1000
    raised = f"height: {height:g}"
    if position.offset[2]:
        raised += f", or offset z: {math.ceil(round((position.offset[2] + depth.up) * 1000, 6)) / 1000:g}"
    fix = f"raise the position by {_length(depth.up)} or more ({raised})"
    if depth.side < depth.up:
        fix = f"move it {_length(depth.side)} sideways out of {inside}, or {fix}"
        if finding.body.label == PADS:
            fix = f"open the hand to a width that keeps the pads off it, {fix}"
        fit = _misfit(finding, stage)
        fix = fit if fit is not None else fix
    liquid = _liquid(finding, stage, in_task)
    if liquid:
        fix += f", or {liquid[1]}"
    offset = f", offset {list(position.offset)}" if any(position.offset) else ""
    note = liquid[0] if liquid else ""
    if target.name is not None:
        head = f"{target.name} ({target.where}, {position.describe()}{offset})"
    else:
        head = f"the position {target.label} of {target.where}" + (f" ({offset[2:]})" if offset else "")
    body = finding.body.label
    return f"{head}: {where}, {body} would be {where_in} (at z {finding.point[2]:.3f} m){note}; {fix}"


def _misfit(finding: Finding, stage: Stage) -> str | None:
    """What an object carried ``inside`` a container whose wall it would stand in should know: it is wider
    than the opening (None for any other finding)."""
    carried, anchor = finding.body.carried, finding.reach.anchor
    position = finding.target.position
    piece = finding.depth.piece
    if carried is None or anchor is None or position is None or position.relation != "inside":
        return None
    if (piece.owner, piece.name) != (anchor, "wall"):
        return None
    held, box = stage.objects[carried], stage.objects[anchor]
    wide = " by ".join(_length(2 * float(h)) for h in held.half[:2])
    opening = " by ".join(_length(2 * (float(h) - box.spec.wall)) for h in box.half[:2])
    return (
        f"{_named(carried, stage)} ({wide}) does not fit the opening of {_named(anchor, stage)} ({opening}): "
        "put in a narrower object, or use a wider box"
    )


def _liquid(finding: Finding, stage: Stage, in_task: bool) -> tuple[str, str] | None:
    """A dip into content that reaches through it: how deep the content is, and the other fix (fill it
    deeper); None for any other finding."""
    anchor = finding.reach.anchor
    obj = stage.objects.get(anchor) if anchor is not None else None
    position = finding.target.position
    if anchor is None or obj is None or obj.inside is None or position is None or position.height >= 0:
        return None
    container = stage.objects[obj.inside]
    deep = obj.spec.fill * (container.size[1] - container.spec.wall)
    role = next((r.value for r, n in stage.bound.items() if n == anchor), None)
    key = f"scene.objects.{anchor}.fill" if in_task else f"objects.{role}.fill"
    below = _length(-position.height)
    note = f": {_named(anchor, stage)} is {_length(deep)} deep, the position {below} below its surface"
    return note, f"fill {container.spec.name} deeper ({key})"


#: How the table top is named.
TABLE = "the table top"


def _piece(piece: Piece, stage: Stage) -> str:
    """``the floor of bowl (obj2)``, ``cube (obj1)``, ``the table top``."""
    if piece.form == "below":
        return TABLE
    owner = _named(piece.owner, stage)
    return f"the {piece.name} of {owner}" if piece.name else owner


def _named(name: str | None, stage: Stage) -> str:
    """``bowl (obj2)``: an object and the role it plays here."""
    role = next((r.value for r, n in stage.bound.items() if n == name), None)
    return f"{name} ({role})" if role is not None else str(name)


def _length(metres: float) -> str:
    """``6 mm``, ``2.5 cm``."""
    return f"{metres * 1000:.0f} mm" if metres < 0.01 else f"{metres * 100:.1f} cm"


def _standing(
    spec: ObjectSpec,
    size: tuple[float, ...],
    at: Placement | None,
    bottom: float | None,
    on: str | None,
    inside: str | None,
) -> Standing:
    obj = Standing(spec, size, on=on, inside=inside)
    if spec.shape is ObjectShape.TABLE:
        obj.bottom = TABLE_TOP_Z
    elif at is not None and bottom is not None and not spec.held:
        obj.x, obj.y, obj.yaw, obj.bottom = at.x, at.y, at.yaw, bottom
    return obj


def _hold(stage: Stage, tool: ObjectSpec | None) -> None:
    """The hand holds ``tool`` when it is a held tool (its tip is then the working point); a tool that is
    neither the hand nor held is not foreseen (the walk judges nothing)."""
    if tool is None or tool.shape is ObjectShape.HAND:
        return
    if not tool.held:
        stage.hand.lost = True
        return
    stage.hand.tool = tool.name


__all__ = (
    "CODE",
    "Finding",
    "explain",
    "findings",
    "locate",
    "owner_role",
    "position_path",
    "scene_problems",
    "scene_stage",
    "task_problems",
)
