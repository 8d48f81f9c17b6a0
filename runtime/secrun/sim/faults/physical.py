"""The base of the faults that act on the simulation itself, and the few operations they share.

Moving or removing an object is allowed here because it *is* the fault: a hand that knocks a bucket over,
a cup that someone takes away. Primitives still never teleport anything; they only set references.

What a fault needs of the scene is checked when it is bound to the built scene, before any physics
(:meth:`PhysicalFault.bind_targets`): the role bound, the object able to do what the fault does to it (a
fixed table cannot be knocked, the robot's own hand cannot be taken away). A refusal is a
:class:`~secrun.exceptions.FaultNotMade` that says why.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from secrun.exceptions import FaultNotMade
from secrun.sim.faults import stacks
from secrun.sim.faults.base import CannotApply, Fault
from secrun.sim.objects import SceneObject
from secrun.sim.primitives.positions import held_object
from secrun.spec import Role

if TYPE_CHECKING:
    from secrun.fsm import World
    from secrun.sim.fixtures import Fixtures
    from secrun.sim.world import MujocoWorld

#: Objects a move leaves deeper than this in each other interpenetrate [m] (resting contacts sink ~2 mm).
OVERLAP_TOLERANCE = 0.003


def bound_object(world: MujocoWorld, role: Role, fault: str) -> SceneObject:
    """The scene object bound to ``role``; a FaultNotMade listing the bound roles otherwise."""
    obj = world.built.objects.get(role)
    if obj is None or not world.sensing.present[list(Role).index(role)]:
        bound = ", ".join(r.value for r in world.built.objects) or "none"
        raise FaultNotMade(fault, f"role {role.value} is not bound in this scene (bound: {bound})")
    return obj


@dataclass(kw_only=True)
class PhysicalFault(Fault):
    """A fault that changes the MuJoCo simulation (a :class:`secrun.sim.world.MujocoWorld`)."""

    world: Any = field(default=None, init=False, repr=False)
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0), init=False, repr=False)

    def bind(self, world: World, rng: np.random.Generator) -> None:
        built = getattr(world, "built", None)
        if built is None:
            raise FaultNotMade(
                self.label,
                f"{self.name} acts on the simulation, and this world has none "
                "(in a ScriptedWorld, script the relations instead, or use a sensor fault)",
            )
        self.world, self.rng = world, rng
        self.bind_targets()

    def bind_targets(self) -> None:
        """Resolves and checks the fault's targets against the scene (raise :meth:`refuse`); a no-op here."""

    def refuse(self, reason: str) -> FaultNotMade:
        """The error for a fault this scene cannot make, known before the run (raise it)."""
        return FaultNotMade(self.label, reason)

    # -- what the faults share ------------------------------------------------------------------------

    @property
    def model(self) -> mujoco.MjModel:
        return self.world.model

    @property
    def data(self) -> mujoco.MjData:
        return self.world.data

    @property
    def fixtures(self) -> Fixtures:
        fixtures = self.world.built.fixtures
        if fixtures is None:
            raise self.refuse("this scene was built without fault fixtures")
        return fixtures

    def object(self, role: Role) -> SceneObject:
        return bound_object(self.world, role, self.label)

    def held(self) -> SceneObject | None:
        """The object the hand holds now (touching both fingers), if any."""
        return held_object(self.world.ctx)

    def free_joint(self, obj: SceneObject) -> tuple[int, int] | None:
        """The qpos and qvel addresses of the object's free joint, or None when it has none."""
        return stacks.free_joint(self.model, obj)

    def static(self, obj: SceneObject) -> bool:
        """Whether ``obj`` is part of the world's fixed body (the table, an object marked ``fixed``)."""
        return int(self.model.body_weldid[obj.body]) == 0

    def movable(self, role: Role, does: str) -> SceneObject:
        """The object of ``role``, which the fault ``does`` something to (``moved``), as it moves: a liquid is
        its container; the robot's hand and a fixed object are refused."""
        obj = self.object(role)
        if obj.kind == "content":
            container = stacks.container_of(self.world, obj)
            assert container is not None, "a scene's content is in a bound container (checked when built)"
            return self.movable(container.role, does)
        if self.free_joint(obj) is None:
            what = "is the robot's own hand" if obj.kind == "hand" else "is fixed in the scene"
            raise self.refuse(f"the {obj.name} ({role.value}) {what}: it cannot be {does}")
        return obj

    def stack(self, obj: SceneObject) -> list[SceneObject]:
        """``obj`` with what moves along when it is shifted on its support (:func:`stacks.stack`)."""
        return stacks.stack(self.world, obj)

    def move_by(self, objects: list[SceneObject], offset: np.ndarray) -> None:
        """Shifts each object's free joint by ``offset`` (world, [m]) and stops it; the physics is brought
        up to date (a liquid moves with its container)."""
        for obj in objects:
            addr = self.free_joint(obj)
            assert addr is not None, f"{obj.name} has no free joint (checked when the fault was bound)"
            qpos, dof = addr
            self.data.qpos[qpos : qpos + 3] += offset
            self.data.qvel[dof : dof + 6] = 0.0
        mujoco.mj_forward(self.model, self.data)

    def shift(self, moved: list[SceneObject], offset: np.ndarray) -> None:
        """Moves ``moved`` by ``offset`` (world [m]) as :meth:`move_by` does, and takes it back, raising
        CannotApply, when they would land off the place's top or inside something else (the physics would
        fling them apart: not the fault asked for)."""
        model, data = self.model, self.data
        place = self.world.built.objects.get(Role.PLACE)
        if place is not None and place.geoms:
            boxes = [o.box(model, data) for o in moved]
            lo, hi = np.min([b[0] for b in boxes], axis=0), np.max([b[1] for b in boxes], axis=0)
            p_lo, p_hi = place.box(model, data)
            if (lo[:2] + offset[:2] < p_lo[:2]).any() or (hi[:2] + offset[:2] > p_hi[:2]).any():
                what = stacks.names(self.world, moved)
                raise CannotApply(f"the {what} would be moved off the {place.name}")
        self.move_by(moved, offset)
        ours = {g for o in moved for part in (o, *stacks.contents(self.world, o)) for g in part.geoms}
        allowed = ours | set(place.geoms if place is not None else ())
        for contact in data.contact[: data.ncon]:
            pair = {int(contact.geom1), int(contact.geom2)}
            if contact.dist >= -OVERLAP_TOLERANCE or not pair & ours or pair <= allowed:
                continue
            (other,) = pair - ours
            self.move_by(moved, -offset)
            raise CannotApply(
                f"the {stacks.names(self.world, moved)} would be moved into the {self._owner(other)}"
            )

    def _owner(self, geom: int) -> str:
        """What a geom belongs to, in words: a scene object's name, else the robot."""
        for obj in self.world.built.objects.values():
            if geom in obj.geoms:
                return obj.name
        return "robot"


__all__ = ("OVERLAP_TOLERANCE", "PhysicalFault", "bound_object")
