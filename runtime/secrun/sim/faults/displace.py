"""``displace``: an object moved by an offset on what it stands on (the grasp closes on nothing).

The object moves with what it forms one stack with (:func:`~secrun.sim.faults.stacks.stack`, from the scene
as sensed at onset), all by the same offset, so its other relations hold: what stands on it or in it (a
cup on a tray, a cube in an open box), what it stands on or in when that can move (a cup on a bucket, a
cube in a box: the bucket or the box moves, carrying it), what a cover hides; a liquid moves with its
container. An object on or in something fixed moves alone, off it. A position a primitive resolved before
the displacement still points where the object was: that is the fault. Without an offset, the object goes
far enough that what approaches it misses (its and the mover's half widths plus a margin, at least
``AUTO_DISTANCE``), in the direction with the most room: on the table, within the arm's workspace, clear of
the other objects and of the tool. A displacement that would put the objects off the table or into
something else cannot be made (the run stops there, saying so).

Its cases (:mod:`.suite`), in every expected change that is an arrival (the tool reaches X, or the
carried object arrives on Y) or a cover's hiding: what is approached (or what would be hidden) moves out
of the way as the approach that makes the change begins → ``postcondition`` in S_i naming the row; unless
the shift itself breaks a relation the chain watches (the object moved off something that stays, out of a
fixed box): then what it breaks, as the nominal run's scene at that moment says (:mod:`.effects`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from secrun.fsm import FailureKind
from secrun.sim.faults import stacks
from secrun.sim.faults.cells import Cell, Change, shift_case
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.sim.objects import SceneObject
from secrun.spec import Role

#: The least automatic displacement [m], and the margin beyond the two half widths.
AUTO_DISTANCE = 0.08
AUTO_MARGIN = 0.03
#: The directions tried for an automatic displacement (every 30 degrees).
AUTO_DIRECTIONS = 12


@register
@dataclass(kw_only=True)
class Displace(PhysicalFault):
    """An object shifted sideways."""

    name = "displace"
    summary = "an object moved by (dx, dy) on its support, with whatever stands on it (none: out of the way)"

    role: Role = field(default=Role.OBJ1, metadata={"doc": "the object moved"})
    dx: float = field(default=0.0, metadata={"doc": "offset along world x [m] (with dy 0: automatic)"})
    dy: float = field(default=0.0, metadata={"doc": "offset along world y [m]"})

    def bind_targets(self) -> None:
        self._obj = self.movable(self.role, "moved")  # a liquid: its container

    def apply(self) -> str:
        moved = self.stack(self._obj)
        offset = np.array([self.dx, self.dy, 0.0])
        if not offset.any():
            offset = self._out_of_the_way(moved)
        self.shift(moved, offset)
        return f"{stacks.names(self.world, moved)} moved by ({offset[0]:+.3f}, {offset[1]:+.3f}) m"

    def _out_of_the_way(self, moved: list[SceneObject]) -> np.ndarray:
        """The offset with the most clearance from the other objects and the tool, staying in reach."""
        data, obj, robot = self.data, moved[0], self.world.built.robot
        here_z = float(obj.position(data)[2])
        here = obj.position(data)[:2]
        mine = float(np.max(obj.half_size[:2]))
        tool = self.world.built.objects.get(Role.TOOL)
        held = self.held()
        mover = held if held is not None else tool
        reach = float(np.max(mover.half_size[:2])) if mover is not None else 0.0
        distance = max(AUTO_DISTANCE, mine + reach + AUTO_MARGIN)
        # What it must not be moved into: the other objects, and the tool (or what it holds) when that is
        # beside the object rather than above it.
        model = self.model
        beside = mover is not None and float(mover.box(model, data)[0][2]) < obj.top_z(data)
        others = [
            o
            for role, o in self.world.built.objects.items()
            if o not in moved
            and role is not Role.PLACE
            and o.kind != "content"
            and (o is not mover or beside)
            and (role is not Role.TOOL or (beside and held is None))
        ]
        best, best_room = None, -np.inf
        for angle in np.arange(AUTO_DIRECTIONS) * 2 * np.pi / AUTO_DIRECTIONS:
            there = here + distance * np.array([np.cos(angle), np.sin(angle)])
            local = robot.in_base(data, np.append(there, here_z))
            inside = robot.description.workspace.holds(local[0], local[1])
            room = min(
                (
                    float(np.linalg.norm(there - o.position(data)[:2]))
                    - mine
                    - float(np.max(o.half_size[:2]))
                    for o in others
                ),
                default=1.0,
            )
            score = room if inside else room - 10.0  # out of the workspace only when nothing else fits
            if score > best_room:
                best, best_room = there, score
        assert best is not None
        return np.append(best - here, 0.0)


@generates(Displace, CellKind.CHANGE, order=30)
def displace_case(cell: Cell) -> None:
    """What the change's motion approaches (or what it would hide) moved out of the way as it begins."""
    chain, name = cell.chain, cell.name
    change = Change.of(cell)
    held, target, approach = change.held, change.target, change.approach
    post = cell.expects(FailureKind.POSTCONDITION)
    hidden = None
    if change.hiding:
        hidden = next((r for r in (change.a, change.b) if r not in (held, "place", "tool")), None)
    if approach is None:
        cell.skip("displace", f"{name} has no motion to displace anything before")
    elif change.arrival and target not in (None, "place") and chain.movable(target):
        fault = f"displace@{name}:role={target},at={approach}"
        label = chain.machine.outputs[cell.state][approach].label
        why = f"the {target} moved out of the way as {label} begins"
        # Moved but not out of reach: a retry finds it.
        shift_case(cell, "displace", fault, target, approach, post, why, recovery=fault)
    elif change.hiding and held is not None and hidden is not None and chain.movable(hidden):
        fault = f"displace@{name}:role={hidden},at={approach}"
        why = f"the {hidden} moved from under the {held} as it comes down"
        shift_case(cell, "displace", fault, hidden, approach, post, why, recovery=fault)
    elif change.hiding:
        cell.skip("displace", f"{change.words}: nothing here can be moved out of hiding")
    elif change.arrival and target == "place":
        cell.skip("displace", f"{change.words}: the place cannot be moved")
    else:
        cell.skip("displace", f"{change.words} is a separation: it needs nothing to be where it is")


__all__ = ("AUTO_DIRECTIONS", "AUTO_DISTANCE", "AUTO_MARGIN", "Displace", "displace_case")
