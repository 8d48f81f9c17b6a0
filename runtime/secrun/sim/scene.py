"""Build the MuJoCo scene of a scene file: the robot's scene (``robot.scene_spec()``) plus the objects.

Everything is added through ``mujoco.MjSpec``. Movable objects get a free joint; a held tool is placed
between the open pads at ``home`` and the gripper's own actuator closes on it (:func:`settle`): it is held
by friction alone, never welded. The checks that a scene can serve its action (every needed role bound,
with the capabilities the action asks for, every object within the arm's reach) run before the physics
starts, each a located error naming the scene file's key.

Contact parameters, and why:
- Object geoms have ``priority 0``, the pads ``1`` (robot model) and the table top ``-1``: a grasp uses the
  pad's friction, stiffness and torsional friction (condim 4), and an object sliding on the table uses the
  object's friction, as written in the scene file (MuJoCo otherwise takes the element-wise maximum).
- Every object body's origin is the centre of its bounding box, so ``SceneObject.position`` / ``top_z``
  mean what the primitives take them to mean, also for covers, containers and the table top.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from secrun.exceptions import SceneError, SecrunError
from secrun.paths import ACTIONS
from secrun.sim.controller import Controller
from secrun.sim.ik import IK, tcp_down
from secrun.sim.objects import SceneObject
from secrun.sim.robot import (
    BASE_BODY,
    CAMERA,
    FINGER_JOINTS,
    GRIPPER_MAX_OPENING,
    HOME_KEY,
    TABLE_TOP_Z,
    WORKSPACE_MAX_HEIGHT,
    WORKSPACE_X,
    WORKSPACE_Y,
    Robot,
    scene_spec,
)
from secrun.spec import Action, Capability, Role, load_action
from secrun.spec.scene import BUILTIN_SHAPES, ObjectShape, ObjectSpec, Scene, Variation

GEOM = mujoco.mjtGeom
#: The table's body and top geom in the robot scene.
TABLE_BODY, TABLE_TOP = "table", "table_top"
#: Name of the camera a scene file defines (the robot scene's own is ``scene_camera``).
SCENE_FILE_CAMERA = "scene_file_camera"
#: Wall segments of a cover or container (a 12-gon is round enough for a pad or a spoon).
WALL_SEGMENTS = 12
#: Geom group of objects (what the camera's ray casts see; the robot's geoms are in groups 2 and 3).
OBJECT_GROUP = 0
#: Content volumes are drawn but never collide.
CONTENT_GROUP = 1
#: Contact parameters of a held tool: the pads' (robots/kuka_lwr4/lwr4.xml, class "pad").
HELD_SOLREF = (0.004, 1.0)
HELD_SOLIMP = (0.95, 0.99, 0.001, 0.5, 2.0)
#: Clearance a cover needs around the object it stands over [m].
COVER_CLEARANCE = 0.002


@dataclass(frozen=True)
class Placement:
    """An object's drawn pose and scale: the scene file's pose plus the randomised offsets."""

    x: float
    y: float
    yaw: float  # [rad]
    scale: float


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
        _check_roles(scene, action)
    spec = scene_spec()
    bound = scene.objects.bound()
    _check_names(scene, spec, bound)
    placements = _draw(scene, rng)
    goal = _draw_goal(scene, rng)
    sizes = {role: _scaled(spec_, placements.get(role)) for role, spec_ in bound.items()}
    rests = _rest_heights(scene, sizes)
    for role, obj in bound.items():
        if obj.held and _half_extents(obj, sizes[role])[1] * 2 >= GRIPPER_MAX_OPENING:
            raise scene.error(
                ("objects", role.value, "size"),
                "too-wide",
                f"objects.{role.value}: {obj.name} is {2 * _half_extents(obj, sizes[role])[1]:.3f} m across "
                f"the fingers; the gripper opens {GRIPPER_MAX_OPENING} m",
            )
    with _mujoco_rejects(scene):
        _place_robot(spec, scene)
        table = _prepare_table(spec)
        tcp = _home_tcp(spec) if any(s.held for s in bound.values()) else None
        for role, obj in bound.items():
            if obj.shape in BUILTIN_SHAPES or obj.shape is ObjectShape.CONTENT:
                continue
            if obj.held:
                assert tcp is not None
                _add_held_tool(spec, obj, sizes[role], tcp)
            else:
                _add_object(spec, obj, sizes[role], placements[role], rests[role])
        for obj in bound.values():
            if obj.shape is ObjectShape.CONTENT:
                assert obj.inside is not None
                _add_content(spec, obj, bound[obj.inside], sizes[obj.inside])
        camera_name = _add_camera(spec, scene)
        _add_contact_sensors(spec, bound)
        model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY))
    robot = Robot(model)
    objects = {role: _scene_object(model, role, obj, sizes[role], table) for role, obj in bound.items()}
    opening = robot.opening(data)
    built = BuiltScene(
        scene,
        action,
        spec,
        model,
        data,
        robot,
        IK(robot),
        objects,
        goal,
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera_name),
        placements,
        opening,
        _contact_sensor_addresses(model, bound),
    )
    tool = built.held_tool()
    if tool is not None:
        # Pads just touching the tool and the actuator squeezing from the first step: the grip builds up in
        # a few milliseconds, before gravity has moved the tool measurably.
        for name in FINGER_JOINTS:
            data.qpos[model.joint(name).qposadr[0]] = tool.half_size[1]
        built.gripper_opening = 0.0
        data.ctrl[robot.gripper_ctrl] = 0.0
    mujoco.mj_forward(model, data)
    _check_reach(built, randomised=rng is not None)
    return built


def settle(built: BuiltScene, controller: Controller | None = None, duration: float = 0.5) -> Controller:
    """Let the scene come to rest at ``home`` (the gripper squeezing a held tool), and check that it did.

    Args:
        built: a freshly built scene.
        controller: the controller to hold home with (default: a new one on ``built.data``).
        duration: simulated time to settle [s].

    Returns:
        The controller, holding ``home`` with ``gripper_opening`` commanded.

    Raises:
        SceneError: MuJoCo warned (unstable contacts), a held tool is not gripped by both pads, or an
            object is still moving at the end (it does not rest on anything).
    """
    robot, model, data = built.robot, built.model, built.data
    if controller is None:
        controller = Controller(robot, data)
    controller.set_reference(robot.home, label="settle")
    controller.set_gripper(built.gripper_opening)
    controller.run(duration)
    warned = [w for w, stat in zip(mujoco.mjtWarning.__members__, data.warning, strict=False) if stat.number]
    if warned:
        raise SceneError(f"scene of {built.scene.action}: MuJoCo warned while settling: {', '.join(warned)}")
    tool = built.held_tool()
    if tool is not None:
        grasp_held_tool(built, controller, duration=0.0)
    for role, obj in built.objects.items():
        if obj.kind in (ObjectShape.HAND.value, ObjectShape.TABLE.value, ObjectShape.CONTENT.value):
            continue
        speed = float(np.linalg.norm(_body_velocity(model, data, obj.body)))
        if speed > 0.01:
            raise SceneError(
                f"scene of {built.scene.action}: {obj.name} ({role.value}) still moves at {speed:.3f} m/s "
                f"after {duration} s; it does not rest on anything"
            )
    return controller


def grasp_held_tool(built: BuiltScene, controller: Controller, duration: float = 0.3) -> None:
    """Close the gripper on the held tool with its actuator, step physics, and check both pads grip it.

    Raises:
        SceneError: a pad does not touch the tool above the action's touch threshold.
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
        raise SceneError(
            f"scene of {built.scene.action}: the pads do not grip the held {tool.name} "
            f"(touch {left:.1f} N / {right:.1f} N, need > {threshold} N); is it "
            f"{2 * tool.half_size[1]:.3f} m thick across the fingers, under the {GRIPPER_MAX_OPENING} m "
            "stroke?"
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


# --- checks -------------------------------------------------------------------------------------------


def _check_roles(scene: Scene, action: Action) -> None:
    bound = scene.objects.bound()
    for role in Role:
        if not action.roles.used(role):
            continue
        obj = bound.get(role)
        needs = action.roles.of(role)
        if obj is None:
            raise scene.error(
                ("objects",),
                "unbound-role",
                f"objects: {action.name} needs {role.value} ({', '.join(c.value for c in needs)}), "
                f"but the scene binds only {', '.join(r.value for r in bound) or 'nothing'}",
                key=True,
            )
        offers = obj.offers()
        missing = [c.value for c in needs if c not in offers and c is not Capability.OBJECT]
        if missing:
            raise scene.error(
                ("objects", role.value),
                "missing-capability",
                f"objects.{role.value}: {obj.name} offers {', '.join(c.value for c in offers) or 'nothing'}"
                f"; {action.name} needs its {role.value} to be {', '.join(missing)}",
            )


#: Body, geom, site and joint names of the robot scene a scene object must not take (MuJoCo names must be
#: unique, and secrun finds the gripper, the pads, the table top, ... by name).
_ROBOT_KINDS = {"bodies": "body", "geoms": "geom", "sites": "site", "joints": "joint"}
#: Names the builder gives elements of its own, by kind: the scene file's camera, and the prefix of the
#: contact sensors (:data:`CONTACT_SENSOR`).
_BUILDER_NAMES = {"camera": (SCENE_FILE_CAMERA,)}
_BUILDER_PREFIX = "secrun_"


def _check_names(scene: Scene, spec: mujoco.MjSpec, bound: dict[Role, ObjectSpec]) -> None:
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
    """The MuJoCo names building ``obj`` gives, by part in words (the same names the ``_add_*`` use)."""
    if obj.shape in BUILTIN_SHAPES:
        return {}  # the hand and the table are the robot scene's own
    name = obj.name
    out = {"body": name}
    if obj.shape is ObjectShape.CONTENT:
        return out | {"geom": name}
    if obj.held or not obj.fixed:
        out["free joint"] = _free_joint(name)
    if obj.shape in (ObjectShape.COVER, ObjectShape.CONTAINER):
        cap, *walls = _shell_names(name, closed_top=obj.shape is ObjectShape.COVER)
        out["top geom" if obj.shape is ObjectShape.COVER else "floor geom"] = cap
        out |= {f"wall geom {i}": wall for i, wall in enumerate(walls)}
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


@contextmanager
def _mujoco_rejects(scene: Scene) -> Iterator[None]:
    """Turns MjSpec's own ValueError (a repeated name, a value it refuses) into a SceneError.

    A SpecError is a ValueError too, and is already located: it passes unchanged.
    """
    try:
        yield
    except SecrunError:
        raise
    except ValueError as err:
        raise SceneError(f"MuJoCo cannot build the scene of {scene.action}: {err}") from err


def _check_reach(built: BuiltScene, randomised: bool) -> None:
    """Every placed object and the goal lie in the table workspace and a top grasp of them is reachable.

    A randomised variant that leaves the workspace is blamed on the ``randomize`` range, not the pose.
    """
    scene, data = built.scene, built.data
    base = built.model.body(BASE_BODY).id
    base_pos, base_rot = data.xpos[base], data.xmat[base].reshape(3, 3)
    points: list[tuple[tuple, str, np.ndarray]] = []
    for role, obj in built.objects.items():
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
        local = base_rot.T @ (point - base_pos)
        inside = WORKSPACE_X[0] <= local[0] <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= local[1] <= WORKSPACE_Y[1]
        if not inside or local[2] > WORKSPACE_MAX_HEIGHT:
            raise scene.error(
                where,
                "out-of-reach",
                f"{what} at ({local[0]:.3f}, {local[1]:.3f}, {local[2]:.3f}) m from the robot base "
                f"is outside the workspace x {list(WORKSPACE_X)}, y {list(WORKSPACE_Y)}, "
                f"height <= {WORKSPACE_MAX_HEIGHT} m",
            )
        why = built.ik.why_unreachable(point + np.array([0.0, 0.0, 0.1]), tcp_down())
        if why is not None:
            raise scene.error(where, "out-of-reach", f"{what}: the hand cannot reach above it: {why}")


# --- layout -------------------------------------------------------------------------------------------


def _uniform(rng: np.random.Generator | None, bounds: tuple[float, float] | None, default: float) -> float:
    if rng is None or bounds is None:
        return default
    return float(rng.uniform(bounds[0], bounds[1]))


def _draw(scene: Scene, rng: np.random.Generator | None) -> dict[Role, Placement]:
    """The pose and scale of each placed object (nominal without ``rng``), in a fixed draw order."""
    out = {}
    for role, obj in scene.objects.bound().items():
        variation = scene.randomize.of(role.value) or Variation()
        dx = _uniform(rng, variation.x, 0.0)
        dy = _uniform(rng, variation.y, 0.0)
        dyaw = _uniform(rng, variation.yaw, 0.0)
        scale = _uniform(rng, variation.size, 1.0)
        pose = obj.pose
        x, y, yaw = (pose.pos[0], pose.pos[1], pose.yaw) if pose is not None else (0.0, 0.0, 0.0)
        out[role] = Placement(x + dx, y + dy, np.radians(yaw + dyaw), scale)
    for role, obj in scene.objects.bound().items():
        if obj.pose is not None and obj.pose.rests_on is not None:  # offsets from the object below
            below, own = out[obj.pose.rests_on], out[role]
            out[role] = Placement(below.x + own.x, below.y + own.y, own.yaw, own.scale)
    return out


def _draw_goal(scene: Scene, rng: np.random.Generator | None) -> np.ndarray | None:
    if scene.goal is None:
        return None
    variation = scene.randomize.goal or Variation()
    return np.array(
        [
            scene.goal[0] + _uniform(rng, variation.x, 0.0),
            scene.goal[1] + _uniform(rng, variation.y, 0.0),
            TABLE_TOP_Z,
        ]
    )


def _scaled(obj: ObjectSpec, placement: Placement | None) -> tuple[float, ...]:
    scale = placement.scale if placement is not None else 1.0
    return tuple(v * scale for v in obj.size) if obj.size else ()


def _half_extents(obj: ObjectSpec, size: tuple[float, ...]) -> np.ndarray:
    """Half extents of the bounding box in the body frame [m]."""
    if obj.shape is ObjectShape.BOX:
        return np.array(size) / 2
    if obj.shape is ObjectShape.SPHERE:
        return np.full(3, size[0] / 2)
    return np.array([size[0] / 2, size[0] / 2, size[1] / 2])


def _rest_heights(scene: Scene, sizes: dict[Role, tuple[float, ...]]) -> dict[Role, float]:
    """World z of each placed object's bottom: the table, or the top of what it rests on."""
    bound = scene.objects.bound()
    out: dict[Role, float] = {}
    for role, obj in bound.items():
        if obj.pose is None:
            continue
        below = obj.pose.rests_on
        if below is None:
            out[role] = TABLE_TOP_Z
            continue
        under = _half_extents(bound[below], sizes[below])
        if obj.shape is ObjectShape.COVER:
            # A cover stands over the object, on the same surface, and must clear it all round.
            inner = sizes[role][0] / 2 - obj.wall
            inner_height = sizes[role][1] - obj.wall
            reach = (
                float(np.hypot(under[0], under[1]))
                if bound[below].shape is ObjectShape.BOX
                else float(under[0])
            )
            if inner < reach + COVER_CLEARANCE or inner_height < 2 * under[2] + COVER_CLEARANCE:
                raise scene.error(
                    ("objects", role.value, "size"),
                    "cover-too-small",
                    f"objects.{role.value}: {obj.name} (inside {2 * inner:.3f} m wide, {inner_height:.3f} m "
                    f"high) cannot stand over {bound[below].name} ({2 * reach:.3f} m across, "
                    f"{2 * under[2]:.3f} m high)",
                )
            out[role] = TABLE_TOP_Z
        else:
            out[role] = TABLE_TOP_Z + 2 * float(under[2])
    return out


# --- building -----------------------------------------------------------------------------------------


def _yaw_quat(yaw: float) -> list[float]:
    return [float(np.cos(yaw / 2)), 0.0, 0.0, float(np.sin(yaw / 2))]


def _place_robot(spec: mujoco.MjSpec, scene: Scene) -> None:
    base = spec.body(BASE_BODY)
    base.pos = list(scene.robot.pos)
    base.quat = _yaw_quat(np.radians(scene.robot.yaw))


def _prepare_table(spec: mujoco.MjSpec) -> np.ndarray:
    """Move the table body's origin to the centre of its top (geoms kept in place); returns its half size."""
    table = spec.body(TABLE_BODY)
    top = spec.geom(TABLE_TOP)
    centre = np.array(top.pos, dtype=float)
    table.pos = list(np.array(table.pos) + centre)
    for geom in table.geoms:
        geom.pos = list(np.array(geom.pos) - centre)
    top.priority = -1  # objects' own friction governs how they slide on it
    return np.array(top.size, dtype=float)


def _home_tcp(spec: mujoco.MjSpec) -> tuple[np.ndarray, np.ndarray]:
    """The TCP pose at ``home`` of the robot as placed in ``spec`` (compiled on a copy)."""
    model = spec.copy().compile()
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, HOME_KEY))
    mujoco.mj_kinematics(model, data)
    site = model.site("tcp").id
    return data.site_xpos[site].copy(), data.site_xmat[site].reshape(3, 3).copy()


def _geom_kwargs(obj: ObjectSpec) -> dict:
    kwargs = {
        "group": OBJECT_GROUP,
        "priority": 0,
        "friction": [obj.friction, 0.005, 0.0001],
        "rgba": list(obj.rgba),
    }
    if obj.held:
        # A held tool ties with the pads (priority 1) and shares their stiff contact, so the grip keeps the
        # pad's friction and stiffness, while against objects its own (low) friction wins: a knife slides.
        kwargs.update(priority=1, condim=4, solref=list(HELD_SOLREF), solimp=list(HELD_SOLIMP))
    return kwargs


def _free_joint(name: str) -> str:
    """The name of a movable object's free joint."""
    return f"{name}_free"


def _shell_names(name: str, closed_top: bool) -> list[str]:
    """The geom names of a cover's or container's shell: its top (or floor), then its wall segments."""
    return [f"{name}_{'top' if closed_top else 'floor'}"] + [f"{name}_wall_{i}" for i in range(WALL_SEGMENTS)]


def _shell(
    body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...], closed_top: bool
) -> list[mujoco.MjsGeom]:
    """A thin-walled cylinder (cover: closed top, container: closed bottom) centred on the body origin."""
    radius, half_h, wall = size[0] / 2, size[1] / 2, obj.wall
    kwargs = _geom_kwargs(obj)
    cap_z = half_h - wall / 2 if closed_top else -half_h + wall / 2
    cap_name, *wall_names = _shell_names(obj.name, closed_top)
    geoms = [
        body.add_geom(
            name=cap_name,
            type=GEOM.mjGEOM_CYLINDER,
            size=[radius, wall / 2, 0],
            pos=[0, 0, cap_z],
            **kwargs,
        )
    ]
    wall_half_h = half_h - wall / 2
    wall_z = -wall / 2 if closed_top else wall / 2
    half_width = radius * np.tan(np.pi / WALL_SEGMENTS)
    for i, wall_name in enumerate(wall_names):
        angle = 2 * np.pi * i / WALL_SEGMENTS
        r = radius - wall / 2
        geoms.append(
            body.add_geom(
                name=wall_name,
                type=GEOM.mjGEOM_BOX,
                size=[wall / 2, half_width, wall_half_h],
                pos=[r * np.cos(angle), r * np.sin(angle), wall_z],
                quat=_yaw_quat(angle),
                **kwargs,
            )
        )
    return geoms


def _volume(geom: mujoco.MjsGeom) -> float:
    s = geom.size
    if geom.type == GEOM.mjGEOM_BOX:
        return 8 * s[0] * s[1] * s[2]
    if geom.type == GEOM.mjGEOM_CYLINDER:
        return np.pi * s[0] ** 2 * 2 * s[1]
    return 4 / 3 * np.pi * s[0] ** 3


def _solid(body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...]) -> list[mujoco.MjsGeom]:
    kwargs = _geom_kwargs(obj)
    if obj.shape is ObjectShape.BOX:
        return [body.add_geom(name=obj.name, type=GEOM.mjGEOM_BOX, size=[v / 2 for v in size], **kwargs)]
    if obj.shape is ObjectShape.CYLINDER:
        return [
            body.add_geom(
                name=obj.name, type=GEOM.mjGEOM_CYLINDER, size=[size[0] / 2, size[1] / 2, 0], **kwargs
            )
        ]
    if obj.shape is ObjectShape.SPHERE:
        return [body.add_geom(name=obj.name, type=GEOM.mjGEOM_SPHERE, size=[size[0] / 2, 0, 0], **kwargs)]
    return _shell(body, obj, size, closed_top=obj.shape is ObjectShape.COVER)


def _fill(body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...]) -> None:
    geoms = _solid(body, obj, size)
    # The scene file gives the mass; spread it over the geoms by volume (exact for non-overlapping walls).
    density = obj.mass / sum(_volume(g) for g in geoms)
    for geom in geoms:
        geom.density = density


def _add_object(
    spec: mujoco.MjSpec, obj: ObjectSpec, size: tuple[float, ...], at: Placement, rest_z: float
) -> None:
    half = _half_extents(obj, size)
    body = spec.worldbody.add_body(name=obj.name, pos=[at.x, at.y, rest_z + half[2]], quat=_yaw_quat(at.yaw))
    if not obj.fixed:
        body.add_freejoint(name=_free_joint(obj.name))
    _fill(body, obj, size)


def _add_held_tool(
    spec: mujoco.MjSpec, obj: ObjectSpec, size: tuple[float, ...], tcp: tuple[np.ndarray, np.ndarray]
) -> None:
    """The tool upright between the pads: its top ``grip`` above the TCP, along the approach axis."""
    half = _half_extents(obj, size)
    pos, rot = tcp
    approach = rot[:, 2]
    centre = pos + approach * (half[2] - obj.grip)
    # Tool axes: x along the TCP's x, y along the finger stroke, z up (against the approach).
    frame = np.column_stack((rot[:, 0], -rot[:, 1], -approach))
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, frame.flatten())
    body = spec.worldbody.add_body(name=obj.name, pos=list(centre), quat=list(quat))
    body.add_freejoint(name=_free_joint(obj.name))
    _fill(body, obj, size)


def _add_content(
    spec: mujoco.MjSpec, obj: ObjectSpec, container: ObjectSpec, size: tuple[float, ...]
) -> None:
    """A non-colliding cylinder filling the container's inside to ``fill`` of its depth, moving with it."""
    radius = size[0] / 2 - container.wall - 0.001
    depth = size[1] - container.wall
    height = obj.fill * depth
    floor_z = -size[1] / 2 + container.wall
    body = spec.body(container.name).add_body(name=obj.name, pos=[0, 0, floor_z + height / 2])
    geom = body.add_geom(
        name=obj.name,
        type=GEOM.mjGEOM_CYLINDER,
        size=[radius, height / 2, 0],
        contype=0,
        conaffinity=0,
        group=CONTENT_GROUP,
        rgba=list(obj.rgba),
    )
    geom.density = obj.mass / _volume(geom)


#: Name of the contact sensor that counts contacts between a role's object (or a pad) and another role's.
CONTACT_SENSOR = "secrun_contact_{first}_{second}"


def _contact_sides(
    bound: dict[Role, ObjectSpec],
) -> list[tuple[str, Role, mujoco.mjtObj, str, mujoco.mjtObj, str]]:
    """(first, second, objtype 1, name 1, objtype 2, name 2) of every sensed contact pair."""
    obj = mujoco.mjtObj
    sides: dict[Role, tuple[mujoco.mjtObj, str]] = {}
    for role, spec_ in bound.items():
        if spec_.shape is ObjectShape.HAND:
            sides[role] = (obj.mjOBJ_XBODY, "gripper")  # the gripper's subtree: palm, fingers and pads
        elif spec_.shape is ObjectShape.TABLE:
            sides[role] = (obj.mjOBJ_BODY, TABLE_BODY)
        elif spec_.shape is not ObjectShape.CONTENT:
            sides[role] = (obj.mjOBJ_BODY, spec_.name)
    out = []
    roles = list(sides)
    for i, a in enumerate(roles):
        for b in roles[i + 1 :]:
            out.append((a.value, b, *sides[a], *sides[b]))
    hand = bound.get(Role.TOOL)
    if hand is not None and hand.shape is ObjectShape.HAND:
        for pad in ("left_pad", "right_pad"):
            out += [(pad, b, obj.mjOBJ_GEOM, pad, *sides[b]) for b in roles if b is not Role.TOOL]
    return out


def _add_contact_sensors(spec: mujoco.MjSpec, bound: dict[Role, ObjectSpec]) -> None:
    """MuJoCo contact sensors (data "found") for every pair of roles and every pad × role.

    They are evaluated in C inside ``mj_step``, so sensing reads touching flags from ``sensordata`` instead
    of scanning ``data.contact`` in Python.
    """
    for first, second, type1, name1, type2, name2 in _contact_sides(bound):
        sensor = spec.add_sensor(
            name=CONTACT_SENSOR.format(first=first, second=second.value), type=mujoco.mjtSensor.mjSENS_CONTACT
        )
        sensor.objtype, sensor.objname, sensor.reftype, sensor.refname = type1, name1, type2, name2
        sensor.intprm = [1, 0, 1]  # data = found, no reduction, one slot: the number of matching contacts


def _contact_sensor_addresses(
    model: mujoco.MjModel, bound: dict[Role, ObjectSpec]
) -> dict[tuple[str, Role], int]:
    out = {}
    for first, second, *_ in _contact_sides(bound):
        sensor = model.sensor(CONTACT_SENSOR.format(first=first, second=second.value))
        out[(first, second)] = int(model.sensor_adr[sensor.id])
    return out


def _add_camera(spec: mujoco.MjSpec, scene: Scene) -> str:
    if scene.camera is None:
        return CAMERA
    pos, lookat = np.array(scene.camera.pos), np.array(scene.camera.lookat)
    back = pos - lookat
    if np.linalg.norm(back) < 1e-6:
        raise scene.error(
            ("camera", "lookat"), "bad-value", "camera.lookat: the camera cannot look at itself"
        )
    z = back / np.linalg.norm(back)
    x = np.cross([0.0, 0.0, 1.0], z)
    if np.linalg.norm(x) < 1e-6:
        x = np.array([0.0, 1.0, 0.0])  # looking straight down: image x along world y
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.column_stack((x, y, z)).flatten())
    spec.worldbody.add_camera(name=SCENE_FILE_CAMERA, pos=list(pos), quat=list(quat), fovy=scene.camera.fovy)
    return SCENE_FILE_CAMERA


def _scene_object(
    model: mujoco.MjModel, role: Role, obj: ObjectSpec, size: tuple[float, ...], table_half: np.ndarray
) -> SceneObject:
    caps = obj.offers()
    if obj.shape is ObjectShape.HAND:
        body = model.body("gripper").id
        geoms = _subtree_geoms(model, body, colliding=True)
        return SceneObject(
            role,
            obj.name,
            body,
            geoms,
            "box",
            np.array([0.03, 0.075, 0.075]),
            caps,
            visual_geoms=_subtree_geoms(model, body, colliding=False),
            kind=obj.shape.value,
        )
    if obj.shape is ObjectShape.TABLE:
        body = model.body(TABLE_BODY).id
        top = (model.geom(TABLE_TOP).id,)
        return SceneObject(
            role, obj.name, body, top, "box", table_half.copy(), caps, visual_geoms=top, kind=obj.shape.value
        )
    body = model.body(obj.name).id
    own = tuple(int(g) for g in np.flatnonzero(model.geom_bodyid == body))
    if obj.shape is ObjectShape.CONTENT:
        half = np.array([model.geom_size[own[0], 0]] * 2 + [model.geom_size[own[0], 1]])
        return SceneObject(
            role, obj.name, body, (), "cylinder", half, caps, visual_geoms=own, kind=obj.shape.value
        )
    shape = (
        "box" if obj.shape is ObjectShape.BOX else "sphere" if obj.shape is ObjectShape.SPHERE else "cylinder"
    )
    return SceneObject(
        role,
        obj.name,
        body,
        own,
        shape,
        _half_extents(obj, size),
        caps,
        inner_radius=(size[0] / 2 - obj.wall) if obj.inner_radius is not None else None,
        held=obj.held,
        visual_geoms=own,
        kind=obj.shape.value,
    )


def _subtree_geoms(model: mujoco.MjModel, root: int, colliding: bool) -> tuple[int, ...]:
    bodies = [b for b in range(model.nbody) if _descends(model, b, root)]
    mask = np.isin(model.geom_bodyid, bodies)
    collide = (model.geom_contype != 0) | (model.geom_conaffinity != 0)
    mask &= collide if colliding else ~collide
    return tuple(int(g) for g in np.flatnonzero(mask))


def _descends(model: mujoco.MjModel, body: int, root: int) -> bool:
    while body > 0:
        if body == root:
            return True
        body = int(model.body_parentid[body])
    return body == root


def _body_velocity(model: mujoco.MjModel, data: mujoco.MjData, body: int) -> np.ndarray:
    vel = np.zeros(6)
    mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
    return vel[3:]


__all__ = ("BuiltScene", "Placement", "build_scene", "grasp_held_tool", "scene_action", "settle")
