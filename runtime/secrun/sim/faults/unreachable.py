"""``unreachable``: an object moved out of the arm's reach, so the next move toward it cannot be planned.

The object (with its stack, as ``displace`` moves it: what stands on or in it, what it stands on or in when
that can move) is moved to the far edge of the table, along the line from the robot's base through it,
where no grasp or approach pose has an IK solution: the move that would go there fails at its start,
before any motion, naming its target (a ``primitive`` failure). Moved as a state begins, nothing else
changes, so the chain sees the same relations; moved off something that stays (a cube out of a fixed
box), the relations it had there change, and that is seen first (in S1, at the start, as a
``precondition`` failure). A table that does not reach ``distance`` along that line, or a spot there
taken by something else, cannot make it (refused before the run, or at onset, saying so).

Its case (:mod:`.suite`), in each state whose moves go to a role's object (not one it holds or pushes):
the first such object moved out of reach as the state begins → ``primitive`` failure in S_i, found before
any motion; unless the move breaks a relation the chain watches (as ``displace``): then that, which in
S1, moved before the precondition is checked, is a ``precondition`` failure.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import FailureKind
from secrun.sim.faults import stacks
from secrun.sim.faults.base import CannotApply
from secrun.sim.faults.cells import Cell, shift_case
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import Move, RelationValue, Role

#: How far from the robot base the object goes, horizontally [m] (the stretched arm reaches 0.79 m from
#: the shoulder, 0.31 m above the base: no top approach reaches a point beyond about 0.75 m).
OUT_OF_REACH = 0.92
#: Margin to the table's edge [m].
EDGE_MARGIN = 0.01


@register
@dataclass(kw_only=True)
class Unreachable(PhysicalFault):
    """A target out of reach."""

    name = "unreachable"
    summary = "an object moved out of the arm's reach: the next move toward it fails before motion"

    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object moved away"})
    distance: float = field(
        default=OUT_OF_REACH, metadata={"doc": "its new horizontal distance from the robot base [m]"}
    )

    def check(self) -> None:
        if self.distance <= 0:
            raise FaultError(f"fault {self.label!r}: distance {self.distance:g} must be positive")

    def bind_targets(self) -> None:
        self._obj = self.movable(self.role, "moved out of reach")
        place = self.world.built.objects.get(Role.PLACE)
        if place is not None and place.geoms:
            base = self.data.xpos[self.world.built.robot.base_body][:2]
            lo, hi = place.box(self.model, self.data)
            corners = np.array([[x, y] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])])
            farthest = float(np.max(np.linalg.norm(corners - base, axis=1)))
            if farthest < self.distance:
                raise self.refuse(
                    f"the {place.name} reaches {farthest:.2f} m from the robot base at most: nothing on it "
                    f"can be {self.distance:g} m away"
                )

    def apply(self) -> str:
        data = self.data
        moved = self.stack(self._obj)
        obj = moved[0]
        base = data.xpos[self.world.built.robot.base_body]
        here = obj.position(data)
        radial = here[:2] - base[:2]
        norm = float(np.linalg.norm(radial))
        radial = radial / norm if norm > 1e-6 else np.array([1.0, 0.0])
        goal = base[:2] + radial * self.distance
        place = self.world.built.objects.get(Role.PLACE)
        if place is not None:
            lo = place.position(data)[:2] - place.half_size[:2] + obj.half_size[:2] + EDGE_MARGIN
            hi = place.position(data)[:2] + place.half_size[:2] - obj.half_size[:2] - EDGE_MARGIN
            goal = np.clip(goal, lo, hi)
        distance = float(np.linalg.norm(goal - base[:2]))
        if place is not None and distance < self.distance - EDGE_MARGIN:
            raise CannotApply(
                f"along the line from the robot base through the {obj.name}, the {place.name} ends "
                f"{distance:.2f} m from the base: it cannot go {self.distance:g} m away"
            )
        self.shift(moved, np.append(goal - here[:2], 0.0))
        return f"{stacks.names(self.world, moved)} moved to {distance:.2f} m from the robot base"


@generates(Unreachable, CellKind.REACH, order=10)
def unreachable_case(cell: Cell) -> None:
    """The first object the state's moves go to, moved out of reach as the state begins."""
    chain, name = cell.chain, cell.name
    for primitive in chain.machine.outputs[cell.state]:
        if not isinstance(primitive, Move):
            continue
        target = primitive.to
        position = chain.action.positions.get(target) if isinstance(target, str) else target
        if position is None:
            continue
        role = position.anchor.value
        if role not in ("obj1", "obj2") or not chain.movable(role):
            continue
        if chain.col(cell.state, chain.tool_row(role)) is RelationValue.T:
            continue  # held or pushed: moving it away is not making a target unreachable
        why = f"the {role} moved out of reach as {name} begins: {primitive.label} cannot be planned"
        fault = f"unreachable@{name}:role={role}"
        shift_case(cell, "unreachable", fault, role, None, cell.expects(FailureKind.PRIMITIVE), why)
        return


__all__ = ("EDGE_MARGIN", "OUT_OF_REACH", "Unreachable", "unreachable_case")
