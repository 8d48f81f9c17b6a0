"""The one builder of a world's MuJoCo model: the robot's scene plus the objects, their contents, the camera,
the contact sensors and the fixtures, compiled and at ``home``.

A single action's scene (:func:`secrun.sim.scene.build_scene`, objects keyed by role) and a task's world
(:func:`secrun.sim.task_scene.build_task_world`, objects keyed by name) differ only in where their objects
come from and where a problem is located; both lay their objects out (:mod:`secrun.spec.layout`) and hand
them here as :class:`Part` s, so every world is built in the same order by the same code.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from contextlib import AbstractContextManager
from dataclasses import dataclass
from typing import Any

import mujoco

from secrun.sim.assembly import compile_model
from secrun.sim.bodies import (
    add_camera,
    add_content,
    add_held_tool,
    add_object,
    home_tcp,
    place_robot,
    prepare_table,
    scene_object,
)
from secrun.sim.contact_sensors import ContactPair, add_contact_sensors, contact_sensor_addresses
from secrun.sim.fixtures import Fixtures, add_fixtures
from secrun.sim.ik import IK
from secrun.sim.objects import SceneObject
from secrun.sim.robot import Robot
from secrun.spec import Role
from secrun.spec.layout import Placement
from secrun.spec.robot import HOME_KEY, RobotDescription
from secrun.spec.scene import BUILTIN_SHAPES, ObjectShape, ObjectSpec, Scene

__all__ = ("Part", "WorldModel", "build_world_model")

#: Where a problem met while building the part of key (None: no part) is located: a context manager that
#: turns what MuJoCo or arithmetic raises into a located error.
Rejects = Callable[[str | None], AbstractContextManager[None]]


@dataclass(frozen=True)
class Part:
    """One object of a world.

    Attributes:
        key: how the world names it (a role's name for a scene, the object's name for a task).
        spec: its file model. size: its drawn size. placement: its drawn pose (None: a held tool, or a
        built-in hand or table, or content). rest: the height its pose rests at [m]. held: it starts in the
        hand. container: the part that holds it (content only).
    """

    key: str
    spec: ObjectSpec
    size: tuple[float, ...]
    placement: Placement | None = None
    rest: float = 0.0
    held: bool = False
    container: Part | None = None


@dataclass
class WorldModel:
    """A compiled world at ``home``: MjSpec, model and state, the robot and its IK, the camera that decides
    what is hidden, every part's :class:`SceneObject` by key, the contact sensors' addresses, the fixtures."""

    spec: mujoco.MjSpec
    model: mujoco.MjModel
    data: mujoco.MjData
    robot: Robot
    ik: IK
    camera: int
    objects: dict[str, SceneObject]
    contact_sensors: dict[tuple[str, Any], int]
    fixtures: Fixtures


def build_world_model(
    scene: Scene,
    description: RobotDescription,
    spec: mujoco.MjSpec,
    parts: Sequence[Part],
    sensed: Sequence[ContactPair],
    rejects: Rejects,
    role: Callable[[str], Role] = lambda key: Role.OBJ1,
) -> WorldModel:
    """Adds ``parts`` to the robot's scene ``spec``, then the camera, the contact sensors ``sensed`` and the
    fixtures of every movable part, and compiles it.

    Args:
        scene: the scene file's model (its robot pose and camera; a task's world scene).
        description: the robot. spec: its scene's MjSpec (names already checked against the parts').
        parts: the objects, built in order (content after the containers).
        sensed: the contact sensors to add (:func:`secrun.sim.contact_sensors.contact_pairs`).
        rejects: where a problem with a part (or with none) is located.
        role: the role each part's SceneObject carries (a task's objects carry none of meaning).
    """
    with rejects(None):
        place_robot(spec, scene, description)
        table = prepare_table(spec)
        tcp = home_tcp(spec, description) if any(p.held for p in parts) else None
        for part in parts:
            if part.spec.shape in BUILTIN_SHAPES or part.spec.shape is ObjectShape.CONTENT:
                continue
            with rejects(part.key):
                if part.held:
                    assert tcp is not None
                    add_held_tool(spec, part.spec, part.size, tcp)
                else:
                    assert part.placement is not None, f"{part.key} has no pose"
                    add_object(spec, part.spec, part.size, part.placement, part.rest)
        for part in parts:
            if part.container is not None:
                with rejects(part.key):
                    add_content(spec, part.spec, part.container.spec, part.container.size)
        camera = add_camera(spec, scene, description)
        add_contact_sensors(spec, list(sensed))
        built_here = (p for p in parts if p.spec.shape not in BUILTIN_SHAPES)
        solid = [p for p in built_here if p.spec.shape is not ObjectShape.CONTENT]
        movable = [p.spec.name for p in solid if not p.spec.fixed]
        add_fixtures(spec, movable, description)
        model = compile_model(spec)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(HOME_KEY).id)
    robot = Robot(model, description)
    objects = {p.key: scene_object(model, role(p.key), p.spec, p.size, table, description) for p in parts}
    return WorldModel(
        spec,
        model,
        data,
        robot,
        IK(robot),
        mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera),
        objects,
        contact_sensor_addresses(model, list(sensed)),
        Fixtures.of(model, data),
    )
