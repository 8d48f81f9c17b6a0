"""``ungrasp``: open until neither pad touches, then a margin more; done once released and open.

One file, as every primitive: the file model :class:`Ungrasp` and its behaviour :class:`UngraspPrimitive`,
registered together; what the hand primitives share is in :mod:`secrun.primitives._hand`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from secrun.primitives._hand import OPENING_TOLERANCE, HandPrimitive
from secrun.spec.hand import RELEASE_MARGIN
from secrun.spec.primitive import PrimitiveModel, lazy_import, register

if TYPE_CHECKING:
    from secrun.sim.primitives import positions
    from secrun.sim.primitives.base import PrimitiveContext
else:
    positions = lazy_import("secrun.sim.primitives.positions")


class Ungrasp(PrimitiveModel):
    """Open until both pads have released the object (confirmed by touch)."""

    kind: ClassVar[str] = "ungrasp"

    @property
    def label(self) -> str:
        return "ungrasp"


@register(Ungrasp)
class UngraspPrimitive(HandPrimitive):
    """``ungrasp``: open until neither pad touches, then a margin more; done once released and open.

    The margin stops short where the fingers' backs meet something besides what they let go of (the walls
    of a box the object was put in): pressing outward there would drag it along on the way up."""

    def __init__(self, spec: Ungrasp, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        self._released_body = -1

    def start(self) -> None:
        super().start()
        held = positions.held_object(self.ctx)
        self._released_body = held.body if held is not None else -1
        self._command(self.opening + RELEASE_MARGIN)

    def step(self) -> None:
        self._tick()
        released = not any(self._touching())
        if released and self.ctx.robot.finger_contacts(self.ctx.data) - {self._released_body}:
            self._command(min(self.command, self.opening))  # met something: open no wider
        opened = self.opening > self.command - OPENING_TOLERANCE or self._stalled()
        self._done = self._count(released and opened) or self.timed_out
        if self._done and not released:
            which = "both pads still touch" if all(self._touching()) else "a pad still touches"
            self.shortfall = (
                f"could not open the hand: the fingers stayed at {self.opening * 1e3:.1f} mm "
                f"(commanded {self.command * 1e3:.1f} mm) and {which} ({self._forces()})"
            )
