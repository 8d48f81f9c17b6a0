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
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from secrun.sim.faults import stacks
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


__all__ = ("AUTO_DIRECTIONS", "AUTO_DISTANCE", "AUTO_MARGIN", "Displace")
