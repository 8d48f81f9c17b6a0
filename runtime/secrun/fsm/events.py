"""The events an execution emits, in order, to its listener (and so into traces: docs/design.md §7)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from secrun.spec import RelationValue


class EventKind(str, Enum):
    """What happened."""

    START = "start"
    """The execution began; ``data`` holds the action's name, its state names and its chain (``columns``:
    one six-letter string per state, ``types`` and ``sensors`` per row)."""
    RELATIONS = "relations"
    """A debounced relation changed; ``data["rows"]`` lists the rows that changed."""
    TRANSITION = "transition"
    """The machine moved on; ``data`` holds ``from`` and ``to`` state names and the rows that changed."""
    PRIMITIVE_START = "primitive_start"
    """A primitive began; ``data["primitive"]`` is its label, ``data["index"]`` its place in the state's
    outputs (0-based)."""
    PRIMITIVE_END = "primitive_end"
    """A primitive ended (finished, or was cut short by a transition); ``data["primitive"]``."""
    RETRY = "retry"
    """After a postcondition failure the state's outputs run again; ``data["attempt"]`` counts from 1."""
    FAULT = "fault"
    """A fault injected on purpose began (``data["phase"]`` ``onset``) or ended (``clear``); ``data`` holds
    its ``name``, ``params``, ``target`` in words and the ``onset`` time [s]."""
    FAILURE = "failure"
    """The execution failed; ``data`` is the failure's ``as_dict()``."""
    END = "end"
    """The execution ended; ``data`` is the outcome's ``as_dict()``."""


@dataclass(frozen=True)
class Event:
    """One thing that happened during an execution.

    Attributes:
        kind: what happened.
        time: world time [s].
        state: the state the machine was in (after a transition: the new one).
        relations: the debounced relations R1..R6 (None where a row has not settled yet).
        data: details, by kind (see :class:`EventKind`).
    """

    kind: EventKind
    time: float
    state: str
    relations: tuple[RelationValue | None, ...]
    data: dict[str, Any] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return {
            "kind": self.kind.value,
            "time": self.time,
            "state": self.state,
            "relations": [v.value if v is not None else None for v in self.relations],
            "data": self.data,
        }


#: What ``execute`` calls with every event.
Listener = Callable[[Event], None]
