"""What moves along with an object that a fault moves, knocks or removes, decided from the scene as it is
sensed now (contacts and poses), not from the scene file.

An object **carries** the movable objects that stand on its top or inside it (a cube on an open box's
floor, a cup on a bucket), touching it, and, transitively, what those carry; the object the hand holds is
carried by nothing. Its **stack** is what moves with it when it is shifted on its support: from the lowest
movable object it stands on or in (unless the hand holds it), everything that one carries and whatever a
cover among them hides. A liquid is a body inside its container and moves with it by itself.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import mujoco
import numpy as np

from secrun.sim.objects import SceneObject
from secrun.sim.primitives.positions import held_object
from secrun.spec import Role

if TYPE_CHECKING:
    from secrun.sim.world import MujocoWorld

#: An object rests on another when its bottom is within this of the other's top and they touch [m].
RESTING_TOLERANCE = 0.01
#: The roles that can be carried, moved along or hidden (the tool and the place never are).
OBJECTS = (Role.OBJ1, Role.OBJ2)


def free_joint(model: mujoco.MjModel, obj: SceneObject) -> tuple[int, int] | None:
    """The qpos and qvel addresses of the object's free joint, or None when it has none."""
    joint = int(model.body_jntadr[obj.body])
    if joint < 0 or model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE:
        return None
    return int(model.jnt_qposadr[joint]), int(model.jnt_dofadr[joint])


def movable_objects(world: MujocoWorld) -> list[SceneObject]:
    """The bound objects of obj1 and obj2 that have a free joint (not fixed, not a liquid)."""
    objects = world.built.objects
    return [objects[r] for r in OBJECTS if r in objects and free_joint(world.model, objects[r]) is not None]


def touching(world: MujocoWorld, a: SceneObject, b: SceneObject) -> bool:
    """Whether the contact sensors find ``a`` and ``b`` in contact now."""
    roles = list(Role)
    contact = world.sensing.contacts(world.data)[0]
    return bool(contact[roles.index(a.role), roles.index(b.role)])


def stands_on(world: MujocoWorld, other: SceneObject, obj: SceneObject) -> bool:
    """Whether ``other`` stands on ``obj`` now: touching it, with its bottom at ``obj``'s top or down inside
    its opening (a container's or open box's floor)."""
    data = world.data
    if not touching(world, other, obj):
        return False
    return abs(other.bottom_z(data) - obj.top_z(data)) < RESTING_TOLERANCE or obj.holds(data, other)


def carried_directly(world: MujocoWorld, obj: SceneObject) -> list[SceneObject]:
    """The movable objects standing on or in ``obj`` now, the held one excepted."""
    held = held_object(world.ctx)
    return [o for o in movable_objects(world) if o is not obj and o is not held and stands_on(world, o, obj)]


def carried(world: MujocoWorld, obj: SceneObject) -> list[SceneObject]:
    """Everything ``obj`` carries now, transitively (what stands on or in it, what stands on those, ...)."""
    out: list[SceneObject] = []
    frontier = [obj]
    while frontier:
        for other in carried_directly(world, frontier.pop()):
            if other is not obj and other not in out:
                out.append(other)
                frontier.append(other)
    return out


def support_of(world: MujocoWorld, obj: SceneObject) -> SceneObject | None:
    """The movable object ``obj`` stands on or in now, if any."""
    return next((o for o in movable_objects(world) if obj in carried_directly(world, o)), None)


def covered_by(world: MujocoWorld, cover: SceneObject) -> list[SceneObject]:
    """The movable objects under a cover now (inside its rim, below its top)."""
    if cover.kind != "cover":
        return []
    data, inner = world.data, float(cover.inner_radius or cover.half_size[0])
    out = []
    for other in movable_objects(world):
        if other is cover:
            continue
        apart = float(np.linalg.norm(other.position(data)[:2] - cover.position(data)[:2]))
        if apart < inner and other.top_z(data) <= cover.top_z(data):
            out.append(other)
    return out


def stack(world: MujocoWorld, obj: SceneObject) -> list[SceneObject]:
    """``obj`` with what moves along when it is shifted on its support (see the module docstring); the
    lowest of them first."""
    base = obj
    if obj is not held_object(world.ctx):
        while (below := support_of(world, base)) is not None and below is not obj:
            base = below
    group = [base]
    for member in group:
        for other in (*carried_directly(world, member), *covered_by(world, member)):
            if other not in group and other is not held_object(world.ctx):
                group.append(other)
    return group


def contents(world: MujocoWorld, obj: SceneObject) -> list[SceneObject]:
    """The liquids inside ``obj`` (bodies of its own, which move with it)."""
    parent = world.model.body_parentid
    return [o for o in world.built.objects.values() if o.kind == "content" and parent[o.body] == obj.body]


def container_of(world: MujocoWorld, liquid: SceneObject) -> SceneObject | None:
    """The scene object a liquid is inside (its body's parent), if it is bound."""
    parent = int(world.model.body_parentid[liquid.body])
    return next((o for o in world.built.objects.values() if o.body == parent and o is not liquid), None)


def names(world: MujocoWorld, group: list[SceneObject]) -> str:
    """The group's objects in words, a liquid named with its container: ``bowl (with the soup) and cup``."""
    parts = []
    for obj in group:
        liquids = contents(world, obj)
        parts.append(obj.name + (f" (with the {' and '.join(o.name for o in liquids)})" if liquids else ""))
    return " and ".join(parts)


__all__ = (
    "OBJECTS",
    "RESTING_TOLERANCE",
    "carried",
    "carried_directly",
    "container_of",
    "contents",
    "covered_by",
    "free_joint",
    "movable_objects",
    "names",
    "stack",
    "stands_on",
    "support_of",
    "touching",
)
