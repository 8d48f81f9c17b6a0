"""Sensor faults on one relation row — ``flicker``, ``stuck``, ``delay`` — and the world that applies them.

They act on the relations a world reports, after sensing and before the monitor's debounce, so they need
no physics and wrap *any* :class:`secrun.fsm.World` (a MuJoCo world or a scripted one alike), which is
how the same fault gives the same diagnosis in both. :class:`SensedWorld` is that wrapper: it passes
everything through to the world inside, except that ``sense`` runs the active faults over the relations.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import Progress, Relations, World
from secrun.sim.faults.base import Fault, Phase
from secrun.sim.faults.syntax import Row, register
from secrun.spec import Primitive, RelationValue

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
#: What a flip shows instead of each value: touching and not touching swap; an absent object is glimpsed
#: as not touching.
FLIPPED = {N: T, T: N, A: N}


@dataclass(kw_only=True)
class SensorFault(Fault):
    """A fault on what one row reads; subclasses implement :meth:`distort`."""

    physical = False

    row: Row = field(metadata={"doc": "the relation row (R1..R6 or its pair name); required"})

    def bind(self, world: World, rng: np.random.Generator) -> None:
        self.rng = rng

    def apply(self) -> str:
        return str(self.row)

    def distort(self, values: list[RelationValue]) -> None:
        """Changes ``values[self.row]`` in place (called on every sensed sample while the fault is active)."""
        raise NotImplementedError


@register
@dataclass(kw_only=True)
class Flicker(SensorFault):
    """Random wrong readings."""

    name = "flicker"
    summary = "a row reads the wrong value in random bursts (a flaky contact, a noisy segmentation)"

    p: float = field(default=0.5, metadata={"doc": "chance per sample that a burst of wrong readings starts"})
    burst: int = field(default=1, metadata={"doc": "samples each burst lasts"})
    gap: int = field(default=0, metadata={"doc": "true samples after a burst before the next may start"})

    def check(self) -> None:
        if not 0.0 <= self.p <= 1.0 or self.burst < 1 or self.gap < 0:
            raise FaultError(f"fault {self.label!r}: need 0 <= p <= 1, burst >= 1 and gap >= 0")

    def apply(self) -> str:
        self._left, self._rest = 0, 0
        return str(self.row)

    def distort(self, values: list[RelationValue]) -> None:
        if self._left == 0 and self._rest > 0:
            self._rest -= 1
            return
        if self._left == 0 and self.rng.random() < self.p:
            self._left = self.burst
        if self._left > 0:
            values[self.row] = FLIPPED[values[self.row]]
            self._left -= 1
            if self._left == 0:
                self._rest = self.gap


@register
@dataclass(kw_only=True)
class Stuck(SensorFault):
    """A reading that no longer changes."""

    name = "stuck"
    summary = "a row keeps reading one value (the value at onset, or the one given)"

    value: RelationValue | None = field(
        default=None, metadata={"doc": "the value held (default: the reading at onset)"}
    )

    def apply(self) -> str:
        raw = self.execution.raw
        # The reading at onset: the last sample the machine saw (the first one after, when none yet).
        self._held = self.value if self.value is not None else (raw[self.row] if raw is not None else None)
        return f"{self.row} held at {self._held.value}" if self._held is not None else str(self.row)

    def distort(self, values: list[RelationValue]) -> None:
        if self._held is None:
            self._held = values[self.row]
        values[self.row] = self._held


@register
@dataclass(kw_only=True)
class Delay(SensorFault):
    """Readings that arrive late."""

    name = "delay"
    summary = "a row reads what it sensed `ticks` samples earlier (a slow vision pipeline)"

    ticks: int = field(default=10, metadata={"doc": "how many samples late"})

    def check(self) -> None:
        if self.ticks < 1:
            raise FaultError(f"fault {self.label!r}: ticks must be 1 or more")

    def apply(self) -> str:
        self._past: deque[RelationValue] = deque(maxlen=self.ticks + 1)
        raw = self.execution.raw
        if raw is not None:  # what was read up to onset fills the line
            self._past.extend([raw[self.row]] * self.ticks)
        return f"{self.row}, {self.ticks} samples late"

    def distort(self, values: list[RelationValue]) -> None:
        if not self._past:
            self._past.extend([values[self.row]] * self.ticks)
        self._past.append(values[self.row])
        values[self.row] = self._past[0]


class SensedWorld:
    """A world whose relations pass through sensor faults; every other call goes to the world inside.

    Attributes:
        inner: the world wrapped. faults: the sensor faults, applied in order to every sample.
    """

    def __init__(self, inner: World, faults: Sequence[SensorFault]) -> None:
        self.inner = inner
        self.faults = tuple(faults)

    @property
    def time(self) -> float:
        return self.inner.time

    @property
    def dt(self) -> float:
        return self.inner.dt

    @property
    def done(self) -> bool:
        return self.inner.done

    @property
    def names(self) -> Mapping[str, str]:
        return self.inner.names

    def sense(self) -> Relations:
        raw = self.inner.sense()
        active = [f for f in self.faults if f.phase is Phase.ACTIVE]
        if not active:
            return raw
        values = list(raw)
        for fault in active:
            fault.distort(values)
        return tuple(values)  # type: ignore[return-value]

    def start(self, outputs: Sequence[Primitive], state: int | None = None) -> None:
        self.inner.start(outputs, state)

    def step(self) -> Progress:
        return self.inner.step()

    def __getattr__(self, name: str) -> Any:
        # What the world inside offers beyond the protocol (a MuJoCo world's scene, tool pose, ...).
        return getattr(self.inner, name)


__all__ = ("FLIPPED", "Delay", "Flicker", "SensedWorld", "SensorFault", "Stuck")
