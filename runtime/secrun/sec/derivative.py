"""The derivative form of a SEC: the transitions between its columns, and the events among them.

Seed 000 eq. (3)–(4): the first column gives each row's initial relation (X_i), every later cell the
transition from the previous column, written as two letters (``"NT"`` where a touch begins, ``"TT"`` where
nothing changes). An :class:`Event` is a transition that changes something: these are the temporal anchor
points at which seed 000's action descriptors (objects, relative pose, trajectory, force) are taken.
Per row, the events alone (``("NT", "TN")``) are what Aksoy 2011 calls the compressed row, which the
spatial similarity compares (Aksoy et al. 2011: the derivative S′ and the compressed Ŝ).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

from secrun.sec.chain import Label, Sec
from secrun.sec.pair import Pair, row_index
from secrun.spec import RelationValue


class Event(NamedTuple):
    """A relation that changes between two columns.

    Attributes:
        pair: the row.
        column: the column where the new value first holds (0-based: column 1 is state S2).
        before: the value in the column before.
        after: the new value.
    """

    pair: Pair
    column: int
    before: RelationValue
    after: RelationValue

    def __str__(self) -> str:
        return f"{self.pair} {self.before.value}{self.after.value} at column {self.column + 1}"


@dataclass(frozen=True)
class Derivative:
    """A chain as its first column and the transitions between its columns. Made by
    :meth:`Sec.derivative`; :meth:`integral` gives the chain back.

    Attributes:
        pairs: the row labels, as in the chain.
        initial: the first column, one letter per row.
        transitions: per row, the transition into each later column (``"NT"``, ``"TT"``, ...).
        dont_care: the dont_care rows, as in the chain.
        name: the chain's name.
    """

    pairs: tuple[Pair, ...]
    initial: str
    transitions: tuple[tuple[str, ...], ...]
    dont_care: frozenset[Pair] = frozenset()
    name: str = field(default="", compare=False)

    @classmethod
    def of(cls, sec: Sec) -> Derivative:
        """The derivative of ``sec``."""
        return cls(
            sec.pairs,
            "".join(r[0] for r in sec.rows),
            tuple(tuple(r[j - 1 : j + 1] for j in range(1, len(r))) for r in sec.rows),
            sec.dont_care,
            sec.name,
        )

    @property
    def events(self) -> tuple[Event, ...]:
        """Every change, column by column (rows in chain order within a column)."""
        found = [
            Event(pair, j + 1, RelationValue(t[0]), RelationValue(t[1]))
            for pair, row in zip(self.pairs, self.transitions, strict=True)
            for j, t in enumerate(row)
            if t[0] != t[1]
        ]
        return tuple(sorted(found, key=lambda e: (e.column, self.pairs.index(e.pair))))

    def changes(self, label: Label) -> tuple[str, ...]:
        """The row's changes alone, in order (``("NT", "TN")``): the compressed row Ŝ of Aksoy 2011."""
        row = self.transitions[row_index(self.pairs, label)]
        return tuple(t for t in row if t[0] != t[1])

    def integral(self) -> Sec:
        """The chain this is the derivative of."""
        rows = tuple(
            v + "".join(t[1] for t in row) for v, row in zip(self.initial, self.transitions, strict=True)
        )
        return Sec(self.pairs, rows, self.dont_care, self.name)


__all__ = ("Derivative", "Event")
