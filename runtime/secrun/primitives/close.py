"""``close``: the pads together on nothing (a pushing or poking hand); done when closed or blocked.

One file, as every primitive: the file model :class:`Close` and its behaviour :class:`ClosePrimitive`,
registered together; what the hand primitives share is in :mod:`secrun.primitives._hand`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from secrun.primitives._hand import OPENING_TOLERANCE, HandPrimitive
from secrun.spec.primitive import PrimitiveModel, register

if TYPE_CHECKING:
    from secrun.sim.primitives.base import PrimitiveContext


class Close(PrimitiveModel):
    """Close the hand on nothing (shape a pushing or poking hand)."""

    kind: ClassVar[str] = "close"

    @property
    def label(self) -> str:
        return "close"


@register(Close)
class ClosePrimitive(HandPrimitive):
    """``close``: the pads together on nothing (a pushing or poking hand); done when closed or blocked."""

    def __init__(self, spec: Close, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        self._from = 0.0

    def start(self) -> None:
        super().start()
        self._from = self.opening

    def step(self) -> None:
        self._tick()
        self._command(0.0)
        self._done = self._count(self.opening < OPENING_TOLERANCE or self._stalled()) or self.timed_out
        if self._done:
            self._check_moved(self._from, 0.0, "close")
