"""Watching the relations: debouncing the raw samples and telling when they contradict the chain.

The monitor is fed the world's raw relation vector every tick. A row's debounced value changes only after
the new value has been seen on ``k`` consecutive samples (the action's ``thresholds.debounce``), so
sensor flicker shorter than that never reaches the machine. On the debounced values it detects, at once,
the two failures that depend only on the state and the relations (docs/design.md §4):

- constant violation: a constant row is not its (single) value;
- unexpected change: a variable row is neither column i's value nor column i+1's.

It also builds the other failures (precondition, postcondition, timeout, primitive), whose timing the
executor decides, so every failure is worded in one place.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from secrun.exceptions import PrimitiveError, SecrunError
from secrun.fsm.failure import Failure, FailureKind, Mismatch, default_names, describe, misplaced_sentence
from secrun.fsm.machine import Machine
from secrun.fsm.world import Misplacement, Shortfall
from secrun.spec import RelationValue, pair_label


def _coerce(value: object, row: int) -> RelationValue:
    """A world that reports ``"T"`` instead of ``RelationValue.T`` still works; anything else is a bug."""
    try:
        return RelationValue(value)
    except ValueError:
        valid = ", ".join(v.value for v in RelationValue)
        raise SecrunError(
            f"the world sensed {value!r} for {pair_label(row)}; a relation is one of {valid}"
        ) from None


class Monitor:
    """Debounces the relations of one execution and checks them against the machine's chain.

    Args:
        machine: the compiled action.
        names: noun phrases for the roles in failure sentences (``{"obj1": "the cup"}``); defaults to the
            role names.
    """

    def __init__(self, machine: Machine, names: Mapping[str, str] | None = None) -> None:
        self.machine = machine
        self.names = {**default_names(machine.roles), **(names or {})}
        self._k = machine.debounce
        self._values: list[RelationValue | None] = [None] * 6
        self._candidate: list[RelationValue | None] = [None] * 6
        self._count = [0] * 6
        self._last_raw: tuple[RelationValue, ...] | None = None
        self._settled = False
        #: The debounced relations R1..R6 (None where a row has not settled yet).
        self.values: tuple[RelationValue | None, ...] = tuple(self._values)
        # Per state: the constant rows with their value, and the variable rows with the values they may
        # take there (column i's and column i+1's; the final state allows only its own).
        cols, last = machine.columns, machine.last
        self._constants = tuple((r, cols[0][r]) for r in machine.constant_rows)
        self._allowed = tuple(
            tuple((r, frozenset((cols[i][r], cols[min(i + 1, last)][r]))) for r in machine.variable_rows)
            for i in range(machine.n_states)
        )

    # -- debouncing --------------------------------------------------------------------------------------

    def observe(self, raw: Sequence[RelationValue]) -> tuple[int, ...]:
        """Feed one raw sample; returns the rows whose debounced value changed (usually none)."""
        if self._settled and raw == self._last_raw:
            return ()
        k, values, candidate, count = self._k, self._values, self._candidate, self._count
        changed = []
        settled = True
        for r in range(6):
            v = raw[r]
            if v.__class__ is not RelationValue:
                v = _coerce(v, r)
            if v is values[r]:
                count[r] = 0
                continue
            if v is candidate[r]:
                count[r] += 1
            else:
                candidate[r] = v
                count[r] = 1
            if count[r] >= k:
                values[r] = v
                count[r] = 0
                changed.append(r)
            else:
                settled = False
        self._settled = settled
        self._last_raw = tuple(raw)  # compares equal to enum members even when raw holds plain "N"
        if changed:
            self.values = tuple(values)
        return tuple(changed)

    @property
    def ready(self) -> bool:
        """True once every watched row has a debounced value."""
        return all(self._values[r] is not None for r in self.machine.watched)

    # -- the failures found from the relations alone -------------------------------------------------------

    def violation(self, state: int, time: float, primitive: str | None) -> Failure | None:
        """A constant violation or unexpected change in ``state`` given the current values, or None.

        Every row at fault at this moment is named: all the broken constant rows (a constant violation),
        else all the variable rows outside column i and column i+1 (an unexpected change).
        """
        values = self._values
        broken = tuple(
            self._mismatch(r, (value,))
            for r, value in self._constants
            if values[r] is not None and values[r] is not value
        )
        if broken:
            return self._failure(FailureKind.CONSTANT_VIOLATION, state, time, primitive, broken)
        cols, last = self.machine.columns, self.machine.last
        unexpected = tuple(
            self._mismatch(r, (cols[state][r], cols[min(state + 1, last)][r]))
            for r, allowed in self._allowed[state]
            if values[r] is not None and values[r] not in allowed
        )
        if unexpected:
            return self._failure(FailureKind.UNEXPECTED_CHANGE, state, time, primitive, unexpected)
        return None

    # -- the failures whose timing the executor decides ----------------------------------------------------

    def precondition(self, time: float) -> Failure:
        """The start does not match S1: every watched row that differs (or has not settled)."""
        rows = self.machine.differing(0, self._values)
        return self._failure(FailureKind.PRECONDITION, 0, time, None, self._expecting(0, rows))

    def postcondition(
        self, state: int, time: float, primitive: str | None, shortfall: Shortfall | None = None
    ) -> Failure:
        """Y(state) finished, or ``shortfall`` ended it early, and the settle window passed without
        reaching the next column."""
        rows = self.machine.differing(state + 1, self._values)
        return self._failure(
            FailureKind.POSTCONDITION,
            state,
            time,
            shortfall.primitive if shortfall is not None else primitive,
            self._expecting(state + 1, rows),
            next_state=self.machine.states[state + 1],
            shortfall=shortfall,
        )

    def misplaced(
        self, state: int, time: float, misplacement: Misplacement, rows: Sequence[int] = ()
    ) -> Failure:
        """The world says something is away from where a move was taking it: as ``rows`` changed (the
        transition out of ``state``), or, with no rows, when the run ended in ``state``."""
        mismatches = tuple(self._mismatch(r, (self._values[r],)) for r in rows)  # type: ignore[arg-type]
        if not mismatches and misplacement.row is not None:
            mismatches = (self._mismatch(misplacement.row, (self.machine.columns[state][misplacement.row],)),)
        name = self.machine.states[state]
        sentence = misplaced_sentence(name, misplacement, mismatches, self.names, at_end=not rows)
        return Failure(
            FailureKind.MISPLACED,
            name,
            state,
            mismatches,
            time,
            misplacement.primitive,
            sentence,
            misplacement=misplacement,
        )

    def timeout(
        self, state: int, time: float, primitive: str | None, limit: float, what: str = ""
    ) -> Failure:
        """The state took longer than ``limit`` seconds; names what it was still waiting for."""
        target = min(state + 1, self.machine.last)
        rows = self.machine.differing(target, self._values) if state < self.machine.last else ()
        return self._failure(
            FailureKind.TIMEOUT,
            state,
            time,
            primitive,
            self._expecting(target, rows),
            detail=f"{limit:g} s{what}",
        )

    def primitive_error(self, state: int, time: float, error: PrimitiveError) -> Failure:
        """A primitive raised: name it and pass on its message."""
        return self._failure(FailureKind.PRIMITIVE, state, time, error.primitive, (), detail=str(error))

    # -- wording -------------------------------------------------------------------------------------------

    def _mismatch(self, row: int, expected: Sequence[RelationValue]) -> Mismatch:
        return Mismatch.of(row, expected, self._values[row], self.machine.sensors[row])

    def _expecting(self, state: int, rows: Sequence[int]) -> tuple[Mismatch, ...]:
        return tuple(self._mismatch(r, (self.machine.columns[state][r],)) for r in rows)

    def _failure(
        self,
        kind: FailureKind,
        state: int,
        time: float,
        primitive: str | None,
        mismatches: tuple[Mismatch, ...],
        *,
        next_state: str | None = None,
        detail: str = "",
        shortfall: Shortfall | None = None,
    ) -> Failure:
        name = self.machine.states[state]
        sentence = describe(
            kind,
            name,
            primitive,
            mismatches,
            self.names,
            next_state=next_state,
            detail=detail,
            shortfall=shortfall,
        )
        return Failure(kind, name, state, mismatches, time, primitive, sentence, shortfall=shortfall)
