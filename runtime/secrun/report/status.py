"""Where a run is, as the text a video frame or the viewer shows over the scene.

:class:`RunStatus` is a hook that follows the run's events (the state, the debounced relations, the last
relation change, how it ended); :meth:`RunStatus.lines` is that as a few lines of plain ASCII (MuJoCo's
overlay font has no other glyphs), for instance::

    put_on  S3 (retry 1)  t 4.20 s
    next S4 expects  N N N T N T
    relations        T N N [N] N T
    last change 2.96 s: R5 r(obj1,place) T->N

A relation in brackets is one that changed at the last change; ``.`` is a row the action does not watch.
"""

from __future__ import annotations

from dataclasses import dataclass

from secrun.fsm import Event, EventKind, Execution, Hook, Machine
from secrun.spec import RelationType, RelationValue, pair_label

__all__ = ("RelationChange", "RunStatus")

#: A row the action does not watch, in a column it expects.
UNWATCHED = "."


def _letter(value: RelationValue | None) -> str:
    return "-" if value is None else value.value


@dataclass(frozen=True)
class RelationChange:
    """One change of the debounced relations.

    Attributes:
        time: world time [s]. rows: the rows that changed (0-based).
        before, after: the relations R1..R6 just before and after.
    """

    time: float
    rows: tuple[int, ...]
    before: tuple[RelationValue | None, ...]
    after: tuple[RelationValue | None, ...]

    def text(self) -> str:
        """``2.96 s: R5 r(obj1,place) T->N``."""
        rows = ", ".join(
            f"{pair_label(row)} {_letter(self.before[row])}->{_letter(self.after[row])}" for row in self.rows
        )
        return f"{self.time:.2f} s: {rows}"


class RunStatus(Hook):
    """What a run's overlay shows, kept up to date from its lifecycle.

    Attributes:
        machine: the machine that runs. state: the current state's index. attempt: its re-runs so far.
        time: world time of the last event or tick [s]. relations: the debounced relations R1..R6.
        last: the last relation change (None before the first). result: how the run ended, ``success`` or
        ``FAILED (kind)`` (None while it runs).
    """

    def __init__(self, machine: Machine) -> None:
        self.machine = machine
        self.state = 0
        self.attempt = 0
        self.time = 0.0
        self.relations: tuple[RelationValue | None, ...] = (None,) * len(machine.columns[0])
        self.last: RelationChange | None = None
        self.result: str | None = None
        self._execution: Execution | None = None

    def on_start(self, execution: Execution) -> None:
        self._execution = execution

    def on_state(self, index: int, name: str, attempt: int) -> None:
        self.state, self.attempt = index, attempt

    def after_tick(self) -> None:
        if self._execution is not None:
            self.time = self._execution.time

    def on_event(self, event: Event) -> None:
        self.time = event.time
        if event.kind is EventKind.RELATIONS:
            rows = tuple(event.data.get("rows", ()))
            self.last = RelationChange(event.time, rows, self.relations, event.relations)
        elif event.kind is EventKind.TRANSITION:
            # The machine is in the new state from this event on (its on_state follows it).
            self.state, self.attempt = self.machine.states.index(event.data["to"]), 0
        elif event.kind is EventKind.END:
            failure = event.data.get("failure") or {}
            self.result = "success" if event.data.get("success") else f"FAILED ({failure.get('kind', 'end')})"
        self.relations = event.relations

    def expected(self) -> tuple[int, str] | None:
        """The next state's index and the column it expects (``.`` for unwatched rows); None in the last."""
        machine, nxt = self.machine, self.state + 1
        if nxt >= len(machine.states):
            return None
        column = machine.columns[nxt]
        letters = [
            UNWATCHED if machine.types[row] is RelationType.DONT_CARE else _letter(value)
            for row, value in enumerate(column)
        ]
        return nxt, " ".join(letters)

    def relations_text(self) -> str:
        """The relations R1..R6, those that changed at the last change in brackets: ``T N N [N] N T``."""
        changed = set(self.last.rows) if self.last is not None else set()
        return " ".join(
            f"[{_letter(value)}]" if row in changed else _letter(value)
            for row, value in enumerate(self.relations)
        )

    def lines(self) -> list[str]:
        """The overlay: the state, what the next state expects (or how it ended), the relations, the last
        change."""
        machine = self.machine
        state = f"{machine.name}  {machine.states[self.state]}"
        if self.attempt:
            state += f" (retry {self.attempt})"
        lines = [f"{state}  t {self.time:.2f} s"]
        expected = self.expected()
        if self.result is not None:
            lines.append(self.result)
        elif expected is not None:
            lines.append(f"next {machine.states[expected[0]]} expects  {expected[1]}")
        else:
            lines.append("final state reached")
        lines.append(f"relations  {self.relations_text()}")
        lines.append(f"last change {self.last.text()}" if self.last is not None else "last change: none yet")
        return lines
