"""Build the MuJoCo scene of a scene file: its robot's scene (``robot.scene_spec()``) plus the objects.

Everything is added through ``mujoco.MjSpec``. Movable objects get a free joint; a held tool is placed
between the open pads at ``home`` and the gripper's own actuator closes on it (:func:`settle`): it is held
by friction alone, never welded. The checks that a scene can serve its action (every needed role bound,
with the capabilities the action asks for, every object within the arm's reach) run before the physics
starts, each a located error naming the scene file's key.

This module is the entry point and the order of the steps; the steps live by concept in
:mod:`secrun.spec.layout` (where objects go), :mod:`secrun.sim.scene_checks` (what is checked before a run)
and :mod:`secrun.sim.bodies` (how objects enter the MjSpec, and why their contact parameters are so).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from secrun.exceptions import SecrunError
from secrun.paths import ACTIONS
from secrun.sim.assembly import scene_spec
from secrun.sim.bodies import CONTENT_GROUP, OBJECT_GROUP, TABLE_BODY
from secrun.sim.contact_sensors import CONTACT_SENSOR, ContactPair, contact_pairs
from secrun.sim.controller import Controller
from secrun.sim.fixtures import Fixtures
from secrun.sim.ik import IK
from secrun.sim.objects import SceneObject
from secrun.sim.robot import Robot
from secrun.sim.scene_checks import check_held_fits, check_names, check_reach, check_roles, mujoco_rejects
from secrun.sim.world_model import Part, build_world_model
from secrun.spec import Action, Role, load_action
from secrun.spec.layout import Placement, draw, draw_goal, rest_heights, scaled
from secrun.spec.robot import RobotDescription, load_robot
from secrun.spec.scene import ObjectShape, ObjectSpec, Scene


@dataclass
class BuiltScene:
    """A compiled scene, ready to settle and run.

    Attributes:
        scene: the scene file's model. action: the action it was checked against (None: unchecked).
        spec: the MjSpec it was compiled from. model, data: MuJoCo model and state (at ``home``).
        robot: the robot bound to ``model``. ik: IK on the arm-only model at this base pose.
        objects: the scene objects by role (the hand and the table included when bound).
        goal: the goal point on the place top, world [m], or None.
        camera: id of the camera that decides what is hidden.
        placements: each placed object's drawn pose (after randomisation).
        gripper_opening: the pad opening [m] the controller commands from the start (0: squeeze a held tool).
        contact_sensors: ``data.sensordata`` index of each contact sensor "first touches second"
            (:data:`CONTACT_SENSOR`, data "found"), keyed ``(first, second)``: ``first`` a role name
            (``tool``, ``obj1``, ...) or ``left_pad`` / ``right_pad``. A pair without a sensor (an unbound
            role, content, which never collides, or the pads of a held tool) is not a key.
        hand_sensors: in a held-tool scene, where the hand is no role, the ``data.sensordata`` index of the
            contact sensor "the hand touches the role's object", per bound role but content (for the trace's
            reader, :class:`secrun.sim.scene_state.SceneReader`, which judges the hand as a task's world
            judges any pair); empty otherwise.
        fixtures: the inactive pins, joint locks and obstacle faults switch on (:mod:`secrun.sim.fixtures`).
    """

    scene: Scene
    action: Action | None
    spec: mujoco.MjSpec
    model: mujoco.MjModel
    data: mujoco.MjData
    robot: Robot
    ik: IK
    objects: dict[Role, SceneObject]
    goal: np.ndarray | None
    camera: int
    placements: dict[Role, Placement] = field(default_factory=dict)
    gripper_opening: float = 0.09
    contact_sensors: dict[tuple[str, Role], int] = field(default_factory=dict)
    fixtures: Fixtures | None = None
    hand_sensors: dict[Role, int] = field(default_factory=dict)

    def held_tool(self) -> SceneObject | None:
        """The tool that starts in the hand, if any."""
        tool = self.objects.get(Role.TOOL)
        return tool if tool is not None and tool.held else None


def build_scene(
    scene: Scene, action: Action | None = None, rng: np.random.Generator | None = None
) -> BuiltScene:
    """Compile ``scene`` (randomised when ``rng`` is given) and check it against ``action``.

    Args:
        scene: a loaded scene file (:func:`secrun.spec.load_scene_file`).
        action: the action it must serve; None skips the role and capability checks.
        rng: draws the scene's ``randomize`` ranges; None builds the nominal scene.

    Returns:
        The built scene at the ``home`` keyframe; call :func:`settle` before running.

    Raises:
        SpecError: a located problem (unbound role, missing capability, an object named like a part of the
            robot scene, out of reach, too small a cover).
        SceneError: MuJoCo rejects the scene (the message says why).
    """
    if action is not None:
        if action.name != scene.action:
            raise scene.error(
                ("action",),
                "wrong-action",
                f"action: this scene serves {scene.action!r}, not {action.name!r}",
            )
        check_roles(scene, action)
    description = load_robot(scene.robot.name)
    spec = scene_spec(robot=description)
    bound = scene.objects.bound()
    check_names(scene, spec, bound)
    placements = draw(scene, rng)
    goal = draw_goal(scene, rng)
    sizes = {role: scaled(spec_, placements.get(role)) for role, spec_ in bound.items()}
    rests = rest_heights(scene, sizes, placements)
    check_held_fits(scene, bound, sizes, description)
    parts = {
        role: Part(role.value, obj, sizes[role], placements.get(role), rests.get(role, 0.0), obj.held)
        for role, obj in bound.items()
    }
    for role, obj in bound.items():
        if obj.shape is ObjectShape.CONTENT and obj.inside is not None:
            parts[role] = dataclasses.replace(parts[role], container=parts[obj.inside])
    sensed = _role_contact_pairs(bound, description)
    hand = _hand_contact_pairs(bound, description)
    world = build_world_model(
        scene,
        description,
        spec,
        list(parts.values()),
        sensed + hand,
        lambda key: mujoco_rejects(scene, Role(key) if key is not None else None),
        role=Role,
    )
    hand_keys = {(pair.first, pair.second) for pair in hand}
    role_sensors = {k: adr for k, adr in world.contact_sensors.items() if k not in hand_keys}
    built = BuiltScene(
        scene,
        action,
        spec,
        world.model,
        world.data,
        world.robot,
        world.ik,
        {Role(key): obj for key, obj in world.objects.items()},
        goal,
        world.camera,
        placements,
        world.robot.opening(world.data),
        role_sensors,
        world.fixtures,
        {second: world.contact_sensors[(first, second)] for first, second in hand_keys},
    )
    squeeze_held_tool(built)
    mujoco.mj_forward(built.model, built.data)
    check_reach(built, randomised=rng is not None)
    return built


def squeeze_held_tool(built: BuiltScene) -> None:
    """Close the pads onto the held tool (if any) in the state at ``home``, its actuator squeezing.

    Pads just touching the tool and the actuator squeezing from the first step: the grip builds up in a few
    milliseconds, before gravity has moved the tool measurably. Call :func:`mujoco.mj_forward` after it.
    """
    tool = built.held_tool()
    if tool is None:
        return
    built.data.qpos[built.robot.finger_qpos_adr] = tool.half_size[1]
    built.gripper_opening = 0.0
    built.data.ctrl[built.robot.gripper_ctrl] = 0.0


def settle(
    built: BuiltScene,
    controller: Controller | None = None,
    duration: float = 0.5,
    *,
    movers: Mapping[str, SceneObject] | None = None,
) -> Controller:
    """Let the scene come to rest at ``home`` (the gripper squeezing a held tool), and check that it did.

    The one settle of every world: a single action's scene, and a task's world (its objects by name,
    :func:`secrun.sim.task_scene.settle_task_world`).

    Args:
        built: a freshly built scene.
        controller: the controller to hold home with (default: a new one on ``built.data``).
        duration: simulated time to settle [s].
        movers: the objects that must come to rest, by their key under the file's ``objects`` (default:
            the scene's objects by role); a problem is located there.

    Returns:
        The controller, holding ``home`` with ``gripper_opening`` commanded.

    Raises:
        SpecError: located at the file's entry of the object at fault: MuJoCo warned while settling
            (``mujoco-warning``: unstable contacts), a held tool is not gripped by both pads
            (``loose-grip``), or an object still moves at the end (``unstable-object``: it does not rest on
            anything). SceneError for a scene built in code.
    """
    robot, model, data = built.robot, built.model, built.data
    if movers is None:
        movers = {role.value: obj for role, obj in built.objects.items()}
    if controller is None:
        controller = Controller(robot, data)
    controller.set_reference(robot.home, label="settle")
    controller.set_gripper(built.gripper_opening)
    controller.run(duration)
    warned = mujoco_warnings(built)
    if warned:
        raise unstable(built, warned, "while the scene settled", movers)
    tool = built.held_tool()
    if tool is not None:
        grasp_held_tool(built, controller, duration=0.0)
    moving = []
    for key, obj in movers.items():
        if obj.kind in (ObjectShape.HAND.value, ObjectShape.TABLE.value, ObjectShape.CONTENT.value):
            continue
        speed = float(np.linalg.norm(_body_velocity(model, data, obj.body)))
        if speed > 0.01:
            moving.append((key, obj, speed))
    if moving:
        (key, obj, speed), others = moving[0], moving[1:]
        # An object keyed by its own name (a task's) is not named twice.
        named = lambda k, o: o.name if k == o.name else f"{o.name} ({k})"  # noqa: E731
        also = "".join(f"; {named(k, o)} moves too, at {v:.3f} m/s" for k, o, v in others)
        subject = "" if key == obj.name else f" {obj.name}"
        raise built.scene.error(
            ("objects", key),
            "unstable-object",
            f"objects.{key}:{subject} still moves at {speed:.3f} m/s after settling for {duration} s"
            f"{also}: it does not come to rest where the scene puts it; check its pose (pos, rests_on), size "
            "and mass",
        )
    return controller


#: MuJoCo warnings whose ``lastinfo`` is the index of a degree of freedom, or of a qpos entry.
_DOF_WARNINGS = ("mjWARN_BADQVEL", "mjWARN_BADQACC")
_QPOS_WARNINGS = ("mjWARN_BADQPOS",)


def mujoco_warnings(built: BuiltScene) -> list[tuple[str, mujoco.MjWarningStat]]:
    """The warnings MuJoCo has counted in ``built.data`` (name, statistics), in its order."""
    pairs = zip(mujoco.mjtWarning.__members__, built.data.warning, strict=False)
    return [(name, stat) for name, stat in pairs if stat.number]


def unstable(
    built: BuiltScene,
    warned: list[tuple[str, mujoco.MjWarningStat]],
    when: str,
    movers: Mapping[str, SceneObject] | None = None,
) -> SecrunError:
    """The located ``mujoco-warning`` error: at the object whose joint MuJoCo named, else at ``objects``.

    Args:
        built: the scene. warned: :func:`mujoco_warnings`. when: ``while the scene settled``, ``at 3.20 s``.
        movers: the objects it may name, by their key under ``objects`` (default: the scene's, by role).
    """
    if movers is None:
        movers = {role.value: obj for role, obj in built.objects.items()}
    model = built.model
    bodies = []
    for name, stat in warned:
        if name in _DOF_WARNINGS and 0 <= stat.lastinfo < model.nv:
            bodies.append(int(model.dof_bodyid[stat.lastinfo]))
        elif name in _QPOS_WARNINGS and 0 <= stat.lastinfo < model.nq:
            joint = max(j for j in range(model.njnt) if model.jnt_qposadr[j] <= stat.lastinfo)
            bodies.append(int(model.jnt_bodyid[joint]))
    culprit = next(((key, obj) for body in bodies for key, obj in movers.items() if obj.body == body), None)
    names = ", ".join(name for name, _ in warned)
    if culprit is None:
        return built.scene.error(
            ("objects",),
            "mujoco-warning",
            f"objects: MuJoCo warned {when} ({names}): its contacts are unstable; check "
            "that no object overlaps another or the robot, and that none is too small or light for its "
            "contacts",
            key=True,
        )
    key, obj = culprit
    return built.scene.error(
        ("objects", key),
        "mujoco-warning",
        f"objects.{key}: MuJoCo warned {when} ({names}), at {obj.name}: its contacts "
        "are unstable; check that it overlaps nothing and is not too small or light for its contacts",
    )


def grasp_held_tool(built: BuiltScene, controller: Controller, duration: float = 0.3) -> None:
    """Close the gripper on the held tool with its actuator, step physics, and check both pads grip it.

    Raises:
        SpecError: ``loose-grip``, located at the scene file's tool: a pad does not touch the tool above the
            action's touch threshold (SceneError for a scene built in code).
    """
    tool = built.held_tool()
    if tool is None:
        return
    controller.set_gripper(0.0)
    if duration > 0.0:
        controller.run(duration)
    threshold = built.action.thresholds.touch_force if built.action is not None else 0.5
    left, right = built.robot.touch(built.data)
    if min(left, right) <= threshold:
        raise built.scene.error(
            ("objects", Role.TOOL.value),
            "loose-grip",
            f"objects.tool: the pads do not grip the held {tool.name} "
            f"(touch {left:.1f} N / {right:.1f} N, need > {threshold} N); is it "
            f"{2 * tool.half_size[1]:.3f} m thick across the fingers, under the {built.robot.max_opening} m "
            "stroke?",
        )


def scene_action(scene: Scene, folder: str | Path = ACTIONS) -> Action:
    """The action a scene serves: ``<folder>/<scene.action>.yaml``, loaded and linted.

    Raises:
        SpecError: located at the scene's ``action`` key when no such action file exists (the message lists
            the actions there), or the action file's own located problem.
    """
    folder = Path(folder)
    path = folder / f"{scene.action}.yaml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in folder.glob("*.yaml"))) or "none"
        raise scene.error(
            ("action",),
            "unknown-action",
            f"action: no action file {path.name} in {folder}; actions there: {known}",
        )
    return load_action(path)


def _body_velocity(model: mujoco.MjModel, data: mujoco.MjData, body: int) -> np.ndarray:
    vel = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
    return vel[3:]


def _role_contact_pairs(bound: dict[Role, ObjectSpec], robot: RobotDescription) -> list[ContactPair]:
    """The contact sensors of a scene: every pair of its bound roles, and each pad × role when the tool is
    the hand (:mod:`secrun.sim.contact_sensors`)."""
    tool = bound.get(Role.TOOL)
    hand = Role.TOOL if tool is not None and tool.shape is ObjectShape.HAND else None
    return contact_pairs(bound, lambda role: role.value, hand, robot.gripper)


def _hand_contact_pairs(bound: dict[Role, ObjectSpec], robot: RobotDescription) -> list[ContactPair]:
    """The hand against each bound object (but content, which never collides) in a held-tool scene, where
    the hand is no role: what the trace's reader judges the hand's pairs by
    (:attr:`BuiltScene.hand_sensors`)."""
    tool = bound.get(Role.TOOL)
    if tool is None or not tool.held:
        return []
    kind = mujoco.mjtObj
    hand = (kind.mjOBJ_XBODY, robot.gripper.body)
    pairs = []
    for role, obj in bound.items():
        if obj.shape is ObjectShape.CONTENT:
            continue
        side = (kind.mjOBJ_BODY, TABLE_BODY if obj.shape is ObjectShape.TABLE else obj.name)
        sensor = CONTACT_SENSOR.format(first="hand", second=role.value)
        pairs.append(ContactPair("hand", role, hand, side, sensor))
    return pairs


# The geom groups (bodies.py) and the contact sensors' name (contact_sensors.py), for the sensing modules.
__all__ = (
    "CONTACT_SENSOR",
    "CONTENT_GROUP",
    "OBJECT_GROUP",
    "BuiltScene",
    "Placement",
    "build_scene",
    "grasp_held_tool",
    "mujoco_warnings",
    "scene_action",
    "settle",
    "squeeze_held_tool",
    "unstable",
)
