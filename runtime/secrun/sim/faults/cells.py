"""The pieces a failure-injection suite is made of (:mod:`secrun.sim.faults.suite` generates it): a case,
its predicted diagnosis and its status; the action's chain as the generators read it (which row is the
hand's, what it holds in a state, what a state approaches); and one cell of the chain, which collects the
cases that test it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from secrun.fsm import FailureKind, Machine
from secrun.sim.faults.effects import Diagnosis, diagnosis, moved_rows
from secrun.sim.faults.profile import Profile
from secrun.spec import PAIRS, Action, RelationType, RelationValue, Role, Sensor, pair_label

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A


class Status(str, Enum):
    """Whether a case can be detected."""

    DETECTABLE = "detectable"
    """The chain watches what the fault changes: it must be detected and attributed."""
    UNDETECTABLE = "undetectable"
    """No sensor of the chain can see it: it must raise no alarm."""
    INAPPLICABLE = "inapplicable"
    """The fault cannot be made for this cell (the reason says why); not run."""


@dataclass(frozen=True)
class Expected:
    """The diagnosis a case predicts: the failure kind, the state and the row (None for a primitive).

    Attributes:
        others: rows the fault changes at the same moment as ``row``; the failure may name any of them
            first (each sensor registers the change on its own tick).
    """

    kind: FailureKind
    state: str
    row: int | None
    others: tuple[int, ...] = ()

    @property
    def rows(self) -> tuple[int, ...]:
        """Every row the failure may name: ``row``, then ``others``."""
        return (*(() if self.row is None else (self.row,)), *self.others)

    def __str__(self) -> str:
        rows = " or ".join(pair_label(r) for r in self.rows)
        return f"{self.kind.value} in {self.state}" + (f" {rows}" if rows else "")


@dataclass(frozen=True)
class Case:
    """One generated case.

    Attributes:
        action: the action's name. family: ``constant``, ``change``, ``sensor`` or ``reach``.
        kind: the fault's name. state: the state of the cell. row: the cell's row (None: the state).
        fault: the fault as written (``knock@S3:role=obj2,after=1.52``); empty when inapplicable.
        status: detectable, undetectable or inapplicable. expected: the predicted diagnosis (detectable).
        reason: what the fault does (detectable), or why it cannot be seen or made.
        recovery: the fault as a transient one for a retry to recover from, or None.
    """

    action: str
    family: str
    kind: str
    state: str
    row: int | None
    fault: str
    status: Status
    expected: Expected | None = None
    reason: str = ""
    recovery: str | None = None

    @property
    def cell(self) -> str:
        return f"{self.state} {pair_label(self.row)}" if self.row is not None else self.state

    def as_dict(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "family": self.family,
            "fault_kind": self.kind,
            "state": self.state,
            "row": self.row,
            "relation": pair_label(self.row) if self.row is not None else None,
            "fault": self.fault,
            "status": self.status.value,
            "expected": None
            if self.expected is None
            else {
                "kind": self.expected.kind.value,
                "state": self.expected.state,
                "row": self.expected.row,
                "others": list(self.expected.others),
            },
            "reason": self.reason,
            "recovery": self.recovery,
        }


@dataclass
class ChainView:
    """What the generator reads of an action and its nominal run, and the cases it has made so far."""

    machine: Machine
    action: Action
    profile: Profile
    cases: list[Case] = field(default_factory=list)

    def col(self, state: int, row: int) -> RelationValue:
        return self.machine.columns[state][row]

    def state(self, index: int) -> str:
        return self.machine.states[index]

    @property
    def hand(self) -> bool:
        return self.profile.kinds.get("tool") == "hand"

    def held(self, state: int) -> str | None:
        """The object the hand holds through ``state`` (its tactile row T in columns i and i+1)."""
        if not self.hand or state >= self.machine.last:
            return None
        for row in (0, 1):  # tool-obj1, tool-obj2
            if self.machine.sensors[row] is not Sensor.TACTILE:
                continue
            if self.col(state, row) is T and self.col(state + 1, row) is T:
                return PAIRS[row][1].value
        return None

    def tool_row(self, role: str) -> int:
        return next(r for r, (a, b) in enumerate(PAIRS) if a is Role.TOOL and b.value == role)

    def approach(self, state: int) -> int | None:
        """The index of the last motion (move or exert) that started in ``state`` up to the primitive that
        made its change: the approach during which an arrival happens."""
        timing = self.profile.states.get(state)
        if timing is None:
            return None
        outputs = self.machine.outputs[state]
        last = timing.producer if timing.producer is not None else len(outputs) - 1
        started = {i for i, _, _ in timing.starts}
        motions = [i for i in range(min(last, len(outputs) - 1) + 1) if outputs[i].kind in ("move", "exert")]
        motions = [i for i in motions if i in started] or motions
        return motions[-1] if motions else None

    def pressed(self, state: int, role: str) -> bool:
        """The tool touches ``role``'s object in ``state`` while one of its outputs exerts a force down."""
        if role not in ("obj1", "obj2") or self.col(state, self.tool_row(role)) is not T:
            return False
        return any(p.kind == "exert" and p.direction.value == "down" for p in self.machine.outputs[state])

    def movable(self, role: str) -> bool:
        return role in self.profile.movable or self.profile.kinds.get(role) == "content"

    def shifted(self, state: int, role: str, at: int | None) -> tuple[Diagnosis, str] | None:
        """What shifting ``role``'s stack on the table in ``state`` (as its primitive ``at`` starts, or as
        it is entered: None) breaks in the chain, as the nominal run's scene then says: the failure, and
        the rows changed in words; None when it breaks nothing the chain watches."""
        timing = self.profile.states.get(state)
        facts = timing.scenes.get(at) if timing is not None else None
        if facts is None:
            return None
        changed = moved_rows(facts, role)
        found = diagnosis(self.machine, state, changed, at_start=at is None)
        if found is None:
            return None
        return found, ", ".join(f"{pair_label(r)} to {v.value}" for r, v in sorted(changed.items()))

    def violation(self, row: int) -> FailureKind:
        """What a wrong value on ``row`` is: a constant violation, or an unexpected change."""
        constant = self.machine.types[row] is RelationType.CONSTANT
        return FailureKind.CONSTANT_VIOLATION if constant else FailureKind.UNEXPECTED_CHANGE


@dataclass
class Cell:
    """One cell of the chain (a state, a row or the whole state) and the family of cases it gets."""

    chain: ChainView
    family: str
    state: int
    row: int | None

    @property
    def name(self) -> str:
        return self.chain.state(self.state)

    def expects(self, kind: FailureKind, row: int | None = None, others: tuple[int, ...] = ()) -> Expected:
        """The diagnosis ``kind`` in this state, on ``row`` (default: the cell's own) or one of ``others``."""
        return Expected(kind, self.name, self.row if row is None else row, others)

    def case(
        self, kind: str, fault: str, expected: Expected, reason: str, recovery: str | None = None
    ) -> None:
        self._add(kind, fault, Status.DETECTABLE, expected, reason, recovery)

    def unseen(self, kind: str, fault: str, reason: str) -> None:
        """A case no sensor of the chain can see: run, to check it raises no alarm."""
        self._add(kind, fault, Status.UNDETECTABLE, None, reason, None)

    def skip(self, kind: str, reason: str) -> None:
        """A case no fault can make here: listed with its reason, not run."""
        self._add(kind, "", Status.INAPPLICABLE, None, reason, None)

    def _add(
        self,
        kind: str,
        fault: str,
        status: Status,
        expected: Expected | None,
        reason: str,
        recovery: str | None,
    ) -> None:
        chain = self.chain
        chain.cases.append(
            Case(
                chain.machine.name,
                self.family,
                kind,
                self.name,
                self.row,
                fault,
                status,
                expected,
                reason,
                recovery,
            )
        )


__all__ = ("Case", "Cell", "ChainView", "Expected", "Status")
