"""The World protocol: what the machine needs from whatever it runs in (MuJoCo, or a script in tests).

The executor loop (DESIGN.md §2) is::

    relations = world.sense()      # the six relations R1..R6 now, undebounced
    ... monitor + f1 decide the state ...
    world.start(outputs, state)    # on entering state i (or retrying it): begin Y(i), in order
    progress = world.step()        # advance one control tick

``start(outputs, None)`` holds still (the precondition's wait, before any state's outputs run). A world's
``names`` are the noun phrases failure sentences use for its roles ("the cup"), so every caller of the
executor words a failure alike.

A world raises :class:`secrun.exceptions.PrimitiveError` from ``start`` or ``step`` when a primitive cannot
run (unreachable target, joint limit); the executor reports it as a failure of kind ``primitive``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from secrun.spec import Primitive, RelationValue

#: The six relation values in row order R1..R6 (see ``secrun.spec.PAIRS``).
Relations = tuple[RelationValue, RelationValue, RelationValue, RelationValue, RelationValue, RelationValue]


@dataclass(frozen=True)
class Progress:
    """What the world is doing after a step.

    Attributes:
        primitive: label of the primitive running now (``move(above_obj1)``), or None when all are done.
        index: 0-based index of that primitive in the state's output list (len(outputs) when done).
    """

    primitive: str | None
    index: int

    @property
    def done(self) -> bool:
        return self.primitive is None


@runtime_checkable
class World(Protocol):
    """Anything the machine can run in."""

    @property
    def time(self) -> float:
        """Simulated (or scripted) time since the start [s]."""
        ...

    @property
    def dt(self) -> float:
        """Time one ``step`` advances [s] (the control period)."""
        ...

    def sense(self) -> Relations:
        """The six relations as the sensors see them now (raw: the monitor debounces)."""
        ...

    def start(self, outputs: Sequence[Primitive], state: int | None = None) -> None:
        """Begin running the outputs Y(state) of 0-based ``state``, in order, replacing whatever ran before;
        ``state`` None with no outputs: hold still."""
        ...

    def step(self) -> Progress:
        """Advance one control tick and say which primitive is running."""
        ...

    @property
    def done(self) -> bool:
        """True when the outputs given to the last ``start`` have all finished."""
        ...

    @property
    def names(self) -> Mapping[str, str]:
        """Noun phrases for the roles this world binds, ``{"obj1": "the cup"}`` (may be empty)."""
        ...
