"""Sensor faults on one relation row — ``flicker``, ``stuck``, ``delay`` — and the world that applies them.

They act on the relations a world reports, after sensing and before the monitor's debounce, so they need
no physics and wrap *any* :class:`secrun.fsm.World` (a MuJoCo world or a scripted one alike), which is
how the same fault gives the same diagnosis in both. :class:`SensedWorld` is that wrapper: it passes
everything through to the world inside, except that ``sense`` runs the active faults over the relations.

Their cases (:mod:`.suite`), for each row the chain watches: ``stuck`` as S_i begins, in every state where
the row should change → ``postcondition`` in S_i on it; ``delay`` as long as the state's timeout (later
than anything its outputs and the settle window can take; a delay within the settle window is tolerated,
as the fault tests show), likewise; ``flicker`` (90 % wrong samples) in every state where the row should
hold → ``constant_violation`` or ``unexpected_change`` in S_i on it. On a ``dont_care`` row, stuck and
flicker must raise no alarm; on a row that never changes, stuck and delay read what the chain expects.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from secrun.exceptions import FaultError
from secrun.fsm import FailureKind, Progress, Relations, World
from secrun.sim.faults.base import Fault, Phase
from secrun.sim.faults.cells import Cell
from secrun.sim.faults.generators import CellKind, generates
from secrun.sim.faults.syntax import Row, register
from secrun.spec import PAIRS, Primitive, RelationValue, Role, pair_label

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
#: What a flip shows instead of each value: touching and not touching swap; an absent object is glimpsed
#: as not touching.
FLIPPED = {N: T, T: N, A: N}
#: The share of wrong samples a detectable flicker has.
FLICKER_P = 0.9
#: A state must last this long for a flicker from its start to pass the debounce within it [s].
MIN_FLICKER_STATE = 0.3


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


def _dont_care(cell: Cell, kind: str, extra: str = "") -> None:
    """A ``kind`` case on a row the chain does not watch: run to raise no alarm, unless nothing senses it."""
    row, chain = cell.row, cell.chain
    assert row is not None
    label = pair_label(row)
    unbound = [
        r.value
        for r in PAIRS[row]
        if r.value not in chain.profile.kinds or not chain.action.roles.used(Role(r.value))
    ]
    if unbound:
        cell.skip(kind, f"{label}: {' and '.join(unbound)} unused or unbound: nothing to sense")
    else:
        reason = f"{label} is dont_care: the chain does not watch it"
        cell.unseen(kind, f"{kind}:row=R{row + 1}{extra}", reason)


def _never_changes(cell: Cell, kind: str) -> None:
    """A ``kind`` case on a watched row that never changes: whatever it holds is what the chain expects."""
    row = cell.row
    assert row is not None
    if cell.chain.machine.mask[row] and not cell.chain.changing(row):
        label = pair_label(row)
        reason = f"{label} never changes: held or late, it reads what the chain expects"
        cell.unseen(kind, f"{kind}:row=R{row + 1}", reason)


@generates(Stuck, CellKind.SENSOR_ROW, order=10)
def stuck_row_case(cell: Cell) -> None:
    assert cell.row is not None
    if not cell.chain.machine.mask[cell.row]:
        _dont_care(cell, "stuck")
    _never_changes(cell, "stuck")


@generates(Delay, CellKind.SENSOR_ROW, order=20)
def delay_row_case(cell: Cell) -> None:
    _never_changes(cell, "delay")  # a dont_care row gets no delay: it is the same case as stuck


@generates(Flicker, CellKind.SENSOR_ROW, order=30)
def flicker_row_case(cell: Cell) -> None:
    assert cell.row is not None
    if not cell.chain.machine.mask[cell.row]:
        _dont_care(cell, "flicker", f",p={FLICKER_P}")


@generates(Stuck, CellKind.SENSOR_CHANGE, order=10)
def stuck_case(cell: Cell) -> None:
    """The row held at its value from the state on: the change is never seen."""
    row, name = cell.row, cell.name
    assert row is not None
    value = cell.chain.col(cell.state, row).value
    cell.case(
        "stuck",
        f"stuck@{name}:row=R{row + 1}",
        cell.expects(FailureKind.POSTCONDITION),
        f"{pair_label(row)} held at {value} from {name} on",
    )


@generates(Delay, CellKind.SENSOR_CHANGE, order=20)
def delay_case(cell: Cell) -> None:
    """The row read as late as the state's timeout: the change is seen too late."""
    row, name, chain = cell.row, cell.name, cell.chain
    assert row is not None
    ticks = math.ceil(chain.machine.timeouts[cell.state] / chain.profile.dt)
    cell.case(
        "delay",
        f"delay@{name}:row=R{row + 1},ticks={ticks}",
        cell.expects(FailureKind.POSTCONDITION),
        f"{pair_label(row)} read {ticks} samples late (the state's timeout): later than its outputs and the "
        "settle window can take",
    )


@generates(Flicker, CellKind.SENSOR_HOLD, order=10)
def flicker_case(cell: Cell) -> None:
    """Mostly wrong readings of a row that should hold through the state."""
    row, name, chain = cell.row, cell.name, cell.chain
    assert row is not None
    duration = chain.profile.duration(cell.state)
    if duration < MIN_FLICKER_STATE:
        cell.skip(
            "flicker",
            f"{name} lasts {duration:.2f} s here: too short for a flicker to pass the debounce in it",
        )
        return
    # From the state's first primitive: in S1 that is once its precondition has been checked.
    cell.case(
        "flicker",
        f"flicker@{name}:row=R{row + 1},p={FLICKER_P},at=0",
        cell.expects(chain.violation(row)),
        f"{pair_label(row)} reads {int(FLICKER_P * 100)} % wrong samples in {name}",
    )


__all__ = (
    "FLICKER_P",
    "FLIPPED",
    "MIN_FLICKER_STATE",
    "Delay",
    "Flicker",
    "SensedWorld",
    "SensorFault",
    "Stuck",
    "delay_case",
    "flicker_case",
    "stuck_case",
)
