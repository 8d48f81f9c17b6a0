"""The one MuJoCo world of a task: every object of the task built once, settled once, and a view of it per
step in which the step's roles are bound to the task's objects.

The world is built like a scene (:mod:`secrun.sim.scene`, the same bodies of :mod:`secrun.sim.bodies`), but
its objects are keyed by name, and it has a MuJoCo contact sensor for *every* pair of task objects (hand and
table included) and for each pad with every object, keyed by names: whatever roles a step binds, the
sensors it needs are there. :func:`step_view` is a :class:`~secrun.sim.scene.BuiltScene` over the same
model and data with the step's objects, contact sensors, goal and action re-keyed by role, so
:class:`~secrun.sim.sensing.Sensing` and :class:`~secrun.sim.primitives.PrimitiveContext` read it as they
read a scene built for one action. Nothing is rebuilt or reset between steps. A held tool is placed between
the open pads at home and gripped as the world settles, by the single-action scene's own code
(:func:`held_view`); every step binds it as its tool, so the hand is then no step's role.
"""

from __future__ import annotations

import contextlib
import dataclasses
from collections.abc import Collection, Iterator
from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.exceptions import SecrunError
from secrun.sim.assembly import scene_spec
from secrun.sim.contact_sensors import PADS, contact_pairs
from secrun.sim.controller import Controller
from secrun.sim.fixtures import Fixtures
from secrun.sim.ik import IK
from secrun.sim.objects import SceneObject
from secrun.sim.robot import TABLE_TOP_Z, Robot
from secrun.sim.scene import BuiltScene, settle, squeeze_held_tool
from secrun.sim.scene_checks import check_held_fits, check_reach
from secrun.sim.world_model import Part, build_world_model
from secrun.spec import Action, Role
from secrun.spec.layout import Placement, draw_task, scaled, task_rest_heights
from secrun.spec.robot import load_robot
from secrun.spec.scene import ObjectShape, ObjectSpec
from secrun.spec.task import HAND, Task
from secrun.spec.task_scenes import step_scene, world_scene


@dataclass
class TaskWorld:
    """A task's one MuJoCo world.

    Attributes:
        task: the task file's model. spec, model, data: the MjSpec, MuJoCo model and state.
        robot: the robot bound to ``model``. ik: IK on the arm-only model. camera: the hidden-deciding camera.
        objects: every task object by name, the hand and the table first (each SceneObject's ``role`` is
            meaningless here; :func:`step_view` gives it its step's).
        specs: every object's scene-file model by name. placements: each placed object's drawn pose.
        contact_sensors: ``data.sensordata`` index of the contact sensor "first touches second", keyed by
            ``(first, second)`` names (``first`` also ``left_pad`` / ``right_pad``), task order.
        fixtures: the inactive pins and locks faults switch on.
        randomised: the world is a seed's variant.
    """

    task: Task
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    data: mujoco.MjData
    robot: Robot
    ik: IK
    camera: int
    objects: dict[str, SceneObject]
    specs: dict[str, ObjectSpec]
    placements: dict[str, Placement] = field(default_factory=dict)
    contact_sensors: dict[tuple[str, str], int] = field(default_factory=dict)
    fixtures: Fixtures | None = None
    randomised: bool = False


def build_task_world(task: Task, rng: np.random.Generator | None = None) -> TaskWorld:
    """Compile every object of ``task`` into the robot's scene (randomised when ``rng`` is given).

    Raises:
        SpecError: located in the task file: an object named like a part of the robot scene, a cover too
            small for what it covers, MuJoCo refusing a value.
    """
    names = task.names()
    specs = {name: task.object_spec(name) for name in names}
    placements = draw_task(task, specs, rng)
    sizes = {name: scaled(s, placements.get(name)) for name, s in specs.items()}
    description = load_robot(task.scene.robot.name)
    spec = scene_spec(robot=description)
    _check_names(task, spec)
    scene = world_scene(task)
    held = task.held()
    if held is not None:
        check_held_fits(scene, {Role.TOOL: specs[held]}, {Role.TOOL: sizes[held]}, description)
    rests = task_rest_heights(task, specs, sizes, placements)
    parts = {
        name: Part(name, obj, sizes[name], placements.get(name), rests.get(name, 0.0), name == held)
        for name, obj in specs.items()
    }
    for name, entry in task.scene.objects.items():
        if entry.shape is ObjectShape.CONTENT and entry.inside is not None:
            parts[name] = dataclasses.replace(parts[name], container=parts[entry.inside])
    # Every pair of the task's objects, and each pad x object.
    sensed = contact_pairs(specs, str, HAND, description.gripper)
    rejects = lambda key: _rejects(task, key)  # noqa: E731
    built = build_world_model(scene, description, spec, list(parts.values()), sensed, rejects)
    world = TaskWorld(
        task,
        spec,
        built.model,
        built.data,
        built.robot,
        built.ik,
        built.camera,
        built.objects,
        specs,
        placements,
        built.contact_sensors,
        built.fixtures,
        rng is not None,
    )
    view = held_view(world)
    if view is not None:
        squeeze_held_tool(view)
    mujoco.mj_forward(world.model, world.data)
    return world


@contextlib.contextmanager
def _rejects(task: Task, key: str | None = None) -> Iterator[None]:
    """What MuJoCo refuses while the world is built, located at the task file's objects."""
    try:
        yield
    except SecrunError:
        raise
    except ValueError as err:
        raise task.error(("scene", "objects"), "cannot-build", f"MuJoCo refuses the scene: {err}") from err


def held_view(world: TaskWorld) -> BuiltScene | None:
    """The world as a scene whose one role is the held tool, for the single-action scene's grip code
    (:func:`~secrun.sim.scene.squeeze_held_tool`, :func:`~secrun.sim.scene.grasp_held_tool`), its problems
    located at the tool's object; None when the hand holds nothing."""
    return _world_view(world) if world.task.held() is not None else None


def _world_view(world: TaskWorld) -> BuiltScene:
    """The world as a scene file sees it before any step: no role bound but the held tool (if any), its
    problems located in the task file's ``scene``."""
    held = world.task.held()
    objects = (
        {Role.TOOL: dataclasses.replace(world.objects[held], role=Role.TOOL)} if held is not None else {}
    )
    return BuiltScene(
        world_scene(world.task),
        None,
        world.spec,
        world.model,
        world.data,
        world.robot,
        world.ik,
        objects,
        None,
        world.camera,
        gripper_opening=0.0 if held is not None else world.robot.opening(world.data),
    )


def settle_task_world(world: TaskWorld, duration: float = 0.5) -> Controller:
    """Let the world come to rest at ``home``, the gripper open (or squeezing a held tool), and check that
    it did, by the settle of every world (:func:`secrun.sim.scene.settle`), each placed object checked.

    Raises:
        SpecError: located at the task file's object: MuJoCo warned (``mujoco-warning``, at the object whose
            joint it names), the pads do not grip the held tool (``loose-grip``), or an object still moves
            (``unstable-object``).
    """
    movers = {name: world.objects[name] for name in world.placements}
    return settle(_world_view(world), duration=duration, movers=movers)


def step_view(
    world: TaskWorld, index: int, action: Action, *, reach: Collection[Role] | None = None
) -> BuiltScene:
    """The world as step ``index`` sees it: its roles bound to the task's objects, the step's goal and
    action, the contact sensors of its role pairs; the same model and data (nothing is copied).

    Args:
        world, index, action: the task's world, the step's index and its action.
        reach: the roles whose objects must be in reach where they are now (None: every bound role); the
            step's goal is checked always.

    Raises:
        SpecError: located at the step: a bound object or the step's goal is out of reach.
    """
    step = world.task.steps[index]
    bound = {role: name for role, name in step.roles().items() if action.roles.used(role)}
    objects = {role: dataclasses.replace(world.objects[name], role=role) for role, name in bound.items()}
    sensors: dict[tuple[str, Role], int] = {}
    roles = list(bound)
    for i, a in enumerate(roles):
        for b in roles[i + 1 :]:
            key = _key(world, bound[a], bound[b])
            if key is not None:
                sensors[(a.value, b)] = world.contact_sensors[key]
    if bound.get(Role.TOOL) == HAND:
        for pad in PADS:
            for b in roles[1:]:
                if (pad, bound[b]) in world.contact_sensors:
                    sensors[(pad, b)] = world.contact_sensors[(pad, bound[b])]
    goal = np.array([*step.goal, TABLE_TOP_Z]) if step.goal is not None else None
    view = BuiltScene(
        step_scene(world.task, index, action.name),
        action,
        world.spec,
        world.model,
        world.data,
        world.robot,
        world.ik,
        objects,
        goal,
        world.camera,
        gripper_opening=world.robot.opening(world.data),
        contact_sensors=sensors,
        fixtures=world.fixtures,
    )
    check_reach(view, randomised=False, roles=reach)
    return view


def _key(world: TaskWorld, a: str, b: str) -> tuple[str, str] | None:
    """The contact sensor key of two objects, in whichever order it was built (None: content, no sensor)."""
    for key in ((a, b), (b, a)):
        if key in world.contact_sensors:
            return key
    return None


def _check_names(task: Task, spec: mujoco.MjSpec) -> None:
    """No object takes a name the robot scene uses (``gripper``, ``link_3``, ...) or the builder's prefix."""
    taken = {e.name for kind in (spec.bodies, spec.geoms, spec.sites, spec.joints) for e in kind if e.name}
    for name in task.scene.objects:
        if name in taken or name.startswith("secrun_"):
            raise task.error(
                ("scene", "objects", name),
                "reserved-name",
                f"objects.{name}: {name!r} is already a name of the robot scene or the builder; call it "
                "something else",
                key=True,
            )


__all__ = ("PADS", "TaskWorld", "build_task_world", "held_view", "settle_task_world", "step_view")
