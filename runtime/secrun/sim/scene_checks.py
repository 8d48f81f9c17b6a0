"""The checks that a scene can serve its action, run before the physics starts.

Every needed role is bound, with the capabilities the action asks for, and the scene has the goal the
action's moves need (:func:`secrun.spec.binding.check_binding`, which ``secrun lint`` runs too); no object
takes a name the robot scene, the builder or another object uses; a held tool fits between the open pads;
MuJoCo's own refusals are blamed on the object at fault; every object and the goal lie within the arm's
reach; no position of the action puts the hand, a held tool's tip or what the hand carries inside a solid
where this variant's objects stand. Each is a located error naming the scene file's key.
"""

from __future__ import annotations

import re
from collections.abc import Collection, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

import mujoco
import numpy as np

from secrun.exceptions import SecrunError, raise_all
from secrun.sim.bodies import SCENE_FILE_CAMERA, free_joint
from secrun.sim.ik import tcp_down
from secrun.sim.shells import CAP_STRIPS, open_box_names, shell_names
from secrun.spec import Action, Role
from secrun.spec.binding import check_binding
from secrun.spec.inside_solid import findings, locate, owner_role, scene_stage
from secrun.spec.layout import half_extents
from secrun.spec.robot import RobotDescription
from secrun.spec.scene import BUILTIN_SHAPES, ObjectShape, ObjectSpec, Scene
from secrun.spec.source import KeyPath, dotted

if TYPE_CHECKING:
    from secrun.sim.scene import BuiltScene


def check_roles(scene: Scene, action: Action) -> None:
    """The scene serves ``action``: its roles bound with their capabilities, and the goal its moves need.

    Raises:
        SpecError: the one problem, located in the scene file; SpecErrors for several (every one).
        SceneError: the same for a scene built in code (the first problem, naming its key path).
    """
    raise_all(check_binding(scene, action))


#: Body, geom, site and joint names of the robot scene a scene object must not take (MuJoCo names must be
#: unique, and secrun finds the gripper, the pads, the table top, ... by name).
_ROBOT_KINDS = {"bodies": "body", "geoms": "geom", "sites": "site", "joints": "joint"}
#: Names the builder gives elements of its own, by kind: the scene file's camera, and the prefix of the
#: contact sensors (:data:`CONTACT_SENSOR`).
_BUILDER_NAMES = {"camera": (SCENE_FILE_CAMERA,)}
_BUILDER_PREFIX = "secrun_"


def check_names(scene: Scene, spec: mujoco.MjSpec, bound: dict[Role, ObjectSpec]) -> None:
    """Every name the scene's objects give MuJoCo elements is free (checked before anything is added).

    An object named like a robot body (``gripper``, ``link_3``, ``table``), or whose free joint or wall
    geoms would be (``cup_free``, ``cup_wall_0``, ...), would otherwise make ``MjSpec`` raise a bare
    ``repeated name`` error, or quietly change what secrun finds by name.

    Raises:
        SpecError: ``reserved-name`` (a robot scene's or the builder's name) or ``duplicate-name`` (a name
            another object's parts take), located at ``objects.<role>.name``.
    """
    taken: dict[str, str] = {}  # name -> what has it, in words
    for kinds, kind in _ROBOT_KINDS.items():
        for element in getattr(spec, kinds):
            if element.name:
                taken.setdefault(element.name, f"the robot scene's {kind} {element.name!r}")
    for kind, names in _BUILDER_NAMES.items():
        for name in names:
            taken.setdefault(name, f"the scene builder's {kind} {name!r}")
    mine: dict[str, str] = {}  # name -> the object part that has it, in words
    for role, obj in bound.items():
        parts = _created_names(obj)
        for part, name in parts.items():
            if name in taken:
                code, clash = "reserved-name", f"already {taken[name]}"
            elif name.startswith(_BUILDER_PREFIX):
                code, clash = (
                    "reserved-name",
                    f"in the builder's own namespace {_BUILDER_PREFIX}* (its sensors)",
                )
            elif name in mine:
                code, clash = "duplicate-name", f"already {mine[name]}"
            else:
                continue
            head = f"{obj.name!r} is" if name == obj.name else f"{obj.name!r} would name its {part} {name!r},"
            why = "MuJoCo names must be unique" + (
                ", and secrun finds the robot's parts by name" if code == "reserved-name" else ""
            )
            raise scene.error(
                ("objects", role.value, "name"),
                code,
                f"objects.{role.value}.name: {head} {clash} ({why}); call it something else, e.g. "
                f"{_free_name(obj, role, taken, mine)!r}",
            )
        mine |= {name: f"the {part} of {obj.name} ({role.value})" for part, name in parts.items()}


def _created_names(obj: ObjectSpec) -> dict[str, str]:
    """The MuJoCo names building ``obj`` gives, by part in words (as bodies.py names them)."""
    if obj.shape in BUILTIN_SHAPES:
        return {}  # the hand and the table are the robot scene's own
    name = obj.name
    out = {"body": name}
    if obj.shape is ObjectShape.CONTENT:
        return out | {"geom": name}
    if obj.held or not obj.fixed:
        out["free joint"] = free_joint(name)
    if obj.shape in (ObjectShape.COVER, ObjectShape.CONTAINER):
        names = shell_names(name, closed_top=obj.shape is ObjectShape.COVER)
        cap = "top geom" if obj.shape is ObjectShape.COVER else "floor geom"
        out |= {f"{cap} {k}" if k else cap: strip for k, strip in enumerate(names[:CAP_STRIPS])}
        out |= {f"wall geom {i}": wall for i, wall in enumerate(names[CAP_STRIPS:])}
    elif obj.shape is ObjectShape.OPEN_BOX:
        floor, *walls = open_box_names(name)
        out["floor geom"] = floor
        out |= {f"wall geom {wall.rsplit('_', 1)[1]}": wall for wall in walls}
    else:
        out["geom"] = name
    return out


def _free_name(obj: ObjectSpec, role: Role, taken: dict[str, str], mine: dict[str, str]) -> str:
    """A name for ``obj`` whose parts are all free, to suggest (``obj1_gripper``, ``obj1_gripper_2``...)."""
    base = f"{role.value}_{obj.name}"
    for i in range(1, 100):
        candidate = base if i == 1 else f"{base}_{i}"
        names = _created_names(obj.model_copy(update={"name": candidate})).values()
        if not any(n in taken or n in mine for n in names):
            return candidate
    return base


def check_held_fits(
    scene: Scene,
    bound: dict[Role, ObjectSpec],
    sizes: dict[Role, tuple[float, ...]],
    robot: RobotDescription,
) -> None:
    """A held tool (at its drawn scale) is narrower across the fingers than the robot's hand opens."""
    widest = robot.gripper.max_opening
    for role, obj in bound.items():
        if obj.held and half_extents(obj, sizes[role])[1] * 2 >= widest:
            raise scene.error(
                ("objects", role.value, "size"),
                "too-wide",
                f"objects.{role.value}: {obj.name} is {2 * half_extents(obj, sizes[role])[1]:.3f} m across "
                f"the fingers; the {robot.name} hand opens {widest} m",
            )


#: How MuJoCo's compiler names the element it refuses: "Element name 'soup', id 46".
_ELEMENT = re.compile(r"Element name '([^']*)'")


@contextmanager
def mujoco_rejects(scene: Scene, role: Role | None = None) -> Iterator[None]:
    """Turns what building the model raises into an error located at the object at fault.

    MjSpec's own ValueError (a value it refuses) names the element: the object whose part it is takes the
    blame, else ``role`` (the object being built), else the ``objects`` key. Arithmetic that goes wrong on
    a scene's numbers (numpy errors are raised here, never printed as warnings) is blamed the same way. A
    SpecError is a ValueError too, and is already located: it passes unchanged.
    """
    try:
        with np.errstate(divide="raise", over="raise", invalid="raise"):
            yield
    except SecrunError:
        raise
    except (ValueError, FloatingPointError) as err:
        text = " ".join(str(err).split())
        named = _ELEMENT.search(text)
        owner = (_owner(scene, named.group(1)) if named else None) or role
        at: KeyPath = ("objects", owner.value) if owner is not None else ("objects",)
        obj = scene.objects.of(owner) if owner is not None else None
        what = f"{obj.name} ({owner.value})" if obj is not None and owner is not None else "the scene"
        who = "MuJoCo refuses" if isinstance(err, ValueError) else "arithmetic fails on"
        raise scene.error(at, "cannot-build", f"{dotted(at)}: {who} {what}: {text}") from err


def _owner(scene: Scene, element: str) -> Role | None:
    """The role whose object has a part named ``element`` in the built model."""
    for role, obj in scene.objects.bound().items():
        if element in _created_names(obj).values():
            return role
    return None


def check_reach(built: BuiltScene, randomised: bool, roles: Collection[Role] | None = None) -> None:
    """Every placed object and the goal lie in the table workspace and a top grasp of them is reachable.

    A randomised variant that leaves the workspace is blamed on the ``randomize`` range, not the pose.
    ``roles`` limits the objects checked to those roles' (a task's step checks only the objects no earlier
    step moved: where the others are is the run's doing, and a move toward one out of reach fails the step).
    """
    scene, data, robot = built.scene, built.data, built.robot
    workspace = robot.description.workspace
    points: list[tuple[tuple, str, np.ndarray]] = []
    for role, obj in built.objects.items():
        if roles is not None and role not in roles:
            continue
        if obj.kind in (ObjectShape.HAND.value, ObjectShape.TABLE.value) or obj.held:
            continue
        varied = randomised and scene.randomize.of(role.value) is not None
        where = ("randomize", role.value) if varied else ("objects", role.value, "pose")
        top = obj.position(data)
        top[2] = obj.top_z(data)
        points.append((where, f"{obj.name} ({role.value})", top))
    if built.goal is not None:
        varied = randomised and scene.randomize.goal is not None
        points.append((("randomize", "goal") if varied else ("goal",), "the goal", built.goal))
    for where, what, point in points:
        local = robot.in_base(data, point)
        if not workspace.holds(local[0], local[1]) or local[2] > workspace.max_height:
            raise scene.error(
                where,
                "out-of-reach",
                f"{what} at ({local[0]:.3f}, {local[1]:.3f}, {local[2]:.3f}) m from the robot base "
                f"is outside the workspace x {list(workspace.x)}, y {list(workspace.y)}, "
                f"height <= {workspace.max_height} m (of {robot.description.name})",
            )
        why = built.ik.why_unreachable(point + np.array([0.0, 0.0, 0.1]), tcp_down())
        if why is not None:
            raise scene.error(where, "out-of-reach", f"{what}: the hand cannot reach above it: {why}")


def check_solid_positions(built: BuiltScene, randomised: bool) -> None:
    """No position of the scene's action lies inside a solid where the built variant's objects stand: what
    a run checks before it settles the scene (:func:`secrun.runs.action.prepare`).

    The scene file's own layout is checked before anything is built, located at the position in the action
    file (:func:`secrun.spec.load_scene_for`); this is the check of what only the build knows: a randomised
    variant (blamed on the ``randomize`` range of the object it would be inside, or of the position's
    anchor), or a scene whose file was not checked against the action (at the object). A scene built for
    an action's sensors alone (a test of what they read) is not run, and not held to it.

    Raises:
        SpecError: ``inside-solid``, located in the scene file.
    """
    scene, action = built.scene, built.action
    if action is None:
        return
    stage = scene_stage(scene, built.placements, built.goal)
    found = findings(action, stage)
    if not found:
        return
    finding = found[0]
    blame: tuple | None = None
    if randomised:
        roles = [
            owner_role(finding, stage),
            *(r for r, n in stage.bound.items() if n == finding.reach.anchor),
        ]
        varied = [r for r in roles if scene.randomize.of(r.value) is not None]
        blame = ("randomize", varied[0].value) if varied else ("randomize",)
    where = "in this randomised variant of the scene" if randomised else "in this scene"
    raise locate(finding, scene, stage, where, None, blame)


__all__ = (
    "check_held_fits",
    "check_names",
    "check_reach",
    "check_roles",
    "check_solid_positions",
    "mujoco_rejects",
)
