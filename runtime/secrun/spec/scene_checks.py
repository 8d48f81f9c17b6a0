"""Scene checks: what a scene file's schema cannot say, each problem located in the file.

Sizes with the number of values their shape takes, poses only where an object has one, the roles the hand,
the table and a held tool may play, and the objects ``rests_on``, ``in`` and ``held`` refer to; randomize
entries only for objects with a pose of their own, and ranges with low <= high. The models are
:mod:`secrun.spec.scene`'s; :func:`secrun.spec.scene.load_scene_file` runs these checks on every file.
"""

from __future__ import annotations

from typing import Any

from secrun.exceptions import SecrunError
from secrun.spec.base import FileModel
from secrun.spec.robot import robot_names
from secrun.spec.scene import (
    BUILTIN_SHAPES,
    MIN_LENGTH,
    OPEN_SHAPES,
    SIZE_VALUES,
    SIZE_WORDS,
    ObjectShape,
    ObjectSpec,
    RobotBase,
    Scene,
)
from secrun.spec.source import KeyPath, dotted
from secrun.spec.vocabulary import Role

#: The shapes a held tool may have (the pads grip it by two sides, upright).
HELD_SHAPES = (ObjectShape.BOX, ObjectShape.CYLINDER)


def check_robot(file: FileModel, at: KeyPath, robot: RobotBase) -> list[SecrunError]:
    """The robot a scene (or a task's scene) names at ``at`` is one of ``robots/``."""
    known = robot_names()
    if robot.name in known:
        return []
    return [
        file.error(
            (*at, "name"),
            "unknown-robot",
            f"{dotted((*at, 'name'))}: no robot named {robot.name!r} (robots: {', '.join(known) or 'none'})",
        )
    ]


def check_scene(scene: Scene) -> list[SecrunError]:
    """What the schema cannot say: the robot, sizes per shape, poses, ``rests_on`` / ``in`` / ``held``
    references."""
    out: list[SecrunError] = check_robot(scene, ("robot",), scene.robot)
    bound = scene.objects.bound()
    names: dict[str, Role] = {}
    for role, spec in bound.items():
        at = ("objects", role.value)
        if spec.name in names:
            out.append(
                scene.error(
                    (*at, "name"),
                    "duplicate-name",
                    f"{role.value} and {names[spec.name].value} are both named {spec.name!r}",
                )
            )
        names.setdefault(spec.name, role)
        out += _check_object(scene, role, spec, at, bound)
    for role in bound:
        variation = scene.randomize.of(role.value)
        spec = bound[role]
        if variation is not None and (spec.shape in BUILTIN_SHAPES or spec.held):
            out.append(
                scene.error(
                    ("randomize", role.value),
                    "not-randomisable",
                    f"randomize.{role.value}: {spec.name} ({'held' if spec.held else spec.shape.value}) "
                    "has no pose of its own to vary",
                )
            )
    for role in Role:
        if scene.randomize.of(role.value) is not None and role not in bound:
            out.append(
                scene.error(
                    ("randomize", role.value),
                    "unbound-role",
                    f"randomize.{role.value}: no object is bound to {role.value}",
                    key=True,
                )
            )
    if scene.randomize.goal is not None and scene.goal is None:
        out.append(
            scene.error(("randomize", "goal"), "no-goal", "randomize.goal: the scene has no goal", key=True)
        )
    out += _check_ranges(scene)
    return sorted(out, key=lambda e: (getattr(e, "line", 0), getattr(e, "col", 0)))


def _check_object(
    scene: Scene, role: Role, spec: ObjectSpec, at: KeyPath, bound: dict[Role, ObjectSpec]
) -> list[SecrunError]:
    out: list[SecrunError] = []
    where = dotted(at)
    shape = spec.shape
    if shape in BUILTIN_SHAPES or shape is ObjectShape.CONTENT:
        for key in ("size", "pose"):
            if getattr(spec, key) is not None:
                out.append(
                    scene.error(
                        (*at, key),
                        "not-applicable",
                        f"{where}.{key}: a {shape.value} takes no {key}",
                        key=True,
                    )
                )
    else:
        expected = SIZE_VALUES[shape]
        if spec.size is None:
            out.append(
                scene.error(at, "missing-key", f"{where}: a {shape.value} needs size {SIZE_WORDS[shape]}")
            )
        elif len(spec.size) != expected:
            out.append(
                scene.error(
                    (*at, "size"),
                    "bad-length",
                    f"{where}.size: a {shape.value} takes {expected} value(s) "
                    f"{SIZE_WORDS[shape]}, got {len(spec.size)}",
                )
            )
        if spec.pose is None and not spec.held:
            out.append(
                scene.error(
                    at,
                    "missing-key",
                    f"{where}: required key 'pose' is missing "
                    "(only the hand, the table, content and a held tool have none)",
                )
            )
    if shape is ObjectShape.HAND and role is not Role.TOOL:
        out.append(scene.error((*at, "shape"), "bad-role", f"{where}: the hand can only play the tool"))
    if shape is ObjectShape.TABLE and role is not Role.PLACE:
        out.append(scene.error((*at, "shape"), "bad-role", f"{where}: the table can only play the place"))
    if spec.held:
        if role is not Role.TOOL:
            out.append(
                scene.error((*at, "held"), "bad-role", f"{where}.held: only the tool can start in the hand")
            )
        out += check_held_tool(scene, at, where, spec)
    if shape is ObjectShape.CONTENT:
        container = bound.get(spec.inside) if spec.inside else None
        if spec.inside is None:
            out.append(
                scene.error(at, "missing-key", f"{where}: content needs 'in': the container role it fills")
            )
        elif container is None or container.shape is not ObjectShape.CONTAINER:
            what = "is unbound" if container is None else f"is a {container.shape.value}"
            out.append(
                scene.error(
                    (*at, "in"),
                    "bad-container",
                    f"{where}.in: {spec.inside.value} {what}; content fills a container",
                )
            )
    elif spec.inside is not None:
        out.append(
            scene.error(
                (*at, "in"), "not-applicable", f"{where}.in: only content lies in a container", key=True
            )
        )
    if spec.pose is not None and spec.pose.rests_on is not None:
        below = bound.get(spec.pose.rests_on)
        if spec.pose.rests_on is role:
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-value",
                    f"{where}.pose.rests_on: an object cannot rest on itself",
                )
            )
        elif (
            below is None or below.shape in BUILTIN_SHAPES or below.shape is ObjectShape.CONTENT or below.held
        ):
            what = "is unbound" if below is None else f"is {below.name}, which has no top to rest on"
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-support",
                    f"{where}.pose.rests_on: {spec.pose.rests_on.value} {what}",
                )
            )
        elif below.pose is not None and below.pose.rests_on is not None:
            out.append(
                scene.error(
                    (*at, "pose", "rests_on"),
                    "bad-support",
                    f"{where}.pose.rests_on: {spec.pose.rests_on.value} itself rests on another object; "
                    "stack at most two high",
                )
            )
    if spec.size and len(spec.size) == SIZE_VALUES.get(spec.shape):
        out += _check_shell(scene, spec, at, where)
    return out


def check_held_tool(source: Any, at: KeyPath, where: str, spec: Any) -> list[SecrunError]:
    """A held tool (a scene's, or a task's object) is a box or cylinder the pads grip, and has no pose.

    Args:
        source: what locates the problems (a Scene, a Task: ``error(path, code, message, key=)``).
        at: the object's key path. where: its name in messages (``objects.tool``). spec: the object.
    """
    out: list[SecrunError] = []
    if spec.shape not in HELD_SHAPES:
        out.append(
            source.error(
                (*at, "shape"),
                "bad-shape",
                f"{where}: a held tool is a box or cylinder the pads grip, not a {spec.shape.value}",
            )
        )
    if spec.pose is not None:
        out.append(
            source.error(
                (*at, "pose"),
                "not-applicable",
                f"{where}.pose: a held tool starts in the hand; it has no pose",
                key=True,
            )
        )
    return out


def _check_shell(scene: Scene, spec: ObjectSpec, at: KeyPath, where: str) -> list[SecrunError]:
    """Walls and floor that leave an inside: thinner than half the width, the floor lower than the rim."""
    assert spec.size is not None
    out: list[SecrunError] = []
    if spec.shape in (ObjectShape.COVER, ObjectShape.CONTAINER, ObjectShape.OPEN_BOX):
        widths = spec.size[:2] if spec.shape is ObjectShape.OPEN_BOX else spec.size[:1]
        narrow = min(widths)
        if 2 * spec.wall >= narrow:
            out.append(
                scene.error(
                    (*at, "wall"),
                    "bad-value",
                    f"{where}.wall: {spec.wall} m walls leave no inside in {narrow} m across; "
                    f"make them thinner than {narrow / 2:.4f} m",
                )
            )
    height = spec.size[-1]
    cap = spec.wall if spec.shape is ObjectShape.COVER else spec.floor_thickness
    if spec.shape in (ObjectShape.COVER, *OPEN_SHAPES) and cap >= height:
        key = "wall" if spec.shape is ObjectShape.COVER or spec.floor is None else "floor"
        out.append(
            scene.error(
                (*at, key),
                "bad-value",
                f"{where}.{key}: a {cap} m {'top' if spec.shape is ObjectShape.COVER else 'floor'} leaves no "
                f"inside in {height} m of height; make it thinner than {height} m",
            )
        )
    return out


def _check_ranges(scene: Scene) -> list[SecrunError]:
    out: list[SecrunError] = []
    for target in ("tool", "obj1", "obj2", "place", "goal"):
        variation = scene.randomize.of(target)
        if variation is None:
            continue
        for key in ("x", "y", "yaw", "size"):
            bounds = getattr(variation, key)
            if bounds is not None and bounds[0] > bounds[1]:
                out.append(
                    scene.error(
                        ("randomize", target, key),
                        "bad-range",
                        f"randomize.{target}.{key}: [{bounds[0]}, {bounds[1]}] has low > high",
                    )
                )
        spec = scene.objects.of(Role(target)) if target != "goal" else None
        if variation.size is not None and spec is not None and spec.size:
            smallest = min(spec.size) * variation.size[0]
            if smallest < MIN_LENGTH:
                out.append(
                    scene.error(
                        ("randomize", target, "size"),
                        "bad-range",
                        f"randomize.{target}.size: a factor of {variation.size[0]} makes {spec.name}'s "
                        f"{min(spec.size)} m extent {smallest:.4f} m, less than the {MIN_LENGTH} m the "
                        "simulation carries",
                    )
                )
        if target == "goal" and (variation.yaw is not None or variation.size is not None):
            out.append(
                scene.error(
                    ("randomize", "goal"), "not-applicable", "randomize.goal: a point varies only in x and y"
                )
            )
    return out


__all__ = ("HELD_SHAPES", "check_held_tool", "check_scene")
