"""The World protocol: what the machine needs from whatever it runs in (MuJoCo, or a script in tests).

The executor loop (docs/design.md §2) is::

    relations = world.sense()      # the six relations R1..R6 now, undebounced
    ... monitor + f1 decide the state ...
    world.start(outputs, state)    # on entering state i (or retrying it): begin Y(i), in order
    progress = world.step()        # advance one control tick

``start(outputs, None)`` holds still (the precondition's wait, before any state's outputs run). A world's
``names`` are the noun phrases failure sentences use for its roles ("the cup"), so every caller of the
executor words a failure alike.

A world raises :class:`secrun.exceptions.PrimitiveError` from ``start`` or ``step`` when a primitive cannot
run (unreachable target, joint limit); the executor reports it as a failure of kind ``primitive``.

A world may also account for what its primitives did, so that a verdict names the root cause and
success means the world got there (each part is optional; the executor uses what a world offers):

- a primitive that ends without doing its part (an ungrasp that cannot open the hand, a move that does
  not arrive) is reported in :attr:`Progress.shortfall`, and the world runs none of the state's later
  outputs: they would build on what did not happen;
- :meth:`Placing.judge_change` is asked at every transition whether the change happened where the
  running move was taking what it moves, and :meth:`Placing.judge_end` when the run ends whether
  everything a move put somewhere is still there (:class:`Misplacement`).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

from secrun.spec import Primitive, RelationValue

#: The six relation values in row order R1..R6 (see ``secrun.spec.PAIRS``).
Relations = tuple[RelationValue, RelationValue, RelationValue, RelationValue, RelationValue, RelationValue]


@dataclass(frozen=True)
class Shortfall:
    """A primitive that ended without doing its part, in the world's own measurements.

    Attributes:
        primitive: its label, ``ungrasp`` or ``move(onto_goal)``.
        reason: what it could not do and what was measured, a clause that follows the label:
            ``could not open the hand: the fingers stayed at 48.2 mm with both pads touching``.
    """

    primitive: str
    reason: str

    def __str__(self) -> str:
        return f"{self.primitive} {self.reason}"

    def as_dict(self) -> dict[str, str]:
        return {"primitive": self.primitive, "reason": self.reason}


@dataclass(frozen=True)
class Misplacement:
    """An object (or the tool) away from where a move of the action was taking it, or had put it.

    Attributes:
        role: what is away: ``obj1``, ``obj2`` or ``tool``.
        primitive: the move that was taking it there, ``move(onto_goal)``.
        distance: how far it is from there, horizontally [m].
        tolerance: how far it may be [m].
        target: where that is, in words: ``onto the goal``, ``on the bucket``.
        state: the state that move ran in, ``S3``.
        row: 0-based index of the relation whose change put it there (None: none did).
    """

    role: str
    primitive: str
    distance: float
    tolerance: float
    target: str
    state: str
    row: int | None = None

    def as_dict(self) -> dict[str, object]:
        return {
            "role": self.role,
            "primitive": self.primitive,
            "distance": self.distance,
            "tolerance": self.tolerance,
            "target": self.target,
            "state": self.state,
            "row": self.row,
        }


@dataclass(frozen=True)
class Progress:
    """What the world is doing after a step.

    Attributes:
        primitive: label of the primitive running now (``move(above_obj1)``), or None when all are done.
        index: 0-based index of that primitive in the state's output list (len(outputs) when done).
        shortfall: the primitive that ended on this step without doing its part (the state's later outputs
            then do not run), or None.
    """

    primitive: str | None
    index: int
    shortfall: Shortfall | None = None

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


@runtime_checkable
class Placing(Protocol):
    """A world that can tell where its moves take things (the MuJoCo world is one; a script is not)."""

    def judge_change(
        self, state: int, changes: Sequence[tuple[int, RelationValue, RelationValue]]
    ) -> Misplacement | None:
        """The machine is about to leave ``state`` on ``changes`` (row, old value, new value): None when
        the change happened where the running move was taking what it moves, else how far away."""
        ...

    def judge_end(self) -> Sequence[Misplacement]:
        """The run ended in its final state: what is no longer where a move of the run put it."""
        ...
