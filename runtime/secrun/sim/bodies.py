"""Building a scene's objects into the robot's ``MjSpec``, and reading them back as SceneObjects.

Solids, thin-walled covers and containers, a held tool between the pads, non-colliding content, the scene
file's camera, and MuJoCo contact sensors for every pair of roles; after compiling, each bound role becomes
a :class:`~secrun.sim.objects.SceneObject` (its body, geoms and bounding box).

Contact parameters, and why:
- Object geoms have ``priority 0``, the pads ``1`` (robot model) and the table top ``-1``: a grasp uses the
  pad's friction, stiffness and torsional friction (condim 4), and an object sliding on the table uses the
  object's friction, as written in the scene file (MuJoCo otherwise takes the element-wise maximum).
- The walls, floors and tops of covers, containers and open boxes are stiffer than solids
  (:data:`SHELL_SOLREF`, :data:`SHELL_SOLIMP`): what lands on a 1 mm floor comes to rest on it.
- Every object body's origin is the centre of its bounding box, so ``SceneObject.position`` / ``top_z``
  mean what the primitives take them to mean, also for covers, containers and the table top.
"""

from __future__ import annotations

import mujoco
import numpy as np

from secrun.sim.assembly import compile_model
from secrun.sim.objects import SceneObject
from secrun.sim.shells import SHELL_SHAPES, open_box, shell, yaw_quat
from secrun.spec import Role
from secrun.spec.layout import Placement, half_extents
from secrun.spec.robot import HOME_KEY, RobotDescription
from secrun.spec.scene import OPEN_SHAPES, ObjectShape, ObjectSpec, Scene

GEOM = mujoco.mjtGeom
#: The table's body and top geom in the robot scene.
TABLE_BODY, TABLE_TOP = "table", "table_top"
#: Name of the camera a scene file defines (the robot scene's own is the description's ``camera``).
SCENE_FILE_CAMERA = "scene_file_camera"
#: Geom group of objects (what the camera's ray casts see; the robot's geoms are in groups 2 and 3).
OBJECT_GROUP = 0
#: Content volumes are drawn but never collide.
CONTENT_GROUP = 1
#: Contact parameters of a held tool: those of the shipped robots' pads (their class "pad").
HELD_SOLREF = (0.004, 1.0)
HELD_SOLIMP = (0.95, 0.99, 0.001, 0.5, 2.0)
#: Contact time constant of every object [s] (damping ratio 1). MuJoCo's default, 0.02 s, lets a cube
#: dropped 10 cm sink 1.6 cm into what it lands on: through a container's floor, onto the table beneath it.
#: 5 ms (five physics steps; MuJoCo advises at least two) keeps it to 2.3 mm (tests/sim/test_relations.py).
OBJECT_SOLREF = (0.005, 1.0)
#: Contact time constant and impedance of the thin parts of covers, containers and open boxes: 2 ms (two
#: physics steps, the least MuJoCo advises) and an impedance near 1. An object's contact with them mixes
#: the two (3.5 ms). A 100 g cube dropped 10 cm onto a 1 mm floor passes 0.6 mm past its underside for 6
#: steps (1.3 mm for 13 steps with the solids' contact), and a 20 kg cube rests 0.09 mm into a light box's
#: floor (0.31 mm), less than vision's GAP_INSIDE (secrun.sim.solids; tests/sim/test_floors.py).
SHELL_SOLREF = (0.002, 1.0)
SHELL_SOLIMP = (0.99, 0.99, 0.001, 0.5, 2.0)


def place_robot(spec: mujoco.MjSpec, scene: Scene, robot: RobotDescription) -> None:
    base = spec.body(robot.arm.base)
    base.pos = list(scene.robot.pos)
    base.quat = yaw_quat(np.radians(scene.robot.yaw))


def prepare_table(spec: mujoco.MjSpec) -> np.ndarray:
    """Move the table body's origin to the centre of its top (geoms kept in place); returns its half size."""
    table = spec.body(TABLE_BODY)
    top = spec.geom(TABLE_TOP)
    centre = np.array(top.pos, dtype=float)
    table.pos = list(np.array(table.pos) + centre)
    for geom in table.geoms:
        geom.pos = list(np.array(geom.pos) - centre)
    top.priority = -1  # objects' own friction governs how they slide on it
    return np.array(top.size, dtype=float)


def home_tcp(spec: mujoco.MjSpec, robot: RobotDescription) -> tuple[np.ndarray, np.ndarray]:
    """The TCP pose at home of ``robot`` as placed in ``spec`` (compiled on a copy)."""
    model = compile_model(spec.copy())
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    mujoco.mj_kinematics(model, data)
    site = model.site(robot.gripper.tcp).id
    return data.site_xpos[site].copy(), data.site_xmat[site].reshape(3, 3).copy()


def _geom_kwargs(obj: ObjectSpec) -> dict:
    kwargs = {
        "group": OBJECT_GROUP,
        "priority": 0,
        "friction": [obj.friction, 0.005, 0.0001],
        "rgba": list(obj.rgba),
        "solref": list(OBJECT_SOLREF),
    }
    if obj.shape in SHELL_SHAPES:
        kwargs.update(solref=list(SHELL_SOLREF), solimp=list(SHELL_SOLIMP))
    if obj.held:
        # A held tool ties with the pads (priority 1) and shares their stiff contact, so the grip keeps the
        # pad's friction and stiffness, while against objects its own (low) friction wins: a knife slides.
        kwargs.update(priority=1, condim=4, solref=list(HELD_SOLREF), solimp=list(HELD_SOLIMP))
    return kwargs


def free_joint(name: str) -> str:
    """The name of a movable object's free joint."""
    return f"{name}_free"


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
    if obj.shape is ObjectShape.OPEN_BOX:
        return open_box(body, obj, size, _geom_kwargs(obj))
    return shell(body, obj, size, _geom_kwargs(obj), closed_top=obj.shape is ObjectShape.COVER)


def _fill(body: mujoco.MjsBody, obj: ObjectSpec, size: tuple[float, ...]) -> None:
    geoms = _solid(body, obj, size)
    # The scene file gives the mass; spread it over the geoms by volume (a shell's overlapping strips and
    # walls count their shared volume more than once: a little more of its mass low in a floor).
    density = obj.mass / sum(_volume(g) for g in geoms)
    for geom in geoms:
        geom.density = density


def add_object(
    spec: mujoco.MjSpec, obj: ObjectSpec, size: tuple[float, ...], at: Placement, rest_z: float
) -> None:
    half = half_extents(obj, size)
    body = spec.worldbody.add_body(name=obj.name, pos=[at.x, at.y, rest_z + half[2]], quat=yaw_quat(at.yaw))
    if not obj.fixed:
        body.add_freejoint(name=free_joint(obj.name))
    _fill(body, obj, size)


def add_held_tool(
    spec: mujoco.MjSpec, obj: ObjectSpec, size: tuple[float, ...], tcp: tuple[np.ndarray, np.ndarray]
) -> None:
    """The tool upright between the pads: its top ``grip`` above the TCP, along the approach axis."""
    half = half_extents(obj, size)
    pos, rot = tcp
    approach = rot[:, 2]
    centre = pos + approach * (half[2] - obj.grip)
    # Tool axes: x along the TCP's x, y along the finger stroke, z up (against the approach).
    frame = np.column_stack((rot[:, 0], -rot[:, 1], -approach))
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, frame.flatten())
    body = spec.worldbody.add_body(name=obj.name, pos=list(centre), quat=list(quat))
    body.add_freejoint(name=free_joint(obj.name))
    _fill(body, obj, size)


def add_content(spec: mujoco.MjSpec, obj: ObjectSpec, container: ObjectSpec, size: tuple[float, ...]) -> None:
    """A non-colliding cylinder filling the container's inside to ``fill`` of its depth, moving with it."""
    radius = size[0] / 2 - container.wall - 0.001
    depth = size[1] - container.floor_thickness
    height = obj.fill * depth
    floor_z = -size[1] / 2 + container.floor_thickness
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


def add_camera(spec: mujoco.MjSpec, scene: Scene, robot: RobotDescription) -> str:
    """The camera that decides what is hidden: the scene file's, added to ``spec``, or the robot scene's."""
    if scene.camera is None:
        return robot.camera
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


def scene_object(
    model: mujoco.MjModel,
    role: Role,
    obj: ObjectSpec,
    size: tuple[float, ...],
    table_half: np.ndarray,
    robot: RobotDescription,
) -> SceneObject:
    caps = obj.offers()
    if obj.shape is ObjectShape.HAND:
        body = model.body(robot.gripper.body).id
        geoms = subtree_geoms(model, body, colliding=True)
        return SceneObject(
            role,
            obj.name,
            body,
            geoms,
            "box",
            np.array(robot.gripper.bounds),
            caps,
            visual_geoms=subtree_geoms(model, body, colliding=False),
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
        "box"
        if obj.shape in (ObjectShape.BOX, ObjectShape.OPEN_BOX)
        else "sphere"
        if obj.shape is ObjectShape.SPHERE
        else "cylinder"
    )
    return SceneObject(
        role,
        obj.name,
        body,
        own,
        shape,
        half_extents(obj, size),
        caps,
        inner_radius=(size[0] / 2 - obj.wall) if obj.inner_radius is not None else None,
        opening=_opening(obj, size),
        floor=obj.floor_thickness if obj.shape in OPEN_SHAPES else 0.0,
        held=obj.held,
        visual_geoms=own,
        kind=obj.shape.value,
    )


def _opening(obj: ObjectSpec, size: tuple[float, ...]) -> np.ndarray | None:
    """Half extents (x, y) of a container's or open box's inside, body frame [m]; None without one."""
    if obj.shape is ObjectShape.OPEN_BOX:
        return np.array([size[0] / 2 - obj.wall, size[1] / 2 - obj.wall])
    if obj.shape is ObjectShape.CONTAINER:
        return np.full(2, size[0] / 2 - obj.wall)
    return None


def subtree_geoms(model: mujoco.MjModel, root: int, colliding: bool) -> tuple[int, ...]:
    """The geoms of body ``root`` and every body below it: the colliding ones, or the others."""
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


__all__ = (
    "CONTENT_GROUP",
    "HELD_SOLIMP",
    "HELD_SOLREF",
    "OBJECT_GROUP",
    "SCENE_FILE_CAMERA",
    "TABLE_BODY",
    "TABLE_TOP",
    "add_camera",
    "add_content",
    "add_held_tool",
    "add_object",
    "free_joint",
    "home_tcp",
    "place_robot",
    "prepare_table",
    "scene_object",
    "subtree_geoms",
)
