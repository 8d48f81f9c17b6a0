"""The suite's generators, registered by the fault files that make their cases (:mod:`.suite` walks cells).

A fault's file holds its class (``@register``, :mod:`.syntax`) and the function that makes its cases for one
kind of cell of the chain (``@generates``), so a new fault with its cases is one new file. The kinds of
cell, in the order :func:`secrun.sim.faults.suite.generate` walks them:

- per state, **constant**: a constant row in that state; **change**: a row the state is to change;
  **state**: the state as a whole (its cases choose their row); **reach**: the state's moves;
- per relation row, **sensor row**: the row as a whole; then, when the chain watches it, **sensor change**:
  each state where it changes; **sensor hold**: each state where it holds.

Within a kind the generators run in their explicit ``order`` (a cell's cases come out in that order, which
the suite's listings and coverage keep), two with the same order being an error. A fault the suite has no
case for says so with :func:`no_cases` and why, in its own file.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from secrun.sim.faults.base import Fault
    from secrun.sim.faults.cells import Cell


class CellKind(str, Enum):
    """The kind of cell a generator tests."""

    CONSTANT = "constant"
    CHANGE = "change"
    STATE = "state"
    REACH = "reach"
    SENSOR_ROW = "sensor row"
    SENSOR_CHANGE = "sensor change"
    SENSOR_HOLD = "sensor hold"

    @property
    def family(self) -> str:
        """The family its cases are listed under (a state's own cases are cases of its changes)."""
        return FAMILIES[self]


FAMILIES = {
    CellKind.CONSTANT: "constant",
    CellKind.CHANGE: "change",
    CellKind.STATE: "change",
    CellKind.REACH: "reach",
    CellKind.SENSOR_ROW: "sensor",
    CellKind.SENSOR_CHANGE: "sensor",
    CellKind.SENSOR_HOLD: "sensor",
}

Make = Callable[["Cell"], None]


@dataclass(frozen=True)
class Generator:
    """A registered generator: the fault it makes cases of, the kind of cell, its order in the kind."""

    fault: type[Fault]
    kind: CellKind
    order: int
    make: Make

    @property
    def module(self) -> str:
        return self.make.__module__


#: Every generator, by kind, in order (filled by :func:`generates`).
GENERATORS: dict[CellKind, list[Generator]] = {kind: [] for kind in CellKind}
#: The faults the suite makes no case of, by name, with why (filled by :func:`no_cases`).
NO_CASES: dict[str, str] = {}


def generates(fault: type[Fault], kind: CellKind, order: int) -> Callable[[Make], Make]:
    """Decorator: registers a function making ``fault``'s cases of one cell of ``kind`` (it appends them
    with the cell's ``case``, ``unseen`` or ``skip``), run ``order``-th among the kind's generators.

    Raises:
        ValueError: the function is not in ``fault``'s own file, or the kind already has that order.
    """

    def register(make: Make) -> Make:
        if make.__module__ != fault.__module__:
            where = fault.__module__
            raise ValueError(f"{make.__qualname__} makes {fault.name} cases: register it in {where}")
        taken = [g for g in GENERATORS[kind] if g.order == order]
        if taken:
            names = f"{taken[0].make.__qualname__} and {make.__qualname__}"
            raise ValueError(f"{kind.value} generators {names} share order {order}")
        GENERATORS[kind].append(Generator(fault, kind, order, make))
        GENERATORS[kind].sort(key=lambda g: g.order)
        return make

    return register


def no_cases(*faults: type[Fault], why: str) -> None:
    """Records that the suite makes no case of ``faults`` (called in their own file), and why."""
    for fault in faults:
        NO_CASES[fault.name] = why


def run(kind: CellKind, cell: Cell) -> None:
    """Every generator of ``kind`` on ``cell``, in order."""
    for generator in GENERATORS[kind]:
        generator.make(cell)


__all__ = ("GENERATORS", "NO_CASES", "CellKind", "Generator", "generates", "no_cases", "run")
