"""``grasp``: close until both pads touch, then hold the grip force; done once both pads feel it.

One file, as every primitive: the file model :class:`Grasp` and its behaviour :class:`GraspPrimitive`,
registered together; what the hand primitives share is in :mod:`secrun.primitives._hand`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from pydantic import Field

from secrun.primitives._hand import CLOSED_ON_NOTHING, CLOSING_SPEED, HAND_TIMEOUT, HandPrimitive
from secrun.spec.primitive import PrimitiveModel, register

if TYPE_CHECKING:
    from secrun.sim.primitives.base import PrimitiveContext


class Grasp(PrimitiveModel):
    """Close on an object until both pads touch it, then hold a grip force (confirmed by touch)."""

    kind: ClassVar[str] = "grasp"
    force: float = Field(25.0, gt=0.0, le=80.0, description="grip force to hold [N]")

    @property
    def label(self) -> str:
        return "grasp"


@register(Grasp)
class GraspPrimitive(HandPrimitive):
    """``grasp``: close until both pads touch, then hold the grip force; done once both pads feel it.

    A grasp that closes on nothing (the pads meet, or the fingers stop with one pad or none touching)
    also ends, with :attr:`shortfall` saying what the pads felt: the monitor's postcondition failure then
    names the grasp as the cause and the tactile row (seed 002 §III case 2: expected T, observed N).
    """

    def __init__(self, spec: Grasp, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        model = ctx.model
        actuator = ctx.robot.gripper_ctrl
        self.stiffness = float(model.actuator_gainprm[actuator, 0])
        #: The grip force actually held [N]: the file's, within the actuator's force limit.
        self.force = min(spec.force, float(model.actuator_forcerange[actuator, 1]))
        self.contact_opening: float | None = None

    def step(self) -> None:
        self._tick()
        left, right = self._touching()
        if self.contact_opening is None:
            if left and right:
                self.contact_opening = self.opening
                self._command(self.contact_opening - self.force / self.stiffness)
            else:
                self._command(self.command - CLOSING_SPEED * self.ctx.dt)
                closed = self.opening < CLOSED_ON_NOTHING or (self.command == 0.0 and self._stalled())
                if closed or self.timed_out:
                    self._miss(left, right)
            return
        felt = min(self.touch) >= 0.5 * self.force
        self._done = self._count(felt) or self._elapsed >= HAND_TIMEOUT
        if self._done and not (left and right):
            self._miss(left, right)

    def stop(self) -> None:
        """Cut short (the tactile relation changed and the next state began) while closing on an object
        one pad already touches: squeeze from here with the grip force, rather than stop half-closed.
        The position servo closes on until both pads press the object; its force then holds the grip."""
        if self.contact_opening is None and not self.shortfall and any(self._touching()):
            self._command(self.opening - self.force / self.stiffness)

    def _miss(self, left: bool, right: bool) -> None:
        which = "no pad touches" if not (left or right) else "only one pad touches"
        self.shortfall = (
            f"closed on nothing: the fingers stopped at {self.opening * 1e3:.1f} mm and {which} "
            f"({self._forces()})"
        )
        self._done = True
