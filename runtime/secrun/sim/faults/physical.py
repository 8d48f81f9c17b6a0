"""The base of the faults that act on the simulation itself, and the few operations they share.

Moving or removing an object is allowed here because it *is* the fault: a hand that knocks a bucket over,
a cup that someone takes away. Primitives still never teleport anything; they only set references.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from secrun.exceptions import FaultError
from secrun.sim.faults.base import Fault
from secrun.sim.objects import SceneObject
from secrun.sim.primitives.positions import held_object
from secrun.spec import Role

if TYPE_CHECKING:
    from secrun.fsm import World
    from secrun.sim.fixtures import Fixtures
    from secrun.sim.world import MujocoWorld

#: An object rests on another when its bottom is within this of the other's top and they touch [m].
RESTING_TOLERANCE = 0.01


def bound_object(world: MujocoWorld, role: Role, fault: str) -> SceneObject:
    """The scene object bound to ``role``; a FaultError listing the bound roles otherwise."""
    obj = world.built.objects.get(role)
    if obj is None or not world.sensing.present[list(Role).index(role)]:
        bound = ", ".join(r.value for r in world.built.objects) or "none"
        raise FaultError(f"fault {fault!r}: role {role.value} is not bound in this scene (bound: {bound})")
    return obj


@dataclass(kw_only=True)
class PhysicalFault(Fault):
    """A fault that changes the MuJoCo simulation (a :class:`secrun.sim.world.MujocoWorld`)."""

    world: Any = field(default=None, init=False, repr=False)
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0), init=False, repr=False)

    def bind(self, world: World, rng: np.random.Generator) -> None:
        built = getattr(world, "built", None)
        if built is None:
            raise FaultError(
                f"fault {self.label!r}: {self.name} acts on the simulation, and this world has none "
                "(in a ScriptedWorld, script the relations instead, or use a sensor fault)"
            )
        self.world, self.rng = world, rng
        self.bind_targets()

    def bind_targets(self) -> None:
        """Resolves and checks the fault's targets against the scene (raise FaultError); a no-op here."""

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
            raise FaultError(f"fault {self.label!r}: this scene was built without fault fixtures")
        return fixtures

    def object(self, role: Role) -> SceneObject:
        return bound_object(self.world, role, self.label)

    def held(self) -> SceneObject | None:
        """The object the hand holds now (touching both fingers), if any."""
        return held_object(self.world.ctx)

    def free_joint(self, obj: SceneObject) -> tuple[int, int] | None:
        """The qpos and qvel addresses of the object's free joint, or None when it has none."""
        model = self.model
        joint = int(model.body_jntadr[obj.body])
        if joint < 0 or model.jnt_type[joint] != mujoco.mjtJoint.mjJNT_FREE:
            return None
        return int(model.jnt_qposadr[joint]), int(model.jnt_dofadr[joint])

    def resting_on(self, obj: SceneObject) -> list[SceneObject]:
        """The movable objects standing on ``obj`` now (touching it, bottom at its top), not held."""
        held = self.held()
        contact = self.world.sensing.contacts(self.data)[0]
        index = {role: i for i, role in enumerate(Role)}
        out = []
        for role, other in self.world.built.objects.items():
            if other is obj or other is held or role in (Role.TOOL, Role.PLACE) or not self.free_joint(other):
                continue
            touching = contact[index[role], index[obj.role]] if obj.role in index else False
            if touching and abs(other.bottom_z(self.data) - obj.top_z(self.data)) < RESTING_TOLERANCE:
                out.append(other)
        return out

    def resting_under(self, obj: SceneObject) -> SceneObject | None:
        """The movable object ``obj`` stands on now (touching it, its bottom at that one's top), if any."""
        for role, other in self.world.built.objects.items():
            if role in (Role.TOOL, Role.PLACE) or other is obj or not self.free_joint(other):
                continue
            if obj in self.resting_on(other):
                return other
        return None

    def covered_by(self, cover: SceneObject) -> list[SceneObject]:
        """The movable objects under a cover now (inside its rim, below its top)."""
        if cover.kind != "cover":
            return []
        data, inner = self.data, float(cover.inner_radius or cover.half_size[0])
        out = []
        for role, other in self.world.built.objects.items():
            if other is cover or role in (Role.TOOL, Role.PLACE) or not self.free_joint(other):
                continue
            apart = float(np.linalg.norm(other.position(data)[:2] - cover.position(data)[:2]))
            if apart < inner and other.top_z(data) <= cover.top_z(data):
                out.append(other)
        return out

    def stack(self, obj: SceneObject) -> list[SceneObject]:
        """``obj`` with what moves along when it is moved on its support: from the lowest movable object it
        stands on, everything standing on those and everything under a cover among them."""
        base = obj
        while (below := self.resting_under(base)) is not None and below is not obj:
            base = below
        group = [base]
        for member in group:
            for other in (*self.resting_on(member), *self.covered_by(member)):
                if other not in group:
                    group.append(other)
        return group

    def move_by(self, objects: list[SceneObject], offset: np.ndarray) -> None:
        """Shifts each object's free joint by ``offset`` (world, [m]) and stops it; the physics is brought
        up to date (a content volume moves with its container)."""
        for obj in objects:
            addr = self.free_joint(obj)
            if addr is None:
                raise FaultError(f"fault {self.label!r}: {obj.name} is fixed and cannot be moved")
            qpos, dof = addr
            self.data.qpos[qpos : qpos + 3] += offset
            self.data.qvel[dof : dof + 6] = 0.0
        mujoco.mj_forward(self.model, self.data)


__all__ = ("RESTING_TOLERANCE", "PhysicalFault", "bound_object")
