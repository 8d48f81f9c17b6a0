"""What went wrong, said precisely (docs/design.md §4): the failure kinds, the rows at fault, one sentence.

A :class:`Failure` is built by the monitor or the executor; everything a trace or a person needs is in it,
and :meth:`Failure.as_dict` is its JSON form.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Any

from secrun.fsm.world import Misplacement, Shortfall
from secrun.spec import PAIRS, RelationValue, Sensor, pair_label

N, T, A = RelationValue.N, RelationValue.T, RelationValue.A


class FailureKind(str, Enum):
    """Why an execution stopped short of its final state."""

    PRECONDITION = "precondition"
    """At the start the sensed relations do not match column S1 (seed 002 §II-C.6: it won't start)."""
    CONSTANT_VIOLATION = "constant_violation"
    """A constant relation left its value (seed 002 §III, case 1)."""
    UNEXPECTED_CHANGE = "unexpected_change"
    """A variable relation took a value in neither the current column nor the next (an object slipped)."""
    POSTCONDITION = "postcondition"
    """The state's outputs finished (or one of them fell short of its part) but the relations did not
    reach the next column (seed 002 §III, case 2)."""
    MISPLACED = "misplaced"
    """The chain held, but not where the moves were taking things: an expected contact was made away from
    the running move's target (a cup put down short), or an object a move put somewhere was no longer
    there when the run ended."""
    PRIMITIVE = "primitive"
    """A primitive could not run (unreachable target, joint limit, missing object)."""
    TIMEOUT = "timeout"
    """The machine stayed in one state longer than that state's timeout."""


@dataclass(frozen=True)
class Mismatch:
    """One relation that is not what the chain expects.

    Attributes:
        row: 0-based row index (R1 is 0).
        label: ``R1 r(tool,obj1)``.
        roles: the two role names of the pair, ``("tool", "obj1")``.
        expected: the values the chain allows here (two while a transition may be under way).
        observed: the debounced value sensed (None when the sensor has not settled on one).
        sensor: the sensor that decides the relation.
    """

    row: int
    label: str
    roles: tuple[str, str]
    expected: tuple[RelationValue, ...]
    observed: RelationValue | None
    sensor: Sensor

    @staticmethod
    def of(
        row: int, expected: Sequence[RelationValue], observed: RelationValue | None, sensor: Sensor
    ) -> Mismatch:
        a, b = PAIRS[row]
        return Mismatch(
            row, pair_label(row), (a.value, b.value), tuple(dict.fromkeys(expected)), observed, sensor
        )

    @property
    def expected_text(self) -> str:
        return " or ".join(v.value for v in self.expected)

    @property
    def observed_text(self) -> str:
        return self.observed.value if self.observed is not None else "unsettled"

    def as_dict(self) -> dict[str, Any]:
        return {
            "row": self.row,
            "relation": self.label,
            "roles": list(self.roles),
            "expected": [v.value for v in self.expected],
            "observed": self.observed.value if self.observed is not None else None,
            "sensor": self.sensor.value,
        }


@dataclass(frozen=True)
class Failure:
    """An execution's failure, with everything needed to act on it.

    Attributes:
        kind: why it failed.
        state: the state's name, ``S3``.
        index: the state's 0-based index in the machine (S3 is 2).
        mismatches: the relations at fault (empty for primitive errors and timeouts without one).
        time: when it was detected, in world time [s].
        primitive: label of the primitive running then, or None.
        sentence: one plain sentence a person can act on.
        shortfall: the primitive that ended without doing its part, the root cause (postcondition).
        misplacement: what was away from where the moves were taking it, and how far (misplaced).
    """

    kind: FailureKind
    state: str
    index: int
    mismatches: tuple[Mismatch, ...]
    time: float
    primitive: str | None
    sentence: str
    shortfall: Shortfall | None = None
    misplacement: Misplacement | None = None

    def __str__(self) -> str:
        return self.sentence

    def as_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind.value,
            "state": self.state,
            "index": self.index,
            "mismatches": [m.as_dict() for m in self.mismatches],
            "time": self.time,
            "primitive": self.primitive,
            "sentence": self.sentence,
            "shortfall": self.shortfall.as_dict() if self.shortfall is not None else None,
            "misplacement": self.misplacement.as_dict() if self.misplacement is not None else None,
        }


def default_names(roles: Mapping[str, str]) -> dict[str, str]:
    """Noun phrases for the roles when no scene binds them: ``the hand``, ``obj1``, ``the place``."""
    tool = roles.get("tool", "")
    return {
        "tool": "the hand" if tool.startswith("hand") else "the tool",
        "obj1": "obj1",
        "obj2": "obj2",
        "place": "the place",
    }


def likely_cause(m: Mismatch, names: Mapping[str, str]) -> str:
    """A guess, in words, at what physically happened for one mismatch."""
    a, b = (names.get(r, r) for r in m.roles)
    was = m.expected[0]
    now = m.observed
    if now is None:
        return f"the {m.sensor.value} reading of {a} and {b} keeps flickering"
    if now is A:
        return f"{b if m.roles[0] == 'tool' else a} can no longer be seen (hidden, or knocked out of view)"
    if was is A:
        return f"{a} and {b} were expected out of sight but are seen"
    if m.roles[0] == "tool":
        if was is T and now is N:
            return f"{b} slipped out of {a}"
        return f"{a} touched {b} where it should not"
    if was is T and now is N:
        return f"{a} was lifted off or knocked away from {b}"
    return f"{a} came into contact with {b} where it should not"


def stall_cause(m: Mismatch, names: Mapping[str, str]) -> str:
    """A guess at why an expected change did not happen."""
    a, b = (names.get(r, r) for r in m.roles)
    want = m.expected[0]
    if m.roles[0] == "tool":
        if want is T:
            return f"{a} did not reach or grasp {b}"
        return f"{a} did not let go of {b}"
    if want is T:
        return f"{a} did not arrive on {b}"
    if want is N:
        return f"{a} did not leave {b}"
    return f"{a} and {b} stayed visible"


def _observations(mismatches: Sequence[Mismatch]) -> str:
    return "; ".join(
        f"{m.label} is {m.observed_text} ({m.sensor.value}), expected {m.expected_text}" for m in mismatches
    )


def _stays(mismatches: Sequence[Mismatch]) -> str:
    return "; ".join(
        f"{m.label} stays {m.observed_text} ({m.sensor.value}), expected {m.expected_text}"
        for m in mismatches
    )


def _centimetres(metres: float) -> str:
    return f"{metres * 100:.1f} cm"


def misplaced_sentence(
    state: str,
    misplacement: Misplacement,
    mismatches: Sequence[Mismatch],
    names: Mapping[str, str],
    *,
    at_end: bool,
) -> str:
    """The sentence of a ``misplaced`` failure: found as a change happened, or when the run ended."""
    what = names.get(misplacement.role, misplacement.role)
    away = _centimetres(misplacement.distance)
    within = f"within {_centimetres(misplacement.tolerance)} counts"
    if at_end:
        return (
            f"When the run ended in {state}, {what} stood {away} from where {misplacement.primitive} put it "
            f"{misplacement.target} in {misplacement.state} ({within}): it was moved after it was put there."
        )
    changes = " and ".join(f"{m.label} became {m.observed_text} ({m.sensor.value})" for m in mismatches)
    if misplacement.role == "tool":
        cause = f"{what} touched something before it got there"
    else:
        other = {m.roles[1] if m.roles[0] == misplacement.role else m.roles[0] for m in mismatches}
        touched = " and ".join(names.get(r, r) for r in sorted(other)) or "something"
        cause = f"{what} met {touched} away from where it was being taken"
    return (
        f"In {state}, while {misplacement.primitive} ran, {changes} with {what} {away} from where the move "
        f"was taking it (its target {misplacement.target}; {within}): {cause}."
    )


def describe(
    kind: FailureKind,
    state: str,
    primitive: str | None,
    mismatches: Sequence[Mismatch],
    names: Mapping[str, str],
    *,
    next_state: str | None = None,
    detail: str = "",
    shortfall: Shortfall | None = None,
) -> str:
    """The one sentence of a failure (a ``misplaced`` one: :func:`misplaced_sentence`)."""
    during = f"In {state}, while {primitive} ran, " if primitive else f"In {state}, "
    if kind is FailureKind.PRECONDITION:
        return (
            f"The action cannot start, the scene does not match S1: {_observations(mismatches)}; "
            "set the scene up as column S1 describes."
        )
    if kind in (FailureKind.CONSTANT_VIOLATION, FailureKind.UNEXPECTED_CHANGE):
        what = "must stay" if kind is FailureKind.CONSTANT_VIOLATION else "the chain expects"
        changes = " and ".join(
            f"{m.label} became {m.observed_text} ({m.sensor.value}) but {what} {m.expected_text}"
            for m in mismatches
        )
        causes = "; ".join(dict.fromkeys(likely_cause(m, names) for m in mismatches))
        return f"{during}{changes}: {causes}."
    if kind is FailureKind.POSTCONDITION and shortfall is not None:
        return f"In {state}, {shortfall}: {_stays(mismatches)}; {next_state} was not reached."
    if kind is FailureKind.POSTCONDITION:
        after = f"after {primitive} finished" if primitive else "after the outputs finished"
        causes = "; ".join(stall_cause(m, names) for m in mismatches)
        return f"In {state}, {after}, {next_state} was not reached: {_observations(mismatches)}: {causes}."
    if kind is FailureKind.TIMEOUT:
        waiting = f"; still waiting for {_observations(mismatches)}" if mismatches else ""
        return f"{during}the state ran longer than its timeout of {detail}{waiting}."
    return f"{during}the primitive could not run: {detail}."
