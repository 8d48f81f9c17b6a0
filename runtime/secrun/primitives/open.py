"""``open``: to ``width`` (default fully); done when reached or when the fingers are blocked.

One file, as every primitive: the file model :class:`Open` and its behaviour :class:`OpenPrimitive`,
registered together; what the hand primitives share is in :mod:`secrun.primitives._hand`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from pydantic import Field

from secrun.primitives._hand import OPENING_TOLERANCE, HandPrimitive
from secrun.spec.primitive import PrimitiveModel, register

if TYPE_CHECKING:
    from secrun.sim.primitives.base import PrimitiveContext


class Open(PrimitiveModel):
    """Open the hand (no object involved)."""

    kind: ClassVar[str] = "open"
    width: float | None = Field(
        None, gt=0.0, le=0.2, description="opening between the pads [m]; default: full"
    )

    @property
    def label(self) -> str:
        return "open"


@register(Open)
class OpenPrimitive(HandPrimitive):
    """``open``: to ``width`` (default fully); done when reached or when the fingers are blocked."""

    def __init__(self, spec: Open, ctx: PrimitiveContext) -> None:
        super().__init__(ctx, spec.label)
        widest = self.ctx.robot.max_opening
        self.width = widest if spec.width is None else min(spec.width, widest)
        self._from = 0.0

    def start(self) -> None:
        super().start()
        self._from = self.opening

    def step(self) -> None:
        self._tick()
        self._command(self.width)
        reached = abs(self.opening - self.width) < OPENING_TOLERANCE
        self._done = self._count(reached or self._stalled()) or self.timed_out
        if self._done:
            self._check_moved(self._from, self.width, "open")
