"""The pieces a failure-injection suite is made of (:mod:`secrun.sim.faults.suite` walks the cells; each
fault's file makes its cases, :mod:`.generators`): a case, its predicted diagnosis and its status; the
action's chain as the generators read it (which row is the hand's, what it holds in a state, what a state
approaches); one cell of the chain, which collects the cases that test it; and what several faults read
of a cell alike (a state too short for a fault in it, the object a constant cell's faults act on, an
expected change's mover, target and approach, a shift's effect).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import Enum
from typing import Any

from secrun.fsm import FailureKind, Machine
from secrun.sim.faults.effects import Diagnosis, diagnosis, moved_rows
from secrun.sim.faults.profile import Profile
from secrun.spec import PAIRS, Action, RelationType, RelationValue, Role, Sensor, pair_label

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A
#: A state must last this long [s] for a fault in its middle to act and be seen within it (a vision change
#: registers within a ray period, 0.1 s, plus the debounce; a knock takes a tick or two to lift an object).
MIN_STATE = 0.5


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

    def changing(self, row: int) -> list[int]:
        """The states from which ``row`` changes to the next column."""
        return [i for i in range(self.machine.last) if self.col(i, row) is not self.col(i + 1, row)]

    def steady(self, row: int) -> list[int]:
        """The states from which ``row`` holds into the next column."""
        return [i for i in range(self.machine.last) if self.col(i, row) is self.col(i + 1, row)]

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

    def on(self, row: int) -> Cell:
        """The cell of this state and family on ``row`` (a state's own case chooses its row)."""
        return replace(self, row=row)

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


def too_short(chain: ChainView, state: int) -> str:
    """Why a fault in the middle of ``state`` could not be seen within it, or "" when it can."""
    duration, name = chain.profile.duration(state), chain.state(state)
    if duration >= MIN_STATE:
        return ""
    if state == chain.machine.last:
        return f"the run ends {duration:.2f} s after reaching {name}: no time for a fault in it"
    return (
        f"{name} lasts {duration:.2f} s here: too short for a fault in its middle to be seen within it "
        "(a vision change takes up to 0.16 s to register)"
    )


@dataclass(frozen=True)
class Constant:
    """A constant cell as the faults that break it read it (:func:`constant_target`).

    Attributes:
        value: the row's value. a, b: its pair's roles. objects: those of them that are objects (not the
        tool or the place). target: the first movable one, acted on. other: the pair's other role.
        after: halfway through the state [s], when the fault acts.
    """

    value: RelationValue
    a: str
    b: str
    objects: list[str]
    target: str
    other: str
    after: float


def constant_target(cell: Cell, kind: str) -> Constant | None:
    """What ``kind`` acts on in a constant cell; None, the case skipped with why, when nothing can be."""
    chain, row = cell.chain, cell.row
    assert row is not None
    short = too_short(chain, cell.state)
    if short:
        cell.skip(kind, short)
        return None
    a, b = (r.value for r in PAIRS[row])
    objects = [r for r in (a, b) if r not in ("tool", "place")]
    targets = [r for r in objects if chain.movable(r)]
    if not targets:
        what = " and ".join(objects) or "the robot and the place"
        # One reason for both faults that act on a constant cell's object (knock, remove).
        cell.skip(kind, f"{pair_label(row)} is between {what}: nothing here can be knocked or removed")
        return None
    target = targets[0]
    after = round(chain.profile.duration(cell.state) / 2, 3)
    return Constant(chain.col(cell.state, row), a, b, objects, target, b if target == a else a, after)


@dataclass(frozen=True)
class Change:
    """An expected change as the faults that stop it read it (:meth:`of`).

    Attributes:
        before, after: the row's values in the state and the next. a, b: its pair's roles.
        held: what the hand holds through the state, or None. approach: the index of the motion during
        which the change happens, or None. words: the change in words (``tool-obj1 N→T``).
        mover, target: what moves (the tool, or what it holds) and what it moves to; None when neither.
    """

    before: RelationValue
    after: RelationValue
    a: str
    b: str
    held: str | None
    approach: int | None
    words: str
    mover: str | None
    target: str | None

    @property
    def arrival(self) -> bool:
        return self.before is N and self.after is T

    @property
    def hiding(self) -> bool:
        return self.after is A and self.before is not A

    @staticmethod
    def of(cell: Cell) -> Change:
        chain, state, row = cell.chain, cell.state, cell.row
        assert row is not None
        before, after = chain.col(state, row), chain.col(state + 1, row)
        a, b = (r.value for r in PAIRS[row])
        held = chain.held(state)
        if a == "tool":
            mover, target = "tool", b
        elif held in (a, b):
            mover, target = held, b if held == a else a
        else:
            mover, target = None, None
        words = f"{pair_label(row)} {before.value}→{after.value}"
        return Change(before, after, a, b, held, chain.approach(state), words, mover, target)


def shift_case(
    cell: Cell,
    kind: str,
    fault: str,
    role: str,
    at: int | None,
    default: Expected,
    reason: str,
    recovery: str | None = None,
) -> None:
    """A case of a fault that shifts ``role``'s stack (as primitive ``at`` starts, None: as the state is
    entered): ``default`` predicted (``recovery`` its transient form) unless the shift breaks a relation
    the chain watches; then what it breaks, which no retry undoes."""
    broken = cell.chain.shifted(cell.state, role, at)
    if broken is None:
        cell.case(kind, fault, default, reason, recovery=recovery)
        return
    found, changes = broken
    expected = cell.expects(found.kind, found.rows[0], found.rows[1:])
    cell.case(kind, fault, expected, f"{reason}, and that changes {changes}")


__all__ = (
    "MIN_STATE",
    "Case",
    "Cell",
    "ChainView",
    "Change",
    "Constant",
    "Expected",
    "Status",
    "constant_target",
    "shift_case",
    "too_short",
)
