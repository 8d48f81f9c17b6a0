"""``remove``: an object taken out of the scene, so nothing can see or touch it (its relations read A).

The object is moved far out of the camera's view, its contacts are switched off and it is pinned there;
what it carries goes with it, as it would in a hand that takes it away (a cube in an open box, a cup on a
bucket, the soup in a bowl: :mod:`~secrun.sim.faults.stacks`). A liquid alone is lifted out of its
container. When the fault ends (``lasts``), each object is put back where it was, its contacts on again.
The table, fixed objects and the robot's own hand cannot be taken away.

Its cases (:mod:`.suite`): in every constant cell whose object can be taken away and would then read
otherwise, that object removed halfway through the state → ``constant_violation`` there.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from secrun.fsm import FailureKind
from secrun.sim.faults import stacks
from secrun.sim.faults.cells import Cell, constant_target
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.sim.objects import SceneObject
from secrun.sim.sensors import KINDS
from secrun.spec import RelationValue, Role, pair_label

#: How far a removed liquid is lifted out of its container [m] (out of any camera's view).
CONTENT_LIFT = 50.0


@dataclass
class _Taken:
    """An object taken out: its pose and contact switches before, to put it back."""

    obj: SceneObject
    pose: np.ndarray
    contype: np.ndarray
    conaffinity: np.ndarray


@register
@dataclass(kw_only=True)
class Remove(PhysicalFault):
    """An object out of the scene."""

    name = "remove"
    summary = "an object taken out of the scene, with what it carries: out of view, untouchable (reads A)"

    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object removed"})

    def bind_targets(self) -> None:
        obj = self.object(self.role)
        self._liquid = obj.kind == "content"
        self._obj = obj if self._liquid else self.movable(self.role, "taken out of the scene")
        self._taken: list[_Taken] = []
        self._body_pos: np.ndarray | None = None

    def apply(self) -> str:
        obj, model, data = self._obj, self.model, self.data
        if self._liquid:
            # A liquid is a body inside its container: lift it out by its offset in the container.
            self._body_pos = model.body_pos[obj.body].copy()
            model.body_pos[obj.body, 2] += CONTENT_LIFT
            mujoco.mj_forward(model, data)
            return f"{obj.name} ({self.role.value}), lifted out of its container"
        group = [obj, *stacks.carried(self.world, obj)]
        for member in group:
            geoms = np.array(member.geoms, dtype=int)
            qpos = self.free_joint(member)[0]  # type: ignore[index]  # movable: checked when bound
            self._taken.append(
                _Taken(
                    member,
                    data.qpos[qpos : qpos + 7].copy(),
                    model.geom_contype[geoms].copy(),
                    model.geom_conaffinity[geoms].copy(),
                )
            )
            model.geom_contype[geoms] = 0
            model.geom_conaffinity[geoms] = 0
        # One offset for all: what it carries stays where it was on it, far away.
        self.move_by(group, self.fixtures.removed_spot() - obj.position(data))
        for member in group:
            if self.fixtures.can_pin(member):
                self.fixtures.pin(member)
        return f"{stacks.names(self.world, group)} ({self.role.value}), taken out of the scene"

    def restore(self) -> None:
        """At the end of the run the objects stay out of the scene; only their contacts are switched back
        on (they are pinned far away, where they touch nothing)."""
        for taken in self._taken:
            geoms = np.array(taken.obj.geoms, dtype=int)
            self.model.geom_contype[geoms] = taken.contype
            self.model.geom_conaffinity[geoms] = taken.conaffinity

    def clear(self) -> None:
        obj, model, data = self._obj, self.model, self.data
        if self._body_pos is not None:
            model.body_pos[obj.body] = self._body_pos
        for taken in self._taken:
            if self.fixtures.can_pin(taken.obj):
                self.fixtures.unpin(taken.obj)
            qpos, dof = self.free_joint(taken.obj)  # type: ignore[misc]
            data.qpos[qpos : qpos + 7] = taken.pose
            data.qvel[dof : dof + 6] = 0.0
        self.restore()
        mujoco.mj_forward(model, data)


@generates(Remove, CellKind.CONSTANT, order=20)
def remove_case(cell: Cell) -> None:
    """The object of a constant cell's pair taken out of the scene, unless the row reads the same then."""
    pair = constant_target(cell, "remove")
    if pair is None:
        return
    row, value = cell.row, pair.value
    assert row is not None
    # Gone, an object reads A to a kind that sees (the camera); touch and the rest read N as before.
    unseen = value is RelationValue.N and not KINDS[cell.chain.machine.sensors[row]].sees
    if value is RelationValue.A or unseen:
        cell.skip("remove", f"{pair_label(row)} reads {value.value} with the {pair.target} gone too")
        return
    cell.case(
        "remove",
        f"remove@{cell.name}:role={pair.target},after={pair.after}",
        cell.expects(FailureKind.CONSTANT_VIOLATION),
        f"the {pair.target} taken out of the scene",
    )


__all__ = ("CONTENT_LIFT", "Remove", "remove_case")
