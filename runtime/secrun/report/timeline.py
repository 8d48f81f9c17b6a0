"""A run's timeline, read from its JSONL trace: what the failure picture draws, as plain data.

From a trace's records (:func:`secrun.report.trace_records.read_records`) this computes, in sim
seconds: the action's chain as its ``start`` record states it (:class:`Chain`); the states the machine was
in and when (:func:`state_spans`); per relation R1..R6 the observed, debounced value over time
(:func:`timeline`), the value the current state's column expects (:func:`expected_timeline`) and where a
watched row held a value its state does not allow (:func:`mismatch_spans`); the primitives that ran
(:func:`primitive_spans`); the injected faults as the run met them (:func:`fault_marks`); and how the run
ended (:func:`headline`, :func:`end_time`). A trace cut off by a kill (no ``end`` or ``summary`` record)
still reads, up to its last whole line.

Nothing here imports matplotlib, so reading a trace never loads it; :mod:`secrun.report.plot` draws.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from secrun.exceptions import SecrunError
from secrun.spec import RelationType

__all__ = (
    "UNSETTLED",
    "Chain",
    "FaultMark",
    "PrimitiveSpan",
    "Segment",
    "StateSpan",
    "end_record",
    "end_time",
    "expected_timeline",
    "failure_kind",
    "failure_record",
    "fault_marks",
    "headline",
    "mismatch_spans",
    "not_made_record",
    "primitive_spans",
    "state_spans",
    "summary_record",
    "timeline",
)

#: The letter of a row no sensor has settled on yet.
UNSETTLED = "-"


class Segment(NamedTuple):
    """A stretch of time over which one relation holds one value."""

    t0: float
    """Start [s]."""
    t1: float
    """End [s]; equal to ``t0`` when the value was seen at the very instant the run ended."""
    value: str
    """``N``, ``T``, ``A``, or ``-`` (unsettled)."""


class StateSpan(NamedTuple):
    """A stretch of time the machine spent in one state."""

    t0: float
    """Entered [s]."""
    t1: float
    """Left, or the end of the run [s]."""
    state: str
    """Its name, ``S3``."""
    index: int
    """Its 0-based column in the chain."""


class PrimitiveSpan(NamedTuple):
    """A primitive while it ran."""

    t0: float
    """Started [s]."""
    t1: float
    """Ended, or was cut short by the next primitive or the end of the run [s]."""
    label: str
    """``move(above_obj2)``."""


@dataclass(frozen=True)
class Chain:
    """The action's SEC as the trace's ``start`` record states it.

    Attributes:
        action: the action's name.
        states: the state names, ``S1``..``Sm``.
        columns: per state, the six letters (rows R1..R6) its column expects.
        types: per row, variable | constant | dont_care.
        sensors: per row, the sensor that decides it.
    """

    action: str
    states: tuple[str, ...]
    columns: tuple[str, ...]
    types: tuple[str, ...]
    sensors: tuple[str, ...]

    @staticmethod
    def of(records: Sequence[dict[str, Any]]) -> Chain:
        """The chain of a trace's records, from its first, the ``start`` record.

        Raises:
            SecrunError: the first record is not a ``start`` record with the chain.
        """
        start = records[0] if records else None
        if not isinstance(start, dict) or start.get("event") != "start" or "columns" not in start:
            raise SecrunError(
                "the first event is not a `start` record with the chain's columns: "
                "written by an older secrun, or not a secrun trace"
            )
        return Chain(
            action=str(start["action"]),
            states=tuple(start["states"]),
            columns=tuple(start["columns"]),
            types=tuple(start["types"]),
            sensors=tuple(start["sensors"]),
        )

    def watched(self, row: int) -> bool:
        """Whether the machine looks at ``row`` (dont_care rows it ignores)."""
        return self.types[row] != RelationType.DONT_CARE.value

    def awaited(self, state: int, row: int) -> str | None:
        """The value a variable ``row`` must change to for the machine to leave ``state``, or None."""
        if self.types[row] != RelationType.VARIABLE.value or state + 1 >= len(self.states):
            return None
        now, then = self.columns[state][row], self.columns[state + 1][row]
        return then if then != now else None

    def allowed(self, state: int, row: int) -> str:
        """The letters ``row`` may read in ``state`` without failing the run, as the monitor judges them:
        a constant row its one value; a variable row its column's value or, while the change is under way,
        the next column's; a dont_care row anything."""
        if not self.watched(row):
            return "NTA"
        return self.columns[state][row] + (self.awaited(state, row) or "")


@dataclass(frozen=True)
class FaultMark:
    """One injected fault as the run met it.

    Attributes:
        fault: the fault as written, ``knock@S3:role=obj2,after=1``.
        t: when it set in, or when it could not be made [s]; None if it was armed but never triggered.
        clear: when it cleared [s], or None if it lasted to the end.
        skipped: why it could not be made (the run stopped there), or "".
        target: what it did, in words.
    """

    fault: str
    t: float | None
    clear: float | None = None
    skipped: str = ""
    target: str = ""

    @property
    def label(self) -> str:
        """The fault and what became of it: ``knock@S3:role=obj2 · onset 3.96 s, cleared 3.98 s``."""
        if self.t is None:
            return f"{self.fault} · armed, never triggered"
        if self.skipped:
            return f"{self.fault} · not made at {self.t:.2f} s: {self.skipped}"
        cleared = f", cleared {self.clear:.2f} s" if self.clear is not None else ""
        return f"{self.fault} · onset {self.t:.2f} s{cleared}"


def _events(records: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """The event lines (all but the closing summary)."""
    return [r for r in records if r["event"] != "summary"]


def summary_record(records: Sequence[dict[str, Any]]) -> dict[str, Any] | None:
    """The closing ``summary`` record; None when the run was cut off before it."""
    return next((r for r in records if r["event"] == "summary"), None)


def end_record(records: Sequence[dict[str, Any]]) -> dict[str, Any] | None:
    """The ``end`` record; None when the run was cut off before it."""
    return next((r for r in records if r["event"] == "end"), None)


def failure_record(records: Sequence[dict[str, Any]]) -> dict[str, Any] | None:
    """The ``failure`` record; None when the run did not fail."""
    return next((r for r in records if r["event"] == "failure"), None)


def not_made_record(records: Sequence[dict[str, Any]]) -> dict[str, Any] | None:
    """The ``fault`` record of a fault that could not be made (the run stopped there, or succeeded
    without it), or None."""
    return next((r for r in records if r["event"] == "fault" and r["phase"] == "not_made"), None)


def failure_kind(failure: dict[str, Any]) -> str:
    """A failure record's kind in words: ``constant violation``."""
    return str(failure["kind"]).replace("_", " ")


def end_time(records: Sequence[dict[str, Any]]) -> float:
    """When the run ended, or its trace was cut off: the time of its last event [s]."""
    return max(float(r["t"]) for r in _events(records))


def state_spans(records: Sequence[dict[str, Any]]) -> list[StateSpan]:
    """The states the machine was in, in order, from the ``start`` and each ``transition`` to the end."""
    chain = Chain.of(records)
    start = records[0]
    entered: list[tuple[float, str]] = [(float(start["t"]), str(start["state"]))]
    entered += [(float(r["t"]), str(r["to"])) for r in records if r["event"] == "transition"]
    ends = [t for t, _ in entered[1:]] + [end_time(records)]
    return [
        StateSpan(t0, t1, state, chain.states.index(state))
        for (t0, state), t1 in zip(entered, ends, strict=True)
    ]


def timeline(records: Sequence[dict[str, Any]]) -> list[list[Segment]]:
    """Per row R1..R6, the observed value over time: one segment per debounced change.

    Segments tile the run from its start to :func:`end_time`; a value that changed at the instant the run
    ended (the change that failed it) is a segment of zero length.
    """
    events = _events(records)
    current = list(events[0]["relations"] or UNSETTLED * 6)
    since = [float(events[0]["t"])] * 6
    rows: list[list[Segment]] = [[] for _ in range(6)]
    for record in events:
        if record["event"] != "relations" or record["relations"] is None:
            continue
        t = float(record["t"])
        for row, value in enumerate(record["relations"]):
            if value != current[row]:
                rows[row].append(Segment(since[row], t, current[row]))
                current[row], since[row] = value, t
    end = end_time(records)
    for row in range(6):
        rows[row].append(Segment(since[row], end, current[row]))
    return rows


def expected_timeline(records: Sequence[dict[str, Any]]) -> list[list[Segment]]:
    """Per row R1..R6, the value the current state's column expects, one segment per state span."""
    chain = Chain.of(records)
    spans = state_spans(records)
    return [[Segment(s.t0, s.t1, chain.columns[s.index][row]) for s in spans] for row in range(6)]


def mismatch_spans(records: Sequence[dict[str, Any]]) -> list[list[tuple[float, float]]]:
    """Per row, the stretches of time [s] a row was settled on a value its state does not allow
    (:meth:`Chain.allowed`). The monitor fails a run on such a value at once, so a stretch is seen only
    where it waits: before the start is judged (a precondition), or in a run that ignored it."""
    chain, observed, states = Chain.of(records), timeline(records), state_spans(records)
    spans: list[list[tuple[float, float]]] = [[] for _ in range(6)]
    for row in range(6):
        for seen in observed[row]:
            for state in states:
                t0, t1 = max(seen.t0, state.t0), min(seen.t1, state.t1)
                if t1 > t0 and seen.value not in (UNSETTLED, *chain.allowed(state.index, row)):
                    spans[row].append((t0, t1))
    return spans


def primitive_spans(records: Sequence[dict[str, Any]]) -> list[PrimitiveSpan]:
    """The primitives that ran, each until its ``primitive_end``, the next start or the end of the run."""
    spans: list[PrimitiveSpan] = []
    running: tuple[float, str] | None = None
    for record in _events(records):
        kind, t = record["event"], float(record["t"])
        if kind in ("primitive_start", "primitive_end") and running is not None:
            spans.append(PrimitiveSpan(running[0], t, running[1]))
            running = None
        if kind == "primitive_start":
            running = (t, str(record["primitive"]))
    if running is not None:
        spans.append(PrimitiveSpan(running[0], end_time(records), running[1]))
    return spans


def fault_marks(records: Sequence[dict[str, Any]]) -> list[FaultMark]:
    """Each injected fault, in the order the run met it; faults the summary lists that never set in last."""
    marks: dict[str, FaultMark] = {}
    for record in records:
        if record["event"] != "fault":
            continue
        name, phase, t = str(record["fault"]), record["phase"], float(record["t"])
        target = str(record.get("target") or "")
        if phase == "onset":
            marks[name] = FaultMark(name, t, target=target)
        elif phase == "clear" and name in marks:
            mark = marks[name]
            marks[name] = FaultMark(name, mark.t, clear=t, target=mark.target)
        elif phase in ("not_made", "skipped"):  # "skipped": what an earlier secrun wrote
            marks[name] = FaultMark(name, t, skipped=str(record.get("reason") or "no reason given"))
    summary = summary_record(records) or {}
    for fault in summary.get("faults") or ():
        name = str(fault.get("fault"))
        if name not in marks:
            marks[name] = FaultMark(name, None)
    return list(marks.values())


def headline(records: Sequence[dict[str, Any]]) -> str:
    """The picture's title: the action and how its run ended."""
    chain = Chain.of(records)
    failure, outcome = failure_record(records), end_record(records)
    end, last = end_time(records), state_spans(records)[-1]
    not_made = not_made_record(records)
    if not_made is not None:
        return f"{chain.action}: FAULT NOT MADE in {not_made['state']} at {float(not_made['t']):.2f} s"
    if failure is not None:
        when = float(failure["time"])
        return f"{chain.action}: FAILED, {failure_kind(failure)} in {failure['state']} at {when:.2f} s"
    if outcome is not None and outcome.get("success"):
        return f"{chain.action}: SUCCESS in {end:.2f} s ({last.state} reached at {last.t0:.2f} s)"
    return f"{chain.action}: CUT OFF in {last.state} at {end:.2f} s (the trace has no end record)"
