"""``unreachable``: an object moved out of the arm's reach, so the next move toward it cannot be planned.

The object (with its stack, as ``displace`` moves it) is moved to the far edge of the table, along the line
from the robot's base through it, where no grasp or approach pose has an IK solution: the move that would
go there fails at its start, before any motion, naming its target (a ``primitive`` failure).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.spec import Role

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

    def bind_targets(self) -> None:
        self._obj = self.object(self.role)

    def apply(self) -> str:
        data = self.data
        moved = self.stack(self._obj)
        obj = moved[0]
        base = data.xpos[self.model.body("base").id]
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
        self.move_by(moved, np.append(goal - here[:2], 0.0))
        distance = float(np.linalg.norm(goal - base[:2]))
        names = " and ".join(o.name for o in moved)
        return f"{names} moved to {distance:.2f} m from the robot base"


__all__ = ("EDGE_MARGIN", "OUT_OF_REACH", "Unreachable")
