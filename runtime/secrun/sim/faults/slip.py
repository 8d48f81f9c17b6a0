"""``slip``: the held object's grip gives way (wet or greasy), and it slides out of the hand.

The pads' friction drops to ``friction`` (the pads' friction governs a grasp: they have contact priority),
and a downward ``pull`` acts on the held object while the fault lasts (someone tugs at it, or it is
heavier than it looks). Pad friction and the pull are restored when the fault ends. A hand that holds
nothing at onset (or not the object ``role`` names) has no grip to give way: the fault cannot be made
then, and the run stops saying so.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from secrun.exceptions import FaultError
from secrun.sim.faults.base import CannotApply
from secrun.sim.faults.physical import PhysicalFault
from secrun.sim.faults.syntax import register
from secrun.sim.objects import SceneObject
from secrun.spec import Role


@register
@dataclass(kw_only=True)
class Slip(PhysicalFault):
    """A grasp that no longer holds."""

    name = "slip"
    summary = "the held object's grip gives way: pad friction drops and a pull drags the object down"

    role: Role | None = field(default=None, metadata={"doc": "the object (default: whatever the hand holds)"})
    friction: float = field(default=0.05, metadata={"doc": "the pads' sliding friction while it lasts"})
    pull: float = field(default=5.0, metadata={"doc": "a downward pull on the object [N]"})

    def check(self) -> None:
        if self.friction < 0 or self.pull < 0:
            raise FaultError(f"fault {self.label!r}: friction and pull must be >= 0")

    def bind_targets(self) -> None:
        if self.role is not None:
            self.object(self.role)
        self._pads = self.world.built.robot.pad_geoms
        self._saved = self.model.geom_friction[self._pads, 0].copy()
        self._obj: SceneObject | None = None

    def apply(self) -> str:
        held = self.held()
        if self.role is not None and held is not self.object(self.role):
            holds = f"it holds the {held.name}" if held is not None else "it holds nothing"
            raise CannotApply(f"the hand does not hold the {self.object(self.role).name} at onset ({holds})")
        if held is None:
            raise CannotApply("the hand holds nothing at onset: there is no grip to give way")
        self._obj = held
        self.model.geom_friction[self._pads, 0] = self.friction
        self.tick()
        return f"{self._obj.name} in the hand: pad friction {self.friction:g}, pulled by {self.pull:g} N"

    def tick(self) -> None:
        if self._obj is not None:
            self.data.xfrc_applied[self._obj.body, :3] = (0.0, 0.0, -self.pull)

    def clear(self) -> None:
        self.model.geom_friction[self._pads, 0] = self._saved
        if self._obj is not None:
            self.data.xfrc_applied[self._obj.body, :3] = 0.0


__all__ = ("Slip",)
